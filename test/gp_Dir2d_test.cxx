// TKMath-lite unit tests: gp_Dir2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Rounded sines, cosines and unit directions: a result meant to be 0 or 1 is off by a few units of 2^-53.
const double kRoundOff = 8.0 * DBL_EPSILON;
} // namespace

TEST(gp_Dir2d, ConstructorsNormalise)
{
  EXPECT_TRUE(samePair(gp_Dir2d(), 1.0, 0.0));
  EXPECT_TRUE(samePair(gp_Dir2d(3.0, -4.0), 0.6, -0.8));
  EXPECT_TRUE(samePair(gp_Dir2d(gp_XY(0.0, 5.0)), 0.0, 1.0));
  EXPECT_TRUE(samePair(gp_Dir2d(gp_Vec2d(-2.0, 0.0)), -1.0, 0.0));
  EXPECT_THROW(gp_Dir2d(0.0, 0.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Dir2d(gp_XY(-0.0, 1e-170)), Standard_ConstructionError);
  EXPECT_THROW(gp_Dir2d(gp_Vec2d(DBL_MIN, 0.0)), Standard_ConstructionError);
  // Squares that overflow: the length is inf and the coordinates become 0 and NaN.
  const gp_Dir2d aHuge(1e200, 0.0);
  EXPECT_TRUE(samePair(aHuge, 0.0, 0.0));
}

TEST(gp_Dir2d, SettersRenormaliseOrLeaveThisUnchanged)
{
  gp_Dir2d aD(1.0, 0.0);
  aD.SetCoord(2, 1.0);
  EXPECT_TRUE(nearPair(aD, M_SQRT1_2, M_SQRT1_2, kRoundOff));
  aD.SetCoord(3.0, 4.0);
  EXPECT_TRUE(samePair(aD, 0.6, 0.8));
  aD.SetX(0.0);
  EXPECT_TRUE(samePair(aD, 0.0, 1.0));
  aD.SetY(-3.0);
  EXPECT_TRUE(samePair(aD, 0.0, -1.0));
  aD.SetXY(gp_XY(-5.0, 0.0));
  EXPECT_TRUE(samePair(aD, -1.0, 0.0));
  // a null result throws and keeps the direction
  EXPECT_THROW(aD.SetX(0.0), Standard_ConstructionError);
  EXPECT_THROW(aD.SetCoord(0.0, -0.0), Standard_ConstructionError);
  EXPECT_THROW(aD.SetXY(gp_XY()), Standard_ConstructionError);
  EXPECT_TRUE(samePair(aD, -1.0, 0.0));
  for (const int anIndex : {0, 3, -1, INT_MIN})
  {
    EXPECT_THROW(aD.SetCoord(anIndex, 1.0), Standard_OutOfRange) << anIndex;
    EXPECT_THROW(aD.Coord(anIndex), Standard_OutOfRange) << anIndex;
  }
  double aX = 0.0, aY = 1.0;
  aD.Coord(aX, aY);
  EXPECT_EQ(-1.0, aX);
  EXPECT_EQ(0.0, aD.XY().Y());
  EXPECT_EQ(-1.0, aD.Coord(1));
}

TEST(gp_Dir2d, AngleWithoutDivision)
{
  const gp_Dir2d anX(1.0, 0.0);
  EXPECT_TRUE(tkml_test::sameBits(std::acos(0.0), anX.Angle(gp_Dir2d(0.0, 1.0))));
  EXPECT_TRUE(tkml_test::sameBits(-M_PI, anX.Angle(gp_Dir2d(-1.0, 0.0))));
  EXPECT_TRUE(tkml_test::sameBits(0.0, anX.Angle(anX)));
  EXPECT_TRUE(tkml_test::sameBits(std::asin(0.6), anX.Angle(gp_Dir2d(0.8, 0.6))));
}

TEST(gp_Dir2d, Relations)
{
  const gp_Dir2d aD(1.0, 1.0);
  EXPECT_TRUE(aD.IsEqual(gp_Dir2d(1.0, 1.0), 0.0));
  EXPECT_FALSE(aD.IsEqual(gp_Dir2d(1.0, 1.01), 1e-6));
  EXPECT_TRUE(aD.IsNormal(gp_Dir2d(1.0, -1.0), 1e-12));
  EXPECT_TRUE(aD.IsOpposite(gp_Dir2d(-1.0, -1.0), 1e-12));
  EXPECT_TRUE(aD.IsParallel(gp_Dir2d(-1.0, -1.0), 1e-12));
  EXPECT_FALSE(aD.IsParallel(gp_Dir2d(1.0, -1.0), 1e-12));
  EXPECT_EQ(0.0, aD.Crossed(aD));
  EXPECT_EQ(aD.Crossed(gp_Dir2d(0.0, 1.0)), aD ^ gp_Dir2d(0.0, 1.0));
  EXPECT_EQ(aD.Dot(gp_Dir2d(0.0, 1.0)), aD * gp_Dir2d(0.0, 1.0));
  EXPECT_TRUE(samePair(-gp_Dir2d(0.0, 1.0), -0.0, -1.0));
  EXPECT_TRUE(samePair(gp_Dir2d(0.0, 1.0).Reversed(), -0.0, -1.0));
}

TEST(gp_Dir2d, MirrorIsNotRenormalised)
{
  // In the line y = 0 the Y flips, exactly.
  gp_Dir2d aD(0.6, 0.8);
  aD.Mirror(gp_Dir2d(1.0, 0.0));
  EXPECT_TRUE(samePair(aD, 0.6, -0.8));
  // The two overloads agree.
  const gp_Dir2d aLine(1.0, 2.0);
  const gp_Dir2d aV(-0.6, 0.8);
  const gp_Dir2d aByDir = aV.Mirrored(aLine);
  const gp_Dir2d aByAxis = aV.Mirrored(gp_Ax2d(gp_Pnt2d(3.0, 3.0), aLine));
  EXPECT_TRUE(samePair(aByAxis, aByDir.X(), aByDir.Y()));
  gp_Dir2d aW = aV;
  aW.Mirror(gp_Ax2d(gp_Pnt2d(), aLine));
  EXPECT_TRUE(samePair(aW, aByDir.X(), aByDir.Y()));
}

TEST(gp_Dir2d, RotateUsesTheRawMatrix)
{
  EXPECT_TRUE(nearPair(gp_Dir2d(1.0, 0.0).Rotated(M_PI_2), 0.0, 1.0, kRoundOff));
  gp_Dir2d aD(0.0, 1.0);
  aD.Rotate(M_PI);
  EXPECT_TRUE(nearPair(aD, 0.0, -1.0, kRoundOff));
}

TEST(gp_Dir2d, TransformFlipsForNegativeScales)
{
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(4.0, 4.0));
  EXPECT_TRUE(samePair(gp_Dir2d(0.6, 0.8).Transformed(aT), 0.6, 0.8));
  aT.SetMirror(gp_Pnt2d(1.0, 1.0));
  EXPECT_TRUE(samePair(gp_Dir2d(0.6, 0.8).Transformed(aT), -0.6, -0.8));
  aT.SetScale(gp_Pnt2d(1.0, 1.0), -3.0);
  EXPECT_TRUE(samePair(gp_Dir2d(0.6, 0.8).Transformed(aT), -0.6, -0.8));
  aT.SetScale(gp_Pnt2d(1.0, 1.0), 3.0);
  EXPECT_TRUE(samePair(gp_Dir2d(0.6, 0.8).Transformed(aT), 0.6, 0.8));
  // A line mirror: the raw matrix diag(-1, 1), then the flip of the scale -1: the reflection in y = 0.
  aT.SetMirror(gp_Ax2d(gp_Pnt2d(0.0, 5.0), gp_Dir2d(1.0, 0.0)));
  gp_Dir2d aD(0.6, 0.8);
  aD.Transform(aT);
  EXPECT_TRUE(nearPair(aD, 0.6, -0.8, kRoundOff));
  // A matrix that maps the direction to (0, 0) (the XY block of a permutation of the 3D axes): no check, NaN.
  gp_Trsf aPermutation;
  aPermutation.SetValues(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0);
  const gp_Trsf2d aNull(aPermutation);
  EXPECT_TRUE(std::isnan(gp_Dir2d(1.0, 0.0).Transformed(aNull).X()));
}

TEST(gp_Dir2d, DumpJsonWritesOneRecord)
{
  std::stringstream aStream;
  gp_Dir2d(0.6, 0.8).DumpJson(aStream);
  EXPECT_EQ("\"gp_Dir2d\": [0.6, 0.8]", aStream.str());
  gp_Dir2d(0.0, -1.0).DumpJson(aStream);
  EXPECT_EQ("\"gp_Dir2d\": [0.6, 0.8], \"gp_Dir2d\": [0, -1]", aStream.str());
}
