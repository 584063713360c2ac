// TKMath-lite unit tests: gp_GTrsf2d, from first principles (no OCCT).
#include "gp_Ax1.hxx"
#include "gp_Ax2d.hxx"
#include "gp_GTrsf2d.hxx"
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

namespace
{
using tkml_test::nearPair;
using tkml_test::samePair;

//! Rounded unit directions: a result meant to be a small integer is off by a few units of 2^-53 times it.
const double kRoundOff = 16.0 * DBL_EPSILON;

//! The shear (x, y) -> (x + y, y) followed by the translation (1, 0).
gp_GTrsf2d shear()
{
  gp_Mat2d aM;
  aM.SetRows(gp_XY(1.0, 1.0), gp_XY(0.0, 1.0));
  return gp_GTrsf2d(aM, gp_XY(1.0, 0.0));
}
} // namespace

TEST(gp_GTrsf2d, ConstructorsAndAccessors)
{
  const gp_GTrsf2d anId;
  EXPECT_EQ(gp_Identity, anId.Form());
  EXPECT_TRUE(samePair(anId.Transformed(gp_XY(3.0, 4.0)), 3.0, 4.0));
  const gp_GTrsf2d aShear = shear();
  EXPECT_EQ(gp_Other, aShear.Form());
  EXPECT_TRUE(samePair(aShear.Transformed(gp_XY(1.0, 2.0)), 4.0, 2.0));
  EXPECT_EQ(1.0, aShear.Value(1, 2));
  EXPECT_EQ(1.0, aShear(1, 3));
  EXPECT_TRUE(samePair(aShear.TranslationPart(), 1.0, 0.0));
  EXPECT_EQ(1.0, aShear.VectorialPart().Value(1, 2));
  EXPECT_FALSE(aShear.IsNegative());
  EXPECT_FALSE(aShear.IsSingular());
  EXPECT_THROW(aShear.Value(3, 1), Standard_OutOfRange);
  EXPECT_THROW(aShear.Value(1, 4), Standard_OutOfRange);
  gp_Trsf2d aScale;
  aScale.SetScale(gp_Pnt2d(0.0, 0.0), 3.0);
  const gp_GTrsf2d aFromTrsf(aScale);
  EXPECT_EQ(gp_Scale, aFromTrsf.Form());
  // for the forms but gp_Other, Value carries the scale factor
  EXPECT_EQ(3.0, aFromTrsf.Value(1, 1));
  EXPECT_EQ(1.0, aFromTrsf.VectorialPart().Value(1, 1));
  double aX = 1.0, aY = 1.0;
  aFromTrsf.Transforms(aX, aY);
  EXPECT_EQ(3.0, aX);
  EXPECT_EQ(3.0, aY);
}

TEST(gp_GTrsf2d, SettersMakeTheFormOther)
{
  gp_GTrsf2d aG;
  aG.SetValue(1, 2, 5.0);
  EXPECT_EQ(gp_Other, aG.Form());
  aG.SetValue(2, 3, -1.0);
  EXPECT_TRUE(samePair(aG.Transformed(gp_XY(0.0, 1.0)), 5.0, 0.0));
  EXPECT_THROW(aG.SetValue(0, 1, 1.0), Standard_OutOfRange);
  gp_GTrsf2d aV;
  gp_Mat2d aM;
  aM.SetRows(gp_XY(1.0, 2.0), gp_XY(2.0, 4.0));
  aV.SetVectorialPart(aM);
  EXPECT_EQ(gp_Other, aV.Form());
  EXPECT_TRUE(aV.IsSingular());
  gp_GTrsf2d aT;
  aT.SetTranslationPart(gp_XY(0.0, 0.0));
  EXPECT_EQ(gp_Translation, aT.Form()); // no test for a null translation
  gp_Trsf2d aRot;
  aRot.SetRotation(gp_Pnt2d(), 1.0);
  aT.SetTrsf2d(aRot);
  EXPECT_EQ(gp_Rotation, aT.Form());
  aT.SetTranslationPart(gp_XY(1.0, 0.0));
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
}

TEST(gp_GTrsf2d, AffinityStretchesAwayFromTheAxis)
{
  // Ratio 3 about the line y = 1: (x, y) -> (x, 1 + 3 (y - 1)).
  gp_GTrsf2d aG;
  aG.SetAffinity(gp_Ax2d(gp_Pnt2d(0.0, 1.0), gp_Dir2d(1.0, 0.0)), 3.0);
  EXPECT_EQ(gp_Other, aG.Form());
  EXPECT_TRUE(samePair(aG.Transformed(gp_XY(5.0, 2.0)), 5.0, 4.0));
  EXPECT_TRUE(samePair(aG.Transformed(gp_XY(-2.0, 1.0)), -2.0, 1.0));
}

TEST(gp_GTrsf2d, Trsf2dChecksOrthonormalColumns)
{
  EXPECT_THROW(shear().Trsf2d(), Standard_ConstructionError);
  gp_Trsf2d aRot;
  aRot.SetRotation(gp_Pnt2d(1.0, 1.0), 0.3);
  const gp_Trsf2d aBack = gp_GTrsf2d(aRot).Trsf2d();
  EXPECT_EQ(gp_Rotation, aBack.Form());
  EXPECT_TRUE(samePair(aBack.TranslationPart(), aRot.TranslationPart().X(), aRot.TranslationPart().Y()));
  // the form gp_Other is refused whatever the matrix
  EXPECT_THROW(gp_GTrsf2d(aRot.HVectorialPart(), gp_XY()).Trsf2d(), Standard_ConstructionError);
  // columns not of unit length under a form of gp_Trsf2d: the XY block of a 3D turn about the X axis
  gp_Trsf aTurn;
  aTurn.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(1.0, 0.0, 0.0)), 1.0);
  const gp_GTrsf2d aTilted((gp_Trsf2d(aTurn)));
  EXPECT_EQ(gp_Rotation, aTilted.Form());
  EXPECT_THROW(aTilted.Trsf2d(), Standard_ConstructionError);
}

TEST(gp_GTrsf2d, InverseAndComposition)
{
  gp_GTrsf2d aG = shear();
  const gp_XY anImage = aG.Transformed(gp_XY(0.5, -0.25));
  aG.Invert();
  EXPECT_TRUE(samePair(aG.Transformed(anImage), 0.5, -0.25));
  EXPECT_TRUE(samePair((shear() * shear().Inverted()).Transformed(gp_XY(3.0, 7.0)), 3.0, 7.0));
  gp_GTrsf2d aTwice = shear();
  aTwice *= shear();
  EXPECT_TRUE(samePair(aTwice.Transformed(gp_XY(0.0, 1.0)), 4.0, 1.0));
  gp_GTrsf2d aPre = shear();
  aPre.PreMultiply(shear());
  EXPECT_TRUE(samePair(aPre.Transformed(gp_XY(0.0, 1.0)), 4.0, 1.0));
  EXPECT_TRUE(samePair(shear().Multiplied(shear()).Transformed(gp_XY(0.0, 1.0)), 4.0, 1.0));
  // two similarities compose through gp_Trsf2d
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(1.0, 0.0));
  gp_Trsf2d aS;
  aS.SetScale(gp_Pnt2d(0.0, 0.0), 2.0);
  const gp_GTrsf2d aComposed = gp_GTrsf2d(aT) * gp_GTrsf2d(aS);
  EXPECT_EQ(gp_Scale, aComposed.Form());
  EXPECT_TRUE(samePair(aComposed.Transformed(gp_XY(1.0, 1.0)), 3.0, 2.0));
}

TEST(gp_GTrsf2d, PowersOfEachKind)
{
  EXPECT_TRUE(samePair(shear().Powered(3).Transformed(gp_XY(0.0, 1.0)), 6.0, 1.0));
  EXPECT_EQ(gp_Identity, shear().Powered(0).Form());
  EXPECT_TRUE(samePair(shear().Powered(-1).Transformed(gp_XY(4.0, 2.0)), 1.0, 2.0));
  // A similarity raised to a negative power N < -1 is inverted twice: it ends up raised to |N|.
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(1.0, 0.0));
  gp_GTrsf2d aG(aT);
  aG.Power(-2);
  EXPECT_TRUE(samePair(aG.TranslationPart(), 2.0, 0.0));
  gp_GTrsf2d aH(aT);
  aH.Power(-1);
  EXPECT_TRUE(samePair(aH.TranslationPart(), -1.0, -0.0));
  gp_GTrsf2d anOther = shear();
  anOther.Power(INT_MIN + 1);
  EXPECT_EQ(gp_Other, anOther.Form());
}
