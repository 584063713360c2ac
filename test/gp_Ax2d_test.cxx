// TKMath-lite unit tests: gp_Ax2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <sstream>

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

//! Rounded sines and cosines: a result meant to be a small integer is off by a few units of 2^-53 times it.
const double kRoundOff = 8.0 * DBL_EPSILON;
} // namespace

TEST(gp_Ax2d, ConstructorsAndAccessors)
{
  const gp_Ax2d aDefault;
  EXPECT_TRUE(samePair(aDefault.Location(), 0.0, 0.0));
  EXPECT_TRUE(samePair(aDefault.Direction(), 1.0, 0.0));
  gp_Ax2d anA(gp_Pnt2d(1.0, 2.0), gp_Dir2d(0.0, -1.0));
  EXPECT_TRUE(samePair(anA.Location(), 1.0, 2.0));
  EXPECT_TRUE(samePair(anA.Direction(), 0.0, -1.0));
  anA.SetLocation(gp_Pnt2d(5.0, 6.0));
  anA.SetDirection(gp_Dir2d(1.0, 0.0));
  EXPECT_TRUE(samePair(anA.Location(), 5.0, 6.0));
  EXPECT_TRUE(samePair(anA.Reversed().Direction(), -1.0, -0.0));
  anA.Reverse();
  EXPECT_TRUE(samePair(anA.Direction(), -1.0, -0.0));
}

TEST(gp_Ax2d, AngleAndRelations)
{
  const gp_Ax2d anX(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0));
  const gp_Ax2d anY(gp_Pnt2d(7.0, 7.0), gp_Dir2d(0.0, 1.0));
  EXPECT_TRUE(tkml_test::sameBits(std::acos(0.0), anX.Angle(anY)));
  EXPECT_TRUE(anX.IsNormal(anY, 1e-12));
  EXPECT_FALSE(anX.IsParallel(anY, 1e-12));
  EXPECT_TRUE(anX.IsOpposite(anX.Reversed(), 1e-12));
  EXPECT_TRUE(anX.IsParallel(anX.Reversed(), 1e-12));
}

TEST(gp_Ax2d, IsCoaxialNeedsBothDistancesWithinTolerance)
{
  const gp_Ax2d anA(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0));
  EXPECT_TRUE(anA.IsCoaxial(gp_Ax2d(gp_Pnt2d(5.0, 0.0), gp_Dir2d(-1.0, 0.0)), 1e-12, 0.0));
  // parallel but 1e-3 apart
  const gp_Ax2d aShifted(gp_Pnt2d(5.0, 1e-3), gp_Dir2d(1.0, 0.0));
  EXPECT_FALSE(anA.IsCoaxial(aShifted, 1e-12, 1e-4));
  EXPECT_TRUE(anA.IsCoaxial(aShifted, 1e-12, 1e-3));
  // through the same point but at an angle
  EXPECT_FALSE(anA.IsCoaxial(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 1e-6)), 1e-9, 1.0));
}

TEST(gp_Ax2d, MirrorsRotateScaleTranslate)
{
  gp_Ax2d anA(gp_Pnt2d(1.0, 2.0), gp_Dir2d(0.6, 0.8));
  anA.Mirror(gp_Pnt2d(0.0, 0.0));
  EXPECT_TRUE(samePair(anA.Location(), -1.0, -2.0));
  EXPECT_TRUE(samePair(anA.Direction(), -0.6, -0.8));
  // reflection in the line y = 0
  const gp_Ax2d aMirrored = gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(0.6, 0.8)).Mirrored(gp_Ax2d());
  EXPECT_TRUE(samePair(aMirrored.Location(), 1.0, -2.0));
  EXPECT_TRUE(samePair(aMirrored.Direction(), 0.6, -0.8));
  EXPECT_TRUE(samePair(gp_Ax2d().Mirrored(gp_Pnt2d(1.0, 1.0)).Location(), 2.0, 2.0));
  gp_Ax2d aB(gp_Pnt2d(1.0, 0.0), gp_Dir2d(1.0, 0.0));
  aB.Mirror(gp_Ax2d(gp_Pnt2d(0.0, 3.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aB.Location(), 1.0, 6.0));
  const gp_Ax2d aTurned = gp_Ax2d(gp_Pnt2d(2.0, 0.0), gp_Dir2d(1.0, 0.0)).Rotated(gp_Pnt2d(0.0, 0.0), M_PI_2);
  EXPECT_TRUE(nearPair(aTurned.Location(), 0.0, 2.0, 2.0 * kRoundOff));
  EXPECT_TRUE(nearPair(aTurned.Direction(), 0.0, 1.0, kRoundOff));
  // a negative factor reverses the direction
  const gp_Ax2d aScaled = gp_Ax2d(gp_Pnt2d(2.0, 0.0), gp_Dir2d(1.0, 0.0)).Scaled(gp_Pnt2d(1.0, 0.0), -2.0);
  EXPECT_TRUE(samePair(aScaled.Location(), -1.0, 0.0));
  EXPECT_TRUE(samePair(aScaled.Direction(), -1.0, -0.0));
  EXPECT_TRUE(samePair(gp_Ax2d().Scaled(gp_Pnt2d(1.0, 0.0), 2.0).Direction(), 1.0, 0.0));
  gp_Ax2d aC;
  aC.Translate(gp_Vec2d(1.0, 1.0));
  aC.Translate(gp_Pnt2d(0.0, 0.0), gp_Pnt2d(1.0, 1.0));
  EXPECT_TRUE(samePair(aC.Location(), 2.0, 2.0));
  EXPECT_TRUE(samePair(aC.Translated(gp_Vec2d(-2.0, 0.0)).Location(), 0.0, 2.0));
  EXPECT_TRUE(samePair(aC.Translated(gp_Pnt2d(1.0, 1.0), gp_Pnt2d(0.0, 0.0)).Location(), 1.0, 1.0));
}

TEST(gp_Ax2d, TransformMovesPointAndDirection)
{
  gp_Trsf2d aT;
  aT.SetMirror(gp_Pnt2d(1.0, 1.0));
  const gp_Ax2d anA = gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)).Transformed(aT);
  EXPECT_TRUE(samePair(anA.Location(), 2.0, 2.0));
  EXPECT_TRUE(samePair(anA.Direction(), -1.0, -0.0));
  gp_Ax2d aB;
  aT.SetTranslation(gp_Vec2d(3.0, 0.0));
  aB.Transform(aT);
  EXPECT_TRUE(samePair(aB.Location(), 3.0, 0.0));
  EXPECT_TRUE(samePair(aB.Direction(), 1.0, 0.0));
}

TEST(gp_Ax2d, DumpJsonNestsTheLocationAndTheDirection)
{
  const gp_Ax2d anA(gp_Pnt2d(1.5, 0.0), gp_Dir2d(0.0, 1.0));
  std::stringstream aStream;
  anA.DumpJson(aStream);
  EXPECT_EQ("\"className\": \"gp_Ax2d\", \"loc\": {\"gp_Pnt2d\": [1.5, 0]}, \"vdir\": {\"gp_Dir2d\": [0, 1]}",
            aStream.str());
  std::stringstream aShallow;
  anA.DumpJson(aShallow, 0);
  EXPECT_EQ("\"className\": \"gp_Ax2d\"", aShallow.str());
  // the nested records keep 6 digits whatever the stream's precision
  std::stringstream aPrecise;
  aPrecise.precision(17);
  gp_Ax2d(gp_Pnt2d(0.1, 0.0), gp_Dir2d(1.0, 0.0)).DumpJson(aPrecise, INT_MIN);
  EXPECT_EQ("\"className\": \"gp_Ax2d\", \"loc\": {\"gp_Pnt2d\": [0.1, 0]}, \"vdir\": {\"gp_Dir2d\": [1, 0]}",
            aPrecise.str());
}
