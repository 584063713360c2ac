// gprot: escaping and cutting the input bytes a message quotes.
#include "GprotQuote.hxx"

namespace gprot
{

namespace
{

//! Appends the first kQuoteLimit bytes of [theBegin, theEnd), escaped; returns whether bytes were left out.
bool appendEscaped(std::string& theOut, const char* theBegin, const char* theEnd)
{
  static const char kHexDigits[] = "0123456789abcdef";
  const std::size_t aLength = static_cast<std::size_t>(theEnd - theBegin);
  const std::size_t aKept = aLength < kQuoteLimit ? aLength : kQuoteLimit;
  for (std::size_t anIndex = 0; anIndex < aKept; ++anIndex)
  {
    const unsigned char aByte = static_cast<unsigned char>(theBegin[anIndex]);
    if (aByte >= 0x20 && aByte <= 0x7e && aByte != '\\' && aByte != '"')
    {
      theOut += static_cast<char>(aByte);
    }
    else
    {
      theOut += "\\x";
      theOut += kHexDigits[aByte >> 4];
      theOut += kHexDigits[aByte & 0xf];
    }
  }
  return aKept < aLength;
}

std::string cutMarker(const char* theBegin, const char* theEnd)
{
  return "... (" + std::to_string(theEnd - theBegin) + " bytes)";
}

} // namespace

std::string escapeField(const char* theBegin, const char* theEnd)
{
  std::string aText;
  if (appendEscaped(aText, theBegin, theEnd))
  {
    aText += cutMarker(theBegin, theEnd);
  }
  return aText;
}

std::string quoteField(const char* theBegin, const char* theEnd)
{
  std::string aText = "\"";
  const bool isCut = appendEscaped(aText, theBegin, theEnd);
  aText += '"';
  if (isCut)
  {
    aText += cutMarker(theBegin, theEnd);
  }
  return aText;
}

} // namespace gprot
