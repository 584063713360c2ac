// TKMath-lite comparison cases: the C-string helpers of Standard_CString.hxx against OCCT 7.6.3: the string hashes
// (random bytes, high bytes and embedded zeros, every length and bound), IsEqual, and the C-locale number reading
// and printing, run in the C locale, in a locale with ',' as decimal separator (the process's or this thread's
// own) and in C.UTF-8.
#include "harness/Compare_Build.hxx"

#include <climits>
#include <clocale>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <locale.h>

#include <Standard_CString.hxx>

#if !defined(TKML_COMMA_LOCALE_NAME)
#define TKML_COMMA_LOCALE_NAME ""
#define TKML_COMMA_LOCALE_DIR ""
#endif

CMP_SIDE_BEGIN

//! A text to read a number from: numbers in every notation, with spaces, signs, junk after them, and
//! texts that hold no number at all.
CMP_BUILDER static std::string numberText(cmp::In& in)
{
  static const char* const kFixed[] = {"",
                                       " ",
                                       "1",
                                       "-0",
                                       "+.5",
                                       "1e400",
                                       "-1e-400",
                                       "inf",
                                       "-Infinity",
                                       "nan",
                                       "nan(123)",
                                       "0x1p-3",
                                       "0X1.8P+1",
                                       "1,5",
                                       "1.5e",
                                       "1e+",
                                       ".",
                                       "-",
                                       "  \t42abc",
                                       "0x",
                                       "00012",
                                       "1e-320",
                                       "4.9406564584124654e-324",
                                       "1.7976931348623157e308",
                                       "2.2250738585072011e-308"};
  char aBuffer[64];
  switch (in.pick(4))
  {
  case 0:
    return kFixed[in.pick(sizeof(kFixed) / sizeof(kFixed[0]))];
  case 1:
    std::snprintf(aBuffer, sizeof(aBuffer), "%.17g", in.real());
    return aBuffer;
  case 2:
    std::snprintf(aBuffer, sizeof(aBuffer), "%a", in.real());
    return aBuffer;
  default:
    std::snprintf(aBuffer, sizeof(aBuffer), " %.6e;tail", in.ordinary());
    return aBuffer;
  }
}

// ---------------------------------------------------------------- locales

//! The locale a case runs in: 0 the C locale, 1 the comma locale for the process (setlocale), 2 the comma
//! locale for this thread only (uselocale), 3 C.UTF-8 for the process. Put back when the object goes.
//! A locale the machine does not have leaves the C locale in place; the decimal point in effect is emitted,
//! so both sides agree on where they ran.
class CaseLocale
{
public:
  CaseLocale(cmp::Out& out, const int theMode) : myThreadLocale(static_cast<locale_t>(0)), myPrevious(nullptr)
  {
    const char* aCurrent = std::setlocale(LC_ALL, nullptr);
    mySaved = aCurrent != nullptr ? aCurrent : "C";
    const char* aLocPath = std::getenv("LOCPATH");
    const bool hadLocPath = aLocPath != nullptr;
    const std::string aSavedLocPath = hadLocPath ? aLocPath : "";
    if (TKML_COMMA_LOCALE_DIR[0] != '\0')
    {
      setenv("LOCPATH", TKML_COMMA_LOCALE_DIR, 1); // where the build compiled the comma locale
    }
    switch (theMode)
    {
    case 1:
      if (TKML_COMMA_LOCALE_NAME[0] != '\0')
      {
        std::setlocale(LC_ALL, TKML_COMMA_LOCALE_NAME);
      }
      break;
    case 2:
      if (TKML_COMMA_LOCALE_NAME[0] != '\0')
      {
        myThreadLocale = newlocale(LC_ALL_MASK, TKML_COMMA_LOCALE_NAME, static_cast<locale_t>(0));
        if (myThreadLocale != static_cast<locale_t>(0))
        {
          myPrevious = uselocale(myThreadLocale);
        }
      }
      break;
    case 3:
      std::setlocale(LC_ALL, "C.UTF-8");
      break;
    default:
      break;
    }
    if (hadLocPath)
    {
      setenv("LOCPATH", aSavedLocPath.c_str(), 1);
    }
    else
    {
      unsetenv("LOCPATH");
    }
    out.text(std::string("decimal point ") + localeconv()->decimal_point);
  }

  ~CaseLocale()
  {
    if (myThreadLocale != static_cast<locale_t>(0))
    {
      uselocale(myPrevious);
      freelocale(myThreadLocale);
    }
    std::setlocale(LC_ALL, mySaved.c_str());
  }

  CaseLocale(const CaseLocale&) = delete;
  CaseLocale& operator=(const CaseLocale&) = delete;

private:
  std::string mySaved;
  locale_t myThreadLocale;
  locale_t myPrevious;
};

// ---------------------------------------------------------------- reading numbers

CMP_CASE(Standard_CString, "Strtod(char*, char**)", random)
{
  const std::string aText = numberText(in);
  char* anEnd = nullptr;
  out.put(Strtod(aText.c_str(), &anEnd));
  out.put(static_cast<int>(anEnd - aText.c_str()));
}

CMP_CASE(Standard_CString, "Strtod(char*, char**)", locales)
{
  const CaseLocale aLocale(out, in.pick(4));
  const std::string aText = numberText(in);
  char* anEnd = nullptr;
  out.put(Strtod(aText.c_str(), &anEnd));
  out.put(static_cast<int>(anEnd - aText.c_str()));
}

CMP_CASE(Standard_CString, "Atof(char*)", random) { out.put(Atof(numberText(in).c_str())); }

CMP_CASE(Standard_CString, "Atof(char*)", locales)
{
  const CaseLocale aLocale(out, in.pick(4));
  out.put(Atof(numberText(in).c_str()));
}

// ---------------------------------------------------------------- hashes and equality

//! A string of random bytes: lowercase text, any non-zero bytes (those above 127 too, negative as char), or any
//! bytes with zeros inside; mostly short, sometimes a few thousand long.
CMP_BUILDER static std::string anyString(cmp::In& in)
{
  const int aLength = in.pick(20) == 0 ? in.pick(5000) : in.pick(40);
  const int aKind = in.pick(3);
  std::string aText(static_cast<size_t>(aLength), '\0');
  for (char& aChar : aText)
  {
    const int aByte = aKind == 0 ? 'a' + in.pick(26) : aKind == 1 ? 1 + in.pick(255) : in.pick(256);
    aChar = static_cast<char>(static_cast<unsigned char>(aByte));
  }
  return aText;
}

//! Bounds for the bounded hashes: positive mostly (1, 2, a prime, INT_MAX, random), and negative ones, whose
//! remainder C defines too. 0 is left out: a division by zero traps on both sides.
CMP_BUILDER static int stringHashBound(cmp::In& in)
{
  static const int kBounds[] = {1, 2, 7, 100, 1000003, INT_MAX, -1, -7, -100000};
  return in.pick(3) == 0 ? kBounds[in.pick(9)] : 1 + in.pick(INT_MAX - 1);
}

CMP_CASE_N(Standard_CString, "HashCodes(Standard_CString, Standard_Integer)", random, 4000)
{
  // any length up to the string's own, zeros inside counted, and lengths below 1
  const std::string aText = anyString(in);
  const int aSize = static_cast<int>(aText.size());
  int aLength = aSize;
  switch (in.pick(4))
  {
  case 0:
    aLength = in.pick(aSize + 1);
    break;
  case 1:
    aLength = in.pick(3) == 0 ? INT_MIN : -in.pick(10);
    break;
  default:
    break;
  }
  out.put(HashCodes(aText.c_str(), aLength));
}

CMP_CASE_N(Standard_CString, "HashCode(Standard_CString, Standard_Integer)", random, 4000)
{
  const std::string aText = anyString(in); // read up to its first zero byte
  out.put(HashCode(aText.c_str(), stringHashBound(in)));
}

CMP_CASE_N(Standard_CString, "HashCode(Standard_CString, Standard_Integer, Standard_Integer)", random, 4000)
{
  const std::string aText = anyString(in);
  const int aSize = static_cast<int>(aText.size());
  const int aLength = in.pick(4) == 0 ? -in.pick(3) : in.pick(aSize + 1);
  out.put(HashCode(aText.c_str(), aLength, stringHashBound(in)));
}

CMP_CASE_N(Standard_CString, "IsEqual(Standard_CString, Standard_CString)", random, 2000)
{
  const std::string aFirst = anyString(in);
  std::string aSecond = aFirst;
  switch (in.pick(4))
  {
  case 0:
    aSecond = anyString(in);
    break;
  case 1:
    if (!aSecond.empty())
    {
      aSecond[static_cast<size_t>(in.pick(static_cast<int>(aSecond.size())))] ^= 1; // one bit apart
    }
    break;
  case 2:
    aSecond += in.flag() ? "x" : std::string(1, '\0') + "after a zero";
    break;
  default:
    break;
  }
  out.put(static_cast<bool>(IsEqual(aFirst.c_str(), aSecond.c_str())));
}

// ---------------------------------------------------------------- printing

//! One formatted call: a format and its arguments, drawn together so that the types always match.
struct PrintCall
{
  enum Kind
  {
    kNone,
    kDouble,
    kInt,
    kText,
    kMixed,
    kWide
  };
  Kind kind;
  const char* format;
  double real;
  int integer;
  const char* text;
  const wchar_t* wide;
};

CMP_BUILDER static PrintCall printCall(cmp::In& in)
{
  static const char* const kDoubleFormats[] = {"%g",    "%.17g",   "%f",       "%.3f", "%e",    "%a",
                                               "%'.2f", "%10.4f|", "%-12.5e|", "%+g",  "% .0f", "%#g",
                                               "%G",    "%E",      "%F",       "%.0e", "%A",    "%'g"};
  static const char* const kIntFormats[] = {"%d", "%'d", "%5d|%-5d|", "%x", "%o", "%+d", "%c", "%'i"};
  static const char* const kTextFormats[] = {"%s", "[%10s]", "%.3s", "%-6s|"};
  static const char* const kTexts[] = {"", "abc", "1,5 and 1.5", "\xc3\xa4 (UTF-8)"};
  static const wchar_t* const kWide[] = {L"ax", L"\u00e4x", L""};
  PrintCall aCall = {PrintCall::kNone, "100%% plain", 0.0, 0, "", L""};
  switch (in.pick(6))
  {
  case 0:
    aCall.kind = PrintCall::kDouble;
    aCall.format = kDoubleFormats[in.pick(sizeof(kDoubleFormats) / sizeof(kDoubleFormats[0]))];
    aCall.real = in.pick(3) == 0 ? 1234567.25 * (in.flag() ? 1.0 : -1.0) : in.real();
    break;
  case 1:
    aCall.kind = PrintCall::kInt;
    aCall.format = kIntFormats[in.pick(sizeof(kIntFormats) / sizeof(kIntFormats[0]))];
    aCall.integer = in.pick(3) == 0 ? 1234567 : static_cast<int>(static_cast<unsigned int>(in.next()));
    if (aCall.format[1] == 'c')
    {
      aCall.integer = 32 + in.pick(95);
    }
    break;
  case 2:
    aCall.kind = PrintCall::kText;
    aCall.format = kTextFormats[in.pick(sizeof(kTextFormats) / sizeof(kTextFormats[0]))];
    aCall.text = kTexts[in.pick(sizeof(kTexts) / sizeof(kTexts[0]))];
    break;
  case 3:
    aCall.kind = PrintCall::kMixed;
    aCall.format = "%d; %.6g; %s; %'.1f";
    aCall.integer = in.pick(2000000) - 1000000;
    aCall.real = in.real();
    aCall.text = kTexts[in.pick(sizeof(kTexts) / sizeof(kTexts[0]))];
    break;
  case 4:
    aCall.kind = PrintCall::kWide;
    aCall.format = in.flag() ? "[%ls]" : "[%lc]";
    aCall.wide = kWide[in.pick(sizeof(kWide) / sizeof(kWide[0]))];
    break;
  default:
    break;
  }
  return aCall;
}

//! Vsprintf through a variadic front, as a user would call it.
static int viaVsprintf(char* theBuffer, const char* theFormat, ...)
{
  va_list anArgs;
  va_start(anArgs, theFormat);
  const int aResult = Vsprintf(theBuffer, theFormat, anArgs);
  va_end(anArgs);
  return aResult;
}

//! Calls theFunction (Printf, Fprintf, Sprintf or Vsprintf through the helper) with theCall's arguments.
template <typename TheFunction> static int withArguments(const PrintCall& theCall, TheFunction theFunction)
{
  switch (theCall.kind)
  {
  case PrintCall::kDouble:
    return theFunction(theCall.format, theCall.real);
  case PrintCall::kInt:
    return theFunction(theCall.format, theCall.integer, theCall.integer); // a second one for "%5d|%-5d|"
  case PrintCall::kText:
    return theFunction(theCall.format, theCall.text);
  case PrintCall::kMixed:
    return theFunction(theCall.format, theCall.integer, theCall.real, theCall.text, theCall.real);
  case PrintCall::kWide:
    if (theCall.format[2] == 'c')
    {
      return theFunction(theCall.format, static_cast<wint_t>(theCall.wide[0]));
    }
    return theFunction(theCall.format, theCall.wide);
  default:
    return theFunction(theCall.format);
  }
}

//! The four functions as callables for withArguments (function objects: the user-side code may be C++11).
struct CallSprintf
{
  char* buffer;
  template <typename... TheArgs> int operator()(const char* theFormat, TheArgs... theArgs) const
  {
    return Sprintf(buffer, theFormat, theArgs...);
  }
};
struct CallVsprintf
{
  char* buffer;
  template <typename... TheArgs> int operator()(const char* theFormat, TheArgs... theArgs) const
  {
    return viaVsprintf(buffer, theFormat, theArgs...);
  }
};
struct CallFprintf
{
  FILE* file;
  template <typename... TheArgs> int operator()(const char* theFormat, TheArgs... theArgs) const
  {
    return Fprintf(file, theFormat, theArgs...);
  }
};
struct CallPrintf
{
  template <typename... TheArgs> int operator()(const char* theFormat, TheArgs... theArgs) const
  {
    return Printf(theFormat, theArgs...);
  }
};

//! Room for any call above: %f of DBL_MAX has 309 digits before the point.
static const size_t kPrintBufferSize = 1024;

CMP_CASE_N(Standard_CString, "Sprintf(char*, char*, ...)", locales, 2000)
{
  const CaseLocale aLocale(out, in.pick(4));
  const PrintCall aCall = printCall(in);
  char aBuffer[kPrintBufferSize];
  std::memset(aBuffer, 0, sizeof(aBuffer));
  out.put(withArguments(aCall, CallSprintf{aBuffer}));
  out.text(aBuffer);
}

CMP_CASE_N(Standard_CString, "Vsprintf(char*, char*, va_list)", locales, 2000)
{
  const CaseLocale aLocale(out, in.pick(4));
  const PrintCall aCall = printCall(in);
  char aBuffer[kPrintBufferSize];
  std::memset(aBuffer, 0, sizeof(aBuffer));
  out.put(withArguments(aCall, CallVsprintf{aBuffer}));
  out.text(aBuffer);
}

CMP_CASE_N(Standard_CString, "Fprintf(FILE*, char*, ...)", locales, 1000)
{
  const CaseLocale aLocale(out, in.pick(4));
  const PrintCall aCall = printCall(in);
  char* aText = nullptr;
  size_t aSize = 0;
  FILE* aFile = open_memstream(&aText, &aSize);
  if (aFile == nullptr)
  {
    out.text("open_memstream failed");
    return;
  }
  out.put(withArguments(aCall, CallFprintf{aFile}));
  std::fclose(aFile);
  out.text(std::string(aText, aSize));
  std::free(aText);
}

CMP_CASE_N(Standard_CString, "Printf(char*, ...)", locales, 1000)
{
  // stdout is pointed at a memory stream for the call (glibc's stdout is a variable), then put back
  const CaseLocale aLocale(out, in.pick(4));
  const PrintCall aCall = printCall(in);
  char* aText = nullptr;
  size_t aSize = 0;
  FILE* aFile = open_memstream(&aText, &aSize);
  if (aFile == nullptr)
  {
    out.text("open_memstream failed");
    return;
  }
  std::fflush(stdout);
  FILE* const aStdout = stdout;
  stdout = aFile;
  const int aResult = withArguments(aCall, CallPrintf());
  stdout = aStdout;
  std::fclose(aFile);
  out.put(aResult);
  out.text(std::string(aText, aSize));
  std::free(aText);
}

CMP_CASE_N(Standard_CString, "Sprintf(char*, char*, ...)", locale_kept, 200)
{
  // the locale in effect before the call is the locale in effect after it, for the process and the thread
  const CaseLocale aLocale(out, in.pick(4));
  const std::string aBefore = localeconv()->decimal_point;
  const locale_t aThreadBefore = uselocale(static_cast<locale_t>(0));
  char aBuffer[kPrintBufferSize];
  Sprintf(aBuffer, "%g", in.real());
  out.put(aBefore == localeconv()->decimal_point);
  out.put(aThreadBefore == uselocale(static_cast<locale_t>(0)));
  char aLibc[kPrintBufferSize];
  std::snprintf(aLibc, sizeof(aLibc), "%.1f", 0.5);
  out.text(aLibc); // what the C library itself prints now
}

CMP_SIDE_END
