// TKMath-lite unit tests: NCollection_Array1 (TColStd_Array1OfReal) from first principles (no OCCT involved).

#include <NCollection_Array1.hxx>
#include <Standard_DimensionMismatch.hxx>
#include <Standard_OutOfRange.hxx>
#include <Standard_RangeError.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <gtest/gtest.h>

#include <climits>
#include <utility>

TEST(NCollection_Array1Test, BoundsAndCheckedAccess)
{
  TColStd_Array1OfReal anArray(-2, 2);
  EXPECT_EQ(-2, anArray.Lower());
  EXPECT_EQ(2, anArray.Upper());
  EXPECT_EQ(5, anArray.Length());
  EXPECT_EQ(5, anArray.Size());
  EXPECT_TRUE(anArray.IsDeletable());
  anArray.Init(1.5);
  anArray(0) = 3.0;
  anArray.SetValue(2, 4.0);
  EXPECT_EQ(1.5, anArray.First());
  EXPECT_EQ(3.0, anArray[0]);
  EXPECT_EQ(4.0, anArray.Last());
  EXPECT_THROW(anArray.Value(3), Standard_OutOfRange);
  EXPECT_THROW(anArray.ChangeValue(-3), Standard_OutOfRange);
  EXPECT_THROW(anArray.SetValue(INT_MIN, 0.0), Standard_OutOfRange);
  EXPECT_THROW(TColStd_Array1OfReal(3, 2), Standard_RangeError);
}

TEST(NCollection_Array1Test, EmptyArray)
{
  const TColStd_Array1OfReal anEmpty;
  EXPECT_EQ(1, anEmpty.Lower());
  EXPECT_EQ(0, anEmpty.Upper());
  EXPECT_EQ(0, anEmpty.Length());
  EXPECT_TRUE(anEmpty.IsEmpty());
  EXPECT_FALSE(anEmpty.IsDeletable());
  EXPECT_TRUE(anEmpty.begin() == anEmpty.end());
  EXPECT_THROW(anEmpty.Value(1), Standard_OutOfRange);
}

TEST(NCollection_Array1Test, BorrowsACArray)
{
  double aBuffer[4] = {1.0, 2.0, 3.0, 4.0};
  TColStd_Array1OfReal anArray(aBuffer[0], 10, 13);
  EXPECT_FALSE(anArray.IsDeletable());
  EXPECT_EQ(3.0, anArray(12));
  anArray(13) = -1.0;
  EXPECT_EQ(-1.0, aBuffer[3]);
  // the length is fixed at run time by the bounds, the buffer is not checked
  EXPECT_EQ(4, anArray.Length());
  EXPECT_THROW(TColStd_Array1OfReal(aBuffer[0], 1, 0), Standard_RangeError);
}

TEST(NCollection_Array1Test, CopyAssignAndMove)
{
  double aBuffer[3] = {1.0, 2.0, 3.0};
  const TColStd_Array1OfReal aBorrowed(aBuffer[0], 1, 3);
  TColStd_Array1OfReal aCopy(aBorrowed);
  EXPECT_TRUE(aCopy.IsDeletable());
  EXPECT_NE(&aCopy.First(), &aBorrowed.First());
  EXPECT_EQ(2.0, aCopy(2));

  TColStd_Array1OfReal aTarget(0, 2); // same length, other bounds: the bounds stay
  aTarget = aBorrowed;
  EXPECT_EQ(0, aTarget.Lower());
  EXPECT_EQ(3.0, aTarget(2));
  TColStd_Array1OfReal aShort(1, 2);
  EXPECT_THROW(aShort.Assign(aBorrowed), Standard_DimensionMismatch);

  TColStd_Array1OfReal aMoved(std::move(aCopy));
  EXPECT_TRUE(aMoved.IsDeletable());
  EXPECT_FALSE(aCopy.IsDeletable()); // keeps its bounds and pointer, no longer owns
  EXPECT_EQ(aCopy.Length(), aMoved.Length());
  TColStd_Array1OfReal anOther(5, 5);
  anOther.Move(aMoved);
  EXPECT_EQ(1, anOther.Lower());
  EXPECT_EQ(3, anOther.Upper());
  EXPECT_FALSE(aMoved.IsDeletable());
}

TEST(NCollection_Array1Test, Resize)
{
  TColStd_Array1OfReal anArray(1, 3);
  anArray(1) = 1.0;
  anArray(2) = 2.0;
  anArray(3) = 3.0;
  const double* aStorage = &anArray.First();
  anArray.Resize(0, 2, false); // same length: same storage, renumbered
  EXPECT_EQ(aStorage, &anArray.First());
  EXPECT_EQ(2.0, anArray(1));
  anArray.Resize(5, 9, true); // longer, the old items first
  EXPECT_EQ(5, anArray.Length());
  EXPECT_EQ(1.0, anArray(5));
  EXPECT_EQ(3.0, anArray(7));
  EXPECT_THROW(anArray.Resize(2, 1, true), Standard_RangeError);
  EXPECT_EQ(5, anArray.Lower()); // unchanged by the failed call
}

TEST(NCollection_Array1Test, Iterator)
{
  TColStd_Array1OfReal anArray(7, 9);
  anArray(7) = 1.0;
  anArray(8) = 2.0;
  anArray(9) = 4.0;
  double aSum = 0.0;
  int aCount = 0;
  for (TColStd_Array1OfReal::Iterator anIter(anArray); anIter.More(); anIter.Next())
  {
    aSum += anIter.Value();
    ++aCount;
  }
  EXPECT_EQ(7.0, aSum);
  EXPECT_EQ(3, aCount);
  TColStd_Array1OfReal::Iterator aBegin(anArray), anEnd(anArray, Standard_True);
  EXPECT_EQ(3, anEnd.Differ(aBegin));
  anEnd.Previous();
  EXPECT_EQ(4.0, anEnd.Value());
  aBegin.Offset(1);
  aBegin.ChangeValue() = 5.0;
  EXPECT_EQ(5.0, anArray(8));
  EXPECT_FALSE(TColStd_Array1OfReal::Iterator().More());
}
