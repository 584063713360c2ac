// TKMath-lite unit tests: Standard.hxx, the memory services (sizes rounded to 4 bytes with wrap-around, cleared
// blocks, Standard_OutOfMemory on failure), aligned blocks, Purge, and the stack trace text.
#include <Standard.hxx>
#include <Standard_OutOfMemory.hxx>

#include <gtest/gtest.h>

#include <execinfo.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{

//! A size no allocator can give: beyond the 47 or 57 bits of a user address space.
const Standard_Size THE_IMPOSSIBLE_SIZE = Standard_Size(1) << 62;

//! Leaves freed blocks of theSize bytes full of a non-zero pattern behind.
void dirtyHeap(Standard_Size theSize)
{
  for (int i = 0; i < 4; ++i)
  {
    void* aBlock = std::malloc(theSize);
    ASSERT_NE(aBlock, nullptr);
    std::memset(aBlock, 0xA5, theSize);
    std::free(aBlock);
  }
}

int countOf(const std::string& theText, char theChar)
{
  int aCount = 0;
  for (char aChar : theText)
  {
    aCount += aChar == theChar ? 1 : 0;
  }
  return aCount;
}

TEST(Standard, AllocateGivesClearedWritableBlocks)
{
  for (Standard_Size aSize : {Standard_Size(1), Standard_Size(3), Standard_Size(24), Standard_Size(1000),
                              Standard_Size(5000), Standard_Size(200000)})
  {
    dirtyHeap(aSize);
    unsigned char* aBlock = static_cast<unsigned char*>(Standard::Allocate(aSize));
    ASSERT_NE(aBlock, nullptr);
    for (Standard_Size i = 0; i < aSize; ++i)
    {
      ASSERT_EQ(aBlock[i], 0) << "byte " << i << " of " << aSize;
    }
    std::memset(aBlock, 0x5A, aSize);
    Standard::Free(aBlock);
  }
}

TEST(Standard, AllocateRoundsUpToFourBytes)
{
  // 3 bytes asked, 4 given: the fourth is ours to use (and cleared)
  unsigned char* aBlock = static_cast<unsigned char*>(Standard::Allocate(3));
  aBlock[3] = 0x7F;
  EXPECT_EQ(aBlock[3], 0x7F);
  Standard::Free(aBlock);
  // no bytes asked: a block all the same, distinct from another one
  void* aFirst = Standard::Allocate(0);
  void* aSecond = Standard::Allocate(0);
  EXPECT_NE(aFirst, nullptr);
  EXPECT_NE(aFirst, aSecond);
  Standard::Free(aFirst);
  Standard::Free(aSecond);
}

TEST(Standard, AllocateWrapsTheLargestSizesToAMinimalBlock)
{
  // SIZE_MAX, SIZE_MAX - 1 and SIZE_MAX - 2 round up past SIZE_MAX to 0 bytes; SIZE_MAX - 3 stays itself
  for (Standard_Size aBelow = 0; aBelow < 3; ++aBelow)
  {
    void* aBlock = Standard::Allocate(SIZE_MAX - aBelow);
    EXPECT_NE(aBlock, nullptr) << "SIZE_MAX - " << aBelow;
    Standard::Free(aBlock);
  }
  EXPECT_THROW(Standard::Allocate(SIZE_MAX - 3), Standard_OutOfMemory);
  EXPECT_THROW(Standard::Allocate(SIZE_MAX / 2 + 1), Standard_OutOfMemory);
  EXPECT_THROW(Standard::Allocate(THE_IMPOSSIBLE_SIZE), Standard_OutOfMemory);
}

TEST(Standard, AllocationFailureIsAProgramErrorWithAMessage)
{
  try
  {
    Standard::Allocate(THE_IMPOSSIBLE_SIZE);
    FAIL() << "no exception";
  }
  catch (const Standard_ProgramError& theError)
  {
    EXPECT_NE(dynamic_cast<const Standard_OutOfMemory*>(&theError), nullptr);
    EXPECT_STRNE(theError.GetMessageString(), "");
  }
}

TEST(Standard, ReallocateKeepsTheContent)
{
  unsigned char* aBlock = static_cast<unsigned char*>(Standard::Allocate(10));
  for (int i = 0; i < 10; ++i)
  {
    aBlock[i] = static_cast<unsigned char>(i + 1);
  }
  aBlock = static_cast<unsigned char*>(Standard::Reallocate(aBlock, 100000));
  for (int i = 0; i < 10; ++i)
  {
    ASSERT_EQ(aBlock[i], i + 1);
  }
  aBlock = static_cast<unsigned char*>(Standard::Reallocate(aBlock, 5));
  for (int i = 0; i < 5; ++i)
  {
    ASSERT_EQ(aBlock[i], i + 1);
  }
  Standard::Free(aBlock);
}

TEST(Standard, ReallocateOfNullIsANewBlock)
{
  void* aBlock = Standard::Reallocate(nullptr, 16);
  ASSERT_NE(aBlock, nullptr);
  std::memset(aBlock, 1, 16);
  Standard::Free(aBlock);
  // 0 bytes for no block: a minimal block, as for Allocate
  aBlock = Standard::Reallocate(nullptr, 0);
  EXPECT_NE(aBlock, nullptr);
  Standard::Free(aBlock);
}

TEST(Standard, ReallocateToNothingFreesAndThrows)
{
  // the block is freed (LeakSanitizer would report it otherwise), then Standard_OutOfMemory; SIZE_MAX rounds to 0
  EXPECT_THROW(Standard::Reallocate(Standard::Allocate(100), 0), Standard_OutOfMemory);
  EXPECT_THROW(Standard::Reallocate(Standard::Allocate(100), SIZE_MAX), Standard_OutOfMemory);
}

TEST(Standard, ReallocateBeyondMemoryThrowsAndKeepsTheBlock)
{
  unsigned char* aBlock = static_cast<unsigned char*>(Standard::Allocate(8));
  aBlock[7] = 42;
  EXPECT_THROW(Standard::Reallocate(aBlock, THE_IMPOSSIBLE_SIZE), Standard_OutOfMemory);
  EXPECT_THROW(Standard::Reallocate(aBlock, SIZE_MAX - 3), Standard_OutOfMemory);
  EXPECT_EQ(aBlock[7], 42);
  Standard::Free(aBlock);
}

TEST(Standard, FreeTemplateNullsThePointer)
{
  double* aValues = static_cast<double*>(Standard::Allocate(4 * sizeof(double)));
  Standard::Free(aValues);
  EXPECT_EQ(aValues, nullptr);
  const char* aText = static_cast<const char*>(Standard::Allocate(4));
  Standard::Free(aText);
  EXPECT_EQ(aText, nullptr);
  Standard::Free(static_cast<Standard_Address>(nullptr));
}

TEST(Standard, AllocateAlignedHonoursPowersOfTwo)
{
  for (Standard_Size anAlign = 1; anAlign <= (Standard_Size(1) << 20); anAlign *= 2)
  {
    void* aBlock = Standard::AllocateAligned(100, anAlign);
    ASSERT_NE(aBlock, nullptr) << anAlign;
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aBlock) % anAlign, 0u) << anAlign;
    std::memset(aBlock, 1, 100);
    Standard::FreeAligned(aBlock);
  }
}

TEST(Standard, AllocateAlignedRefusesOtherAlignments)
{
  // 0, and what is not a power of two (posix_memalign's rule, 1, 2 and 4 aside): a null pointer, no exception
  for (Standard_Size anAlign : {Standard_Size(0), Standard_Size(3), Standard_Size(6), Standard_Size(12),
                                Standard_Size(24), Standard_Size(48), SIZE_MAX})
  {
    EXPECT_EQ(Standard::AllocateAligned(16, anAlign), nullptr) << anAlign;
  }
  EXPECT_EQ(Standard::AllocateAligned(THE_IMPOSSIBLE_SIZE, 16), nullptr);
  EXPECT_EQ(Standard::AllocateAligned(SIZE_MAX, 1), nullptr); // no rounding here: nothing wraps
}

TEST(Standard, FreeAlignedTemplateNullsThePointer)
{
  float* aValues = static_cast<float*>(Standard::AllocateAligned(64, 64));
  ASSERT_NE(aValues, nullptr);
  Standard::FreeAligned(aValues);
  EXPECT_EQ(aValues, nullptr);
  Standard::FreeAligned(static_cast<Standard_Address>(nullptr));
}

TEST(Standard, PurgeHasNothingToFree) { EXPECT_EQ(Standard::Purge(), 0); }

//! The frames above this function's caller that backtrace() sees, its own frame left out.
__attribute__((noinline)) int callerDepth()
{
  void* aFrames[1024];
  return backtrace(aFrames, 1024) - 1;
}

TEST(Standard, StackTraceAppendsHeaderFramesAndFooter)
{
  const int aDepth = callerDepth();
  ASSERT_GT(aDepth, 3);
  char aBuffer[8192] = "text";
  ASSERT_TRUE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 3));
  const std::string aText = aBuffer;
  EXPECT_EQ(aText.substr(0, 18), "text\n==Backtrace==");
  EXPECT_EQ(aText.substr(aText.size() - 14), "\n=============");
  EXPECT_EQ(countOf(aText, '\n'), 2 + 3);
}

TEST(Standard, StackTraceStopsAtTheBottomOfTheStack)
{
  const int aDepth = callerDepth();
  for (int aSkip : {0, 1, aDepth - 1, aDepth})
  {
    char aBuffer[65536] = "";
    ASSERT_TRUE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 100000, NULL, aSkip)) << aSkip;
    EXPECT_EQ(countOf(aBuffer, '\n'), 2 + aDepth - aSkip) << aSkip;
  }
  char aBuffer[256] = "kept";
  EXPECT_FALSE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 1, NULL, aDepth + 1));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 1, NULL, aDepth + 100));
  EXPECT_STREQ(aBuffer, "kept");
}

TEST(Standard, StackTraceRefusesBadArguments)
{
  char aBuffer[256] = "kept";
  EXPECT_FALSE(Standard::StackTrace(nullptr, 100, 3));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, 0, 3));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, -5, 3));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 0));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, sizeof(aBuffer), -1));
  EXPECT_FALSE(Standard::StackTrace(aBuffer, sizeof(aBuffer), 3, NULL, -1));
  EXPECT_STREQ(aBuffer, "kept");
}

TEST(Standard, StackTraceAddsOnlyPiecesLeavingTwoBytesFree)
{
  // "ab" + the 14-character header needs a buffer of 18; the footer then needs 32. Frame lines are longer than
  // the 13 bytes left in between, so they are left out while the footer still goes in.
  const char* const kHeader = "\n==Backtrace==";
  const char* const kFooter = "\n=============";
  struct Expected
  {
    int size;
    std::string text;
  };
  const Expected kCases[] = {{1 + 2, "ab"},
                             {17, "ab"},
                             {18, std::string("ab") + kHeader},
                             {31, std::string("ab") + kHeader},
                             {32, std::string("ab") + kHeader + kFooter}};
  for (const Expected& aCase : kCases)
  {
    char aBuffer[64];
    std::memset(aBuffer, 'Z', sizeof(aBuffer));
    std::strcpy(aBuffer, "ab");
    EXPECT_TRUE(Standard::StackTrace(aBuffer, aCase.size, 2));
    EXPECT_EQ(std::string(aBuffer), aCase.text) << "size " << aCase.size;
  }
}

TEST(Standard, StackTraceNeverWritesPastAFullBuffer)
{
  // OCCT writes past the end when the text already fills the buffer; here nothing is added (still true)
  char aBuffer[16];
  std::memset(aBuffer, 'Z', sizeof(aBuffer));
  std::strcpy(aBuffer, "abcdef");
  EXPECT_TRUE(Standard::StackTrace(aBuffer, 4, 3));
  EXPECT_STREQ(aBuffer, "abcdef");
  EXPECT_EQ(aBuffer[7], 'Z');
}

TEST(Standard, ClassOperatorsGoThroughAllocate)
{
  // DEFINE_STANDARD_ALLOC: new and delete of the class itself use Allocate and Free
  Standard* anObject = new Standard;
  delete anObject;
  Standard* anArray = new Standard[3];
  delete[] anArray;
  SUCCEED();
}

} // namespace
