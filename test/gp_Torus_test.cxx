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
