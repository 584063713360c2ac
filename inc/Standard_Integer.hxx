// TKMath-lite: Standard_Integer and its helpers.
#ifndef TKMathLite_Standard_Integer_hxx
#define TKMathLite_Standard_Integer_hxx

#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <type_traits>
#endif
#include "Standard_TypeDef.hxx"
#include "Standard_values.h"

TKMATHLITE_NS_BEGIN

//! The few type traits the hash templates below need, written here so that this header does not
//! pull in <type_traits> (it costs more to parse than all the gp headers together).
namespace TKMathLite_Traits
{
template <bool theCondition, typename TheType = void> struct EnableIf
{
};
template <typename TheType> struct EnableIf<true, TheType>
{
  typedef TheType type;
};

template <typename TheFirst, typename TheSecond> struct IsSame
{
  static const bool value = false;
};
template <typename TheType> struct IsSame<TheType, TheType>
{
  static const bool value = true;
};

template <typename TheType> struct RemoveCv
{
  typedef TheType type;
};
template <typename TheType> struct RemoveCv<const TheType>
{
  typedef TheType type;
};
template <typename TheType> struct RemoveCv<volatile TheType>
{
  typedef TheType type;
};
template <typename TheType> struct RemoveCv<const volatile TheType>
{
  typedef TheType type;
};

template <typename TheType> struct RemoveReference
{
  typedef TheType type;
};
template <typename TheType> struct RemoveReference<TheType&>
{
  typedef TheType type;
};
template <typename TheType> struct RemoveReference<TheType&&>
{
  typedef TheType type;
};

//! True for the types std::is_integral accepts, bool excluded (as OCCT's is_integer excludes it),
//! with or without const and volatile.
template <typename TheType> struct IsIntegerNoCv
{
  static const bool value = false;
};
#define TKMATHLITE_INTEGER_TYPE(theType)                                                                               \
  template <> struct IsIntegerNoCv<theType>                                                                            \
  {                                                                                                                    \
    static const bool value = true;                                                                                    \
  };
TKMATHLITE_INTEGER_TYPE(char)
TKMATHLITE_INTEGER_TYPE(signed char)
TKMATHLITE_INTEGER_TYPE(unsigned char)
TKMATHLITE_INTEGER_TYPE(wchar_t)
TKMATHLITE_INTEGER_TYPE(char16_t)
TKMATHLITE_INTEGER_TYPE(char32_t)
TKMATHLITE_INTEGER_TYPE(short)
TKMATHLITE_INTEGER_TYPE(unsigned short)
TKMATHLITE_INTEGER_TYPE(int)
TKMATHLITE_INTEGER_TYPE(unsigned int)
TKMATHLITE_INTEGER_TYPE(long)
TKMATHLITE_INTEGER_TYPE(unsigned long)
TKMATHLITE_INTEGER_TYPE(long long)
TKMATHLITE_INTEGER_TYPE(unsigned long long)
#if defined(__cpp_char8_t)
TKMATHLITE_INTEGER_TYPE(char8_t)
#endif
#if defined(__SIZEOF_INT128__) && !defined(__STRICT_ANSI__)
// GNU dialects (-std=gnu++NN) count the 128-bit integers as integral too.
TKMATHLITE_INTEGER_TYPE(__int128)
TKMATHLITE_INTEGER_TYPE(unsigned __int128)
#endif
#undef TKMATHLITE_INTEGER_TYPE

template <typename TheType> struct IsInteger
{
  static const bool value = IsIntegerNoCv<typename RemoveCv<TheType>::type>::value;
};
} // namespace TKMathLite_Traits

//! |theValue|; INT_MIN has no positive counterpart and overflows (undefined, in practice INT_MIN).
inline Standard_Integer Abs(const Standard_Integer theValue) { return theValue >= 0 ? theValue : -theValue; }
//! True for even values, negative ones included.
inline Standard_Boolean IsEven(const Standard_Integer theValue) { return theValue % 2 == 0; }
//! True for positive odd values only: the remainder of a negative odd value is -1, so IsOdd(-3) is false.
inline Standard_Boolean IsOdd(const Standard_Integer theValue) { return theValue % 2 == 1; }
//! The larger value; the first one on a tie.
inline Standard_Integer Max(const Standard_Integer theA, const Standard_Integer theB)
{
  return theA >= theB ? theA : theB;
}
//! The smaller value; the first one on a tie.
inline Standard_Integer Min(const Standard_Integer theA, const Standard_Integer theB)
{
  return theA <= theB ? theA : theB;
}
//! C's remainder: it takes the sign of theValue; a zero divisor is undefined (a trap on x86-64).
inline Standard_Integer Modulus(const Standard_Integer theValue, const Standard_Integer theDivisor)
{
  return theValue % theDivisor;
}
//! theValue * theValue, wrapping as int arithmetic does on overflow.
inline Standard_Integer Square(const Standard_Integer theValue) { return theValue * theValue; }
inline Standard_Integer IntegerFirst() { return INT_MIN; }
inline Standard_Integer IntegerLast() { return INT_MAX; }
//! Size of an int in bits.
inline Standard_Integer IntegerSize() { return BITS(Standard_Integer); }

//! Hash of any integer type but bool: the bits kept by theMask, modulo theUpperBound, plus 1, so in
//! 1..theUpperBound when the masked value is non-negative and theUpperBound positive. theMask takes
//! the type of theValue (it plays no part in deducing the template argument).
template <typename TheInteger>
typename TKMathLite_Traits::EnableIf<TKMathLite_Traits::IsInteger<TheInteger>::value, Standard_Integer>::type
IntegerHashCode(
    const TheInteger theValue,
    const typename TKMathLite_Traits::RemoveCv<typename TKMathLite_Traits::RemoveReference<TheInteger>::type>::type
        theMask,
    const Standard_Integer theUpperBound)
{
  return static_cast<Standard_Integer>((theValue & theMask) % theUpperBound + 1);
}

//! Hash of theValue with its sign bit dropped, in 1..theUpperBound for a positive theUpperBound.
inline Standard_Integer HashCode(const Standard_Integer theValue, const Standard_Integer theUpperBound)
{
  return IntegerHashCode(theValue, IntegerLast(), theUpperBound);
}

//! Exact equality.
inline Standard_Boolean IsEqual(const Standard_Integer theA, const Standard_Integer theB) { return theA == theB; }

//! Hash of the bits of theValue read as an int (so as the int overload does it).
inline Standard_Integer HashCode(const unsigned int theValue, const Standard_Integer theUpperBound)
{
  return HashCode(static_cast<Standard_Integer>(theValue), theUpperBound);
}

//! Hash of theValue with its sign bit dropped, the remainder taken in 64 bits.
inline Standard_Integer HashCode(const long long int theValue, const Standard_Integer theUpperBound)
{
  return IntegerHashCode(theValue, 0x7fffffffffffffffLL, theUpperBound);
}

//! Hash of a UTF-32 code unit with bit 31 dropped; only for Standard_Utf32Char itself, which is a type
//! of its own (char32_t), so that no other argument type is captured by this template.
template <typename TheUtf32Char>
typename TKMathLite_Traits::EnableIf<!TKMathLite_Traits::IsSame<Standard_Utf32Char, unsigned int>::value &&
                                         TKMathLite_Traits::IsSame<TheUtf32Char, Standard_Utf32Char>::value,
                                     Standard_Integer>::type
HashCode(const TheUtf32Char theValue, const Standard_Integer theUpperBound)
{
  return IntegerHashCode(theValue, IntegerLast(), theUpperBound);
}

//! Exact equality of two UTF-32 code units.
inline Standard_Boolean IsEqual(const Standard_Utf32Char theA, const Standard_Utf32Char theB) { return theA == theB; }

TKMATHLITE_NS_END

#endif
