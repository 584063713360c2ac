// gprot: one rotation read from text (its numbers, the rotation, every output form) and the message for
// one that is refused.
#ifndef Gprot_Record_hxx
#define Gprot_Record_hxx

#include "GprotFormat.hxx"
#include "GprotRotation.hxx"

#include <string>

namespace gprot
{

//! What converting a record needs: the input form and how it is read, the output forms and how they print.
struct Conversion
{
  Form from;
  InputSettings input;
  OutputSettings output;
};

//! Whether theChar separates two numbers (blank, tab, comma, and the CR of a CR LF line end).
inline bool isSeparator(char theChar) { return theChar == ' ' || theChar == '\t' || theChar == ',' || theChar == '\r'; }

//! Reads one number from [theBegin, theEnd) exactly: decimal or %a hexadecimal, optional sign. False,
//! with theError quoting the text, when it is not a finite double.
bool parseNumber(const char* theBegin, const char* theEnd, double& theValue, std::string& theError);

enum class RecordStatus
{
  Ok,
  Blank, //!< nothing but blanks and a comment
  Bad
};

//! Reads the numbers of theConversion.from from [theBegin, theEnd) ('#' ends the text), builds the
//! rotation and computes every output form into theRecord. Bad: theError says which fields and why.
RecordStatus convertRecord(const char* theBegin, const char* theEnd, const Conversion& theConversion, Record& theRecord,
                           InputError& theError);

//! The message for a refused record, one line with its '\n': "gprot: line 12, field 3 (z): ..."
//! (theLine 0: "command line"); the fields named by theError, in theForm's names.
std::string errorMessage(long long theLine, const Form& theForm, const InputError& theError);

} // namespace gprot

#endif
