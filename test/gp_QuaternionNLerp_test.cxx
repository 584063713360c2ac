// TKMath-lite unit tests: gp_QuaternionNLerp from first principles (no OCCT involved).

#include <gp_QuaternionNLerp.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>
#include <cstring>

namespace
{
//! sqrt(0.5), the norm of (0.5, 0, 0, 0.5).
const double kHalfRootTwo = std::sqrt(0.5);

// Each result component is one product and one sum of unit-sized values after a normalization: the bits are
// asserted, and this bound only says what a value means.
const double kNlerpTol = 4.0 * DBL_EPSILON;

} // namespace

TEST(gp_QuaternionNLerpTest, LinearBlendIsNotNormalized)
{
  const gp_Quaternion aStart;
  const gp_Quaternion anEnd(1, 0, 0, 0);
  const gp_Quaternion aMid = gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.5);
  EXPECT_TRUE(tkml_test::sameQuat(gp_Quaternion(0.5, 0, 0, 0.5), aMid));
  // Between ends a quarter of a 4D circle apart the norm dips to sqrt(2)/2, its lowest value: sqrt(0.25 + 0.25).
  const double aNorm = aMid.Norm();
  EXPECT_EQ(0, std::memcmp(&aNorm, &kHalfRootTwo, sizeof(double)));
  EXPECT_TRUE(tkml_test::sameQuat(aStart, gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.0)));
  EXPECT_TRUE(tkml_test::sameQuat(anEnd, gp_QuaternionNLerp::Interpolate(aStart, anEnd, 1.0)));
}

TEST(gp_QuaternionNLerpTest, EndsAreNormalizedAndTheShorterSideIsTaken)
{
  const gp_Quaternion aStart(0, 0, 0, 4);
  const gp_Quaternion anEnd(0, -3, 0, 0); // normalized to -j (3 times 1/3 ties to 1), dot with start 0: kept
  EXPECT_TRUE(
      tkml_test::sameQuat(gp_Quaternion(0, -0.25, 0, 0.75), gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.25)));

  // A negative dot flips the end to (-0.6, 0, 0, 0.8): the same rotation, on the near side.
  const gp_Quaternion aFar(0.6, 0, 0, -0.8);
  const gp_Quaternion aMid = gp_QuaternionNLerp::Interpolate(gp_Quaternion(), aFar, 0.5);
  // start + (near end - start) / 2, with the end as Normalized() rounds it
  const gp_Quaternion aNearEnd = -aFar.Normalized();
  EXPECT_TRUE(tkml_test::sameQuat(gp_Quaternion() + (aNearEnd - gp_Quaternion()) * 0.5, aMid));
  EXPECT_TRUE(tkml_test::nearQuat(gp_Quaternion(-0.3, 0, 0, 0.9), aMid, kNlerpTol)); // and that is (-0.3, 0, 0, 0.9)
}

TEST(gp_QuaternionNLerpTest, ToolFormsAgree)
{
  const gp_Quaternion aStart(0.1, 0.2, 0.3, 0.9), anEnd(-0.4, 0.1, 0.7, 0.2);
  const gp_QuaternionNLerp aTool(aStart, anEnd);
  gp_QuaternionNLerp aLater;
  aLater.Init(aStart, anEnd);
  gp_QuaternionNLerp aUnit;
  aUnit.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  gp_Quaternion aR1, aR2, aR3;
  aTool.Interpolate(0.3, aR1);
  aLater.Interpolate(0.3, aR2);
  aUnit.Interpolate(0.3, aR3);
  EXPECT_TRUE(tkml_test::sameQuat(gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.3), aR1));
  EXPECT_TRUE(tkml_test::sameQuat(aR1, aR2));
  EXPECT_TRUE(tkml_test::sameQuat(aR1, aR3));
}

TEST(gp_QuaternionNLerpTest, DefaultToolHoldsTwoIdentities)
{
  // Start and chord both default to the identity, so the blend is (0, 0, 0, 1 + t).
  const gp_QuaternionNLerp aTool;
  gp_Quaternion aResult;
  aTool.Interpolate(0.25, aResult);
  EXPECT_TRUE(tkml_test::sameQuat(gp_Quaternion(0, 0, 0, 1.25), aResult));
}
