// TKMath-lite: Standard_Real and the math helpers user code calls on it.
#ifndef TKMathLite_Standard_Real_hxx
#define TKMathLite_Standard_Real_hxx

#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <cmath>
#endif
#include <float.h>
#include "Standard_values.h"
#include "Standard_math.hxx"
#include "Standard_TypeDef.hxx"

TKMATHLITE_NS_BEGIN

// Checked helpers, compiled into the library as in OCCT: their checks do not depend on the
// No_Exception family of macros defined by the user.

//! Hash of the 64 bits of the value (its two halves folded together), in 1..theUpperBound;
//! throws Standard_RangeError when theUpperBound < 1. -0 and +0 hash alike, as do x and -x.
Standard_EXPORT Standard_Integer HashCode(Standard_Real theReal, Standard_Integer theUpperBound);
//! acos; throws Standard_RangeError beyond 1 + Epsilon(1) in magnitude, clamps just outside +-1.
Standard_EXPORT Standard_Real ACos(const Standard_Real theValue);
//! A cheap polynomial approximation of acos (error up to about 2e-2 near 0); 0 at and beyond +-1,
//! also at -1 (where acos is pi), and it dips a little below 0 just under 1.
Standard_EXPORT Standard_Real ACosApprox(const Standard_Real theValue);
//! asin; throws Standard_RangeError beyond 1 + Epsilon(1) in magnitude, clamps just outside +-1.
Standard_EXPORT Standard_Real ASin(const Standard_Real theValue);
//! atan2; throws Standard_NullValue when both arguments are exactly zero (of either sign).
Standard_EXPORT Standard_Real ATan2(const Standard_Real theY, const Standard_Real theX);
//! The neighbouring double of theX towards theY (theX itself when equal). Unlike C's nextafter, a zero
//! theX gives DBL_MIN whatever theY, and a NaN theY steps towards zero.
Standard_EXPORT Standard_Real NextAfter(const Standard_Real theX, const Standard_Real theY);
//! |theA| with the sign taken from theB (a NaN or negative theB gives -|theA|, -0 gives +|theA|).
Standard_EXPORT Standard_Real Sign(const Standard_Real theA, const Standard_Real theB);
//! atanh; throws Standard_NumericError outside the open interval (-1, 1); NaN passes.
Standard_EXPORT Standard_Real ATanh(const Standard_Real theValue);
//! acosh; throws Standard_NumericError below 1; NaN passes.
Standard_EXPORT Standard_Real ACosh(const Standard_Real theValue);
//! sinh; throws Standard_NumericError for |x| above 710.475860073944 (where it overflows), inf included; NaN passes.
Standard_EXPORT Standard_Real Sinh(const Standard_Real theValue);
//! cosh; throws Standard_NumericError for |x| above 710.475860073944 (where it overflows), inf included; NaN passes.
Standard_EXPORT Standard_Real Cosh(const Standard_Real theValue);
//! log; throws Standard_NumericError for a value <= 0 (either zero, -inf); NaN passes.
Standard_EXPORT Standard_Real Log(const Standard_Real theValue);
//! sqrt; throws Standard_NumericError for a negative value, -inf and negative denormals included
//! (-0 gives -0, NaN passes).
Standard_EXPORT Standard_Real Sqrt(const Standard_Real theValue);

// Plain helpers, inline. They call the compiler's builtins (the libm functions of the same names,
// or their inline expansion where the compiler has one), so that this header needs no <cmath>.

inline Standard_Real RealSmall() { return DBL_MIN; }
inline Standard_Real Abs(const Standard_Real theValue) { return __builtin_fabs(theValue); }
//! True when the two values differ by less than RealSmall().
inline Standard_Boolean IsEqual(const Standard_Real theA, const Standard_Real theB)
{
  return Abs(theA - theB) < RealSmall();
}
inline Standard_Integer RealDigits() { return DBL_DIG; }
inline Standard_Real RealEpsilon() { return DBL_EPSILON; }
inline Standard_Real RealFirst() { return -DBL_MAX; }
inline Standard_Integer RealFirst10Exp() { return DBL_MIN_10_EXP; }
inline Standard_Real RealLast() { return DBL_MAX; }
inline Standard_Integer RealLast10Exp() { return DBL_MAX_10_EXP; }
inline Standard_Integer RealMantissa() { return DBL_MANT_DIG; }
inline Standard_Integer RealRadix() { return FLT_RADIX; }
inline Standard_Integer RealSize() { return BITS(Standard_Real); }
inline Standard_Real IntToReal(const Standard_Integer theValue) { return theValue; }
inline Standard_Real ATan(const Standard_Real theValue) { return __builtin_atan(theValue); }
inline Standard_Real Ceiling(const Standard_Real theValue) { return __builtin_ceil(theValue); }
inline Standard_Real Cos(const Standard_Real theValue) { return __builtin_cos(theValue); }
//! Gap to the next double away from zero; DBL_MIN for +-0 (see NextAfter), 0 for +-DBL_MAX, -inf for +-inf.
inline Standard_Real Epsilon(const Standard_Real theValue)
{
  if (theValue >= 0.0)
  {
    return NextAfter(theValue, RealLast()) - theValue;
  }
  return theValue - NextAfter(theValue, RealFirst());
}
inline Standard_Real Exp(const Standard_Real theValue) { return __builtin_exp(theValue); }
inline Standard_Real Floor(const Standard_Real theValue) { return __builtin_floor(theValue); }
//! The value truncated towards zero.
inline Standard_Real IntegerPart(const Standard_Real theValue)
{
  return theValue > 0 ? __builtin_floor(theValue) : __builtin_ceil(theValue);
}
inline Standard_Real Log10(const Standard_Real theValue) { return __builtin_log10(theValue); }
//! The larger value: the first on a tie, the second when they are unordered (a NaN on either side).
inline Standard_Real Max(const Standard_Real theA, const Standard_Real theB) { return theA >= theB ? theA : theB; }
//! The smaller value: the first on a tie, the second when they are unordered (a NaN on either side).
inline Standard_Real Min(const Standard_Real theA, const Standard_Real theB) { return theA <= theB ? theA : theB; }
inline Standard_Real Pow(const Standard_Real theValue, const Standard_Real theP)
{
  return __builtin_pow(theValue, theP);
}
//! The fractional part, as a non-negative value.
inline Standard_Real RealPart(const Standard_Real theValue) { return __builtin_fabs(IntegerPart(theValue) - theValue); }
//! Conversion to int, truncated towards zero and saturated at INT_MIN and INT_MAX; NaN gives INT_MIN.
inline Standard_Integer RealToInt(const Standard_Real theValue)
{
  // NaN has no integer value; INT_MIN is what the x86-64 conversion instruction gives for it, so
  // the result is OCCT's on that target without the undefined cast.
  if (theValue != theValue)
  {
    return INT_MIN;
  }
  return theValue < INT_MIN ? INT_MIN : theValue > INT_MAX ? INT_MAX : static_cast<Standard_Integer>(theValue);
}
//! Conversion to float, saturated at -FLT_MAX and FLT_MAX.
inline Standard_ShortReal RealToShortReal(const Standard_Real theValue)
{
  return theValue < -FLT_MAX ? -FLT_MAX : theValue > FLT_MAX ? FLT_MAX : static_cast<Standard_ShortReal>(theValue);
}
//! Rounds half away from zero.
inline Standard_Real Round(const Standard_Real theValue) { return IntegerPart(theValue + (theValue > 0 ? 0.5 : -0.5)); }
inline Standard_Real Sin(const Standard_Real theValue) { return __builtin_sin(theValue); }
inline Standard_Real ASinh(const Standard_Real theValue) { return __builtin_asinh(theValue); }
inline Standard_Real Square(const Standard_Real theValue) { return theValue * theValue; }
inline Standard_Real Tan(const Standard_Real theValue) { return __builtin_tan(theValue); }
inline Standard_Real Tanh(const Standard_Real theValue) { return __builtin_tanh(theValue); }

TKMATHLITE_NS_END

#endif
