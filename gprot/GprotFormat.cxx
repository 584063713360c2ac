// gprot: number formatting and the text and JSON layouts.
#include "GprotFormat.hxx"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace gprot
{

namespace
{

//! Longest output of %a or of the shortest round-trip decimal for a double ("-0x1.fffffffffffffp+1023",
//! "-2.2250738585072014e-308").
constexpr int kExactWidth = 24;

//! What %.<p>g adds to p digits at most: sign, decimal point, "e-308".
constexpr int kDigitsOverhead = 7;

void appendChars(std::string& theOut, const char* theText, std::size_t theLength) { theOut.append(theText, theLength); }

std::size_t writeNumber(char* theBuffer, std::size_t theSize, double theValue, const NumberStyle& theStyle)
{
  switch (theStyle.notation)
  {
  case NumberStyle::Notation::Hex:
  {
    const int aLength = std::snprintf(theBuffer, theSize, "%a", theValue);
    return aLength > 0 ? static_cast<std::size_t>(aLength) : 0;
  }
  case NumberStyle::Notation::Shortest:
  {
    const std::to_chars_result aResult = std::to_chars(theBuffer, theBuffer + theSize, theValue);
    return static_cast<std::size_t>(aResult.ptr - theBuffer);
  }
  case NumberStyle::Notation::Digits:
  {
    // The same text as printf's %.<digits>g.
    const std::to_chars_result aResult =
        std::to_chars(theBuffer, theBuffer + theSize, theValue, std::chars_format::general, theStyle.digits);
    return static_cast<std::size_t>(aResult.ptr - theBuffer);
  }
  }
  return 0;
}

//! Appends theValue right-aligned in theWidth columns.
void appendAligned(std::string& theOut, double theValue, const NumberStyle& theStyle, int theWidth)
{
  char aBuffer[64] = {};
  const std::size_t aLength = writeNumber(aBuffer, sizeof(aBuffer), theValue, theStyle);
  if (static_cast<int>(aLength) < theWidth)
  {
    theOut.append(static_cast<std::size_t>(theWidth) - aLength, ' ');
  }
  appendChars(theOut, aBuffer, aLength);
}

void appendJsonArray(std::string& theOut, const double* theValues, int theCount, const NumberStyle& theStyle)
{
  theOut += '[';
  for (int anIndex = 0; anIndex < theCount; ++anIndex)
  {
    if (anIndex > 0)
    {
      theOut += ',';
    }
    appendNumber(theOut, theValues[anIndex], theStyle, true);
  }
  theOut += ']';
}

std::string unitName(bool theDegrees) { return theDegrees ? "deg" : "rad"; }

std::string blockLabel(const Form& theForm, bool theDegrees)
{
  switch (theForm.kind)
  {
  case Kind::Quat:
    return "quat (x y z w)";
  case Kind::QuatWxyz:
    return "quat-wxyz (w x y z)";
  case Kind::Matrix:
    return "matrix (rows)";
  case Kind::AxisAngle:
    return "axis-angle (x y z " + unitName(theDegrees) + ")";
  case Kind::Euler:
    return formName(theForm) + " (" + unitName(theDegrees) + ")";
  }
  return "?";
}

} // namespace

void appendNumber(std::string& theOut, double theValue, const NumberStyle& theStyle, bool theJson)
{
  if (theJson && !std::isfinite(theValue))
  {
    theOut += "null";
    return;
  }
  char aBuffer[64] = {};
  const std::size_t aLength = writeNumber(aBuffer, sizeof(aBuffer), theValue, theStyle);
  const bool isQuoted = theJson && theStyle.notation == NumberStyle::Notation::Hex;
  if (isQuoted)
  {
    theOut += '"';
  }
  appendChars(theOut, aBuffer, aLength);
  if (isQuoted)
  {
    theOut += '"';
  }
}

int numberWidth(const NumberStyle& theStyle)
{
  return theStyle.notation == NumberStyle::Notation::Digits ? theStyle.digits + kDigitsOverhead : kExactWidth;
}

int valueCount(const OutputSettings& theSettings)
{
  int aCount = 0;
  for (const Form& aForm : theSettings.forms)
  {
    aCount += fieldCount(aForm.kind);
  }
  return aCount;
}

void formatLine(std::string& theOut, const Record& theRecord, const OutputSettings& theSettings, long long theLine)
{
  const double* aValues = theRecord.values;
  if (!theSettings.json)
  {
    const int aWidth = numberWidth(theSettings.style);
    const int aCount = valueCount(theSettings);
    for (int anIndex = 0; anIndex < aCount; ++anIndex)
    {
      if (anIndex > 0)
      {
        theOut += ' ';
      }
      appendAligned(theOut, aValues[anIndex], theSettings.style, aWidth);
    }
    theOut += '\n';
    return;
  }

  theOut += '{';
  if (theLine > 0)
  {
    char aBuffer[32];
    const int aLength = std::snprintf(aBuffer, sizeof(aBuffer), "\"line\":%lld,", theLine);
    appendChars(theOut, aBuffer, static_cast<std::size_t>(aLength));
  }
  // Every form but the Euler ones under its own key, then all Euler forms in one "euler" object
  // keyed by the sequence name (JSON members are unordered, so the split changes nothing for a reader).
  int anOffset = 0;
  int anEulerCount = 0;
  for (const Form& aForm : theSettings.forms)
  {
    const double* aFormValues = aValues + anOffset;
    anOffset += fieldCount(aForm.kind);
    switch (aForm.kind)
    {
    case Kind::Quat:
      theOut += "\"quat\":";
      appendJsonArray(theOut, aFormValues, 4, theSettings.style);
      theOut += ',';
      break;
    case Kind::QuatWxyz:
      theOut += "\"quat_wxyz\":";
      appendJsonArray(theOut, aFormValues, 4, theSettings.style);
      theOut += ',';
      break;
    case Kind::Matrix:
      theOut += "\"matrix\":[";
      for (int aRow = 0; aRow < 3; ++aRow)
      {
        if (aRow > 0)
        {
          theOut += ',';
        }
        appendJsonArray(theOut, aFormValues + 3 * aRow, 3, theSettings.style);
      }
      theOut += "],";
      break;
    case Kind::AxisAngle:
      theOut += "\"axis_angle\":{\"axis\":";
      appendJsonArray(theOut, aFormValues, 3, theSettings.style);
      theOut += ",\"angle\":";
      appendNumber(theOut, aFormValues[3], theSettings.style, true);
      theOut += "},";
      break;
    case Kind::Euler:
      ++anEulerCount;
      break;
    }
  }
  if (anEulerCount > 0)
  {
    theOut += "\"euler\":{";
    anOffset = 0;
    for (const Form& aForm : theSettings.forms)
    {
      if (aForm.kind == Kind::Euler)
      {
        theOut += '"';
        theOut += sequenceName(aForm.sequence);
        theOut += "\":";
        appendJsonArray(theOut, aValues + anOffset, 3, theSettings.style);
        theOut += ',';
      }
      anOffset += fieldCount(aForm.kind);
    }
    theOut.back() = '}';
    theOut += ',';
  }
  theOut += "\"unit\":\"";
  theOut += unitName(theSettings.degrees);
  theOut += "\"}\n";
}

void formatBlock(std::string& theOut, const Record& theRecord, const OutputSettings& theSettings)
{
  std::size_t aLabelWidth = 0;
  for (const Form& aForm : theSettings.forms)
  {
    aLabelWidth = std::max(aLabelWidth, blockLabel(aForm, theSettings.degrees).size());
  }
  const int aWidth = numberWidth(theSettings.style);
  const double* aValues = theRecord.values;
  for (const Form& aForm : theSettings.forms)
  {
    const int aCount = fieldCount(aForm.kind);
    const int aPerLine = aForm.kind == Kind::Matrix ? 3 : aCount;
    for (int aFirst = 0; aFirst < aCount; aFirst += aPerLine)
    {
      const std::string aLabel = aFirst == 0 ? blockLabel(aForm, theSettings.degrees) : std::string();
      theOut += aLabel;
      theOut.append(aLabelWidth - aLabel.size(), ' ');
      for (int anIndex = aFirst; anIndex < aFirst + aPerLine; ++anIndex)
      {
        theOut += ' ';
        appendAligned(theOut, aValues[anIndex], theSettings.style, aWidth);
      }
      theOut += '\n';
    }
    aValues += aCount;
  }
}

void formatHeader(std::string& theOut, const OutputSettings& theSettings)
{
  const int aWidth = numberWidth(theSettings.style);
  theOut += '#';
  bool isFirst = true;
  for (const Form& aForm : theSettings.forms)
  {
    const std::string aPrefix =
        aForm.kind == Kind::Euler ? std::string(sequenceName(aForm.sequence)) + "." : std::string();
    for (int anIndex = 0; anIndex < fieldCount(aForm.kind); ++anIndex)
    {
      std::string aName = aPrefix + fieldName(aForm.kind, anIndex);
      if (aForm.kind == Kind::Quat || aForm.kind == Kind::QuatWxyz)
      {
        aName = "q" + aName;
      }
      else if (aForm.kind == Kind::AxisAngle && anIndex < 3)
      {
        aName = "axis." + aName;
      }
      // The '#' takes the place of the first column's leading space.
      const int aPad = aWidth - static_cast<int>(aName.size()) - (isFirst ? 1 : 0);
      if (!isFirst)
      {
        theOut += ' ';
      }
      if (aPad > 0)
      {
        theOut.append(static_cast<std::size_t>(aPad), ' ');
      }
      theOut += aName;
      isFirst = false;
    }
  }
  theOut += '\n';
}

} // namespace gprot
