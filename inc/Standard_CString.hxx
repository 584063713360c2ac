// TKMath-lite: Standard_CString and the locale-independent number reader.
#ifndef TKMathLite_Standard_CString_hxx
#define TKMathLite_Standard_CString_hxx
#include "Standard_Macro.hxx"
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "Standard_Integer.hxx"
TKMATHLITE_NS_BEGIN
//! Reads a double as strtod does, but always in the C locale (decimal point '.'), whatever the
//! process locale. *theEnd is set past the last character used (to theStr when none was).
Standard_EXPORT double Strtod(const char* theStr, char** theEnd);
//! Atof with the same rules; 0 when nothing can be read.
Standard_EXPORT double Atof(const char* theStr);
TKMATHLITE_NS_END
#endif
