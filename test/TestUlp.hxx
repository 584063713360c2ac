// TKMath-lite unit tests: bit-exact double assertions with readable failure messages.
#ifndef TKMathLite_TestUlp_hxx
#define TKMathLite_TestUlp_hxx

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "TKMathLite_Bits.hxx"

namespace tkml_test
{
//! "0x1.921fb54442d18p+0" style.
inline std::string hex(double theValue) { return TKMathLite_Bits::HexText(theValue); }

//! The 64 bits of the double, as stored.
inline std::uint64_t bits(double theValue) { return TKMathLite_Bits::BitsOf(theValue); }

//! Units in the last place between two doubles (-0 and +0 are one apart); 0 for two NaNs.
inline std::uint64_t ulps(double theA, double theB) { return TKMathLite_Bits::UlpDistance(theA, theB); }

//! "expected 0x1p+0, got 0x1.0000000000001p+0, 1 ulp" ("NaN vs number" in place of the distance), for the
//! failure messages of tolerance checks.
inline std::string describe(double theExpected, double theActual)
{
  return TKMathLite_Bits::DescribeDifference(theExpected, theActual);
}

//! Success when the two doubles are the same bits (any NaN matches any NaN).
inline testing::AssertionResult sameBits(double theExpected, double theActual)
{
  if (TKMathLite_Bits::SameBitsOrBothNaN(theExpected, theActual))
  {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << describe(theExpected, theActual);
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
//! Success when each component X, Y, Z, W of theActual is within theTol of theExpected's (a NaN component
//! fails), for anything with those four accessors (gp_Quaternion); the message shows both in hex.
template <class TheQuaternion>
testing::AssertionResult nearQuat(const TheQuaternion& theExpected, const TheQuaternion& theActual, double theTol)
{
  const double anExpected[4] = {theExpected.X(), theExpected.Y(), theExpected.Z(), theExpected.W()};
  const double anActual[4] = {theActual.X(), theActual.Y(), theActual.Z(), theActual.W()};
  for (int aC = 0; aC < 4; ++aC)
  {
    if (!(std::fabs(anActual[aC] - anExpected[aC]) <= theTol))
    {
      return testing::AssertionFailure() << "component "
                                         << "xyzw"[aC] << ": expected (" << hex(anExpected[0]) << ", "
                                         << hex(anExpected[1]) << ", " << hex(anExpected[2]) << ", "
                                         << hex(anExpected[3]) << "), got (" << hex(anActual[0]) << ", "
                                         << hex(anActual[1]) << ", " << hex(anActual[2]) << ", " << hex(anActual[3])
                                         << ") (tolerance " << hex(theTol) << ")";
    }
  }
  return testing::AssertionSuccess();
}
//! Success when the four components X, Y, Z, W are the same bits (the sign of zero included; any NaN matches
//! any NaN), for anything with those accessors (gp_Quaternion); the message names the first that differs.
template <class TheQuaternion>
testing::AssertionResult sameQuat(const TheQuaternion& theExpected, const TheQuaternion& theActual)
{
  const double anExpected[4] = {theExpected.X(), theExpected.Y(), theExpected.Z(), theExpected.W()};
  const double anActual[4] = {theActual.X(), theActual.Y(), theActual.Z(), theActual.W()};
  for (int aC = 0; aC < 4; ++aC)
  {
    const testing::AssertionResult aResult = sameBits(anExpected[aC], anActual[aC]);
    if (!aResult)
    {
      return testing::AssertionFailure() << "component "
                                         << "xyzw"[aC] << ": " << aResult.message();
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
