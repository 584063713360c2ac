// TKMath-lite unit tests: the index accessors of the plane coordinates (gp_XY, gp_Vec2d, gp_Pnt2d, gp_Dir2d) with
// the range checks compiled out (-DNo_Exception).
//
// This file is its own executable, built with No_Exception, so the header-inline checks are gone. The accessors
// must still stay inside the object: any index outside 1..2 addresses Y. The sanitizer build runs it under ASan.
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Vec2d.hxx"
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

TEST(NoException_gp_XY, VectorPointAndDirectionAccessorsOutsideRangeUseY)
{
  for (const int anIndex : kOutside)
  {
    gp_Vec2d aV(1.5, -2.5);
    EXPECT_EQ(aV.Coord(anIndex), -2.5) << "index " << anIndex;
    aV.SetCoord(anIndex, 4.0);
    EXPECT_EQ(aV.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aV.Y(), 4.0) << "index " << anIndex;
    gp_Pnt2d aP(1.5, -2.5);
    EXPECT_EQ(aP.Coord(anIndex), -2.5) << "index " << anIndex;
    aP.SetCoord(anIndex, 4.0);
    EXPECT_EQ(aP.X(), 1.5) << "index " << anIndex;
    EXPECT_EQ(aP.Y(), 4.0) << "index " << anIndex;
    // gp_Dir2d::SetCoord replaces Y for any index but 1, then renormalises
    gp_Dir2d aD(1.0, 0.0);
    EXPECT_EQ(aD.Coord(anIndex), 0.0) << "index " << anIndex;
    aD.SetCoord(anIndex, -3.0);
    EXPECT_EQ(aD.Y(), -0.9486832980505138) << "index " << anIndex;
  }
}
