// TKMath-lite unit tests: gp_Parab, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Parab.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "TestUlp.hxx"

namespace
{
//! A quarter turn is built from sin and cos of a rounded pi/2: coordinates meant to be 0 or 1 are off by
//! a few rounding errors of 1.
const double kQuarterTurnRoundOff = 4.0 * DBL_EPSILON;

//! y^2 = 8x in the XY plane: focal length 2.
gp_Parab parabola2() { return gp_Parab(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), 2.); }

//! Success when the coordinates of theValue equal (x, y, z) as numbers: a zero of either sign matches 0.
template <class Coords>
testing::AssertionResult equalCoords(const Coords& theValue, double theX, double theY, double theZ)
{
  if (theValue.X() == theX && theValue.Y() == theY && theValue.Z() == theZ)
  {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "(" << theValue.X() << ", " << theValue.Y() << ", " << theValue.Z()
                                     << ") instead of (" << theX << ", " << theY << ", " << theZ << ")";
}
} // namespace

TEST(gp_Parab, DefaultIsAPlaceholder) { EXPECT_EQ(DBL_MAX, gp_Parab().Focal()); }

TEST(gp_Parab, FocalLengthMustNotBeNegative)
{
  EXPECT_THROW(gp_Parab(gp_Ax2(), -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Parab(gp_Ax2(), 0.));
  gp_Parab aP = parabola2();
  EXPECT_THROW(aP.SetFocal(-1.), Standard_ConstructionError);
  aP.SetFocal(3.);
  EXPECT_EQ(3., aP.Focal());
}

TEST(gp_Parab, FocusDirectrixParameter)
{
  const gp_Parab aP = parabola2();
  EXPECT_EQ(4., aP.Parameter());
  EXPECT_TRUE(tkml_test::sameCoords(aP.Focus(), 2., 0., 0.));
  const gp_Ax1 aD = aP.Directrix();
  EXPECT_TRUE(tkml_test::sameCoords(aD.Location(), -2., 0., 0.));
  EXPECT_TRUE(equalCoords(aD.Direction(), 0., 1., 0.));
  EXPECT_TRUE(equalCoords(aP.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aP.YAxis().Direction(), 0., 1., 0.));
}

TEST(gp_Parab, FromDirectrixAndFocus)
{
  // Directrix: the Y axis; focus (4, 0, 0): apex halfway, at (2, 0, 0), opening towards +X.
  const gp_Parab aP(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 1., 0.)), gp_Pnt(4., 0., 0.));
  EXPECT_EQ(2., aP.Focal());
  EXPECT_TRUE(tkml_test::sameCoords(aP.Location(), 2., 0., 0.));
  EXPECT_EQ(1., aP.Position().XDirection().X());
  EXPECT_EQ(1., aP.Axis().Direction().Z()); // X x directrix
  EXPECT_EQ(4., aP.Focus().X());
  // A focus on the directrix leaves no normal to it.
  EXPECT_THROW(gp_Parab(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 1., 0.)), gp_Pnt(0., 3., 0.)),
               Standard_ConstructionError);
}

TEST(gp_Parab, SettersMirrorsAndMotions)
{
  gp_Parab aP = parabola2();
  aP.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.Location(), 1., 2., 3.));
  aP.SetAxis(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_TRUE(equalCoords(aP.Axis().Direction(), 0., 1., 0.));
  aP.SetPosition(gp_Ax2());
  EXPECT_TRUE(tkml_test::sameCoords(aP.Position().Location(), 0., 0., 0.));

  EXPECT_EQ(2., parabola2().Mirrored(gp_Pnt(1., 0., 0.)).Location().X());
  // In its own plane X and Y stay, and the right-handed frame rebuilds N = X x Y: N stays too.
  EXPECT_EQ(1., parabola2().Mirrored(gp_Ax2()).Axis().Direction().Z());
  EXPECT_EQ(-1., parabola2().Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Axis().Direction().Z());
  gp_Parab aCopy = parabola2();
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());
  EXPECT_EQ(2., aCopy.Focal());

  EXPECT_EQ(4., parabola2().Scaled(gp_Pnt(), -2.).Focal());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(1., parabola2().Transformed(aT).Focal());
  aCopy = parabola2();
  aCopy.Scale(gp_Pnt(), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(2., aCopy.Focal());
  aCopy.Rotate(gp_Ax1(), M_PI_2); // X was turned round by the negative scale of aT
  EXPECT_NEAR(-1., aCopy.Position().XDirection().Y(), kQuarterTurnRoundOff);
  EXPECT_NEAR(1., parabola2().Rotated(gp_Ax1(), M_PI_2).Position().XDirection().Y(), kQuarterTurnRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aCopy.Location(), 1., 1., 0.));
  EXPECT_EQ(1., parabola2().Translated(gp_Vec(1., 0., 0.)).Location().X());
  EXPECT_EQ(1., parabola2().Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
