// TKMath-lite unit tests: NCollection_Vec2 and gp_Vec2f from first principles (no OCCT involved).

#include <NCollection_Vec2.hxx>
#include <gp_Vec2f.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "TestUlp.hxx"

TEST(NCollection_Vec2Test, ConstructionAndAccess)
{
  const NCollection_Vec2<double> aZero;
  EXPECT_SAME_BITS(0.0, aZero.x());
  EXPECT_SAME_BITS(0.0, aZero.y());
  const NCollection_Vec2<double> aV(3.0, -4.0);
  EXPECT_EQ(2, NCollection_Vec2<double>::Length());
  EXPECT_EQ(aV.GetData(), static_cast<const double*>(aV));
  EXPECT_SAME_BITS(-4.0, aV.xy().y());
  EXPECT_SAME_BITS(-4.0, aV.yx().x());
  const gp_Vec2f aFloats(aV); // converted with static_cast
  EXPECT_EQ(3.0f, aFloats.x());
  EXPECT_EQ(NCollection_Vec2<double>(7.0, 7.0), NCollection_Vec2<double>(7.0));
}

TEST(NCollection_Vec2Test, ArithmeticPerComponent)
{
  NCollection_Vec2<double> aV(3.0, -4.0);
  EXPECT_SAME_BITS(5.0, aV.Modulus());
  EXPECT_SAME_BITS(25.0, aV.SquareModulus());
  EXPECT_SAME_BITS(-5.0, aV.Dot(NCollection_Vec2<double>(1.0, 2.0)));
  EXPECT_EQ(NCollection_Vec2<double>(4.0, -2.0), aV + NCollection_Vec2<double>(1.0, 2.0));
  EXPECT_EQ(NCollection_Vec2<double>(-3.0, 4.0), -aV);
  // a true division per component: 5 / 3 is 1.6666666666666667, not 5 * (1 / 3) = 1.6666666666666665
  aV.SetValues(5.0, 1.0);
  aV /= 3.0;
  EXPECT_SAME_BITS(5.0 / 3.0, aV.x());
  EXPECT_EQ(NCollection_Vec2<double>(1.0, 0.0), NCollection_Vec2<double>::DX());
}

TEST(NCollection_Vec2Test, MinMaxLetNaNLose)
{
  const double aNaN = std::numeric_limits<double>::quiet_NaN();
  const NCollection_Vec2<double> aV(aNaN, 1.0);
  const NCollection_Vec2<double> aW(2.0, aNaN);
  // the comparison fails with a NaN on either side, so the second operand is taken
  EXPECT_SAME_BITS(2.0, aV.cwiseMin(aW).x());
  EXPECT_TRUE(std::isnan(aV.cwiseMin(aW).y()));
  EXPECT_SAME_BITS(1.0, aV.maxComp());
  EXPECT_SAME_BITS(3.0, NCollection_Vec2<double>(-3.0, 2.0).cwiseAbs().x());
  EXPECT_FALSE(aV == aV); // NaN compares unequal
}

TEST(NCollection_Vec2Test, DumpJsonPrintsTheComponents)
{
  std::stringstream aStream;
  NCollection_Vec2<float>(0.5f, -2.0f).DumpJson(aStream);
  EXPECT_EQ("\"Vec2\": [0.5, -2]", aStream.str());
}
