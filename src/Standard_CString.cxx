// TKMath-lite: locale-independent number reading.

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
} // namespace

double Strtod(const char* theStr, char** theEnd) { return strtod_l(theStr, theEnd, cLocale()); }

double Atof(const char* theStr) { return Strtod(theStr, nullptr); }

TKMATHLITE_NS_END
