// TKMath-lite: Standard_Character, declared with the other primitive typedefs.
#ifndef TKMathLite_Standard_Character_hxx
#define TKMathLite_Standard_Character_hxx
#include "Standard_TypeDef.hxx"
#include <string.h>
#include <cctype>
#endif
