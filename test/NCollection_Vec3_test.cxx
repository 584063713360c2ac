// TKMath-lite unit tests: NCollection_Vec3 and gp_Vec3f from first principles (no OCCT involved).

#include <NCollection_Vec3.hxx>
#include <gp_Vec3f.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "TestUlp.hxx"

TEST(NCollection_Vec3Test, ConstructionAndSwizzles)
{
  const NCollection_Vec3<double> aZero;
  EXPECT_SAME_BITS(0.0, aZero.z());
  const NCollection_Vec3<double> aV(NCollection_Vec2<double>(1.0, 2.0), 3.0);
  EXPECT_EQ(NCollection_Vec3<double>(3.0, 2.0, 1.0), aV.zyx());
  EXPECT_EQ(NCollection_Vec2<double>(3.0, 1.0), aV.zx());
  EXPECT_SAME_BITS(2.0, aV.g());
  EXPECT_SAME_BITS(0.0, NCollection_Vec3<double>(NCollection_Vec2<double>(1.0, 2.0)).z());
}

TEST(NCollection_Vec3Test, ScalarDivisionMultipliesByTheReciprocal)
{
  // For float and double, v / s is v * (1 / s): 5 / 3 becomes 5 * 0.333... = 1.6666666666666665.
  NCollection_Vec3<double> aV(5.0, 1.0, 0.0);
  aV /= 3.0;
  EXPECT_SAME_BITS(5.0 * (1.0 / 3.0), aV.x());
  EXPECT_SAME_BITS(5.0 * (1.0 / 3.0), (NCollection_Vec3<double>(5.0) / 3.0).y());
  // an integer vector divides
  NCollection_Vec3<int> anInts(7, 8, 9);
  anInts /= 2;
  EXPECT_EQ(NCollection_Vec3<int>(3, 4, 4), anInts);
  // division by a vector is always a true division
  NCollection_Vec3<double> aW(5.0, 5.0, 5.0);
  aW /= NCollection_Vec3<double>(3.0, 1.0, 5.0);
  EXPECT_SAME_BITS(5.0 / 3.0, aW.x());
}

TEST(NCollection_Vec3Test, NormalizeAndCross)
{
  NCollection_Vec3<double> aV(0.0, 3.0, 4.0);
  aV.Normalize();
  EXPECT_SAME_BITS(3.0 / 5.0, aV.y());
  EXPECT_SAME_BITS(4.0 / 5.0, aV.z());
  NCollection_Vec3<double> aZero;
  aZero.Normalize(); // left as it is
  EXPECT_EQ(NCollection_Vec3<double>(), aZero);
  EXPECT_EQ(NCollection_Vec3<double>::DZ(),
            NCollection_Vec3<double>::Cross(NCollection_Vec3<double>::DX(), NCollection_Vec3<double>::DY()));
  const gp_Vec3f aFloat(0.0f, 0.0f, 2.0f);
  EXPECT_EQ(1.0f, aFloat.Normalized().z());
}

TEST(NCollection_Vec3Test, LerpAndExtremes)
{
  const NCollection_Vec3<double> aFrom(1.0, 2.0, 3.0);
  const NCollection_Vec3<double> aTo(3.0, 2.0, -1.0);
  EXPECT_EQ(aFrom, NCollection_Vec3<double>::GetLERP(aFrom, aTo, 0.0));
  EXPECT_EQ(NCollection_Vec3<double>(2.0, 2.0, 1.0), NCollection_Vec3<double>::GetLERP(aFrom, aTo, 0.5));
  EXPECT_EQ(NCollection_Vec3<double>(5.0, 2.0, -5.0), NCollection_Vec3<double>::GetLERP(aFrom, aTo, 2.0));
  EXPECT_SAME_BITS(3.0, aFrom.maxComp());
  EXPECT_SAME_BITS(1.0, aFrom.minComp());
  EXPECT_SAME_BITS(14.0, aFrom.SquareModulus());
}

TEST(NCollection_Vec3Test, DumpJsonPrintsTheComponents)
{
  std::stringstream aStream;
  aStream << "{";
  NCollection_Vec3<double>(1.0, 0.25, -3.0).DumpJson(aStream);
  EXPECT_EQ("{\"Vec3\": [1, 0.25, -3]", aStream.str());
}
