// TKMath-lite unit tests: gp_QuaternionSLerp from first principles (no OCCT involved).

#include <gp_QuaternionSLerp.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>

namespace
{

// Results are short chains of roundings of sines and products of unit-sized values. The bits are asserted through
// the header's steps; this bound is for what they mean (a slerp midpoint is the half rotation only up to rounding).
const double kSlerpTol = 8.0 * DBL_EPSILON;

// The tool caps the cosine of the arc at this value (so sin(omega) never vanishes).
const double kCapCos = 0.9999;

gp_Quaternion aboutZ(const double theAngle) { return gp_Quaternion(gp_Vec(0, 0, 1), theAngle); }

//! The interpolation as the header computes it: normalized ends, the end negated for a negative cosine, the
//! cosine capped, omega = acos, both ends over sin(omega), then start sin((1 - t) omega) + end sin(t omega).
gp_Quaternion documentedSlerp(const gp_Quaternion& theStart, const gp_Quaternion& theEnd, const double theT)
{
  gp_Quaternion aStart = theStart.Normalized();
  gp_Quaternion anEnd = theEnd.Normalized();
  double aCos = aStart.Dot(anEnd);
  if (aCos < 0.0)
  {
    aCos = -aCos;
    anEnd = -anEnd;
  }
  if (aCos > kCapCos)
  {
    aCos = kCapCos;
  }
  const double anOmega = std::acos(aCos);
  const double anInvSin = 1.0 / std::sin(anOmega);
  aStart.Scale(anInvSin);
  anEnd.Scale(anInvSin);
  return aStart * std::sin((1.0 - theT) * anOmega) + anEnd * std::sin(theT * anOmega);
}

} // namespace

TEST(gp_QuaternionSLerpTest, EndsAndMidpointOfAQuarterTurn)
{
  const gp_Quaternion aStart;
  const gp_Quaternion anEnd = aboutZ(M_PI_2);
  for (const double aT : {0.0, 0.25, 0.5, 1.0})
  {
    EXPECT_TRUE(
        tkml_test::sameQuat(documentedSlerp(aStart, anEnd, aT), gp_QuaternionSLerp::Interpolate(aStart, anEnd, aT)))
        << aT;
  }
  EXPECT_TRUE(tkml_test::nearQuat(aStart, gp_QuaternionSLerp::Interpolate(aStart, anEnd, 0.0), kSlerpTol));
  EXPECT_TRUE(tkml_test::nearQuat(anEnd, gp_QuaternionSLerp::Interpolate(aStart, anEnd, 1.0), kSlerpTol));
  EXPECT_TRUE(tkml_test::nearQuat(aboutZ(M_PI_4), gp_QuaternionSLerp::Interpolate(aStart, anEnd, 0.5), kSlerpTol));
  EXPECT_TRUE(
      tkml_test::nearQuat(aboutZ(M_PI_2 * 0.25), gp_QuaternionSLerp::Interpolate(aStart, anEnd, 0.25), kSlerpTol));
}

TEST(gp_QuaternionSLerpTest, ToolMatchesStaticFormAndNormalizesEnds)
{
  const gp_Quaternion aStart = aboutZ(0.2).Scaled(3.0);
  const gp_Quaternion anEnd = aboutZ(1.0).Scaled(0.5);
  const gp_QuaternionSLerp aTool(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(0.5, aResult);
  EXPECT_TRUE(tkml_test::sameQuat(gp_QuaternionSLerp::Interpolate(aStart, anEnd, 0.5), aResult));
  EXPECT_TRUE(tkml_test::sameQuat(documentedSlerp(aStart, anEnd, 0.5), aResult));
  EXPECT_TRUE(tkml_test::nearQuat(aboutZ(0.6), aResult, kSlerpTol)); // and that is the turn by 0.6

  gp_QuaternionSLerp aLater;
  aLater.Init(aStart, anEnd);
  gp_Quaternion aLaterResult;
  aLater.Interpolate(0.5, aLaterResult);
  EXPECT_TRUE(tkml_test::sameQuat(aResult, aLaterResult));

  gp_QuaternionSLerp aUnit;
  aUnit.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  aUnit.Interpolate(0.5, aLaterResult);
  EXPECT_TRUE(tkml_test::sameQuat(aResult, aLaterResult));
}

TEST(gp_QuaternionSLerpTest, TakesTheShorterArc)
{
  // -end is the same rotation; the shorter way from the identity to a 0.8 turn is the direct one.
  const gp_Quaternion anEnd = aboutZ(0.8).Negated();
  const gp_Quaternion aMid = gp_QuaternionSLerp::Interpolate(gp_Quaternion(), anEnd, 0.5);
  EXPECT_TRUE(tkml_test::sameQuat(documentedSlerp(gp_Quaternion(), anEnd, 0.5), aMid));
  EXPECT_TRUE(tkml_test::nearQuat(aboutZ(0.4), aMid, kSlerpTol)); // and that is the turn by 0.4
}

TEST(gp_QuaternionSLerpTest, CloseEndsUseTheCappedCosine)
{
  // Equal ends: omega = acos(kCapCos) and the result is start * 2 sin(omega / 2) / sin(omega), two equal halves
  // of (1 / sin(omega)) sin(0.5 omega) added; in exact arithmetic 1 / cos(omega / 2), slightly above 1.
  const double anOmega = std::acos(kCapCos);
  const double aHalf = (1.0 * (1.0 / std::sin(anOmega))) * std::sin((1.0 - 0.5) * anOmega);
  const gp_Quaternion aMid = gp_QuaternionSLerp::Interpolate(gp_Quaternion(), gp_Quaternion(), 0.5);
  EXPECT_TRUE(tkml_test::sameQuat(gp_Quaternion(0, 0, 0, aHalf + aHalf), aMid));
  EXPECT_TRUE(tkml_test::nearQuat(gp_Quaternion(0, 0, 0, 1.0 / std::cos(0.5 * anOmega)), aMid,
                                  kSlerpTol)); // 1 / cos, up to rounding
  EXPECT_GT(aMid.W(), 1.0);
}

TEST(gp_QuaternionSLerpTest, ZeroEndsBecomeIdentity)
{
  // Normalizing the zero quaternion gives the identity, so both ends are the identity.
  const gp_Quaternion aMid = gp_QuaternionSLerp::Interpolate(gp_Quaternion(0, 0, 0, 0), gp_Quaternion(), 0.5);
  EXPECT_EQ(0.0, aMid.X());
  EXPECT_TRUE(aMid.W() > 1.0);
  // NaN ends give NaN, without throwing.
  gp_Quaternion aNaN;
  EXPECT_NO_THROW(aNaN = gp_QuaternionSLerp::Interpolate(gp_Quaternion(NAN, 0, 0, 1), gp_Quaternion(), 0.5));
  EXPECT_TRUE(std::isnan(aNaN.W()));
}
