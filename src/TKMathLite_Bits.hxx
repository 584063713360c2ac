// TKMath-lite internal: the bits of a double and distances in units in the last place.
//
// One helper for the library (src/), the unit tests (test/TestUlp.hxx) and the comparison harness
// (compare/harness/): none of them keeps a copy of its own. Not installed, not part of the API. Plain C++11
// and no project header, so that the side-neutral harness can include it; outside the library namespace, and
// the same text wherever it is compiled.
#ifndef TKMathLite_TKMathLite_Bits_hxx
#define TKMathLite_TKMathLite_Bits_hxx

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace TKMathLite_Bits
{
//! The 64 bits of a double, as stored (sign, exponent, mantissa).
inline std::uint64_t BitsOf(const double theValue)
{
  std::uint64_t aBits = 0;
  std::memcpy(&aBits, &theValue, sizeof(aBits));
  return aBits;
}

//! The double whose 64 bits are theBits (any pattern, NaN payloads included).
inline double RealOfBits(const std::uint64_t theBits)
{
  double aValue = 0.0;
  std::memcpy(&aValue, &theBits, sizeof(aValue));
  return aValue;
}

//! True for a NaN of any sign and payload (by the bits, so that no compiler option can fold it away).
inline bool IsNaNBits(const double theValue)
{
  const std::uint64_t kExponentMask = 0x7ff0000000000000ULL;
  const std::uint64_t kMantissaMask = 0x000fffffffffffffULL;
  const std::uint64_t aBits = BitsOf(theValue);
  return (aBits & kExponentMask) == kExponentMask && (aBits & kMantissaMask) != 0;
}

//! The same 64 bits, or two NaNs (any sign, any payload): the comparison suite's notion of "identical".
inline bool SameBitsOrBothNaN(const double theA, const double theB)
{
  return BitsOf(theA) == BitsOf(theB) || (IsNaNBits(theA) && IsNaNBits(theB));
}

//! Units in the last place between two doubles: the count of doubles stepped over going from one to the
//! other, -0 and +0 one apart. 0 for two NaNs; UINT64_MAX for a NaN against a number.
inline std::uint64_t UlpDistance(const double theA, const double theB)
{
  const bool isNaNA = IsNaNBits(theA);
  const bool isNaNB = IsNaNBits(theB);
  if (isNaNA || isNaNB)
  {
    return (isNaNA && isNaNB) ? 0 : UINT64_MAX;
  }
  // Lay the doubles on one line of integers, neighbours next to each other: negatives below -0, which sits
  // one below +0.
  const std::uint64_t kSignBit = 0x8000000000000000ULL;
  const std::uint64_t aBitsA = BitsOf(theA);
  const std::uint64_t aBitsB = BitsOf(theB);
  const std::int64_t anOrderA =
      (aBitsA & kSignBit) != 0 ? -static_cast<std::int64_t>(aBitsA & ~kSignBit) - 1 : static_cast<std::int64_t>(aBitsA);
  const std::int64_t anOrderB =
      (aBitsB & kSignBit) != 0 ? -static_cast<std::int64_t>(aBitsB & ~kSignBit) - 1 : static_cast<std::int64_t>(aBitsB);
  return anOrderA > anOrderB ? static_cast<std::uint64_t>(anOrderA) - static_cast<std::uint64_t>(anOrderB)
                             : static_cast<std::uint64_t>(anOrderB) - static_cast<std::uint64_t>(anOrderA);
}

//! The exact value in C's hexadecimal form, "0x1.921fb54442d18p+0" ("%a"); "nan", "-inf", ... for the others.
inline std::string HexText(const double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

//! "expected 0x1p+0, got 0x1.0000000000001p+0, 1 ulp" ("NaN vs number" in place of the distance).
inline std::string DescribeDifference(const double theExpected, const double theActual)
{
  const std::uint64_t aDistance = UlpDistance(theExpected, theActual);
  return "expected " + HexText(theExpected) + ", got " + HexText(theActual) + ", " +
         (aDistance == UINT64_MAX ? std::string("NaN vs number") : std::to_string(aDistance) + " ulp");
}
} // namespace TKMathLite_Bits

#endif
