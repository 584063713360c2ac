// TKMath-lite: the Standard package class: memory blocks and the stack trace text.

#include "Standard.hxx"

#include "Standard_OutOfMemory.hxx"

#include <execinfo.h>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

TKMATHLITE_NS_BEGIN

namespace
{
//! Every request is rounded up to a multiple of this many bytes, in size_t arithmetic as OCCT does: the three
//! sizes just below SIZE_MAX wrap to 0 and so get a minimal block instead of a failure.
const Standard_Size THE_SIZE_GRANULE = 4;

Standard_Size roundedSize(const Standard_Size theSize)
{
  return (theSize + (THE_SIZE_GRANULE - 1)) & ~(THE_SIZE_GRANULE - 1);
}

//! Frames asked from backtrace() in the first attempt; the buffer doubles while the stack fills it.
const int THE_FIRST_FRAME_BATCH = 64;

//! The lines StackTrace puts around the frames.
const char THE_TRACE_HEADER[] = "\n==Backtrace==";
const char THE_TRACE_FOOTER[] = "\n=============";

//! Appends thePiece to the text of theLength characters in theBuffer when the result leaves two bytes of
//! theBufferSize free (OCCT's rule); a piece that does not fit is left out, and later ones may still fit.
void appendIfRoom(char* theBuffer, size_t& theLength, const size_t theBufferSize, const std::string& thePiece)
{
  if (theLength + thePiece.size() + 2 > theBufferSize)
  {
    return;
  }
  std::memcpy(theBuffer + theLength, thePiece.c_str(), thePiece.size() + 1);
  theLength += thePiece.size();
}
} // namespace

Standard_Address Standard::Allocate(const Standard_Size theSize)
{
  // Cleared memory, as OCCT gives by default (MMGT_CLEAR=1); the environment is not read.
  void* aBlock = std::calloc(roundedSize(theSize), 1);
  if (aBlock == nullptr)
  {
    throw Standard_OutOfMemory("Standard::Allocate(): no memory for the block");
  }
  return aBlock;
}

void Standard::Free(const Standard_Address thePtr) { std::free(thePtr); }

Standard_Address Standard::Reallocate(const Standard_Address theStorage, const Standard_Size theNewSize)
{
  // realloc to 0 bytes frees the block and gives a null pointer, so that too ends in Standard_OutOfMemory
  // (with the block gone), as in OCCT. Bytes past the old size are not cleared.
  void* aBlock = std::realloc(theStorage, roundedSize(theNewSize));
  if (aBlock == nullptr)
  {
    throw Standard_OutOfMemory("Standard::Reallocate(): no memory for the block");
  }
  return aBlock;
}

Standard_Address Standard::AllocateAligned(const Standard_Size theSize, const Standard_Size theAlign)
{
  // OCCT's GCC build: alignment 1 is a plain malloc, 2 and 4 are raised to the alignment of a pointer, and the
  // rest goes to posix_memalign, which refuses 0 and what is not a power of two times a pointer's size.
  // Failures give a null pointer, not an exception; the memory is not cleared.
  if (theAlign == 1)
  {
    return std::malloc(theSize);
  }
  const Standard_Size anAlign = (theAlign == 2 || theAlign == 4) ? sizeof(void*) : theAlign;
  void* aBlock = nullptr;
  return posix_memalign(&aBlock, anAlign, theSize) == 0 ? aBlock : nullptr;
}

void Standard::FreeAligned(const Standard_Address thePtrAligned) { std::free(thePtrAligned); }

Standard_Integer Standard::Purge()
{
  // Blocks go straight back to the C library: no free list to purge.
  return 0;
}

// Not inlined: its own frame is the first one backtrace() reports, and it is dropped by position.
__attribute__((noinline)) Standard_Boolean Standard::StackTrace(char* theBuffer, const int theBufferSize,
                                                                const int theNbTraces, void* theContext,
                                                                const int theNbTopSkip)
{
  (void)theContext; // a Windows frame context in OCCT; nothing to use here
  if (theBuffer == nullptr || theBufferSize <= 0 || theNbTraces <= 0 || theNbTopSkip < 0)
  {
    return Standard_False;
  }

  // Frames wanted: this function's own, the skipped ones, the traces. Grown in steps so that a huge
  // theNbTraces costs only what the stack holds.
  const long long aWanted = 1LL + theNbTopSkip + theNbTraces;
  std::vector<void*> aFrames;
  int aCount = 0;
  for (long long aCapacity = THE_FIRST_FRAME_BATCH < aWanted ? THE_FIRST_FRAME_BATCH : aWanted;;)
  {
    aFrames.resize(static_cast<size_t>(aCapacity));
    aCount = backtrace(aFrames.data(), static_cast<int>(aCapacity));
    if (aCount < aCapacity || aCapacity == aWanted)
    {
      break;
    }
    aCapacity = 2 * aCapacity < aWanted ? 2 * aCapacity : aWanted;
  }
  const int aCallerFrames = aCount - 1; // this function's frame left out
  if (theNbTopSkip > aCallerFrames)
  {
    return Standard_False;
  }
  char** aSymbols = backtrace_symbols(aFrames.data(), aCount);
  if (aSymbols == nullptr)
  {
    return Standard_False;
  }

  // A text already filling the buffer: OCCT then writes past the buffer's end; here nothing is added.
  const size_t aBufferSize = static_cast<size_t>(theBufferSize);
  size_t aLength = strnlen(theBuffer, aBufferSize);
  if (aLength < aBufferSize)
  {
    appendIfRoom(theBuffer, aLength, aBufferSize, THE_TRACE_HEADER);
    const long long anEnd = static_cast<long long>(theNbTopSkip) + theNbTraces;
    const int aLast = anEnd < aCallerFrames ? static_cast<int>(anEnd) : aCallerFrames;
    for (int aFrame = theNbTopSkip; aFrame < aLast; ++aFrame)
    {
      appendIfRoom(theBuffer, aLength, aBufferSize, std::string("\n") + aSymbols[aFrame + 1]);
    }
    appendIfRoom(theBuffer, aLength, aBufferSize, THE_TRACE_FOOTER);
  }
  std::free(aSymbols);
  return Standard_True;
}

TKMATHLITE_NS_END
