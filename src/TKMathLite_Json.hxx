// TKMath-lite: internal helpers shared by every DumpJson / InitFromJson (not installed, not public API).
#ifndef TKMathLite_TKMathLite_Json_hxx
#define TKMathLite_TKMathLite_Json_hxx

#include <string>

#include "Standard_OStream.hxx"
#include "Standard_SStream.hxx"
#include "Standard_TypeDef.hxx"

TKMATHLITE_NS_BEGIN

//! The JSON-like text format of OCCT 7.6.3's DumpJson / InitFromJson, reproduced character for
//! character. Writers use the stream's own formatting for numbers. Readers work on 1-based
//! positions into the stream's whole text and, like the reference, throw Standard_OutOfRange on
//! some truncated inputs and return false on others.
//!
//! Typical use, for a class with a single record (gp_XYZ, gp_Dir, gp_Pnt):
//! @code
//!   void gp_Pnt::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
//!   { TKMathLite_Json::DumpRealValues(theOStream, "gp_Pnt", coord.GetData(), 3); }
//!   Standard_Boolean gp_Pnt::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& thePos)
//!   { return TKMathLite_Json::InitVector(theSStream, "gp_Pnt", thePos, 3, coord.ChangeData()); }
//! @endcode
//! Several records / fields in a row (gp_Ax2, gp_Trsf): call the writers one after the other (each
//! applies the separator rule itself); read with Text() once, then ProcessStreamName +
//! InitRealValues (or InitRealField / InitIntegerField) on a local copy of the position, and store
//! the position back only when everything succeeded.
namespace TKMathLite_Json
{

//! The separator rule: reads (and consumes) whatever unread text theOStream's buffer can deliver
//! (nothing for an std::ostringstream or a file/console stream), cuts it at the first NUL, and
//! writes ", " when that text is non-empty and ends neither with "{" nor with ", ".
Standard_EXPORT void AddValuesSeparator(Standard_OStream& theOStream);

//! Separator rule, then `"theName": [v1, v2, ..., vN]` as separate insertions: `"`, theName,
//! `": [`, then each value (", " before all but the first) through operator<<(double), then `]`.
Standard_EXPORT void DumpRealValues(Standard_OStream& theOStream, const char* theName, const Standard_Real* theValues,
                                    const Standard_Integer theCount);

//! Separator rule, then `"theKey": value` as the insertions `"`, theKey, `": `, value (a double).
Standard_EXPORT void DumpRealField(Standard_OStream& theOStream, const char* theKey, const Standard_Real theValue);

//! Separator rule, then `"theKey": value` as the insertions `"`, theKey, `": `, value (an int).
Standard_EXPORT void DumpIntegerField(Standard_OStream& theOStream, const char* theKey,
                                      const Standard_Integer theValue);

//! The whole text of theSStream (str(), whatever its read position), cut at the first NUL.
Standard_EXPORT std::string Text(const Standard_SStream& theSStream);

//! Reader steps 1-3 for a record name: at 1-based thePos, skips a leading ", " and expects
//! `"theName": `. On success advances thePos to the character after that (the "[") and returns
//! true. Returns false for an empty text or thePos past the end (thePos unchanged), or for another
//! name (thePos then already moved past a leading ", ", as the reference does).
//! Throws Standard_OutOfRange for thePos < 1, or when the text ends right after the ", ".
Standard_EXPORT Standard_Boolean ProcessStreamName(const std::string& theText, const char* theName,
                                                   Standard_Integer& thePos);

//! Reader steps 4-6: thePos is at the "[" (not checked); reads theCount values separated by ", "
//! (the last one ends at the first "]"), storing each into theValues[k] as soon as it is read.
//! On success thePos becomes 1 + the position of that "]" and the result is true. Returns false
//! (thePos unchanged) when a value does not start with a number (Strtod reads nothing); throws
//! Standard_OutOfRange when the text is truncated, a separator or the "]" is missing, or a value
//! is empty. Values read before a failure stay stored.
Standard_EXPORT Standard_Boolean InitRealValues(const std::string& theText, Standard_Integer& thePos,
                                                const Standard_Integer theCount, Standard_Real* theValues);

//! Same as above, but value k is stored through theTargets[k] (for fields that are not contiguous).
Standard_EXPORT Standard_Boolean InitRealValues(const std::string& theText, Standard_Integer& thePos,
                                                const Standard_Integer theCount, Standard_Real* const* theTargets);

//! A whole record: Text, ProcessStreamName, InitRealValues; thePos is updated only on success.
//! This is the complete InitFromJson of gp_XYZ, gp_Dir (raw values, no normalisation) and gp_Pnt.
Standard_EXPORT Standard_Boolean InitVector(const Standard_SStream& theSStream, const char* theName,
                                            Standard_Integer& thePos, const Standard_Integer theCount,
                                            Standard_Real* theValues);

//! Key step of a `"key": value` field, as OCCT's Standard_Dump::ProcessFieldName does for the key
//! as it appears in the text (pass "shape", "scale", not a C++ variable name). Same position and
//! exception rules as ProcessStreamName; on success thePos is at the first character of the value.
Standard_EXPORT Standard_Boolean ProcessFieldName(const std::string& theText, const char* theKey,
                                                  Standard_Integer& thePos);

//! Value step of a `"key": value` field (Standard_Dump::InitValue): from thePos, the value text
//! runs up to the next ", " or the end of the text (see the source for the exact rule). On success
//! stores it in theValue, moves thePos past it and returns true.
Standard_EXPORT Standard_Boolean InitValue(const std::string& theText, Standard_Integer& thePos, std::string& theValue);

//! True when theValue reads as an integer (TCollection_AsciiString::IsIntegerValue rules).
Standard_EXPORT Standard_Boolean IsIntegerValue(const std::string& theValue);
//! The integer theValue reads as (TCollection_AsciiString::IntegerValue rules).
Standard_EXPORT Standard_Integer IntegerValue(const std::string& theValue);
//! True when theValue starts with a real number (TCollection_AsciiString::IsRealValue(false)).
Standard_EXPORT Standard_Boolean IsRealValue(const std::string& theValue);
//! The real theValue reads as (TCollection_AsciiString::RealValue rules).
Standard_EXPORT Standard_Real RealValue(const std::string& theValue);

//! A whole integer field `"theKey": n` (OCCT_INIT_FIELD_VALUE_INTEGER): ProcessFieldName,
//! InitValue, IsIntegerValue; on success stores theValue, updates thePos and returns true;
//! otherwise false with thePos and theValue unchanged (exceptions propagate).
Standard_EXPORT Standard_Boolean InitIntegerField(const std::string& theText, const char* theKey,
                                                  Standard_Integer& thePos, Standard_Integer& theValue);

//! A whole real field `"theKey": r` (OCCT_INIT_FIELD_VALUE_REAL), same rules with IsRealValue.
Standard_EXPORT Standard_Boolean InitRealField(const std::string& theText, const char* theKey, Standard_Integer& thePos,
                                               Standard_Real& theValue);

} // namespace TKMathLite_Json

TKMATHLITE_NS_END

#endif
