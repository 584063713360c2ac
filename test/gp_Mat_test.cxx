// TKMath-lite unit tests: gp_Mat, from first principles (no OCCT).
#include "gp_Mat.hxx"
#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include <gtest/gtest.h>

#include "TestRotationBits.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();

std::string hex(const double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

//! Bit-exact equality of all nine entries (row by row), with hex in the message.
void expectBits(const gp_Mat& theM, const double (&theExpected)[9])
{
  for (int i = 0; i < 9; ++i)
  {
    const double aGot = theM.Value(i / 3 + 1, i % 3 + 1);
    EXPECT_TRUE(std::memcmp(&aGot, &theExpected[i], sizeof(double)) == 0)
        << "entry (" << (i / 3 + 1) << ", " << (i % 3 + 1) << "): expected " << hex(theExpected[i]) << ", got "
        << hex(aGot);
  }
}

//! The nine entries as a row-by-row list.
void expectBits(const gp_Mat& theM, const tkml_test::Matrix3& theExpected)
{
  expectBits(theM,
             {theExpected.m[0][0], theExpected.m[0][1], theExpected.m[0][2], theExpected.m[1][0], theExpected.m[1][1],
              theExpected.m[1][2], theExpected.m[2][0], theExpected.m[2][1], theExpected.m[2][2]});
}

//! Equal values entry by entry, -0 and +0 alike.
void expectValues(const gp_Mat& theM, const double (&theExpected)[9])
{
  for (int i = 0; i < 9; ++i)
  {
    EXPECT_EQ(theExpected[i], theM.Value(i / 3 + 1, i % 3 + 1))
        << "entry (" << (i / 3 + 1) << ", " << (i % 3 + 1) << ")";
  }
}

//! The product row by column, each entry summed left to right (gp_Mat::Multiplied).
tkml_test::Matrix3 product(const gp_Mat& theA, const gp_Mat& theB)
{
  tkml_test::Matrix3 aResult;
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 3; ++j)
    {
      aResult.m[i - 1][j - 1] = theA.Value(i, 1) * theB.Value(1, j) + theA.Value(i, 2) * theB.Value(2, j) +
                                theA.Value(i, 3) * theB.Value(3, j);
    }
  }
  return aResult;
}

const gp_Mat kSample(2, 0, 1, 1, 3, 0, 0, 1, 4); // det = 2*12 - 0 + 1*1 = 25
} // namespace

TEST(gp_Mat, ConstructorsStoreRowByRow)
{
  expectBits(gp_Mat(), {0, 0, 0, 0, 0, 0, 0, 0, 0});
  expectBits(gp_Mat(1, 2, 3, 4, 5, 6, 7, 8, 9), {1, 2, 3, 4, 5, 6, 7, 8, 9});
  // The gp_XYZ constructor takes columns.
  expectBits(gp_Mat(gp_XYZ(1, 4, 7), gp_XYZ(2, 5, 8), gp_XYZ(3, 6, 9)), {1, 2, 3, 4, 5, 6, 7, 8, 9});
}

TEST(gp_Mat, RowsColumnsAndOutOfRangeIndicesPickTheThird)
{
  gp_Mat aM(1, 2, 3, 4, 5, 6, 7, 8, 9);
  EXPECT_EQ(gp_XYZ(2, 5, 8).X(), aM.Column(2).X());
  EXPECT_EQ(8.0, aM.Column(2).Z());
  EXPECT_EQ(9.0, aM.Column(0).Z()); // not checked: the third column
  EXPECT_EQ(6.0, aM.Column(-7).Y());
  EXPECT_EQ(4.0, aM.Row(2).X());
  EXPECT_EQ(7.0, aM.Row(4).X()); // the third row
  EXPECT_EQ(5.0, aM.Diagonal().Y());
  aM.SetCol(4, gp_XYZ(-1, -2, -3)); // no exception
  expectBits(aM, {1, 2, -1, 4, 5, -2, 7, 8, -3});
  aM.SetRow(INT_MIN, gp_XYZ(0, 0, 0));
  expectBits(aM, {1, 2, -1, 4, 5, -2, 0, 0, 0});
  aM.SetRow(1, gp_XYZ(9, 9, 9));
  aM.SetCol(2, gp_XYZ(5, 5, 5));
  expectBits(aM, {9, 5, 9, 4, 5, -2, 0, 5, 0});
  aM.SetRows(gp_XYZ(1, 2, 3), gp_XYZ(4, 5, 6), gp_XYZ(7, 8, 9));
  expectBits(aM, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  aM.SetCols(gp_XYZ(1, 2, 3), gp_XYZ(4, 5, 6), gp_XYZ(7, 8, 9));
  expectBits(aM, {1, 4, 7, 2, 5, 8, 3, 6, 9});
}

TEST(gp_Mat, ValueChecksItsIndices)
{
  gp_Mat aM = kSample;
  EXPECT_EQ(1.0, aM.Value(1, 3));
  EXPECT_EQ(1.0, aM(3, 2));
  aM.ChangeValue(2, 2) = 7.0;
  aM(3, 3) = 8.0;
  aM.SetValue(1, 1, -1.0);
  expectBits(aM, {-1, 0, 1, 1, 7, 0, 0, 1, 8});
  const int kBad[] = {0, 4, -1, INT_MIN, INT_MAX};
  for (const int anIndex : kBad)
  {
    EXPECT_THROW(aM.Value(anIndex, 1), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.Value(1, anIndex), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.ChangeValue(anIndex, 2), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.SetValue(2, anIndex, 0.0), Standard_OutOfRange) << anIndex;
  }
}

TEST(gp_Mat, CrossMatrixActsAsCrossProduct)
{
  gp_Mat aK;
  const gp_XYZ aRef(1, 2, 3), aV(-4, 5, 0.5);
  aK.SetCross(aRef);
  const gp_XYZ aByMatrix = aK * aV;
  const gp_XYZ aDirect = aRef ^ aV;
  EXPECT_EQ(aDirect.X(), aByMatrix.X());
  EXPECT_EQ(aDirect.Y(), aByMatrix.Y());
  EXPECT_EQ(aDirect.Z(), aByMatrix.Z());
  // The diagonal is +0 and negated zeros are -0.
  aK.SetCross(gp_XYZ(0, 0, 0));
  expectBits(aK, {0, -0.0, 0, 0, 0, -0.0, -0.0, 0, 0});
}

TEST(gp_Mat, DotMatrixIsTheOuterProduct)
{
  gp_Mat aM;
  aM.SetDot(gp_XYZ(1, 2, 3));
  expectBits(aM, {1, 2, 3, 2, 4, 6, 3, 6, 9});
}

TEST(gp_Mat, IdentityScaleAndDiagonal)
{
  gp_Mat aM = kSample;
  aM.SetIdentity();
  expectBits(aM, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  aM.SetScale(-2.0);
  expectBits(aM, {-2, 0, 0, 0, -2, 0, 0, 0, -2});
  aM = kSample;
  aM.SetDiagonal(7, 8, 9);
  expectBits(aM, {7, 0, 1, 1, 8, 0, 0, 1, 9});
}

TEST(gp_Mat, RotationAboutZByAQuarterTurn)
{
  gp_Mat aM;
  aM.SetRotation(gp_XYZ(0, 0, 2), M_PI / 2);
  // 1 - cos(pi/2) rounds to 1 - 2^-53: the diagonal keeps 1 - (1 - 2^-53) = 2^-53 where 0 is meant
  const double aResidue = std::ldexp(1.0, -53);
  expectBits(aM, {aResidue, -1, 0, 1, aResidue, 0, 0, 0, 1});
  expectBits(aM, tkml_test::rotationMatrix(0, 0, 2, M_PI / 2));
  // Off-diagonal zeros come out +0: the identity's +0 is added after the sine term.
  EXPECT_FALSE(std::signbit(aM.Value(1, 3)));
  EXPECT_FALSE(std::signbit(aM.Value(3, 1)));
  // Angle 0: exactly the identity.
  aM.SetRotation(gp_XYZ(1, 1, 1), 0.0);
  expectBits(aM, {1, 0, 0, 0, 1, 0, 0, 0, 1});
}

TEST(gp_Mat, RotationByAThirdTurnPermutesTheAxes)
{
  // 2*pi/3 about (1, 1, 1) sends x to y, y to z, z to x.
  gp_Mat aM;
  aM.SetRotation(gp_XYZ(1, 1, 1), 2.0 * M_PI / 3.0);
  // the permutation up to the roundings of 1/sqrt(3), sin and cos, whose bits follow the documented steps
  const tkml_test::Matrix3 anExpected = tkml_test::rotationMatrix(1, 1, 1, 2.0 * M_PI / 3.0);
  expectBits(aM, anExpected);
  EXPECT_LT(std::fabs(anExpected.m[0][2] - 1.0), 8.0 * DBL_EPSILON); // and that is the permutation
  EXPECT_LT(std::fabs(anExpected.m[0][0]), 8.0 * DBL_EPSILON);
  // the determinant as the header expands it, along the first row
  const double(*aE)[3] = anExpected.m;
  EXPECT_EQ(aE[0][0] * (aE[1][1] * aE[2][2] - aE[2][1] * aE[1][2]) -
                aE[0][1] * (aE[1][0] * aE[2][2] - aE[2][0] * aE[1][2]) +
                aE[0][2] * (aE[1][0] * aE[2][1] - aE[2][0] * aE[1][1]),
            aM.Determinant());
}

TEST(gp_Mat, RotationWithNullAxisGivesNaNWithoutThrowing)
{
  gp_Mat aM;
  EXPECT_NO_THROW(aM.SetRotation(gp_XYZ(0, 0, 0), 1.0));
  EXPECT_TRUE(std::isnan(aM.Value(1, 2)));
  EXPECT_TRUE(std::isnan(aM.Value(2, 2)));
}

TEST(gp_Mat, DeterminantAndSingularity)
{
  EXPECT_EQ(25.0, kSample.Determinant());
  EXPECT_FALSE(kSample.IsSingular());
  const gp_Mat aRankTwo(1, 2, 3, 2, 4, 6, 0, 1, 1);
  EXPECT_EQ(0.0, aRankTwo.Determinant());
  EXPECT_TRUE(aRankTwo.IsSingular());
  gp_Mat aTiny;
  aTiny.SetDiagonal(DBL_MIN, 1, 1);
  EXPECT_TRUE(aTiny.IsSingular()); // |det| <= Resolution() is inclusive
  aTiny.SetDiagonal(-DBL_MIN * 2, 1, 1);
  EXPECT_FALSE(aTiny.IsSingular());
}

TEST(gp_Mat, InverseTimesMatrixIsIdentity)
{
  // The adjugate of kSample is an integer matrix; dividing by 25 is exact only where the entry
  // is a multiple of 25 / 2^k, so the product is the identity up to a few roundings, whose bits are those of
  // the row-by-column sums.
  const gp_Mat anInv = kSample.Inverted();
  const gp_Mat aProduct = kSample * anInv;
  expectBits(aProduct, product(kSample, anInv));
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 3; ++j)
    {
      EXPECT_LE(std::fabs(aProduct.Value(i, j) - (i == j ? 1.0 : 0.0)), 4 * DBL_EPSILON); // and it is the identity
    }
  }
  expectBits(kSample.Inverted() * 25.0 / 25.0 * 25.0,
             {12 * (1.0 / 25.0) * 25.0, 1 * (1.0 / 25.0) * 25.0, -3 * (1.0 / 25.0) * 25.0, -4 * (1.0 / 25.0) * 25.0,
              8 * (1.0 / 25.0) * 25.0, 1 * (1.0 / 25.0) * 25.0, 1 * (1.0 / 25.0) * 25.0, -2 * (1.0 / 25.0) * 25.0,
              6 * (1.0 / 25.0) * 25.0});
  gp_Mat aM = kSample;
  aM.Invert();
  expectBits(aM, {12 * (1.0 / 25.0), 1 * (1.0 / 25.0), -3 * (1.0 / 25.0), -4 * (1.0 / 25.0), 8 * (1.0 / 25.0),
                  1 * (1.0 / 25.0), 1 * (1.0 / 25.0), -2 * (1.0 / 25.0), 6 * (1.0 / 25.0)});
}

TEST(gp_Mat, SingularInverseDoesNotThrow)
{
  gp_Mat aM(1, 2, 3, 2, 4, 6, 0, 1, 1);
  EXPECT_NO_THROW(aM.Invert());
  EXPECT_TRUE(std::isinf(aM.Value(1, 1)) || std::isnan(aM.Value(1, 1)));
  gp_Mat aZero;
  EXPECT_NO_THROW(aZero.Power(-3));
  EXPECT_TRUE(std::isnan(aZero.Value(1, 1)));
}

TEST(gp_Mat, ProductsAndPreProducts)
{
  const gp_Mat aA(1, 2, 0, 0, 1, 0, 0, 0, 1);
  const gp_Mat aB(1, 0, 0, 3, 1, 0, 0, 0, 2);
  expectBits(aA * aB, {7, 2, 0, 3, 1, 0, 0, 0, 2});
  expectBits(aA.Multiplied(aB), {7, 2, 0, 3, 1, 0, 0, 0, 2});
  gp_Mat aM = aA;
  aM.Multiply(aB);
  expectBits(aM, {7, 2, 0, 3, 1, 0, 0, 0, 2});
  aM = aA;
  aM *= aB;
  expectBits(aM, {7, 2, 0, 3, 1, 0, 0, 0, 2});
  aM = aA;
  aM.PreMultiply(aB); // B * A
  expectBits(aM, {1, 2, 0, 3, 7, 0, 0, 0, 2});
  aM = aA;
  aM.Multiply(aM); // aliasing: A * A
  expectBits(aM, {1, 4, 0, 0, 1, 0, 0, 0, 1});
}

TEST(gp_Mat, EntrywiseArithmetic)
{
  const gp_Mat aA(1, 2, 3, 4, 5, 6, 7, 8, 9);
  expectBits(aA + aA, {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(aA.Added(aA), {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(aA - aA, {0, 0, 0, 0, 0, 0, 0, 0, 0});
  expectBits(aA.Subtracted(aA), {0, 0, 0, 0, 0, 0, 0, 0, 0});
  expectBits(aA * 2.0, {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(2.0 * aA, {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(aA.Multiplied(2.0), {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(aA / 0.5, {2, 4, 6, 8, 10, 12, 14, 16, 18});
  expectBits(aA.Divided(0.5), {2, 4, 6, 8, 10, 12, 14, 16, 18});
  gp_Mat aM = aA;
  aM += aA;
  aM -= aA;
  aM *= 4.0;
  aM /= 4.0;
  aM.Add(aA);
  aM.Subtract(aA);
  aM.Multiply(3.0);
  aM.Divide(3.0);
  expectBits(aM, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  aM.Transpose();
  expectBits(aM, {1, 4, 7, 2, 5, 8, 3, 6, 9});
  expectBits(aA.Transposed(), {1, 4, 7, 2, 5, 8, 3, 6, 9});
}

TEST(gp_Mat, DivideByNearZeroThrowsConstructionError)
{
  gp_Mat aM = kSample;
  EXPECT_THROW(aM.Divide(0.0), Standard_ConstructionError);
  EXPECT_THROW(aM.Divide(-DBL_MIN), Standard_ConstructionError); // inclusive bound
  EXPECT_THROW((void)(aM / 1e-310), Standard_ConstructionError);
  EXPECT_THROW((void)aM.Divided(-0.0), Standard_ConstructionError);
  EXPECT_NO_THROW((void)aM.Divided(2.0 * DBL_MIN));
  expectBits(aM, {2, 0, 1, 1, 3, 0, 0, 1, 4}); // untouched by the failed Divide
}

TEST(gp_Mat, PowerBySquaring)
{
  const gp_Mat aShear(1, 1, 0, 0, 1, 0, 0, 0, 1); // S^n has n in entry (1, 2)
  for (int aN = -6; aN <= 6; ++aN)
  {
    // Bits for n >= 0 (products of non-negative entries: every zero is +0). Values only for n < 0: the inverse's
    // negated cofactors bring -0s, and which zeros keep their sign depends on the order of the squaring steps.
    const gp_Mat aP = aShear.Powered(aN);
    if (aN >= 0)
    {
      expectBits(aP, {1, static_cast<double>(aN), 0, 0, 1, 0, 0, 0, 1});
    }
    else
    {
      expectValues(aP, {1, static_cast<double>(aN), 0, 0, 1, 0, 0, 0, 1});
    }
  }
  // The inverse itself: a21 = -(m21 m33 - m31 m23) = -(0 - 0) = -0.
  EXPECT_TRUE(std::signbit(aShear.Powered(-1).Value(2, 1)));
  gp_Mat aM = kSample;
  aM.Power(1);
  expectBits(aM, {2, 0, 1, 1, 3, 0, 0, 1, 4});
  aM.Power(0);
  expectBits(aM, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  // Power(3) is M * (M * M); Power(4) is (M * M) * (M * M).
  const gp_Mat aSquare = kSample * kSample;
  aM = kSample;
  aM.Power(3);
  const gp_Mat aCube = kSample * aSquare;
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 3; ++j)
    {
      EXPECT_EQ(aCube(i, j), aM(i, j));
    }
  }
  aM = kSample;
  aM.Power(4);
  const gp_Mat aFourth = aSquare * aSquare;
  EXPECT_EQ(aFourth(2, 3), aM(2, 3));
  // INT_MIN and INT_MAX: 31 squarings of a rotation by pi, which is an involution.
  gp_Mat aFlip(-1, 0, 0, 0, -1, 0, 0, 0, 1);
  aFlip.Power(INT_MAX); // odd
  expectBits(aFlip, {-1, 0, 0, 0, -1, 0, 0, 0, 1});
  aFlip.Power(INT_MIN); // even, after inverting
  EXPECT_EQ(1.0, aFlip(1, 1));
  EXPECT_EQ(1.0, aFlip(2, 2));
}

TEST(gp_Mat, DumpJsonRowByRow)
{
  std::stringstream aS;
  gp_Mat(1, 2, 3, 4, 5, 6, 7, 8, -0.0).DumpJson(aS);
  EXPECT_EQ("\"gp_Mat\": [1, 2, 3, 4, 5, 6, 7, 8, -0]", aS.str());
  gp_Mat(kInf, 0, 0, 0, 0, 0, 0, 0, 0).DumpJson(aS, 3);
  EXPECT_EQ("\"gp_Mat\": [1, 2, 3, 4, 5, 6, 7, 8, -0], \"gp_Mat\": [inf, 0, 0, 0, 0, 0, 0, 0, 0]", aS.str());
  std::ostringstream anO;
  gp_Mat().DumpJson(anO);
  gp_Mat().DumpJson(anO);
  EXPECT_EQ("\"gp_Mat\": [0, 0, 0, 0, 0, 0, 0, 0, 0]\"gp_Mat\": [0, 0, 0, 0, 0, 0, 0, 0, 0]", anO.str());
}
