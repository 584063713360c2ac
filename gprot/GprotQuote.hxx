// gprot: input bytes quoted in messages, made safe for a terminal (escaped and cut).
#ifndef Gprot_Quote_hxx
#define Gprot_Quote_hxx

#include <cstddef>
#include <string>

namespace gprot
{

//! Most input bytes a message quotes: a number is at most about 25 characters, a form name 23, and a field
//! longer than this is wrong whatever its end holds.
constexpr std::size_t kQuoteLimit = 40;

//! The bytes [theBegin, theEnd) as printable ASCII: every byte outside ' '..'~', and '\\' and '"', as \xNN
//! (lower-case hex). Cut after kQuoteLimit bytes of input, then "... (N bytes)" follows.
std::string escapeField(const char* theBegin, const char* theEnd);

//! escapeField in double quotes, the cut marker after the closing quote: "0.5x" or "0000..."... (70 bytes).
std::string quoteField(const char* theBegin, const char* theEnd);

//! quoteField of a whole string.
inline std::string quoteField(const std::string& theText)
{
  return quoteField(theText.data(), theText.data() + theText.size());
}

//! escapeField of a whole string.
inline std::string escapeField(const std::string& theText)
{
  return escapeField(theText.data(), theText.data() + theText.size());
}

} // namespace gprot

#endif
