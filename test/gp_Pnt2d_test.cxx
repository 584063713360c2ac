// TKMath-lite unit tests: gp_Pnt2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <sstream>

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

//! Rounded sines and cosines: a result meant to be a small integer is off by a few units of 2^-53 times it.
const double kRoundOff = 8.0 * DBL_EPSILON;
} // namespace

TEST(gp_Pnt2d, ConstructorsAndAccessors)
{
  EXPECT_TRUE(samePair(gp_Pnt2d(), 0.0, 0.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(gp_XY(1.0, 2.0)), 1.0, 2.0));
  gp_Pnt2d aP(3.0, 4.0);
  aP.SetCoord(1, -3.0);
  aP.SetY(5.0);
  EXPECT_TRUE(samePair(aP, -3.0, 5.0));
  aP.SetCoord(1.0, 2.0);
  aP.SetX(7.0);
  aP.SetXY(gp_XY(aP.X(), 8.0));
  EXPECT_EQ(7.0, aP.Coord(1));
  EXPECT_EQ(8.0, aP.Coord(2));
  EXPECT_EQ(8.0, aP.Coord().Y());
  EXPECT_EQ(7.0, aP.XY().X());
  aP.ChangeCoord().SetX(-1.0);
  double aX = 0.0, aY = 0.0;
  aP.Coord(aX, aY);
  EXPECT_EQ(-1.0, aX);
  EXPECT_EQ(8.0, aY);
  EXPECT_THROW(aP.Coord(0), Standard_OutOfRange);
  EXPECT_THROW(aP.SetCoord(3, 0.0), Standard_OutOfRange);
}

TEST(gp_Pnt2d, Distances)
{
  const gp_Pnt2d aP(1.0, 1.0);
  const gp_Pnt2d aQ(4.0, 5.0);
  EXPECT_EQ(25.0, aP.SquareDistance(aQ));
  EXPECT_EQ(5.0, aP.Distance(aQ));
  EXPECT_TRUE(aP.IsEqual(aQ, 5.0));
  EXPECT_FALSE(aP.IsEqual(aQ, 4.5));
}

TEST(gp_Pnt2d, MirrorThroughAPoint)
{
  gp_Pnt2d aP(1.0, 2.0);
  aP.Mirror(gp_Pnt2d(3.0, 3.0));
  EXPECT_TRUE(samePair(aP, 5.0, 4.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(1.0, 2.0).Mirrored(gp_Pnt2d(0.0, 0.0)), -1.0, -2.0));
  // Mirrored in itself: the copy is mirrored in the unchanged original, which gives the point back.
  const gp_Pnt2d aR(1.0, -2.0);
  EXPECT_TRUE(samePair(aR.Mirrored(aR), 1.0, -2.0));
  // Mirror in itself: the centre is read after the negation, which gives -3 p.
  gp_Pnt2d aS(1.0, -2.0);
  aS.Mirror(aS);
  EXPECT_TRUE(samePair(aS, -3.0, 6.0));
}

TEST(gp_Pnt2d, MirrorInALine)
{
  // The line y = 1: (3, 4) goes to (3, -2).
  const gp_Ax2d aLine(gp_Pnt2d(0.0, 1.0), gp_Dir2d(1.0, 0.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(3.0, 4.0).Mirrored(aLine), 3.0, -2.0));
  // The line y = x through the origin swaps the coordinates.
  gp_Pnt2d aP(2.0, 5.0);
  aP.Mirror(gp_Ax2d(gp_Pnt2d(), gp_Dir2d(1.0, 1.0)));
  EXPECT_TRUE(nearPair(aP, 5.0, 2.0, 5.0 * kRoundOff));
}

TEST(gp_Pnt2d, RotateScaleTranslate)
{
  EXPECT_TRUE(nearPair(gp_Pnt2d(2.0, 1.0).Rotated(gp_Pnt2d(1.0, 1.0), M_PI_2), 1.0, 2.0, 2.0 * kRoundOff));
  gp_Pnt2d aP(2.0, 1.0);
  aP.Rotate(gp_Pnt2d(1.0, 1.0), M_PI);
  EXPECT_TRUE(nearPair(aP, 0.0, 1.0, 2.0 * kRoundOff));
  EXPECT_TRUE(samePair(gp_Pnt2d(3.0, 3.0).Scaled(gp_Pnt2d(1.0, 1.0), 2.0), 5.0, 5.0));
  gp_Pnt2d aS(3.0, 3.0);
  aS.Scale(gp_Pnt2d(1.0, 1.0), -1.0);
  EXPECT_TRUE(samePair(aS, -1.0, -1.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(1.0, 1.0).Translated(gp_Vec2d(2.0, -1.0)), 3.0, 0.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(1.0, 1.0).Translated(gp_Pnt2d(1.0, 0.0), gp_Pnt2d(4.0, 2.0)), 4.0, 3.0));
  gp_Pnt2d aT(1.0, 1.0);
  aT.Translate(gp_Vec2d(1.0, 1.0));
  aT.Translate(gp_Pnt2d(2.0, 2.0), gp_Pnt2d(0.0, 0.0));
  EXPECT_TRUE(samePair(aT, 0.0, 0.0));
}

TEST(gp_Pnt2d, TransformByForm)
{
  gp_Trsf2d aT;
  EXPECT_TRUE(samePair(gp_Pnt2d(1.0, 2.0).Transformed(aT), 1.0, 2.0));
  aT.SetTranslation(gp_Vec2d(1.0, -1.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(1.0, 2.0).Transformed(aT), 2.0, 1.0));
  aT.SetScale(gp_Pnt2d(1.0, 1.0), 3.0);
  EXPECT_TRUE(samePair(gp_Pnt2d(2.0, 2.0).Transformed(aT), 4.0, 4.0));
  aT.SetMirror(gp_Pnt2d(1.0, 1.0));
  gp_Pnt2d aP(3.0, 0.0);
  aP.Transform(aT);
  EXPECT_TRUE(samePair(aP, -1.0, 2.0));
  aT.SetRotation(gp_Pnt2d(0.0, 0.0), M_PI_2);
  EXPECT_TRUE(nearPair(gp_Pnt2d(1.0, 0.0).Transformed(aT), 0.0, 1.0, kRoundOff));
}

TEST(gp_Pnt2d, DumpJsonWritesOneRecord)
{
  std::stringstream aStream;
  gp_Pnt2d(1.5, -2.0).DumpJson(aStream);
  EXPECT_EQ("\"gp_Pnt2d\": [1.5, -2]", aStream.str());
  std::ostringstream anOutput;
  gp_Pnt2d(1.5, -2.0).DumpJson(anOutput);
  gp_Pnt2d(0.0, 1.0).DumpJson(anOutput);
  // an output-only stream delivers no text to the separator rule
  EXPECT_EQ("\"gp_Pnt2d\": [1.5, -2]\"gp_Pnt2d\": [0, 1]", anOutput.str());
}
