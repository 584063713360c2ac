// TKMath-lite unit tests: gp_Lin2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Lin2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

//! A quarter turn goes through sin and cos of a rounded pi/2: a coordinate meant to be 0 is about 6e-17.
const double kQuarterTurnRoundOff = 4.0 * DBL_EPSILON;

//! The X axis through the origin.
gp_Lin2d xAxis() { return gp_Lin2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)); }
} // namespace

TEST(gp_Lin2d, DefaultIsTheXAxis)
{
  const gp_Lin2d aL;
  EXPECT_TRUE(samePair(aL.Location(), 0.0, 0.0));
  EXPECT_TRUE(samePair(aL.Direction(), 1.0, 0.0));
}

TEST(gp_Lin2d, FromTheImplicitEquation)
{
  // y - 2 = 0: the foot of the origin's normal is (0, 2), the direction (-B, A) = (-1, 0).
  const gp_Lin2d aHorizontal(0.0, 1.0, -2.0);
  EXPECT_TRUE(samePair(aHorizontal.Location(), 0.0, 2.0));
  EXPECT_TRUE(samePair(aHorizontal.Direction(), -1.0, 0.0));
  // 3x + 4y + 5 = 0: the foot is -5 / 25 * (3, 4), each product divided once by 25.
  const gp_Lin2d aSlanted(3.0, 4.0, 5.0);
  EXPECT_TRUE(samePair(aSlanted.Location(), (-3.0 * 5.0) / 25.0, (-4.0 * 5.0) / 25.0));
  EXPECT_TRUE(samePair(aSlanted.Direction(), -4.0 / 5.0, 3.0 / 5.0));
}

TEST(gp_Lin2d, ImplicitEquationNeedsANormal)
{
  EXPECT_THROW(gp_Lin2d(0.0, 0.0, 1.0), Standard_ConstructionError);
  // The squared normal is subnormal, below gp::Resolution() = DBL_MIN.
  EXPECT_THROW(gp_Lin2d(1e-160, 0.0, 1.0), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Lin2d(1e-150, 0.0, 1.0));
  // An overflowing normal is not refused: the location becomes NaN, the direction is (-0, 0).
  const gp_Lin2d aHuge(1e200, 0.0, 1e200);
  EXPECT_TRUE(std::isnan(aHuge.Location().X()));
  EXPECT_TRUE(samePair(aHuge.Direction(), -0.0, 0.0));
  // A NaN coefficient passes the check.
  EXPECT_NO_THROW(gp_Lin2d(std::nan(""), 1.0, 0.0));
}

TEST(gp_Lin2d, CoefficientsDescribeTheLine)
{
  double anA = 0.0, aB = 0.0, aC = 0.0;
  gp_Lin2d(gp_Pnt2d(0.0, 2.0), gp_Dir2d(1.0, 0.0)).Coefficients(anA, aB, aC);
  EXPECT_EQ(0.0, anA);
  EXPECT_EQ(-1.0, aB);
  EXPECT_EQ(2.0, aC); // -y + 2 = 0
  // Back from 3x + 4y + 5 = 0: the normalised equation, 0.6x + 0.8y + 1 = 0.
  gp_Lin2d(3.0, 4.0, 5.0).Coefficients(anA, aB, aC);
  EXPECT_EQ(3.0 / 5.0, anA);
  EXPECT_EQ(4.0 / 5.0, aB);
  EXPECT_NEAR(1.0, aC, 2.0 * DBL_EPSILON);
}

TEST(gp_Lin2d, DistanceToPoints)
{
  const gp_Lin2d aL = xAxis();
  EXPECT_EQ(4.0, aL.Distance(gp_Pnt2d(3.0, -4.0)));
  EXPECT_EQ(16.0, aL.SquareDistance(gp_Pnt2d(3.0, -4.0)));
  EXPECT_EQ(0.0, aL.Distance(gp_Pnt2d(-7.0, 0.0)));
  EXPECT_TRUE(aL.Contains(gp_Pnt2d(5.0, 0.5), 0.5));
  EXPECT_FALSE(aL.Contains(gp_Pnt2d(5.0, 0.5), 0.25));
  EXPECT_FALSE(aL.Contains(gp_Pnt2d(5.0, std::nan("")), 1.0));
}

TEST(gp_Lin2d, DistanceBetweenLinesOnlyWhenParallel)
{
  const gp_Lin2d aL = xAxis();
  const gp_Lin2d aParallel(gp_Pnt2d(5.0, 2.0), gp_Dir2d(1.0, 0.0));
  const gp_Lin2d anOpposite(gp_Pnt2d(5.0, -3.0), gp_Dir2d(-1.0, 0.0));
  const gp_Lin2d aCrossing(gp_Pnt2d(5.0, 2.0), gp_Dir2d(1.0, 1.0));
  EXPECT_EQ(2.0, aL.Distance(aParallel));
  EXPECT_EQ(4.0, aL.SquareDistance(aParallel));
  EXPECT_EQ(3.0, aL.Distance(anOpposite));
  EXPECT_EQ(0.0, aL.Distance(aCrossing));
  EXPECT_EQ(0.0, aL.SquareDistance(aCrossing));
  EXPECT_NEAR(M_PI_4, aL.Angle(aCrossing), DBL_EPSILON);
}

TEST(gp_Lin2d, NormalThroughAPoint)
{
  const gp_Lin2d aNormal = xAxis().Normal(gp_Pnt2d(1.0, 1.0));
  EXPECT_TRUE(samePair(aNormal.Location(), 1.0, 1.0));
  EXPECT_TRUE(samePair(aNormal.Direction(), -0.0, 1.0));
  // A line can hold the null direction (0, 0) that gp_Dir2d(1e300, 1e300) gives; its normal cannot.
  const gp_Lin2d aNull(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1e300, 1e300));
  EXPECT_THROW(aNull.Normal(gp_Pnt2d(0.0, 0.0)), Standard_ConstructionError);
}

TEST(gp_Lin2d, MirrorsAndMoves)
{
  gp_Lin2d aL(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0));
  const gp_Lin2d aPointMirror = aL.Mirrored(gp_Pnt2d(0.0, 0.0));
  EXPECT_TRUE(samePair(aPointMirror.Location(), -1.0, -2.0));
  EXPECT_TRUE(samePair(aPointMirror.Direction(), -1.0, -0.0));
  const gp_Lin2d aLineMirror = aL.Mirrored(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_EQ(-2.0, aLineMirror.Location().Y());
  EXPECT_EQ(1.0, aLineMirror.Direction().X());
  // Mirrored through its own location, handed on by reference: the point is negated before it is read as
  // the centre, so it ends at (-c) + 2 (-c) = -3c (OCCT 7.6.3 does the same); the direction flips.
  aL.Mirror(aL.Location());
  EXPECT_TRUE(samePair(aL.Location(), -3.0, -6.0));
  EXPECT_EQ(-1.0, aL.Direction().X());

  const gp_Lin2d aTurned = xAxis().Rotated(gp_Pnt2d(0.0, 0.0), M_PI_2);
  EXPECT_TRUE(nearPair(aTurned.Direction(), 0.0, 1.0, kQuarterTurnRoundOff));
  const gp_Lin2d aScaled = gp_Lin2d(gp_Pnt2d(1.0, 1.0), gp_Dir2d(1.0, 0.0)).Scaled(gp_Pnt2d(0.0, 0.0), -2.0);
  EXPECT_TRUE(samePair(aScaled.Location(), -2.0, -2.0));
  EXPECT_EQ(-1.0, aScaled.Direction().X());
  const gp_Lin2d aMoved = xAxis().Translated(gp_Pnt2d(1.0, 1.0), gp_Pnt2d(4.0, 5.0));
  EXPECT_TRUE(samePair(aMoved.Location(), 3.0, 4.0));
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(3.0, 4.0));
  EXPECT_TRUE(samePair(xAxis().Transformed(aT).Location(), 3.0, 4.0));
  EXPECT_TRUE(samePair(xAxis().Reversed().Direction(), -1.0, -0.0));
}
