// TKMath-lite: first-principles unit tests of gp_Trsf (no OCCT involved).
#include <gtest/gtest.h>

#include "NCollection_Mat4.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Ax3.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Quaternion.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

#include "TestRotationBits.hxx"
#include "TestUlp.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
const double kPi = 3.14159265358979323846;

//! Asserts |theActual - theExpected| <= theTol (used where the expected value is 0 and a few
//! rounding errors of order DBL_EPSILON times the data size are inherent to the algorithm).
void expectNear(const double theExpected, const double theActual, const double theTol)
{
  EXPECT_LE(std::fabs(theActual - theExpected), theTol) << tkml_test::describe(theExpected, theActual);
}

// Rotations by sin/cos of pi/2 leave cos(pi/2) = 6.1e-17 in the matrix: a few eps of the coordinates.
const double kRoundingTol = 8.0 * DBL_EPSILON;

//! A rotation whose scale has underflowed to +0 through two tiny scales: no setter accepts such a
//! scale directly, Multiply does.
gp_Trsf nullScaleRotation()
{
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(0.0, 1.0, 0.0)), 0.4);
  gp_Trsf aTiny;
  aTiny.SetScale(gp_Pnt(), 1e-200);
  aT.Multiply(aTiny);
  aT.Multiply(aTiny);
  return aT;
}

void expectExact(const gp_XYZ& theExpected, const gp_XYZ& theActual)
{
  for (int i = 1; i <= 3; ++i)
  {
    EXPECT_EQ(theExpected.Coord(i), theActual.Coord(i))
        << "coordinate " << i << ": " << tkml_test::describe(theExpected.Coord(i), theActual.Coord(i));
  }
}

//! The bits of each coordinate, the sign of zero included.
void expectBits(const tkml_test::Triple& theExpected, const gp_XYZ& theActual)
{
  EXPECT_TRUE(tkml_test::sameBits(theExpected.x, theActual.X()));
  EXPECT_TRUE(tkml_test::sameBits(theExpected.y, theActual.Y()));
  EXPECT_TRUE(tkml_test::sameBits(theExpected.z, theActual.Z()));
}

void expectClose(const gp_XYZ& theExpected, const gp_XYZ& theActual, const double theTol)
{
  for (int i = 1; i <= 3; ++i)
  {
    expectNear(theExpected.Coord(i), theActual.Coord(i), theTol);
  }
}

gp_XYZ apply(const gp_Trsf& theT, const gp_XYZ& theP)
{
  gp_XYZ aCopy = theP;
  theT.Transforms(aCopy);
  return aCopy;
}
} // namespace

TEST(gp_Trsf, DefaultIsIdentity)
{
  const gp_Trsf aT;
  EXPECT_EQ(gp_Identity, aT.Form());
  EXPECT_EQ(1.0, aT.ScaleFactor());
  EXPECT_FALSE(aT.IsNegative());
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 4; ++j)
    {
      EXPECT_EQ((i == j) ? 1.0 : 0.0, aT.Value(i, j)) << i << "," << j;
    }
  }
}

TEST(gp_Trsf, TrsfFormEnumeratorValues)
{
  EXPECT_EQ(0, gp_Identity);
  EXPECT_EQ(1, gp_Rotation);
  EXPECT_EQ(2, gp_Translation);
  EXPECT_EQ(3, gp_PntMirror);
  EXPECT_EQ(4, gp_Ax1Mirror);
  EXPECT_EQ(5, gp_Ax2Mirror);
  EXPECT_EQ(6, gp_Scale);
  EXPECT_EQ(7, gp_CompoundTrsf);
  EXPECT_EQ(8, gp_Other);
}

TEST(gp_Trsf, ValueOutOfRangeThrows)
{
  const gp_Trsf aT;
  EXPECT_THROW(aT.Value(0, 1), Standard_OutOfRange);
  EXPECT_THROW(aT.Value(4, 1), Standard_OutOfRange);
  EXPECT_THROW(aT.Value(1, 0), Standard_OutOfRange);
  EXPECT_THROW(aT.Value(1, 5), Standard_OutOfRange);
  EXPECT_NO_THROW(aT.Value(3, 4));
}

TEST(gp_Trsf, TranslationMovesPoints)
{
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1.0, -2.0, 0.5));
  EXPECT_EQ(gp_Translation, aT.Form());
  expectExact(gp_XYZ(2.0, 0.0, 3.5), apply(aT, gp_XYZ(1.0, 2.0, 3.0)));

  aT.SetTranslation(gp_Pnt(1.0, 1.0, 1.0), gp_Pnt(4.0, 0.0, 1.0));
  expectExact(gp_XYZ(3.0, -1.0, 0.0), aT.TranslationPart());

  double aX = 0.0, aY = 0.0, aZ = 0.0;
  aT.Transforms(aX, aY, aZ);
  EXPECT_EQ(3.0, aX);
  EXPECT_EQ(-1.0, aY);
  EXPECT_EQ(0.0, aZ);
}

TEST(gp_Trsf, PointMirrorIsCentralSymmetry)
{
  gp_Trsf aT;
  aT.SetMirror(gp_Pnt(1.0, 2.0, 3.0));
  EXPECT_EQ(gp_PntMirror, aT.Form());
  EXPECT_EQ(-1.0, aT.ScaleFactor());
  EXPECT_TRUE(aT.IsNegative());
  // p -> 2c - p
  expectExact(gp_XYZ(2.0, 4.0, 6.0), apply(aT, gp_XYZ(0.0, 0.0, 0.0)));
  expectExact(gp_XYZ(1.0, 3.0, 5.0), apply(aT, gp_XYZ(1.0, 1.0, 1.0)));
}

TEST(gp_Trsf, AxisMirrorIsHalfTurn)
{
  gp_Trsf aT;
  aT.SetMirror(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)));
  EXPECT_EQ(gp_Ax1Mirror, aT.Form());
  EXPECT_EQ(1.0, aT.ScaleFactor());
  // half-turn about the vertical line x = 1, y = 0
  expectExact(gp_XYZ(0.0, -2.0, 3.0), apply(aT, gp_XYZ(2.0, 2.0, 3.0)));
  EXPECT_EQ(-1.0, aT.HVectorialPart().Value(1, 1));
  EXPECT_EQ(1.0, aT.HVectorialPart().Value(3, 3));
}

TEST(gp_Trsf, PlaneMirrorIsReflection)
{
  gp_Trsf aT;
  aT.SetMirror(gp_Ax2(gp_Pnt(0.0, 0.0, 1.0), gp_Dir(0.0, 0.0, 1.0)));
  EXPECT_EQ(gp_Ax2Mirror, aT.Form());
  EXPECT_EQ(-1.0, aT.ScaleFactor());
  // reflection in the plane z = 1
  expectExact(gp_XYZ(5.0, -3.0, -1.0), apply(aT, gp_XYZ(5.0, -3.0, 3.0)));
  EXPECT_EQ(-1.0, aT.Value(3, 3));
  EXPECT_EQ(1.0, aT.Value(1, 1));
}

TEST(gp_Trsf, RotationAboutOffsetAxis)
{
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), kPi / 2.0);
  EXPECT_EQ(gp_Rotation, aT.Form());
  // quarter turn about x = 1, y = 0: (2, 0, 0) -> (1, 1, 0) and the axis point fixed, up to the 2^-53 left on the
  // matrix diagonal by 1 - cos(pi/2); the bits follow the documented steps
  const tkml_test::Rotation aQuarter = tkml_test::rotationAbout({1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, kPi / 2.0);
  expectBits(tkml_test::rotatedPoint(aQuarter, {2.0, 0.0, 0.0}), apply(aT, gp_XYZ(2.0, 0.0, 0.0)));
  expectBits(tkml_test::rotatedPoint(aQuarter, {1.0, 0.0, 5.0}), apply(aT, gp_XYZ(1.0, 0.0, 5.0)));
  expectClose(gp_XYZ(1.0, 1.0, 0.0), apply(aT, gp_XYZ(2.0, 0.0, 0.0)), kRoundingTol); // and that is (1, 1, 0)
}

TEST(gp_Trsf, RotationFromQuaternionAndBack)
{
  const double anAngle = 0.75;
  const gp_Quaternion aQ(gp_Vec(0.0, 0.0, 1.0), anAngle);
  gp_Trsf aT;
  aT.SetRotation(aQ);
  EXPECT_EQ(gp_Rotation, aT.Form());
  expectExact(gp_XYZ(0.0, 0.0, 0.0), aT.TranslationPart());
  // bounds from here on: the quaternion's matrix and the way back (acos, atan2) round in ways no short
  // derivation gives; the comparison suite holds the bits
  expectClose(gp_XYZ(std::cos(anAngle), std::sin(anAngle), 0.0), apply(aT, gp_XYZ(1.0, 0.0, 0.0)), kRoundingTol);

  gp_XYZ anAxis;
  double aBack = 0.0;
  EXPECT_TRUE(aT.GetRotation(anAxis, aBack));
  EXPECT_TRUE(tkml_test::withinUlps(anAngle, aBack, 4));
  expectClose(gp_XYZ(0.0, 0.0, 1.0), anAxis, kRoundingTol);

  const gp_Quaternion aQBack = aT.GetRotation();
  expectNear(aQ.W(), aQBack.W(), kRoundingTol);
  expectNear(aQ.Z(), aQBack.Z(), kRoundingTol);
}

TEST(gp_Trsf, ScaleAboutPoint)
{
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(1.0, 1.0, 1.0), 2.0);
  EXPECT_EQ(gp_Scale, aT.Form());
  EXPECT_EQ(2.0, aT.ScaleFactor());
  // x -> 2x - c
  expectExact(gp_XYZ(3.0, -1.0, 1.0), apply(aT, gp_XYZ(2.0, 0.0, 1.0)));
  const gp_Mat aLinear = aT.VectorialPart();
  EXPECT_EQ(2.0, aLinear.Value(2, 2));
  EXPECT_EQ(0.0, aLinear.Value(1, 2));
}

TEST(gp_Trsf, NullScaleThrowsAfterAssigningScaleAndCentre)
{
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(1.0, 0.0, 0.0)), 1.0);
  const gp_Mat aBefore = aT.HVectorialPart();
  EXPECT_THROW(aT.SetScale(gp_Pnt(4.0, 5.0, 6.0), 0.0), Standard_ConstructionError);
  EXPECT_EQ(gp_Scale, aT.Form());
  EXPECT_EQ(0.0, aT.ScaleFactor());
  expectExact(gp_XYZ(4.0, 5.0, 6.0), aT.TranslationPart());
  EXPECT_EQ(aBefore.Value(2, 3), aT.HVectorialPart().Value(2, 3));
  // the threshold is gp::Resolution() = DBL_MIN, inclusive
  EXPECT_THROW(aT.SetScale(gp_Pnt(), DBL_MIN), Standard_ConstructionError);
  EXPECT_NO_THROW(aT.SetScale(gp_Pnt(), 2.0 * DBL_MIN));
}

TEST(gp_Trsf, ScaleFactorUpdatesForm)
{
  gp_Trsf aT;
  aT.SetScaleFactor(3.0);
  EXPECT_EQ(gp_Scale, aT.Form());
  aT.SetScaleFactor(-1.0);
  EXPECT_EQ(gp_PntMirror, aT.Form());
  aT.SetScaleFactor(1.0);
  EXPECT_EQ(gp_Identity, aT.Form());

  gp_Trsf aRot;
  aRot.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(0.0, 1.0, 0.0)), 0.5);
  aRot.SetScaleFactor(2.0);
  EXPECT_EQ(gp_CompoundTrsf, aRot.Form());

  gp_Trsf aMirror;
  aMirror.SetMirror(gp_Ax2(gp_Pnt(), gp_Dir(0.0, 0.0, 1.0)));
  aMirror.SetScaleFactor(1.0);
  EXPECT_EQ(gp_Identity, aMirror.Form());

  gp_Trsf anOutside;
  anOutside.SetForm(static_cast<gp_TrsfForm>(12));
  anOutside.SetScaleFactor(5.0);
  EXPECT_EQ(12, static_cast<int>(anOutside.Form()));
  EXPECT_EQ(5.0, anOutside.ScaleFactor());

  gp_Trsf aKept;
  EXPECT_THROW(aKept.SetScaleFactor(0.0), Standard_ConstructionError);
  EXPECT_EQ(1.0, aKept.ScaleFactor());
  EXPECT_EQ(gp_Identity, aKept.Form());
}

TEST(gp_Trsf, TranslationPartUpdatesForm)
{
  gp_Trsf aT;
  aT.SetTranslationPart(gp_Vec(0.0, 1.0, 0.0));
  EXPECT_EQ(gp_Translation, aT.Form());
  aT.SetTranslationPart(gp_Vec(0.0, 0.0, 0.0));
  EXPECT_EQ(gp_Identity, aT.Form());

  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(), 2.0);
  aScale.SetTranslationPart(gp_Vec(1.0, 0.0, 0.0));
  EXPECT_EQ(gp_CompoundTrsf, aScale.Form());

  // a squared length below DBL_MIN counts as null
  gp_Trsf aTiny;
  aTiny.SetTranslation(gp_Vec(1.0, 0.0, 0.0));
  aTiny.SetTranslationPart(gp_Vec(1e-160, 0.0, 0.0));
  EXPECT_EQ(gp_Identity, aTiny.Form());
  EXPECT_EQ(1e-160, aTiny.TranslationPart().X());
}

TEST(gp_Trsf, RotationPartUpdatesForm)
{
  gp_Trsf aT;
  aT.SetRotationPart(gp_Quaternion(gp_Vec(1.0, 0.0, 0.0), 0.3));
  EXPECT_EQ(gp_Rotation, aT.Form());
  aT.SetRotationPart(gp_Quaternion());
  EXPECT_EQ(gp_Identity, aT.Form());
  EXPECT_EQ(1.0, aT.HVectorialPart().Value(2, 2));

  gp_Trsf aTr;
  aTr.SetTranslation(gp_Vec(1.0, 2.0, 3.0));
  aTr.SetRotationPart(gp_Quaternion(gp_Vec(1.0, 0.0, 0.0), 0.3));
  EXPECT_EQ(gp_CompoundTrsf, aTr.Form());
  expectExact(gp_XYZ(1.0, 2.0, 3.0), aTr.TranslationPart());
}

TEST(gp_Trsf, SetValuesExtractsCubeRootScale)
{
  gp_Trsf aT;
  aT.SetValues(2.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 2.0, 0.0, 0.0, 2.0, 3.0);
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  EXPECT_EQ(2.0, aT.ScaleFactor());
  EXPECT_EQ(2.0, aT.Value(1, 1));
  EXPECT_EQ(0.0, aT.Value(1, 2));
  EXPECT_EQ(3.0, aT.Value(3, 4));

  // a negative determinant gives a negative scale and an orthonormal, proper rotation part
  aT.SetValues(0.0, -3.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, -3.0, 0.0);
  // determinant -27; pow(27, 1/3) is 3 - 1.8e-16 before rounding, 0.41 ulp below 3, and glibc's pow (error below
  // 0.52 ulp) gives 3; then 3 (1/3) is 1 - 2^-54, a tie that rounds to 1: every entry of the rotation part is
  // exact, and so is the image of (1, 0, 0)
  EXPECT_IDENTICAL_BITS(-3.0, aT.ScaleFactor());
  EXPECT_TRUE(aT.IsNegative());
  expectExact(gp_XYZ(0.0, 3.0, 0.0), apply(aT, gp_XYZ(1.0, 0.0, 0.0)));
}

TEST(gp_Trsf, SetValuesWithNullDeterminantThrowsAndKeepsState)
{
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1.0, 2.0, 3.0));
  EXPECT_THROW(aT.SetValues(1.0, 2.0, 3.0, 0.0, 2.0, 4.0, 6.0, 0.0, 0.0, 0.0, 1.0, 0.0), Standard_ConstructionError);
  EXPECT_EQ(gp_Translation, aT.Form());
  expectExact(gp_XYZ(1.0, 2.0, 3.0), aT.TranslationPart());
}

TEST(gp_Trsf, TransformationAndDisplacementAreInverse)
{
  const gp_Ax3 aFrom(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(0.0, 0.0, 1.0), gp_Dir(1.0, 0.0, 0.0));
  const gp_Ax3 aTo(gp_Pnt(-1.0, 0.0, 4.0), gp_Dir(1.0, 0.0, 0.0), gp_Dir(0.0, 1.0, 0.0));
  gp_Trsf aDisp;
  aDisp.SetDisplacement(aFrom, aTo);
  gp_Trsf aChange;
  aChange.SetTransformation(aFrom, aTo);
  EXPECT_EQ(gp_CompoundTrsf, aDisp.Form());
  EXPECT_EQ(gp_CompoundTrsf, aChange.Form());
  // the displacement carries aFrom's origin onto aTo's
  expectExact(gp_XYZ(-1.0, 0.0, 4.0), apply(aDisp, gp_XYZ(1.0, 2.0, 3.0)));
  // the change of coordinates expresses aTo's origin in... aTo: (0, 0, 0)
  gp_Trsf aToLocal;
  aToLocal.SetTransformation(aTo);
  expectExact(gp_XYZ(0.0, 0.0, 0.0), apply(aToLocal, gp_XYZ(-1.0, 0.0, 4.0)));
  // from the absolute frame, the displacement onto aTo and the change of coordinates into aTo undo
  // each other
  gp_Trsf aPlace;
  aPlace.SetDisplacement(gp_Ax3(), aTo);
  const gp_Trsf aBoth = aToLocal.Multiplied(aPlace);
  expectExact(gp_XYZ(5.0, 6.0, 7.0), apply(aBoth, gp_XYZ(5.0, 6.0, 7.0)));
}

TEST(gp_Trsf, TransformationFromQuaternionAndVector)
{
  gp_Trsf aT;
  aT.SetTransformation(gp_Quaternion(), gp_Vec(1.0, 0.0, 0.0));
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  expectExact(gp_XYZ(2.0, 0.0, 0.0), apply(aT, gp_XYZ(1.0, 0.0, 0.0)));
}

TEST(gp_Trsf, InvertUndoesEveryForm)
{
  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(1.0, 2.0, 3.0), 4.0);
  const gp_Trsf anInverse = aScale.Inverted();
  EXPECT_EQ(0.25, anInverse.ScaleFactor());
  expectExact(gp_XYZ(7.0, -1.0, 0.5), apply(anInverse, apply(aScale, gp_XYZ(7.0, -1.0, 0.5))));

  gp_Trsf aRot;
  aRot.SetRotation(gp_Ax1(gp_Pnt(1.0, 1.0, 0.0), gp_Dir(0.0, 1.0, 0.0)), 0.4);
  // a bound: a round trip through the rounded sin and cos of 0.4 and the inverse's products has no exact identity
  expectClose(gp_XYZ(3.0, 2.0, 1.0), apply(aRot.Inverted(), apply(aRot, gp_XYZ(3.0, 2.0, 1.0))), 4.0 * kRoundingTol);

  gp_Trsf aMirror;
  aMirror.SetMirror(gp_Pnt(1.0, 0.0, 0.0));
  aMirror.Invert();
  expectExact(gp_XYZ(-2.0, 0.0, 0.0), aMirror.TranslationPart());

  const gp_Trsf aNull = nullScaleRotation();
  EXPECT_EQ(0.0, aNull.ScaleFactor());
  gp_Trsf aNullCopy = aNull;
  EXPECT_THROW(aNullCopy.Invert(), Standard_ConstructionError);
  EXPECT_EQ(0.0, aNullCopy.ScaleFactor());
}

TEST(gp_Trsf, MultiplyComposesRightFirst)
{
  gp_Trsf aTr;
  aTr.SetTranslation(gp_Vec(1.0, 0.0, 0.0));
  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(), 2.0);
  // (scale o translation)(p) = 2 (p + t)
  const gp_Trsf aST = aScale * aTr;
  expectExact(gp_XYZ(4.0, 0.0, 0.0), apply(aST, gp_XYZ(1.0, 0.0, 0.0)));
  // (translation o scale)(p) = 2p + t
  gp_Trsf aTS = aScale;
  aTS.PreMultiply(aTr);
  expectExact(gp_XYZ(3.0, 0.0, 0.0), apply(aTS, gp_XYZ(1.0, 0.0, 0.0)));

  gp_Trsf aAcc = aTr;
  aAcc *= aTr;
  EXPECT_EQ(gp_Translation, aAcc.Form());
  expectExact(gp_XYZ(2.0, 0.0, 0.0), aAcc.TranslationPart());

  gp_Trsf aTwoMirrors;
  aTwoMirrors.SetMirror(gp_Pnt(1.0, 0.0, 0.0));
  gp_Trsf aSecond;
  aSecond.SetMirror(gp_Pnt(3.0, 0.0, 0.0));
  aTwoMirrors.Multiply(aSecond);
  EXPECT_EQ(gp_Translation, aTwoMirrors.Form());
  // m1 o m2 (p) = 2 c1 - (2 c2 - p) = p - 4
  expectExact(gp_XYZ(-4.0, 0.0, 0.0), apply(aTwoMirrors, gp_XYZ(0.0, 0.0, 0.0)));
}

TEST(gp_Trsf, MultiplyBySelfMatchesMultiplyByCopy)
{
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(1.0, 2.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), 0.3);
  gp_Trsf aCopy = aT;
  gp_Trsf aRef = aT;
  aRef.Multiply(aCopy);
  aT.Multiply(aT);
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = 1; j <= 4; ++j)
    {
      EXPECT_EQ(aRef.Value(i, j), aT.Value(i, j));
    }
  }
}

TEST(gp_Trsf, PreMultiplyBySelfSeesUpdatedTranslation)
{
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(1.0, 0.0, 0.0), 3.0);
  const gp_XYZ aBefore = aT.TranslationPart();
  aT.PreMultiply(aT);
  // t <- t * s; t <- t + t (the already updated t)
  expectExact(aBefore.Multiplied(3.0).Multiplied(2.0), aT.TranslationPart());
  EXPECT_EQ(9.0, aT.ScaleFactor());

  gp_Trsf aM;
  aM.SetMirror(gp_Pnt(1.0, 2.0, 3.0));
  aM.PreMultiply(aM);
  EXPECT_EQ(gp_Translation, aM.Form());
  // t <- -t; t <- t + t
  expectExact(gp_XYZ(-4.0, -8.0, -12.0), aM.TranslationPart());
}

TEST(gp_Trsf, PowerOfTranslationAndScale)
{
  gp_Trsf aTr;
  aTr.SetTranslation(gp_Vec(1.0, -2.0, 0.5));
  expectExact(gp_XYZ(5.0, -10.0, 2.5), aTr.Powered(5).TranslationPart());
  expectExact(gp_XYZ(-3.0, 6.0, -1.5), aTr.Powered(-3).TranslationPart());
  EXPECT_EQ(gp_Identity, aTr.Powered(0).Form());
  expectExact(gp_XYZ(1.0, -2.0, 0.5), aTr.Powered(1).TranslationPart());
  expectExact(gp_XYZ(-1.0, 2.0, -0.5), aTr.Powered(-1).TranslationPart());

  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(1.0, 0.0, 0.0), 2.0);
  const gp_Trsf aTen = aScale.Powered(10);
  EXPECT_EQ(1024.0, aTen.ScaleFactor());
  // x -> 1024 (x - c) + c
  expectExact(gp_XYZ(1.0, 0.0, 0.0), apply(aTen, gp_XYZ(1.0, 0.0, 0.0)));
  expectExact(gp_XYZ(1025.0, 0.0, 0.0), apply(aTen, gp_XYZ(2.0, 0.0, 0.0)));
}

TEST(gp_Trsf, PowerOfRotationAndMirrors)
{
  gp_Trsf aRot;
  aRot.SetRotation(gp_Ax1(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), kPi / 2.0);
  const gp_Trsf aFull = aRot.Powered(4);
  EXPECT_EQ(gp_Rotation, aFull.Form());
  // bounds: the residues of four quarter turns, composed by squaring, have no short derivation
  expectClose(gp_XYZ(3.0, 4.0, 5.0), apply(aFull, gp_XYZ(3.0, 4.0, 5.0)), 16.0 * kRoundingTol);
  const gp_Trsf aHalf = aRot.Powered(2);
  expectClose(gp_XYZ(0.0, 0.0, 0.0), apply(aHalf, gp_XYZ(2.0, 0.0, 0.0)), 16.0 * kRoundingTol);

  gp_Trsf aMirror;
  aMirror.SetMirror(gp_Pnt(1.0, 2.0, 3.0));
  EXPECT_EQ(gp_Identity, aMirror.Powered(INT_MIN).Form());
  EXPECT_EQ(gp_Identity, aMirror.Powered(6).Form());
  const gp_Trsf anOdd = aMirror.Powered(7);
  EXPECT_EQ(gp_PntMirror, anOdd.Form());
  expectExact(gp_XYZ(2.0, 4.0, 6.0), anOdd.TranslationPart());
  const gp_Trsf anOddNegative = aMirror.Powered(-7);
  expectExact(gp_XYZ(-2.0, -4.0, -6.0), anOddNegative.TranslationPart());
}

TEST(gp_Trsf, PowerOfCompoundAndIdentity)
{
  gp_Trsf aT;
  aT.SetTransformation(gp_Quaternion(), gp_Vec(1.0, 1.0, 0.0));
  aT.SetScaleFactor(2.0);
  EXPECT_EQ(gp_CompoundTrsf, aT.Form());
  // x -> 2x + t; the true cube is 8x + 7t, but the compound loop squares the running scale before
  // using it on the step (the scale loop squares it after), which gives 8x + (1 + 2 * (1 + 4)) t = 8x + 11t.
  // This is what the reference computes; the test pins that behaviour.
  const gp_Trsf aCube = aT.Powered(3);
  EXPECT_EQ(8.0, aCube.ScaleFactor());
  expectExact(gp_XYZ(11.0, 11.0, 0.0), aCube.TranslationPart());
  // the same map as a pure scale (form gp_Scale) gives the true cube
  gp_Trsf aScale;
  aScale.SetScale(gp_Pnt(-1.0, -1.0, 0.0), 2.0);
  expectExact(gp_XYZ(7.0, 7.0, 0.0), aScale.Powered(3).TranslationPart());

  gp_Trsf anId;
  anId.Power(INT_MIN);
  EXPECT_EQ(gp_Identity, anId.Form());
  gp_Trsf aNullScale = nullScaleRotation();
  EXPECT_THROW(aNullScale.Power(-2), Standard_ConstructionError);
}

TEST(gp_Trsf, VectorialPartScalesMatrix)
{
  gp_Trsf aT;
  aT.SetRotation(gp_Ax1(gp_Pnt(), gp_Dir(0.0, 0.0, 1.0)), 0.5);
  aT.SetScaleFactor(3.0);
  const gp_Mat aLinear = aT.VectorialPart();
  EXPECT_EQ(3.0 * aT.HVectorialPart().Value(1, 2), aLinear.Value(1, 2));
  EXPECT_EQ(aT.Value(2, 1), aLinear.Value(2, 1));
}

TEST(gp_Trsf, DumpJsonIntoStringStreamAndBack)
{
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(1.0, 2.0, 3.0), 2.0);
  std::stringstream aStream;
  aT.DumpJson(aStream);
  EXPECT_EQ("\"Location\": [-1, -2, -3], \"Matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1], \"shape\": 6, \"scale\": 2",
            aStream.str());

  std::ostringstream anOStream;
  aT.DumpJson(anOStream);
  EXPECT_EQ("\"Location\": [-1, -2, -3]\"Matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]\"shape\": 6\"scale\": 2",
            anOStream.str());

  std::stringstream aText;
  aText << "\"Location\": [-1, -2, -3], \"Matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1], \"shape\": 6, \"scale\": 2";
  gp_Trsf aRead;
  Standard_Integer aPos = 1;
  EXPECT_TRUE(aRead.InitFromJson(aText, aPos));
  EXPECT_EQ(gp_Scale, aRead.Form());
  EXPECT_EQ(2.0, aRead.ScaleFactor());
  expectExact(gp_XYZ(-1.0, -2.0, -3.0), aRead.TranslationPart());
  EXPECT_GT(aPos, 1);

  std::stringstream aBad;
  aBad << "\"Where\": [1, 2, 3]";
  Standard_Integer aBadPos = 1;
  EXPECT_FALSE(aRead.InitFromJson(aBad, aBadPos));
  EXPECT_EQ(1, aBadPos);
}

TEST(gp_Trsf, GetMat4IsTheScaledMatrixAndTranslation)
{
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(1.0, 0.0, 0.0), 2.0); // x -> 2x - (1, 0, 0)
  NCollection_Mat4<double> aMat = NCollection_Mat4<double>::Zero();
  aT.GetMat4(aMat);
  EXPECT_SAME_BITS(2.0, aMat.GetValue(0, 0));
  EXPECT_SAME_BITS(2.0, aMat.GetValue(2, 2));
  EXPECT_SAME_BITS(-1.0, aMat.GetValue(0, 3));
  EXPECT_SAME_BITS(0.0, aMat.GetValue(3, 0));
  EXPECT_SAME_BITS(1.0, aMat.GetValue(3, 3));
  NCollection_Mat4<float> aFloats = NCollection_Mat4<float>::Zero();
  aT.GetMat4(aFloats);
  EXPECT_EQ(-1.0f, aFloats.GetValue(0, 3));
}

TEST(gp_Trsf, GetMat4OfTheIdentityFormIsTheIdentity)
{
  // the form alone decides: an identity-tagged map with a translation still gives the identity matrix
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1.0, 2.0, 3.0));
  aT.SetForm(gp_Identity);
  NCollection_Mat4<double> aMat = NCollection_Mat4<double>::Zero();
  aT.GetMat4(aMat);
  EXPECT_TRUE(aMat.IsIdentity());
}
