// TKMath-lite: the Standard package class.

#include "Standard.hxx"

#include <cstdlib>
#include <new>

TKMATHLITE_NS_BEGIN

Standard_Address Standard::Allocate(const Standard_Size theSize)
{
  void* aBlock = std::malloc(theSize == 0 ? 1 : theSize);
  if (aBlock == nullptr)
  {
    throw std::bad_alloc();
  }
  return aBlock;
}

void Standard::Free(const Standard_Address thePtr) { std::free(thePtr); }

Standard_Address Standard::Reallocate(const Standard_Address theStorage, const Standard_Size theNewSize)
{
  void* aBlock = std::realloc(theStorage, theNewSize == 0 ? 1 : theNewSize);
  if (aBlock == nullptr)
  {
    throw std::bad_alloc();
  }
  return aBlock;
}

TKMATHLITE_NS_END
