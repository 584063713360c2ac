// TKMath-lite unit tests: gp_Elips, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Elips.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "TestUlp.hxx"

namespace
{
//! A quarter turn is built from sin and cos of a rounded pi/2: coordinates meant to be 0 or 1 are off by
//! a few rounding errors of 1.
const double kQuarterTurnRoundOff = 4.0 * DBL_EPSILON;

//! The 5-by-3 ellipse in the XY plane, centred at the origin: c = 4, e = 0.8.
gp_Elips ellipse53() { return gp_Elips(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), 5., 3.); }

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

TEST(gp_Elips, DefaultIsAPlaceholder)
{
  const gp_Elips anE;
  EXPECT_EQ(DBL_MAX, anE.MajorRadius());
  EXPECT_EQ(DBL_MIN, anE.MinorRadius());
  EXPECT_TRUE(equalCoords(anE.Axis().Direction(), 0., 0., 1.));
}

TEST(gp_Elips, RadiiMustBeOrderedAndNonNegative)
{
  const gp_Ax2 aFrame;
  EXPECT_THROW(gp_Elips(aFrame, 3., 5.), Standard_ConstructionError);
  EXPECT_THROW(gp_Elips(aFrame, 3., -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Elips(aFrame, 3., 3.)); // a circle
  EXPECT_NO_THROW(gp_Elips(aFrame, 3., 0.)); // a segment
  gp_Elips anE = ellipse53();
  EXPECT_THROW(anE.SetMajorRadius(2.), Standard_ConstructionError);
  EXPECT_THROW(anE.SetMinorRadius(6.), Standard_ConstructionError);
  EXPECT_THROW(anE.SetMinorRadius(-1.), Standard_ConstructionError);
  EXPECT_EQ(5., anE.MajorRadius());
  EXPECT_EQ(3., anE.MinorRadius());
  anE.SetMajorRadius(3.);
  anE.SetMinorRadius(1.);
  EXPECT_EQ(3., anE.MajorRadius());
  EXPECT_EQ(1., anE.MinorRadius());
}

TEST(gp_Elips, FociEccentricityAndParameter)
{
  const gp_Elips anE = ellipse53();
  EXPECT_EQ(M_PI * 5. * 3., anE.Area());
  EXPECT_EQ(8., anE.Focal());
  EXPECT_EQ(0.8, anE.Eccentricity());
  EXPECT_EQ(9. / 5., anE.Parameter());
  EXPECT_TRUE(tkml_test::sameCoords(anE.Focus1(), 4., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(anE.Focus2(), -4., 0., 0.));
  // The directrices are at a / e = 6.25 on either side, along Y.
  const gp_Ax1 aD1 = anE.Directrix1();
  EXPECT_EQ(6.25, aD1.Location().X());
  EXPECT_TRUE(equalCoords(aD1.Direction(), 0., 1., 0.));
  EXPECT_EQ(-6.25, anE.Directrix2().Location().X());
  EXPECT_TRUE(equalCoords(anE.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(anE.YAxis().Direction(), 0., 1., 0.));
}

TEST(gp_Elips, ACircleHasNoDirectrix)
{
  const gp_Elips aCircle(gp_Ax2(), 2., 2.);
  EXPECT_EQ(0., aCircle.Eccentricity());
  EXPECT_THROW(aCircle.Directrix1(), Standard_ConstructionError);
  EXPECT_THROW(aCircle.Directrix2(), Standard_ConstructionError);
  // A null major radius: eccentricity and parameter are defined as 0.
  const gp_Elips aPoint(gp_Ax2(), 0., 0.);
  EXPECT_EQ(0., aPoint.Eccentricity());
  EXPECT_EQ(0., aPoint.Parameter());
}

TEST(gp_Elips, SettersMirrorsAndMotions)
{
  gp_Elips anE = ellipse53();
  anE.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(anE.Location(), 1., 2., 3.));
  anE.SetAxis(gp_Ax1(gp_Pnt(1., 2., 3.), gp_Dir(0., 1., 0.)));
  EXPECT_TRUE(equalCoords(anE.Axis().Direction(), 0., 1., 0.));
  anE.SetPosition(gp_Ax2());
  EXPECT_TRUE(tkml_test::sameCoords(anE.Position().Location(), 0., 0., 0.));

  const gp_Elips aMirrored = ellipse53().Translated(gp_Vec(0., 0., 2.)).Mirrored(gp_Pnt(0., 0., 0.));
  EXPECT_EQ(-2., aMirrored.Location().Z());
  EXPECT_EQ(5., aMirrored.MajorRadius());
  // In its own plane X and Y stay, and the right-handed frame rebuilds N = X x Y: N stays too.
  EXPECT_EQ(1., ellipse53().Mirrored(gp_Ax2()).Axis().Direction().Z());
  EXPECT_EQ(-1., ellipse53().Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Axis().Direction().Z());
  gp_Elips aCopy = ellipse53();
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());

  const gp_Elips aScaled = ellipse53().Scaled(gp_Pnt(), -2.);
  EXPECT_EQ(10., aScaled.MajorRadius());
  EXPECT_EQ(6., aScaled.MinorRadius());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(2.5, ellipse53().Transformed(aT).MajorRadius());
  EXPECT_EQ(1.5, ellipse53().Transformed(aT).MinorRadius());
  aCopy = ellipse53();
  aCopy.Scale(gp_Pnt(), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(5., aCopy.MajorRadius());
  aCopy.Rotate(gp_Ax1(), M_PI_2); // X was turned round by the negative scale of aT
  EXPECT_NEAR(-1., aCopy.Position().XDirection().Y(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., ellipse53().Rotated(gp_Ax1(), M_PI_2).Position().XDirection().Y(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), 1., 1., 0.));
  EXPECT_EQ(1., ellipse53().Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
