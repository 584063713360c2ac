// TKMath-lite unit tests: gp_XYZ's index accessors with the range checks compiled out (-DNo_Exception).
//
// This file is its own executable, built with No_Exception, so the header-inline checks are gone. The accessors
// must still stay inside the object: any index outside 1..3 addresses Z. The sanitizer build runs it under ASan.
#include "gp_XYZ.hxx"

#include <gtest/gtest.h>

#include <climits>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
//! Indices outside 1..3 that a caller might pass: just outside, negative, and the extremes of int.
const int kOutside[] = {0, 4, -1, INT_MIN, INT_MAX};
} // namespace

TEST(NoException_gp_XYZ, CoordOutsideRangeReadsZ)
{
  const gp_XYZ aV(1.5, -2.5, 3.5);
  for (const int anIndex : kOutside)
  {
    EXPECT_EQ(aV.Coord(anIndex), 3.5) << "index " << anIndex;
  }
  EXPECT_EQ(aV.Coord(1), 1.5);
  EXPECT_EQ(aV.Coord(2), -2.5);
  EXPECT_EQ(aV.Coord(3), 3.5);
}

TEST(NoException_gp_XYZ, SetCoordOutsideRangeWritesZ)
{
  for (const int anIndex : kOutside)
  {
    gp_XYZ aV(1.5, -2.5, 3.5);
    aV.SetCoord(anIndex, 7.0);
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), -2.5) << "index " << anIndex;
    EXPECT_EQ(aV.Z(), 7.0) << "index " << anIndex;
  }
}

TEST(NoException_gp_XYZ, ChangeCoordOutsideRangeIsZ)
{
  for (const int anIndex : kOutside)
  {
    gp_XYZ aV(1.5, -2.5, 3.5);
    Standard_Real& aRef = aV.ChangeCoord(anIndex);
    EXPECT_EQ(&aRef, &aV.ChangeCoord(3)) << "index " << anIndex;
    aRef = -9.0;
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), -2.5) << "index " << anIndex;
    EXPECT_EQ(aV.Z(), -9.0) << "index " << anIndex;
  }
}
