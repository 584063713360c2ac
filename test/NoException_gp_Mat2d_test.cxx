// TKMath-lite unit tests: the index accessors of the plane matrices and transformations with the range checks
// compiled out (-DNo_Exception).
//
// Its own executable. A row or column outside 1..2 addresses row (column) 2, never memory outside the object (the
// sanitizer build runs it under ASan).
#include "gp_GTrsf2d.hxx"
#include "gp_Mat2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "gp_XY.hxx"

#include <gtest/gtest.h>

#include <climits>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
const int kIndices[] = {1, 2, 0, 3, -1, INT_MIN, INT_MAX};

int landing(const int theIndex) { return theIndex == 1 ? 1 : 2; }

//! The matrix with rows (1, 2), (3, 4).
gp_Mat2d sample()
{
  gp_Mat2d aM;
  aM.SetRows(gp_XY(1.0, 2.0), gp_XY(3.0, 4.0));
  return aM;
}

double sampleEntry(const int theRow, const int theCol) { return 2.0 * (landing(theRow) - 1) + landing(theCol); }
} // namespace

TEST(NoException_gp_Mat2d, ValueOutsideRangeStaysInsideTheMatrix)
{
  const gp_Mat2d aM = sample();
  for (const int aRow : kIndices)
  {
    for (const int aCol : kIndices)
    {
      EXPECT_EQ(aM.Value(aRow, aCol), sampleEntry(aRow, aCol)) << "(" << aRow << ", " << aCol << ")";
      EXPECT_EQ(aM(aRow, aCol), sampleEntry(aRow, aCol)) << "(" << aRow << ", " << aCol << ")";
    }
  }
}

TEST(NoException_gp_Mat2d, SetValueAndChangeValueOutsideRangeWriteRowOrColumnTwo)
{
  for (const int aRow : kIndices)
  {
    for (const int aCol : kIndices)
    {
      gp_Mat2d aM = sample();
      aM.SetValue(aRow, aCol, -1.0);
      EXPECT_EQ(aM.Value(landing(aRow), landing(aCol)), -1.0) << "(" << aRow << ", " << aCol << ")";
      gp_Mat2d aN = sample();
      aN.ChangeValue(aRow, aCol) = -2.0;
      aN(aRow, aCol) += 1.0;
      EXPECT_EQ(aN.Value(landing(aRow), landing(aCol)), -1.0) << "(" << aRow << ", " << aCol << ")";
    }
  }
}

TEST(NoException_gp_Mat2d, TransformationValueOutsideRangeStaysInsideTheObject)
{
  // A translation by (4, 5) scaled by 2 about the origin: Value(r, c) is 2 delta(r, c) for c < 3 and the
  // translation (8, 10) for c >= 3; a column below 1 reads column 2, a row outside 1..2 row 2.
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(4.0, 5.0));
  gp_Trsf2d aScale;
  aScale.SetScale(gp_Pnt2d(0.0, 0.0), 2.0);
  aT.PreMultiply(aScale);
  const double kTranslation[2] = {8.0, 10.0};
  const int kCols[] = {1, 2, 3, 0, 4, -1, INT_MIN, INT_MAX};
  for (const int aRow : kIndices)
  {
    for (const int aCol : kCols)
    {
      const int r = landing(aRow);
      const bool isTranslation = aCol >= 3;
      const double anExpected = isTranslation ? kTranslation[r - 1] : (r == landing(aCol) ? 2.0 : 0.0);
      EXPECT_EQ(aT.Value(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
    }
  }
}

TEST(NoException_gp_Mat2d, GeneralTransformationAccessorsOutsideRangeStayInsideTheObject)
{
  // rows (1, 2), (3, 4), translation (5, 6); only column 3 is the translation, any other column outside 1..2
  // addresses matrix column 2, and a row outside 1..2 row 2.
  const gp_GTrsf2d aG(sample(), gp_XY(5.0, 6.0));
  const int kCols[] = {1, 2, 3, 0, 4, -1, INT_MIN, INT_MAX};
  for (const int aRow : kIndices)
  {
    for (const int aCol : kCols)
    {
      const double anExpected = aCol == 3 ? 4.0 + landing(aRow) : sampleEntry(aRow, aCol);
      EXPECT_EQ(aG.Value(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
      EXPECT_EQ(aG(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
      gp_GTrsf2d aH = aG;
      aH.SetValue(aRow, aCol, -1.0);
      EXPECT_EQ(aH.Value(landing(aRow), aCol == 3 ? 3 : landing(aCol)), -1.0) << "(" << aRow << ", " << aCol << ")";
    }
  }
}
