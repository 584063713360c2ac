// TKMath-lite unit tests: gp_Cone, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cone.hxx>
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

//! The cone of semi-angle pi/4 and reference radius 1 around the Z axis: x^2 + y^2 = (1 + z)^2, apex at z = -1.
gp_Cone cone45() { return gp_Cone(gp_Ax3(), M_PI_4, 1.); }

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

TEST(gp_Cone, DefaultIsAPlaceholder)
{
  const gp_Cone aC;
  EXPECT_EQ(DBL_MAX, aC.RefRadius());
  EXPECT_EQ(M_PI * 0.25, aC.SemiAngle());
}

TEST(gp_Cone, SemiAngleMustStayInsideTheOpenRange)
{
  const gp_Ax3 aFrame;
  EXPECT_THROW(gp_Cone(aFrame, 0., 1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Cone(aFrame, DBL_MIN, 1.), Standard_ConstructionError); // at gp::Resolution() itself
  EXPECT_NO_THROW(gp_Cone(aFrame, 2. * DBL_MIN, 1.));
  EXPECT_THROW(gp_Cone(aFrame, M_PI_2, 1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Cone(aFrame, -M_PI_2, 1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Cone(aFrame, std::nextafter(M_PI_2, 0.), 1.)); // pi/2 - angle is one ulp, > DBL_MIN
  EXPECT_THROW(gp_Cone(aFrame, M_PI, 1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Cone(aFrame, -0.5, 1.));
  EXPECT_THROW(gp_Cone(aFrame, 0.5, -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Cone(aFrame, std::numeric_limits<double>::quiet_NaN(), 1.)); // NaN fails every test

  gp_Cone aC = cone45();
  EXPECT_THROW(aC.SetSemiAngle(0.), Standard_ConstructionError);
  EXPECT_THROW(aC.SetSemiAngle(-M_PI_2), Standard_ConstructionError);
  EXPECT_EQ(M_PI_4, aC.SemiAngle());
  aC.SetSemiAngle(-0.3);
  EXPECT_EQ(-0.3, aC.SemiAngle());
  EXPECT_THROW(aC.SetRadius(-1.), Standard_ConstructionError);
  aC.SetRadius(0.);
  EXPECT_EQ(0., aC.RefRadius());
}

TEST(gp_Cone, ApexAndReversal)
{
  gp_Cone aC(gp_Ax3(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.)), M_PI_4, 2.);
  // On the axis at -r / tan(semi-angle) from the origin; tan(pi/4) rounds just below 1.
  EXPECT_NEAR(1. - 2., aC.Apex().Z(), 4 * DBL_EPSILON);
  aC.VReverse();
  EXPECT_EQ(-M_PI_4, aC.SemiAngle());
  EXPECT_EQ(-1., aC.Axis().Direction().Z());
  EXPECT_NEAR(-1., aC.Apex().Z(), 4 * DBL_EPSILON); // same apex: both the axis and the angle turned
  EXPECT_FALSE(aC.Direct());
  aC.UReverse();
  EXPECT_TRUE(aC.Direct());
}

TEST(gp_Cone, CoefficientsOfTheStandardCone)
{
  double a1, a2, a3, b1, b2, b3, c1, c2, c3, d;
  cone45().Coefficients(a1, a2, a3, b1, b2, b3, c1, c2, c3, d);
  const double aK = std::tan(M_PI_4);
  // x^2 + y^2 - (k z)^2 - 2 k z - 1 = 0.
  EXPECT_EQ(1., a1);
  EXPECT_EQ(1., a2);
  EXPECT_EQ(-aK * aK, a3);
  EXPECT_EQ(0., b1);
  EXPECT_EQ(0., b2);
  EXPECT_EQ(0., b3);
  EXPECT_EQ(0., c1);
  EXPECT_EQ(0., c2);
  EXPECT_EQ(-aK, c3);
  EXPECT_EQ(-1., d);
}

TEST(gp_Cone, CoefficientsVanishOnTheSurface)
{
  const gp_Ax3 aFrame(gp_Pnt(1., -2., 3.), gp_Dir(1., 2., -1.));
  const double anAngle = 0.4, aRadius = 1.5;
  double a1, a2, a3, b1, b2, b3, c1, c2, c3, d;
  gp_Cone(aFrame, anAngle, aRadius).Coefficients(a1, a2, a3, b1, b2, b3, c1, c2, c3, d);
  const gp_Dir& aX = aFrame.XDirection();
  const gp_Dir& aY = aFrame.YDirection();
  const gp_Dir& aN = aFrame.Direction();
  for (int i = 0; i < 8; ++i)
  {
    const double anU = 0.7 * i, aV = -1. + 0.5 * i;
    const double aR = aRadius + aV * std::sin(anAngle);
    const double aH = aV * std::cos(anAngle);
    const double x = 1. + aR * (std::cos(anU) * aX.X() + std::sin(anU) * aY.X()) + aH * aN.X();
    const double y = -2. + aR * (std::cos(anU) * aX.Y() + std::sin(anU) * aY.Y()) + aH * aN.Y();
    const double z = 3. + aR * (std::cos(anU) * aX.Z() + std::sin(anU) * aY.Z()) + aH * aN.Z();
    const double aValue = a1 * x * x + a2 * y * y + a3 * z * z + 2. * (b1 * x * y + b2 * x * z + b3 * y * z) +
                          2. * (c1 * x + c2 * y + c3 * z) + d;
    // Terms of size up to ~30 cancel: a few ulps of 30 remain.
    EXPECT_NEAR(0., aValue, 1e-13) << "u = " << anU << ", v = " << aV;
  }
}

TEST(gp_Cone, SettersMirrorsAndMotions)
{
  gp_Cone aC = cone45();
  aC.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aC.Location(), 1., 2., 3.));
  aC.SetAxis(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_TRUE(equalCoords(aC.Axis().Direction(), 1., 0., 0.));
  aC.SetPosition(gp_Ax3());
  EXPECT_TRUE(equalCoords(aC.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aC.YAxis().Direction(), 0., 1., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aC.Position().Location(), 0., 0., 0.));

  const gp_Cone aBase = cone45();
  EXPECT_EQ(2., aBase.Mirrored(gp_Pnt(1., 0., 0.)).Location().X());
  EXPECT_EQ(M_PI_4, aBase.Mirrored(gp_Ax2()).SemiAngle()); // the semi-angle is left alone
  EXPECT_FALSE(aBase.Mirrored(gp_Ax2()).Direct());
  EXPECT_TRUE(aBase.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Direct());
  gp_Cone aCopy = aBase;
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());

  EXPECT_EQ(2., aBase.Scaled(gp_Pnt(), -2.).RefRadius());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(0.5, aBase.Transformed(aT).RefRadius());
  aCopy = aBase;
  aCopy.Scale(gp_Pnt(), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(1., aCopy.RefRadius());
  aCopy.Rotate(gp_Ax1(), M_PI_2); // X was turned round by the negative scale of aT
  EXPECT_NEAR(-1., aCopy.Position().XDirection().Y(), 2 * kQuarterTurnRoundOff);
  EXPECT_NEAR(1., aBase.Rotated(gp_Ax1(), M_PI_2).Position().XDirection().Y(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_EQ(1., aCopy.Location().X());
  EXPECT_EQ(1., aCopy.Location().Y());
  EXPECT_EQ(1., aBase.Translated(gp_Vec(1., 0., 0.)).Location().X());
  EXPECT_EQ(1., aBase.Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
