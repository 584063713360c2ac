// TKMath-lite unit tests: gp_Mat's index accessors with the range checks compiled out (-DNo_Exception).
//
// Its own executable: a row or column index outside 1..3 addresses row or column 3, never memory outside the
// matrix (the sanitizer build runs it under ASan).
#include "gp_Mat.hxx"

#include <gtest/gtest.h>

#include <climits>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
//! Indices a caller might pass: the valid ones, just outside, negative, and the extremes of int.
const int kIndices[] = {1, 2, 3, 0, 4, -1, INT_MIN, INT_MAX};

//! Where an index lands with the check compiled out: itself inside 1..3, else 3.
int landing(const int theIndex) { return theIndex >= 1 && theIndex <= 3 ? theIndex : 3; }

//! Entry (r, c) of the test matrix is 10 r + c, so every entry tells where it was read from.
gp_Mat numbered() { return gp_Mat(11, 12, 13, 21, 22, 23, 31, 32, 33); }
} // namespace

TEST(NoException_gp_Mat, ValueOutsideRangeReadsRowOrColumnThree)
{
  const gp_Mat aM = numbered();
  for (const int aRow : kIndices)
  {
    for (const int aCol : kIndices)
    {
      const double anExpected = 10.0 * landing(aRow) + landing(aCol);
      EXPECT_EQ(aM.Value(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
      EXPECT_EQ(aM(aRow, aCol), anExpected) << "(" << aRow << ", " << aCol << ")";
    }
  }
}

TEST(NoException_gp_Mat, WritesOutsideRangeLandInRowOrColumnThree)
{
  for (const int aRow : kIndices)
  {
    for (const int aCol : kIndices)
    {
      gp_Mat aSet = numbered(), aChanged = numbered(), aCalled = numbered();
      aSet.SetValue(aRow, aCol, -1.0);
      aChanged.ChangeValue(aRow, aCol) = -1.0;
      aCalled(aRow, aCol) = -1.0;
      for (int r = 1; r <= 3; ++r)
      {
        for (int c = 1; c <= 3; ++c)
        {
          const bool aHit = r == landing(aRow) && c == landing(aCol);
          const double anExpected = aHit ? -1.0 : 10.0 * r + c;
          EXPECT_EQ(aSet.Value(r, c), anExpected) << "SetValue(" << aRow << ", " << aCol << ") at " << r << c;
          EXPECT_EQ(aChanged.Value(r, c), anExpected) << "ChangeValue(" << aRow << ", " << aCol << ") at " << r << c;
          EXPECT_EQ(aCalled.Value(r, c), anExpected) << "operator()(" << aRow << ", " << aCol << ") at " << r << c;
        }
      }
    }
  }
}
