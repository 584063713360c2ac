// TKMath-lite: the Standard package class (memory) and the primitive headers.
#ifndef TKMathLite_Standard_hxx
#define TKMathLite_Standard_hxx

#include "Standard_DefineAlloc.hxx"
#include "Standard_Address.hxx"
#include "Standard_Size.hxx"
#include "Standard_Integer.hxx"
#include "Standard_Transient.hxx"

TKMATHLITE_NS_BEGIN

//! Memory services used by DEFINE_STANDARD_ALLOC: plain malloc and free underneath.
class Standard
{
public:
  //! Allocates theSize bytes (at least one), throws std::bad_alloc when memory is exhausted.
  Standard_EXPORT static Standard_Address Allocate(const Standard_Size theSize);
  //! Frees memory from Allocate; a null pointer is ignored.
  Standard_EXPORT static void Free(const Standard_Address thePtr);
  //! Frees and nulls the pointer.
  template <typename T> static inline void Free(T*& thePtr)
  {
    Free(static_cast<void*>(thePtr));
    thePtr = 0;
  }
  //! Resizes a block from Allocate, keeping its content.
  Standard_EXPORT static Standard_Address Reallocate(const Standard_Address theStorage, const Standard_Size theNewSize);
};

TKMATHLITE_NS_END

#endif
