// TKMath-lite unit tests: Standard_Size.hxx: equality, and the hash template (Thomas Wang's 64-to-32-bit mix, then
// bounded) against the mix written out step by step.
#include <Standard_Size.hxx>

#include <gtest/gtest.h>

#include <climits>
#include <cstdint>

namespace
{

//! The mix from its published definition, in 64-bit unsigned arithmetic.
std::uint64_t wangMix(std::uint64_t theKey)
{
  theKey = (~theKey) + (theKey << 18);
  theKey = theKey ^ (theKey >> 31);
  theKey = theKey * 21;
  theKey = theKey ^ (theKey >> 11);
  theKey = theKey + (theKey << 6);
  theKey = theKey ^ (theKey >> 22);
  return theKey;
}

TEST(Standard_Size, HashCodeIsTheMixBounded)
{
  static_assert(sizeof(Standard_Size) == 8, "the reference mix is the 64-bit one");
  for (std::uint64_t aValue :
       {0ULL, 1ULL, 2ULL, 0xFFFFFFFFULL, 0x100000000ULL, 0x8000000000000000ULL, ~0ULL, 0x0123456789ABCDEFULL})
  {
    for (int anUpper : {1, 7, 1000, INT_MAX})
    {
      const int anExpected =
          static_cast<int>((wangMix(aValue) & 0x7FFFFFFFULL) % static_cast<std::uint64_t>(anUpper) + 1);
      EXPECT_EQ(HashCode(static_cast<Standard_Size>(aValue), anUpper), anExpected) << aValue << " " << anUpper;
    }
  }
}

TEST(Standard_Size, IsEqualIsExact)
{
  EXPECT_TRUE(IsEqual(static_cast<Standard_Size>(5), static_cast<Standard_Size>(5)));
  EXPECT_FALSE(IsEqual(static_cast<Standard_Size>(5), static_cast<Standard_Size>(6)));
  EXPECT_TRUE(IsEqual(SIZE_MAX, SIZE_MAX));
}

} // namespace
