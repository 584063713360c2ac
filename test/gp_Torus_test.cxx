// TKMath-lite unit tests: gp_Torus, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Torus.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>
#include <Standard_DimensionError.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "TestUlp.hxx"

namespace
{
//! A quarter turn is built from sin and cos of a rounded pi/2: coordinates meant to be 0 or 1 are off by
//! a few rounding errors of 1.
const double kQuarterTurnRoundOff = 4.0 * DBL_EPSILON;

//! The torus of radii 3 and 1 around the Z axis.
gp_Torus torus31() { return gp_Torus(gp_Ax3(), 3., 1.); }

//! The quartic of 35 coefficients (c[0] .. c[34]) at (x, y, z), in the order of gp_Torus::Coefficients:
//! x4 y4 z4, x3y x3z y3x y3z z3x z3y, x2y2 x2z2 y2z2, x2yz y2xz z2xy, x3 y3 z3, x2y x2z y2x y2z z2x z2y, xyz,
//! x2 y2 z2, xy xz yz, x y z, 1.
double quarticAt(const double* c, double x, double y, double z)
{
  const double aMonomials[35] = {x * x * x * x,
                                 y * y * y * y,
                                 z * z * z * z,
                                 x * x * x * y,
                                 x * x * x * z,
                                 y * y * y * x,
                                 y * y * y * z,
                                 z * z * z * x,
                                 z * z * z * y,
                                 x * x * y * y,
                                 x * x * z * z,
                                 y * y * z * z,
                                 x * x * y * z,
                                 y * y * x * z,
                                 z * z * x * y,
                                 x * x * x,
                                 y * y * y,
                                 z * z * z,
                                 x * x * y,
                                 x * x * z,
                                 y * y * x,
                                 y * y * z,
                                 z * z * x,
                                 z * z * y,
                                 x * y * z,
                                 x * x,
                                 y * y,
                                 z * z,
                                 x * y,
                                 x * z,
                                 y * z,
                                 x,
                                 y,
                                 z,
                                 1.};
  double aSum = 0.;
  for (int i = 0; i < 35; ++i)
  {
    aSum += c[i] * aMonomials[i];
  }
  return aSum;
}
} // namespace

TEST(gp_Torus, DefaultIsAPlaceholder)
{
  const gp_Torus aT;
  EXPECT_EQ(DBL_MAX, aT.MajorRadius());
  EXPECT_EQ(DBL_MIN, aT.MinorRadius());
}

TEST(gp_Torus, RadiiChecks)
{
  EXPECT_THROW(gp_Torus(gp_Ax3(), -1., 1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Torus(gp_Ax3(), 1., -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Torus(gp_Ax3(), 1., 3.)); // the constructor accepts a minor radius beyond the major
  gp_Torus aT = torus31();
  // The setters want the major radius beyond the minor one by more than gp::Resolution().
  EXPECT_THROW(aT.SetMajorRadius(1.), Standard_ConstructionError);
  EXPECT_THROW(aT.SetMinorRadius(3.), Standard_ConstructionError);
  EXPECT_THROW(aT.SetMinorRadius(-0.5), Standard_ConstructionError);
  aT.SetMajorRadius(5.);
  aT.SetMinorRadius(2.);
  EXPECT_EQ(5., aT.MajorRadius());
  EXPECT_EQ(2., aT.MinorRadius());
}

TEST(gp_Torus, AreaAndVolume)
{
  const gp_Torus aT = torus31();
  EXPECT_EQ(4.0 * M_PI * M_PI * 1. * 3., aT.Area());
  EXPECT_EQ((M_PI * 1. * 1.) * (2.0 * M_PI * 3.), aT.Volume());
}

TEST(gp_Torus, CoefficientsOfTheStandardTorus)
{
  // (x2 + y2 + z2 + R2 - r2)^2 = 4 R2 (x2 + y2), R = 3, r = 1.
  TColStd_Array1OfReal aC(1, 35);
  torus31().Coefficients(aC);
  const double anExpected[35] = {1., 1., 1., 0., 0., 0., 0., 0.,   0.,   2.,  2., 2., 0., 0., 0., 0., 0., 0.,
                                 0., 0., 0., 0., 0., 0., 0., -20., -20., 16., 0., 0., 0., 0., 0., 0., 64.};
  for (int i = 0; i < 35; ++i)
  {
    EXPECT_EQ(anExpected[i], aC(1 + i)) << "coefficient " << i;
  }
}

TEST(gp_Torus, CoefficientsVanishOnTheSurface)
{
  const gp_Ax3 aFrame(gp_Pnt(1., -2., 0.5), gp_Dir(1., 2., 2.));
  const double aMajor = 2., aMinor = 0.5;
  TColStd_Array1OfReal aC(0, 34);
  gp_Torus(aFrame, aMajor, aMinor).Coefficients(aC);
  const gp_Dir& aX = aFrame.XDirection();
  const gp_Dir& aY = aFrame.YDirection();
  const gp_Dir& aN = aFrame.Direction();
  for (int i = 0; i < 8; ++i)
  {
    const double anU = 0.8 * i, aV = 0.3 + 0.7 * i;
    const double aRing = aMajor + aMinor * std::cos(aV), aH = aMinor * std::sin(aV);
    const double x = 1. + aRing * (std::cos(anU) * aX.X() + std::sin(anU) * aY.X()) + aH * aN.X();
    const double y = -2. + aRing * (std::cos(anU) * aX.Y() + std::sin(anU) * aY.Y()) + aH * aN.Y();
    const double z = 0.5 + aRing * (std::cos(anU) * aX.Z() + std::sin(anU) * aY.Z()) + aH * aN.Z();
    // Terms of size up to ~1e3 cancel: a few ulps of 1e3 remain.
    EXPECT_NEAR(0., quarticAt(&aC(0), x, y, z), 1e-11) << "u = " << anU << ", v = " << aV;
  }
}

TEST(gp_Torus, CoefficientsNeedThirtyFivePlaces)
{
  // From any lower bound; places beyond the 35th are left alone; fewer than 35 throw, writing nothing.
  TColStd_Array1OfReal aLonger(-3, 40);
  aLonger.Init(7.);
  torus31().Coefficients(aLonger);
  EXPECT_EQ(1., aLonger(-3));
  EXPECT_EQ(64., aLonger(31));
  EXPECT_EQ(7., aLonger(32));
  TColStd_Array1OfReal aShort(1, 34);
  aShort.Init(7.);
  EXPECT_THROW(torus31().Coefficients(aShort), Standard_DimensionError);
  EXPECT_EQ(7., aShort(1));
  TColStd_Array1OfReal anEmpty;
  EXPECT_THROW(torus31().Coefficients(anEmpty), Standard_DimensionError);
}

TEST(gp_Torus, ScalingTakesTheMagnitudeOfTheFactor)
{
  const gp_Torus aT = torus31();
  const gp_Torus aScaled = aT.Scaled(gp_Pnt(), -2.);
  EXPECT_EQ(6., aScaled.MajorRadius());
  EXPECT_EQ(2., aScaled.MinorRadius());
  gp_Trsf aHalf;
  aHalf.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(1.5, aT.Transformed(aHalf).MajorRadius());
  EXPECT_EQ(0.5, aT.Transformed(aHalf).MinorRadius());
  gp_Torus aCopy = aT;
  aCopy.Scale(gp_Pnt(), -2.);
  EXPECT_EQ(6., aCopy.MajorRadius());
  aCopy.Transform(aHalf);
  EXPECT_EQ(3., aCopy.MajorRadius());
  EXPECT_EQ(1., aCopy.MinorRadius());
}

TEST(gp_Torus, ReversalsSettersMirrorsAndMotions)
{
  gp_Torus aT = torus31();
  aT.UReverse();
  EXPECT_FALSE(aT.Direct());
  aT.VReverse();
  EXPECT_TRUE(aT.Direct());
  aT.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_EQ(3., aT.Location().Z());
  aT.SetAxis(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(1., aT.Axis().Direction().X());
  aT.SetPosition(gp_Ax3());
  EXPECT_EQ(1., aT.XAxis().Direction().X());
  EXPECT_EQ(1., aT.YAxis().Direction().Y());
  EXPECT_EQ(0., aT.Position().Location().X());

  const gp_Torus aBase = torus31();
  EXPECT_EQ(2., aBase.Mirrored(gp_Pnt(1., 0., 0.)).Location().X());
  EXPECT_FALSE(aBase.Mirrored(gp_Ax2()).Direct());
  EXPECT_TRUE(aBase.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Direct());
  gp_Torus aCopy = aBase;
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());
  EXPECT_EQ(3., aCopy.MajorRadius());

  aCopy = aBase;
  aCopy.Rotate(gp_Ax1(), M_PI_2);
  EXPECT_NEAR(1., aCopy.Position().XDirection().Y(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., aBase.Rotated(gp_Ax1(), M_PI_2).Position().XDirection().Y(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_EQ(1., aCopy.Location().X());
  EXPECT_EQ(1., aCopy.Location().Y());
  EXPECT_EQ(1., aBase.Translated(gp_Vec(1., 0., 0.)).Location().X());
  EXPECT_EQ(1., aBase.Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
