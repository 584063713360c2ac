// TKMath-lite unit tests: gp_Hypr, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Hypr.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>
#include <Standard_DomainError.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "TestUlp.hxx"

namespace
{
//! Normalising and crossing unit vectors rounds each coordinate once or twice.
const double kRoundOff = 4.0 * DBL_EPSILON;

//! The hyperbola x^2/9 - y^2/16 = 1 in the XY plane: c = 5, e = 5/3.
gp_Hypr hyperbola34() { return gp_Hypr(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), 3., 4.); }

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

TEST(gp_Hypr, DefaultIsAPlaceholderWithANegativeMinorRadius)
{
  const gp_Hypr aH;
  EXPECT_EQ(DBL_MAX, aH.MajorRadius());
  EXPECT_EQ(-DBL_MAX, aH.MinorRadius());
}

TEST(gp_Hypr, RadiiMustNotBeNegative)
{
  const gp_Ax2 aFrame;
  EXPECT_THROW(gp_Hypr(aFrame, -1., 1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Hypr(aFrame, 1., -1.), Standard_ConstructionError);
  EXPECT_NO_THROW(gp_Hypr(aFrame, 1., 5.)); // the minor radius may exceed the major one
  gp_Hypr aH = hyperbola34();
  EXPECT_THROW(aH.SetMajorRadius(-1.), Standard_ConstructionError);
  EXPECT_THROW(aH.SetMinorRadius(-1.), Standard_ConstructionError);
  aH.SetMajorRadius(7.);
  aH.SetMinorRadius(8.);
  EXPECT_EQ(7., aH.MajorRadius());
  EXPECT_EQ(8., aH.MinorRadius());
}

TEST(gp_Hypr, FociEccentricityParameterDirectrices)
{
  const gp_Hypr aH = hyperbola34();
  EXPECT_EQ(10., aH.Focal());
  EXPECT_EQ(5. / 3., aH.Eccentricity());
  EXPECT_EQ(16. / 3., aH.Parameter());
  EXPECT_TRUE(tkml_test::sameCoords(aH.Focus1(), 5., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aH.Focus2(), -5., 0., 0.));
  // a / e = 9/5, computed as 3 / (5/3).
  EXPECT_NEAR(1.8, aH.Directrix1().Location().X(), kRoundOff);
  EXPECT_NEAR(-1.8, aH.Directrix2().Location().X(), kRoundOff);
  EXPECT_TRUE(equalCoords(aH.Directrix1().Direction(), 0., 1., 0.));
}

TEST(gp_Hypr, AsymptotesHaveSlopeBOverA)
{
  const gp_Hypr aH = hyperbola34();
  const gp_Dir aD1 = aH.Asymptote1().Direction();
  EXPECT_NEAR(0.6, aD1.X(), kRoundOff);
  EXPECT_NEAR(0.8, aD1.Y(), kRoundOff);
  const gp_Dir aD2 = aH.Asymptote2().Direction();
  EXPECT_NEAR(0.6, aD2.X(), kRoundOff);
  EXPECT_NEAR(-0.8, aD2.Y(), kRoundOff);
}

TEST(gp_Hypr, ANullMajorRadiusHasNoEccentricity)
{
  const gp_Hypr aH(gp_Ax2(), 0., 1.);
  EXPECT_THROW(aH.Eccentricity(), Standard_DomainError);
  EXPECT_THROW(aH.Parameter(), Standard_DomainError);
  EXPECT_THROW(aH.Directrix1(), Standard_DomainError);
  EXPECT_THROW(aH.Directrix2(), Standard_DomainError);
  EXPECT_THROW(aH.Asymptote1(), Standard_ConstructionError);
  EXPECT_THROW(aH.Asymptote2(), Standard_ConstructionError);
}

TEST(gp_Hypr, Branches)
{
  const gp_Hypr aH = hyperbola34();
  const gp_Hypr anOther = aH.OtherBranch();
  EXPECT_EQ(-1., anOther.Position().XDirection().X());
  EXPECT_EQ(3., anOther.MajorRadius());
  const gp_Hypr aConjugate1 = aH.ConjugateBranch1();
  EXPECT_TRUE(equalCoords(aConjugate1.Position().XDirection(), 0., 1., 0.));
  EXPECT_EQ(4., aConjugate1.MajorRadius());
  EXPECT_EQ(3., aConjugate1.MinorRadius());
  const gp_Hypr aConjugate2 = aH.ConjugateBranch2();
  EXPECT_EQ(-1., aConjugate2.Position().XDirection().Y());
  EXPECT_EQ(4., aConjugate2.MajorRadius());
  // The default hyperbola's negative minor radius makes its branches fail their own radius check.
  EXPECT_THROW(gp_Hypr().ConjugateBranch1(), Standard_ConstructionError);
  EXPECT_THROW(gp_Hypr().OtherBranch(), Standard_ConstructionError);
}

TEST(gp_Hypr, SettersMirrorsAndMotions)
{
  gp_Hypr aH = hyperbola34();
  aH.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aH.Location(), 1., 2., 3.));
  EXPECT_EQ(1., aH.Position().XDirection().X()); // rebuilt through the three-direction frame constructor
  aH.SetAxis(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_TRUE(equalCoords(aH.Axis().Direction(), 0., 1., 0.));
  aH.SetPosition(gp_Ax2());
  EXPECT_TRUE(equalCoords(aH.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(equalCoords(aH.YAxis().Direction(), 0., 1., 0.));

  EXPECT_EQ(2., hyperbola34().Mirrored(gp_Pnt(1., 0., 0.)).Location().X());
  // In its own plane X and Y stay, and the right-handed frame rebuilds N = X x Y: N stays too.
  EXPECT_EQ(1., hyperbola34().Mirrored(gp_Ax2()).Axis().Direction().Z());
  EXPECT_EQ(-1., hyperbola34().Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.))).Axis().Direction().Z());
  gp_Hypr aCopy = hyperbola34();
  aCopy.Mirror(gp_Pnt(1., 0., 0.));
  EXPECT_EQ(2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)));
  EXPECT_EQ(-2., aCopy.Location().X());
  aCopy.Mirror(gp_Ax2(gp_Pnt(), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().X());

  EXPECT_EQ(6., hyperbola34().Scaled(gp_Pnt(), -2.).MajorRadius());
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(), -0.5);
  EXPECT_EQ(2., hyperbola34().Transformed(aT).MinorRadius());
  aCopy = hyperbola34();
  aCopy.Scale(gp_Pnt(), 2.);
  aCopy.Transform(aT);
  EXPECT_EQ(3., aCopy.MajorRadius());
  aCopy.Rotate(gp_Ax1(), M_PI_2); // X was turned round by the negative scale of aT
  EXPECT_NEAR(-1., aCopy.Position().XDirection().Y(), kRoundOff);
  EXPECT_NEAR(1., hyperbola34().Rotated(gp_Ax1(), M_PI_2).Position().XDirection().Y(), kRoundOff);
  aCopy.Translate(gp_Vec(1., 0., 0.));
  aCopy.Translate(gp_Pnt(), gp_Pnt(0., 1., 0.));
  EXPECT_NEAR(1., aCopy.Location().Y(), kRoundOff);
  EXPECT_EQ(1., hyperbola34().Translated(gp_Vec(1., 0., 0.)).Location().X());
  EXPECT_EQ(1., hyperbola34().Translated(gp_Pnt(), gp_Pnt(0., 1., 0.)).Location().Y());
}
