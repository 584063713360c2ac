// TKMath-lite unit tests: gp_Cylinder, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Dir.hxx>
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

struct Quadric
{
  double A1, A2, A3, B1, B2, B3, C1, C2, C3, D;
};

Quadric coefficientsOf(const gp_Cylinder& theC)
{
  Quadric aQ;
  theC.Coefficients(aQ.A1, aQ.A2, aQ.A3, aQ.B1, aQ.B2, aQ.B3, aQ.C1, aQ.C2, aQ.C3, aQ.D);
  return aQ;
}

//! Value of the implicit equation at theP.
double equationAt(const Quadric& theQ, const gp_Pnt& theP)
{
  const double x = theP.X(), y = theP.Y(), z = theP.Z();
  return theQ.A1 * x * x + theQ.A2 * y * y + theQ.A3 * z * z +
         2. * (theQ.B1 * x * y + theQ.B2 * x * z + theQ.B3 * y * z) + 2. * (theQ.C1 * x + theQ.C2 * y + theQ.C3 * z) +
         theQ.D;
}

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

TEST(gp_Cylinder, DefaultIsAPlaceholder)
{
  const gp_Cylinder aC;
  EXPECT_EQ(DBL_MAX, aC.Radius());
  EXPECT_TRUE(aC.Direct());
}

TEST(gp_Cylinder, RadiusMustNotBeNegative)
{
  EXPECT_THROW(gp_Cylinder(gp_Ax3(), -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Cylinder(gp_Ax3(), 0.));
  gp_Cylinder aC(gp_Ax3(), 1.);
  EXPECT_THROW(aC.SetRadius(-2.), Standard_ConstructionError);
  aC.SetRadius(2.);
  EXPECT_EQ(2., aC.Radius());
}

TEST(gp_Cylinder, CoefficientsAroundTheZAxis)
{
  // x^2 + y^2 - 4 = 0 around the Z axis; moved to (1, 2, 0): (x - 1)^2 + (y - 2)^2 - 4 = 0.
  const Quadric aQ = coefficientsOf(gp_Cylinder(gp_Ax3(), 2.));
  EXPECT_EQ(1., aQ.A1);
  EXPECT_EQ(1., aQ.A2);
  EXPECT_EQ(0., aQ.A3);
  EXPECT_EQ(0., aQ.B1);
  EXPECT_EQ(0., aQ.B2);
  EXPECT_EQ(0., aQ.B3);
  EXPECT_EQ(0., aQ.C1);
  EXPECT_EQ(-4., aQ.D);
  const Quadric aMoved = coefficientsOf(gp_Cylinder(gp_Ax3(gp_Pnt(1., 2., 0.), gp_Dir(0., 0., 1.)), 2.));
  EXPECT_EQ(-1., aMoved.C1);
  EXPECT_EQ(-2., aMoved.C2);
  EXPECT_EQ(0., aMoved.C3);
  EXPECT_EQ(1., aMoved.D);
}

TEST(gp_Cylinder, CoefficientsVanishOnTheSurface)
{
  const gp_Ax3 aFrame(gp_Pnt(1., -2., 3.), gp_Dir(1., 1., 1.));
  const gp_Cylinder aC(aFrame, 1.5);
  const Quadric aQ = coefficientsOf(aC);
  for (int i = 0; i < 8; ++i)
  {
    const double anU = 0.7 * i, aV = -3. + i;
    const gp_Dir& aX = aFrame.XDirection();
    const gp_Dir& aY = aFrame.YDirection();
    const gp_Dir& aN = aFrame.Direction();
    const gp_Pnt aP(1. + 1.5 * (std::cos(anU) * aX.X() + std::sin(anU) * aY.X()) + aV * aN.X(),
                    -2. + 1.5 * (std::cos(anU) * aX.Y() + std::sin(anU) * aY.Y()) + aV * aN.Y(),
                    3. + 1.5 * (std::cos(anU) * aX.Z() + std::sin(anU) * aY.Z()) + aV * aN.Z());
    // Terms of size up to ~30 cancel: a few ulps of 30 remain.
    EXPECT_NEAR(0., equationAt(aQ, aP), 1e-13) << "u = " << anU << ", v = " << aV;
  }
}

TEST(gp_Cylinder, ReversalsSettersMirrorsAndMotions)
{
  gp_Cylinder aC(gp_Ax3(), 2.);
  aC.UReverse();
  EXPECT_FALSE(aC.Direct());
  EXPECT_EQ(-1., aC.Position().YDirection().Y());
  aC.VReverse();
  EXPECT_TRUE(aC.Direct());
  EXPECT_EQ(-1., aC.Axis().Direction().Z());
  aC.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aC.Location(), 1., 2., 3.));
  aC.SetAxis(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_TRUE(equalCoords(aC.Axis().Direction(), 1., 0., 0.));
  aC.SetPosition(gp_Ax3());
  EXPECT_TRUE(equalCoords(aC.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aC.YAxis().Direction(), 0., 1., 0.));

  const gp_Cylinder aBase(gp_Ax3(), 2.);
  EXPECT_EQ(2., aBase.Mirrored(gp_Pnt(1., 0., 0.)).Location().X());
  EXPECT_FALSE(aBase.Mirrored(gp_Ax2()).Direct());
  EXPECT_TRUE(aBase.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Direct());
  gp_Cylinder aCopy = aBase;
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());
  EXPECT_EQ(2., aCopy.Radius());

  EXPECT_EQ(4., aBase.Scaled(gp_Pnt(), -2.).Radius());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(1., aBase.Transformed(aT).Radius());
  aCopy = aBase;
  aCopy.Scale(gp_Pnt(), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(2., aCopy.Radius());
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
