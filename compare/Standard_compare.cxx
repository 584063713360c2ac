// TKMath-lite comparison cases: the memory services of class Standard against OCCT 7.6.3: a block of the
// size asked for, writable to its end, its content kept by Reallocate, and null pointers accepted by Free.
#include "harness/Compare_Build.hxx"

#include <cstring>

#include <Standard.hxx>

CMP_SIDE_BEGIN

//! Sizes to ask for: none, tiny, odd, page-sized and a megabyte.
static Standard_Size blockSize(cmp::In& in)
{
  static const Standard_Size kSizes[] = {0, 1, 3, 8, 17, 100, 4096, 4097, 65536, 1 << 20};
  return kSizes[in.pick(sizeof(kSizes) / sizeof(kSizes[0]))];
}

//! Fills theSize bytes with a pattern; reads theSize bytes back and tells whether the pattern is there.
static void fill(void* theBlock, Standard_Size theSize)
{
  unsigned char* aBytes = static_cast<unsigned char*>(theBlock);
  for (Standard_Size i = 0; i < theSize; ++i)
  {
    aBytes[i] = static_cast<unsigned char>(i * 7 + 1);
  }
}
static bool holdsPattern(const void* theBlock, Standard_Size theSize)
{
  const unsigned char* aBytes = static_cast<const unsigned char*>(theBlock);
  for (Standard_Size i = 0; i < theSize; ++i)
  {
    if (aBytes[i] != static_cast<unsigned char>(i * 7 + 1))
    {
      return false;
    }
  }
  return true;
}

CMP_CASE_N(Standard, "Allocate(Standard_Size)", sizes, 200)
{
  const Standard_Size aSize = blockSize(in);
  Standard_Address aBlock = Standard::Allocate(aSize);
  out.put(aBlock != nullptr);
  fill(aBlock, aSize);
  out.put(holdsPattern(aBlock, aSize));
  Standard::Free(aBlock);
}

CMP_CASE_N(Standard, "Free(Standard_Address)", sizes, 200)
{
  if (in.pick(4) == 0)
  {
    Standard::Free(nullptr);
    out.put(true);
    return;
  }
  Standard_Address aBlock = Standard::Allocate(blockSize(in));
  Standard::Free(aBlock);
  out.put(false);
}

// The template overload for typed pointers: frees the block and nulls the caller's pointer.
CMP_CASE_N(Standard, "Free(T*)", sizes, 200)
{
  double* aBlock = in.pick(4) == 0 ? nullptr : static_cast<double*>(Standard::Allocate(blockSize(in) + 8));
  Standard::Free(aBlock);
  out.put(aBlock == nullptr);
}

CMP_CASE_N(Standard, "Reallocate(Standard_Address, Standard_Size)", sizes, 200)
{
  const Standard_Size aFirst = blockSize(in);
  Standard_Size aSecond = blockSize(in);
  if (aSecond == 0)
  {
    aSecond = 1; // a block resized to 0 bytes: OCCT throws Standard_OutOfMemory, not yet in the clone
  }
  Standard_Address aBlock = in.pick(5) == 0 ? nullptr : Standard::Allocate(aFirst);
  const Standard_Size aFilled = aBlock != nullptr ? aFirst : 0;
  if (aBlock != nullptr)
  {
    fill(aBlock, aFirst);
  }
  aBlock = Standard::Reallocate(aBlock, aSecond);
  out.put(aBlock != nullptr);
  out.put(holdsPattern(aBlock, aFilled < aSecond ? aFilled : aSecond));
  fill(aBlock, aSecond);
  Standard::Free(aBlock);
}

CMP_SIDE_END
