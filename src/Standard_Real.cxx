// TKMath-lite: the checked math helpers on Standard_Real.
//
// These are compiled into the library, so their checks are always on, whatever No_Exception
// macros the user defines. Every result comes from the same glibc function OCCT calls; only the
// argument checks and the boundary values around them are ours to reproduce.

#include "Standard_Real.hxx"

#include <cmath>
#include <cstdint>

#include "Standard_Integer.hxx"
#include "Standard_NullValue.hxx"
#include "Standard_NumericError.hxx"
#include "Standard_RangeError.hxx"
#include "TKMathLite_Bits.hxx"
#include "TKMathLite_Checked.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! Largest |x| for which Sinh and Cosh return a result: about ln(DBL_MAX) + ln(2), where both
//! functions pass DBL_MAX, as the exact double the library compares against (found by bisection).
//! At this very value glibc already rounds the result to infinity, which is returned without an
//! exception; one step above, the call throws.
const Standard_Real kHyperbolicArgLimit = 0x1.633ce8fb9f87ep+9;

//! Coefficients of the polynomial p(t) in ACosApprox: acos(1 - t) ~ p(t) / sqrt(2 t) on (0, 1].
//! A low-order fit, off by up to about 2e-2 radian at t = 1. Written as the exact doubles the
//! library's output pins down: changing any one of them by a single ulp changes the result's bits
//! on part of a 3-million-point sweep of (-1, 1). kApproxCoef0 makes p(0) slightly negative, so the
//! approximation dips below zero just under 1 and grows like -1/sqrt(t) there.
const Standard_Real kApproxCoef0 = -0x1.e5d1f3add1892p-18;
const Standard_Real kApproxCoef1 = 0x1.00098eaa6ea96p+1;
const Standard_Real kApproxCoef2 = 0x1.4fb05d34b9305p-3;
const Standard_Real kApproxCoef3 = 0x1.86623273d3128p-5;
const Standard_Real kApproxCoef4 = -0x1.698692451b4d5p-8;
const Standard_Real kApproxCoef5 = -0x1.eec34e12f8533p-7;

//! The polynomial part of ACosApprox, for a distance t from the end of the range.
Standard_Real approxArcFromEnd(const Standard_Real theT)
{
  const Standard_Real aPoly =
      kApproxCoef0 +
      theT *
          (kApproxCoef1 + theT * (kApproxCoef2 + theT * (kApproxCoef3 + theT * (kApproxCoef4 + theT * kApproxCoef5))));
  return aPoly / std::sqrt(2.0 * theT);
}

} // namespace

// The throws of the hot helpers (ATan2, Sqrt, ACos, ASin) live in these out-of-line functions, so
// that what remains of each helper is a comparison and a libm call (TKMathLite_Checked.hxx): small
// enough to be inlined into the library's members.
#if defined(__GNUC__)
#define TKMATHLITE_COLD __attribute__((noinline, cold))
#else
#define TKMATHLITE_COLD
#endif

[[noreturn]] TKMATHLITE_COLD void TKMathLite_Checked::RaiseNullValue() { throw Standard_NullValue(); }

[[noreturn]] TKMATHLITE_COLD void TKMathLite_Checked::RaiseRangeError() { throw Standard_RangeError(); }

[[noreturn]] TKMATHLITE_COLD void TKMathLite_Checked::RaiseNumericError(const char* theMessage)
{
  throw Standard_NumericError(theMessage);
}

Standard_Integer HashCode(const Standard_Real theReal, const Standard_Integer theUpperBound)
{
  if (theUpperBound < 1)
  {
    throw Standard_RangeError("Try to apply HashCode method with negative or null argument.");
  }
  // Fold the two 32-bit halves together, then hash that as an integer (the sign bit drops out there).
  const std::uint64_t aBits = TKMathLite_Bits::BitsOf(theReal);
  const std::uint32_t aFolded = static_cast<std::uint32_t>(aBits) ^ static_cast<std::uint32_t>(aBits >> 32);
  return HashCode(static_cast<Standard_Integer>(aFolded), theUpperBound);
}

Standard_Real ACos(const Standard_Real theValue) { return TKMathLite_Checked::ACos(theValue); }

Standard_Real ACosApprox(const Standard_Real theValue)
{
  // The formula is for the positive half; the negative half mirrors it through pi/2. At and beyond
  // +-1 (where the distance t is below DBL_MIN) the result is 0, also at -1 and below.
  if (theValue < 0.0)
  {
    const Standard_Real aT = 1.0 + theValue;
    if (aT < RealSmall())
    {
      return 0.0;
    }
    return M_PI - approxArcFromEnd(aT);
  }
  const Standard_Real aT = 1.0 - theValue;
  if (aT < RealSmall())
  {
    return 0.0;
  }
  return approxArcFromEnd(aT);
}

Standard_Real ASin(const Standard_Real theValue) { return TKMathLite_Checked::ASin(theValue); }

Standard_Real ATan2(const Standard_Real theY, const Standard_Real theX)
{
  return TKMathLite_Checked::ATan2(theY, theX);
}

Standard_Real NextAfter(const Standard_Real theX, const Standard_Real theY)
{
  // Not C's nextafter: zero (either sign) always steps to DBL_MIN, skipping the denormals, and a
  // NaN direction steps towards zero. Elsewhere it moves one step along the bit pattern.
  if (theX == 0.0)
  {
    return RealSmall();
  }
  if (theX == theY)
  {
    return theX;
  }
  const Standard_Boolean isAwayFromZero = theX > 0.0 ? (theY > theX) : (theY < theX);
  const std::uint64_t aBits = TKMathLite_Bits::BitsOf(theX);
  return TKMathLite_Bits::RealOfBits(isAwayFromZero ? aBits + 1 : aBits - 1);
}

Standard_Real Sign(const Standard_Real theA, const Standard_Real theB)
{
  return theB >= 0.0 ? std::fabs(theA) : -std::fabs(theA);
}

Standard_Real ATanh(const Standard_Real theValue)
{
  if (theValue >= 1.0 || theValue <= -1.0)
  {
    throw Standard_NumericError("Illegal argument in ATanh");
  }
  return std::atanh(theValue);
}

Standard_Real ACosh(const Standard_Real theValue)
{
  if (theValue < 1.0)
  {
    throw Standard_NumericError("Illegal argument in ACosh");
  }
  return std::acosh(theValue);
}

Standard_Real Sinh(const Standard_Real theValue)
{
  if (std::fabs(theValue) > kHyperbolicArgLimit)
  {
    throw Standard_NumericError("Result of Sinh exceeds the maximum value Standard_Real");
  }
  return std::sinh(theValue);
}

Standard_Real Cosh(const Standard_Real theValue)
{
  if (std::fabs(theValue) > kHyperbolicArgLimit)
  {
    throw Standard_NumericError("Result of Cosh exceeds the maximum value Standard_Real");
  }
  return std::cosh(theValue);
}

Standard_Real Log(const Standard_Real theValue)
{
  if (theValue <= 0.0)
  {
    throw Standard_NumericError("Illegal argument in Log");
  }
  return std::log(theValue);
}

Standard_Real Sqrt(const Standard_Real theValue) { return TKMathLite_Checked::Sqrt(theValue); }

TKMATHLITE_NS_END
