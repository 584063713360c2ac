// TKMath-lite unit tests: NCollection_Mat4 from first principles (no OCCT involved).

#include <NCollection_Mat4.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <sstream>

#include "TestUlp.hxx"

namespace
{
//! An affine matrix: diagonal scales (theSx, theSy, theSz) and the translation (theTx, theTy, theTz).
NCollection_Mat4<double> affine(double theSx, double theSy, double theSz, double theTx, double theTy, double theTz)
{
  NCollection_Mat4<double> aMat;
  aMat.SetDiagonal(NCollection_Vec3<double>(theSx, theSy, theSz));
  aMat.SetColumn(3, NCollection_Vec3<double>(theTx, theTy, theTz));
  return aMat;
}

//! Element-wise equality by value (operator== compares bytes, so -0 and +0 would differ there).
::testing::AssertionResult sameValues(const NCollection_Mat4<double>& theExpected,
                                      const NCollection_Mat4<double>& theActual)
{
  for (size_t i = 0; i < 16; ++i)
  {
    if (!(theExpected.GetData()[i] == theActual.GetData()[i]))
    {
      return ::testing::AssertionFailure()
             << "element " << i << ": expected " << theExpected.GetData()[i] << ", got " << theActual.GetData()[i];
    }
  }
  return ::testing::AssertionSuccess();
}
} // namespace

TEST(NCollection_Mat4Test, TranslateAppliesTheTranslationFirst)
{
  NCollection_Mat4<double> aMat = affine(2, 2, 2, 0, 0, 0);
  aMat.Translate(NCollection_Vec3<double>(1, 2, 3));
  // M * T(v): the translation column becomes M * v
  EXPECT_EQ(NCollection_Vec4<double>(2, 4, 6, 1), aMat.GetColumn(3));
  const NCollection_Vec4<double> aPoint = aMat * NCollection_Vec4<double>(1, 1, 1, 1);
  EXPECT_EQ(NCollection_Vec4<double>(4, 6, 8, 1), aPoint);
  EXPECT_EQ(4u, NCollection_Mat4<double>::Rows());
  EXPECT_SAME_BITS(8.0, aMat.DeterminantMat3());
  EXPECT_EQ(NCollection_Vec3<double>(2, 2, 2), aMat.GetMat3().GetDiagonal());
}

TEST(NCollection_Mat4Test, InverseOfAnAffineMatrix)
{
  const NCollection_Mat4<double> aMat = affine(2, 4, 8, 1, 1, 1);
  NCollection_Mat4<double> anInverse;
  double aDet = 0.0;
  ASSERT_TRUE(aMat.Inverted(anInverse, aDet));
  EXPECT_SAME_BITS(64.0, aDet);
  EXPECT_TRUE(sameValues(affine(0.5, 0.25, 0.125, -0.5, -0.25, -0.125), anInverse));
  EXPECT_TRUE(sameValues(NCollection_Mat4<double>(), aMat * anInverse));
  // Adjoint's rows are the cofactors with the opposite sign (its generalised cross products run the other way):
  // transposed, minus the determinant times the inverse
  EXPECT_TRUE(sameValues(anInverse * -64.0, aMat.Adjoint().Transposed()));
}

TEST(NCollection_Mat4Test, SingularMatrixKeepsItsCofactors)
{
  NCollection_Mat4<double> aSingular;
  aSingular.SetRow(1, NCollection_Vec4<double>(1, 0, 0, 0)); // row 1 equals row 0
  NCollection_Mat4<double> anOut;
  EXPECT_FALSE(aSingular.Inverted(anOut));
  EXPECT_FALSE(anOut.IsIdentity()); // overwritten by the cofactors, not scaled
  EXPECT_THROW(aSingular.Inverted(), Standard_ConstructionError);
}

TEST(NCollection_Mat4Test, ConversionAndJson)
{
  const NCollection_Mat4<double> aMat = affine(0.1, 1, 1, 0, 0, 0);
  const NCollection_Mat4<float> aFloats(aMat);
  EXPECT_EQ(0.1f, aFloats.GetValue(0, 0));
  std::stringstream aStream;
  NCollection_Mat4<double>().DumpJson(aStream, 0);
  EXPECT_EQ("\"NCollection_Mat4\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]", aStream.str());
}
