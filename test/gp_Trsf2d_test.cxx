// TKMath-lite unit tests: gp_Trsf2d, from first principles (no OCCT).
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_NullValue.hxx"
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

//! Rounded sines and cosines: a result meant to be a small integer is off by a few units of 2^-53 times it.
const double kRoundOff = 16.0 * DBL_EPSILON;

//! The image of (theX, theY) under theT.
gp_XY image(const gp_Trsf2d& theT, const double theX, const double theY)
{
  gp_XY aP(theX, theY);
  theT.Transforms(aP);
  return aP;
}

gp_Trsf2d translation(const double theX, const double theY)
{
  gp_Trsf2d aT;
  aT.SetTranslation(gp_Vec2d(theX, theY));
  return aT;
}

gp_Trsf2d rotation(const double theX, const double theY, const double theAngle)
{
  gp_Trsf2d aT;
  aT.SetRotation(gp_Pnt2d(theX, theY), theAngle);
  return aT;
}

gp_Trsf2d scale(const double theX, const double theY, const double theS)
{
  gp_Trsf2d aT;
  aT.SetScale(gp_Pnt2d(theX, theY), theS);
  return aT;
}
} // namespace

TEST(gp_Trsf2d, DefaultIsTheIdentity)
{
  const gp_Trsf2d aT;
  EXPECT_EQ(gp_Identity, aT.Form());
  EXPECT_EQ(1.0, aT.ScaleFactor());
  EXPECT_TRUE(samePair(aT.TranslationPart(), 0.0, 0.0));
  EXPECT_TRUE(samePair(image(aT, 3.0, -4.0), 3.0, -4.0));
  EXPECT_FALSE(aT.IsNegative());
}

TEST(gp_Trsf2d, SettersMakeTheirForms)
{
  gp_Trsf2d aT = translation(1.0, 2.0);
  EXPECT_EQ(gp_Translation, aT.Form());
  EXPECT_TRUE(samePair(image(aT, 1.0, 1.0), 2.0, 3.0));
  aT.SetTranslation(gp_Pnt2d(1.0, 1.0), gp_Pnt2d(0.0, 3.0));
  EXPECT_TRUE(samePair(aT.TranslationPart(), -1.0, 2.0));
  aT = rotation(1.0, 1.0, M_PI_2);
  EXPECT_EQ(gp_Rotation, aT.Form());
  EXPECT_TRUE(nearPair(image(aT, 2.0, 1.0), 1.0, 2.0, kRoundOff));
  aT = scale(1.0, 1.0, 3.0);
  EXPECT_EQ(gp_Scale, aT.Form());
  EXPECT_TRUE(samePair(image(aT, 2.0, 2.0), 4.0, 4.0));
  aT.SetMirror(gp_Pnt2d(1.0, 0.0));
  EXPECT_EQ(gp_PntMirror, aT.Form());
  EXPECT_EQ(-1.0, aT.ScaleFactor());
  EXPECT_TRUE(samePair(image(aT, 0.0, 1.0), 2.0, -1.0));
  EXPECT_FALSE(aT.IsNegative()); // the matrix is the identity: the scale factor carries the sign
  aT.SetMirror(gp_Ax2d(gp_Pnt2d(0.0, 2.0), gp_Dir2d(1.0, 0.0)));
  EXPECT_EQ(gp_Ax1Mirror, aT.Form());
  EXPECT_TRUE(samePair(image(aT, 5.0, 3.0), 5.0, 1.0));
  EXPECT_TRUE(aT.IsNegative());
}

TEST(gp_Trsf2d, ChangeOfFrames)
{
  // To a frame at (1, 1) turned a quarter turn: the point (1, 2) is on its X axis, at 1.
  gp_Trsf2d aT;
  aT.SetTransformation(gp_Ax2d(gp_Pnt2d(1.0, 1.0), gp_Dir2d(0.0, 1.0)));
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  EXPECT_TRUE(nearPair(image(aT, 1.0, 2.0), 1.0, 0.0, kRoundOff));
  // From that frame to itself: the identity map.
  const gp_Ax2d aFrame(gp_Pnt2d(1.0, 1.0), gp_Dir2d(0.6, 0.8));
  aT.SetTransformation(aFrame, aFrame);
  EXPECT_TRUE(nearPair(image(aT, 3.0, -2.0), 3.0, -2.0, kRoundOff));
}

TEST(gp_Trsf2d, SetTranslationPartAdjustsTheForm)
{
  gp_Trsf2d aT;
  aT.SetTranslationPart(gp_Vec2d(1.0, 0.0));
  EXPECT_EQ(gp_Translation, aT.Form());
  aT.SetTranslationPart(gp_Vec2d(DBL_MIN, -0.0));
  EXPECT_EQ(gp_Identity, aT.Form());
  aT = rotation(0.0, 0.0, 1.0);
  aT.SetTranslationPart(gp_Vec2d(0.0, 0.0));
  EXPECT_EQ(gp_Rotation, aT.Form());
  aT.SetTranslationPart(gp_Vec2d(0.0, 1.0));
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  aT = scale(1.0, 1.0, 2.0);
  aT.SetTranslationPart(gp_Vec2d(5.0, 5.0));
  EXPECT_EQ(gp_Scale, aT.Form());
}

TEST(gp_Trsf2d, SetScaleFactorAdjustsTheFormWithoutACheck)
{
  gp_Trsf2d aT;
  aT.SetScaleFactor(2.0);
  EXPECT_EQ(gp_Scale, aT.Form());
  aT.SetScaleFactor(-1.0);
  EXPECT_EQ(gp_PntMirror, aT.Form());
  aT.SetScaleFactor(1.0);
  EXPECT_EQ(gp_Translation, aT.Form());
  aT = rotation(0.0, 0.0, 1.0);
  aT.SetScaleFactor(1.0);
  EXPECT_EQ(gp_Rotation, aT.Form());
  aT.SetScaleFactor(0.0); // accepted
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  EXPECT_EQ(0.0, aT.ScaleFactor());
  EXPECT_THROW(aT.Invert(), Standard_ConstructionError);
  EXPECT_EQ(0.0, aT.ScaleFactor());
}

TEST(gp_Trsf2d, VectorialPartScalesOnlyTheDiagonalOfHomotheties)
{
  const gp_Trsf2d aScale = scale(0.0, 0.0, 2.0);
  const gp_Mat2d aM = aScale.VectorialPart();
  EXPECT_EQ(2.0, aM.Value(1, 1));
  EXPECT_EQ(2.0, aM.Value(2, 2));
  EXPECT_TRUE(tkml_test::sameBits(0.0, aM.Value(1, 2)));
  gp_Trsf2d aMirror;
  aMirror.SetMirror(gp_Ax2d(gp_Pnt2d(), gp_Dir2d(1.0, 0.0)));
  // scale -1 times every entry of diag(-1, 1) with -0 off the diagonal
  const gp_Mat2d aN = aMirror.VectorialPart();
  EXPECT_EQ(1.0, aN.Value(1, 1));
  EXPECT_EQ(-1.0, aN.Value(2, 2));
  EXPECT_TRUE(tkml_test::sameBits(0.0, aN.Value(1, 2)));
  EXPECT_EQ(-2.0, scale(0.0, 0.0, -2.0).Value(1, 1));
  EXPECT_EQ(5.0, translation(5.0, 6.0).Value(1, 3));
  EXPECT_EQ(6.0, translation(5.0, 6.0).Value(2, 3));
  EXPECT_THROW(aScale.Value(3, 1), Standard_OutOfRange);
  EXPECT_THROW(aScale.Value(1, 4), Standard_OutOfRange);
  EXPECT_THROW(aScale.Value(0, 1), Standard_OutOfRange);
}

TEST(gp_Trsf2d, RotationPartIsTheAngleOfTheMatrix)
{
  EXPECT_TRUE(tkml_test::sameBits(std::atan2(std::sin(0.5), std::cos(0.5)), rotation(3.0, 4.0, 0.5).RotationPart()));
  EXPECT_TRUE(tkml_test::sameBits(0.0, gp_Trsf2d().RotationPart()));
  // a null first column: atan2(0, 0) is refused
  gp_Trsf aPermutation;
  aPermutation.SetValues(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(gp_Trsf2d(aPermutation).RotationPart(), Standard_NullValue);
}

TEST(gp_Trsf2d, InverseUndoesTheMap)
{
  const gp_Trsf2d aT = rotation(1.0, 2.0, 0.75).Multiplied(scale(-1.0, 0.5, 3.0));
  const gp_XY aP = image(aT, 0.25, -1.5);
  EXPECT_TRUE(nearPair(image(aT.Inverted(), aP.X(), aP.Y()), 0.25, -1.5, 4.0 * kRoundOff));
  gp_Trsf2d aU = translation(1.0, -2.0);
  aU.Invert();
  EXPECT_TRUE(samePair(aU.TranslationPart(), -1.0, 2.0));
  gp_Trsf2d aV = scale(1.0, 1.0, 4.0);
  aV.Invert();
  EXPECT_EQ(0.25, aV.ScaleFactor());
  EXPECT_TRUE(samePair(image(aV, 1.0, 5.0), 1.0, 2.0));
  gp_Trsf2d anId;
  anId.Invert();
  EXPECT_EQ(gp_Identity, anId.Form());
}

TEST(gp_Trsf2d, CompositionAppliesTheArgumentFirst)
{
  const gp_Trsf2d aT = translation(1.0, 0.0);
  const gp_Trsf2d aS = scale(0.0, 0.0, 2.0);
  // (T o S)(p) = 2p + (1, 0); (S o T)(p) = 2(p + (1, 0))
  EXPECT_TRUE(samePair(image(aT * aS, 1.0, 1.0), 3.0, 2.0));
  gp_Trsf2d aPre = aT;
  aPre.PreMultiply(aS);
  EXPECT_TRUE(samePair(image(aPre, 1.0, 1.0), 4.0, 2.0));
  gp_Trsf2d aPost = aT;
  aPost *= aS;
  EXPECT_TRUE(samePair(image(aPost, 1.0, 1.0), 3.0, 2.0));
  // two point mirrors make a translation
  gp_Trsf2d aM1;
  aM1.SetMirror(gp_Pnt2d(1.0, 0.0));
  gp_Trsf2d aM2;
  aM2.SetMirror(gp_Pnt2d(0.0, 0.0));
  const gp_Trsf2d aTr = aM1 * aM2;
  EXPECT_EQ(gp_Translation, aTr.Form());
  EXPECT_EQ(1.0, aTr.ScaleFactor());
  EXPECT_TRUE(samePair(image(aTr, 0.0, 0.0), 2.0, 0.0));
  // two line mirrors make a rotation
  gp_Trsf2d aL1;
  aL1.SetMirror(gp_Ax2d(gp_Pnt2d(), gp_Dir2d(1.0, 0.0)));
  gp_Trsf2d aL2;
  aL2.SetMirror(gp_Ax2d(gp_Pnt2d(), gp_Dir2d(1.0, 1.0)));
  const gp_Trsf2d aRot = aL2 * aL1;
  EXPECT_EQ(gp_Rotation, aRot.Form());
  EXPECT_TRUE(nearPair(image(aRot, 1.0, 0.0), 0.0, 1.0, kRoundOff));
}

TEST(gp_Trsf2d, RotationTimesRotationTestsItsOwnTranslation)
{
  // this rotation is about the origin (t = 0): the other's translation is dropped, as in the reference
  gp_Trsf2d aT = rotation(0.0, 0.0, 0.0);
  const gp_Trsf2d anOther = rotation(1.0, 1.0, M_PI);
  aT.Multiply(anOther);
  EXPECT_TRUE(samePair(aT.TranslationPart(), 0.0, 0.0));
}

TEST(gp_Trsf2d, PowersOfEachForm)
{
  EXPECT_TRUE(samePair(translation(1.0, -2.0).Powered(3).TranslationPart(), 3.0, -6.0));
  gp_Trsf2d aT = translation(1.0, -2.0);
  EXPECT_TRUE(samePair(aT.Powered(-2).TranslationPart(), -2.0, 4.0));
  EXPECT_EQ(gp_Identity, aT.Powered(0).Form());
  gp_Trsf2d aS = scale(1.0, 1.0, 2.0);
  EXPECT_EQ(8.0, aS.Powered(3).ScaleFactor());
  EXPECT_TRUE(samePair(image(aS.Powered(3), 0.0, 0.0), -7.0, -7.0));
  gp_Trsf2d aMirror;
  aMirror.SetMirror(gp_Pnt2d(3.0, 4.0));
  EXPECT_EQ(gp_Identity, aMirror.Powered(2).Form());
  EXPECT_EQ(gp_PntMirror, aMirror.Powered(-3).Form());
  gp_Trsf2d aR = rotation(0.0, 0.0, M_PI_2);
  EXPECT_TRUE(nearPair(image(aR.Powered(4), 1.0, 0.0), 1.0, 0.0, kRoundOff));
  gp_Trsf2d anId;
  anId.Power(INT_MIN);
  EXPECT_EQ(gp_Identity, anId.Form());
}

TEST(gp_Trsf2d, SetValuesNormalisesAndOrthogonalises)
{
  gp_Trsf2d aT;
  // 2 times a quarter turn, then (5, 6)
  aT.SetValues(0.0, -2.0, 5.0, 2.0, 0.0, 6.0);
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  EXPECT_EQ(2.0, aT.ScaleFactor());
  EXPECT_TRUE(samePair(image(aT, 1.0, 0.0), 5.0, 8.0));
  // a mirror: det < 0, the root of |det|
  aT.SetValues(3.0, 0.0, 0.0, 0.0, -3.0, 0.0);
  EXPECT_EQ(3.0, aT.ScaleFactor());
  EXPECT_TRUE(aT.IsNegative());
  EXPECT_THROW(aT.SetValues(1.0, 2.0, 0.0, 2.0, 4.0, 0.0), Standard_ConstructionError);
  EXPECT_EQ(3.0, aT.ScaleFactor());
}

TEST(gp_Trsf2d, ConversionsWithTheThreeDimensionalTransformation)
{
  const gp_Trsf2d aT = rotation(1.0, 2.0, 0.5).Multiplied(scale(0.0, 0.0, 2.0));
  const gp_Trsf aT3d(aT);
  EXPECT_EQ(aT.Form(), aT3d.Form());
  EXPECT_EQ(aT.ScaleFactor(), aT3d.ScaleFactor());
  EXPECT_EQ(aT.HVectorialPart().Value(2, 1), aT3d.HVectorialPart().Value(2, 1));
  EXPECT_EQ(1.0, aT3d.HVectorialPart().Value(3, 3));
  EXPECT_TRUE(tkml_test::sameBits(0.0, aT3d.TranslationPart().Z()));
  const gp_Trsf2d aBack(aT3d);
  EXPECT_TRUE(samePair(aBack.TranslationPart(), aT.TranslationPart().X(), aT.TranslationPart().Y()));
  EXPECT_EQ(aT.HVectorialPart().Value(1, 2), aBack.HVectorialPart().Value(1, 2));
  // a line mirror becomes a half turn about the line in space: scale 1, the whole matrix negated
  gp_Trsf2d aMirror;
  aMirror.SetMirror(gp_Ax2d(gp_Pnt2d(), gp_Dir2d(1.0, 0.0)));
  const gp_Trsf aHalfTurn(aMirror);
  EXPECT_EQ(gp_Ax1Mirror, aHalfTurn.Form());
  EXPECT_EQ(1.0, aHalfTurn.ScaleFactor());
  EXPECT_EQ(-1.0, aHalfTurn.HVectorialPart().Value(3, 3));
  EXPECT_TRUE(tkml_test::sameBits(-0.0, aHalfTurn.HVectorialPart().Value(1, 3)));
}
