// TKMath-lite: the primitive typedefs of the Standard layer.
#ifndef TKMathLite_Standard_TypeDef_hxx
#define TKMathLite_Standard_TypeDef_hxx

#include <cstddef>
#include <ctime>
#include <stdint.h>
#ifndef __STDC_FORMAT_MACROS
#define __STDC_FORMAT_MACROS
#endif
#include <inttypes.h>

#include "Standard_Macro.hxx"

#define Standard_False false
#define Standard_True true

TKMATHLITE_NS_BEGIN

// Numbers and truth values.
typedef bool Standard_Boolean;
typedef int Standard_Integer;
typedef float Standard_ShortReal;
typedef double Standard_Real;

// Memory and time.
typedef unsigned char Standard_Byte;
typedef void* Standard_Address;
typedef size_t Standard_Size;
typedef time_t Standard_Time;

// Characters, narrow then wide, and the two string pointers built on them.
typedef char Standard_Character;
typedef char Standard_Utf8Char;
typedef unsigned char Standard_Utf8UChar;
typedef char16_t Standard_ExtCharacter;
typedef char16_t Standard_Utf16Char;
typedef char32_t Standard_Utf32Char;
typedef wchar_t Standard_WideChar;
typedef const Standard_Character* Standard_CString;
typedef const Standard_ExtCharacter* Standard_ExtString;

TKMATHLITE_NS_END

#endif
