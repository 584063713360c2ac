// TKMath-lite unit tests: gp_Hypr2d, from first principles (no OCCT).
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Hypr2d.hxx"
#include "gp_Pnt2d.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_DomainError.hxx"

#include "TestPair.hxx"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace
{
using tkml_test::samePair;

//! The hyperbola x^2 / 9 - y^2 / 16 = 1 about the origin: c = 5, e = 5 / 3.
gp_Hypr2d hyperbola34() { return gp_Hypr2d(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)), 3.0, 4.0); }
} // namespace

TEST(gp_Hypr2d, DefaultIsAPlaceholder)
{
  const gp_Hypr2d aH;
  EXPECT_EQ(DBL_MAX, aH.MajorRadius());
  EXPECT_EQ(DBL_MAX, aH.MinorRadius());
}

TEST(gp_Hypr2d, RadiiMustNotBeNegative)
{
  EXPECT_THROW(gp_Hypr2d(gp_Ax2d(), -1.0, 1.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Hypr2d(gp_Ax22d(), 1.0, -1.0), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Hypr2d(gp_Ax2d(), 1.0, 5.0)); // any order
  gp_Hypr2d aH = hyperbola34();
  EXPECT_THROW(aH.SetMajorRadius(-2.0), Standard_ConstructionError);
  EXPECT_THROW(aH.SetMinorRadius(-2.0), Standard_ConstructionError);
  EXPECT_EQ(3.0, aH.MajorRadius());
  EXPECT_EQ(4.0, aH.MinorRadius());
}

TEST(gp_Hypr2d, FociAndShape)
{
  const gp_Hypr2d aH = hyperbola34();
  EXPECT_EQ(5.0 / 3.0, aH.Eccentricity());
  EXPECT_EQ(10.0, aH.Focal());
  EXPECT_EQ(16.0 / 3.0, aH.Parameter());
  EXPECT_TRUE(samePair(aH.Focus1(), 5.0, 0.0));
  EXPECT_TRUE(samePair(aH.Focus2(), -5.0, 0.0));
  EXPECT_EQ(3.0 / (5.0 / 3.0), aH.Directrix1().Location().X());
  EXPECT_TRUE(samePair(aH.Directrix1().Direction(), -0.0, 1.0)); // Y = (-Xy, Xx)
  // As OCCT 7.6.3 places it: Focus1 + (Parameter / e) along X.
  EXPECT_EQ(5.0 + (16.0 / 3.0) / (5.0 / 3.0), aH.Directrix2().Location().X());
}

TEST(gp_Hypr2d, NullMajorRadiusIsRefused)
{
  const gp_Hypr2d aH(gp_Ax2d(), 0.0, 1.0);
  EXPECT_THROW(aH.Eccentricity(), Standard_DomainError);
  EXPECT_THROW(aH.Parameter(), Standard_DomainError);
  EXPECT_THROW(aH.Directrix1(), Standard_DomainError);
  EXPECT_THROW(aH.Asymptote1(), Standard_ConstructionError);
  EXPECT_THROW(aH.Asymptote2(), Standard_ConstructionError);
  EXPECT_EQ(2.0, aH.Focal());
}

TEST(gp_Hypr2d, AsymptotesAsTheReferenceComputesThem)
{
  // Y + (b / a) Y and Y - (b / a) Y, normalised: Y, and -Y once b > a; b = a leaves a null vector.
  const gp_Hypr2d aH = hyperbola34();
  EXPECT_TRUE(samePair(aH.Asymptote1().Direction(), -0.0, 1.0));
  EXPECT_TRUE(samePair(aH.Asymptote2().Direction(), 0.0, -1.0));
  EXPECT_TRUE(samePair(aH.Asymptote1().Location(), 0.0, 0.0));
  const gp_Hypr2d anEqual(gp_Ax2d(), 2.0, 2.0);
  EXPECT_THROW(anEqual.Asymptote2(), Standard_ConstructionError);
}

TEST(gp_Hypr2d, Branches)
{
  const gp_Hypr2d aH = hyperbola34();
  const gp_Hypr2d anOther = aH.OtherBranch();
  EXPECT_TRUE(samePair(anOther.XAxis().Direction(), -1.0, -0.0));
  EXPECT_EQ(3.0, anOther.MajorRadius());
  EXPECT_TRUE(anOther.IsDirect());
  const gp_Hypr2d aConjugate = aH.ConjugateBranch1();
  EXPECT_TRUE(samePair(aConjugate.XAxis().Direction(), -0.0, 1.0));
  EXPECT_EQ(4.0, aConjugate.MajorRadius());
  EXPECT_EQ(3.0, aConjugate.MinorRadius());
  EXPECT_TRUE(aConjugate.IsDirect());
  EXPECT_TRUE(samePair(aH.ConjugateBranch2().XAxis().Direction(), 0.0, -1.0));
  EXPECT_FALSE(aH.Reversed().ConjugateBranch1().IsDirect());
}

TEST(gp_Hypr2d, Coefficients)
{
  // Centred at (1, 2), radii 3 and 2: (x - 1)^2 / 9 - (y - 2)^2 / 4 - 1 = 0.
  double aK[6];
  gp_Hypr2d(gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)), 3.0, 2.0)
      .Coefficients(aK[0], aK[1], aK[2], aK[3], aK[4], aK[5]);
  EXPECT_EQ(1.0 / 9.0, aK[0]);
  EXPECT_EQ(-0.25, aK[1]);
  EXPECT_EQ(0.0, aK[2]);
  EXPECT_EQ(-1.0 / 9.0, aK[3]);
  EXPECT_EQ(0.5, aK[4]);
  EXPECT_EQ(-1.8888888888888888, aK[5]);
  // Both radii null: all six are +0.
  gp_Hypr2d(gp_Ax2d(), 0.0, 0.0).Coefficients(aK[0], aK[1], aK[2], aK[3], aK[4], aK[5]);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_SAME_BITS(0.0, aK[i]);
  }
}
