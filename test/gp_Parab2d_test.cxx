// TKMath-lite unit tests: gp_Parab2d, from first principles (no OCCT).
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Parab2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "Standard_ConstructionError.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace
{
using tkml_test::samePair;

//! cos(M_PI_2): the rounded quarter turn leaves this instead of 0 in a turned direction.
const double kCosHalfPi = 0x1.1a62633145c07p-54;
} // namespace

TEST(gp_Parab2d, DefaultIsAPlaceholder) { EXPECT_EQ(DBL_MAX, gp_Parab2d().Focal()); }

TEST(gp_Parab2d, FocalLengthMustNotBeNegative)
{
  EXPECT_THROW(gp_Parab2d(gp_Ax2d(), -1.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Parab2d(gp_Ax22d(), -1.0), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Parab2d(gp_Ax2d(), 0.0));
  gp_Parab2d aP(gp_Ax2d(), 2.0);
  EXPECT_THROW(aP.SetFocal(-0.5), Standard_ConstructionError);
  EXPECT_EQ(2.0, aP.Focal());
}

TEST(gp_Parab2d, FocusDirectrixAndParameter)
{
  const gp_Parab2d aP(gp_Ax2d(gp_Pnt2d(1.0, 1.0), gp_Dir2d(0.0, 1.0)), 2.0);
  EXPECT_TRUE(samePair(aP.Focus(), 1.0, 3.0));
  EXPECT_TRUE(samePair(aP.Directrix().Location(), 1.0, -1.0));
  EXPECT_TRUE(samePair(aP.Directrix().Direction(), -1.0, 0.0));
  EXPECT_EQ(4.0, aP.Parameter());
  EXPECT_TRUE(samePair(aP.MirrorAxis().Direction(), 0.0, 1.0));
  EXPECT_TRUE(samePair(aP.Location(), 1.0, 1.0));
}

TEST(gp_Parab2d, FromDirectrixAndFocus)
{
  // Directrix x = 0 (along +Y), focus (2, 0): apex (1, 0), focal length 1, X towards the focus.
  const gp_Parab2d aP(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(0.0, 1.0)), gp_Pnt2d(2.0, 0.0));
  EXPECT_EQ(1.0, aP.Focal());
  EXPECT_TRUE(samePair(aP.Location(), 1.0, 0.0));
  EXPECT_TRUE(samePair(aP.Axis().XDirection(), 1.0, 0.0));
  EXPECT_TRUE(samePair(aP.Axis().YDirection(), -0.0, 1.0));
  // y^2 - 4 (x - 1) = 0.
  double aK[6];
  aP.Coefficients(aK[0], aK[1], aK[2], aK[3], aK[4], aK[5]);
  EXPECT_TRUE(samePair(gp_Pnt2d(aK[0], aK[1]), 0.0, 1.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(aK[2], aK[3]), -0.0, -2.0));
  EXPECT_TRUE(samePair(gp_Pnt2d(aK[4], aK[5]), -0.0, 4.0));
}

TEST(gp_Parab2d, FocusOnTheDirectrixTurnsTheDirectrix)
{
  const gp_Ax2d aDirectrix(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0));
  const gp_Parab2d aClockwise(aDirectrix, gp_Pnt2d(0.0, 0.0), Standard_True);
  EXPECT_EQ(0.0, aClockwise.Focal());
  EXPECT_TRUE(samePair(aClockwise.Axis().XDirection(), kCosHalfPi, -1.0));
  EXPECT_TRUE(samePair(aClockwise.Axis().YDirection(), 1.0, kCosHalfPi));
  const gp_Parab2d aCounter(aDirectrix, gp_Pnt2d(0.0, 0.0), Standard_False);
  EXPECT_TRUE(samePair(aCounter.Axis().XDirection(), kCosHalfPi, 1.0));
  EXPECT_TRUE(samePair(aCounter.Axis().YDirection(), 1.0, -kCosHalfPi));
  // A NaN focus gives a NaN focal length, and takes the same turn.
  const gp_Parab2d aNaN(aDirectrix, gp_Pnt2d(std::nan(""), 1.0));
  EXPECT_TRUE(std::isnan(aNaN.Focal()));
  EXPECT_TRUE(samePair(aNaN.Axis().XDirection(), kCosHalfPi, -1.0));
}

TEST(gp_Parab2d, NullXDirectionIsRefused)
{
  // The focus offset's square overflows: X = (0, 0), and the frame cannot be built from it.
  // (The directrix runs along (1, -1): the focus (1e300, 1e300) is its own foot's offset.)
  const gp_Ax2d aDirectrix(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, -1.0));
  EXPECT_THROW(gp_Parab2d(aDirectrix, gp_Pnt2d(1e300, 1e300)), Standard_ConstructionError);
  // A directrix holding the null direction, with the focus on it.
  const gp_Ax2d aNull(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1e300, 1e300));
  EXPECT_THROW(gp_Parab2d(aNull, gp_Pnt2d(0.0, 0.0)), Standard_ConstructionError);
}

TEST(gp_Parab2d, ScaleKeepsTheFocalLengthPositive)
{
  gp_Parab2d aP(gp_Ax2d(), 2.0);
  aP.Scale(gp_Pnt2d(0.0, 0.0), -3.0);
  EXPECT_EQ(6.0, aP.Focal());
  EXPECT_TRUE(samePair(aP.MirrorAxis().Direction(), -1.0, -0.0));
  gp_Trsf2d aT;
  aT.SetScale(gp_Pnt2d(1.0, 0.0), -0.5);
  EXPECT_EQ(3.0, aP.Transformed(aT).Focal());
  EXPECT_FALSE(aP.Reversed().IsDirect());
}
