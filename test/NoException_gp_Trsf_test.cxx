// TKMath-lite unit tests: gp_Trsf::Value with the range check compiled out (-DNo_Exception).
//
// Its own executable. Columns below 4 read the scaled matrix, columns from 4 up the translation, as OCCT's
// unchecked code does; a row (or matrix column) outside 1..3 then addresses row (column) 3, never memory
// outside the object (the sanitizer build runs it under ASan).
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"

#include <gtest/gtest.h>

#include <climits>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
const int kRows[] = {1, 2, 3, 0, 4, -1, INT_MIN, INT_MAX};
const int kCols[] = {1, 2, 3, 4, 0, 5, -1, INT_MIN, INT_MAX};

int landing(const int theIndex) { return theIndex >= 1 && theIndex <= 3 ? theIndex : 3; }
} // namespace

TEST(NoException_gp_Trsf, ValueOutsideRangeStaysInsideTheObject)
{
  // A translation by (4, 5, 6) scaled by 2 about the origin: Value(r, c) is 2 delta(r, c) for c < 4 and the
  // translation (scaled: 8, 10, 12) for c >= 4.
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(4.0, 5.0, 6.0));
  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(0.0, 0.0, 0.0), 2.0);
  aT.PreMultiply(aScale);
  const double kTranslation[3] = {8.0, 10.0, 12.0};
  for (const int aRow : kRows)
  {
    for (const int aCol : kCols)
    {
      const int r = landing(aRow);
      const double anExpected = aCol < 4 ? (r == landing(aCol) ? 2.0 : 0.0) : kTranslation[r - 1];
      EXPECT_EQ(aT.Value(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
    }
  }
}
