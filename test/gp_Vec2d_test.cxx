// TKMath-lite unit tests: gp_Vec2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "gp_VectorWithNullMagnitude.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Rounded sines, cosines and unit directions: a result meant to be 0 or a small integer is off by a few units
//! of 2^-53 times its scale.
const double kRoundOff = 8.0 * DBL_EPSILON;
} // namespace

TEST(gp_Vec2d, ConstructorsAndAccessors)
{
  EXPECT_TRUE(samePair(gp_Vec2d(), 0.0, 0.0));
  EXPECT_TRUE(samePair(gp_Vec2d(gp_XY(1.0, -2.0)), 1.0, -2.0));
  EXPECT_TRUE(samePair(gp_Vec2d(3.0, 4.0), 3.0, 4.0));
  EXPECT_TRUE(samePair(gp_Vec2d(gp_Dir2d(3.0, 4.0)), 0.6, 0.8));
  EXPECT_TRUE(samePair(gp_Vec2d(gp_Pnt2d(1.0, 1.0), gp_Pnt2d(4.0, -1.0)), 3.0, -2.0));
  gp_Vec2d aV(1.0, 2.0);
  aV.SetCoord(2, 5.0);
  aV.SetX(-1.0);
  EXPECT_TRUE(samePair(aV, -1.0, 5.0));
  aV.SetCoord(7.0, 8.0);
  aV.SetY(9.0);
  EXPECT_EQ(7.0, aV.Coord(1));
  EXPECT_EQ(9.0, aV.Coord(2));
  aV.SetXY(gp_XY(0.5, 0.25));
  double aX = 0.0, aY = 0.0;
  aV.Coord(aX, aY);
  EXPECT_EQ(0.5, aX);
  EXPECT_EQ(0.25, aV.XY().Y());
  EXPECT_THROW(aV.Coord(3), Standard_OutOfRange);
  EXPECT_THROW(aV.SetCoord(0, 1.0), Standard_OutOfRange);
}

TEST(gp_Vec2d, AngleTakesEachBranch)
{
  const gp_Vec2d anX(2.0, 0.0);
  // |cos| < 0.70710678118655: acos, signed by the sine.
  EXPECT_TRUE(tkml_test::sameBits(std::acos(0.0), anX.Angle(gp_Vec2d(0.0, 3.0))));
  EXPECT_TRUE(tkml_test::sameBits(-std::acos(0.0), anX.Angle(gp_Vec2d(0.0, -3.0))));
  // cos > 0 beyond the limit: asin of the sine.
  EXPECT_TRUE(tkml_test::sameBits(std::asin(0.6), anX.Angle(gp_Vec2d(4.0, 3.0))));
  EXPECT_TRUE(tkml_test::sameBits(std::asin(-0.6), anX.Angle(gp_Vec2d(4.0, -3.0))));
  // cos < 0: pi - asin above the axis, -pi - asin on and below it.
  EXPECT_TRUE(tkml_test::sameBits(M_PI - std::asin(0.6), anX.Angle(gp_Vec2d(-4.0, 3.0))));
  EXPECT_TRUE(tkml_test::sameBits(-M_PI - std::asin(-0.6), anX.Angle(gp_Vec2d(-4.0, -3.0))));
  // Antiparallel: the sine is +0, not above 0, so the result is -pi.
  EXPECT_TRUE(tkml_test::sameBits(-M_PI, anX.Angle(gp_Vec2d(-1.0, 0.0))));
  // Parallel: 0.
  EXPECT_TRUE(tkml_test::sameBits(0.0, anX.Angle(gp_Vec2d(5.0, 0.0))));
}

TEST(gp_Vec2d, AngleOfANullVectorThrows)
{
  const gp_Vec2d aV(1.0, 0.0);
  EXPECT_THROW(aV.Angle(gp_Vec2d(0.0, 0.0)), gp_VectorWithNullMagnitude);
  EXPECT_THROW(gp_Vec2d(-0.0, 0.0).Angle(aV), gp_VectorWithNullMagnitude);
  // squares underflow: the length is 0
  EXPECT_THROW(aV.Angle(gp_Vec2d(1e-170, 0.0)), gp_VectorWithNullMagnitude);
  // a NaN length passes the test, and a NaN cosine takes the asin branches
  EXPECT_TRUE(std::isnan(aV.Angle(gp_Vec2d(kNaN, 1.0))));
}

TEST(gp_Vec2d, ParallelNormalOpposite)
{
  const gp_Vec2d aV(1.0, 1.0);
  EXPECT_TRUE(aV.IsParallel(gp_Vec2d(-2.0, -2.0), 1e-12));
  EXPECT_TRUE(aV.IsOpposite(gp_Vec2d(-2.0, -2.0), 1e-12));
  EXPECT_FALSE(aV.IsOpposite(gp_Vec2d(2.0, 2.0), 1e-12));
  EXPECT_TRUE(aV.IsNormal(gp_Vec2d(-1.0, 1.0), 1e-12));
  EXPECT_FALSE(aV.IsNormal(gp_Vec2d(1.0, 0.0), 0.5));
  // IsNormal is !(gap > tolerance): a NaN tolerance accepts.
  EXPECT_TRUE(aV.IsNormal(gp_Vec2d(1.0, 0.0), kNaN));
  EXPECT_THROW(aV.IsParallel(gp_Vec2d(), 1.0), gp_VectorWithNullMagnitude);
}

TEST(gp_Vec2d, IsEqualComputesTheAngleOnlyAboveTheTolerance)
{
  const gp_Vec2d aV(3.0, 4.0);
  EXPECT_TRUE(aV.IsEqual(gp_Vec2d(3.0, 4.0), 0.0, 0.0));
  EXPECT_FALSE(aV.IsEqual(gp_Vec2d(4.0, 3.0), 1e-9, 1e-9));
  EXPECT_TRUE(aV.IsEqual(gp_Vec2d(4.0, 3.0), 1e-9, 1.0));
  // Both lengths within the linear tolerance: no angle, a null vector is fine.
  EXPECT_TRUE(aV.IsEqual(gp_Vec2d(0.0, 0.0), 10.0, 0.0));
  // A negative linear tolerance makes every length "above" it: the angle of the null vector throws.
  EXPECT_THROW(aV.IsEqual(gp_Vec2d(0.0, 0.0), -1.0, 0.0), gp_VectorWithNullMagnitude);
}

TEST(gp_Vec2d, Arithmetic)
{
  gp_Vec2d aV(1.0, 2.0);
  aV.Add(gp_Vec2d(1.0, 1.0));
  aV += gp_Vec2d(1.0, 1.0);
  aV.Subtract(gp_Vec2d(0.5, 0.5));
  aV -= gp_Vec2d(0.5, 0.5);
  aV.Multiply(2.0);
  aV *= 0.5;
  aV.Divide(2.0);
  aV /= 0.5;
  EXPECT_TRUE(samePair(aV, 2.0, 3.0));
  EXPECT_TRUE(samePair(aV.Added(gp_Vec2d(1.0, 1.0)), 3.0, 4.0));
  EXPECT_TRUE(samePair(aV + gp_Vec2d(1.0, 1.0), 3.0, 4.0));
  EXPECT_TRUE(samePair(aV.Subtracted(gp_Vec2d(1.0, 1.0)), 1.0, 2.0));
  EXPECT_TRUE(samePair(aV - gp_Vec2d(1.0, 1.0), 1.0, 2.0));
  EXPECT_TRUE(samePair(aV.Multiplied(2.0), 4.0, 6.0));
  EXPECT_TRUE(samePair(aV * 2.0, 4.0, 6.0));
  EXPECT_TRUE(samePair(2.0 * aV, 4.0, 6.0));
  EXPECT_TRUE(samePair(aV.Divided(2.0), 1.0, 1.5));
  EXPECT_TRUE(samePair(aV / 2.0, 1.0, 1.5));
  EXPECT_TRUE(samePair(aV.Scaled(-1.0), -2.0, -3.0));
  EXPECT_TRUE(samePair(-aV, -2.0, -3.0));
  EXPECT_TRUE(samePair(aV.Reversed(), -2.0, -3.0));
  aV.Scale(2.0);
  aV.Reverse();
  EXPECT_TRUE(samePair(aV, -4.0, -6.0));
  EXPECT_EQ(52.0, aV.SquareMagnitude());
  EXPECT_EQ(5.0, gp_Vec2d(3.0, 4.0).Magnitude());
  EXPECT_EQ(-2.0, aV.Crossed(gp_Vec2d(1.0, 2.0)));
  EXPECT_EQ(aV.Crossed(gp_Vec2d(1.0, 2.0)), aV ^ gp_Vec2d(1.0, 2.0));
  EXPECT_EQ(2.0, aV.CrossMagnitude(gp_Vec2d(1.0, 2.0)));
  EXPECT_EQ(4.0, aV.CrossSquareMagnitude(gp_Vec2d(1.0, 2.0)));
  EXPECT_EQ(-16.0, aV.Dot(gp_Vec2d(1.0, 2.0)));
  EXPECT_EQ(-16.0, aV * gp_Vec2d(1.0, 2.0));
}

TEST(gp_Vec2d, GetNormalIsAClockwiseQuarterTurn)
{
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).GetNormal(), 2.0, -1.0));
  // (-1) * +0 is -0.
  EXPECT_TRUE(samePair(gp_Vec2d(0.0, 1.0).GetNormal(), 1.0, -0.0));
}

TEST(gp_Vec2d, NormalizeChecksTheLength)
{
  gp_Vec2d aV(3.0, -4.0);
  aV.Normalize();
  EXPECT_TRUE(samePair(aV, 0.6, -0.8));
  EXPECT_TRUE(samePair(gp_Vec2d(0.0, 2.0).Normalized(), 0.0, 1.0));
  EXPECT_THROW(gp_Vec2d(0.0, 0.0).Normalized(), Standard_ConstructionError);
  gp_Vec2d aNull(DBL_MIN, 0.0);
  EXPECT_THROW(aNull.Normalize(), Standard_ConstructionError);
}

TEST(gp_Vec2d, LinearForms)
{
  gp_Vec2d aV;
  aV.SetLinearForm(2.0, gp_Vec2d(1.0, 0.0), 3.0, gp_Vec2d(0.0, 1.0), gp_Vec2d(1.0, 1.0));
  EXPECT_TRUE(samePair(aV, 3.0, 4.0));
  aV.SetLinearForm(2.0, gp_Vec2d(1.0, 0.0), 3.0, gp_Vec2d(0.0, 1.0));
  EXPECT_TRUE(samePair(aV, 2.0, 3.0));
  aV.SetLinearForm(-1.0, gp_Vec2d(1.0, 0.0), gp_Vec2d(0.0, 1.0));
  EXPECT_TRUE(samePair(aV, -1.0, 1.0));
  aV.SetLinearForm(gp_Vec2d(1.0, 0.0), gp_Vec2d(0.0, 1.0));
  EXPECT_TRUE(samePair(aV, 1.0, 1.0));
}

TEST(gp_Vec2d, MirrorInAVectorIgnoresTheOldCoordinates)
{
  // Mirror(V) reflects V itself in its own line, so the result is V (up to rounding), whatever this was.
  gp_Vec2d aV(5.0, -7.0);
  aV.Mirror(gp_Vec2d(3.0, 4.0));
  EXPECT_TRUE(nearPair(aV, 3.0, 4.0, 4.0 * kRoundOff));
  // A null mirror vector leaves this unchanged.
  aV.Mirror(gp_Vec2d(0.0, 0.0));
  EXPECT_TRUE(nearPair(aV, 3.0, 4.0, 4.0 * kRoundOff));
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).Mirrored(gp_Vec2d(0.0, -2.0)), 0.0, -2.0));
}

TEST(gp_Vec2d, MirrorInAnAxisReflects)
{
  // The line y = x swaps the coordinates.
  const gp_Ax2d aDiagonal(gp_Pnt2d(5.0, 5.0), gp_Dir2d(1.0, 1.0));
  EXPECT_TRUE(nearPair(gp_Vec2d(2.0, 0.0).Mirrored(aDiagonal), 0.0, 2.0, 2.0 * kRoundOff));
  gp_Vec2d aV(1.0, 3.0);
  aV.Mirror(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aV, 1.0, -3.0));
}

TEST(gp_Vec2d, RotateByQuarterTurns)
{
  EXPECT_TRUE(nearPair(gp_Vec2d(1.0, 0.0).Rotated(M_PI_2), 0.0, 1.0, kRoundOff));
  gp_Vec2d aV(1.0, 2.0);
  aV.Rotate(M_PI);
  EXPECT_TRUE(nearPair(aV, -1.0, -2.0, 2.0 * kRoundOff));
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).Rotated(0.0), 1.0, 2.0));
}

TEST(gp_Vec2d, TransformUsesTheLinearPartOnly)
{
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(10.0, 10.0));
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).Transformed(aT), 1.0, 2.0));
  aT.SetMirror(gp_Pnt2d(4.0, 4.0));
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).Transformed(aT), -1.0, -2.0));
  aT.SetScale(gp_Pnt2d(4.0, 4.0), 3.0);
  gp_Vec2d aV(1.0, 2.0);
  aV.Transform(aT);
  EXPECT_TRUE(samePair(aV, 3.0, 6.0));
  aT.SetMirror(gp_Ax2d(gp_Pnt2d(0.0, 1.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(gp_Vec2d(1.0, 2.0).Transformed(aT), 1.0, -2.0));
}
