// TKMath-lite comparison cases: the services of class Standard against OCCT 7.6.3: blocks of the size asked for
// (rounded to 4 bytes with wrap-around), cleared, writable to their end, their content kept by Reallocate,
// Standard_OutOfMemory where an allocation fails (0 bytes for Reallocate included); aligned blocks; Purge; and
// the stack trace text (its frames named by each side's own functions, so compared by their number).
#include "harness/Compare_Build.hxx"

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include <execinfo.h>

#include <Standard.hxx>
#include <Standard_OutOfMemory.hxx>

CMP_SIDE_BEGIN

//! Sizes to ask for: none, tiny, odd, page-sized and a megabyte.
CMP_BUILDER static Standard_Size blockSize(cmp::In& in)
{
  static const Standard_Size kSizes[] = {0, 1, 2, 3, 4, 5, 8, 17, 100, 4096, 4097, 65536, 1 << 20};
  return kSizes[in.pick(sizeof(kSizes) / sizeof(kSizes[0]))];
}

//! Sizes no allocator can give (beyond the address space, or wrapping to a tiny block when rounded up to 4),
//! or a size of blockSize.
CMP_BUILDER static Standard_Size hugeSize(cmp::In& in)
{
  static const Standard_Size kSizes[] = {SIZE_MAX,
                                         SIZE_MAX - 1,
                                         SIZE_MAX - 2,
                                         SIZE_MAX - 3,
                                         SIZE_MAX - 4,
                                         SIZE_MAX - 7,
                                         SIZE_MAX / 2,
                                         SIZE_MAX / 2 + 1,
                                         Standard_Size(1) << 62,
                                         (Standard_Size(1) << 62) + 3,
                                         Standard_Size(1) << 63};
  return in.pick(4) == 0 ? blockSize(in) : kSizes[in.pick(sizeof(kSizes) / sizeof(kSizes[0]))];
}

//! The bytes of a block one may use: theSize rounded up to 4 with wrap-around (0 for the wrapped sizes).
static Standard_Size usableSize(Standard_Size theSize) { return (theSize + 3) & ~Standard_Size(3); }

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
static bool allZero(const void* theBlock, Standard_Size theSize)
{
  const unsigned char* aBytes = static_cast<const unsigned char*>(theBlock);
  for (Standard_Size i = 0; i < theSize; ++i)
  {
    if (aBytes[i] != 0)
    {
      return false;
    }
  }
  return true;
}

//! Leaves freed blocks of theSize bytes full of a non-zero pattern behind, so that a block given without
//! clearing would show it.
static void dirtyHeap(Standard_Size theSize)
{
  for (int i = 0; i < 4; ++i)
  {
    void* aBlock = std::malloc(theSize == 0 ? 1 : theSize);
    if (aBlock == nullptr)
    {
      return;
    }
    std::memset(aBlock, 0xA5, theSize);
    std::free(aBlock);
  }
}

//! Allocates, emits what the block holds and frees it; an escaping Standard_OutOfMemory is the outcome,
//! with whether OCCT's Standard_ProgramError catches it emitted first.
static void allocateAndEmit(cmp::Out& out, const Standard_Size theSize)
{
  try
  {
    const Standard_Size aUsable = usableSize(theSize);
    dirtyHeap(aUsable);
    Standard_Address aBlock = Standard::Allocate(theSize);
    out.put(aBlock != nullptr);
    out.put(allZero(aBlock, aUsable));
    fill(aBlock, aUsable);
    out.put(holdsPattern(aBlock, aUsable));
    Standard::Free(aBlock);
  }
  catch (const Standard_ProgramError& theError)
  {
    out.text(exceptionName(typeid(theError)));
    throw;
  }
}

CMP_CASE_N(Standard, "Allocate(Standard_Size)", sizes, 200) { allocateAndEmit(out, blockSize(in)); }

// Sizes near SIZE_MAX and beyond the address space (a separate family: the fuzzer leaves it out, since
// libFuzzer and ASan stop at a request that large).
CMP_CASE_N(Standard, "Allocate(Standard_Size)", huge, 200) { allocateAndEmit(out, hugeSize(in)); }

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

CMP_CASE_N(Standard, "Free(T*)", template_nulls_pointer, 40)
{
  // the template overload frees through the typed pointer and nulls it; a pointer to const is taken too
  const Standard_Size aSize = blockSize(in);
  if (in.flag())
  {
    double* aValues = static_cast<double*>(Standard::Allocate(aSize));
    Standard::Free(aValues);
    out.put(aValues == nullptr);
  }
  else
  {
    const char* aText = static_cast<const char*>(Standard::Allocate(aSize));
    Standard::Free(aText);
    out.put(aText == nullptr);
  }
}

//! Reallocates a block of theFirst bytes (or a null one) to theSecond bytes and emits what it holds. When
//! Reallocate throws, the old block is gone for a new size rounding to 0 (realloc freed it) and still there
//! otherwise: it is freed here, the same way on both sides.
static void reallocateAndEmit(cmp::Out& out, const bool isNull, const Standard_Size theFirst,
                              const Standard_Size theSecond)
{
  Standard_Address aBlock = isNull ? nullptr : Standard::Allocate(theFirst);
  const Standard_Size aFilled = aBlock != nullptr ? usableSize(theFirst) : 0;
  fill(aBlock, aFilled);
  Standard_Address aResult = nullptr;
  try
  {
    aResult = Standard::Reallocate(aBlock, theSecond);
  }
  catch (const Standard_ProgramError& theError)
  {
    out.text(exceptionName(typeid(theError)));
    if (usableSize(theSecond) != 0)
    {
      Standard::Free(aBlock);
    }
    throw;
  }
  const Standard_Size aKept = aFilled < usableSize(theSecond) ? aFilled : usableSize(theSecond);
  out.put(aResult != nullptr);
  out.put(holdsPattern(aResult, aKept));
  fill(aResult, usableSize(theSecond));
  Standard::Free(aResult);
}

CMP_CASE_N(Standard, "Reallocate(Standard_Address, Standard_Size)", sizes, 400)
{
  const Standard_Size aFirst = blockSize(in);
  const Standard_Size aSecond = blockSize(in);
  reallocateAndEmit(out, in.pick(5) == 0, aFirst, aSecond);
}

CMP_CASE_N(Standard, "Reallocate(Standard_Address, Standard_Size)", huge, 200)
{
  const Standard_Size aFirst = blockSize(in);
  const Standard_Size aSecond = hugeSize(in);
  reallocateAndEmit(out, in.pick(5) == 0, aFirst, aSecond);
}

// ---------------------------------------------------------------- aligned blocks

//! Alignments: every power of two up to a megabyte, 0, and values that are not a power of two times the size
//! of a pointer (3, 6, 12, 24, 48, 96, SIZE_MAX).
CMP_BUILDER static Standard_Size alignment(cmp::In& in)
{
  static const Standard_Size kOdd[] = {0, 3, 6, 12, 24, 48, 96, SIZE_MAX};
  if (in.pick(3) == 0)
  {
    return kOdd[in.pick(sizeof(kOdd) / sizeof(kOdd[0]))];
  }
  return Standard_Size(1) << in.pick(21);
}

//! Allocates an aligned block, emits whether there is one and whether it sits at a multiple of theAlign, writes
//! all of it and frees it.
static void allocateAlignedAndEmit(cmp::Out& out, const Standard_Size theSize, const Standard_Size theAlign)
{
  Standard_Address aBlock = Standard::AllocateAligned(theSize, theAlign);
  out.put(aBlock != nullptr);
  if (aBlock != nullptr)
  {
    out.put(theAlign == 0 || reinterpret_cast<std::uintptr_t>(aBlock) % theAlign == 0);
    fill(aBlock, theSize);
    out.put(holdsPattern(aBlock, theSize));
  }
  Standard::FreeAligned(aBlock);
}

CMP_CASE_N(Standard, "AllocateAligned(Standard_Size, Standard_Size)", sizes, 400)
{
  const Standard_Size aSize = blockSize(in);
  allocateAlignedAndEmit(out, aSize, alignment(in));
}

CMP_CASE_N(Standard, "AllocateAligned(Standard_Size, Standard_Size)", huge, 100)
{
  const Standard_Size aSize = hugeSize(in);
  const Standard_Size anAlign = in.flag() ? 1 : Standard_Size(1) << in.pick(13);
  allocateAlignedAndEmit(out, aSize, anAlign);
}

CMP_CASE_N(Standard, "FreeAligned(Standard_Address)", sizes, 100)
{
  switch (in.pick(3))
  {
  case 0:
    Standard::FreeAligned(nullptr);
    out.put(0);
    break;
  case 1:
  {
    Standard_Address aBlock = Standard::AllocateAligned(blockSize(in), 64);
    Standard::FreeAligned(aBlock);
    out.put(1);
    break;
  }
  default:
  {
    // the template overload nulls the typed pointer
    double* aValues = static_cast<double*>(Standard::AllocateAligned(blockSize(in), 32));
    Standard::FreeAligned(aValues);
    out.put(aValues == nullptr);
    break;
  }
  }
}

// The template overload for typed pointers: frees the aligned block (or nothing) and nulls the caller's pointer.
CMP_CASE_N(Standard, "FreeAligned(T*)", sizes, 100)
{
  double* aValues =
      in.pick(4) == 0 ? nullptr : static_cast<double*>(Standard::AllocateAligned(blockSize(in), alignment(in)));
  Standard::FreeAligned(aValues);
  out.put(aValues == nullptr);
}

CMP_CASE_N(Standard, "Purge()", constant, 4)
{
  // the raw allocator keeps no free list: nothing to purge, 0 on both sides
  if (in.flag())
  {
    Standard::Free(Standard::Allocate(blockSize(in)));
  }
  out.put(Standard::Purge());
}

// ---------------------------------------------------------------- stack trace

//! The frames of the caller's stack that StackTrace reports at most: those backtrace() sees from the case body
//! (the case body first). StackTrace, called from the same body, sees the same ones above its own frame.
__attribute__((noinline)) static int framesOfThisCase()
{
  void* aFrames[1024];
  return backtrace(aFrames, 1024) - 1; // this helper's own frame left out
}

//! The count of '\n' in theText, and whether it has the header and the footer line.
static void emitTraceShape(cmp::Out& out, const std::string& theText)
{
  int aLines = 0;
  for (char aChar : theText)
  {
    aLines += aChar == '\n' ? 1 : 0;
  }
  out.put(aLines);
  out.put(theText.find("\n==Backtrace==") != std::string::npos);
  out.put(theText.find("\n=============") != std::string::npos);
}

CMP_CASE_N(Standard, "StackTrace(char*, int, int, void*, int)", frames, 300)
{
  // Frame lines name each side's own functions, so their text differs; their number, the text before them
  // and the header and footer lines must agree. Skips stay well inside the stack: the depth seen from here
  // depends on the build's inlining, and OCCT hands backtrace_symbols a negative count for a skip past it.
  const int aDepth = framesOfThisCase();
  static const char* const kPrefixes[] = {"", "START", "a message\nwith two lines"};
  const std::string aPrefix = kPrefixes[in.pick(3)];
  static const int kTraces[] = {1, 2, 3, 5, 1000, 0, -1};
  int aTraces = kTraces[in.pick(7)];
  if (aTraces == 1000)
  {
    aTraces = aDepth + in.pick(3) - 1; // at the depth of the stack and around it
  }
  const int aSkips[] = {0, 1, 2, -1};
  const int aSkip = aSkips[in.pick(4)];
  char aBuffer[8192];
  std::memcpy(aBuffer, aPrefix.c_str(), aPrefix.size() + 1);
  const bool isDone = Standard::StackTrace(aBuffer, static_cast<int>(sizeof(aBuffer)), aTraces, NULL, aSkip);
  out.put(isDone);
  const std::string aText = aBuffer;
  out.text(aText.substr(0, aPrefix.size()));
  emitTraceShape(out, aText.substr(aPrefix.size()));
  if (isDone)
  {
    // the header, then the frames, then the footer
    out.put(aText.rfind("\n=============") == aText.size() - 14);
  }
}

CMP_CASE_N(Standard, "StackTrace(char*, int, int, void*, int)", small_buffer, 300)
{
  // Buffers too small for any frame line (which holds at least a module and an address): which of the header
  // and the footer fit, to the byte. A size at or below the text already there is left out: OCCT then writes
  // past the buffer's end, the clone appends nothing.
  static const char* const kPrefixes[] = {"", "START", "0123456789abcdef"};
  const std::string aPrefix = kPrefixes[in.pick(3)];
  const int aLength = static_cast<int>(aPrefix.size());
  int aSize = aLength + 1 + in.pick(31);
  switch (in.pick(6))
  {
  case 0:
    aSize = 0;
    break;
  case 1:
    aSize = -1 - in.pick(100);
    break;
  case 2:
    aSize = INT_MIN;
    break;
  default:
    break;
  }
  char aBuffer[256];
  std::memset(aBuffer, 'Z', sizeof(aBuffer));
  std::memcpy(aBuffer, aPrefix.c_str(), aPrefix.size() + 1);
  out.put(Standard::StackTrace(aBuffer, aSize, 1 + in.pick(3), NULL, in.pick(2)));
  out.text(aBuffer);
  out.put(aBuffer[std::strlen(aBuffer) + 1] == 'Z'); // nothing written past the text's terminating zero
}

CMP_CASE_N(Standard, "StackTrace(char*, int, int, void*, int)", null_buffer, 8)
{
  out.put(Standard::StackTrace(nullptr, 1 + in.pick(100), 1 + in.pick(3)));
}

CMP_SIDE_END
