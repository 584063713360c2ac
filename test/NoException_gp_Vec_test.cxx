// TKMath-lite unit tests: the index accessors of gp_Vec, gp_Pnt and gp_Dir with the range checks compiled out.
//
// Its own executable, built with -DNo_Exception: any index outside 1..3 addresses Z and never memory outside
// the object (the sanitizer build runs it under ASan).
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
//! Indices outside 1..3 that a caller might pass: just outside, negative, and the extremes of int.
const int kOutside[] = {0, 4, -1, INT_MIN, INT_MAX};
} // namespace

TEST(NoException_gp_Vec, CoordAndSetCoordOutsideRangeUseZ)
{
  for (const int anIndex : kOutside)
  {
    gp_Vec aV(1.5, -2.5, 3.5);
    EXPECT_EQ(aV.Coord(anIndex), 3.5) << "index " << anIndex;
    aV.SetCoord(anIndex, 7.0);
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), -2.5) << "index " << anIndex;
    EXPECT_EQ(aV.Z(), 7.0) << "index " << anIndex;
  }
}

TEST(NoException_gp_Pnt, CoordAndSetCoordOutsideRangeUseZ)
{
  for (const int anIndex : kOutside)
  {
    gp_Pnt aP(1.5, -2.5, 3.5);
    EXPECT_EQ(aP.Coord(anIndex), 3.5) << "index " << anIndex;
    aP.SetCoord(anIndex, 7.0);
    EXPECT_EQ(aP.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aP.Y(), -2.5) << "index " << anIndex;
    EXPECT_EQ(aP.Z(), 7.0) << "index " << anIndex;
  }
}

TEST(NoException_gp_Dir, CoordOutsideRangeReadsZ)
{
  const gp_Dir aD(0.0, 0.6, 0.8);
  for (const int anIndex : kOutside)
  {
    EXPECT_EQ(aD.Coord(anIndex), 0.8) << "index " << anIndex;
  }
}

TEST(NoException_gp_Dir, SetCoordOutsideRangeReplacesZThenNormalizes)
{
  // (0, 0.6, 0.8) with Z replaced by 0.8 * 0.75 = 0.6: (0, 0.6, 0.6) normalized, both non-zero parts equal.
  for (const int anIndex : kOutside)
  {
    gp_Dir aD(0.0, 0.6, 0.8);
    aD.SetCoord(anIndex, 0.6);
    EXPECT_EQ(aD.X(), 0.0) << "index " << anIndex;
    EXPECT_EQ(aD.Y(), aD.Z()) << "index " << anIndex;
    // 0.6 over the header's length sqrt(x x + y y + z z) of (0, 0.6, 0.6): a rounding or two from 1/sqrt(2)
    EXPECT_EQ(aD.Y(), 0.6 / std::sqrt(0.0 * 0.0 + 0.6 * 0.6 + 0.6 * 0.6)) << "index " << anIndex;
  }
}
