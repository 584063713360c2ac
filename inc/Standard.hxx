// TKMath-lite: the Standard package class (memory) and the primitive headers.
#ifndef TKMathLite_Standard_hxx
#define TKMathLite_Standard_hxx

#include "Standard_DefineAlloc.hxx"
#include "Standard_Address.hxx"
#include "Standard_Size.hxx"
#include "Standard_Integer.hxx"
#include "Standard_Transient.hxx"

TKMATHLITE_NS_BEGIN

//! Memory services used by DEFINE_STANDARD_ALLOC (the C library's allocator underneath), and the stack trace text.
class Standard
{
public:
  DEFINE_STANDARD_ALLOC

  //! A cleared block of theSize bytes rounded up to a multiple of 4 (wrapping: SIZE_MAX - 2 and above give a
  //! minimal block); throws Standard_OutOfMemory when there is no memory for it.
  Standard_EXPORT static Standard_Address Allocate(const Standard_Size theSize);
  //! Frees memory from Allocate or Reallocate; a null pointer is ignored.
  Standard_EXPORT static void Free(const Standard_Address thePtr);
  //! Frees and nulls the pointer.
  template <typename T> static inline void Free(T*& thePtr)
  {
    Free((void*)thePtr);
    thePtr = 0;
  }
  //! Resizes a block (a null one: a new block), keeping its content; the size is rounded as in Allocate. Throws
  //! Standard_OutOfMemory when it fails, also for a new size of 0, which frees the block first.
  Standard_EXPORT static Standard_Address Reallocate(const Standard_Address theStorage, const Standard_Size theNewSize);
  //! An uncleared block of theSize bytes at a multiple of theAlign (1, 2, 4 or a power of two times the size of a
  //! pointer); a null pointer for any other alignment or when there is no memory.
  Standard_EXPORT static Standard_Address AllocateAligned(const Standard_Size theSize, const Standard_Size theAlign);
  //! Frees memory from AllocateAligned; a null pointer is ignored.
  Standard_EXPORT static void FreeAligned(const Standard_Address thePtrAligned);
  //! Frees and nulls the pointer.
  template <typename T> static inline void FreeAligned(T*& thePtrAligned)
  {
    FreeAligned((void*)thePtrAligned);
    thePtrAligned = 0;
  }
  //! Releases memory kept aside for reuse; there is none here, so it returns 0 (nothing freed).
  Standard_EXPORT static Standard_Integer Purge();
  //! Appends to the text in theBuffer "\n==Backtrace==", one line per frame of the caller's stack (at most
  //! theNbTraces, after skipping theNbTopSkip) and "\n============="; each piece only if it leaves two bytes of
  //! theBufferSize free. False for a null buffer, a size or count below 1, or a skip beyond the stack.
  Standard_EXPORT static Standard_Boolean StackTrace(char* theBuffer, const int theBufferSize, const int theNbTraces,
                                                     void* theContext = NULL, const int theNbTopSkip = 0);
};

TKMATHLITE_NS_END

#endif
