// TKMath-lite: first-principles unit tests of gp_GTrsf (no OCCT involved).
#include <gtest/gtest.h>

#include "NCollection_Mat4.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_GTrsf.hxx"
#include "gp_Mat.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestUlp.hxx"

#include <climits>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace
{
//! Asserts that theActual is exactly (theX, theY, theZ); the values here are exact in binary (the sign of
//! a zero is left to the comparison suite).
void expectXYZ(const gp_XYZ& theActual, const double theX, const double theY, const double theZ)
{
  EXPECT_EQ(theX, theActual.X()) << tkml_test::describe(theX, theActual.X());
  EXPECT_EQ(theY, theActual.Y()) << tkml_test::describe(theY, theActual.Y());
  EXPECT_EQ(theZ, theActual.Z()) << tkml_test::describe(theZ, theActual.Z());
}

//! Asserts that theActual holds exactly the nine values of theExpected (row by row).
void expectMat(const gp_Mat& theActual, const double (&theExpected)[9])
{
  for (int i = 0; i < 9; ++i)
  {
    const double aGot = theActual.Value(1 + i / 3, 1 + i % 3);
    EXPECT_EQ(theExpected[i], aGot) << "entry " << i << ": " << tkml_test::describe(theExpected[i], aGot);
  }
}

//! The general map x -> diag(2, 4, 8) x + (1, 1, 1): every power and inverse is exact in binary.
gp_GTrsf diagonalMap() { return gp_GTrsf(gp_Mat(2., 0., 0., 0., 4., 0., 0., 0., 8.), gp_XYZ(1., 1., 1.)); }

//! A quarter turn about Z with scale 2 and a translation, as a similarity.
gp_Trsf scaledQuarterTurn()
{
  gp_Trsf aRotation;
  aRotation.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(0., 0., 1.)), 0.5 * M_PI);
  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(1., 0., 0.), 2.);
  aRotation.Multiply(aScale);
  return aRotation;
}
} // namespace

TEST(gp_GTrsf, DefaultIsTheIdentity)
{
  const gp_GTrsf aG;
  EXPECT_EQ(gp_Identity, aG.Form());
  expectMat(aG.VectorialPart(), {1., 0., 0., 0., 1., 0., 0., 0., 1.});
  expectXYZ(aG.TranslationPart(), 0., 0., 0.);
  EXPECT_EQ(1., aG.Value(2, 2));
  gp_XYZ aP(3., -4., 5.);
  aG.Transforms(aP);
  expectXYZ(aP, 3., -4., 5.);
}

TEST(gp_GTrsf, FromASimilarityKeepsItsParts)
{
  const gp_Trsf aT = scaledQuarterTurn();
  const gp_GTrsf aG(aT);
  EXPECT_EQ(aT.Form(), aG.Form());
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 4; ++aCol)
    {
      EXPECT_TRUE(tkml_test::sameBits(aT.Value(aRow, aCol), aG.Value(aRow, aCol))) << aRow << ", " << aCol;
    }
  }
  // the scale is applied by Value and Transforms, not stored in M
  EXPECT_TRUE(tkml_test::sameBits(aT.HVectorialPart().Value(1, 2), aG.VectorialPart().Value(1, 2)));
  gp_XYZ aP(1., 2., 3.), aQ(1., 2., 3.);
  aG.Transforms(aP);
  aT.Transforms(aQ);
  expectXYZ(aP, aQ.X(), aQ.Y(), aQ.Z());
  const gp_Trsf aBack = aG.Trsf();
  EXPECT_EQ(aT.ScaleFactor(), aBack.ScaleFactor());
  EXPECT_EQ(aT.Form(), aBack.Form());
}

TEST(gp_GTrsf, FromAMatrixIsGeneral)
{
  const gp_GTrsf aG = diagonalMap();
  EXPECT_EQ(gp_Other, aG.Form());
  EXPECT_EQ(4., aG.Value(2, 2)); // M itself, no scale
  EXPECT_EQ(1., aG(3, 4));
  double aX = 1., aY = 1., aZ = 1.;
  aG.Transforms(aX, aY, aZ);
  EXPECT_EQ(3., aX);
  EXPECT_EQ(5., aY);
  EXPECT_EQ(9., aZ);
  EXPECT_THROW(aG.Trsf(), Standard_ConstructionError);
}

TEST(gp_GTrsf, AffinityAboutALineScalesTheDistanceToIt)
{
  // axis Z through (1, 2, 0), ratio 3: (2, 2, 5) is 1 from the axis along X, and goes to 3 from it
  gp_GTrsf aG;
  aG.SetAffinity(gp_Ax1(gp_Pnt(1., 2., 0.), gp_Dir(0., 0., 1.)), 3.);
  EXPECT_EQ(gp_Other, aG.Form());
  gp_XYZ aP(2., 2., 5.);
  aG.Transforms(aP);
  expectXYZ(aP, 4., 2., 5.);
  gp_XYZ anOnAxis(1., 2., -7.);
  aG.Transforms(anOnAxis);
  expectXYZ(anOnAxis, 1., 2., -7.);
}

TEST(gp_GTrsf, AffinityAboutAPlaneScalesTheDistanceToIt)
{
  // plane z = 1, ratio 0.5: (3, 4, 5) is 4 above it and goes to 2 above it
  gp_GTrsf aG;
  aG.SetAffinity(gp_Ax2(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.)), 0.5);
  EXPECT_EQ(gp_Other, aG.Form());
  gp_XYZ aP(3., 4., 5.);
  aG.Transforms(aP);
  expectXYZ(aP, 3., 4., 3.);
  EXPECT_TRUE(aG.IsNegative() == false);
  // ratio -1 is the mirror in the plane: a negative determinant; ratio 0 a projection: singular
  aG.SetAffinity(gp_Ax2(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.)), -1.);
  EXPECT_TRUE(aG.IsNegative());
  aG.SetAffinity(gp_Ax2(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.)), 0.);
  EXPECT_TRUE(aG.IsSingular());
}

TEST(gp_GTrsf, SetValueFoldsTheScaleIntoTheMatrix)
{
  gp_GTrsf aG(scaledQuarterTurn());
  const double aScaledEntry = aG.Value(1, 2); // -2, the scale times M(1, 2)
  aG.SetValue(3, 3, 7.);
  EXPECT_EQ(gp_Other, aG.Form());
  EXPECT_EQ(aScaledEntry, aG.Value(1, 2));
  EXPECT_EQ(aScaledEntry, aG.VectorialPart().Value(1, 2));
  EXPECT_EQ(7., aG.Value(3, 3));
  EXPECT_THROW(aG.Trsf(), Standard_ConstructionError);
}

TEST(gp_GTrsf, SetValueInColumnFourTurnsTheIdentityIntoATranslation)
{
  gp_GTrsf aG;
  aG.SetValue(2, 4, 0.);
  EXPECT_EQ(gp_Translation, aG.Form());
  // other forms keep their tag (SetTranslationPart would make this one compound)
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.)), 0.25);
  gp_GTrsf aRotation(aT);
  aRotation.SetValue(1, 4, 5.);
  EXPECT_EQ(gp_Rotation, aRotation.Form());
  EXPECT_EQ(5., aRotation.TranslationPart().X());
}

TEST(gp_GTrsf, IndicesOutsideTheMatrixThrow)
{
  gp_GTrsf aG;
  EXPECT_THROW(aG.Value(0, 1), Standard_OutOfRange);
  EXPECT_THROW(aG.Value(1, 5), Standard_OutOfRange);
  EXPECT_THROW(aG(4, 1), Standard_OutOfRange);
  EXPECT_THROW(aG.SetValue(1, 0, 1.), Standard_OutOfRange);
  EXPECT_THROW(aG.SetValue(INT_MIN, 4, 1.), Standard_OutOfRange);
  EXPECT_EQ(gp_Identity, aG.Form());
}

TEST(gp_GTrsf, SetTranslationPartHasNoZeroTest)
{
  gp_GTrsf anIdentity;
  anIdentity.SetTranslationPart(gp_XYZ(0., 0., 0.));
  EXPECT_EQ(gp_Translation, anIdentity.Form());

  gp_Trsf aMirror;
  aMirror.SetMirror(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  gp_GTrsf aG(aMirror);
  aG.SetTranslationPart(gp_XYZ(1., 2., 3.));
  EXPECT_EQ(gp_CompoundTrsf, aG.Form());
  expectXYZ(aG.TranslationPart(), 1., 2., 3.);

  gp_GTrsf aGeneral = diagonalMap();
  aGeneral.SetTranslationPart(gp_XYZ(0., 0., 0.));
  EXPECT_EQ(gp_Other, aGeneral.Form());
}

TEST(gp_GTrsf, SetFormTellsSimilaritiesFromGeneralMaps)
{
  // 2 R with R a rotation: det 8, R = M / 2 orthogonal: CompoundTrsf, with the scale 0 the constructor set
  const gp_Trsf aT = scaledQuarterTurn();
  gp_GTrsf aScaledRotation(aT.VectorialPart(), gp_XYZ(1., 2., 3.));
  aScaledRotation.SetForm();
  EXPECT_EQ(gp_CompoundTrsf, aScaledRotation.Form());
  EXPECT_EQ(0., aScaledRotation.Value(1, 2)); // the scale 0 times M
  EXPECT_THROW(aScaledRotation.Invert(), Standard_ConstructionError);

  gp_GTrsf aDiagonal = diagonalMap();
  aDiagonal.SetForm();
  EXPECT_EQ(gp_Other, aDiagonal.Form());

  // a similarity keeps its own form
  gp_GTrsf aSimilarity(aT);
  aSimilarity.SetForm();
  EXPECT_EQ(aT.Form(), aSimilarity.Form());
}

TEST(gp_GTrsf, SetFormThrowsForANullDeterminantAndChangesNothing)
{
  gp_GTrsf aG(gp_Mat(1., 2., 3., 2., 4., 6., 0., 0., 1.), gp_XYZ(1., 1., 1.));
  EXPECT_THROW(aG.SetForm(), Standard_ConstructionError);
  EXPECT_EQ(gp_Other, aG.Form());
  EXPECT_EQ(6., aG.Value(2, 3));
}

TEST(gp_GTrsf, SetFormLetsNaNThrough)
{
  const double aNaN = std::numeric_limits<double>::quiet_NaN();
  gp_GTrsf aG(gp_Mat(aNaN, 0., 0., 0., 1., 0., 0., 0., 1.), gp_XYZ(0., 0., 0.));
  aG.SetForm();
  EXPECT_EQ(gp_CompoundTrsf, aG.Form());
}

TEST(gp_GTrsf, InvertOfAGeneralMap)
{
  gp_GTrsf aG = diagonalMap();
  aG.Invert();
  EXPECT_EQ(gp_Other, aG.Form());
  expectMat(aG.VectorialPart(), {0.5, 0., 0., 0., 0.25, 0., 0., 0., 0.125});
  expectXYZ(aG.TranslationPart(), -0.5, -0.25, -0.125);
  // no singularity test: a singular matrix gives non-finite values, without throwing
  gp_GTrsf aSingular(gp_Mat(1., 2., 3., 2., 4., 6., 0., 0., 1.), gp_XYZ(1., 1., 1.));
  EXPECT_NO_THROW(aSingular.Invert());
  EXPECT_FALSE(std::isfinite(aSingular.Value(1, 1)));
}

TEST(gp_GTrsf, InvertOfASimilarityGoesThroughGpTrsf)
{
  const gp_Trsf aT = scaledQuarterTurn();
  gp_GTrsf aG(aT);
  aG.Invert();
  const gp_Trsf anInverse = aT.Inverted();
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 4; ++aCol)
    {
      EXPECT_TRUE(tkml_test::sameBits(anInverse.Value(aRow, aCol), aG.Value(aRow, aCol))) << aRow << ", " << aCol;
    }
  }
  const gp_GTrsf anInverted = gp_GTrsf(aT).Inverted();
  EXPECT_EQ(aG.Value(1, 4), anInverted.Value(1, 4));
}

TEST(gp_GTrsf, MultiplyComposesRightToLeft)
{
  // (diag(2,4,8), (1,1,1)) o (affinity about the plane z = 0, ratio 3): (1, 1, 1) -> (1, 1, 3) -> (3, 5, 25)
  gp_GTrsf anAffinity;
  anAffinity.SetAffinity(gp_Ax2(gp_Pnt(), gp_Dir(0., 0., 1.)), 3.);
  const gp_GTrsf aProduct = diagonalMap().Multiplied(anAffinity);
  EXPECT_EQ(gp_Other, aProduct.Form());
  gp_XYZ aP(1., 1., 1.);
  aProduct.Transforms(aP);
  expectXYZ(aP, 3., 5., 25.);
  const gp_GTrsf anOperator = diagonalMap() * anAffinity;
  EXPECT_EQ(25., anOperator.Value(3, 3) + anOperator.Value(3, 4));
  gp_GTrsf aPre = anAffinity;
  aPre.PreMultiply(diagonalMap());
  gp_XYZ aQ(1., 1., 1.);
  aPre.Transforms(aQ);
  expectXYZ(aQ, 3., 5., 25.);
  gp_GTrsf anAssigned = diagonalMap();
  anAssigned *= anAffinity;
  EXPECT_EQ(aProduct.Value(3, 3), anAssigned.Value(3, 3));
}

TEST(gp_GTrsf, MultiplyByItself)
{
  // (M, t) o (M, t) = (M M, t + M t); PreMultiply reads t after changing it: M t + M t
  gp_GTrsf aG = diagonalMap();
  aG.Multiply(aG);
  expectMat(aG.VectorialPart(), {4., 0., 0., 0., 16., 0., 0., 0., 64.});
  expectXYZ(aG.TranslationPart(), 3., 5., 9.);
  gp_GTrsf aPre = diagonalMap();
  aPre.PreMultiply(aPre);
  expectMat(aPre.VectorialPart(), {4., 0., 0., 0., 16., 0., 0., 0., 64.});
  expectXYZ(aPre.TranslationPart(), 4., 8., 16.);
}

TEST(gp_GTrsf, MultiplyOfSimilaritiesGoesThroughGpTrsf)
{
  const gp_Trsf aT = scaledQuarterTurn();
  gp_GTrsf aG(aT);
  aG.Multiply(gp_GTrsf(aT));
  EXPECT_EQ(aT.Multiplied(aT).ScaleFactor(), aG.Trsf().ScaleFactor());
}

TEST(gp_GTrsf, PowerOfAGeneralMap)
{
  gp_GTrsf aG = diagonalMap();
  aG.Power(3);
  expectMat(aG.VectorialPart(), {8., 0., 0., 0., 64., 0., 0., 0., 512.});
  // t3 = t + M t + M^2 t
  expectXYZ(aG.TranslationPart(), 7., 21., 73.);
  // a negative power other than -1 is not inverted
  const gp_GTrsf aNegative = diagonalMap().Powered(-3);
  EXPECT_EQ(512., aNegative.Value(3, 3));
  EXPECT_EQ(73., aNegative.Value(3, 4));
  // -1 is
  EXPECT_EQ(0.125, diagonalMap().Powered(-1).Value(3, 3));
  // 0 gives the identity, 1 changes nothing
  const gp_GTrsf aZero = diagonalMap().Powered(0);
  EXPECT_EQ(gp_Identity, aZero.Form());
  expectXYZ(aZero.TranslationPart(), 0., 0., 0.);
  EXPECT_EQ(8., diagonalMap().Powered(1).Value(3, 3));
}

TEST(gp_GTrsf, PowerCountsWithWrapAround)
{
  // the unit translation as a general map: its power N translates by |N|, INT_MIN by 2^31
  const gp_GTrsf aShift(gp_Mat(1., 0., 0., 0., 1., 0., 0., 0., 1.), gp_XYZ(1., 0., 0.));
  EXPECT_EQ(2147483648., aShift.Powered(INT_MIN).Value(1, 4));
  EXPECT_EQ(2147483647., aShift.Powered(INT_MAX).Value(1, 4));
  EXPECT_EQ(1000., aShift.Powered(-1000).Value(1, 4));
}

TEST(gp_GTrsf, PowerOfASimilarityInverts)
{
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1., 2., 3.));
  const gp_GTrsf aG = gp_GTrsf(aT).Powered(-2);
  expectXYZ(aG.TranslationPart(), -2., -4., -6.);
  EXPECT_EQ(gp_Translation, aG.Form());
}

TEST(gp_GTrsf, Mat4RoundTrip)
{
  NCollection_Mat4<double> aMat;
  for (int i = 0; i < 16; ++i)
  {
    aMat.ChangeData()[i] = 1.0 + i;
  }
  gp_GTrsf aG;
  aG.SetMat4(aMat);
  EXPECT_EQ(gp_Other, aG.Form());
  NCollection_Mat4<double> aBack;
  aG.GetMat4(aBack);
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 4; ++aCol)
    {
      EXPECT_EQ(aMat.GetValue(aRow, aCol), aBack.GetValue(aRow, aCol)) << aRow << ", " << aCol;
    }
  }
  EXPECT_EQ(0., aBack.GetValue(3, 0));
  EXPECT_EQ(1., aBack.GetValue(3, 3));
  // the identity form gives the identity, whatever the matrix held
  NCollection_Mat4<float> aFloat;
  aFloat.ChangeData()[1] = 5.f;
  gp_GTrsf().GetMat4(aFloat);
  EXPECT_EQ(0.f, aFloat.GetValue(1, 0));
  EXPECT_EQ(1.f, aFloat.GetValue(1, 1));
}

TEST(gp_GTrsf, DumpJson)
{
  std::stringstream aStream;
  gp_GTrsf().DumpJson(aStream);
  EXPECT_EQ("\"className\": \"gp_GTrsf\", \"matrix\": {\"gp_Mat\": [1, 0, 0, 0, 1, 0, 0, 0, 1]}, "
            "\"loc\": {\"gp_XYZ\": [0, 0, 0]}, \"shape\": 0, \"scale\": 1",
            aStream.str());
  std::stringstream aShallow;
  diagonalMap().DumpJson(aShallow, 0);
  EXPECT_EQ("\"className\": \"gp_GTrsf\", \"shape\": 8, \"scale\": 0", aShallow.str());
  std::ostringstream anOStream;
  gp_GTrsf().DumpJson(anOStream, 0);
  EXPECT_EQ("\"className\": \"gp_GTrsf\"\"shape\": 0\"scale\": 1", anOStream.str());
}
