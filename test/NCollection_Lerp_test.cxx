// TKMath-lite unit tests: NCollection_Lerp from first principles (no OCCT involved).

#include <NCollection_Lerp.hxx>
#include <gp_XYZ.hxx>

#include <gtest/gtest.h>

#include <cmath>

#include "TestUlp.hxx"

TEST(NCollection_LerpTest, InterpolatesAndExtrapolates)
{
  EXPECT_SAME_BITS(2.0, NCollection_Lerp<double>::Interpolate(2.0, 4.0, 0.0));
  EXPECT_SAME_BITS(3.0, NCollection_Lerp<double>::Interpolate(2.0, 4.0, 0.5));
  EXPECT_SAME_BITS(6.0, NCollection_Lerp<double>::Interpolate(2.0, 4.0, 2.0));
  EXPECT_TRUE(std::isnan(NCollection_Lerp<double>::Interpolate(2.0, 4.0, std::nan(""))));
  // (1 - t) * a + t * b, not a + t * (b - a): t = 1 with a huge start gives inf - inf... here 0 * 1e308 + b
  EXPECT_SAME_BITS(4.0, NCollection_Lerp<double>::Interpolate(1e308, 4.0, 1.0));
}

TEST(NCollection_LerpTest, WorksForVectorTypes)
{
  NCollection_Lerp<gp_XYZ> aLerp;
  gp_XYZ aResult(9, 9, 9);
  aLerp.Interpolate(0.25, aResult); // both ends value-initialised: (0, 0, 0)
  EXPECT_TRUE(tkml_test::sameCoords(aResult, 0.0, 0.0, 0.0));
  aLerp.Init(gp_XYZ(0, 0, 0), gp_XYZ(4, 8, -4));
  aLerp.Interpolate(0.25, aResult);
  EXPECT_TRUE(tkml_test::sameCoords(aResult, 1.0, 2.0, -1.0));
  float aFloat = 0.0f;
  NCollection_Lerp<float>(1.0f, 3.0f).Interpolate(0.5, aFloat);
  EXPECT_EQ(2.0f, aFloat);
}
