// TKMath-lite unit tests: gp_Vec, from first principles (no OCCT).
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "gp_VectorWithNullMagnitude.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include <gtest/gtest.h>

#include "TestRotationBits.hxx"

#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Bit equality of the three coordinates (-0 differs from +0; any NaN matches any NaN).
void expectBits(const gp_Vec& theV, const double theX, const double theY, const double theZ)
{
  EXPECT_TRUE(tkml_test::sameCoords(theV, theX, theY, theZ));
}

//! Bit equality of one value.
void expectSame(const double theExpected, const double theGot) { EXPECT_SAME_BITS(theExpected, theGot); }
} // namespace

TEST(gp_Vec, ConstructorsAndAccessors)
{
  expectBits(gp_Vec(), 0.0, 0.0, 0.0);
  expectBits(gp_Vec(1.5, -2.0, 0.25), 1.5, -2.0, 0.25);
  expectBits(gp_Vec(gp_XYZ(4.0, 5.0, 6.0)), 4.0, 5.0, 6.0);
  expectBits(gp_Vec(gp_Dir(0.0, 0.0, 2.0)), 0.0, 0.0, 1.0);
  expectBits(gp_Vec(gp_Pnt(1.0, 2.0, 3.0), gp_Pnt(4.0, 0.0, 3.0)), 3.0, -2.0, 0.0);

  gp_Vec aV;
  aV.SetCoord(1.0, 2.0, 3.0);
  aV.SetCoord(2, 7.0);
  aV.SetZ(-1.0);
  expectBits(aV, 1.0, 7.0, -1.0);
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  aV.Coord(aX, aY, aZ);
  EXPECT_EQ(1.0, aX);
  EXPECT_EQ(7.0, aY);
  EXPECT_EQ(-1.0, aZ);
  EXPECT_EQ(7.0, aV.Coord(2));
  EXPECT_THROW(aV.Coord(0), Standard_OutOfRange);
  EXPECT_THROW(aV.SetCoord(4, 1.0), Standard_OutOfRange);
}

TEST(gp_Vec, MagnitudeOfPythagoreanQuadruple)
{
  // 3^2 + 4^2 + 12^2 = 13^2: every step is exact.
  const gp_Vec aV(3.0, 4.0, 12.0);
  EXPECT_EQ(13.0, aV.Magnitude());
  EXPECT_EQ(169.0, aV.SquareMagnitude());
}

TEST(gp_Vec, AlgebraKnownValues)
{
  const gp_Vec anA(1.0, 2.0, 3.0);
  const gp_Vec aB(-4.0, 0.5, 2.0);
  expectBits(anA + aB, -3.0, 2.5, 5.0);
  expectBits(anA - aB, 5.0, 1.5, 1.0);
  expectBits(anA * 2.0, 2.0, 4.0, 6.0);
  expectBits(2.0 * anA, 2.0, 4.0, 6.0);
  expectBits(anA / 2.0, 0.5, 1.0, 1.5);
  expectBits(-anA, -1.0, -2.0, -3.0);
  // (1,2,3) ^ (-4,0.5,2) = (2*2 - 3*0.5, 3*(-4) - 1*2, 1*0.5 - 2*(-4))
  expectBits(anA ^ aB, 2.5, -14.0, 8.5);
  EXPECT_EQ(-4.0 + 1.0 + 6.0, anA * aB);
  EXPECT_EQ(anA.Dot(anA ^ aB), anA.DotCross(anA, aB));
  EXPECT_EQ(0.0, anA.DotCross(anA, aB));
  // a ^ (b ^ c) = b (a.c) - c (a.b), with exact small integers
  const gp_Vec aC(1.0, 0.0, -1.0);
  expectBits(anA.CrossCrossed(aB, aC), -4.0 * -2.0 - 1.0 * 3.0, 0.5 * -2.0 - 0.0, 2.0 * -2.0 + 3.0);
  EXPECT_EQ((anA ^ aB).Magnitude(), anA.CrossMagnitude(aB));
  EXPECT_EQ((anA ^ aB).SquareMagnitude(), anA.CrossSquareMagnitude(aB));

  gp_Vec aV = anA;
  aV += aB;
  aV -= aB;
  aV *= 4.0;
  aV /= 2.0;
  expectBits(aV, 2.0, 4.0, 6.0);
  aV ^= aC;
  expectBits(aV, -4.0, 8.0, -4.0);
}

TEST(gp_Vec, SetLinearForm)
{
  const gp_Vec aV1(1.0, 0.0, 0.0), aV2(0.0, 1.0, 0.0), aV3(0.0, 0.0, 1.0), aV4(1.0, 1.0, 1.0);
  gp_Vec aV;
  aV.SetLinearForm(2.0, aV1, 3.0, aV2, 4.0, aV3, aV4);
  expectBits(aV, 3.0, 4.0, 5.0);
  aV.SetLinearForm(2.0, aV1, 3.0, aV2, 4.0, aV3);
  expectBits(aV, 2.0, 3.0, 4.0);
  aV.SetLinearForm(2.0, aV1, 3.0, aV2, aV4);
  expectBits(aV, 3.0, 4.0, 1.0);
  aV.SetLinearForm(2.0, aV1, 3.0, aV2);
  expectBits(aV, 2.0, 3.0, 0.0);
  aV.SetLinearForm(2.0, aV1, aV4);
  expectBits(aV, 3.0, 1.0, 1.0);
  aV.SetLinearForm(aV1, aV4);
  expectBits(aV, 2.0, 1.0, 1.0);
}

TEST(gp_Vec, NormalizeNullThrowsConstructionError)
{
  gp_Vec aV(0.0, 0.0, 0.0);
  EXPECT_THROW(aV.Normalize(), Standard_ConstructionError);
  EXPECT_THROW((void)aV.Normalized(), Standard_ConstructionError);
  // DBL_MIN itself counts as null: the test is "<= Resolution()".
  EXPECT_THROW((void)gp_Vec(DBL_MIN, 0.0, 0.0).Normalized(), Standard_ConstructionError);
  expectBits(gp_Vec(3.0, 0.0, -4.0).Normalized(), 3.0 / 5.0, 0.0, -4.0 / 5.0);
  aV.SetCoord(0.0, 2.0, 0.0);
  aV.Normalize();
  expectBits(aV, 0.0, 1.0, 0.0);
}

TEST(gp_Vec, AngleWithNullVectorThrowsNullMagnitude)
{
  const gp_Vec aNull(0.0, 0.0, 0.0);
  const gp_Vec aV(1.0, 0.0, 0.0);
  EXPECT_THROW((void)aV.Angle(aNull), gp_VectorWithNullMagnitude);
  EXPECT_THROW((void)aNull.Angle(aV), gp_VectorWithNullMagnitude);
  EXPECT_THROW((void)aV.AngleWithRef(aV, aNull), gp_VectorWithNullMagnitude);
  EXPECT_THROW((void)aV.IsParallel(aNull, 0.1), gp_VectorWithNullMagnitude);
}

TEST(gp_Vec, AngleBranches)
{
  const gp_Vec anX(2.0, 0.0, 0.0);
  // dot 0 lies inside the acos range: acos(0) is pi/2 rounded.
  expectSame(std::acos(0.0), anX.Angle(gp_Vec(0.0, 5.0, 0.0)));
  // parallel: the asin branch with a zero cross product
  expectSame(0.0, anX.Angle(gp_Vec(7.0, 0.0, 0.0)));
  // opposite: pi - asin(0)
  expectSame(M_PI, anX.Angle(gp_Vec(-1.0, 0.0, 0.0)));
  expectSame(std::acos(0.0), anX.AngleWithRef(gp_Vec(0.0, 1.0, 0.0), gp_Vec(0.0, 0.0, 3.0)));
  expectSame(-std::acos(0.0), anX.AngleWithRef(gp_Vec(0.0, 1.0, 0.0), gp_Vec(0.0, 0.0, -3.0)));
}

TEST(gp_Vec, IsEqualBranches)
{
  // Both shorter than the linear tolerance: only the lengths count, not the directions.
  EXPECT_TRUE(gp_Vec(1e-8, 0.0, 0.0).IsEqual(gp_Vec(0.0, 1e-8, 0.0), 1e-7, 0.0));
  // Long vectors at right angles: the lengths agree, the angle does not.
  EXPECT_FALSE(gp_Vec(1.0, 0.0, 0.0).IsEqual(gp_Vec(0.0, 1.0, 0.0), 1e-7, 1e-3));
  EXPECT_TRUE(gp_Vec(1.0, 0.0, 0.0).IsEqual(gp_Vec(0.0, 1.0, 0.0), 1e-7, 2.0));
  // The length bound is inclusive: |1.5 - 1| = 0.5 exactly, and the angle is exactly 0.
  EXPECT_TRUE(gp_Vec(1.0, 0.0, 0.0).IsEqual(gp_Vec(1.5, 0.0, 0.0), 0.5, 0.0));
  EXPECT_FALSE(gp_Vec(1.0, 0.0, 0.0).IsEqual(gp_Vec(1.5, 0.0, 0.0), 0.25, 1.0));
  // A null vector is not an error here: it is below any non-negative tolerance.
  EXPECT_TRUE(gp_Vec(0.0, 0.0, 0.0).IsEqual(gp_Vec(0.0, 0.0, 0.0), 0.0, 0.0));
}

TEST(gp_Vec, IsNormalOppositeParallel)
{
  const gp_Vec anX(1.0, 0.0, 0.0);
  EXPECT_TRUE(anX.IsNormal(gp_Vec(0.0, 0.0, 4.0), 0.0));
  EXPECT_FALSE(anX.IsNormal(gp_Vec(1.0, 1.0, 0.0), 0.1));
  EXPECT_TRUE(anX.IsOpposite(gp_Vec(-3.0, 0.0, 0.0), 0.0));
  EXPECT_FALSE(anX.IsOpposite(gp_Vec(3.0, 0.0, 0.0), 0.1));
  EXPECT_TRUE(anX.IsParallel(gp_Vec(-3.0, 0.0, 0.0), 0.0));
  EXPECT_TRUE(anX.IsParallel(gp_Vec(3.0, 0.0, 0.0), 0.0));
  EXPECT_FALSE(anX.IsParallel(gp_Vec(0.0, 3.0, 0.0), 0.1));
}

TEST(gp_Vec, MirrorThroughVectorLine)
{
  // Through the X line: the Y and Z components flip. Entries of 2 n n^T - I are exact here.
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(gp_Vec(4.0, 0.0, 0.0)), 1.0, -2.0, -3.0);
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(gp_Vec(0.0, 0.0, -5.0)), -1.0, -2.0, 3.0);
  // A line of length <= Resolution() (or NaN) leaves the vector untouched.
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(gp_Vec(0.0, 0.0, 0.0)), 1.0, 2.0, 3.0);
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(gp_Vec(DBL_MIN, 0.0, 0.0)), 1.0, 2.0, 3.0);
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(gp_Vec(kNaN, 0.0, 0.0)), 1.0, 2.0, 3.0);
  // A vector mirrored through its own line is unchanged.
  gp_Vec aV(0.0, 3.0, 0.0);
  aV.Mirror(aV);
  expectBits(aV, 0.0, 3.0, 0.0);
}

TEST(gp_Vec, MirrorThroughAxisAndPlane)
{
  const gp_Ax1 anAxisY(gp_Pnt(5.0, 5.0, 5.0), gp_Dir(0.0, 1.0, 0.0));
  expectBits(gp_Vec(1.0, 2.0, 3.0).Mirrored(anAxisY), -1.0, 2.0, -3.0);
  const gp_Ax2 aPlaneXY(gp_Pnt(0.0, 0.0, 9.0), gp_Dir(0.0, 0.0, 1.0));
  // In-plane line from N ^ (N ^ v) = -(1, 2, 0): the line mirror keeps X and Y and flips Z.
  const gp_Vec aMirrored = gp_Vec(1.0, 2.0, 3.0).Mirrored(aPlaneXY);
  // sqrt(5) is rounded, so the unit line (A, B, C) = (-1, -2, 0) / sqrt(5) is off by an ulp: the reflection
  // formula, evaluated as documented, gives a few ulps off (1, 2, -3).
  const double aLength = std::sqrt(1.0 + 4.0 + 0.0);
  const double anA = -1.0 / aLength, aB = -2.0 / aLength, aC = 0.0 / aLength;
  const double anM1 = 2.0 * anA * aB, anM2 = 2.0 * anA * aC, anM3 = 2.0 * aB * aC;
  expectBits(aMirrored, (2.0 * anA * anA - 1.0) * 1.0 + anM1 * 2.0 + anM2 * 3.0,
             anM1 * 1.0 + (2.0 * aB * aB - 1.0) * 2.0 + anM3 * 3.0,
             anM2 * 1.0 + anM3 * 2.0 + (2.0 * aC * aC - 1.0) * 3.0);
  // Along the normal the cross product vanishes and the vector is simply reversed (+0 becomes -0).
  expectBits(gp_Vec(0.0, 0.0, 2.0).Mirrored(aPlaneXY), -0.0, -0.0, -2.0);
}

TEST(gp_Vec, TransformByForm)
{
  const gp_Vec aV(1.0, -2.0, 4.0);
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(10.0, 20.0, 30.0));
  expectBits(aV.Transformed(aT), 1.0, -2.0, 4.0);
  aT.SetMirror(gp_Pnt(3.0, 3.0, 3.0));
  expectBits(aV.Transformed(aT), -1.0, 2.0, -4.0);
  aT.SetScale(gp_Pnt(1.0, 1.0, 1.0), -0.5);
  expectBits(aV.Transformed(aT), -0.5, 1.0, -2.0);
  // A quarter turn about Z: (x, y) -> (-y, x), up to the 2^-53 that 1 - (1 - cos(pi/2)) leaves on the matrix
  // diagonal: (1, -2, 4) goes to (2 + 2^-53 = 2, 1 - 2^-52, 4).
  aT.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), M_PI_2);
  const gp_Vec aTurned = aV.Transformed(aT);
  expectBits(aTurned, 2.0, 1.0 - std::ldexp(1.0, -52), 4.0);
  const tkml_test::Triple anExpected =
      tkml_test::rotatedVector(tkml_test::rotationAbout({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, M_PI_2), {1.0, -2.0, 4.0});
  expectBits(aTurned, anExpected.x, anExpected.y, anExpected.z);
  gp_Vec aRotated = aV;
  aRotated.Rotate(gp_Ax1(gp_Pnt(7.0, 7.0, 7.0), gp_Dir(0.0, 0.0, 1.0)), M_PI_2);
  expectBits(aRotated, aTurned.X(), aTurned.Y(), aTurned.Z());
  expectBits(aV.Rotated(gp_Ax1(gp_Pnt(), gp_Dir(0.0, 0.0, 1.0)), M_PI_2), aTurned.X(), aTurned.Y(), aTurned.Z());
  expectBits(aV.Scaled(3.0), 3.0, -6.0, 12.0);
}

TEST(gp_Vec, DumpJson)
{
  std::stringstream aStream;
  gp_Vec(1.0, 0.5, 1e-300).DumpJson(aStream);
  EXPECT_EQ("\"gp_Vec\": [1, 0.5, 1e-300]", aStream.str());
  // A second record in a readable stream with unread text gets the ", " separator.
  gp_Vec(-0.0, kInf, -kInf).DumpJson(aStream);
  EXPECT_EQ("\"gp_Vec\": [1, 0.5, 1e-300], \"gp_Vec\": [-0, inf, -inf]", aStream.str());
  // An output-only stream cannot be read back, so no separator is written.
  std::ostringstream anOut;
  gp_Vec(1.0, 2.0, 3.0).DumpJson(anOut);
  gp_Vec(1.0, 2.0, 3.0).DumpJson(anOut, 5);
  EXPECT_EQ("\"gp_Vec\": [1, 2, 3]\"gp_Vec\": [1, 2, 3]", anOut.str());
}
