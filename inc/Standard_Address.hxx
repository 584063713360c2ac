// TKMath-lite: Standard_Address (declared with the other primitive typedefs) and its hash and equality.
#ifndef TKMathLite_Standard_Address_hxx
#define TKMathLite_Standard_Address_hxx

#include "Standard_Integer.hxx"

TKMATHLITE_NS_BEGIN

//! Hash of a pointer in 1..theUpperBound (theUpperBound positive): its bits read as two ints (the second 0 where a
//! pointer has 32 bits), XORed, then bounded as the int HashCode bounds a value.
inline Standard_Integer HashCode(const void* const thePointer, const Standard_Integer theUpperBound)
{
  Standard_Integer aHalves[2] = {0, 0};
  __builtin_memcpy(aHalves, &thePointer, sizeof(thePointer));
  return HashCode(aHalves[0] ^ aHalves[1], theUpperBound);
}

//! True for the same address.
inline Standard_Boolean IsEqual(const Standard_Address theOne, const Standard_Address theTwo)
{
  return theOne == theTwo;
}

TKMATHLITE_NS_END

#endif
