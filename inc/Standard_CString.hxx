// TKMath-lite: Standard_CString helpers: hash and equality of C strings, and number reading and printing in
// the C locale whatever the process locale.
#ifndef TKMathLite_Standard_CString_hxx
#define TKMathLite_Standard_CString_hxx

#include "Standard_Macro.hxx"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "Standard_Integer.hxx"

TKMATHLITE_NS_BEGIN

//! Hash of the zero-terminated theString in 1..theUpperBound (theUpperBound positive): HashCodes of all its
//! characters, bounded as the int HashCode bounds a value.
Standard_EXPORT Standard_Integer HashCode(Standard_CString theString, Standard_Integer theUpperBound);

//! Unbounded hash of the first theLength characters of theString (a zero byte among them counts like any other;
//! none for a length below 1, giving 0): h = 33 h XOR c from h = 0, each char promoted to int, in 32 bits.
Standard_EXPORT Standard_Integer HashCodes(Standard_CString theString, Standard_Integer theLength);

//! Hash of the first theLength characters of theString in 1..theUpperBound (theUpperBound positive).
inline Standard_Integer HashCode(const Standard_CString theString, const Standard_Integer theLength,
                                 const Standard_Integer theUpperBound)
{
  return HashCode(HashCodes(theString, theLength), theUpperBound);
}

//! True for two zero-terminated strings with the same characters.
inline Standard_Boolean IsEqual(const Standard_CString theOne, const Standard_CString theTwo)
{
  return strcmp(theOne, theTwo) == 0;
}

//! Reads a double as strtod does, but always in the C locale (decimal point '.'), whatever the
//! process locale. *theEnd is set past the last character used (to theStr when none was).
Standard_EXPORT double Strtod(const char* theStr, char** theEnd);
//! Atof with the same rules; 0 when nothing can be read.
Standard_EXPORT double Atof(const char* theStr);

//! printf in the C locale (for this call, in this thread; LC_CTYPE included, so %ls of a character outside
//! ASCII fails with -1); returns what printf returns.
Standard_EXPORT int Printf(const char* theFormat, ...);
//! fprintf in the C locale, as Printf.
Standard_EXPORT int Fprintf(FILE* theFile, const char* theFormat, ...);
//! sprintf in the C locale, as Printf; the buffer must hold the whole text (nothing checks its size).
Standard_EXPORT int Sprintf(char* theBuffer, const char* theFormat, ...);
//! vsprintf in the C locale, as Printf; the buffer must hold the whole text (nothing checks its size).
Standard_EXPORT int Vsprintf(char* theBuffer, const char* theFormat, va_list theArgList);

TKMATHLITE_NS_END

#endif
