// TKMath-lite unit tests: the index accessors of the plane coordinates with the range checks compiled out
// (-DNo_Exception).
//
// This file is its own executable, built with No_Exception, so the header-inline checks are gone. The accessors
// must still stay inside the object: any index outside 1..2 addresses Y. The sanitizer build runs it under ASan.
#include "gp_XY.hxx"

#include <gtest/gtest.h>

#include <climits>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
//! Indices outside 1..2 that a caller might pass: just outside, negative, and the extremes of int.
const int kOutside[] = {0, 3, -1, INT_MIN, INT_MAX};
} // namespace

TEST(NoException_gp_XY, CoordOutsideRangeReadsY)
{
  const gp_XY aV(1.5, -2.5);
  for (const int anIndex : kOutside)
  {
    EXPECT_EQ(aV.Coord(anIndex), -2.5) << "index " << anIndex;
  }
  EXPECT_EQ(aV.Coord(1), 1.5);
  EXPECT_EQ(aV.Coord(2), -2.5);
}

TEST(NoException_gp_XY, SetCoordOutsideRangeWritesY)
{
  for (const int anIndex : kOutside)
  {
    gp_XY aV(1.5, -2.5);
    aV.SetCoord(anIndex, 7.0);
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), 7.0) << "index " << anIndex;
  }
}

TEST(NoException_gp_XY, ChangeCoordOutsideRangeIsY)
{
  for (const int anIndex : kOutside)
  {
    gp_XY aV(1.5, -2.5);
    Standard_Real& aRef = aV.ChangeCoord(anIndex);
    EXPECT_EQ(&aRef, &aV.ChangeCoord(2)) << "index " << anIndex;
    aRef = -9.0;
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), -9.0) << "index " << anIndex;
  }
}

TEST(NoException_gp_XY, NormalizedOfANullPairDividesByZero)
{
  // The check is gone: 0 / 0.
  const gp_XY aUnit = gp_XY(0.0, 0.0).Normalized();
  EXPECT_NE(aUnit.X(), aUnit.X());
}
