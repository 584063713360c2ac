// TKMath-lite unit tests: NCollection_Vec4 from first principles (no OCCT involved).

#include <NCollection_Vec4.hxx>

#include <gtest/gtest.h>

#include <sstream>

#include "TestUlp.hxx"

TEST(NCollection_Vec4Test, ConstructionFromSmallerVectors)
{
  const NCollection_Vec4<double> aFromThree(NCollection_Vec3<double>(1.0, 2.0, 3.0), 4.0);
  EXPECT_EQ(NCollection_Vec4<double>(1.0, 2.0, 3.0, 4.0), aFromThree);
  EXPECT_SAME_BITS(0.0, NCollection_Vec4<double>(NCollection_Vec3<double>(1.0, 2.0, 3.0)).w());
  const NCollection_Vec4<double> aFromTwo(NCollection_Vec2<double>(5.0, 6.0));
  EXPECT_EQ(NCollection_Vec4<double>(5.0, 6.0, 0.0, 0.0), aFromTwo);
  EXPECT_EQ(NCollection_Vec3<double>(4.0, 1.0, 3.0), aFromThree.wxz());
  EXPECT_EQ(NCollection_Vec3<double>(1.0, 2.0, 3.0), aFromThree.rgb());
  EXPECT_SAME_BITS(4.0, aFromThree.a());
}

TEST(NCollection_Vec4Test, ArithmeticAndExtremes)
{
  NCollection_Vec4<double> aV(1.0, -2.0, 3.0, -4.0);
  EXPECT_SAME_BITS(30.0, aV.Dot(aV));
  EXPECT_SAME_BITS(3.0, aV.maxComp());
  EXPECT_SAME_BITS(-4.0, aV.minComp());
  EXPECT_EQ(NCollection_Vec4<double>(1.0, 2.0, 3.0, 4.0), aV.cwiseAbs());
  aV /= 3.0; // multiplies by 1 / 3 for double
  EXPECT_SAME_BITS(3.0 * (1.0 / 3.0), aV.z());
  EXPECT_EQ(NCollection_Vec4<double>(2.0, 2.0, 2.0, 2.0),
            NCollection_Vec4<double>(1.0) + NCollection_Vec4<double>(1.0));
}

TEST(NCollection_Vec4Test, DumpJsonPrintsTheComponents)
{
  std::ostringstream aStream;
  NCollection_Vec4<float>(1.0f, 2.0f, 3.0f, 4.0f).DumpJson(aStream);
  EXPECT_EQ("\"Vec4\": [1, 2, 3, 4]", aStream.str());
}
