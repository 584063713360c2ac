// TKMath-lite unit tests: NCollection_StlIterator (the iterators of TColStd_Array1OfReal) from first principles.

#include <NCollection_StlIterator.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <numeric>

TEST(NCollection_StlIteratorTest, RandomAccessOverAnArray)
{
  TColStd_Array1OfReal anArray(-1, 3);
  const double kValues[5] = {4.0, -1.0, 3.0, 0.5, 2.0};
  std::copy(kValues, kValues + 5, anArray.begin());
  EXPECT_EQ(5, std::distance(anArray.begin(), anArray.end()));
  EXPECT_EQ(8.5, std::accumulate(anArray.cbegin(), anArray.cend(), 0.0));
  std::sort(anArray.begin(), anArray.end());
  EXPECT_EQ(-1.0, anArray(-1));
  EXPECT_EQ(4.0, anArray(3));
  TColStd_Array1OfReal::iterator anIter = anArray.begin() + 2;
  EXPECT_EQ(2.0, *anIter);
  EXPECT_EQ(0.5, anIter[-1]);
  EXPECT_TRUE(anArray.begin() < anIter);
  EXPECT_TRUE(anIter >= anIter);
  EXPECT_EQ(2, anIter - anArray.begin());
  --anIter;
  EXPECT_EQ(0.5, *anIter);
  const TColStd_Array1OfReal::const_iterator aConst = anIter; // writable to read-only
  EXPECT_EQ(0.5, *aConst);
}

TEST(NCollection_StlIteratorTest, PastTheEndIteratorsAreEqual)
{
  TColStd_Array1OfReal anArray(1, 2);
  anArray.Init(0.0);
  // equality asks More() first: two iterators past the end compare equal wherever they stand, even past the
  // ends of different arrays
  TColStd_Array1OfReal anOther(5, 9);
  anOther.Init(1.0);
  EXPECT_TRUE(anOther.end() == anArray.end());
  EXPECT_FALSE(anArray.begin() == anArray.end());
}
