// gprot: reading a record's numbers, converting it, and the message for a refused one.
#include "GprotRecord.hxx"

#include "GprotQuote.hxx"

#include <Standard_Failure.hxx>

#include <charconv>
#include <cmath>
#include <cstring>

namespace gprot
{

namespace
{

//! Whether the binary exponent of a hexadecimal number has two signs ("1p+-1"): libstdc++ 12's from_chars
//! reads "0x1p+-1" as 0x1p-1, where the grammar (C's strtod, C++'s from_chars) has no number.
bool hasTwoExponentSigns(const char* theBegin, const char* theEnd)
{
  for (const char* aChar = theBegin; aChar < theEnd; ++aChar)
  {
    if (*aChar == 'p' || *aChar == 'P')
    {
      return theEnd - aChar > 2 && (aChar[1] == '+' || aChar[1] == '-') && (aChar[2] == '+' || aChar[2] == '-');
    }
  }
  return false;
}

//! Whether the text after a "0x" prefix can begin a hexadecimal significand (a digit or the point): from_chars
//! also reads "inf" and "nan" there, so "0xinf" would be infinity, where strtod reads the "0" alone.
bool beginsHexSignificand(const char* theBegin)
{
  const char aChar = *theBegin;
  return (aChar >= '0' && aChar <= '9') || (aChar >= 'a' && aChar <= 'f') || (aChar >= 'A' && aChar <= 'F') ||
         aChar == '.';
}

} // namespace

bool parseNumber(const char* theBegin, const char* theEnd, double& theValue, std::string& theError)
{
  const char* aCursor = theBegin;
  bool isNegative = false;
  if (aCursor < theEnd && (*aCursor == '+' || *aCursor == '-'))
  {
    isNegative = *aCursor == '-';
    ++aCursor;
  }
  std::chars_format aFormat = std::chars_format::general;
  if (theEnd - aCursor > 2 && aCursor[0] == '0' && (aCursor[1] == 'x' || aCursor[1] == 'X'))
  {
    aFormat = std::chars_format::hex;
    aCursor += 2;
  }
  if (aCursor == theEnd || *aCursor == '+' || *aCursor == '-' ||
      (aFormat == std::chars_format::hex && (!beginsHexSignificand(aCursor) || hasTwoExponentSigns(aCursor, theEnd))))
  {
    theError = quoteField(theBegin, theEnd) + " is not a number";
    return false;
  }
  double aValue = 0.0;
  const std::from_chars_result aResult = std::from_chars(aCursor, theEnd, aValue, aFormat);
  if (aResult.ec == std::errc::result_out_of_range && aResult.ptr == theEnd) // "1e400"; "1e400x" is no number
  {
    theError = quoteField(theBegin, theEnd) + " is out of the range of a double";
    return false;
  }
  if (aResult.ec != std::errc() || aResult.ptr != theEnd)
  {
    theError = quoteField(theBegin, theEnd) + " is not a number";
    return false;
  }
  if (!std::isfinite(aValue))
  {
    theError = quoteField(theBegin, theEnd) + " is not a finite number";
    return false;
  }
  theValue = isNegative ? -aValue : aValue;
  return true;
}

RecordStatus convertRecord(const char* theBegin, const char* theEnd, const Conversion& theConversion, Record& theRecord,
                           InputError& theError)
{
  const Form& aForm = theConversion.from;
  const int aNeeded = fieldCount(aForm.kind);
  double aValues[kMaxFields];
  int aCount = 0;
  const char* aCursor = theBegin;
  if (const void* aHash = std::memchr(theBegin, '#', static_cast<std::size_t>(theEnd - theBegin)))
  {
    theEnd = static_cast<const char*>(aHash);
  }
  for (;;)
  {
    while (aCursor < theEnd && isSeparator(*aCursor))
    {
      ++aCursor;
    }
    if (aCursor == theEnd)
    {
      break;
    }
    const char* aTokenEnd = aCursor;
    while (aTokenEnd < theEnd && !isSeparator(*aTokenEnd))
    {
      ++aTokenEnd;
    }
    if (aCount == aNeeded)
    {
      theError.firstField = theError.lastField = 0;
      theError.message = "more than " + std::to_string(aNeeded) + " numbers for " + formName(aForm) + " (";
      for (int aField = 0; aField < aNeeded; ++aField)
      {
        theError.message += fieldName(aForm.kind, aField);
        theError.message += aField + 1 < aNeeded ? " " : ")";
      }
      return RecordStatus::Bad;
    }
    std::string aMessage;
    if (!parseNumber(aCursor, aTokenEnd, aValues[aCount], aMessage))
    {
      theError.firstField = theError.lastField = aCount + 1;
      theError.message = aMessage;
      return RecordStatus::Bad;
    }
    ++aCount;
    aCursor = aTokenEnd;
  }
  if (aCount == 0)
  {
    return RecordStatus::Blank;
  }
  if (aCount < aNeeded)
  {
    theError.firstField = theError.lastField = 0;
    theError.message = formName(aForm) + " needs " + std::to_string(aNeeded) + " numbers (";
    for (int aField = 0; aField < aNeeded; ++aField)
    {
      theError.message += fieldName(aForm.kind, aField);
      theError.message += aField + 1 < aNeeded ? " " : ")";
    }
    theError.message += ", found " + std::to_string(aCount);
    return RecordStatus::Bad;
  }

  gp_Quaternion aRotation;
  if (!toQuaternion(aForm, aValues, theConversion.input, aRotation, theError))
  {
    return RecordStatus::Bad;
  }
  try
  {
    double* anOut = theRecord.values;
    for (const Form& anOutForm : theConversion.output.forms)
    {
      fromQuaternion(aRotation, anOutForm, theConversion.output.degrees, anOut);
      anOut += fieldCount(anOutForm.kind);
    }
  }
  catch (const Standard_Failure& aFailure)
  {
    theError.firstField = theError.lastField = 0;
    theError.message = std::string("the library refused the conversion: ") + aFailure.GetMessageString();
    return RecordStatus::Bad;
  }
  const int aTotal = valueCount(theConversion.output);
  for (int anIndex = 0; anIndex < aTotal; ++anIndex)
  {
    if (!std::isfinite(theRecord.values[anIndex]))
    {
      theError.firstField = theError.lastField = 0;
      theError.message = "the conversion gives a value that is not finite (input magnitudes out of range)";
      return RecordStatus::Bad;
    }
  }
  return RecordStatus::Ok;
}

std::string errorMessage(long long theLine, const Form& theForm, const InputError& theError)
{
  std::string aText = "gprot: ";
  aText += theLine > 0 ? "line " + std::to_string(theLine) : std::string("command line");
  if (theError.firstField > 0)
  {
    if (theError.firstField == theError.lastField)
    {
      aText += ", field " + std::to_string(theError.firstField) + " (" +
               fieldName(theForm.kind, theError.firstField - 1) + ")";
    }
    else
    {
      aText += ", fields " + std::to_string(theError.firstField) + "-" + std::to_string(theError.lastField) + " (";
      for (int aField = theError.firstField; aField <= theError.lastField; ++aField)
      {
        aText += fieldName(theForm.kind, aField - 1);
        aText += aField < theError.lastField ? " " : ")";
      }
    }
  }
  aText += ": " + theError.message + "\n";
  return aText;
}

} // namespace gprot
