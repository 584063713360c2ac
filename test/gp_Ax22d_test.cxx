// TKMath-lite unit tests: gp_Ax22d, from first principles (no OCCT).
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"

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

//! True when theFrame's Y direction is a quarter turn counter-clockwise from its X direction.
bool isDirect(const gp_Ax22d& theFrame) { return theFrame.XDirection().Crossed(theFrame.YDirection()) >= 0.0; }
} // namespace

TEST(gp_Ax22d, DefaultIsTheDirectFrameAtTheOrigin)
{
  const gp_Ax22d aFrame;
  EXPECT_TRUE(samePair(aFrame.Location(), 0.0, 0.0));
  EXPECT_TRUE(samePair(aFrame.XDirection(), 1.0, 0.0));
  EXPECT_TRUE(samePair(aFrame.YDirection(), 0.0, 1.0));
  EXPECT_TRUE(samePair(aFrame.XAxis().Direction(), 1.0, 0.0));
  EXPECT_TRUE(samePair(aFrame.YAxis().Direction(), 0.0, 1.0));
}

TEST(gp_Ax22d, ConstructorsChooseTheSense)
{
  // Y is renewed normal to X, on the side of the given Y.
  const gp_Ax22d aDirect(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0), gp_Dir2d(1.0, 1.0));
  EXPECT_TRUE(samePair(aDirect.YDirection(), -0.0, 1.0));
  EXPECT_TRUE(isDirect(aDirect));
  const gp_Ax22d anIndirect(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0), gp_Dir2d(1.0, -1.0));
  EXPECT_TRUE(samePair(anIndirect.YDirection(), 0.0, -1.0));
  EXPECT_FALSE(isDirect(anIndirect));
  // parallel directions count as direct
  EXPECT_TRUE(isDirect(gp_Ax22d(gp_Pnt2d(), gp_Dir2d(0.0, 1.0), gp_Dir2d(0.0, 1.0))));
  EXPECT_TRUE(samePair(gp_Ax22d(gp_Pnt2d(), gp_Dir2d(0.0, 1.0)).YDirection(), -1.0, 0.0));
  EXPECT_TRUE(samePair(gp_Ax22d(gp_Pnt2d(), gp_Dir2d(0.0, 1.0), false).YDirection(), 1.0, -0.0));
  const gp_Ax22d aFromAxis(gp_Ax2d(gp_Pnt2d(3.0, 4.0), gp_Dir2d(-1.0, 0.0)), false);
  EXPECT_TRUE(samePair(aFromAxis.Location(), 3.0, 4.0));
  EXPECT_TRUE(samePair(aFromAxis.YDirection(), 0.0, 1.0));
  EXPECT_TRUE(samePair(gp_Ax22d(gp_Ax2d()).YDirection(), -0.0, 1.0));
}

TEST(gp_Ax22d, SettersKeepTheSense)
{
  gp_Ax22d aFrame(gp_Pnt2d(), gp_Dir2d(1.0, 0.0), false);
  aFrame.SetXDirection(gp_Dir2d(0.0, 1.0));
  EXPECT_TRUE(samePair(aFrame.YDirection(), 1.0, -0.0));
  aFrame.SetYDirection(gp_Dir2d(0.0, 1.0));
  EXPECT_TRUE(samePair(aFrame.XDirection(), -1.0, 0.0));
  EXPECT_FALSE(isDirect(aFrame));
  aFrame.SetXAxis(gp_Ax2d(gp_Pnt2d(5.0, 5.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aFrame.Location(), 5.0, 5.0));
  EXPECT_TRUE(samePair(aFrame.YDirection(), 0.0, -1.0));
  aFrame.SetYAxis(gp_Ax2d(gp_Pnt2d(6.0, 6.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aFrame.XDirection(), -0.0, 1.0));
  EXPECT_FALSE(isDirect(aFrame));
  aFrame.SetLocation(gp_Pnt2d(-1.0, -1.0));
  gp_Ax22d aCopy;
  aCopy.SetAxis(aFrame);
  EXPECT_TRUE(samePair(aCopy.Location(), -1.0, -1.0));
  EXPECT_FALSE(isDirect(aCopy));
}

TEST(gp_Ax22d, MirrorsChangeOrKeepTheSense)
{
  // A point mirror reverses both directions: the sense stays.
  const gp_Ax22d aFrame(gp_Pnt2d(1.0, 1.0), gp_Dir2d(1.0, 0.0));
  const gp_Ax22d aPointMirrored = aFrame.Mirrored(gp_Pnt2d(0.0, 0.0));
  EXPECT_TRUE(samePair(aPointMirrored.Location(), -1.0, -1.0));
  EXPECT_TRUE(samePair(aPointMirrored.XDirection(), -1.0, -0.0));
  EXPECT_TRUE(isDirect(aPointMirrored));
  // the frame's own origin as the centre stays where it is (the centre is read before anything moves)
  gp_Ax22d aSelf = aFrame;
  aSelf.Mirror(aSelf.Location());
  EXPECT_TRUE(samePair(aSelf.Location(), 1.0, 1.0));
  // A line mirror changes the sense.
  const gp_Ax22d aLineMirrored = aFrame.Mirrored(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aLineMirrored.Location(), 1.0, -1.0));
  EXPECT_TRUE(samePair(aLineMirrored.XDirection(), 1.0, 0.0)); // 0 * 1 + (-1) * 0 = 0 + -0
  EXPECT_TRUE(samePair(aLineMirrored.YDirection(), 0.0, -1.0));
  EXPECT_FALSE(isDirect(aLineMirrored));
}

TEST(gp_Ax22d, RotateScaleTransformTranslate)
{
  const gp_Ax22d aFrame(gp_Pnt2d(1.0, 0.0), gp_Dir2d(1.0, 0.0));
  const gp_Ax22d aTurned = aFrame.Rotated(gp_Pnt2d(0.0, 0.0), M_PI_2);
  EXPECT_TRUE(nearPair(aTurned.Location(), 0.0, 1.0, kRoundOff));
  EXPECT_TRUE(nearPair(aTurned.XDirection(), 0.0, 1.0, kRoundOff));
  EXPECT_TRUE(nearPair(aTurned.YDirection(), -1.0, 0.0, kRoundOff));
  const gp_Ax22d aScaled = aFrame.Scaled(gp_Pnt2d(0.0, 0.0), -2.0);
  EXPECT_TRUE(samePair(aScaled.Location(), -2.0, 0.0));
  EXPECT_TRUE(samePair(aScaled.XDirection(), -1.0, -0.0));
  EXPECT_TRUE(isDirect(aScaled));
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(1.0, 2.0));
  EXPECT_TRUE(samePair(aFrame.Transformed(aT).Location(), 2.0, 2.0));
  EXPECT_TRUE(samePair(aFrame.Translated(gp_Vec2d(-1.0, 0.0)).Location(), 0.0, 0.0));
  EXPECT_TRUE(samePair(aFrame.Translated(gp_Pnt2d(0.0, 0.0), gp_Pnt2d(0.0, 3.0)).Location(), 1.0, 3.0));
  gp_Ax22d aMoved = aFrame;
  aMoved.Translate(gp_Vec2d(1.0, 1.0));
  aMoved.Translate(gp_Pnt2d(1.0, 1.0), gp_Pnt2d(0.0, 0.0));
  EXPECT_TRUE(samePair(aMoved.Location(), 1.0, 0.0));
}

TEST(gp_Ax22d, DumpJsonWritesThreeRecords)
{
  std::stringstream aStream;
  gp_Ax22d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)).DumpJson(aStream);
  EXPECT_EQ("\"Location\": [1, 2], \"XAxis\": [1, 0], \"YAxis\": [-0, 1]", aStream.str());
}
