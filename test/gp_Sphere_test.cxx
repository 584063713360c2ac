// TKMath-lite unit tests: gp_Sphere, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Sphere.hxx>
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

//! The sphere of radius 2 centred at (1, 2, 3).
gp_Sphere sphere2() { return gp_Sphere(gp_Ax3(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.)), 2.); }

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

TEST(gp_Sphere, DefaultIsAPlaceholder) { EXPECT_EQ(DBL_MAX, gp_Sphere().Radius()); }

TEST(gp_Sphere, RadiusMustNotBeNegative)
{
  EXPECT_THROW(gp_Sphere(gp_Ax3(), -1.), Standard_ConstructionError);
  gp_Sphere aS = sphere2();
  EXPECT_THROW(aS.SetRadius(-1.), Standard_ConstructionError);
  aS.SetRadius(0.);
  EXPECT_EQ(0., aS.Radius());
}

TEST(gp_Sphere, AreaAndVolume)
{
  const gp_Sphere aS = sphere2();
  EXPECT_EQ(4.0 * M_PI * 2. * 2., aS.Area());
  EXPECT_EQ((4.0 * M_PI * 2. * 2. * 2.) / 3.0, aS.Volume());
}

TEST(gp_Sphere, Coefficients)
{
  // (x - 1)^2 + (y - 2)^2 + (z - 3)^2 - 4 = 0: C = -(centre), D = 14 - 4.
  double a1, a2, a3, b1, b2, b3, c1, c2, c3, d;
  sphere2().Coefficients(a1, a2, a3, b1, b2, b3, c1, c2, c3, d);
  EXPECT_EQ(1., a1);
  EXPECT_EQ(1., a2);
  EXPECT_EQ(1., a3);
  EXPECT_EQ(0., b1);
  EXPECT_EQ(0., b2);
  EXPECT_EQ(0., b3);
  EXPECT_EQ(-1., c1);
  EXPECT_EQ(-2., c2);
  EXPECT_EQ(-3., c3);
  EXPECT_EQ(10., d);
  // A tilted frame gives the same sphere: the equation is that of the same surface, up to rounding.
  gp_Sphere(gp_Ax3(gp_Pnt(1., 2., 3.), gp_Dir(1., 1., 1.)), 2.).Coefficients(a1, a2, a3, b1, b2, b3, c1, c2, c3, d);
  EXPECT_NEAR(1., a1, 4 * DBL_EPSILON);
  EXPECT_NEAR(0., b1, 4 * DBL_EPSILON);
  EXPECT_NEAR(-3., c3, 16 * DBL_EPSILON);
  EXPECT_NEAR(10., d, 64 * DBL_EPSILON);
}

TEST(gp_Sphere, ReversalsSettersMirrorsAndMotions)
{
  gp_Sphere aS = sphere2();
  aS.UReverse();
  EXPECT_FALSE(aS.Direct());
  aS.VReverse();
  EXPECT_TRUE(aS.Direct());
  EXPECT_EQ(-1., aS.Position().Direction().Z());
  aS.SetLocation(gp_Pnt(0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aS.Location(), 0., 0., 0.));
  aS.SetPosition(gp_Ax3());
  EXPECT_TRUE(equalCoords(aS.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aS.YAxis().Direction(), 0., 1., 0.));

  const gp_Sphere aBase = sphere2();
  EXPECT_EQ(-1., aBase.Mirrored(gp_Pnt(0., 0., 0.)).Location().X());
  EXPECT_EQ(-3., aBase.Mirrored(gp_Ax2()).Location().Z());
  EXPECT_EQ(-2., aBase.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Location().Y());
  gp_Sphere aCopy = aBase;
  aCopy.Mirror(gp_Pnt(0., 0., 0.));
  EXPECT_EQ(-1., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(1., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(-1., aCopy.Location().X());
  EXPECT_EQ(2., aCopy.Radius());

  EXPECT_EQ(4., aBase.Scaled(gp_Pnt(), -2.).Radius());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(1., aBase.Transformed(aT).Radius());
  aCopy = aBase;
  aCopy.Scale(gp_Pnt(1., 2., 3.), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(2., aCopy.Radius());
  EXPECT_NEAR(-1., aBase.Rotated(gp_Ax1(), M_PI_2).Location().X() / 2., kQuarterTurnRoundOff);
  aCopy = aBase;
  aCopy.Rotate(gp_Ax1(), M_PI);
  EXPECT_NEAR(-1., aCopy.Location().X(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_NEAR(-1., aCopy.Location().Y(), 2 * kQuarterTurnRoundOff);
  EXPECT_EQ(2., aBase.Translated(gp_Vec(1., 0., 0.)).Location().X());
  EXPECT_EQ(3., aBase.Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
