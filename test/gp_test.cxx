// TKMath-lite unit tests: the package statics of gp, in space and in the plane.
#include <gp.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Dir.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace
{
//! True when theValue is zero with the sign bit as given.
bool isZero(double theValue, bool theNegative) { return theValue == 0.0 && std::signbit(theValue) == theNegative; }

void expectXYZ(const gp_XYZ& theV, double theX, double theY, double theZ)
{
  EXPECT_EQ(theX, theV.X());
  EXPECT_EQ(theY, theV.Y());
  EXPECT_EQ(theZ, theV.Z());
}
} // namespace

TEST(gp, ResolutionIsTheSmallestNormalDouble) { EXPECT_EQ(DBL_MIN, gp::Resolution()); }

TEST(gp, PointsAndDirections)
{
  expectXYZ(gp::Origin().XYZ(), 0., 0., 0.);
  expectXYZ(gp::DX().XYZ(), 1., 0., 0.);
  expectXYZ(gp::DY().XYZ(), 0., 1., 0.);
  expectXYZ(gp::DZ().XYZ(), 0., 0., 1.);
  EXPECT_FALSE(std::signbit(gp::Origin().X()));
}

TEST(gp, Axes)
{
  expectXYZ(gp::OX().Location().XYZ(), 0., 0., 0.);
  expectXYZ(gp::OX().Direction().XYZ(), 1., 0., 0.);
  expectXYZ(gp::OY().Direction().XYZ(), 0., 1., 0.);
  expectXYZ(gp::OZ().Direction().XYZ(), 0., 0., 1.);
}

TEST(gp, FramesCarrySignedZerosOfTheirCrossProducts)
{
  const gp_Ax2& aXOY = gp::XOY();
  expectXYZ(aXOY.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aXOY.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(aXOY.YDirection().XYZ(), 0., 1., 0.);
  EXPECT_TRUE(isZero(aXOY.XDirection().Z(), true));
  EXPECT_TRUE(isZero(aXOY.YDirection().X(), true));

  const gp_Ax2& aZOX = gp::ZOX();
  expectXYZ(aZOX.Direction().XYZ(), 0., 1., 0.);
  expectXYZ(aZOX.XDirection().XYZ(), 0., 0., 1.);
  expectXYZ(aZOX.YDirection().XYZ(), 1., 0., 0.);
  EXPECT_TRUE(isZero(aZOX.XDirection().Y(), true));
  EXPECT_TRUE(isZero(aZOX.YDirection().Z(), true));

  const gp_Ax2& aYOZ = gp::YOZ();
  expectXYZ(aYOZ.Direction().XYZ(), 1., 0., 0.);
  expectXYZ(aYOZ.XDirection().XYZ(), 0., 1., 0.);
  expectXYZ(aYOZ.YDirection().XYZ(), 0., 0., 1.);
  EXPECT_TRUE(isZero(aYOZ.XDirection().X(), true));
  EXPECT_TRUE(isZero(aYOZ.YDirection().Y(), true));
}

TEST(gp, EveryCallReturnsTheSameObject)
{
  EXPECT_EQ(&gp::Origin(), &gp::Origin());
  EXPECT_EQ(&gp::DX(), &gp::DX());
  EXPECT_EQ(&gp::DY(), &gp::DY());
  EXPECT_EQ(&gp::DZ(), &gp::DZ());
  EXPECT_EQ(&gp::OX(), &gp::OX());
  EXPECT_EQ(&gp::OY(), &gp::OY());
  EXPECT_EQ(&gp::OZ(), &gp::OZ());
  EXPECT_EQ(&gp::XOY(), &gp::XOY());
  EXPECT_EQ(&gp::ZOX(), &gp::ZOX());
  EXPECT_EQ(&gp::YOZ(), &gp::YOZ());
}

TEST(gp, PlaneStatics)
{
  EXPECT_TRUE(isZero(gp::Origin2d().X(), false));
  EXPECT_TRUE(isZero(gp::Origin2d().Y(), false));
  EXPECT_EQ(1.0, gp::DX2d().X());
  EXPECT_TRUE(isZero(gp::DX2d().Y(), false));
  EXPECT_TRUE(isZero(gp::DY2d().X(), false));
  EXPECT_EQ(1.0, gp::DY2d().Y());
  EXPECT_TRUE(isZero(gp::OX2d().Location().X(), false));
  EXPECT_EQ(1.0, gp::OX2d().Direction().X());
  EXPECT_TRUE(isZero(gp::OY2d().Location().Y(), false));
  EXPECT_EQ(1.0, gp::OY2d().Direction().Y());
  EXPECT_TRUE(isZero(gp::OY2d().Direction().X(), false));
  EXPECT_EQ(&gp::Origin2d(), &gp::Origin2d());
  EXPECT_EQ(&gp::DX2d(), &gp::DX2d());
  EXPECT_EQ(&gp::DY2d(), &gp::DY2d());
  EXPECT_EQ(&gp::OX2d(), &gp::OX2d());
  EXPECT_EQ(&gp::OY2d(), &gp::OY2d());
}
