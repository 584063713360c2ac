// TKMath-lite unit tests: gp_TrsfNLerp (NCollection_Lerp<gp_Trsf>) from first principles (no OCCT involved).

#include <gp_TrsfNLerp.hxx>

#include <Standard_ConstructionError.hxx>
#include <gp_Ax1.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <gtest/gtest.h>

#include <cmath>

#include "TestUlp.hxx"

namespace
{
//! A translation by theV, with a scale theS about the origin first.
gp_Trsf scaledTranslation(const gp_Vec& theV, const double theS)
{
  gp_Trsf aT;
  aT.SetScale(gp_Pnt(0.0, 0.0, 0.0), theS);
  aT.SetTranslationPart(theV);
  return aT;
}
} // namespace

TEST(gp_TrsfNLerpTest, EndsAreReturnedAsTheyAre)
{
  const gp_Trsf aStart = scaledTranslation(gp_Vec(1.0, 0.0, 0.0), 2.0);
  gp_Trsf anEnd;
  anEnd.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1.0);
  const gp_TrsfNLerp aLerp(aStart, anEnd);
  gp_Trsf aResult;
  aLerp.Interpolate(5e-8, aResult); // within Precision::Confusion() of 0: the start itself
  EXPECT_EQ(aStart.Form(), aResult.Form());
  EXPECT_SAME_BITS(2.0, aResult.ScaleFactor());
  aLerp.Interpolate(1.0 - 5e-8, aResult);
  EXPECT_EQ(gp_Rotation, aResult.Form());
}

TEST(gp_TrsfNLerpTest, TranslationAndScaleAreLinear)
{
  const gp_TrsfNLerp aLerp(scaledTranslation(gp_Vec(0.0, 0.0, 0.0), 1.0),
                           scaledTranslation(gp_Vec(4.0, 0.0, 8.0), 3.0));
  gp_Trsf aResult;
  aLerp.Interpolate(0.5, aResult);
  EXPECT_TRUE(tkml_test::sameCoords(aResult.TranslationPart(), 2.0, 0.0, 4.0));
  EXPECT_SAME_BITS(2.0, aResult.ScaleFactor());
  aLerp.Interpolate(2.0, aResult); // extrapolates
  EXPECT_SAME_BITS(5.0, aResult.ScaleFactor());
}

TEST(gp_TrsfNLerpTest, ScaleThroughZeroThrows)
{
  const gp_TrsfNLerp aLerp(scaledTranslation(gp_Vec(0, 0, 0), 1.0), scaledTranslation(gp_Vec(0, 0, 0), -1.0));
  gp_Trsf aResult;
  EXPECT_THROW(aLerp.Interpolate(0.5, aResult), Standard_ConstructionError);
}

TEST(gp_TrsfNLerpTest, DefaultToolGivesTheIdentity)
{
  const gp_TrsfNLerp aLerp;
  gp_Trsf aResult = scaledTranslation(gp_Vec(1, 1, 1), 3.0);
  aLerp.Interpolate(0.0, aResult);
  EXPECT_EQ(gp_Identity, aResult.Form());
  EXPECT_SAME_BITS(1.0, aResult.ScaleFactor());
}
