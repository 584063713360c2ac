// TKMath-lite unit tests: gp_QuaternionNLerp from first principles (no OCCT involved).

#include <gp_QuaternionNLerp.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>

namespace
{

// Each result component is one product and one sum of unit-sized values after a normalization.
const double kNlerpTol = 4.0 * DBL_EPSILON;

using tkml_test::nearQuat;

} // namespace

TEST(gp_QuaternionNLerpTest, LinearBlendIsNotNormalized)
{
  const gp_Quaternion aStart;
  const gp_Quaternion anEnd(1, 0, 0, 0);
  const gp_Quaternion aMid = gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.5);
  EXPECT_TRUE(nearQuat(gp_Quaternion(0.5, 0, 0, 0.5), aMid, 0.0));
  // Between ends a quarter of a 4D circle apart the norm dips to sqrt(2)/2, its lowest value.
  EXPECT_TRUE(std::fabs(aMid.Norm() - std::sqrt(0.5)) <= kNlerpTol);
  EXPECT_TRUE(nearQuat(aStart, gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.0), 0.0));
  EXPECT_TRUE(nearQuat(anEnd, gp_QuaternionNLerp::Interpolate(aStart, anEnd, 1.0), 0.0));
}

TEST(gp_QuaternionNLerpTest, EndsAreNormalizedAndTheShorterSideIsTaken)
{
  const gp_Quaternion aStart(0, 0, 0, 4);
  const gp_Quaternion anEnd(0, -3, 0, 0); // normalized to -j, dot with start 0: kept
  EXPECT_TRUE(
      nearQuat(gp_Quaternion(0, -0.25, 0, 0.75), gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.25), kNlerpTol));

  // A negative dot flips the end to (-0.6, 0, 0, 0.8): the same rotation, on the near side.
  const gp_Quaternion aFar(0.6, 0, 0, -0.8);
  const gp_Quaternion aMid = gp_QuaternionNLerp::Interpolate(gp_Quaternion(), aFar, 0.5);
  EXPECT_TRUE(nearQuat(gp_Quaternion(-0.3, 0, 0, 0.9), aMid, kNlerpTol));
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
  EXPECT_TRUE(nearQuat(gp_QuaternionNLerp::Interpolate(aStart, anEnd, 0.3), aR1, 0.0));
  EXPECT_TRUE(nearQuat(aR1, aR2, 0.0));
  EXPECT_TRUE(nearQuat(aR1, aR3, 0.0));
}

TEST(gp_QuaternionNLerpTest, DefaultToolHoldsTwoIdentities)
{
  // Start and chord both default to the identity, so the blend is (0, 0, 0, 1 + t).
  const gp_QuaternionNLerp aTool;
  gp_Quaternion aResult;
  aTool.Interpolate(0.25, aResult);
  EXPECT_TRUE(nearQuat(gp_Quaternion(0, 0, 0, 1.25), aResult, 0.0));
}
