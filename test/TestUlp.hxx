// TKMath-lite unit tests: bit-exact double assertions with readable failure messages.
#ifndef TKMathLite_TestUlp_hxx
#define TKMathLite_TestUlp_hxx

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace tkml_test
{
//! "0x1.921fb54442d18p+0" style.
inline std::string hex(double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

//! The 64 bits of the double, as stored.
inline std::uint64_t bits(double theValue)
{
  std::uint64_t aBits = 0;
  std::memcpy(&aBits, &theValue, sizeof(aBits));
  return aBits;
}

//! Units in the last place between two doubles (-0 and +0 are one apart); 0 for two NaNs.
inline std::uint64_t ulps(double theA, double theB)
{
  if (std::isnan(theA) || std::isnan(theB))
  {
    return (std::isnan(theA) && std::isnan(theB)) ? 0 : UINT64_MAX;
  }
  const auto anOrdered = [](double theValue)
  {
    std::uint64_t aBits = 0;
    std::memcpy(&aBits, &theValue, sizeof(aBits));
    return (aBits >> 63) != 0 ? -static_cast<std::int64_t>(aBits & 0x7fffffffffffffffULL) - 1
                              : static_cast<std::int64_t>(aBits);
  };
  const std::int64_t aA = anOrdered(theA), aB = anOrdered(theB);
  return aA > aB ? static_cast<std::uint64_t>(aA - aB) : static_cast<std::uint64_t>(aB - aA);
}

//! "expected 0x1p+0, got 0x1.0000000000001p+0, 1 ulp" ("NaN vs number" in place of the distance), for the
//! failure messages of tolerance checks.
inline std::string describe(double theExpected, double theActual)
{
  const std::uint64_t aDistance = ulps(theExpected, theActual);
  return "expected " + hex(theExpected) + ", got " + hex(theActual) + ", " +
         (aDistance == UINT64_MAX ? std::string("NaN vs number") : std::to_string(aDistance) + " ulp");
}

//! Success when the two doubles are the same bits (any NaN matches any NaN).
inline testing::AssertionResult sameBits(double theExpected, double theActual)
{
  const std::uint64_t aDistance = ulps(theExpected, theActual);
  if (aDistance == 0 && std::signbit(theExpected) == std::signbit(theActual))
  {
    return testing::AssertionSuccess();
  }
  if (std::isnan(theExpected) && std::isnan(theActual))
  {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "expected " << hex(theExpected) << ", got " << hex(theActual) << ", "
                                     << (aDistance == UINT64_MAX ? std::string("NaN vs number")
                                                                 : std::to_string(aDistance) + " ulp");
}

//! Success when the two doubles are the same 64 bits. Stricter than sameBits for NaN only: two NaNs must also
//! agree in sign and payload.
inline testing::AssertionResult identicalBits(double theExpected, double theActual)
{
  if (bits(theExpected) == bits(theActual))
  {
    return testing::AssertionSuccess();
  }
  if (std::isnan(theExpected) && std::isnan(theActual))
  {
    char aBuffer[96];
    std::snprintf(aBuffer, sizeof(aBuffer), "expected NaN 0x%016llx, got NaN 0x%016llx",
                  static_cast<unsigned long long>(bits(theExpected)), static_cast<unsigned long long>(bits(theActual)));
    return testing::AssertionFailure() << aBuffer;
  }
  return testing::AssertionFailure() << describe(theExpected, theActual);
}

//! Success when the two doubles are at most theMaxUlps apart.
inline testing::AssertionResult withinUlps(double theExpected, double theActual, std::uint64_t theMaxUlps)
{
  const std::uint64_t aDistance = ulps(theExpected, theActual);
  if (aDistance <= theMaxUlps)
  {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "expected " << hex(theExpected) << ", got " << hex(theActual) << ", "
                                     << aDistance << " ulp (allowed " << theMaxUlps << ")";
}

//! Success when the three coordinates of theValue (anything with Coord(1..3)) are the given bits.
template <class TheCoords>
testing::AssertionResult sameCoords(const TheCoords& theValue, double theX, double theY, double theZ)
{
  const double anExpected[3] = {theX, theY, theZ};
  for (int i = 0; i < 3; ++i)
  {
    const testing::AssertionResult aResult = sameBits(anExpected[i], theValue.Coord(i + 1));
    if (!aResult)
    {
      return testing::AssertionFailure() << "coordinate " << (i + 1) << ": " << aResult.message();
    }
  }
  return testing::AssertionSuccess();
}
} // namespace tkml_test

//! Bit-exact equality of two doubles, with hex values and the ULP distance on failure.
#define EXPECT_SAME_BITS(theExpected, theActual) EXPECT_TRUE(::tkml_test::sameBits((theExpected), (theActual)))

//! The same 64 bits, NaN sign and payload included, with hex values and the ULP distance on failure.
#define EXPECT_IDENTICAL_BITS(theExpected, theActual)                                                                  \
  EXPECT_TRUE(::tkml_test::identicalBits((theExpected), (theActual)))

#endif
