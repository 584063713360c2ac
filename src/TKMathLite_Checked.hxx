// TKMath-lite internal: the checked math helpers (Sqrt, ATan2, ACos, ASin) inline, for the library's own
// members. The exported Standard_Real functions are these same bodies (src/Standard_Real.cxx); inside the
// library each member gets the check and the libm call in place of a call to another object file, which
// without link-time optimisation would stay a call and make the caller save its live values around it.
#ifndef TKMathLite_TKMathLite_Checked_hxx
#define TKMathLite_TKMathLite_Checked_hxx

#include "Standard_TypeDef.hxx"

#include <cfloat>
#include <cmath>

TKMATHLITE_NS_BEGIN

namespace TKMathLite_Checked
{
//! The throws, out of line and cold (src/Standard_Real.cxx): what stays inline is a comparison and a call.
[[noreturn]] void RaiseNullValue();
[[noreturn]] void RaiseRangeError();
[[noreturn]] void RaiseNumericError(const char* theMessage);

//! Largest magnitude ACos and ASin accept: one step beyond 1, so that a cosine computed a hair above 1
//! (a rounding artefact) is taken as the end of the range rather than rejected.
const Standard_Real kArcArgLimit = 1.0 + DBL_EPSILON;

//! sqrt; throws Standard_NumericError for a negative value (-0 gives -0, NaN passes).
inline Standard_Real Sqrt(const Standard_Real theValue)
{
  if (theValue < 0.0)
  {
    RaiseNumericError("Illegal argument in Sqrt");
  }
  return std::sqrt(theValue);
}

//! atan2; throws Standard_NullValue when both arguments are zero (of either sign). NaN passes.
inline Standard_Real ATan2(const Standard_Real theY, const Standard_Real theX)
{
  if (theY == 0.0 && theX == 0.0)
  {
    RaiseNullValue();
  }
  return std::atan2(theY, theX);
}

//! acos of the argument clamped to [-1, 1]; throws Standard_RangeError beyond kArcArgLimit. NaN passes.
inline Standard_Real ACos(const Standard_Real theValue)
{
  if (theValue > kArcArgLimit || theValue < -kArcArgLimit)
  {
    RaiseRangeError();
  }
  const Standard_Real aClamped = theValue > 1.0 ? 1.0 : (theValue < -1.0 ? -1.0 : theValue);
  return std::acos(aClamped);
}

//! asin of the argument clamped to [-1, 1]; throws Standard_RangeError beyond kArcArgLimit. NaN passes.
inline Standard_Real ASin(const Standard_Real theValue)
{
  if (theValue > kArcArgLimit || theValue < -kArcArgLimit)
  {
    RaiseRangeError();
  }
  const Standard_Real aClamped = theValue > 1.0 ? 1.0 : (theValue < -1.0 ? -1.0 : theValue);
  return std::asin(aClamped);
}
} // namespace TKMathLite_Checked

TKMATHLITE_NS_END

#endif
