// TKMath-lite unit tests: gp_Pnt, from first principles (no OCCT).
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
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
std::string hex(const double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

//! Exact bit equality of the three coordinates (-0 differs from +0), with hex in the message.
void expectBits(const gp_Pnt& theP, const double theX, const double theY, const double theZ)
{
  const double anExpected[3] = {theX, theY, theZ};
  for (int i = 0; i < 3; ++i)
  {
    const double aGot = theP.Coord(i + 1);
    EXPECT_TRUE(std::memcmp(&aGot, &anExpected[i], sizeof(double)) == 0)
        << "coordinate " << (i + 1) << ": expected " << hex(anExpected[i]) << ", got " << hex(aGot);
  }
}
} // namespace

TEST(gp_Pnt, ConstructorsAndAccessors)
{
  expectBits(gp_Pnt(), 0.0, 0.0, 0.0);
  expectBits(gp_Pnt(gp_XYZ(1.0, 2.0, 3.0)), 1.0, 2.0, 3.0);
  gp_Pnt aP(1.0, 2.0, 3.0);
  aP.SetCoord(3, -1.0);
  aP.SetX(5.0);
  expectBits(aP, 5.0, 2.0, -1.0);
  aP.SetCoord(0.5, 0.25, 0.125);
  aP.SetY(8.0);
  aP.SetZ(9.0);
  expectBits(aP, 0.5, 8.0, 9.0);
  aP.SetXYZ(gp_XYZ(-1.0, -2.0, -3.0));
  EXPECT_EQ(-2.0, aP.Coord(2));
  EXPECT_EQ(-3.0, aP.Coord().Z());
  EXPECT_EQ(-1.0, aP.XYZ().X());
  aP.ChangeCoord().SetX(4.0);
  EXPECT_EQ(4.0, aP.X());
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  aP.Coord(aX, aY, aZ);
  EXPECT_EQ(4.0, aX);
  EXPECT_EQ(-2.0, aY);
  EXPECT_EQ(-3.0, aZ);
  EXPECT_THROW(aP.Coord(4), Standard_OutOfRange);
  EXPECT_THROW(aP.SetCoord(-1, 0.0), Standard_OutOfRange);
}

TEST(gp_Pnt, DistancesOfPythagoreanQuadruple)
{
  const gp_Pnt aP(1.0, 1.0, 1.0);
  const gp_Pnt aQ(4.0, 5.0, 13.0);
  EXPECT_EQ(169.0, aP.SquareDistance(aQ));
  EXPECT_EQ(13.0, aP.Distance(aQ));
  EXPECT_TRUE(aP.IsEqual(aQ, 13.0));
  EXPECT_FALSE(aP.IsEqual(aQ, 12.5));
}

TEST(gp_Pnt, BaryCenterAndScale)
{
  gp_Pnt aP(0.0, 0.0, 0.0);
  aP.BaryCenter(1.0, gp_Pnt(2.0, 4.0, 6.0), 1.0);
  expectBits(aP, 1.0, 2.0, 3.0);
  // Scale about (1, 1, 1) by 3: c -> 3 c + (1 - 3) * 1
  expectBits(gp_Pnt(2.0, 0.0, 1.0).Scaled(gp_Pnt(1.0, 1.0, 1.0), 3.0), 4.0, -2.0, 1.0);
}

TEST(gp_Pnt, MirrorThroughPoint)
{
  expectBits(gp_Pnt(1.0, 2.0, 3.0).Mirrored(gp_Pnt(0.0, 0.0, 0.0)), -1.0, -2.0, -3.0);
  expectBits(gp_Pnt(1.0, 2.0, 3.0).Mirrored(gp_Pnt(1.0, 1.0, 1.0)), 1.0, 0.0, -1.0);
  // Through itself: the reference negates before it reads the centre, giving -3 times the point.
  gp_Pnt aP(1.0, 2.0, 3.0);
  aP.Mirror(aP);
  expectBits(aP, -3.0, -6.0, -9.0);
}

TEST(gp_Pnt, MirrorThroughAxisAndPlane)
{
  // Axis-aligned mirrors have exact matrices: every result is exact.
  const gp_Ax1 anAxisZ(gp_Pnt(1.0, 1.0, 0.0), gp_Dir(0.0, 0.0, 1.0));
  const gp_Pnt aMirrored = gp_Pnt(3.0, 2.0, 5.0).Mirrored(anAxisZ);
  EXPECT_EQ(-1.0, aMirrored.X());
  EXPECT_EQ(0.0, aMirrored.Y());
  EXPECT_EQ(5.0, aMirrored.Z());
  const gp_Ax2 aPlane(gp_Pnt(0.0, 0.0, 1.0), gp_Dir(0.0, 0.0, 1.0));
  const gp_Pnt aReflected = gp_Pnt(3.0, 2.0, 5.0).Mirrored(aPlane);
  EXPECT_EQ(3.0, aReflected.X());
  EXPECT_EQ(2.0, aReflected.Y());
  EXPECT_EQ(-3.0, aReflected.Z());
  gp_Pnt aP(3.0, 2.0, 5.0);
  aP.Mirror(aPlane);
  EXPECT_EQ(-3.0, aP.Z());
  aP.Mirror(anAxisZ);
  EXPECT_EQ(-1.0, aP.X());
}

TEST(gp_Pnt, TransformByForm)
{
  const gp_Pnt aP(1.0, -2.0, 4.0);
  gp_Trsf aT;
  expectBits(aP.Transformed(aT), 1.0, -2.0, 4.0);
  aT.SetTranslation(gp_Vec(10.0, 20.0, 30.0));
  expectBits(aP.Transformed(aT), 11.0, 18.0, 34.0);
  aT.SetScale(gp_Pnt(1.0, 1.0, 1.0), 2.0);
  expectBits(aP.Transformed(aT), 1.0, -5.0, 7.0);
  aT.SetMirror(gp_Pnt(1.0, 0.0, 0.0));
  expectBits(aP.Transformed(aT), 1.0, 2.0, -4.0);
  // A half turn about the Z axis through (1, 0, 0): (1, 2, 4) up to sin(pi) = 1.2e-16 residues, whose bits
  // follow from the rotation's documented steps.
  aT.SetRotation(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), M_PI);
  const gp_Pnt aTurned = aP.Transformed(aT);
  const tkml_test::Triple anExpected = tkml_test::rotatedPoint(
      tkml_test::rotationAbout({1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, M_PI), {aP.X(), aP.Y(), aP.Z()});
  expectBits(aTurned, anExpected.x, anExpected.y, anExpected.z);
  EXPECT_EQ(4.0, aTurned.Z());
  gp_Pnt aRotated = aP;
  aRotated.Rotate(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), M_PI);
  expectBits(aRotated, aTurned.X(), aTurned.Y(), aTurned.Z());
  const gp_Pnt aRotatedCopy = aP.Rotated(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), M_PI);
  expectBits(aRotatedCopy, aTurned.X(), aTurned.Y(), aTurned.Z());
}

TEST(gp_Pnt, Translations)
{
  gp_Pnt aP(1.0, 2.0, 3.0);
  aP.Translate(gp_Vec(1.0, 1.0, 1.0));
  expectBits(aP, 2.0, 3.0, 4.0);
  expectBits(aP.Translated(gp_Vec(-2.0, 0.0, 0.0)), 0.0, 3.0, 4.0);
  aP.Translate(gp_Pnt(1.0, 1.0, 1.0), gp_Pnt(2.0, 3.0, 4.0));
  expectBits(aP, 3.0, 5.0, 7.0);
  expectBits(aP.Translated(gp_Pnt(3.0, 5.0, 7.0), gp_Pnt()), 0.0, 0.0, 0.0);
}

TEST(gp_Pnt, JsonRoundTrip)
{
  std::stringstream aStream;
  gp_Pnt(1.0, 2.0, 3.0).DumpJson(aStream);
  gp_Pnt(-4.0, 0.5, 1e300).DumpJson(aStream);
  EXPECT_EQ("\"gp_Pnt\": [1, 2, 3], \"gp_Pnt\": [-4, 0.5, 1e+300]", aStream.str());
  gp_Pnt aBack;
  int aPos = 1;
  EXPECT_TRUE(aBack.InitFromJson(aStream, aPos));
  expectBits(aBack, 1.0, 2.0, 3.0);
  EXPECT_EQ(20, aPos);
  EXPECT_TRUE(aBack.InitFromJson(aStream, aPos));
  expectBits(aBack, -4.0, 0.5, 1e300);
  EXPECT_FALSE(aBack.InitFromJson(aStream, aPos));
  std::stringstream aDir("\"gp_Dir\": [1, 0, 0]");
  aPos = 1;
  EXPECT_FALSE(aBack.InitFromJson(aDir, aPos));
  EXPECT_EQ(1, aPos);
}
