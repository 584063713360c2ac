// TKMath-lite unit tests: gp_XYZ, from first principles (no OCCT).
#include "gp_Mat.hxx"
#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Bit equality of the three coordinates (-0 differs from +0; any NaN matches any NaN).
void expectBits(const gp_XYZ& theV, const double theX, const double theY, const double theZ)
{
  EXPECT_TRUE(tkml_test::sameCoords(theV, theX, theY, theZ));
}
} // namespace

TEST(gp_XYZ, ConstructorsAndAccessors)
{
  expectBits(gp_XYZ(), 0.0, 0.0, 0.0);
  gp_XYZ aV(1.5, -2.0, 3.25);
  expectBits(aV, 1.5, -2.0, 3.25);
  EXPECT_EQ(1.5, aV.X());
  EXPECT_EQ(-2.0, aV.Y());
  EXPECT_EQ(3.25, aV.Z());
  double aX = 0, aY = 0, aZ = 0;
  aV.Coord(aX, aY, aZ);
  EXPECT_EQ(1.5, aX);
  EXPECT_EQ(-2.0, aY);
  EXPECT_EQ(3.25, aZ);
  EXPECT_EQ(aV.GetData(), &aV.ChangeCoord(1));
  EXPECT_EQ(aV.GetData() + 2, &aV.ChangeCoord(3));
  aV.ChangeData()[1] = 7.0;
  EXPECT_EQ(7.0, aV.Y());
}

TEST(gp_XYZ, SettersByIndexAndName)
{
  gp_XYZ aV;
  aV.SetCoord(1, 4.0);
  aV.SetCoord(2, 5.0);
  aV.SetCoord(3, 6.0);
  expectBits(aV, 4.0, 5.0, 6.0);
  aV.SetX(-0.0);
  aV.SetY(kInf);
  aV.SetZ(1e-310);
  expectBits(aV, -0.0, kInf, 1e-310);
  aV.SetCoord(1.0, 2.0, 3.0);
  expectBits(aV, 1.0, 2.0, 3.0);
  aV.ChangeCoord(2) = 9.0;
  EXPECT_EQ(9.0, aV.Coord(2));
}

TEST(gp_XYZ, IndexOutsideOneToThreeThrowsOutOfRange)
{
  gp_XYZ aV(1, 2, 3);
  const int kBad[] = {0, 4, -1, INT_MIN, INT_MAX};
  for (const int anIndex : kBad)
  {
    EXPECT_THROW(aV.Coord(anIndex), Standard_OutOfRange) << "index " << anIndex;
    EXPECT_THROW(aV.SetCoord(anIndex, 0.0), Standard_OutOfRange) << "index " << anIndex;
    EXPECT_THROW(aV.ChangeCoord(anIndex), Standard_OutOfRange) << "index " << anIndex;
  }
  expectBits(aV, 1, 2, 3);
}

TEST(gp_XYZ, ModulusOfPythagoreanQuadruple)
{
  // 2^2 + 3^2 + 6^2 = 7^2: every step exact.
  const gp_XYZ aV(2, -3, 6);
  EXPECT_EQ(49.0, aV.SquareModulus());
  EXPECT_EQ(7.0, aV.Modulus());
  // No scaling: squares of 1e200 overflow to inf, those of 1e-200 underflow to 0.
  EXPECT_EQ(kInf, gp_XYZ(1e200, 0, 0).Modulus());
  EXPECT_EQ(0.0, gp_XYZ(1e-200, 0, 0).Modulus());
}

TEST(gp_XYZ, IsEqualBoundIsInclusiveAndNaNNeverFails)
{
  const gp_XYZ aV(1.0, 2.0, 3.0);
  EXPECT_TRUE(aV.IsEqual(gp_XYZ(1.5, 2.0, 3.0), 0.5)); // exactly at the tolerance
  EXPECT_FALSE(aV.IsEqual(gp_XYZ(1.5, 2.0, 3.0), std::nextafter(0.5, 0.0)));
  EXPECT_TRUE(aV.IsEqual(aV, 0.0));                                 // tol = 0 accepts an exact copy
  EXPECT_FALSE(aV.IsEqual(gp_XYZ(1.0, 2.0, 3.5), 0.25));            // the last coordinate is tested too
  EXPECT_TRUE(aV.IsEqual(gp_XYZ(kNaN, 2.0, 3.0), 0.0));             // NaN difference: not > tol
  EXPECT_TRUE(aV.IsEqual(gp_XYZ(100, 200, 300), kNaN));             // NaN tolerance accepts everything
  EXPECT_FALSE(aV.IsEqual(aV, -1.0));                               // negative tolerance rejects even equality
  EXPECT_TRUE(gp_XYZ(kInf, 0, 0).IsEqual(gp_XYZ(kInf, 0, 0), 0.0)); // inf - inf is NaN
}

TEST(gp_XYZ, AddSubtractMultiplyDivide)
{
  const gp_XYZ aA(1, 2, 3), aB(4, -5, 6);
  expectBits(aA + aB, 5, -3, 9);
  expectBits(aA.Added(aB), 5, -3, 9);
  expectBits(aA - aB, -3, 7, -3);
  expectBits(aA.Subtracted(aB), -3, 7, -3);
  expectBits(aA * 2.0, 2, 4, 6);
  expectBits(2.0 * aA, 2, 4, 6);
  expectBits(aA.Multiplied(aB), 4, -10, 18);
  expectBits(aA / 4.0, 0.25, 0.5, 0.75);
  expectBits(aA.Divided(0.0), kInf, kInf, kInf); // no check in Divide
  EXPECT_EQ(4.0 - 10.0 + 18.0, aA.Dot(aB));
  EXPECT_EQ(aA.Dot(aB), aA * aB);

  gp_XYZ aV = aA;
  aV += aB;
  aV -= aB;
  expectBits(aV, 1, 2, 3);
  aV *= 3.0;
  aV /= 3.0;
  expectBits(aV, 1, 2, 3);
  aV *= aB;
  expectBits(aV, 4, -10, 18);
  aV.Add(aA);
  aV.Subtract(aA);
  aV.Multiply(0.5);
  aV.Divide(0.5);
  aV.Multiply(gp_XYZ(1, 1, 1));
  expectBits(aV, 4, -10, 18);
  aV.Reverse();
  expectBits(aV, -4, 10, -18);
  expectBits(gp_XYZ(0, 1, 2).Reversed(), -0.0, -1, -2);
}

TEST(gp_XYZ, CrossProductsOfTheBasis)
{
  const gp_XYZ aX(1, 0, 0), aY(0, 1, 0), aZ(0, 0, 1);
  expectBits(aX ^ aY, 0, 0, 1);
  expectBits(aY.Crossed(aZ), 1, 0, 0);
  expectBits(aZ.Crossed(aX), 0, 1, 0);
  gp_XYZ aV = aX;
  aV ^= aY;
  expectBits(aV, 0, 0, 1);
  aV = aX;
  aV.Cross(aV); // self-cross reads the old values for all three
  expectBits(aV, 0, 0, 0);
  EXPECT_EQ(1.0, aX.CrossMagnitude(aY));
  EXPECT_EQ(25.0, gp_XYZ(3, 0, 0).CrossSquareMagnitude(gp_XYZ(0, 0, 1) * 5.0 + gp_XYZ(7, 0, 0) * 0.0) / 9.0);
  // Triple products: x ^ (x ^ y) = (x.y) x - (x.x) y = -y; x . (y ^ z) = 1.
  expectBits(aX.CrossCrossed(aX, aY), 0, -1, 0);
  aV = aX;
  aV.CrossCross(aX, aY);
  expectBits(aV, 0, -1, 0);
  EXPECT_EQ(1.0, aX.DotCross(aY, aZ));
  EXPECT_EQ(-1.0, aY.DotCross(aX, aZ));
}

TEST(gp_XYZ, MatrixProductIsMatrixTimesColumn)
{
  const gp_Mat aM(1, 2, 3, 4, 5, 6, 7, 8, 10);
  const gp_XYZ aV(1, -1, 2);
  // Row i of M dotted with v: (1 - 2 + 6, 4 - 5 + 12, 7 - 8 + 20).
  expectBits(aV.Multiplied(aM), 5, 11, 19);
  expectBits(aV * aM, 5, 11, 19);
  expectBits(aM * aV, 5, 11, 19);
  gp_XYZ aW = aV;
  aW.Multiply(aM);
  expectBits(aW, 5, 11, 19);
  aW = aV;
  aW *= aM;
  expectBits(aW, 5, 11, 19);
}

TEST(gp_XYZ, NormalizeThrowsAtOrBelowResolution)
{
  gp_XYZ aV(3, 0, 4);
  aV.Normalize();
  expectBits(aV, 0.6, 0.0, 0.8);
  expectBits(gp_XYZ(0, -2, 0).Normalized(), 0, -1, 0);
  EXPECT_THROW((void)gp_XYZ(0, 0, 0).Normalized(), Standard_ConstructionError);
  gp_XYZ aZero(0, -0.0, 0);
  EXPECT_THROW(aZero.Normalize(), Standard_ConstructionError);
  // A denormal vector's modulus underflows to a value <= DBL_MIN: refused.
  EXPECT_THROW((void)gp_XYZ(1e-310, 0, 0).Normalized(), Standard_ConstructionError);
  // A NaN modulus passes the test and gives NaN.
  EXPECT_TRUE(std::isnan(gp_XYZ(kNaN, 0, 0).Normalized().X()));
}

TEST(gp_XYZ, LinearFormsSumLeftToRight)
{
  const gp_XYZ aA(1, 0, 0), aB(0, 1, 0), aC(0, 0, 1), aD(1, 1, 1);
  gp_XYZ aV;
  aV.SetLinearForm(2, aA, 3, aB, 4, aC, aD);
  expectBits(aV, 3, 4, 5);
  aV.SetLinearForm(2, aA, 3, aB, 4, aC);
  expectBits(aV, 2, 3, 4);
  aV.SetLinearForm(2, aA, 3, aB, aD);
  expectBits(aV, 3, 4, 1);
  aV.SetLinearForm(2, aA, 3, aB);
  expectBits(aV, 2, 3, 0);
  aV.SetLinearForm(2, aA, aD);
  expectBits(aV, 3, 1, 1);
  aV.SetLinearForm(aA, aD);
  expectBits(aV, 2, 1, 1);
  // Left to right: (1e16 * 1 + 1) + (-1e16) loses the 1, which another order would keep.
  aV.SetLinearForm(1e16, aA, 1.0, aA, -1e16, aA);
  EXPECT_EQ(0.0, aV.X());
}

TEST(gp_XYZ, DumpJsonUsesTheStreamFormatAndSeparators)
{
  std::stringstream aS;
  gp_XYZ(1, 0.5, 1e-300).DumpJson(aS);
  EXPECT_EQ("\"gp_XYZ\": [1, 0.5, 1e-300]", aS.str());
  gp_XYZ(-0.0, kInf, -kInf).DumpJson(aS);
  EXPECT_EQ("\"gp_XYZ\": [1, 0.5, 1e-300], \"gp_XYZ\": [-0, inf, -inf]", aS.str());

  std::ostringstream anO; // output-only buffer: no separator ever
  gp_XYZ(1, 2, 3).DumpJson(anO);
  gp_XYZ(4, 5, 6).DumpJson(anO);
  EXPECT_EQ("\"gp_XYZ\": [1, 2, 3]\"gp_XYZ\": [4, 5, 6]", anO.str());

  std::stringstream aBrace;
  aBrace << "{";
  gp_XYZ(1, 2, 3).DumpJson(aBrace);
  EXPECT_EQ("{\"gp_XYZ\": [1, 2, 3]", aBrace.str());

  std::stringstream aPrecise;
  aPrecise << std::setprecision(17);
  gp_XYZ(0.1, 0, 0).DumpJson(aPrecise);
  EXPECT_EQ("\"gp_XYZ\": [0.10000000000000001, 0, 0]", aPrecise.str());
}

TEST(gp_XYZ, InitFromJsonReadsAndAdvances)
{
  std::stringstream aS("\"gp_XYZ\": [1, 2, 3]");
  int aPos = 1;
  gp_XYZ aV;
  ASSERT_TRUE(aV.InitFromJson(aS, aPos));
  EXPECT_EQ(20, aPos); // one past the "]"
  expectBits(aV, 1, 2, 3);
}

TEST(gp_XYZ, InitFromJsonRoundTripAtFullPrecision)
{
  const gp_XYZ aSource(0.1, -kInf, 4.9e-324);
  std::stringstream aS;
  aS << std::setprecision(17);
  aSource.DumpJson(aS);
  aSource.Reversed().DumpJson(aS); // second record, after ", "
  int aPos = 1;
  gp_XYZ aFirst, aSecond;
  ASSERT_TRUE(aFirst.InitFromJson(aS, aPos));
  ASSERT_TRUE(aSecond.InitFromJson(aS, aPos));
  expectBits(aFirst, 0.1, -kInf, 4.9e-324);
  expectBits(aSecond, -0.1, kInf, -4.9e-324);
  EXPECT_EQ(static_cast<int>(aS.str().size()) + 1, aPos);
}

TEST(gp_XYZ, InitFromJsonFalseCases)
{
  gp_XYZ aV(7, 8, 9);
  int aPos = 1;
  std::stringstream anEmpty;
  EXPECT_FALSE(aV.InitFromJson(anEmpty, aPos));
  std::stringstream anOther("\"gp_Pnt\": [1, 2, 3]");
  EXPECT_FALSE(aV.InitFromJson(anOther, aPos));
  aPos = 100; // beyond the text
  std::stringstream aGood("\"gp_XYZ\": [1, 2, 3]");
  EXPECT_FALSE(aV.InitFromJson(aGood, aPos));
  EXPECT_EQ(100, aPos);
  // An unreadable second value: false, the first one already stored, pos unchanged.
  aPos = 1;
  std::stringstream aBad("\"gp_XYZ\": [5, b, 3]");
  EXPECT_FALSE(aV.InitFromJson(aBad, aPos));
  EXPECT_EQ(1, aPos);
  expectBits(aV, 5, 8, 9);
}

TEST(gp_XYZ, InitFromJsonOutOfRangeCases)
{
  const char* const kTexts[] = {"\"gp_XYZ\": [1, 2]",   // second separator missing
                                "\"gp_XYZ\": [1, 2, 3", // no "]"
                                "\"gp_XYZ\": [, 2, 3]", // empty value
                                "\"gp_XYZ\": [",        // ends at the bracket
                                ", "};                  // ends after the separator
  for (const char* aText : kTexts)
  {
    std::stringstream aS(aText);
    int aPos = 1;
    gp_XYZ aV;
    EXPECT_THROW(aV.InitFromJson(aS, aPos), Standard_OutOfRange) << aText;
    EXPECT_EQ(1, aPos) << aText;
  }
  std::stringstream aS("\"gp_XYZ\": [1, 2, 3]");
  int aPos = 0;
  gp_XYZ aV;
  EXPECT_THROW(aV.InitFromJson(aS, aPos), Standard_OutOfRange);
}
