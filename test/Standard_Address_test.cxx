// TKMath-lite unit tests: Standard_Address.hxx: the pointer hash (the two 32-bit halves XORed, then bounded as the
// int hash) and equality.
#include <Standard_Address.hxx>

#include <gtest/gtest.h>

#include <climits>
#include <cstdint>

namespace
{

const void* pointerOf(std::uint64_t theBits)
{
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(theBits));
}

TEST(Standard_Address, HashCodeFoldsTheTwoHalves)
{
  static_assert(sizeof(void*) == 8, "the expected values below are for 64-bit pointers");
  EXPECT_EQ(HashCode(nullptr, 100), 1);
  EXPECT_EQ(HashCode(pointerOf(0x12345678), INT_MAX), 0x12345678 + 1);
  // the high half XORed onto the low one (little-endian: the low half is the first int)
  EXPECT_EQ(HashCode(pointerOf(0x0000000100000001ULL), 1000), 1);
  EXPECT_EQ(HashCode(pointerOf(0x0000000500000003ULL), 1000), (5 ^ 3) + 1);
  // the XOR's sign bit is dropped before the remainder
  EXPECT_EQ(HashCode(pointerOf(0x80000000ULL), 1000), 1);
  EXPECT_EQ(HashCode(pointerOf(0xFFFFFFFFFFFFFFFFULL), 1000), 1);
  EXPECT_EQ(HashCode(pointerOf(0x00000000FFFFFFFFULL), 1000), INT_MAX % 1000 + 1);
}

TEST(Standard_Address, HashCodeStaysInItsRange)
{
  int aLocals[64];
  for (int& aLocal : aLocals)
  {
    for (int anUpper : {1, 2, 17, 1000, INT_MAX})
    {
      const int aHash = HashCode(&aLocal, anUpper);
      EXPECT_GE(aHash, 1);
      EXPECT_LE(aHash, anUpper);
    }
  }
}

TEST(Standard_Address, IsEqualComparesAddresses)
{
  int aFirst = 0;
  int aSecond = 0;
  EXPECT_TRUE(IsEqual(static_cast<Standard_Address>(&aFirst), static_cast<Standard_Address>(&aFirst)));
  EXPECT_FALSE(IsEqual(static_cast<Standard_Address>(&aFirst), static_cast<Standard_Address>(&aSecond)));
  EXPECT_TRUE(IsEqual(static_cast<Standard_Address>(nullptr), static_cast<Standard_Address>(nullptr)));
}

} // namespace
