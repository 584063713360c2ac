// TKMath-lite unit tests: gp_XY, from first principles (no OCCT).
#include "gp_Mat2d.hxx"
#include "gp_XY.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

using tkml_test::samePair;
} // namespace

TEST(gp_XY, ConstructorsAndAccessors)
{
  EXPECT_TRUE(samePair(gp_XY(), 0.0, 0.0));
  gp_XY aP(1.5, -2.0);
  EXPECT_TRUE(samePair(aP, 1.5, -2.0));
  aP.SetCoord(2, 7.0);
  aP.SetX(-0.0);
  EXPECT_TRUE(samePair(aP, -0.0, 7.0));
  aP.SetCoord(3.0, 4.0);
  aP.SetY(5.0);
  EXPECT_EQ(3.0, aP.Coord(1));
  EXPECT_EQ(5.0, aP.Coord(2));
  aP.ChangeCoord(1) = 8.0;
  double aX = 0.0, aY = 0.0;
  aP.Coord(aX, aY);
  EXPECT_EQ(8.0, aX);
  EXPECT_EQ(5.0, aY);
}

TEST(gp_XY, IndexOutsideOneTwoThrows)
{
  gp_XY aP(1.0, 2.0);
  for (const int anIndex : {0, 3, -1, INT_MIN, INT_MAX})
  {
    EXPECT_THROW(aP.Coord(anIndex), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aP.SetCoord(anIndex, 0.0), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aP.ChangeCoord(anIndex), Standard_OutOfRange) << anIndex;
  }
  EXPECT_TRUE(samePair(aP, 1.0, 2.0));
}

TEST(gp_XY, ModulusOfPythagoreanPair)
{
  const gp_XY aP(3.0, -4.0);
  EXPECT_EQ(25.0, aP.SquareModulus());
  EXPECT_EQ(5.0, aP.Modulus());
  // No scaling: the squares overflow, the length is inf.
  EXPECT_EQ(kInf, gp_XY(1e200, 0.0).Modulus());
}

TEST(gp_XY, IsEqualIsInclusiveAndLetsNaNPass)
{
  const gp_XY aP(1.0, 2.0);
  EXPECT_TRUE(aP.IsEqual(gp_XY(1.5, 2.5), 0.5));
  EXPECT_FALSE(aP.IsEqual(gp_XY(1.5, 2.5), 0.25));
  EXPECT_TRUE(aP.IsEqual(aP, 0.0));
  EXPECT_FALSE(aP.IsEqual(gp_XY(1.0, 2.5), 0.25));
  EXPECT_TRUE(aP.IsEqual(gp_XY(kNaN, 2.0), 0.0));
  EXPECT_TRUE(aP.IsEqual(gp_XY(100.0, -100.0), kNaN));
}

TEST(gp_XY, CrossAndDotProducts)
{
  const gp_XY aA(2.0, 3.0);
  const gp_XY aB(5.0, 7.0);
  EXPECT_EQ(2.0 * 7.0 - 3.0 * 5.0, aA.Crossed(aB));
  EXPECT_EQ(-1.0, aA ^ aB);
  EXPECT_EQ(1.0, aA.CrossMagnitude(aB));
  EXPECT_EQ(1.0, aA.CrossSquareMagnitude(aB));
  EXPECT_EQ(31.0, aA.Dot(aB));
  EXPECT_EQ(31.0, aA * aB);
  // Parallel pairs: an exact zero, unsigned by CrossMagnitude.
  EXPECT_SAME_BITS(0.0, aA.CrossMagnitude(aA.Multiplied(-2.0)));
}

TEST(gp_XY, ArithmeticInPlaceAndByValue)
{
  gp_XY aP(1.0, 2.0);
  aP.Add(gp_XY(1.0, 1.0));
  aP += gp_XY(0.5, 0.5);
  EXPECT_TRUE(samePair(aP, 2.5, 3.5));
  aP.Subtract(gp_XY(0.5, 0.5));
  aP -= gp_XY(1.0, 1.0);
  EXPECT_TRUE(samePair(aP, 1.0, 2.0));
  aP.Multiply(4.0);
  aP *= 0.5;
  EXPECT_TRUE(samePair(aP, 2.0, 4.0));
  aP.Multiply(gp_XY(3.0, -1.0));
  aP *= gp_XY(1.0, 0.5);
  EXPECT_TRUE(samePair(aP, 6.0, -2.0));
  aP.Divide(2.0);
  aP /= -1.0;
  EXPECT_TRUE(samePair(aP, -3.0, 1.0));
  EXPECT_TRUE(samePair(aP.Added(gp_XY(1.0, 1.0)), -2.0, 2.0));
  EXPECT_TRUE(samePair(aP + gp_XY(1.0, 1.0), -2.0, 2.0));
  EXPECT_TRUE(samePair(aP.Subtracted(gp_XY(1.0, 1.0)), -4.0, 0.0));
  EXPECT_TRUE(samePair(aP - gp_XY(1.0, 1.0), -4.0, 0.0));
  EXPECT_TRUE(samePair(aP.Multiplied(2.0), -6.0, 2.0));
  EXPECT_TRUE(samePair(aP * 2.0, -6.0, 2.0));
  EXPECT_TRUE(samePair(2.0 * aP, -6.0, 2.0));
  EXPECT_TRUE(samePair(aP.Multiplied(gp_XY(2.0, 3.0)), -6.0, 3.0));
  EXPECT_TRUE(samePair(aP.Divided(2.0), -1.5, 0.5));
  EXPECT_TRUE(samePair(aP / 2.0, -1.5, 0.5));
  // No check on division: a null divisor gives inf and NaN.
  const gp_XY aQuot = gp_XY(1.0, 0.0).Divided(0.0);
  EXPECT_EQ(kInf, aQuot.X());
  EXPECT_TRUE(std::isnan(aQuot.Y()));
}

TEST(gp_XY, ReverseFlipsTheSignOfZero)
{
  gp_XY aP(0.0, -2.0);
  aP.Reverse();
  EXPECT_TRUE(samePair(aP, -0.0, 2.0));
  EXPECT_TRUE(samePair(aP.Reversed(), 0.0, -2.0));
  EXPECT_TRUE(samePair(-aP, 0.0, -2.0));
}

TEST(gp_XY, MatrixProducts)
{
  gp_Mat2d aM;
  aM.SetRows(gp_XY(1.0, 2.0), gp_XY(3.0, 4.0));
  const gp_XY aP(5.0, 6.0);
  EXPECT_TRUE(samePair(aP.Multiplied(aM), 17.0, 39.0));
  EXPECT_TRUE(samePair(aP * aM, 17.0, 39.0));
  EXPECT_TRUE(samePair(aM * aP, 17.0, 39.0));
  gp_XY aQ = aP;
  aQ.Multiply(aM);
  EXPECT_TRUE(samePair(aQ, 17.0, 39.0));
  aQ = aP;
  aQ *= aM;
  EXPECT_TRUE(samePair(aQ, 17.0, 39.0));
}

TEST(gp_XY, NormalizeChecksTheLength)
{
  gp_XY aP(3.0, 4.0);
  aP.Normalize();
  EXPECT_TRUE(samePair(aP, 0.6, 0.8));
  EXPECT_TRUE(samePair(gp_XY(0.0, -2.0).Normalized(), 0.0, -1.0));
  EXPECT_THROW(gp_XY(0.0, 0.0).Normalized(), Standard_ConstructionError);
  gp_XY aNull(-0.0, 0.0);
  EXPECT_THROW(aNull.Normalize(), Standard_ConstructionError);
  EXPECT_TRUE(samePair(aNull, -0.0, 0.0));
  // Squares that underflow: the length is 0, as for a null vector.
  EXPECT_THROW(gp_XY(1e-170, 0.0).Normalized(), Standard_ConstructionError);
  // DBL_MIN itself is not above the resolution.
  EXPECT_THROW(gp_XY(DBL_MIN, 0.0).Normalized(), Standard_ConstructionError);
  // A NaN length passes the test.
  EXPECT_TRUE(std::isnan(gp_XY(kNaN, 1.0).Normalized().Y()));
}

TEST(gp_XY, LinearForms)
{
  gp_XY aP;
  aP.SetLinearForm(2.0, gp_XY(1.0, 2.0), 3.0, gp_XY(-1.0, 1.0));
  EXPECT_TRUE(samePair(aP, -1.0, 7.0));
  aP.SetLinearForm(2.0, gp_XY(1.0, 2.0), 3.0, gp_XY(-1.0, 1.0), gp_XY(0.5, 0.5));
  EXPECT_TRUE(samePair(aP, -0.5, 7.5));
  aP.SetLinearForm(-1.0, gp_XY(1.0, 2.0), gp_XY(4.0, 4.0));
  EXPECT_TRUE(samePair(aP, 3.0, 2.0));
  aP.SetLinearForm(gp_XY(1.0, 2.0), gp_XY(4.0, 4.0));
  EXPECT_TRUE(samePair(aP, 5.0, 6.0));
  // Left to right: (1e16 + 1) - 1e16 loses the 1.
  aP.SetLinearForm(1.0, gp_XY(1e16, 0.0), 1.0, gp_XY(1.0, 0.0), gp_XY(-1e16, 0.0));
  EXPECT_TRUE(samePair(aP, 0.0, 0.0));
}
