// TKMath-lite: internal helpers for DumpJson of classes that name themselves and nest other objects' records
// (not installed, not public API).
#ifndef TKMathLite_TKMathLite_JsonNested_hxx
#define TKMathLite_TKMathLite_JsonNested_hxx

#include <sstream>
#include <string>

#include "Standard_OStream.hxx"
#include "Standard_TypeDef.hxx"

TKMATHLITE_NS_BEGIN

//! The class-name field and the nested records of OCCT 7.6.3's DumpJson, character for character, on top of
//! TKMathLite_Json's separator rule. Typical use, for a class holding a point and a direction:
//! @code
//!   TKMathLite_JsonNested::DumpClassName(theOStream, "gp_Ax2d");
//!   if (theDepth != 0)
//!   {
//!     std::stringstream aText;
//!     loc.DumpJson(aText, TKMathLite_JsonNested::InnerDepth(theDepth));
//!     TKMathLite_JsonNested::DumpNested(theOStream, "loc", aText);
//!   }
//! @endcode
namespace TKMathLite_JsonNested
{

//! Separator rule, then `"className": "theName"` as the insertions `"`, `className`, `": "`, theName, `"`.
Standard_EXPORT void DumpClassName(Standard_OStream& theOStream, const char* theName);

//! Separator rule, then `"theKey": {text}` with text the whole of theInner's text up to its first NUL. The
//! nested text was written into a fresh std::stringstream, so its numbers have the default format whatever
//! theOStream's is.
Standard_EXPORT void DumpNested(Standard_OStream& theOStream, const char* theKey, const std::stringstream& theInner);

//! theDepth - 1 with the wrap-around of the reference's int arithmetic (INT_MIN gives INT_MAX), without the
//! undefined behaviour of a signed overflow.
inline Standard_Integer InnerDepth(const Standard_Integer theDepth)
{
  return static_cast<Standard_Integer>(static_cast<unsigned int>(theDepth) - 1u);
}

} // namespace TKMathLite_JsonNested

TKMATHLITE_NS_END

#endif
