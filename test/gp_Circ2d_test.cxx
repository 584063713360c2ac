// TKMath-lite unit tests: gp_Circ2d, from first principles (no OCCT).
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Circ2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace
{
using tkml_test::samePair;

//! The circle of radius 5 about (0, 0), counter-clockwise.
gp_Circ2d circle5() { return gp_Circ2d(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)), 5.0); }
} // namespace

TEST(gp_Circ2d, DefaultIsAPlaceholder)
{
  const gp_Circ2d aC;
  EXPECT_EQ(DBL_MAX, aC.Radius());
  EXPECT_TRUE(aC.IsDirect());
}

TEST(gp_Circ2d, RadiusMustNotBeNegative)
{
  const gp_Ax2d anAxis;
  EXPECT_THROW(gp_Circ2d(anAxis, -1.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Circ2d(gp_Ax22d(), -DBL_MIN), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Circ2d(anAxis, 0.0));
  EXPECT_NO_THROW(gp_Circ2d(anAxis, -0.0));
  EXPECT_NO_THROW(gp_Circ2d(anAxis, std::nan("")));
  gp_Circ2d aC = circle5();
  EXPECT_THROW(aC.SetRadius(-2.0), Standard_ConstructionError);
  EXPECT_EQ(5.0, aC.Radius());
}

TEST(gp_Circ2d, SenseOfTheFrame)
{
  EXPECT_TRUE(gp_Circ2d(gp_Ax2d(), 1.0, Standard_True).IsDirect());
  EXPECT_FALSE(gp_Circ2d(gp_Ax2d(), 1.0, Standard_False).IsDirect());
  const gp_Circ2d aC = circle5();
  EXPECT_FALSE(aC.Reversed().IsDirect());
  EXPECT_TRUE(aC.IsDirect());
  gp_Circ2d aMirrored = aC;
  aMirrored.Mirror(gp_Ax2d(gp_Pnt2d(7.0, 0.0), gp_Dir2d(0.0, 1.0)));
  EXPECT_FALSE(aMirrored.IsDirect());
  EXPECT_TRUE(samePair(aMirrored.Location(), 14.0, 0.0));
}

TEST(gp_Circ2d, MeasuresAndEquation)
{
  const gp_Circ2d aC(gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)), 3.0);
  EXPECT_EQ(M_PI * 3.0 * 3.0, aC.Area());
  EXPECT_EQ(2. * M_PI * 3.0, aC.Length());
  double anA, aB, aCc, aD, anE, aF;
  aC.Coefficients(anA, aB, aCc, aD, anE, aF);
  EXPECT_EQ(1.0, anA);
  EXPECT_EQ(1.0, aB);
  EXPECT_EQ(0.0, aCc);
  EXPECT_EQ(-1.0, aD);
  EXPECT_EQ(-2.0, anE);
  EXPECT_EQ(1.0 + 4.0 - 9.0, aF);
}

TEST(gp_Circ2d, DistanceToTheCurve)
{
  const gp_Circ2d aC = circle5();
  EXPECT_EQ(0.0, aC.Distance(gp_Pnt2d(3.0, 4.0)));
  EXPECT_EQ(5.0, aC.Distance(gp_Pnt2d(0.0, 0.0))); // the centre
  EXPECT_EQ(5.0, aC.Distance(gp_Pnt2d(6.0, 8.0)));
  EXPECT_EQ(4.0, aC.SquareDistance(gp_Pnt2d(0.0, 3.0)));
  EXPECT_TRUE(aC.Contains(gp_Pnt2d(0.0, -5.0), 0.0));
  EXPECT_FALSE(aC.Contains(gp_Pnt2d(0.0, 0.0), 4.0));
}

TEST(gp_Circ2d, AxesFollowTheFrame)
{
  gp_Circ2d aC = circle5();
  aC.SetXAxis(gp_Ax2d(gp_Pnt2d(1.0, 1.0), gp_Dir2d(0.0, 1.0)));
  EXPECT_TRUE(samePair(aC.Location(), 1.0, 1.0));
  EXPECT_TRUE(samePair(aC.XAxis().Direction(), 0.0, 1.0));
  EXPECT_TRUE(samePair(aC.YAxis().Direction(), -1.0, 0.0));
  aC.SetYAxis(gp_Ax2d(gp_Pnt2d(2.0, 2.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_TRUE(samePair(aC.XAxis().Direction(), 0.0, -1.0));
  EXPECT_TRUE(aC.IsDirect());
}

TEST(gp_Circ2d, ScaleAndTransformKeepTheRadiusPositive)
{
  const gp_Circ2d aScaled = circle5().Scaled(gp_Pnt2d(1.0, 0.0), -2.0);
  EXPECT_EQ(10.0, aScaled.Radius());
  EXPECT_TRUE(samePair(aScaled.Location(), 3.0, 0.0)); // 1 + (-2) * (0 - 1)
  EXPECT_TRUE(samePair(aScaled.Position().XDirection(), -1.0, -0.0));
  gp_Trsf2d aT;
  aT.SetScale(gp_Pnt2d(0.0, 0.0), -3.0);
  gp_Circ2d aC = circle5();
  aC.Transform(aT);
  EXPECT_EQ(15.0, aC.Radius());
  aC.Translate(gp_Vec2d(1.0, -1.0));
  EXPECT_TRUE(samePair(aC.Location(), 1.0, -1.0));
}
