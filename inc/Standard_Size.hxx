// TKMath-lite: Standard_Size (declared with the other primitive typedefs) and its hash and equality.
#ifndef TKMathLite_Standard_Size_hxx
#define TKMathLite_Standard_Size_hxx

#include "Standard_Integer.hxx"

TKMATHLITE_NS_BEGIN

//! Hash of a Standard_Size in 1..theUpperBound (theUpperBound positive): the bits mixed by Thomas Wang's
//! 64-to-32-bit integer hash, the sign bit of the low 32 dropped, then bounded. A template taking
//! Standard_Size only, and only where it is not unsigned int (whose overload is in Standard_Integer.hxx).
template <typename TheSize>
typename TKMathLite_Traits::EnableIf<!TKMathLite_Traits::IsSame<Standard_Size, unsigned int>::value &&
                                         TKMathLite_Traits::IsSame<TheSize, Standard_Size>::value,
                                     Standard_Integer>::type
HashCode(const TheSize theValue, const Standard_Integer theUpperBound)
{
  Standard_Size aMixed = ~theValue + (theValue << 18);
  aMixed ^= (aMixed >> 31);
  aMixed *= 21;
  aMixed ^= (aMixed >> 11);
  aMixed += (aMixed << 6);
  aMixed ^= (aMixed >> 22);
  return IntegerHashCode(aMixed, IntegerLast(), theUpperBound);
}

//! Exact equality.
inline Standard_Boolean IsEqual(const Standard_Size theOne, const Standard_Size theTwo) { return theOne == theTwo; }

TKMATHLITE_NS_END

#endif
