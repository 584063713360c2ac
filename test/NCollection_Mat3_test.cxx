// TKMath-lite unit tests: NCollection_Mat3 from first principles (no OCCT involved).

#include <NCollection_Mat3.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <sstream>

#include "TestUlp.hxx"

namespace
{
//! The matrix with rows (a b c), (d e f), (g h i).
NCollection_Mat3<double> rows(double a, double b, double c, double d, double e, double f, double g, double h, double i)
{
  NCollection_Mat3<double> aMat;
  aMat.SetRow(0, NCollection_Vec3<double>(a, b, c));
  aMat.SetRow(1, NCollection_Vec3<double>(d, e, f));
  aMat.SetRow(2, NCollection_Vec3<double>(g, h, i));
  return aMat;
}
} // namespace

TEST(NCollection_Mat3Test, IdentityAndColumnMajorStorage)
{
  const NCollection_Mat3<double> anIdentity;
  EXPECT_TRUE(anIdentity.IsIdentity());
  const NCollection_Mat3<double> aMat = rows(1, 2, 3, 4, 5, 6, 7, 8, 9);
  // element (0, 1) is stored at column 1 * 3 + row 0
  EXPECT_SAME_BITS(2.0, aMat.GetData()[3]);
  EXPECT_SAME_BITS(4.0, aMat.GetData()[1]);
  EXPECT_EQ(NCollection_Vec3<double>(2, 5, 8), aMat.GetColumn(1));
  EXPECT_EQ(NCollection_Vec3<double>(1, 5, 9), aMat.GetDiagonal());
  EXPECT_EQ(rows(1, 4, 7, 2, 5, 8, 3, 6, 9), aMat.Transposed());
  EXPECT_TRUE(NCollection_Mat3<double>::Zero().IsZero());
}

TEST(NCollection_Mat3Test, EqualityIsByteWise)
{
  NCollection_Mat3<double> aMat = NCollection_Mat3<double>::Zero();
  aMat.SetValue(1, 2, -0.0);
  EXPECT_FALSE(aMat.IsZero()); // -0 is not the zero pattern
  EXPECT_FALSE(aMat == NCollection_Mat3<double>::Zero());
}

TEST(NCollection_Mat3Test, ProductsAndDeterminant)
{
  const NCollection_Mat3<double> aMat = rows(2, 0, 1, 1, 3, 0, 0, 1, 4);
  const NCollection_Vec3<double> aVec = aMat * NCollection_Vec3<double>(1, 1, 1);
  EXPECT_EQ(NCollection_Vec3<double>(3, 4, 5), aVec);
  EXPECT_SAME_BITS(25.0, aMat.Determinant()); // 2*12 + 1*1 - 0
  EXPECT_EQ(aMat, aMat * NCollection_Mat3<double>());
  EXPECT_EQ(rows(4, 1, 6, 5, 9, 1, 1, 7, 16), aMat * aMat);
}

TEST(NCollection_Mat3Test, InverseOrConstructionError)
{
  const NCollection_Mat3<double> aMat = rows(2, 0, 0, 0, 4, 0, 0, 0, 8);
  NCollection_Mat3<double> anInverse;
  double aDet = 0.0;
  ASSERT_TRUE(aMat.Inverted(anInverse, aDet));
  EXPECT_SAME_BITS(64.0, aDet);
  // exact halvings; the zero cofactors divide to +0
  EXPECT_EQ(rows(0.5, 0, 0, 0, 0.25, 0, 0, 0, 0.125), anInverse);
  const NCollection_Mat3<double> aSingular = rows(1, 2, 3, 2, 4, 6, 0, 0, 1);
  NCollection_Mat3<double> anUntouched = NCollection_Mat3<double>::Zero();
  EXPECT_FALSE(aSingular.Inverted(anUntouched));
  EXPECT_TRUE(anUntouched.IsZero());
  EXPECT_THROW(aSingular.Inverted(), Standard_ConstructionError);
}

TEST(NCollection_Mat3Test, DumpJsonPrintsRowByRow)
{
  std::stringstream aStream;
  rows(1, 2, 3, 4, 5, 6, 7, 8, 9).DumpJson(aStream, -1);
  EXPECT_EQ("\"NCollection_Mat3\": [1, 2, 3, 4, 5, 6, 7, 8, 9]", aStream.str());
}
