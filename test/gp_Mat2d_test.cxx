// TKMath-lite unit tests: gp_Mat2d, from first principles (no OCCT).
#include "gp_Mat2d.hxx"
#include "gp_XY.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestUlp.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();

//! sin and cos of an angle that is not a multiple of pi/2 are rounded: an entry meant to be 0 or +-1 is off by
//! a few rounding errors of 1.
const double kRotationRoundOff = 4.0 * DBL_EPSILON;

//! The four entries are the given bits, row by row (-0 differs from +0).
testing::AssertionResult sameEntries(const gp_Mat2d& theM, const double theA11, const double theA12,
                                     const double theA21, const double theA22)
{
  const double anExpected[4] = {theA11, theA12, theA21, theA22};
  for (int i = 0; i < 4; ++i)
  {
    const testing::AssertionResult aResult = tkml_test::sameBits(anExpected[i], theM.Value(i / 2 + 1, i % 2 + 1));
    if (!aResult)
    {
      return testing::AssertionFailure() << "entry (" << (i / 2 + 1) << ", " << (i % 2 + 1)
                                         << "): " << aResult.message();
    }
  }
  return testing::AssertionSuccess();
}

gp_Mat2d rows(const double theA11, const double theA12, const double theA21, const double theA22)
{
  gp_Mat2d aM;
  aM.SetRows(gp_XY(theA11, theA12), gp_XY(theA21, theA22));
  return aM;
}
} // namespace

TEST(gp_Mat2d, ConstructorsAndSetters)
{
  EXPECT_TRUE(sameEntries(gp_Mat2d(), 0.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(sameEntries(gp_Mat2d(gp_XY(1.0, 2.0), gp_XY(3.0, 4.0)), 1.0, 3.0, 2.0, 4.0));
  gp_Mat2d aM;
  aM.SetCols(gp_XY(1.0, 2.0), gp_XY(3.0, 4.0));
  EXPECT_TRUE(sameEntries(aM, 1.0, 3.0, 2.0, 4.0));
  aM.SetRows(gp_XY(1.0, 2.0), gp_XY(3.0, 4.0));
  EXPECT_TRUE(sameEntries(aM, 1.0, 2.0, 3.0, 4.0));
  aM.SetDiagonal(-1.0, -4.0);
  EXPECT_TRUE(sameEntries(aM, -1.0, 2.0, 3.0, -4.0));
  aM.SetScale(2.5);
  EXPECT_TRUE(sameEntries(aM, 2.5, 0.0, 0.0, 2.5));
  aM.SetIdentity();
  EXPECT_TRUE(sameEntries(aM, 1.0, 0.0, 0.0, 1.0));
  aM.SetValue(1, 2, 7.0);
  aM.ChangeValue(2, 1) = 8.0;
  aM(2, 2) = 9.0;
  EXPECT_TRUE(sameEntries(aM, 1.0, 7.0, 8.0, 9.0));
  const gp_Mat2d& aConst = aM;
  EXPECT_EQ(8.0, aConst(2, 1));
}

TEST(gp_Mat2d, CompiledRowAndColumnAccessTakeAnyIndexAsTwo)
{
  gp_Mat2d aM = rows(1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(tkml_test::sameBits(1.0, aM.Column(1).X()));
  EXPECT_TRUE(tkml_test::sameBits(3.0, aM.Column(1).Y()));
  EXPECT_EQ(2.0, aM.Row(1).Y());
  for (const int anIndex : {2, 0, 3, -7, INT_MIN, INT_MAX})
  {
    EXPECT_EQ(2.0, aM.Column(anIndex).X()) << anIndex;
    EXPECT_EQ(4.0, aM.Column(anIndex).Y()) << anIndex;
    EXPECT_EQ(3.0, aM.Row(anIndex).X()) << anIndex;
    EXPECT_EQ(4.0, aM.Row(anIndex).Y()) << anIndex;
  }
  aM.SetCol(5, gp_XY(-2.0, -4.0));
  aM.SetRow(0, gp_XY(-3.0, -5.0));
  aM.SetCol(1, gp_XY(10.0, 11.0));
  EXPECT_TRUE(sameEntries(aM, 10.0, -2.0, 11.0, -5.0));
  EXPECT_EQ(-5.0, aM.Diagonal().Y());
}

TEST(gp_Mat2d, HeaderAccessorsCheckTheirIndices)
{
  gp_Mat2d aM = rows(1.0, 2.0, 3.0, 4.0);
  for (const int anIndex : {0, 3, -1, INT_MIN, INT_MAX})
  {
    EXPECT_THROW(aM.Value(anIndex, 1), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.Value(1, anIndex), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.ChangeValue(anIndex, 2), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aM.SetValue(2, anIndex, 0.0), Standard_OutOfRange) << anIndex;
  }
  EXPECT_TRUE(sameEntries(aM, 1.0, 2.0, 3.0, 4.0));
}

TEST(gp_Mat2d, RotationOfAQuarterTurn)
{
  gp_Mat2d aM;
  aM.SetRotation(M_PI_2);
  EXPECT_NEAR(0.0, aM.Value(1, 1), kRotationRoundOff);
  EXPECT_EQ(-1.0, aM.Value(1, 2));
  EXPECT_EQ(1.0, aM.Value(2, 1));
  EXPECT_NEAR(0.0, aM.Value(2, 2), kRotationRoundOff);
  aM.SetRotation(0.0);
  EXPECT_TRUE(sameEntries(aM, 1.0, -0.0, 0.0, 1.0));
}

TEST(gp_Mat2d, DeterminantAndSingularity)
{
  EXPECT_EQ(-2.0, rows(1.0, 2.0, 3.0, 4.0).Determinant());
  EXPECT_TRUE(rows(1.0, 2.0, 2.0, 4.0).IsSingular());
  EXPECT_FALSE(rows(1.0, 2.0, 3.0, 4.0).IsSingular());
  // |det| = DBL_MIN is still singular (inclusive), twice it is not.
  EXPECT_TRUE(rows(DBL_MIN, 0.0, 0.0, 1.0).IsSingular());
  EXPECT_FALSE(rows(2.0 * DBL_MIN, 0.0, 0.0, -1.0).IsSingular());
  EXPECT_FALSE(rows(std::nan(""), 0.0, 0.0, 1.0).IsSingular());
}

TEST(gp_Mat2d, EntrywiseArithmetic)
{
  const gp_Mat2d aA = rows(1.0, 2.0, 3.0, 4.0);
  const gp_Mat2d aB = rows(0.5, -1.0, 2.0, 0.0);
  EXPECT_TRUE(sameEntries(aA.Added(aB), 1.5, 1.0, 5.0, 4.0));
  EXPECT_TRUE(sameEntries(aA + aB, 1.5, 1.0, 5.0, 4.0));
  EXPECT_TRUE(sameEntries(aA.Subtracted(aB), 0.5, 3.0, 1.0, 4.0));
  EXPECT_TRUE(sameEntries(aA - aB, 0.5, 3.0, 1.0, 4.0));
  EXPECT_TRUE(sameEntries(aA.Multiplied(2.0), 2.0, 4.0, 6.0, 8.0));
  EXPECT_TRUE(sameEntries(aA * 2.0, 2.0, 4.0, 6.0, 8.0));
  EXPECT_TRUE(sameEntries(2.0 * aA, 2.0, 4.0, 6.0, 8.0));
  EXPECT_TRUE(sameEntries(aA.Divided(2.0), 0.5, 1.0, 1.5, 2.0));
  EXPECT_TRUE(sameEntries(aA / 2.0, 0.5, 1.0, 1.5, 2.0));
  gp_Mat2d aM = aA;
  aM.Add(aB);
  aM += aB;
  aM.Subtract(aB);
  aM -= aB;
  aM.Multiply(4.0);
  aM *= 0.5;
  aM.Divide(2.0);
  aM /= 1.0;
  EXPECT_TRUE(sameEntries(aM, 1.0, 2.0, 3.0, 4.0));
  // No check on division: a null divisor gives inf and NaN.
  const gp_Mat2d aQuot = rows(1.0, 0.0, -1.0, 0.0).Divided(0.0);
  EXPECT_EQ(kInf, aQuot.Value(1, 1));
  EXPECT_TRUE(std::isnan(aQuot.Value(1, 2)));
  EXPECT_EQ(-kInf, aQuot.Value(2, 1));
}

TEST(gp_Mat2d, TransposeSwapsTheOffDiagonal)
{
  gp_Mat2d aM = rows(1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(sameEntries(aM.Transposed(), 1.0, 3.0, 2.0, 4.0));
  aM.Transpose();
  EXPECT_TRUE(sameEntries(aM, 1.0, 3.0, 2.0, 4.0));
}

TEST(gp_Mat2d, Products)
{
  const gp_Mat2d aA = rows(1.0, 2.0, 3.0, 4.0);
  const gp_Mat2d aB = rows(5.0, 6.0, 7.0, 8.0);
  EXPECT_TRUE(sameEntries(aA.Multiplied(aB), 19.0, 22.0, 43.0, 50.0));
  EXPECT_TRUE(sameEntries(aA * aB, 19.0, 22.0, 43.0, 50.0));
  gp_Mat2d aM = aA;
  aM.Multiply(aB);
  EXPECT_TRUE(sameEntries(aM, 19.0, 22.0, 43.0, 50.0));
  aM = aA;
  aM.PreMultiply(aB);
  EXPECT_TRUE(sameEntries(aM, 23.0, 34.0, 31.0, 46.0));
}

TEST(gp_Mat2d, SelfProductIsNotTheSquare)
{
  // Multiply(itself) stores the new M12 before it forms M22 from it; PreMultiply does the same with M21.
  // For rows (1, 2), (3, 4) the square is (7, 10), (15, 22).
  gp_Mat2d aM = rows(1.0, 2.0, 3.0, 4.0);
  aM.Multiply(aM);
  // M12' = 1*2 + 2*4 = 10, M22 = 3*M12' + 4*4 = 46.
  EXPECT_TRUE(sameEntries(aM, 7.0, 10.0, 15.0, 46.0));
  aM = rows(1.0, 2.0, 3.0, 4.0);
  aM.PreMultiply(aM);
  // M21' = 3*1 + 4*3 = 15, M12 = 1*2 + 2*4 = 10, M22 = M21'*2 + 4*4 = 46.
  EXPECT_TRUE(sameEntries(aM, 7.0, 10.0, 15.0, 46.0));
}

TEST(gp_Mat2d, InverseAndItsSingularCase)
{
  const gp_Mat2d aA = rows(4.0, 7.0, 2.0, 6.0); // det 10
  EXPECT_TRUE(sameEntries(aA.Inverted(), 0.6000000000000001, -0.7000000000000001, -0.2, 0.4));
  gp_Mat2d aM = rows(2.0, 0.0, 0.0, 4.0);
  aM.Invert();
  EXPECT_TRUE(sameEntries(aM, 0.5, -0.0, -0.0, 0.25));
  // No test: a null determinant gives infinities and NaN (0 * inf).
  aM = rows(1.0, 2.0, 2.0, 4.0);
  aM.Invert();
  EXPECT_TRUE(std::isinf(aM.Value(1, 1)));
  aM = gp_Mat2d();
  aM.Invert();
  EXPECT_TRUE(std::isnan(aM.Value(1, 1)));
}

TEST(gp_Mat2d, PowersBySquaring)
{
  const gp_Mat2d aShear = rows(1.0, 1.0, 0.0, 1.0);
  EXPECT_TRUE(sameEntries(aShear.Powered(0), 1.0, 0.0, 0.0, 1.0));
  EXPECT_TRUE(sameEntries(aShear.Powered(1), 1.0, 1.0, 0.0, 1.0));
  EXPECT_TRUE(sameEntries(aShear.Powered(5), 1.0, 5.0, 0.0, 1.0));
  EXPECT_TRUE(sameEntries(aShear.Powered(-1), 1.0, -1.0, -0.0, 1.0));
  EXPECT_TRUE(sameEntries(aShear.Powered(-3), 1.0, -3.0, -0.0, 1.0));
  gp_Mat2d aM = rows(2.0, 0.0, 0.0, 0.5);
  aM.Power(10);
  EXPECT_TRUE(sameEntries(aM, 1024.0, 0.0, 0.0, 1.0 / 1024.0));
  // The squares P*P are self-products: for a general matrix n = 2 is M * P (an ordinary product), n = 3 is
  // M * (P * P) with the self-product, whose M22 differs from the true cube's.
  const gp_Mat2d aB = rows(1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(sameEntries(aB.Powered(2), 7.0, 10.0, 15.0, 22.0));
  // P*P = (7, 10), (15, 46); B * that = (37, 102), (81, 214).
  EXPECT_TRUE(sameEntries(aB.Powered(3), 37.0, 102.0, 81.0, 214.0));
}
