// Unit tests of TKMathLite_Batch.hxx: every batch function gives each element the scalar member's bits, with
// every instruction set, every gp_Trsf form, every count (the lanes' remainders), in place, with overlapping and
// unaligned arrays, and on the inputs that break arithmetic (NaN, infinities, signed zeros, denormals, huge).
#include <TKMathLite_Batch.hxx>

#include <Standard_ProgramError.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "TestUlp.hxx"

namespace
{
using TKMathLite::BatchIsa;

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Counts that leave every remainder of two, four and eight lanes, and a long run.
const std::size_t kCounts[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 15, 16, 17, 23, 37};
const std::size_t kLongest = 37;

//! kLongest coordinate triples: ordinary values first, then the values that break arithmetic.
std::vector<gp_XYZ> sampleCoords()
{
  const double aSpecial[] = {kNaN, kInf, -kInf, 0.0, -0.0, DBL_MIN / 8, -DBL_MIN / 8, 1e300, -1e300, 1e-300};
  std::vector<gp_XYZ> aCoords;
  for (std::size_t anI = 0; aCoords.size() < kLongest; ++anI)
  {
    const double a = 0.37 * static_cast<double>(anI) - 3.1;
    const double b = 1.0 / (1.5 + static_cast<double>(anI));
    if (anI % 3 == 2)
    {
      aCoords.push_back(gp_XYZ(aSpecial[anI % 10], a, aSpecial[(anI + 3) % 10]));
    }
    else
    {
      aCoords.push_back(gp_XYZ(a, b - 0.2, a * b + 0.7));
    }
  }
  return aCoords;
}

//! Transformations of every form, scale factors 1, positive and negative, and a form set by hand.
std::vector<gp_Trsf> sampleTrsfs()
{
  std::vector<gp_Trsf> aTrsfs(1); // identity
  const gp_Ax1 anAxis(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.3, -0.4, 0.866));
  const gp_Ax2 aPlane(gp_Pnt(-1.0, 0.25, 3.0), gp_Dir(0.0, 0.6, 0.8), gp_Dir(1.0, 0.0, 0.0));
  gp_Trsf aT;
  aT.SetRotation(anAxis, 0.7);
  aTrsfs.push_back(aT);
  aT.SetTranslation(gp_Vec(0.5, -1.25, 3.0));
  aTrsfs.push_back(aT);
  aT.SetMirror(gp_Pnt(2.0, 1.0, -1.0));
  aTrsfs.push_back(aT);
  aT.SetMirror(anAxis);
  aTrsfs.push_back(aT);
  aT.SetMirror(aPlane);
  aTrsfs.push_back(aT);
  aT.SetScale(gp_Pnt(0.5, 0.5, -2.0), 2.5);
  aTrsfs.push_back(aT);
  aT.SetScale(gp_Pnt(0.5, 0.5, -2.0), -0.75);
  aTrsfs.push_back(aT);
  aT.SetTransformation(gp_Ax3(aPlane), gp_Ax3(gp_Pnt(3.0, 2.0, 1.0), gp_Dir(1.0, 1.0, 1.0)));
  aTrsfs.push_back(aT);
  aT.SetScaleFactor(-1.5);
  aTrsfs.push_back(aT);
  aT.SetForm(gp_Other);
  aTrsfs.push_back(aT);
  return aTrsfs;
}

std::vector<gp_Quaternion> sampleQuaternions()
{
  std::vector<gp_Quaternion> aQuats;
  for (const gp_XYZ& aC : sampleCoords())
  {
    aQuats.push_back(gp_Quaternion(aC.X(), aC.Y(), aC.Z(), 0.5 - aC.X()));
  }
  return aQuats;
}

testing::AssertionResult sameCoords(const gp_XYZ& theExpected, const gp_XYZ& theActual, const std::size_t theIndex)
{
  for (int aCoord = 1; aCoord <= 3; ++aCoord)
  {
    const testing::AssertionResult aSame = tkml_test::sameBits(theExpected.Coord(aCoord), theActual.Coord(aCoord));
    if (!aSame)
    {
      return testing::AssertionFailure() << "element " << theIndex << ", coordinate " << aCoord << ": "
                                         << aSame.message();
    }
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult sameQuaternions(const gp_Quaternion& theExpected, const gp_Quaternion& theActual,
                                         const std::size_t theIndex)
{
  const double anExpected[] = {theExpected.X(), theExpected.Y(), theExpected.Z(), theExpected.W()};
  const double anActual[] = {theActual.X(), theActual.Y(), theActual.Z(), theActual.W()};
  for (int aC = 0; aC < 4; ++aC)
  {
    const testing::AssertionResult aSame = tkml_test::sameBits(anExpected[aC], anActual[aC]);
    if (!aSame)
    {
      return testing::AssertionFailure() << "element " << theIndex << ", component " << aC << ": " << aSame.message();
    }
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult sameTrsfs(const gp_Trsf& theExpected, const gp_Trsf& theActual, const std::size_t theIndex)
{
  if (theExpected.Form() != theActual.Form())
  {
    return testing::AssertionFailure() << "element " << theIndex << ": form " << theActual.Form() << ", expected "
                                       << theExpected.Form();
  }
  const testing::AssertionResult aScale = tkml_test::sameBits(theExpected.ScaleFactor(), theActual.ScaleFactor());
  if (!aScale)
  {
    return testing::AssertionFailure() << "element " << theIndex << ", scale: " << aScale.message();
  }
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 4; ++aCol)
    {
      const testing::AssertionResult aSame =
          tkml_test::sameBits(theExpected.Value(aRow, aCol), theActual.Value(aRow, aCol));
      if (!aSame)
      {
        return testing::AssertionFailure()
               << "element " << theIndex << ", value (" << aRow << ", " << aCol << "): " << aSame.message();
      }
    }
  }
  return testing::AssertionSuccess();
}

std::string isaName(const testing::TestParamInfo<BatchIsa>& theInfo)
{
  switch (theInfo.param)
  {
  case BatchIsa::Scalar:
    return "Scalar";
  case BatchIsa::Sse2:
    return "Sse2";
  case BatchIsa::Avx2:
    return "Avx2";
  case BatchIsa::Avx512:
    return "Avx512";
  }
  return "Unknown";
}

class TKMathLite_Batch : public testing::TestWithParam<BatchIsa>
{
protected:
  void SetUp() override
  {
    myPrevious = TKMathLite::BatchIsaInUse();
    if (TKMathLite::SetBatchIsa(GetParam()) != GetParam())
    {
      TKMathLite::SetBatchIsa(myPrevious);
      GTEST_SKIP() << "this CPU lacks the instruction set";
    }
  }
  void TearDown() override { TKMathLite::SetBatchIsa(myPrevious); }

  BatchIsa myPrevious = BatchIsa::Scalar;
};

const gp_XYZ& coordsOf(const gp_XYZ& theC) { return theC; }
const gp_XYZ& coordsOf(const gp_Pnt& theP) { return theP.XYZ(); }
const gp_XYZ& coordsOf(const gp_Vec& theV) { return theV.XYZ(); }

// Each element type against its scalar member, out of place and in place, for every form and count.
template <class T, class Batch, class InPlace, class Scalar>
void checkElements(const Batch& theBatch, const InPlace& theInPlace, const Scalar& theScalar)
{
  const std::vector<gp_XYZ> aCoords = sampleCoords();
  for (const gp_Trsf& aT : sampleTrsfs())
  {
    for (const std::size_t aCount : kCounts)
    {
      // One element more than needed, and the arrays start at element 1: neither is 16- or 32-byte aligned
      // for every count.
      std::vector<T> anIn(aCount + 1), anOut(aCount + 1), aSame(aCount + 1);
      for (std::size_t anI = 0; anI < aCount; ++anI)
      {
        anIn[anI + 1] = T(aCoords[anI]);
      }
      aSame = anIn;
      theBatch(aT, anIn.data() + 1, anOut.data() + 1, aCount);
      theInPlace(aT, aSame.data() + 1, aCount);
      for (std::size_t anI = 0; anI < aCount; ++anI)
      {
        const gp_XYZ anExpected = theScalar(aT, anIn[anI + 1]);
        ASSERT_TRUE(sameCoords(anExpected, coordsOf(anOut[anI + 1]), anI))
            << "form " << aT.Form() << ", count " << aCount;
        ASSERT_TRUE(sameCoords(anExpected, coordsOf(aSame[anI + 1]), anI))
            << "in place, form " << aT.Form() << ", count " << aCount;
      }
    }
  }
}

//! A direction with exactly these coordinates (the checked constructor would normalise them).
gp_Dir rawDir(const gp_XYZ& theCoords)
{
  gp_Dir aD;
  std::memcpy(static_cast<void*>(&aD), &theCoords, sizeof(aD));
  return aD;
}

TEST_P(TKMathLite_Batch, UsesThePinnedInstructionSet) { EXPECT_EQ(GetParam(), TKMathLite::BatchIsaInUse()); }

TEST_P(TKMathLite_Batch, PointsAsTransform)
{
  checkElements<gp_Pnt>([](const gp_Trsf& theT, const gp_Pnt* theIn, gp_Pnt* theOut, std::size_t theN)
                        { TKMathLite::Transform(theT, theIn, theOut, theN); },
                        [](const gp_Trsf& theT, gp_Pnt* theP, std::size_t theN)
                        { TKMathLite::Transform(theT, theP, theN); },
                        [](const gp_Trsf& theT, const gp_Pnt& theP) { return theP.Transformed(theT).XYZ(); });
}

TEST_P(TKMathLite_Batch, VectorsAsTransform)
{
  checkElements<gp_Vec>([](const gp_Trsf& theT, const gp_Vec* theIn, gp_Vec* theOut, std::size_t theN)
                        { TKMathLite::Transform(theT, theIn, theOut, theN); },
                        [](const gp_Trsf& theT, gp_Vec* theV, std::size_t theN)
                        { TKMathLite::Transform(theT, theV, theN); },
                        [](const gp_Trsf& theT, const gp_Vec& theV) { return theV.Transformed(theT).XYZ(); });
}

TEST_P(TKMathLite_Batch, DirectionsAsTransform)
{
  const std::vector<gp_XYZ> aCoords = sampleCoords();
  for (const gp_Trsf& aT : sampleTrsfs())
  {
    for (const std::size_t aCount : kCounts)
    {
      std::vector<gp_Dir> anIn(aCount + 1), anOut(aCount + 1);
      for (std::size_t anI = 0; anI < aCount; ++anI)
      {
        anIn[anI + 1] = rawDir(aCoords[anI]);
      }
      std::vector<gp_Dir> aSame = anIn;
      TKMathLite::Transform(aT, anIn.data() + 1, anOut.data() + 1, aCount);
      TKMathLite::Transform(aT, aSame.data() + 1, aCount);
      for (std::size_t anI = 0; anI < aCount; ++anI)
      {
        gp_Dir anExpected = anIn[anI + 1];
        anExpected.Transform(aT);
        ASSERT_TRUE(sameCoords(anExpected.XYZ(), anOut[anI + 1].XYZ(), anI)) << "form " << aT.Form();
        ASSERT_TRUE(sameCoords(anExpected.XYZ(), aSame[anI + 1].XYZ(), anI)) << "in place, form " << aT.Form();
      }
    }
  }
}

TEST_P(TKMathLite_Batch, CoordsAsTransforms)
{
  checkElements<gp_XYZ>([](const gp_Trsf& theT, const gp_XYZ* theIn, gp_XYZ* theOut, std::size_t theN)
                        { TKMathLite::Transforms(theT, theIn, theOut, theN); },
                        [](const gp_Trsf& theT, gp_XYZ* theC, std::size_t theN)
                        { TKMathLite::Transforms(theT, theC, theN); },
                        [](const gp_Trsf& theT, const gp_XYZ& theC)
                        {
                          gp_XYZ aC = theC;
                          theT.Transforms(aC);
                          return aC;
                        });
}

// The rows overloads, each against its element type's member.
TEST_P(TKMathLite_Batch, RowsAsTheirElementTypes)
{
  const std::vector<gp_XYZ> aCoords = sampleCoords();
  const gp_Quaternion aQ(0.1, -0.7, 0.3, 0.64);
  for (const gp_Trsf& aT : sampleTrsfs())
  {
    std::vector<double> anIn(3 * kLongest);
    std::memcpy(anIn.data(), aCoords.data(), anIn.size() * sizeof(double));
    const auto* aRowsIn = reinterpret_cast<const double(*)[3]>(anIn.data());
    std::vector<double> aPoints(anIn.size()), aVectors(anIn.size()), aDirs(anIn.size()), aCoordsOut(anIn.size()),
        aRotated(anIn.size());
    TKMathLite::TransformPoints(aT, aRowsIn, reinterpret_cast<double(*)[3]>(aPoints.data()), kLongest);
    TKMathLite::TransformVectors(aT, aRowsIn, reinterpret_cast<double(*)[3]>(aVectors.data()), kLongest);
    TKMathLite::TransformDirections(aT, aRowsIn, reinterpret_cast<double(*)[3]>(aDirs.data()), kLongest);
    TKMathLite::TransformCoords(aT, aRowsIn, reinterpret_cast<double(*)[3]>(aCoordsOut.data()), kLongest);
    TKMathLite::RotateVectors(aQ, aRowsIn, reinterpret_cast<double(*)[3]>(aRotated.data()), kLongest);
    for (std::size_t anI = 0; anI < kLongest; ++anI)
    {
      const gp_XYZ& aC = aCoords[anI];
      gp_XYZ aTransforms = aC;
      aT.Transforms(aTransforms);
      gp_Dir aDir = rawDir(aC);
      aDir.Transform(aT);
      const double* aRow = &aPoints[3 * anI];
      ASSERT_TRUE(sameCoords(gp_Pnt(aC).Transformed(aT).XYZ(), gp_XYZ(aRow[0], aRow[1], aRow[2]), anI));
      aRow = &aVectors[3 * anI];
      ASSERT_TRUE(sameCoords(gp_Vec(aC).Transformed(aT).XYZ(), gp_XYZ(aRow[0], aRow[1], aRow[2]), anI));
      aRow = &aDirs[3 * anI];
      ASSERT_TRUE(sameCoords(aDir.XYZ(), gp_XYZ(aRow[0], aRow[1], aRow[2]), anI));
      aRow = &aCoordsOut[3 * anI];
      ASSERT_TRUE(sameCoords(aTransforms, gp_XYZ(aRow[0], aRow[1], aRow[2]), anI));
      aRow = &aRotated[3 * anI];
      ASSERT_TRUE(sameCoords(aQ.Multiply(gp_Vec(aC)).XYZ(), gp_XYZ(aRow[0], aRow[1], aRow[2]), anI));
    }
  }
}

// Outputs overlapping their inputs, ahead of them and behind them by a row and by a single double: the result is
// as if every input were read first.
TEST_P(TKMathLite_Batch, OverlappingRows)
{
  const std::vector<gp_XYZ> aCoords = sampleCoords();
  const gp_Trsf aT = sampleTrsfs()[9]; // compound, with a scale factor
  const long aShifts[] = {-3, -1, 1, 3, 6};
  for (const long aShift : aShifts)
  {
    for (const std::size_t aCount : kCounts)
    {
      std::vector<double> aBuffer(3 * (aCount + 4), 0.0);
      const std::size_t anInAt = 6;
      std::memcpy(aBuffer.data() + anInAt, aCoords.data(), 3 * aCount * sizeof(double));
      std::vector<double> anExpected = aBuffer;
      std::vector<double> aSeparate(3 * aCount + 3); // never empty: data() is then never null
      TKMathLite::TransformPoints(aT, reinterpret_cast<const double(*)[3]>(aBuffer.data() + anInAt),
                                  reinterpret_cast<double(*)[3]>(aSeparate.data()), aCount);
      std::memcpy(anExpected.data() + anInAt + aShift, aSeparate.data(), 3 * aCount * sizeof(double));
      TKMathLite::TransformPoints(aT, reinterpret_cast<const double(*)[3]>(aBuffer.data() + anInAt),
                                  reinterpret_cast<double(*)[3]>(aBuffer.data() + anInAt + aShift), aCount);
      for (std::size_t anI = 0; anI < aBuffer.size(); ++anI)
      {
        ASSERT_TRUE(tkml_test::sameBits(anExpected[anI], aBuffer[anI]))
            << "shift " << aShift << ", count " << aCount << ", double " << anI;
      }
    }
  }
}

TEST_P(TKMathLite_Batch, RotateAsQuaternionTimesVector)
{
  const std::vector<gp_XYZ> aCoords = sampleCoords();
  for (const gp_Quaternion& aQ : sampleQuaternions())
  {
    std::vector<gp_Vec> anIn(kLongest), anOut(kLongest);
    for (std::size_t anI = 0; anI < kLongest; ++anI)
    {
      anIn[anI] = gp_Vec(aCoords[anI]);
    }
    std::vector<gp_Vec> aSame = anIn;
    TKMathLite::Rotate(aQ, anIn.data(), anOut.data(), kLongest);
    TKMathLite::Rotate(aQ, aSame.data(), kLongest);
    for (std::size_t anI = 0; anI < kLongest; ++anI)
    {
      ASSERT_TRUE(sameCoords(aQ.Multiply(anIn[anI]).XYZ(), anOut[anI].XYZ(), anI));
      ASSERT_TRUE(sameCoords(aQ.Multiply(anIn[anI]).XYZ(), aSame[anI].XYZ(), anI));
    }
  }
}

TEST_P(TKMathLite_Batch, QuaternionProductsAndMatrices)
{
  const std::vector<gp_Quaternion> aQuats = sampleQuaternions();
  const gp_Quaternion aQ(0.25, -0.5, 0.125, 0.8);
  std::vector<gp_Quaternion> aMultiplied(aQuats.size()), aPreMultiplied(aQuats.size());
  std::vector<gp_Mat> aMatrices(aQuats.size());
  TKMathLite::Multiply(aQ, aQuats.data(), aMultiplied.data(), aQuats.size());
  TKMathLite::PreMultiply(aQ, aQuats.data(), aPreMultiplied.data(), aQuats.size());
  TKMathLite::GetMatrix(aQuats.data(), aMatrices.data(), aQuats.size());
  for (std::size_t anI = 0; anI < aQuats.size(); ++anI)
  {
    gp_Quaternion aProduct = aQuats[anI];
    aProduct.Multiply(aQ);
    ASSERT_TRUE(sameQuaternions(aProduct, aMultiplied[anI], anI));
    ASSERT_TRUE(sameQuaternions(aQ * aQuats[anI], aPreMultiplied[anI], anI));
    const gp_Mat anExpected = aQuats[anI].GetMatrix();
    for (int aRow = 1; aRow <= 3; ++aRow)
    {
      ASSERT_TRUE(sameCoords(anExpected.Row(aRow), aMatrices[anI].Row(aRow), anI)) << "row " << aRow;
    }
  }
  // In place, with the quaternion applied being an element of the array: it is read once, before.
  std::vector<gp_Quaternion> aSame = aQuats;
  TKMathLite::Multiply(aSame[0], aSame.data(), aSame.data(), aSame.size());
  for (std::size_t anI = 0; anI < aQuats.size(); ++anI)
  {
    ASSERT_TRUE(sameQuaternions(aQuats[anI] * aQuats[0], aSame[anI], anI));
  }
}

// Every count, from an array that starts one element in, and with the output one element ahead of the input (read
// backwards) or behind it.
TEST_P(TKMathLite_Batch, QuaternionProductsAtEveryCount)
{
  const std::vector<gp_Quaternion> aQuats = sampleQuaternions();
  const gp_Quaternion aQ(-0.3, 0.2, 0.9, 0.1);
  for (const std::size_t aCount : kCounts)
  {
    std::vector<gp_Quaternion> anIn(aCount + 2), anOut(aCount + 2), aMatrixIn(aCount + 1);
    std::copy(aQuats.begin(), aQuats.begin() + static_cast<std::ptrdiff_t>(aCount), anIn.begin() + 1);
    std::vector<gp_Mat> aMatrices(aCount + 1);
    TKMathLite::PreMultiply(aQ, anIn.data() + 1, anOut.data() + 1, aCount);
    TKMathLite::GetMatrix(anIn.data() + 1, aMatrices.data() + 1, aCount);
    std::vector<gp_Quaternion> anAhead = anIn, aBehind = anIn;
    TKMathLite::Multiply(aQ, anAhead.data() + 1, anAhead.data() + 2, aCount);
    TKMathLite::Multiply(aQ, aBehind.data() + 1, aBehind.data(), aCount);
    for (std::size_t anI = 0; anI < aCount; ++anI)
    {
      ASSERT_TRUE(sameQuaternions(aQ * aQuats[anI], anOut[anI + 1], anI)) << "count " << aCount;
      ASSERT_TRUE(sameQuaternions(aQuats[anI] * aQ, anAhead[anI + 2], anI)) << "ahead, count " << aCount;
      ASSERT_TRUE(sameQuaternions(aQuats[anI] * aQ, aBehind[anI], anI)) << "behind, count " << aCount;
      const gp_Mat anExpected = aQuats[anI].GetMatrix();
      for (int aRow = 1; aRow <= 3; ++aRow)
      {
        ASSERT_TRUE(sameCoords(anExpected.Row(aRow), aMatrices[anI + 1].Row(aRow), anI))
            << "row " << aRow << ", count " << aCount;
      }
    }
  }
}

TEST_P(TKMathLite_Batch, TrsfProducts)
{
  const std::vector<gp_Trsf> aTrsfs = sampleTrsfs();
  for (const gp_Trsf& aT : aTrsfs)
  {
    std::vector<gp_Trsf> aMultiplied(aTrsfs.size()), aPreMultiplied(aTrsfs.size());
    TKMathLite::Multiply(aT, aTrsfs.data(), aMultiplied.data(), aTrsfs.size());
    TKMathLite::PreMultiply(aT, aTrsfs.data(), aPreMultiplied.data(), aTrsfs.size());
    for (std::size_t anI = 0; anI < aTrsfs.size(); ++anI)
    {
      gp_Trsf anExpected = aTrsfs[anI];
      anExpected.Multiply(aT);
      ASSERT_TRUE(sameTrsfs(anExpected, aMultiplied[anI], anI));
      anExpected = aTrsfs[anI];
      anExpected.PreMultiply(aT);
      ASSERT_TRUE(sameTrsfs(anExpected, aPreMultiplied[anI], anI));
    }
  }
  // Shifted by one element ahead: every element is read before the one after it is overwritten.
  std::vector<gp_Trsf> aShifted(aTrsfs.size() + 1);
  std::copy(aTrsfs.begin(), aTrsfs.end(), aShifted.begin());
  TKMathLite::Multiply(aTrsfs[1], aShifted.data(), aShifted.data() + 1, aTrsfs.size());
  for (std::size_t anI = 0; anI < aTrsfs.size(); ++anI)
  {
    gp_Trsf anExpected = aTrsfs[anI];
    anExpected.Multiply(aTrsfs[1]);
    ASSERT_TRUE(sameTrsfs(anExpected, aShifted[anI + 1], anI));
  }
}

// Arrays long enough (400 003 rows, 9.6 MB) for the kernels' streaming stores, with the output at every offset
// of a double from a 64-byte boundary, in place, and overlapping behind the input: still every element's scalar
// bits.
TEST_P(TKMathLite_Batch, LongArrays)
{
  const std::size_t aCount = 400003;
  const std::vector<gp_XYZ> aSamples = sampleCoords();
  std::vector<double> anIn(3 * aCount);
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    // Ordinary values for most rows, and the samples (NaN, infinities, ...) at the start, middle and end.
    const gp_XYZ aC = anI % 1000 < kLongest ? aSamples[anI % 1000]
                                            : gp_XYZ(std::sin(0.1 * anI) * 100.0, 0.5 * anI, -1.0 / (1.0 + anI));
    aC.Coord(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]);
  }
  const gp_Trsf aT = sampleTrsfs()[9]; // compound, with a scale factor
  const gp_Quaternion aQ = sampleQuaternions()[1];
  const auto aRows = [](const double* theData) { return reinterpret_cast<const double(*)[3]>(theData); };
  std::vector<double> aBuffer(3 * aCount + 8);
  for (std::size_t anOffset = 0; anOffset < 8; ++anOffset)
  {
    double* const anOut = aBuffer.data() + anOffset;
    TKMathLite::TransformPoints(aT, aRows(anIn.data()), reinterpret_cast<double(*)[3]>(anOut), aCount);
    for (std::size_t anI = 0; anI < aCount; ++anI)
    {
      const gp_Pnt anExpected = gp_Pnt(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]).Transformed(aT);
      ASSERT_TRUE(sameCoords(anExpected.XYZ(), gp_XYZ(anOut[3 * anI], anOut[3 * anI + 1], anOut[3 * anI + 2]), anI))
          << "output offset " << anOffset << " doubles";
    }
    TKMathLite::RotateVectors(aQ, aRows(anIn.data()), reinterpret_cast<double(*)[3]>(anOut), aCount);
    for (std::size_t anI = 0; anI < aCount; ++anI)
    {
      const gp_Vec anExpected = aQ.Multiply(gp_Vec(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]));
      ASSERT_TRUE(sameCoords(anExpected.XYZ(), gp_XYZ(anOut[3 * anI], anOut[3 * anI + 1], anOut[3 * anI + 2]), anI))
          << "output offset " << anOffset << " doubles";
    }
  }
  std::vector<gp_Pnt> aPoints(aCount);
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    aPoints[anI].SetCoord(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]);
  }
  TKMathLite::Transform(aT, aPoints.data(), aCount);
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    const gp_Pnt anExpected = gp_Pnt(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]).Transformed(aT);
    ASSERT_TRUE(sameCoords(anExpected.XYZ(), aPoints[anI].XYZ(), anI)) << "in place";
  }
  // The output one row and one double behind the input, in the same buffer.
  std::vector<double> aShared(3 * aCount + 4);
  std::copy(anIn.begin(), anIn.end(), aShared.begin() + 4);
  TKMathLite::TransformPoints(aT, aRows(aShared.data() + 4), reinterpret_cast<double(*)[3]>(aShared.data()), aCount);
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    const gp_Pnt anExpected = gp_Pnt(anIn[3 * anI], anIn[3 * anI + 1], anIn[3 * anI + 2]).Transformed(aT);
    ASSERT_TRUE(sameCoords(anExpected.XYZ(), gp_XYZ(aShared[3 * anI], aShared[3 * anI + 1], aShared[3 * anI + 2]), anI))
        << "output behind the input";
  }
}

TEST_P(TKMathLite_Batch, EmptyAndNullArrays)
{
  const gp_Trsf aT = sampleTrsfs()[1];
  TKMathLite::Transform(aT, static_cast<gp_Pnt*>(nullptr), 0);
  TKMathLite::TransformPoints(aT, nullptr, nullptr, 0);
  TKMathLite::Rotate(gp_Quaternion(), static_cast<gp_Vec*>(nullptr), 0);
  TKMathLite::GetMatrix(nullptr, nullptr, 0);
  gp_Pnt aPoint(1.0, 2.0, 3.0);
  EXPECT_THROW(TKMathLite::Transform(aT, static_cast<gp_Pnt*>(nullptr), 1), Standard_ProgramError);
  EXPECT_THROW(TKMathLite::Transform(aT, &aPoint, nullptr, 1), Standard_ProgramError);
  EXPECT_THROW(TKMathLite::Transform(gp_Trsf(), &aPoint, nullptr, 1), Standard_ProgramError); // identity too
  EXPECT_THROW(TKMathLite::GetMatrix(nullptr, nullptr, 2), Standard_ProgramError);
  EXPECT_THROW(TKMathLite::Multiply(aT, nullptr, nullptr, 2), Standard_ProgramError);
  EXPECT_EQ(1.0, aPoint.X());
}

INSTANTIATE_TEST_SUITE_P(Isa, TKMathLite_Batch,
                         testing::Values(BatchIsa::Scalar, BatchIsa::Sse2, BatchIsa::Avx2, BatchIsa::Avx512), isaName);

} // namespace
