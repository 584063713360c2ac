// TKMath-lite unit tests: gp_Circ, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Dir.hxx>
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

//! The circle of radius 2 around the Z axis, in the XY plane.
gp_Circ unitFrameCircle() { return gp_Circ(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), 2.); }

//! Success when the coordinates of theValue equal (x, y, z) as numbers: a zero of either sign matches 0.
template <class Coords>
testing::AssertionResult equalCoords(const Coords& theValue, double theX, double theY, double theZ)
{
  if (theValue.X() == theX && theValue.Y() == theY && theValue.Z() == theZ)
  {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "(" << theValue.X() << ", " << theValue.Y() << ", " << theValue.Z()
                                     << ") instead of (" << theX << ", " << theY << ", " << theZ << ")";
}
} // namespace

TEST(gp_Circ, DefaultHasTheLargestRadius)
{
  const gp_Circ aC;
  EXPECT_EQ(DBL_MAX, aC.Radius());
  EXPECT_TRUE(tkml_test::sameCoords(aC.Location(), 0., 0., 0.));
  EXPECT_TRUE(equalCoords(aC.Axis().Direction(), 0., 0., 1.));
}

TEST(gp_Circ, RadiusMustNotBeNegative)
{
  const gp_Ax2 aFrame;
  EXPECT_THROW(gp_Circ(aFrame, -1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Circ(aFrame, -DBL_MIN), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Circ(aFrame, 0.));
  EXPECT_NO_THROW(gp_Circ(aFrame, -0.)); // -0 < 0 is false
  EXPECT_NO_THROW(gp_Circ(aFrame, std::numeric_limits<double>::quiet_NaN()));
  gp_Circ aC(aFrame, 1.);
  EXPECT_THROW(aC.SetRadius(-1.), Standard_ConstructionError);
  EXPECT_EQ(1., aC.Radius());
  aC.SetRadius(3.);
  EXPECT_EQ(3., aC.Radius());
}

TEST(gp_Circ, MeasuresFollowTheRadius)
{
  const gp_Circ aC = unitFrameCircle();
  EXPECT_EQ(M_PI * 2. * 2., aC.Area());
  EXPECT_EQ(2. * M_PI * 2., aC.Length());
}

TEST(gp_Circ, DistanceIsToTheCurve)
{
  const gp_Circ aC = unitFrameCircle();
  EXPECT_EQ(1., aC.Distance(gp_Pnt(3., 0., 0.)));
  EXPECT_EQ(1., aC.Distance(gp_Pnt(0., 1., 0.)));
  EXPECT_EQ(2., aC.Distance(gp_Pnt(0., 0., 0.))); // the centre is a radius away from every point
  EXPECT_EQ(5., aC.SquareDistance(gp_Pnt(0., -2., 1.).Translated(gp_Vec(0., -1., 1.))));
  EXPECT_TRUE(aC.Contains(gp_Pnt(0., 2.5, 0.), 0.5));
  EXPECT_FALSE(aC.Contains(gp_Pnt(0., 2.5, 0.), std::nextafter(0.5, 0.)));
}

TEST(gp_Circ, SettersAndAxes)
{
  gp_Circ aC = unitFrameCircle();
  aC.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aC.Location(), 1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aC.XAxis().Location(), 1., 2., 3.));
  EXPECT_TRUE(equalCoords(aC.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aC.YAxis().Direction(), 0., 1., 0.));
  aC.SetAxis(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 1., 0.)));
  EXPECT_TRUE(equalCoords(aC.Axis().Direction(), 0., 1., 0.));
  EXPECT_EQ(0., aC.Position().XDirection().Dot(aC.Axis().Direction()));
  const gp_Ax2 aFrame(gp_Pnt(5., 5., 5.), gp_Dir(1., 0., 0.));
  aC.SetPosition(aFrame);
  EXPECT_TRUE(tkml_test::sameCoords(aC.Position().Location(), 5., 5., 5.));
  EXPECT_EQ(2., aC.Radius());
}

TEST(gp_Circ, MirrorsKeepTheRadius)
{
  const gp_Circ aC(gp_Ax2(gp_Pnt(1., 0., 3.), gp_Dir(0., 0., 1.)), 2.);
  const gp_Circ aThroughPoint = aC.Mirrored(gp_Pnt(0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aThroughPoint.Location(), -1., 0., -3.));
  EXPECT_EQ(2., aThroughPoint.Radius());
  // In the XY plane: the centre comes below it; X and Y stay, and the right-handed frame rebuilds its
  // axis as X x Y, so the axis stays too.
  const gp_Circ aInPlane = aC.Mirrored(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-3., aInPlane.Location().Z());
  EXPECT_EQ(1., aInPlane.Axis().Direction().Z());
  const gp_Circ anAboutAxis = aC.Mirrored(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-1., anAboutAxis.Location().X());
  EXPECT_EQ(1., anAboutAxis.Axis().Direction().Z());

  gp_Circ aCopy = aC;
  aCopy.Mirror(gp_Pnt(0., 0., 0.));
  EXPECT_EQ(-3., aCopy.Location().Z());
  aCopy.Mirror(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(3., aCopy.Location().Z());
  aCopy.Mirror(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-3., aCopy.Location().Z());
  EXPECT_EQ(2., aCopy.Radius());
}

TEST(gp_Circ, ScalingAndTransformsTakeTheMagnitudeOfTheFactor)
{
  const gp_Circ aC = unitFrameCircle();
  const gp_Circ aScaled = aC.Scaled(gp_Pnt(1., 0., 0.), -3.);
  EXPECT_EQ(6., aScaled.Radius());
  EXPECT_EQ(4., aScaled.Location().X());
  EXPECT_EQ(-1., aScaled.Position().XDirection().X()); // a negative factor turns X and Y round
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(0., 0., 0.), -0.5);
  const gp_Circ aTransformed = aC.Transformed(aT);
  EXPECT_EQ(1., aTransformed.Radius());
  gp_Circ aCopy = aC;
  aCopy.Scale(gp_Pnt(0., 0., 0.), -2.);
  EXPECT_EQ(4., aCopy.Radius());
  aCopy.Transform(aT);
  EXPECT_EQ(2., aCopy.Radius());

  const gp_Circ aTurned = aC.Translated(gp_Vec(1., 0., 0.)).Rotated(gp_Ax1(), M_PI_2);
  EXPECT_NEAR(0., aTurned.Location().X(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., aTurned.Location().Y(), kQuarterTurnRoundOff);
  aCopy = aC;
  aCopy.Rotate(gp_Ax1(), M_PI_2);
  EXPECT_NEAR(1., aCopy.Position().XDirection().Y(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(0., 0., 2.));
  aCopy.Translate(gp_Pnt(0., 0., 0.), gp_Pnt(0., 0., 1.));
  EXPECT_EQ(3., aCopy.Location().Z());
  EXPECT_EQ(-1., aC.Translated(gp_Pnt(1., 1., 1.), gp_Pnt(1., 1., 0.)).Location().Z());
}
