// TKMath-lite: C-string hashing, and number reading and printing in the C locale.

#include "Standard_CString.hxx"

#include <clocale>
#include <cstdlib>
#include <locale.h>

TKMATHLITE_NS_BEGIN

namespace
{
//! The C locale, made once and kept for the life of the process.
locale_t cLocale()
{
  static const locale_t aLocale = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(0));
  return aLocale;
}

//! Makes the C locale the calling thread's locale while it lives, then gives the thread back the locale it had
//! (its own, or the process's): other threads and the process locale are never touched.
class CLocaleScope
{
public:
  CLocaleScope() : myPrevious(uselocale(cLocale())) {}
  ~CLocaleScope() { uselocale(myPrevious); }
  CLocaleScope(const CLocaleScope&) = delete;
  CLocaleScope& operator=(const CLocaleScope&) = delete;

private:
  locale_t myPrevious;
};

//! The multiplier of the string hash (Bernstein's "times 33"), found from OCCT's outputs.
const unsigned int THE_HASH_MULTIPLIER = 33u;

//! One step of the string hash: the character as a char promoted to int (sign-extended where char is signed),
//! in unsigned arithmetic so that the wrap-around is defined.
inline unsigned int hashStep(const unsigned int theHash, const char theChar)
{
  return (theHash * THE_HASH_MULTIPLIER) ^ static_cast<unsigned int>(static_cast<int>(theChar));
}
} // namespace

Standard_Integer HashCodes(const Standard_CString theString, const Standard_Integer theLength)
{
  unsigned int aHash = 0u;
  for (Standard_Integer i = 0; i < theLength; ++i)
  {
    aHash = hashStep(aHash, theString[i]);
  }
  return static_cast<Standard_Integer>(aHash);
}

Standard_Integer HashCode(const Standard_CString theString, const Standard_Integer theUpperBound)
{
  // up to the terminating zero (any length), as HashCodes of strlen(theString) characters
  unsigned int aHash = 0u;
  for (const char* aChar = theString; *aChar != '\0'; ++aChar)
  {
    aHash = hashStep(aHash, *aChar);
  }
  return HashCode(static_cast<Standard_Integer>(aHash), theUpperBound);
}

double Strtod(const char* theStr, char** theEnd) { return strtod_l(theStr, theEnd, cLocale()); }

double Atof(const char* theStr) { return Strtod(theStr, nullptr); }

int Printf(const char* theFormat, ...)
{
  va_list anArgs;
  va_start(anArgs, theFormat);
  int aResult = 0;
  {
    const CLocaleScope aScope;
    aResult = vprintf(theFormat, anArgs);
  }
  va_end(anArgs);
  return aResult;
}

int Fprintf(FILE* theFile, const char* theFormat, ...)
{
  va_list anArgs;
  va_start(anArgs, theFormat);
  int aResult = 0;
  {
    const CLocaleScope aScope;
    aResult = vfprintf(theFile, theFormat, anArgs);
  }
  va_end(anArgs);
  return aResult;
}

int Sprintf(char* theBuffer, const char* theFormat, ...)
{
  va_list anArgs;
  va_start(anArgs, theFormat);
  int aResult = 0;
  {
    const CLocaleScope aScope;
    aResult = vsprintf(theBuffer, theFormat, anArgs);
  }
  va_end(anArgs);
  return aResult;
}

int Vsprintf(char* theBuffer, const char* theFormat, va_list theArgList)
{
  const CLocaleScope aScope;
  return vsprintf(theBuffer, theFormat, theArgList);
}

TKMATHLITE_NS_END
