// TKMath-lite unit tests: gp_Dir, from first principles (no OCCT).
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include <gtest/gtest.h>

#include "TestRotationBits.hxx"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

namespace
{
//! The cosine at which Angle switches from acos to asin (OCCT's literal, about cos(pi/4)).
const double kSwitchCos = 0.70710678118655;

std::string hex(const double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

//! Exact bit equality of the three coordinates (-0 differs from +0), with hex in the message.
void expectBits(const gp_Dir& theD, const double theX, const double theY, const double theZ)
{
  const double anExpected[3] = {theX, theY, theZ};
  for (int i = 0; i < 3; ++i)
  {
    const double aGot = theD.Coord(i + 1);
    EXPECT_TRUE(std::memcmp(&aGot, &anExpected[i], sizeof(double)) == 0)
        << "coordinate " << (i + 1) << ": expected " << hex(anExpected[i]) << ", got " << hex(aGot);
  }
}

void expectSame(const double theExpected, const double theGot)
{
  EXPECT_TRUE(std::memcmp(&theExpected, &theGot, sizeof(double)) == 0)
      << "expected " << hex(theExpected) << ", got " << hex(theGot);
}

//! A direction holding exactly the given (possibly non-unit) triple, through the JSON reader.
gp_Dir rawDir(const char* theTriple)
{
  std::stringstream aText;
  aText << "\"gp_Dir\": [" << theTriple << "]";
  gp_Dir aD;
  int aPos = 1;
  EXPECT_TRUE(aD.InitFromJson(aText, aPos));
  return aD;
}
} // namespace

TEST(gp_Dir, ConstructionNormalises)
{
  expectBits(gp_Dir(), 1.0, 0.0, 0.0);
  expectBits(gp_Dir(3.0, 0.0, -4.0), 3.0 / 5.0, 0.0, -4.0 / 5.0);
  expectBits(gp_Dir(gp_XYZ(0.0, 2.0, 0.0)), 0.0, 1.0, 0.0);
  expectBits(gp_Dir(gp_Vec(0.0, 0.0, -7.0)), 0.0, 0.0, -1.0);
  EXPECT_THROW(gp_Dir(0.0, 0.0, 0.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Dir(gp_Vec(0.0, -0.0, 0.0)), Standard_ConstructionError);
  EXPECT_THROW(gp_Dir(gp_XYZ(0.0, 0.0, 0.0)), Standard_ConstructionError);
  // 1e-170 squared (1e-340) underflows to 0: the length is null although the vector is not.
  EXPECT_THROW(gp_Dir(1e-170, 0.0, 0.0), Standard_ConstructionError);
  // 1e-160 squared is a subnormal, and its root 1e-160 is far above Resolution() = DBL_MIN.
  expectBits(gp_Dir(1e-160, 0.0, 0.0), 1e-160 / std::sqrt(1e-160 * 1e-160), 0.0, 0.0);
}

TEST(gp_Dir, SettersRenormaliseOrThrow)
{
  gp_Dir aD(1.0, 0.0, 0.0);
  aD.SetY(1.0);
  const double aHalfRoot = 1.0 / std::sqrt(2.0);
  expectBits(aD, aHalfRoot, aHalfRoot, 0.0);
  aD.SetCoord(0.0, 0.0, 5.0);
  expectBits(aD, 0.0, 0.0, 1.0);
  aD.SetCoord(1, 0.0);
  expectBits(aD, 0.0, 0.0, 1.0);
  EXPECT_THROW(aD.SetZ(0.0), Standard_ConstructionError);
  EXPECT_THROW(aD.SetCoord(3, 0.0), Standard_ConstructionError);
  EXPECT_THROW(aD.SetCoord(0, 1.0), Standard_OutOfRange);
  EXPECT_THROW(aD.SetCoord(0.0, 0.0, 0.0), Standard_ConstructionError);
  EXPECT_THROW(aD.SetXYZ(gp_XYZ()), Standard_ConstructionError);
  aD.SetX(-2.0);
  aD.SetZ(0.0);
  expectBits(aD, -1.0, 0.0, 0.0);
  aD.SetXYZ(gp_XYZ(0.0, -3.0, 0.0));
  expectBits(aD, 0.0, -1.0, 0.0);
  EXPECT_THROW(aD.Coord(4), Standard_OutOfRange);
}

TEST(gp_Dir, AngleTakesAcosInsideTheSwitch)
{
  const gp_Dir anX(1.0, 0.0, 0.0);
  // cos = 0.6 is inside (-k, k): acos.
  const gp_Dir aD(0.6, 0.8, 0.0);
  ASSERT_LT(anX.Dot(aD), kSwitchCos);
  expectSame(std::acos(anX.Dot(aD)), anX.Angle(aD));
}

TEST(gp_Dir, AngleTakesAsinNearZeroAndPi)
{
  const gp_Dir anX(1.0, 0.0, 0.0);
  const gp_Dir aD(0.8, 0.6, 0.0);
  ASSERT_GE(anX.Dot(aD), kSwitchCos);
  expectSame(std::asin(anX.XYZ().Crossed(aD.XYZ()).Modulus()), anX.Angle(aD));
  const gp_Dir anOpp(-0.8, 0.6, 0.0);
  ASSERT_LE(anX.Dot(anOpp), -kSwitchCos);
  expectSame(M_PI - std::asin(anX.XYZ().Crossed(anOpp.XYZ()).Modulus()), anX.Angle(anOpp));
  expectSame(0.0, anX.Angle(anX));
  expectSame(M_PI, anX.Angle(anX.Reversed()));
}

TEST(gp_Dir, AngleWithRefSign)
{
  const gp_Dir anX(1.0, 0.0, 0.0), aY(0.0, 1.0, 0.0), aZ(0.0, 0.0, 1.0);
  expectSame(std::acos(0.0), anX.AngleWithRef(aY, aZ));
  expectSame(-std::acos(0.0), anX.AngleWithRef(aY, aZ.Reversed()));
  // A reference in the plane (dot exactly 0) counts as positive.
  expectSame(std::acos(0.0), anX.AngleWithRef(aY, anX));
}

TEST(gp_Dir, PredicatesFromTheAngle)
{
  const gp_Dir anX(1.0, 0.0, 0.0), aY(0.0, 1.0, 0.0);
  EXPECT_TRUE(anX.IsEqual(anX, 0.0));
  EXPECT_FALSE(anX.IsEqual(aY, 1.0));
  EXPECT_TRUE(anX.IsNormal(aY, 0.0));
  EXPECT_TRUE(anX.IsOpposite(-anX, 0.0));
  EXPECT_TRUE(anX.IsParallel(-anX, 0.0));
  EXPECT_FALSE(anX.IsParallel(aY, 1.0));
}

TEST(gp_Dir, CrossProductsNormaliseOrThrow)
{
  const gp_Dir anX(1.0, 0.0, 0.0), aY(0.0, 1.0, 0.0);
  expectBits(anX ^ aY, 0.0, 0.0, 1.0);
  expectBits(anX.Crossed(gp_Dir(1.0, 1.0, 0.0)), 0.0, 0.0, 1.0);
  EXPECT_THROW((void)anX.Crossed(anX.Reversed()), Standard_ConstructionError);
  gp_Dir aD = anX;
  EXPECT_THROW(aD.Cross(anX), Standard_ConstructionError);
  aD = anX;
  aD ^= aY;
  expectBits(aD, 0.0, 0.0, 1.0);
  // x ^ (x ^ y) = -y
  expectBits(anX.CrossCrossed(anX, aY), 0.0, -1.0, 0.0);
  EXPECT_THROW((void)anX.CrossCrossed(aY, aY), Standard_ConstructionError);
  aD = anX;
  aD.CrossCross(anX, aY);
  expectBits(aD, 0.0, -1.0, 0.0);
  EXPECT_EQ(1.0, anX.DotCross(aY, gp_Dir(0.0, 0.0, 1.0)));
  EXPECT_EQ(0.0, anX * aY);
  expectBits(-anX, -1.0, -0.0, -0.0);
}

TEST(gp_Dir, MirrorThroughDirection)
{
  expectBits(gp_Dir(1.0, 0.0, 0.0).Mirrored(gp_Dir(0.0, 1.0, 0.0)), -1.0, 0.0, 0.0);
  expectBits(gp_Dir(0.0, 1.0, 0.0).Mirrored(gp_Dir(0.0, 1.0, 0.0)), 0.0, 1.0, 0.0);
  // The line is used as stored: a non-unit line (2, 0, 0) gives 2*2*2 - 1 = 7 on the diagonal.
  expectBits(gp_Dir(1.0, 0.0, 0.0).Mirrored(rawDir("2, 0, 0")), 7.0, 0.0, 0.0);
}

TEST(gp_Dir, MirrorThroughAxisUsesYForZ)
{
  // The reference's formula takes (Dx, Dy, Dy) for the line: about the Z axis that is (0, 0, 0),
  // which turns every direction into its opposite (a true line mirror would keep (0, 0, 1)).
  const gp_Ax1 anAxisZ(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(0.0, 0.0, 1.0));
  expectBits(gp_Dir(0.0, 0.0, 1.0).Mirrored(anAxisZ), 0.0, 0.0, -1.0);
  // About the Y axis it becomes (0, 1, 1): not unit, and the result is not renormalised.
  const gp_Ax1 anAxisY(gp_Pnt(), gp_Dir(0.0, 1.0, 0.0));
  gp_Dir aD(0.0, 0.0, 1.0);
  aD.Mirror(anAxisY);
  // Z' = M2 X + M3 Y + (2 C C - 1) Z with M3 = 2 B C = 2, C = 1: (0, 2, 1)
  expectBits(aD, 0.0, 2.0, 1.0);
  // Along X the formula is exact: (1, 0, 0) is kept.
  expectBits(gp_Dir(1.0, 0.0, 0.0).Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1.0, 0.0, 0.0))), 1.0, 0.0, 0.0);
}

TEST(gp_Dir, MirrorInPlane)
{
  const gp_Ax2 aPlaneXY(gp_Pnt(0.0, 0.0, 4.0), gp_Dir(0.0, 0.0, 1.0));
  // Line mirror through the normal, then reversed.
  expectBits(gp_Dir(0.0, 0.0, 1.0).Mirrored(aPlaneXY), -0.0, -0.0, -1.0);
  expectBits(gp_Dir(1.0, 0.0, 0.0).Mirrored(aPlaneXY), 1.0, -0.0, -0.0);
}

TEST(gp_Dir, TransformByForm)
{
  const gp_Dir aD(0.0, 0.6, 0.8);
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1.0, 2.0, 3.0));
  expectBits(aD.Transformed(aT), 0.0, 0.6, 0.8);
  aT.SetMirror(gp_Pnt(1.0, 1.0, 1.0));
  expectBits(aD.Transformed(aT), -0.0, -0.6, -0.8);
  aT.SetScale(gp_Pnt(), 3.0);
  expectBits(aD.Transformed(aT), 0.0, 0.6, 0.8);
  aT.SetScale(gp_Pnt(), -3.0);
  expectBits(aD.Transformed(aT), -0.0, -0.6, -0.8);
  // A half turn about X: (y, z) -> (-y, -z) up to sin(pi) = 1.2e-16, then renormalised; the bits from the
  // rotation's documented steps.
  aT.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(1.0, 0.0, 0.0)), M_PI);
  const tkml_test::Triple aHalfTurned =
      tkml_test::rotatedDirection(tkml_test::rotationAbout({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, M_PI), {0.0, 0.6, 0.8});
  expectBits(aD.Transformed(aT), aHalfTurned.x, aHalfTurned.y, aHalfTurned.z);
  gp_Dir aRotated = aD;
  aRotated.Rotate(gp_Ax1(gp_Pnt(), gp_Dir(1.0, 0.0, 0.0)), M_PI);
  expectBits(aRotated, aHalfTurned.x, aHalfTurned.y, aHalfTurned.z);
  expectBits(aD.Rotated(gp_Ax1(gp_Pnt(), gp_Dir(1.0, 0.0, 0.0)), M_PI), aHalfTurned.x, aHalfTurned.y, aHalfTurned.z);
}

TEST(gp_Dir, JsonRoundTripAndReaderErrors)
{
  std::stringstream aStream;
  aStream.precision(17);
  gp_Dir(0.0, 0.6, 0.8).DumpJson(aStream);
  EXPECT_EQ("\"gp_Dir\": [0, 0.59999999999999998, 0.80000000000000004]", aStream.str());
  gp_Dir aBack;
  int aPos = 1;
  EXPECT_TRUE(aBack.InitFromJson(aStream, aPos));
  expectBits(aBack, 0.0, 0.6, 0.8);
  EXPECT_EQ(static_cast<int>(aStream.str().size()) + 1, aPos);
  // Raw values are stored as they are, even a null vector.
  expectBits(rawDir("0, 0, 0"), 0.0, 0.0, 0.0);
  // Another record name: false, position untouched.
  std::stringstream anOther("\"gp_Pnt\": [1, 2, 3]");
  aPos = 1;
  EXPECT_FALSE(aBack.InitFromJson(anOther, aPos));
  EXPECT_EQ(1, aPos);
  // A position before the text throws; one past it is simply "nothing there".
  aPos = 0;
  EXPECT_THROW(aBack.InitFromJson(anOther, aPos), Standard_OutOfRange);
  aPos = 100;
  EXPECT_FALSE(aBack.InitFromJson(anOther, aPos));
  // A missing separator throws.
  std::stringstream aBroken("\"gp_Dir\": [1,2,3]");
  aPos = 1;
  EXPECT_THROW(aBack.InitFromJson(aBroken, aPos), Standard_OutOfRange);
}
