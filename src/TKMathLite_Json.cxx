// TKMath-lite: the JSON-like record writer and reader shared by every DumpJson / InitFromJson.

#include "TKMathLite_Json.hxx"

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include "Standard_CString.hxx"
#include "Standard_NumericError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! What separates two values or two fields in the text.
const char* const kValueSeparator = ", ";
const std::size_t kValueSeparatorLength = 2;

//! Throws the exception the reference's string code raises for an index outside the text.
void throwOutOfRange(const char* theWhat) { throw Standard_OutOfRange(theWhat); }

//! Length of theText as the 1-based position of its last character.
Standard_Integer lastPos(const std::string& theText) { return static_cast<Standard_Integer>(theText.size()); }

//! True when theText, from the 1-based position thePos (valid), starts with thePrefix.
bool startsWithAt(const std::string& theText, const Standard_Integer thePos, const std::string& thePrefix)
{
  const std::size_t aStart = static_cast<std::size_t>(thePos - 1);
  return theText.size() - aStart >= thePrefix.size() && theText.compare(aStart, thePrefix.size(), thePrefix) == 0;
}

//! 1-based position of the first occurrence of thePattern in theText at or after the 1-based
//! position theFrom (valid, or one past the end), 0 when there is none.
Standard_Integer findFrom(const std::string& theText, const char* thePattern, const Standard_Integer theFrom)
{
  const std::size_t aFound = theText.find(thePattern, static_cast<std::size_t>(theFrom - 1));
  return aFound == std::string::npos ? 0 : static_cast<Standard_Integer>(aFound) + 1;
}

//! The key form `"theName": ` that precedes a record's values or a field's value.
std::string keyOf(const char* theName)
{
  std::string aKey("\"");
  aKey += theName;
  aKey += "\": ";
  return aKey;
}

//! Shared by ProcessStreamName and ProcessFieldName once the empty-text / end-of-text rule of
//! each has been applied: skips a leading ", " and matches the key.
Standard_Boolean matchKey(const std::string& theText, const char* theName, Standard_Integer& thePos)
{
  Standard_Integer aPos = thePos;
  if (startsWithAt(theText, aPos, kValueSeparator))
  {
    aPos += static_cast<Standard_Integer>(kValueSeparatorLength);
    if (aPos > lastPos(theText))
    {
      throwOutOfRange("TKMathLite_Json: text ends after a separator");
    }
  }
  // As in the reference, a skipped separator stays skipped even when the key does not match.
  thePos = aPos;
  const std::string aKey = keyOf(theName);
  if (!startsWithAt(theText, aPos, aKey))
  {
    return Standard_False;
  }
  thePos = aPos + static_cast<Standard_Integer>(aKey.size());
  return Standard_True;
}

//! Reads a number from the whole of theValueText with Strtod; false when nothing can be read.
Standard_Boolean readReal(const std::string& theValueText, Standard_Real& theValue)
{
  const char* aBegin = theValueText.c_str();
  char* anEnd = NULL;
  const Standard_Real aValue = Strtod(aBegin, &anEnd);
  if (anEnd == aBegin)
  {
    return Standard_False;
  }
  theValue = aValue;
  return Standard_True;
}

//! Reader steps 4-6 with value k stored through theStore(k, value).
template <typename Store>
Standard_Boolean readValues(const std::string& theText, Standard_Integer& thePos, const Standard_Integer theCount,
                            Store theStore)
{
  const Standard_Integer aBracketPos = thePos; // the "[", skipped without a look
  if (aBracketPos < 0 || aBracketPos + 1 > lastPos(theText))
  {
    throwOutOfRange("TKMathLite_Json: text ends before the values");
  }
  const std::string aValues = theText.substr(static_cast<std::size_t>(aBracketPos));
  const Standard_Integer aValuesEnd = lastPos(aValues);
  const Standard_Integer aClosePos = findFrom(aValues, "]", 1);

  Standard_Integer aStart = 1;
  for (Standard_Integer anIndex = 0; anIndex < theCount; ++anIndex)
  {
    Standard_Integer anEnd = aClosePos;
    if (anIndex + 1 < theCount)
    {
      if (aStart > aValuesEnd)
      {
        throwOutOfRange("TKMathLite_Json: text ends before a value");
      }
      anEnd = findFrom(aValues, kValueSeparator, aStart);
    }
    if (anEnd <= aStart)
    {
      throwOutOfRange("TKMathLite_Json: missing or empty value");
    }
    Standard_Real aValue = 0.0;
    if (!readReal(aValues.substr(static_cast<std::size_t>(aStart - 1), static_cast<std::size_t>(anEnd - aStart)),
                  aValue))
    {
      return Standard_False;
    }
    theStore(anIndex, aValue);
    aStart = anEnd + static_cast<Standard_Integer>(kValueSeparatorLength);
  }
  // The closing bracket is looked for again in the whole text, from the "[" itself.
  thePos = findFrom(theText, "]", aBracketPos) + 1;
  return Standard_True;
}

//! Stores value k into theValues[k].
struct ContiguousStore
{
  Standard_Real* myValues;
  void operator()(const Standard_Integer theIndex, const Standard_Real theValue) const
  {
    myValues[theIndex] = theValue;
  }
};

//! Stores value k through theTargets[k].
struct ScatteredStore
{
  Standard_Real* const* myTargets;
  void operator()(const Standard_Integer theIndex, const Standard_Real theValue) const
  {
    *myTargets[theIndex] = theValue;
  }
};

//! The text of theValueText up to its first NUL (what a C string copy of it keeps).
std::string cutAtNul(const std::string& theValueText) { return std::string(theValueText.c_str()); }
} // namespace

namespace TKMathLite_Json
{

void AddValuesSeparator(Standard_OStream& theOStream)
{
  std::stringstream anUnread;
  anUnread << theOStream.rdbuf();
  const std::string aText = cutAtNul(anUnread.str());
  if (aText.empty())
  {
    return;
  }
  const bool endsWithBrace = aText[aText.size() - 1] == '{';
  const bool endsWithSeparator =
      aText.size() >= kValueSeparatorLength &&
      aText.compare(aText.size() - kValueSeparatorLength, kValueSeparatorLength, kValueSeparator) == 0;
  if (!endsWithBrace && !endsWithSeparator)
  {
    theOStream << kValueSeparator;
  }
}

void DumpRealValues(Standard_OStream& theOStream, const char* theName, const Standard_Real* theValues,
                    const Standard_Integer theCount)
{
  AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << theName;
  theOStream << "\": [";
  for (Standard_Integer anIndex = 0; anIndex < theCount; ++anIndex)
  {
    if (anIndex > 0)
    {
      theOStream << kValueSeparator;
    }
    theOStream << theValues[anIndex];
  }
  theOStream << "]";
}

void DumpRealField(Standard_OStream& theOStream, const char* theKey, const Standard_Real theValue)
{
  AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << theKey;
  theOStream << "\": ";
  theOStream << theValue;
}

void DumpIntegerField(Standard_OStream& theOStream, const char* theKey, const Standard_Integer theValue)
{
  AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << theKey;
  theOStream << "\": ";
  theOStream << theValue;
}

std::string Text(const Standard_SStream& theSStream) { return cutAtNul(theSStream.str()); }

Standard_Boolean ProcessStreamName(const std::string& theText, const char* theName, Standard_Integer& thePos)
{
  if (theText.empty() || thePos > lastPos(theText))
  {
    return Standard_False;
  }
  if (thePos < 1)
  {
    throwOutOfRange("TKMathLite_Json: position before the text");
  }
  return matchKey(theText, theName, thePos);
}

Standard_Boolean InitRealValues(const std::string& theText, Standard_Integer& thePos, const Standard_Integer theCount,
                                Standard_Real* theValues)
{
  const ContiguousStore aStore = {theValues};
  return readValues(theText, thePos, theCount, aStore);
}

Standard_Boolean InitRealValues(const std::string& theText, Standard_Integer& thePos, const Standard_Integer theCount,
                                Standard_Real* const* theTargets)
{
  const ScatteredStore aStore = {theTargets};
  return readValues(theText, thePos, theCount, aStore);
}

Standard_Boolean InitVector(const Standard_SStream& theSStream, const char* theName, Standard_Integer& thePos,
                            const Standard_Integer theCount, Standard_Real* theValues)
{
  const std::string aText = Text(theSStream);
  Standard_Integer aPos = thePos;
  if (!ProcessStreamName(aText, theName, aPos))
  {
    return Standard_False;
  }
  if (!InitRealValues(aText, aPos, theCount, theValues))
  {
    return Standard_False;
  }
  thePos = aPos;
  return Standard_True;
}

Standard_Boolean ProcessFieldName(const std::string& theText, const char* theKey, Standard_Integer& thePos)
{
  if (theText.empty())
  {
    return Standard_False;
  }
  if (thePos < 1 || thePos > lastPos(theText))
  {
    throwOutOfRange("TKMathLite_Json: position outside the text");
  }
  return matchKey(theText, theKey, thePos);
}

Standard_Boolean InitValue(const std::string& theText, Standard_Integer& thePos, std::string& theValue)
{
  if (thePos < 1 || thePos > lastPos(theText))
  {
    throwOutOfRange("TKMathLite_Json: value position outside the text");
  }
  const std::string aRest = theText.substr(static_cast<std::size_t>(thePos - 1));
  const Standard_Integer aSeparatorPos = findFrom(aRest, kValueSeparator, 1);
  const Standard_Integer aClosePos = findFrom(aRest, "}", 1);
  Standard_Integer aValueEnd = lastPos(aRest) + 1; // one past the value, 1-based in aRest
  Standard_Integer aNextPos = thePos + lastPos(aRest) - 1;
  if (aSeparatorPos != 0 && (aClosePos == 0 || aSeparatorPos < aClosePos))
  {
    aValueEnd = aSeparatorPos;
    aNextPos = thePos + aSeparatorPos + 1;
  }
  else if (aClosePos != 0)
  {
    aValueEnd = aClosePos;
    aNextPos = thePos + aClosePos;
  }
  if (aValueEnd <= 1)
  {
    throwOutOfRange("TKMathLite_Json: empty value");
  }
  theValue = aRest.substr(0, static_cast<std::size_t>(aValueEnd - 1));
  thePos = aNextPos;
  return Standard_True;
}

Standard_Boolean IsIntegerValue(const std::string& theValue)
{
  const char* aBegin = theValue.c_str();
  char* anEnd = NULL;
  (void)std::strtol(aBegin, &anEnd, 10);
  if (anEnd == aBegin)
  {
    return Standard_False;
  }
  // A decimal point anywhere after the integer part makes it a real.
  return std::strchr(anEnd, '.') == NULL;
}

Standard_Integer IntegerValue(const std::string& theValue)
{
  const char* aBegin = theValue.c_str();
  char* anEnd = NULL;
  const long aValue = std::strtol(aBegin, &anEnd, 10);
  if (anEnd == aBegin)
  {
    throw Standard_NumericError("TKMathLite_Json: no integer in the value");
  }
  return static_cast<Standard_Integer>(aValue);
}

Standard_Boolean IsRealValue(const std::string& theValue)
{
  const char* aBegin = theValue.c_str();
  char* anEnd = NULL;
  (void)Strtod(aBegin, &anEnd);
  return anEnd != aBegin;
}

Standard_Real RealValue(const std::string& theValue)
{
  Standard_Real aValue = 0.0;
  if (!readReal(theValue, aValue))
  {
    throw Standard_NumericError("TKMathLite_Json: no number in the value");
  }
  return aValue;
}

Standard_Boolean InitIntegerField(const std::string& theText, const char* theKey, Standard_Integer& thePos,
                                  Standard_Integer& theValue)
{
  Standard_Integer aPos = thePos;
  if (!ProcessFieldName(theText, theKey, aPos))
  {
    return Standard_False;
  }
  std::string aValueText;
  if (!InitValue(theText, aPos, aValueText) || !IsIntegerValue(aValueText))
  {
    return Standard_False;
  }
  theValue = IntegerValue(aValueText);
  thePos = aPos;
  return Standard_True;
}

Standard_Boolean InitRealField(const std::string& theText, const char* theKey, Standard_Integer& thePos,
                               Standard_Real& theValue)
{
  Standard_Integer aPos = thePos;
  if (!ProcessFieldName(theText, theKey, aPos))
  {
    return Standard_False;
  }
  std::string aValueText;
  if (!InitValue(theText, aPos, aValueText) || !IsRealValue(aValueText))
  {
    return Standard_False;
  }
  theValue = RealValue(aValueText);
  thePos = aPos;
  return Standard_True;
}

} // namespace TKMathLite_Json

TKMATHLITE_NS_END
