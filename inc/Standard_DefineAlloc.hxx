// TKMath-lite: DEFINE_STANDARD_ALLOC, the class-level allocation operators of OCCT's value types.
#ifndef TKMathLite_Standard_DefineAlloc_hxx
#define TKMathLite_Standard_DefineAlloc_hxx

#include <stddef.h>

//! Routes array allocations of the class through Standard::Allocate and Standard::Free.
#define DEFINE_STANDARD_ALLOC_ARRAY                                                                                    \
  void* operator new[](size_t theSize) { return Standard::Allocate(theSize); }                                         \
  void operator delete[](void* theAddress) { Standard::Free(theAddress); }

//! Placement new and its matching delete, so that the class operators above do not hide them.
#define DEFINE_STANDARD_ALLOC_PLACEMENT                                                                                \
  void* operator new(size_t, void* theAddress) { return theAddress; }                                                  \
  void operator delete(void*, void*) {}

//! Routes allocations of the class through Standard::Allocate and Standard::Free.
#define DEFINE_STANDARD_ALLOC                                                                                          \
  void* operator new(size_t theSize) { return Standard::Allocate(theSize); }                                           \
  void operator delete(void* theAddress) { Standard::Free(theAddress); }                                               \
  DEFINE_STANDARD_ALLOC_ARRAY                                                                                          \
  DEFINE_STANDARD_ALLOC_PLACEMENT

#endif
