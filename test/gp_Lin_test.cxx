// TKMath-lite unit tests: gp_Lin, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Lin.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "TestUlp.hxx"

namespace
{
//! A quarter turn is built from sin and cos of a rounded pi/2: coordinates meant to be 0 or 1 are off by
//! a few rounding errors of 1.
const double kQuarterTurnRoundOff = 4.0 * DBL_EPSILON;

//! The X axis through the origin.
gp_Lin xAxis() { return gp_Lin(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)); }
} // namespace

TEST(gp_Lin, DefaultIsTheZAxis)
{
  const gp_Lin aL;
  EXPECT_TRUE(tkml_test::sameCoords(aL.Location(), 0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Direction(), 0., 0., 1.));
}

TEST(gp_Lin, ConstructorsAndSetters)
{
  const gp_Ax1 anAxis(gp_Pnt(1., 2., 3.), gp_Dir(0., 1., 0.));
  gp_Lin aL(anAxis);
  EXPECT_TRUE(tkml_test::sameCoords(aL.Position().Location(), 1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Position().Direction(), 0., 1., 0.));
  aL.SetLocation(gp_Pnt(-1., 0., 4.));
  aL.SetDirection(gp_Dir(0., 0., -1.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Location(), -1., 0., 4.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Direction(), 0., 0., -1.));
  aL.SetPosition(anAxis);
  EXPECT_TRUE(tkml_test::sameCoords(aL.Location(), 1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Direction(), 0., 1., 0.));
}

TEST(gp_Lin, ReversedLeavesTheOriginalAlone)
{
  gp_Lin aL = xAxis();
  const gp_Lin aFlipped = aL.Reversed();
  EXPECT_TRUE(tkml_test::sameCoords(aFlipped.Direction(), -1., -0., -0.));
  EXPECT_TRUE(tkml_test::sameCoords(aL.Direction(), 1., 0., 0.));
  aL.Reverse();
  EXPECT_TRUE(tkml_test::sameCoords(aL.Direction(), -1., -0., -0.));
}

TEST(gp_Lin, DistanceToAPointIsTheLengthOfTheNormalPart)
{
  const gp_Lin aL = xAxis();
  EXPECT_EQ(4., aL.Distance(gp_Pnt(3., 4., 0.)));
  EXPECT_EQ(5., aL.Distance(gp_Pnt(-7., 3., 4.)));
  EXPECT_EQ(25., aL.SquareDistance(gp_Pnt(-7., 3., 4.)));
  EXPECT_EQ(0., aL.Distance(gp_Pnt(9., 0., 0.)));
  // Contains compares with <=: a point at exactly the tolerance is on the line.
  EXPECT_TRUE(aL.Contains(gp_Pnt(1., 0.5, 0.), 0.5));
  EXPECT_FALSE(aL.Contains(gp_Pnt(1., 0.5, 0.), std::nextafter(0.5, 0.)));
  EXPECT_FALSE(aL.Contains(gp_Pnt(1., std::numeric_limits<double>::quiet_NaN(), 0.), 1.));
}

TEST(gp_Lin, DistanceBetweenSkewLinesIsAlongTheCommonNormal)
{
  const gp_Lin aL = xAxis();
  const gp_Lin aSkew(gp_Pnt(5., -1., 2.), gp_Dir(0., 1., 0.));
  EXPECT_EQ(2., aL.Distance(aSkew));
  EXPECT_EQ(2., aSkew.Distance(aL));
  EXPECT_EQ(4., aL.SquareDistance(aSkew));
  // Intersecting lines are at distance 0.
  EXPECT_EQ(0., aL.Distance(gp_Lin(gp_Pnt(3., 0., 0.), gp_Dir(0., 0., 1.))));
}

TEST(gp_Lin, ParallelAndOppositeLinesUseThePointDistance)
{
  const gp_Lin aL = xAxis();
  EXPECT_EQ(5., aL.Distance(gp_Lin(gp_Pnt(7., 3., 4.), gp_Dir(1., 0., 0.))));
  EXPECT_EQ(5., aL.Distance(gp_Lin(gp_Pnt(7., 3., 4.), gp_Dir(-1., 0., 0.))));
  EXPECT_EQ(0., aL.Distance(aL));
  EXPECT_EQ(0., aL.Distance(aL.Reversed()));
}

TEST(gp_Lin, DistanceToALineWithANullDirectionThrows)
{
  // gp_Dir(1e300, 1, 0) overflows its modulus and stores (0, 0, 0): the angle is pi/2, the common
  // normal has no length.
  const gp_Lin aNull(gp_Pnt(0., 0., 0.), gp_Dir(1e300, 1., 0.));
  EXPECT_THROW(xAxis().Distance(aNull), Standard_ConstructionError);
}

TEST(gp_Lin, AngleIsBetweenTheDirections)
{
  const gp_Lin aL = xAxis();
  EXPECT_EQ(0., aL.Angle(aL));
  EXPECT_NEAR(M_PI_2, aL.Angle(gp_Lin(gp_Pnt(1., 1., 1.), gp_Dir(0., 1., 0.))), DBL_EPSILON);
  EXPECT_NEAR(M_PI, aL.Angle(aL.Reversed()), 2 * DBL_EPSILON);
}

TEST(gp_Lin, NormalGoesFromTheLineToThePoint)
{
  const gp_Lin aL = xAxis();
  const gp_Lin aNormal = aL.Normal(gp_Pnt(2., 3., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aNormal.Location(), 2., 3., 0.));
  EXPECT_EQ(0., aNormal.Direction().X()); // -0: the sign of a zero is not the point here
  EXPECT_EQ(1., aNormal.Direction().Y());
  EXPECT_EQ(0., aNormal.Direction().Z());
  // On the line there is no single normal; at the line's origin the offset itself is null.
  EXPECT_THROW(aL.Normal(gp_Pnt(4., 0., 0.)), Standard_ConstructionError);
  EXPECT_THROW(aL.Normal(gp_Pnt(0., 0., 0.)), Standard_ConstructionError);
}

TEST(gp_Lin, Mirrors)
{
  const gp_Lin aL(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.));
  const gp_Lin aThroughPoint = aL.Mirrored(gp_Pnt(0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aThroughPoint.Location(), -1., -2., -3.));
  EXPECT_TRUE(tkml_test::sameCoords(aThroughPoint.Direction(), -0., -0., -1.));

  const gp_Lin aInPlane = aL.Mirrored(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_TRUE(tkml_test::sameCoords(aInPlane.Location(), 1., 2., -3.));
  EXPECT_EQ(-1., aInPlane.Direction().Z());

  // A half-turn about the Z axis keeps a line parallel to it and moves it to the other side.
  const gp_Lin anAboutAxis = aL.Mirrored(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-1., anAboutAxis.Location().X());
  EXPECT_EQ(-2., anAboutAxis.Location().Y());
  EXPECT_EQ(3., anAboutAxis.Location().Z());
  EXPECT_EQ(1., anAboutAxis.Direction().Z());

  gp_Lin aCopy = aL;
  aCopy.Mirror(gp_Pnt(0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), -1., -2., -3.));
  aCopy = aL;
  aCopy.Mirror(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-1., aCopy.Location().X());
  aCopy = aL;
  aCopy.Mirror(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-3., aCopy.Location().Z());
}

TEST(gp_Lin, RigidMotionsAndScaling)
{
  const gp_Lin aL(gp_Pnt(1., 0., 0.), gp_Dir(1., 0., 0.));
  const gp_Lin aTurned = aL.Rotated(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), M_PI_2);
  EXPECT_NEAR(0., aTurned.Location().X(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., aTurned.Location().Y(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., aTurned.Direction().Y(), kQuarterTurnRoundOff);

  const gp_Lin aScaled = aL.Scaled(gp_Pnt(0., 0., 0.), -2.);
  EXPECT_EQ(-2., aScaled.Location().X());
  EXPECT_EQ(0., aScaled.Location().Y());
  EXPECT_EQ(-1., aScaled.Direction().X()); // a negative factor flips the direction

  const gp_Lin aMoved = aL.Translated(gp_Vec(0., 1., 2.));
  EXPECT_TRUE(tkml_test::sameCoords(aMoved.Location(), 1., 1., 2.));
  const gp_Lin aMovedByPoints = aL.Translated(gp_Pnt(1., 1., 1.), gp_Pnt(2., 3., 4.));
  EXPECT_TRUE(tkml_test::sameCoords(aMovedByPoints.Location(), 2., 2., 3.));

  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(0., 0., 5.));
  const gp_Lin aTransformed = aL.Transformed(aT);
  EXPECT_TRUE(tkml_test::sameCoords(aTransformed.Location(), 1., 0., 5.));
  EXPECT_TRUE(tkml_test::sameCoords(aTransformed.Direction(), 1., 0., 0.));

  gp_Lin aCopy = aL;
  aCopy.Translate(gp_Pnt(1., 1., 1.), gp_Pnt(2., 3., 4.));
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), 2., 2., 3.));
  aCopy.Translate(gp_Vec(-2., -2., -3.));
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), 0., 0., 0.));
  aCopy.Scale(gp_Pnt(1., 0., 0.), 3.);
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), -2., 0., 0.));
  aCopy.Transform(aT);
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), -2., 0., 5.));
  aCopy.Rotate(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)), M_PI);
  EXPECT_NEAR(-5., aCopy.Location().Z(), 8 * kQuarterTurnRoundOff);
}
