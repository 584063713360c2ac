// TKMath-lite unit tests: gp_Elips2d, from first principles (no OCCT).
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Elips2d.hxx"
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

//! The 5-by-3 ellipse about the origin, major axis along X: c = 4, e = 0.8.
gp_Elips2d ellipse53() { return gp_Elips2d(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, 0.0)), 5.0, 3.0); }

//! The six coefficients of theE, in order.
void coefficients(const gp_Elips2d& theE, double theOut[6])
{
  theE.Coefficients(theOut[0], theOut[1], theOut[2], theOut[3], theOut[4], theOut[5]);
}
} // namespace

TEST(gp_Elips2d, DefaultIsAPlaceholder)
{
  const gp_Elips2d anE;
  EXPECT_EQ(DBL_MAX, anE.MajorRadius());
  EXPECT_EQ(DBL_MIN, anE.MinorRadius());
}

TEST(gp_Elips2d, RadiiMustBeOrderedAndNonNegative)
{
  const gp_Ax2d anAxis;
  EXPECT_THROW(gp_Elips2d(anAxis, 3.0, 5.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Elips2d(gp_Ax22d(), 3.0, -1.0), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Elips2d(anAxis, 3.0, 3.0)); // a circle
  EXPECT_NO_THROW(gp_Elips2d(anAxis, 3.0, 0.0)); // a segment
  gp_Elips2d anE = ellipse53();
  EXPECT_THROW(anE.SetMajorRadius(2.0), Standard_ConstructionError);
  EXPECT_THROW(anE.SetMinorRadius(6.0), Standard_ConstructionError);
  EXPECT_THROW(anE.SetMinorRadius(-1.0), Standard_ConstructionError);
  EXPECT_EQ(5.0, anE.MajorRadius());
  EXPECT_EQ(3.0, anE.MinorRadius());
}

TEST(gp_Elips2d, FociDirectricesAndShape)
{
  const gp_Elips2d anE = ellipse53();
  EXPECT_EQ(M_PI * 5.0 * 3.0, anE.Area());
  EXPECT_EQ(0.8, anE.Eccentricity());
  EXPECT_EQ(8.0, anE.Focal());
  EXPECT_EQ(9.0 / 5.0, anE.Parameter());
  EXPECT_TRUE(samePair(anE.Focus1(), 4.0, 0.0));
  EXPECT_TRUE(samePair(anE.Focus2(), -4.0, 0.0));
  EXPECT_EQ(5.0 / 0.8, anE.Directrix1().Location().X());
  EXPECT_EQ(-5.0 / 0.8, anE.Directrix2().Location().X());
  EXPECT_TRUE(samePair(anE.Directrix1().Direction(), -0.0, 1.0)); // Y = (-Xy, Xx)
  // A circle has no directrix; a null ellipse has eccentricity and parameter 0.
  const gp_Elips2d aCircle(gp_Ax2d(), 2.0, 2.0);
  EXPECT_THROW(aCircle.Directrix1(), Standard_ConstructionError);
  EXPECT_THROW(aCircle.Directrix2(), Standard_ConstructionError);
  const gp_Elips2d aPoint(gp_Ax2d(), 0.0, 0.0);
  EXPECT_EQ(0.0, aPoint.Eccentricity());
  EXPECT_EQ(0.0, aPoint.Parameter());
}

TEST(gp_Elips2d, CoefficientsOfAnEllipse)
{
  // Centred at (1, 2), radii 3 and 2: (x - 1)^2 / 9 + (y - 2)^2 / 4 - 1 = 0.
  double aK[6];
  coefficients(gp_Elips2d(gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)), 3.0, 2.0), aK);
  EXPECT_EQ(1.0 / 9.0, aK[0]);
  EXPECT_EQ(0.25, aK[1]);
  EXPECT_EQ(0.0, aK[2]);
  EXPECT_EQ(-1.0 / 9.0, aK[3]);
  EXPECT_EQ(-0.5, aK[4]);
  EXPECT_SAME_BITS(0x1.c71c71c71c720p-4, aK[5]); // (1/9 + 1) - 1, rounded twice
}

TEST(gp_Elips2d, CoefficientsOfFlatAndNullEllipses)
{
  // A null minor radius: (x - 1)^2 - 9 = 0, the doubled major axis.
  double aK[6];
  coefficients(gp_Elips2d(gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)), 3.0, 0.0), aK);
  EXPECT_EQ(1.0, aK[0]);
  EXPECT_EQ(0.0, aK[1]);
  EXPECT_EQ(0.0, aK[2]);
  EXPECT_EQ(-1.0, aK[3]);
  EXPECT_EQ(0.0, aK[4]);
  EXPECT_EQ(-8.0, aK[5]);
  // Both squares at most gp::Resolution(): all six are +0.
  coefficients(gp_Elips2d(gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)), 1e-155, 1e-156), aK);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_SAME_BITS(0.0, aK[i]);
  }
  // Aliased outputs: the last write (F) wins.
  double aV = 7.0;
  ellipse53().Coefficients(aV, aV, aV, aV, aV, aV);
  EXPECT_EQ(-1.0, aV);
}

TEST(gp_Elips2d, ReverseAndTransform)
{
  const gp_Elips2d anE = ellipse53();
  EXPECT_TRUE(anE.IsDirect());
  EXPECT_FALSE(anE.Reversed().IsDirect());
  gp_Trsf2d aT;
  aT.SetScale(gp_Pnt2d(0.0, 0.0), -2.0);
  const gp_Elips2d aMoved = anE.Transformed(aT);
  EXPECT_EQ(10.0, aMoved.MajorRadius());
  EXPECT_EQ(6.0, aMoved.MinorRadius());
  gp_Elips2d aCopy = anE;
  aCopy.Transform(aT);
  EXPECT_EQ(10.0, aCopy.MajorRadius());
  EXPECT_EQ(6.0, aCopy.MinorRadius());
  EXPECT_TRUE(samePair(aCopy.XAxis().Direction(), -1.0, -0.0));
}
