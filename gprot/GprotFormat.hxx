// gprot: numbers and output records (aligned text for people, one JSON object per line for machines).
#ifndef Gprot_Format_hxx
#define Gprot_Format_hxx

#include "GprotRotation.hxx"

#include <string>
#include <vector>

namespace gprot
{

//! How one number is written.
struct NumberStyle
{
  enum class Notation
  {
    Shortest, //!< the shortest decimal that reads back to the same double (JSON's default)
    Digits,   //!< printf's %.<digits>g (text's default, 12 digits; --exact is 17, always exact)
    Hex       //!< printf's %a, exact (in JSON, a string)
  };
  Notation notation = Notation::Digits;
  int digits = 12;
};

//! Appends theValue to theOut. In JSON a non-finite value is null and a %a value is a quoted string.
void appendNumber(std::string& theOut, double theValue, const NumberStyle& theStyle, bool theJson);

//! The widest text appendNumber can produce in the style (for aligned columns).
int numberWidth(const NumberStyle& theStyle);

//! What to print for each rotation, and how.
struct OutputSettings
{
  std::vector<Form> forms; //!< in the order asked for
  NumberStyle style;
  bool json = false;
  bool degrees = false;
};

//! One record ready to print: the values of every requested form, in order.
struct Record
{
  double values[kMaxFields * (4 + kSequenceCount)] = {};
};

//! Number of values the forms need in a Record.
int valueCount(const OutputSettings& theSettings);

//! The record as one line (text columns or one JSON object; theLine > 0 adds "line" to JSON), with '\n'.
void formatLine(std::string& theOut, const Record& theRecord, const OutputSettings& theSettings, long long theLine);

//! The record as a labelled block, one text line per form (three for a matrix), for a single rotation.
void formatBlock(std::string& theOut, const Record& theRecord, const OutputSettings& theSettings);

//! A "#" line naming the columns of formatLine's text layout.
void formatHeader(std::string& theOut, const OutputSettings& theSettings);

} // namespace gprot

#endif
