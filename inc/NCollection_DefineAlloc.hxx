// TKMath-lite: NCollection_DefineAlloc. OCCT's header defines DEFINE_NCOLLECTION_ALLOC, the class operators new
// and delete that take an NCollection_BaseAllocator handle; allocators and handles are not part of this library,
// so the macro is not defined here (a class that uses it does not compile against TKMath-lite).
#ifndef TKMathLite_NCollection_DefineAlloc_hxx
#define TKMathLite_NCollection_DefineAlloc_hxx

// What OCCT's allocator header (not part of this library) brings along.
#include "Standard.hxx"
#include "Standard_DefineAlloc.hxx"
#include "Standard_Transient.hxx"
#include "Standard_Stream.hxx"
#include "Standard_OStream.hxx"
#include "Standard_Real.hxx"
#include "Standard_Integer.hxx"
#include "Standard_CString.hxx"
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <type_traits>
#include <typeinfo>
#if defined(__GNUC__) && ((__GNUC__ == 4 && __GNUC_MINOR__ >= 7) || (__GNUC__ > 4))
#include <tr2/type_traits>
#include <tuple>
#endif
#endif

#endif
