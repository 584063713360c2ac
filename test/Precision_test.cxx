// TKMath-lite unit tests: Precision, from its definitions.
#include <Precision.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cmath>
#include <limits>

TEST(Precision, BaseTolerances)
{
  EXPECT_SAME_BITS(1e-12, Precision::Angular());
  EXPECT_SAME_BITS(1e-7, Precision::Confusion());
  EXPECT_SAME_BITS(2e100, Precision::Infinite());
}

TEST(Precision, DerivedTolerancesAreProductsNotLiterals)
{
  // 1e-7 * 1e-7 rounds to one ulp below the literal 1e-14.
  EXPECT_SAME_BITS(0x1.6849b86a12b9ap-47, Precision::SquareConfusion());
  EXPECT_SAME_BITS(std::nextafter(1e-14, 0.0), Precision::SquareConfusion());
  EXPECT_SAME_BITS(1e-7 * 0.01, Precision::Intersection());
  EXPECT_SAME_BITS(1e-7 * 10.0, Precision::Approximation());
}

TEST(Precision, ParametricDividesBySpeed)
{
  EXPECT_SAME_BITS(0.25, Precision::Parametric(1.0, 4.0));
  EXPECT_SAME_BITS(0.01, Precision::Parametric(1.0));
  EXPECT_SAME_BITS(1e-7 / 100.0, Precision::PConfusion());
  // The default parametric confusion is one ulp below Intersection(), computed another way.
  EXPECT_SAME_BITS(0x1.12e0be826d694p-30, Precision::PConfusion());
  EXPECT_SAME_BITS(std::nextafter(Precision::Intersection(), 0.0), Precision::PConfusion());
  EXPECT_SAME_BITS(Precision::PConfusion() * Precision::PConfusion(), Precision::SquarePConfusion());
  EXPECT_SAME_BITS(1e-7 / 2.0, Precision::PConfusion(2.0));
  EXPECT_SAME_BITS(Precision::Intersection() / 2.0, Precision::PIntersection(2.0));
  EXPECT_SAME_BITS(Precision::Approximation() / 2.0, Precision::PApproximation(2.0));
  EXPECT_SAME_BITS(Precision::Intersection() / 100.0, Precision::PIntersection());
  EXPECT_SAME_BITS(Precision::Approximation() / 100.0, Precision::PApproximation());
  EXPECT_TRUE(std::isinf(Precision::PConfusion(0.0)));
}

TEST(Precision, InfinityTestsAtTheThreshold)
{
  // Half of Infinite() is exactly the literal 1e100.
  EXPECT_SAME_BITS(1e100, 0.5 * Precision::Infinite());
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
