// TKMath-lite unit tests: Precision, from its definitions.
#include <Precision.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace
{
std::uint64_t bitsOf(double theValue)
{
  std::uint64_t aBits = 0;
  std::memcpy(&aBits, &theValue, sizeof(aBits));
  return aBits;
}

//! Exact comparison, printing both values in hex on failure.
::testing::AssertionResult sameBits(double theExpected, double theActual)
{
  if (bitsOf(theExpected) == bitsOf(theActual))
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "expected " << std::hexfloat << theExpected << ", got " << theActual;
}
} // namespace

TEST(Precision, BaseTolerances)
{
  EXPECT_TRUE(sameBits(1e-12, Precision::Angular()));
  EXPECT_TRUE(sameBits(1e-7, Precision::Confusion()));
  EXPECT_TRUE(sameBits(2e100, Precision::Infinite()));
}

TEST(Precision, DerivedTolerancesAreProductsNotLiterals)
{
  // 1e-7 * 1e-7 rounds to one ulp below the literal 1e-14.
  EXPECT_TRUE(sameBits(0x1.6849b86a12b9ap-47, Precision::SquareConfusion()));
  EXPECT_TRUE(sameBits(std::nextafter(1e-14, 0.0), Precision::SquareConfusion()));
  EXPECT_TRUE(sameBits(1e-7 * 0.01, Precision::Intersection()));
  EXPECT_TRUE(sameBits(1e-7 * 10.0, Precision::Approximation()));
}

TEST(Precision, ParametricDividesBySpeed)
{
  EXPECT_TRUE(sameBits(0.25, Precision::Parametric(1.0, 4.0)));
  EXPECT_TRUE(sameBits(0.01, Precision::Parametric(1.0)));
  EXPECT_TRUE(sameBits(1e-7 / 100.0, Precision::PConfusion()));
  // The default parametric confusion is one ulp below Intersection(), computed another way.
  EXPECT_TRUE(sameBits(0x1.12e0be826d694p-30, Precision::PConfusion()));
  EXPECT_TRUE(sameBits(std::nextafter(Precision::Intersection(), 0.0), Precision::PConfusion()));
  EXPECT_TRUE(sameBits(Precision::PConfusion() * Precision::PConfusion(), Precision::SquarePConfusion()));
  EXPECT_TRUE(sameBits(1e-7 / 2.0, Precision::PConfusion(2.0)));
  EXPECT_TRUE(sameBits(Precision::Intersection() / 2.0, Precision::PIntersection(2.0)));
  EXPECT_TRUE(sameBits(Precision::Approximation() / 2.0, Precision::PApproximation(2.0)));
  EXPECT_TRUE(sameBits(Precision::Intersection() / 100.0, Precision::PIntersection()));
  EXPECT_TRUE(sameBits(Precision::Approximation() / 100.0, Precision::PApproximation()));
  EXPECT_TRUE(std::isinf(Precision::PConfusion(0.0)));
}

TEST(Precision, InfinityTestsAtTheThreshold)
{
  // Half of Infinite() is exactly the literal 1e100.
  EXPECT_TRUE(sameBits(1e100, 0.5 * Precision::Infinite()));
  EXPECT_TRUE(Precision::IsInfinite(1e100));
  EXPECT_TRUE(Precision::IsInfinite(-1e100));
  EXPECT_FALSE(Precision::IsInfinite(std::nextafter(1e100, 0.0)));
  EXPECT_TRUE(Precision::IsPositiveInfinite(1e100));
  EXPECT_FALSE(Precision::IsPositiveInfinite(-1e100));
  EXPECT_TRUE(Precision::IsNegativeInfinite(-1e100));
  EXPECT_FALSE(Precision::IsNegativeInfinite(1e100));
  EXPECT_TRUE(Precision::IsInfinite(std::numeric_limits<double>::infinity()));
  const double aNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Precision::IsInfinite(aNaN));
  EXPECT_FALSE(Precision::IsPositiveInfinite(aNaN));
  EXPECT_FALSE(Precision::IsNegativeInfinite(aNaN));
}
