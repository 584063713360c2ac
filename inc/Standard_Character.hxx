// TKMath-lite: Standard_Character (declared with the other primitive typedefs) and its helpers.
#ifndef TKMathLite_Standard_Character_hxx
#define TKMathLite_Standard_Character_hxx

#include "Standard_TypeDef.hxx"

#include <string.h>
#include <cctype>

TKMATHLITE_NS_BEGIN

// The classifications take the character as an unsigned char, so that bytes above 127 reach the <cctype>
// functions as 128..255 (a negative int there is undefined). They follow the C library's current locale.

//! Exact equality.
inline Standard_Boolean IsEqual(const Standard_Character theOne, const Standard_Character theTwo)
{
  return theOne == theTwo;
}

//! A letter (isalpha).
inline Standard_Boolean IsAlphabetic(const Standard_Character theChar)
{
  return std::isalpha(static_cast<unsigned char>(theChar)) != 0;
}

//! A decimal digit (isdigit).
inline Standard_Boolean IsDigit(const Standard_Character theChar)
{
  return std::isdigit(static_cast<unsigned char>(theChar)) != 0;
}

//! A hexadecimal digit, either case (isxdigit).
inline Standard_Boolean IsXDigit(const Standard_Character theChar)
{
  return std::isxdigit(static_cast<unsigned char>(theChar)) != 0;
}

//! A letter or a decimal digit.
inline Standard_Boolean IsAlphanumeric(const Standard_Character theChar)
{
  return (IsAlphabetic(theChar) || IsDigit(theChar));
}

//! A control character (iscntrl).
inline Standard_Boolean IsControl(const Standard_Character theChar)
{
  return std::iscntrl(static_cast<unsigned char>(theChar)) != 0;
}

//! A printable character other than the space (isgraph).
inline Standard_Boolean IsGraphic(const Standard_Character theChar)
{
  return std::isgraph(static_cast<unsigned char>(theChar)) != 0;
}

//! A lowercase letter (islower).
inline Standard_Boolean IsLowerCase(const Standard_Character theChar)
{
  return std::islower(static_cast<unsigned char>(theChar)) != 0;
}

//! A printable character, the space included (isprint).
inline Standard_Boolean IsPrintable(const Standard_Character theChar)
{
  return std::isprint(static_cast<unsigned char>(theChar)) != 0;
}

//! A graphic character that is neither a letter nor a digit.
inline Standard_Boolean IsPunctuation(const Standard_Character theChar)
{
  return (IsGraphic(theChar) && !IsAlphanumeric(theChar));
}

//! A white-space character (isspace).
inline Standard_Boolean IsSpace(const Standard_Character theChar)
{
  return std::isspace(static_cast<unsigned char>(theChar)) != 0;
}

//! An uppercase letter (isupper).
inline Standard_Boolean IsUpperCase(const Standard_Character theChar)
{
  return std::isupper(static_cast<unsigned char>(theChar)) != 0;
}

//! The lowercase form of a letter (tolower); any other character unchanged.
inline Standard_Character LowerCase(const Standard_Character theChar)
{
  return static_cast<Standard_Character>(static_cast<unsigned char>(std::tolower(static_cast<unsigned char>(theChar))));
}

//! The uppercase form of a letter (toupper); any other character unchanged.
inline Standard_Character UpperCase(const Standard_Character theChar)
{
  return static_cast<Standard_Character>(static_cast<unsigned char>(std::toupper(static_cast<unsigned char>(theChar))));
}

TKMATHLITE_NS_END

#endif
