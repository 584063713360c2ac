// TKMath-lite comparison cases: the C-string helpers of Standard_CString.hxx against OCCT 7.6.3.
#include "harness/Compare_Build.hxx"

#include <cstdio>
#include <string>

#include <Standard_CString.hxx>

CMP_SIDE_BEGIN

//! A text to read a number from: numbers in every notation, with spaces, signs, junk after them, and
//! texts that hold no number at all.
static std::string numberText(cmp::In& in)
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

CMP_CASE(Standard_CString, "Strtod(char*, char**)", random)
{
  const std::string aText = numberText(in);
  char* anEnd = nullptr;
  out.put(Strtod(aText.c_str(), &anEnd));
  out.put(static_cast<int>(anEnd - aText.c_str()));
}

CMP_CASE(Standard_CString, "Atof(char*)", random) { out.put(Atof(numberText(in).c_str())); }

CMP_SIDE_END
