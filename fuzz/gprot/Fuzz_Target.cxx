// gprot fuzz target: the first bytes of an input choose gprot's options (--from, --to, --deg, --json, the
// number notation, --tol, --keep-going, --header, the line limit), the rest is a batch file. gprot's own batch
// loop (runBatch) converts it in-process, and the target asserts, besides "no crash, no sanitizer report":
//  - the run equals a line-by-line model: each line is converted or refused on its own, stdout holds exactly
//    the records of the converted lines (up to the first refused one without --keep-going), stderr one
//    message per refused line, and the exit status is 1 exactly when a line was refused;
//  - a converted line gives one complete record: one text line of aligned columns, or one JSON object that a
//    strict parser reads, with the forms, keys and line number asked for; the labelled block (command-line
//    mode) has one line per form (three for a matrix);
//  - every printed number reads back through gprot's own parser: to the same bits with --exact, --hex and
//    JSON's shortest form, to within its digits otherwise; a printed exact quaternion fed back as input gives
//    the same record, bit for bit;
//  - every line is read again independently (fields split at the separators, each read by C's strtod): a
//    converted line has the form's count of numbers and strtod's numbers give the same record; a refused line
//    is refused for its first field strtod does not read, with the same reason, else for its count of numbers;
//  - a message is one line of printable ASCII, at most kMaxMessageLine bytes, quoting a bad number with the
//    escaping gprot(1) documents (checked against an implementation of its own here).
// A failed property prints the options as a gprot command line and the line concerned, then aborts.
#include "GprotBatch.hxx"
#include "GprotFormat.hxx"
#include "GprotQuote.hxx"
#include "GprotRecord.hxx"
#include "GprotRotation.hxx"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace
{

using namespace gprot;

//! Bytes at the start of an input that choose the options (missing ones read as 0).
constexpr std::size_t kOptionBytes = 8;

//! Longest message line accepted: the longest prefix ("gprot: line N, fields 1-9 (m11 ... m33): ", about 70
//! bytes) plus a quoted field of kQuoteLimit bytes escaped to 4 each, its cut marker and the longest reason.
constexpr std::size_t kMaxMessageLine = 400;

//! --tol values the options can pick: the default, exact, tight, the test suite's, and loose ones that let
//! matrices far from a rotation reach SetMatrix.
const double kTolerances[8] = {kDefaultOrthoTolerance, 0.0, 1.0e-12, 1.0e-7, 0.01, 1.0, 1.0e6, 1.0e300};

//! Options the first bytes chose, and the same as a gprot command line for reports.
struct Setup
{
  Conversion conversion;
  BatchSettings batch;
  bool isToFromInput = false; //!< the --to list is the first input line
  std::string toList;
  std::string commandLine;
};

std::string printable(const char* theBegin, const char* theEnd)
{
  std::string aText;
  for (const char* aByte = theBegin; aByte < theEnd && aText.size() < 2000; ++aByte)
  {
    const unsigned char aChar = static_cast<unsigned char>(*aByte);
    if (aChar >= 0x20 && aChar <= 0x7e && aChar != '\\')
    {
      aText += static_cast<char>(aChar);
    }
    else
    {
      char aHex[8];
      std::snprintf(aHex, sizeof(aHex), "\\x%02x", aChar);
      aText += aHex;
    }
  }
  return aText;
}

std::string printable(std::string_view theText) { return printable(theText.data(), theText.data() + theText.size()); }

//! The options of the input being run, for failure reports.
const Setup* gCurrentSetup = nullptr;

[[noreturn]] void fail(const std::string& theWhat, const std::string& theDetail = std::string())
{
  std::fprintf(stderr, "gprot fuzz: PROPERTY FAILED: %s\n", theWhat.c_str());
  if (gCurrentSetup != nullptr)
  {
    std::fprintf(stderr, "gprot fuzz: options: %s\n", gCurrentSetup->commandLine.c_str());
  }
  if (!theDetail.empty())
  {
    std::fprintf(stderr, "gprot fuzz: %s\n", theDetail.c_str());
  }
  std::abort();
}

//! Fails with theWhat and the text of the optional detail; the detail is only built when the check fails.
#define FUZZ_CHECK(theCondition, ...)                                                                                  \
  do                                                                                                                   \
  {                                                                                                                    \
    if (!(theCondition))                                                                                               \
    {                                                                                                                  \
      fail(__VA_ARGS__);                                                                                               \
    }                                                                                                                  \
  } while (false)

std::string hexOf(double theValue)
{
  char aText[40];
  std::snprintf(aText, sizeof(aText), "%a", theValue);
  return aText;
}

bool sameBits(double theA, double theB) { return std::memcmp(&theA, &theB, sizeof(double)) == 0; }

bool isPrintableAscii(std::string_view theText)
{
  for (const char aChar : theText)
  {
    if (static_cast<unsigned char>(aChar) < 0x20 || static_cast<unsigned char>(aChar) > 0x7e)
    {
      return false;
    }
  }
  return true;
}

// ---- the options ----

Setup decodeOptions(const std::uint8_t* theOptions)
{
  Setup aSetup;
  Conversion& aConversion = aSetup.conversion;
  const int aFrom = theOptions[0] % (4 + kSequenceCount);
  const Kind kKinds[4] = {Kind::Quat, Kind::QuatWxyz, Kind::Matrix, Kind::AxisAngle};
  if (aFrom < 4)
  {
    aConversion.from.kind = kKinds[aFrom];
  }
  else
  {
    aConversion.from.kind = Kind::Euler;
    aConversion.from.sequence = static_cast<gp_EulerSequence>(aFrom - 4);
  }
  aSetup.commandLine = "gprot --from " + formName(aConversion.from);

  const std::uint8_t aFlags = theOptions[1];
  const bool isDegrees = (aFlags & 0x01) != 0;
  aConversion.input.degrees = aConversion.output.degrees = isDegrees;
  aConversion.output.json = (aFlags & 0x02) != 0;
  aSetup.batch.keepGoing = (aFlags & 0x04) != 0;
  aSetup.batch.header = (aFlags & 0x08) != 0;
  const int aNotation = (aFlags >> 4) & 0x03;
  if (aFlags & 0x40)
  {
    aSetup.batch.maxLineLength = 1 + theOptions[6];
  }
  aSetup.isToFromInput = (aFlags & 0x80) != 0;

  // --to: a list of items from the third byte, rotated by the eighth (the order of the output).
  if (!aSetup.isToFromInput)
  {
    const std::string aSeqA = sequenceName(static_cast<gp_EulerSequence>(theOptions[3] % kSequenceCount));
    std::string aSeqB = sequenceName(static_cast<gp_EulerSequence>(theOptions[4] % kSequenceCount));
    for (char& aChar : aSeqB)
    {
      aChar = static_cast<char>(std::tolower(static_cast<unsigned char>(aChar)));
    }
    const std::string kItems[8] = {"quat",           "quat-wxyz",     "matrix",    "axis-angle",
                                   "euler:" + aSeqA, aSeqB.substr(3), "euler:all", "all"};
    std::vector<std::string> aChosen;
    for (int anItem = 0; anItem < 8; ++anItem)
    {
      if (theOptions[2] & (1 << anItem))
      {
        aChosen.push_back(kItems[anItem]);
      }
    }
    if (aChosen.empty())
    {
      aSetup.toList = "all";
    }
    else
    {
      const std::size_t aShift = theOptions[7] % aChosen.size();
      for (std::size_t anIndex = 0; anIndex < aChosen.size(); ++anIndex)
      {
        aSetup.toList += (anIndex > 0 ? "," : "") + aChosen[(anIndex + aShift) % aChosen.size()];
      }
    }
    aSetup.commandLine += " --to " + aSetup.toList;
  }
  else
  {
    aSetup.commandLine += " --to <the first input line>";
  }

  // The notation, as gprot's command line sets it (JSON without a notation: the shortest round trip).
  NumberStyle& aStyle = aConversion.output.style;
  switch (aNotation)
  {
  case 0:
    if (aConversion.output.json)
    {
      aStyle.notation = NumberStyle::Notation::Shortest;
    }
    break;
  case 1:
    aStyle.notation = NumberStyle::Notation::Digits;
    aStyle.digits = 1 + theOptions[5] % 17;
    aSetup.commandLine += " --digits " + std::to_string(aStyle.digits);
    break;
  case 2:
    aStyle.notation = NumberStyle::Notation::Digits;
    aStyle.digits = 17;
    aSetup.commandLine += " --exact";
    break;
  default:
    aStyle.notation = NumberStyle::Notation::Hex;
    aSetup.commandLine += " --hex";
    break;
  }
  aConversion.input.orthoTolerance = kTolerances[theOptions[5] >> 5];
  if (theOptions[5] >> 5)
  {
    char aTol[40];
    std::snprintf(aTol, sizeof(aTol), " --tol %.17g", aConversion.input.orthoTolerance);
    aSetup.commandLine += aTol;
  }
  aSetup.commandLine += isDegrees ? " --deg" : "";
  aSetup.commandLine += aConversion.output.json ? " --json" : "";
  aSetup.commandLine += aSetup.batch.keepGoing ? " --keep-going" : "";
  aSetup.commandLine += aSetup.batch.header ? " --header" : "";
  if (aFlags & 0x40)
  {
    aSetup.commandLine += " (line limit " + std::to_string(aSetup.batch.maxLineLength) + ", not an option)";
  }
  return aSetup;
}

bool isExactStyle(const NumberStyle& theStyle)
{
  return theStyle.notation != NumberStyle::Notation::Digits || theStyle.digits == 17;
}

// ---- numbers read back ----

//! Checks that theText reads back through gprot's parser to theValue: the same bits in an exact notation,
//! within half a unit of its last digit otherwise.
void checkNumber(std::string_view theText, double theValue, const NumberStyle& theStyle, const char* theWhere)
{
  double aRead = 0.0;
  std::string anError;
  if (!parseNumber(theText.data(), theText.data() + theText.size(), aRead, anError))
  {
    fail(std::string(theWhere) + ": a printed number does not read back", "\"" + printable(theText) + "\": " + anError);
  }
  if (isExactStyle(theStyle))
  {
    FUZZ_CHECK(sameBits(aRead, theValue), "an exact printed number reads back to other bits",
               std::string(theWhere) + ": \"" + printable(theText) + "\" reads " + hexOf(aRead) + ", printed " +
                   hexOf(theValue));
    return;
  }
  // %.<d>g rounds to d significant digits: an error of at most half a unit of the d-th digit, itself at
  // most 0.5e(1-d) of the value; reading back rounds once more (a relative 2^-53, or a subnormal's spacing).
  const double aBound = 0.5 * std::pow(10.0, 1 - theStyle.digits) * std::fabs(theValue) * (1.0 + 1.0e-12) +
                        std::fabs(theValue) * DBL_EPSILON + DBL_TRUE_MIN;
  FUZZ_CHECK(std::fabs(aRead - theValue) <= aBound, "a printed number is further from the value than its digits allow",
             std::string(theWhere) + ": \"" + printable(theText) + "\" reads " + hexOf(aRead) + ", value " +
                 hexOf(theValue));
}

int formOffset(const OutputSettings& theOutput, std::size_t theFormIndex)
{
  int anOffset = 0;
  for (std::size_t anIndex = 0; anIndex < theFormIndex; ++anIndex)
  {
    anOffset += fieldCount(theOutput.forms[anIndex].kind);
  }
  return anOffset;
}

// ---- a strict JSON reader (RFC 8259), enough for gprot's records ----

struct JsonValue
{
  enum class Type
  {
    Null,
    Number,
    String,
    Array,
    Object
  };
  Type type = Type::Null;
  std::string_view text; //!< a number's text, a string's (escape-free) contents, inside the text read
  std::vector<JsonValue> items;
  std::vector<std::pair<std::string_view, JsonValue>> members;
};

class JsonReader
{
public:
  explicit JsonReader(std::string_view theText) : myText(theText) {}

  //! The one value the text holds; false when it is not exactly one JSON value.
  bool read(JsonValue& theValue) { return value(theValue, 0) && myPos == myText.size(); }

private:
  static constexpr int kMaxDepth = 8;

  bool value(JsonValue& theValue, int theDepth)
  {
    if (theDepth > kMaxDepth || myPos >= myText.size())
    {
      return false;
    }
    const char aChar = myText[myPos];
    if (aChar == '{')
    {
      theValue.type = JsonValue::Type::Object;
      ++myPos;
      if (peek('}'))
      {
        return true;
      }
      for (;;)
      {
        std::pair<std::string_view, JsonValue> aMember;
        JsonValue aKey;
        if (!string(aKey) || !peek(':') || !value(aMember.second, theDepth + 1))
        {
          return false;
        }
        aMember.first = aKey.text;
        theValue.members.push_back(std::move(aMember));
        if (peek('}'))
        {
          return true;
        }
        if (!peek(','))
        {
          return false;
        }
      }
    }
    if (aChar == '[')
    {
      theValue.type = JsonValue::Type::Array;
      ++myPos;
      if (peek(']'))
      {
        return true;
      }
      for (;;)
      {
        JsonValue anItem;
        if (!value(anItem, theDepth + 1))
        {
          return false;
        }
        theValue.items.push_back(std::move(anItem));
        if (peek(']'))
        {
          return true;
        }
        if (!peek(','))
        {
          return false;
        }
      }
    }
    if (aChar == '"')
    {
      return string(theValue);
    }
    if (myText.compare(myPos, 4, "null") == 0)
    {
      myPos += 4;
      return true;
    }
    return number(theValue);
  }

  bool peek(char theChar)
  {
    if (myPos < myText.size() && myText[myPos] == theChar)
    {
      ++myPos;
      return true;
    }
    return false;
  }

  //! A string without escapes (gprot writes none) of printable ASCII.
  bool string(JsonValue& theValue)
  {
    if (!peek('"'))
    {
      return false;
    }
    theValue.type = JsonValue::Type::String;
    const std::size_t aStart = myPos;
    while (myPos < myText.size() && myText[myPos] != '"')
    {
      const unsigned char aChar = static_cast<unsigned char>(myText[myPos]);
      if (aChar < 0x20 || aChar > 0x7e || aChar == '\\')
      {
        return false;
      }
      ++myPos;
    }
    theValue.text = myText.substr(aStart, myPos - aStart);
    return peek('"');
  }

  bool digits()
  {
    const std::size_t aStart = myPos;
    while (myPos < myText.size() && myText[myPos] >= '0' && myText[myPos] <= '9')
    {
      ++myPos;
    }
    return myPos > aStart;
  }

  //! -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  bool number(JsonValue& theValue)
  {
    const std::size_t aStart = myPos;
    peek('-');
    if (peek('0'))
    {
    }
    else if (myPos < myText.size() && myText[myPos] >= '1' && myText[myPos] <= '9')
    {
      digits();
    }
    else
    {
      return false;
    }
    if (peek('.') && !digits())
    {
      return false;
    }
    if (peek('e') || peek('E'))
    {
      if (!peek('+'))
      {
        peek('-');
      }
      if (!digits())
      {
        return false;
      }
    }
    theValue.type = JsonValue::Type::Number;
    theValue.text = myText.substr(aStart, myPos - aStart);
    return true;
  }

  std::string_view myText;
  std::size_t myPos = 0;
};

//! The texts of the numbers of a JSON array of numbers (or, with --hex, of strings), checked against theValues.
void checkJsonNumbers(const JsonValue& theArray, const double* theValues, int theCount, const NumberStyle& theStyle,
                      std::vector<std::string_view>* theTexts)
{
  FUZZ_CHECK(theArray.type == JsonValue::Type::Array && static_cast<int>(theArray.items.size()) == theCount,
             "JSON: an array has the wrong length",
             std::to_string(theArray.items.size()) + " items, expected " + std::to_string(theCount));
  const JsonValue::Type anExpected =
      theStyle.notation == NumberStyle::Notation::Hex ? JsonValue::Type::String : JsonValue::Type::Number;
  for (int anIndex = 0; anIndex < theCount; ++anIndex)
  {
    const JsonValue& anItem = theArray.items[anIndex];
    FUZZ_CHECK(anItem.type == anExpected, "JSON: a value is not a number (or, with --hex, a string)");
    checkNumber(anItem.text, theValues[anIndex], theStyle, "JSON");
    if (theTexts != nullptr)
    {
      theTexts->push_back(anItem.text);
    }
  }
}

//! The JSON record of a converted line: the keys in order, the forms' values, "line" and "unit".
//! Fills theTexts with the printed numbers in record order.
void checkJsonRecord(std::string_view theLine, const Record& theRecord, const OutputSettings& theOutput,
                     long long theLineNumber, std::vector<std::string_view>& theTexts)
{
  JsonValue aRoot;
  JsonReader aReader(theLine);
  FUZZ_CHECK(aReader.read(aRoot) && aRoot.type == JsonValue::Type::Object, "JSON: the record is not one JSON object",
             printable(theLine));
  std::size_t aMember = 0;
  const auto aNext = [&](const char* theKey) -> const JsonValue&
  {
    FUZZ_CHECK(aMember < aRoot.members.size() && aRoot.members[aMember].first == theKey, "JSON: a key is missing",
               std::string("expected \"") + theKey + "\" at member " + std::to_string(aMember) + " of " +
                   printable(theLine));
    return aRoot.members[aMember++].second;
  };
  if (theLineNumber > 0)
  {
    const JsonValue& aLine = aNext("line");
    FUZZ_CHECK(aLine.type == JsonValue::Type::Number && aLine.text == std::to_string(theLineNumber),
               "JSON: \"line\" is not the line number",
               std::string(aLine.text) + " for line " + std::to_string(theLineNumber));
  }
  theTexts.assign(static_cast<std::size_t>(valueCount(theOutput)), std::string_view());
  bool hasEuler = false;
  for (std::size_t aForm = 0; aForm < theOutput.forms.size(); ++aForm)
  {
    const Form& anOutForm = theOutput.forms[aForm];
    const int anOffset = formOffset(theOutput, aForm);
    const double* aValues = theRecord.values + anOffset;
    std::vector<std::string_view> aFormTexts;
    switch (anOutForm.kind)
    {
    case Kind::Quat:
      checkJsonNumbers(aNext("quat"), aValues, 4, theOutput.style, &aFormTexts);
      break;
    case Kind::QuatWxyz:
      checkJsonNumbers(aNext("quat_wxyz"), aValues, 4, theOutput.style, &aFormTexts);
      break;
    case Kind::Matrix:
    {
      const JsonValue& aMatrix = aNext("matrix");
      FUZZ_CHECK(aMatrix.type == JsonValue::Type::Array && aMatrix.items.size() == 3, "JSON: \"matrix\" is not 3 rows");
      for (int aRow = 0; aRow < 3; ++aRow)
      {
        checkJsonNumbers(aMatrix.items[aRow], aValues + 3 * aRow, 3, theOutput.style, &aFormTexts);
      }
      break;
    }
    case Kind::AxisAngle:
    {
      const JsonValue& anAxisAngle = aNext("axis_angle");
      FUZZ_CHECK(anAxisAngle.type == JsonValue::Type::Object && anAxisAngle.members.size() == 2 &&
                     anAxisAngle.members[0].first == "axis" && anAxisAngle.members[1].first == "angle",
                 "JSON: \"axis_angle\" is not {\"axis\":[...],\"angle\":...}");
      checkJsonNumbers(anAxisAngle.members[0].second, aValues, 3, theOutput.style, &aFormTexts);
      JsonValue anAngle;
      anAngle.type = JsonValue::Type::Array;
      anAngle.items.push_back(anAxisAngle.members[1].second);
      checkJsonNumbers(anAngle, aValues + 3, 1, theOutput.style, &aFormTexts);
      break;
    }
    case Kind::Euler:
      hasEuler = true;
      break;
    }
    for (std::size_t anIndex = 0; anIndex < aFormTexts.size(); ++anIndex)
    {
      theTexts[anOffset + anIndex] = aFormTexts[anIndex];
    }
  }
  if (hasEuler)
  {
    const JsonValue& anEuler = aNext("euler");
    FUZZ_CHECK(anEuler.type == JsonValue::Type::Object, "JSON: \"euler\" is not an object");
    std::size_t anEulerMember = 0;
    for (std::size_t aForm = 0; aForm < theOutput.forms.size(); ++aForm)
    {
      const Form& anOutForm = theOutput.forms[aForm];
      if (anOutForm.kind != Kind::Euler)
      {
        continue;
      }
      FUZZ_CHECK(anEulerMember < anEuler.members.size() &&
                     anEuler.members[anEulerMember].first == sequenceName(anOutForm.sequence),
                 "JSON: a sequence is missing from \"euler\"", sequenceName(anOutForm.sequence));
      std::vector<std::string_view> aFormTexts;
      const int anOffset = formOffset(theOutput, aForm);
      checkJsonNumbers(anEuler.members[anEulerMember++].second, theRecord.values + anOffset, 3, theOutput.style,
                       &aFormTexts);
      for (std::size_t anIndex = 0; anIndex < aFormTexts.size(); ++anIndex)
      {
        theTexts[anOffset + anIndex] = aFormTexts[anIndex];
      }
    }
    FUZZ_CHECK(anEulerMember == anEuler.members.size(), "JSON: \"euler\" has members no form asked for");
  }
  const JsonValue& aUnit = aNext("unit");
  FUZZ_CHECK(aUnit.type == JsonValue::Type::String && aUnit.text == (theOutput.degrees ? "deg" : "rad"),
             "JSON: \"unit\" is wrong", std::string(aUnit.text));
  FUZZ_CHECK(aMember == aRoot.members.size(), "JSON: the record has keys no form asked for", printable(theLine));
}

// ---- text records ----

//! A text record line: valueCount right-aligned columns of numberWidth, one blank apart, each reading back.
void checkTextRecord(std::string_view theLine, const Record& theRecord, const OutputSettings& theOutput,
                     std::vector<std::string_view>& theTexts)
{
  const int aCount = valueCount(theOutput);
  const std::size_t aWidth = static_cast<std::size_t>(numberWidth(theOutput.style));
  FUZZ_CHECK(theLine.size() == aCount * aWidth + (aCount - 1) + 1, "text: the record is not aligned in its columns",
             std::to_string(theLine.size()) + " bytes for " + std::to_string(aCount) + " columns of " +
                 std::to_string(aWidth) + ": " + printable(theLine));
  theTexts.clear();
  for (int anIndex = 0; anIndex < aCount; ++anIndex)
  {
    const std::string_view aColumn = theLine.substr(anIndex * (aWidth + 1), aWidth);
    const std::size_t aStart = aColumn.find_first_not_of(' ');
    FUZZ_CHECK(aStart != std::string::npos && aColumn.find(' ', aStart) == std::string::npos &&
                   (anIndex + 1 == aCount || theLine[anIndex * (aWidth + 1) + aWidth] == ' '),
               "text: a column is not one right-aligned number", printable(theLine));
    theTexts.push_back(aColumn.substr(aStart));
    checkNumber(theTexts.back(), theRecord.values[anIndex], theOutput.style, "text record");
  }
}

//! The labelled block of the command-line mode: a line per form (three for a matrix), labels padded to one
//! width, then the columns.
void checkBlock(const Record& theRecord, const OutputSettings& theOutput)
{
  std::string aBlock;
  formatBlock(aBlock, theRecord, theOutput);
  FUZZ_CHECK(!aBlock.empty() && aBlock.back() == '\n', "block: does not end with a complete line", printable(aBlock));
  const std::size_t aWidth = static_cast<std::size_t>(numberWidth(theOutput.style));
  std::size_t aPos = 0;
  std::size_t aLabelWidth = std::string::npos;
  const double* aValues = theRecord.values;
  for (const Form& aForm : theOutput.forms)
  {
    const int aCount = fieldCount(aForm.kind);
    const int aPerLine = aForm.kind == Kind::Matrix ? 3 : aCount;
    for (int aFirst = 0; aFirst < aCount; aFirst += aPerLine)
    {
      const std::size_t anEnd = aBlock.find('\n', aPos);
      FUZZ_CHECK(anEnd != std::string::npos, "block: fewer lines than forms", printable(aBlock));
      const std::string_view aLine = std::string_view(aBlock).substr(aPos, anEnd - aPos);
      aPos = anEnd + 1;
      FUZZ_CHECK(isPrintableAscii(aLine), "block: a line holds bytes outside printable ASCII", printable(aLine));
      const std::size_t aNumbers = aPerLine * (aWidth + 1);
      FUZZ_CHECK(aLine.size() > aNumbers, "block: a line is shorter than its columns", printable(aLine));
      const std::size_t aLabel = aLine.size() - aNumbers;
      FUZZ_CHECK(aLabelWidth == std::string::npos || aLabel == aLabelWidth, "block: labels of different widths",
                 printable(aBlock));
      aLabelWidth = aLabel;
      const bool isLabelBlank = aLine.find_first_not_of(' ') >= aLabel;
      FUZZ_CHECK(isLabelBlank == (aFirst > 0), "block: a label is missing or repeated", printable(aLine));
      for (int anIndex = 0; anIndex < aPerLine; ++anIndex)
      {
        const std::string_view aColumn = aLine.substr(aLabel + anIndex * (aWidth + 1), aWidth + 1);
        const std::size_t aStart = aColumn.find_first_not_of(' ');
        FUZZ_CHECK(aColumn[0] == ' ' && aStart != std::string::npos && aColumn.find(' ', aStart) == std::string::npos,
                   "block: a column is not one right-aligned number", printable(aLine));
        checkNumber(aColumn.substr(aStart), aValues[aFirst + anIndex], theOutput.style, "block");
      }
    }
    aValues += aCount;
  }
  FUZZ_CHECK(aPos == aBlock.size(), "block: more lines than forms", printable(aBlock));
}

//! A printed exact quaternion fed back as input gives the same record (gprot takes a quaternion as it is,
//! and every output is a function of the quaternion alone).
void checkQuaternionRoundTrip(const Conversion& theConversion, const Record& theRecord,
                              const std::vector<std::string_view>& theTexts, const std::string& theRecordText,
                              long long theLineNumber)
{
  if (!isExactStyle(theConversion.output.style))
  {
    return;
  }
  for (std::size_t aForm = 0; aForm < theConversion.output.forms.size(); ++aForm)
  {
    const Kind aKind = theConversion.output.forms[aForm].kind;
    if (aKind != Kind::Quat && aKind != Kind::QuatWxyz)
    {
      continue;
    }
    const int anOffset = formOffset(theConversion.output, aForm);
    std::string aLine;
    for (int anIndex = 0; anIndex < 4; ++anIndex)
    {
      aLine += theTexts[anOffset + anIndex];
      aLine += anIndex < 3 ? " " : "";
    }
    Conversion aBack = theConversion;
    aBack.from = theConversion.output.forms[aForm];
    Record aRecord;
    InputError anError;
    const RecordStatus aStatus = convertRecord(aLine.data(), aLine.data() + aLine.size(), aBack, aRecord, anError);
    FUZZ_CHECK(aStatus == RecordStatus::Ok, "a printed quaternion is refused as input",
               "\"" + aLine + "\": " + printable(anError.message));
    const int aCount = valueCount(theConversion.output);
    for (int anIndex = 0; anIndex < aCount; ++anIndex)
    {
      FUZZ_CHECK(sameBits(aRecord.values[anIndex], theRecord.values[anIndex]),
                 "the printed quaternion, fed back, gives other bits",
                 "value " + std::to_string(anIndex) + ": " + hexOf(aRecord.values[anIndex]) + " instead of " +
                     hexOf(theRecord.values[anIndex]) + " from \"" + aLine + "\"");
    }
    std::string aText;
    formatLine(aText, aRecord, aBack.output, theLineNumber);
    FUZZ_CHECK(aText == theRecordText, "the printed quaternion, fed back, prints another record");
  }
}

// ---- messages ----

//! gprot(1)'s quoting, written again here: printable ASCII but '\\' and '"' as they are, every other byte
//! as \xNN, 40 bytes, then "... (N bytes)" after the closing quote.
std::string expectedQuote(const char* theBegin, const char* theEnd)
{
  const std::size_t aLength = static_cast<std::size_t>(theEnd - theBegin);
  std::string aText = "\"";
  for (std::size_t anIndex = 0; anIndex < aLength && anIndex < 40; ++anIndex)
  {
    const unsigned char aChar = static_cast<unsigned char>(theBegin[anIndex]);
    if (aChar >= 0x20 && aChar <= 0x7e && aChar != '\\' && aChar != '"')
    {
      aText += static_cast<char>(aChar);
    }
    else
    {
      char aHex[8];
      std::snprintf(aHex, sizeof(aHex), "\\x%02x", aChar);
      aText += aHex;
    }
  }
  aText += '"';
  if (aLength > 40)
  {
    aText += "... (" + std::to_string(aLength) + " bytes)";
  }
  return aText;
}

//! The fields of a line as gprot separates them (blank, tab, comma, CR; '#' ends the line).
std::vector<std::pair<const char*, const char*>> tokens(const char* theBegin, const char* theEnd)
{
  std::vector<std::pair<const char*, const char*>> aTokens;
  const char* aCursor = theBegin;
  const auto isBreak = [](char theChar)
  { return theChar == ' ' || theChar == '\t' || theChar == ',' || theChar == '\r' || theChar == '#'; };
  while (aCursor < theEnd && *aCursor != '#')
  {
    if (isBreak(*aCursor))
    {
      ++aCursor;
      continue;
    }
    const char* aStart = aCursor;
    while (aCursor < theEnd && !isBreak(*aCursor))
    {
      ++aCursor;
    }
    aTokens.emplace_back(aStart, aCursor);
  }
  return aTokens;
}

void checkMessage(const std::string& theMessage, const std::string& thePrefix)
{
  FUZZ_CHECK(theMessage.size() >= 2 && theMessage.back() == '\n' && theMessage.find('\n') == theMessage.size() - 1,
             "a message is not one line", printable(theMessage));
  FUZZ_CHECK(isPrintableAscii(theMessage.substr(0, theMessage.size() - 1)),
             "a message holds bytes outside printable ASCII", printable(theMessage));
  FUZZ_CHECK(theMessage.size() <= kMaxMessageLine, "a message is too long", printable(theMessage));
  FUZZ_CHECK(theMessage.compare(0, thePrefix.size(), thePrefix) == 0, "a message does not start with its line",
             printable(theMessage));
}

//! The message of a refused line: its form and, for a bad number, the quoting of that field.
void checkRefusal(const char* theBegin, const char* theEnd, const Form& theFrom, const InputError& theError,
                  long long theLineNumber, const std::string& theMessage)
{
  checkMessage(theMessage, "gprot: line " + std::to_string(theLineNumber));
  const int aFields = fieldCount(theFrom.kind);
  FUZZ_CHECK(theError.firstField >= 0 && theError.firstField <= theError.lastField && theError.lastField <= aFields,
             "a refusal names fields the form does not have",
             std::to_string(theError.firstField) + "-" + std::to_string(theError.lastField));
  if (theError.firstField > 0 && theError.firstField == theError.lastField && !theError.message.empty() &&
      theError.message[0] == '"')
  {
    const auto aTokens = tokens(theBegin, theEnd);
    FUZZ_CHECK(static_cast<int>(aTokens.size()) >= theError.firstField,
               "a refusal names a field the line does not have");
    const auto& aToken = aTokens[theError.firstField - 1];
    const std::string aQuote = expectedQuote(aToken.first, aToken.second);
    FUZZ_CHECK(theError.message.compare(0, aQuote.size(), aQuote) == 0, "a bad field is not quoted as gprot(1) says",
               "expected " + aQuote + ", message " + printable(theError.message));
  }
}

// ---- the line read again, by strtod ----

//! How C's strtod reads a field, in gprot's terms (the message a refused field must give).
enum class Reading
{
  Number,
  NotANumber, //!< strtod does not read the whole field (or would skip a leading blank gprot keeps)
  OutOfRange, //!< overflow to infinity, or underflow to zero
  NotFinite   //!< "inf", "nan" and the like
};

Reading readWithStrtod(const char* theBegin, const char* theEnd, double& theValue)
{
  const std::string aField(theBegin, theEnd);
  if (aField.empty() || std::isspace(static_cast<unsigned char>(aField[0])))
  {
    return Reading::NotANumber;
  }
  char* anEnd = nullptr;
  errno = 0;
  theValue = std::strtod(aField.c_str(), &anEnd);
  if (anEnd != aField.c_str() + aField.size()) // also a NUL inside the field
  {
    return Reading::NotANumber;
  }
  if (errno == ERANGE && (theValue == 0.0 || std::isinf(theValue)))
  {
    return Reading::OutOfRange;
  }
  return std::isfinite(theValue) ? Reading::Number : Reading::NotFinite;
}

const char* readingName(Reading theReading)
{
  switch (theReading)
  {
  case Reading::Number:
    return "a number";
  case Reading::NotANumber:
    return "not a number";
  case Reading::OutOfRange:
    return "out of range";
  case Reading::NotFinite:
    return "not finite";
  }
  return "?";
}

bool endsWith(const std::string& theText, const char* theEnd)
{
  const std::size_t aLength = std::strlen(theEnd);
  return theText.size() >= aLength && theText.compare(theText.size() - aLength, aLength, theEnd) == 0;
}

//! The outcome of a line from an independent reading: the fields split at separators and read by strtod.
//! A converted line must have the form's count of numbers, and the same numbers written as %a must give the
//! same record; a refused line must be refused for its first field strtod does not read (within the form's
//! count), else for the count, else (count and numbers fine) for the rotation.
void checkAgainstStrtod(const char* theBegin, const char* theEnd, const Conversion& theConversion,
                        RecordStatus theStatus, const InputError& theError, const Record& theRecord)
{
  const auto aFields = tokens(theBegin, theEnd);
  const int aNeeded = fieldCount(theConversion.from.kind);
  const int aCount = static_cast<int>(aFields.size());
  int aFirstBad = -1;
  Reading aBadReading = Reading::Number;
  std::string aCanonical;
  for (int anIndex = 0; anIndex < aCount && anIndex < aNeeded; ++anIndex)
  {
    double aValue = 0.0;
    const Reading aReading = readWithStrtod(aFields[anIndex].first, aFields[anIndex].second, aValue);
    if (aReading != Reading::Number)
    {
      aFirstBad = anIndex;
      aBadReading = aReading;
      break;
    }
    aCanonical += hexOf(aValue) + " ";
  }
  if (aCount == 0)
  {
    FUZZ_CHECK(theStatus == RecordStatus::Blank, "a line without fields is not taken for a blank one",
               printable(theBegin, theEnd));
    return;
  }
  FUZZ_CHECK(theStatus != RecordStatus::Blank, "a line with fields is taken for a blank one",
             printable(theBegin, theEnd));
  if (aFirstBad >= 0)
  {
    FUZZ_CHECK(theStatus == RecordStatus::Bad, "gprot reads a field that strtod does not",
               "field " + std::to_string(aFirstBad + 1) + " is " + readingName(aBadReading) +
                   " for strtod: " + printable(theBegin, theEnd));
    FUZZ_CHECK(theError.firstField == aFirstBad + 1 && theError.lastField == aFirstBad + 1,
               "a line is refused for another field than the first strtod does not read",
               "strtod: field " + std::to_string(aFirstBad + 1) + " (" + readingName(aBadReading) +
                   "), gprot: " + printable(theError.message) + " in " + printable(theBegin, theEnd));
    const char* const anExpected = aBadReading == Reading::NotANumber   ? " is not a number"
                                   : aBadReading == Reading::OutOfRange ? " is out of the range of a double"
                                                                        : " is not a finite number";
    FUZZ_CHECK(endsWith(theError.message, anExpected), "a bad field is refused for another reason than strtod's",
               std::string("strtod: ") + readingName(aBadReading) + ", gprot: " + printable(theError.message));
    return;
  }
  if (aCount != aNeeded)
  {
    FUZZ_CHECK(theStatus == RecordStatus::Bad && theError.firstField == 0 &&
                   theError.message.find(aCount > aNeeded ? "more than " : " needs ") != std::string::npos,
               "a line with the wrong count of numbers is not refused for its count",
               std::to_string(aCount) + " fields: " + printable(theBegin, theEnd) + ": " + printable(theError.message));
    return;
  }
  if (theStatus == RecordStatus::Bad)
  {
    FUZZ_CHECK(theError.message.empty() || theError.message[0] != '"',
               "a line of numbers strtod reads is refused for a number",
               printable(theBegin, theEnd) + ": " + printable(theError.message));
    return;
  }
  // Converted: strtod's numbers, written exactly, must give the same record.
  Record aRecord;
  InputError anError;
  const RecordStatus aStatus =
      convertRecord(aCanonical.data(), aCanonical.data() + aCanonical.size(), theConversion, aRecord, anError);
  FUZZ_CHECK(aStatus == RecordStatus::Ok, "strtod's numbers of a converted line are refused",
             aCanonical + ": " + printable(anError.message));
  const int aTotal = valueCount(theConversion.output);
  for (int anIndex = 0; anIndex < aTotal; ++anIndex)
  {
    FUZZ_CHECK(sameBits(aRecord.values[anIndex], theRecord.values[anIndex]),
               "gprot reads a number to other bits than strtod",
               printable(theBegin, theEnd) + " as " + aCanonical + ": value " + std::to_string(anIndex) + " " +
                   hexOf(theRecord.values[anIndex]) + " instead of " + hexOf(aRecord.values[anIndex]));
  }
}

// ---- the run ----

struct Captured
{
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* file = nullptr;

  Captured() : file(open_memstream(&data, &size)) {}
  ~Captured() { std::free(data); }
  std::string text()
  {
    std::fflush(file);
    return std::string(data, size);
  }
  void close()
  {
    std::fclose(file);
    file = nullptr;
  }
};

int runOne(const std::uint8_t* theData, std::size_t theSize)
{
  std::uint8_t anOptions[kOptionBytes] = {};
  std::memcpy(anOptions, theData, theSize < kOptionBytes ? theSize : kOptionBytes);
  Setup aSetup = decodeOptions(anOptions);
  gCurrentSetup = &aSetup;
  const char* anInput = reinterpret_cast<const char*>(theData) + (theSize < kOptionBytes ? theSize : kOptionBytes);
  const char* anInputEnd = reinterpret_cast<const char*>(theData) + theSize;
  Conversion& aConversion = aSetup.conversion;

  if (aSetup.isToFromInput)
  {
    const char* aNewline = static_cast<const char*>(std::memchr(anInput, '\n', anInputEnd - anInput));
    const char* aListEnd = aNewline != nullptr ? aNewline : anInputEnd;
    aSetup.toList.assign(anInput, aListEnd);
    anInput = aNewline != nullptr ? aNewline + 1 : anInputEnd;
    aSetup.commandLine += " (--to " + quoteField(aSetup.toList) + ")";
  }
  std::string aToError;
  if (!parseFormList(aSetup.toList, aConversion.output.forms, aToError))
  {
    checkMessage("gprot: --to: " + aToError + "\n", "gprot: --to: ");
    FUZZ_CHECK(aSetup.isToFromInput, "a --to list built from known forms is refused", aToError);
    gCurrentSetup = nullptr;
    return 0;
  }
  FUZZ_CHECK(!aConversion.output.forms.empty(), "a --to list gives no form");

  // gprot's batch loop, on the rest of the input.
  std::FILE* anIn = fmemopen(const_cast<char*>(anInput), static_cast<std::size_t>(anInputEnd - anInput), "r");
  FUZZ_CHECK(anIn != nullptr, "fmemopen failed");
  Captured anOut;
  Captured anErr;
  const int aCode = runBatch(anIn, anOut.file, anErr.file, aConversion, aSetup.batch);
  std::fclose(anIn);
  const std::string anOutText = anOut.text();
  const std::string anErrText = anErr.text();
  anOut.close();
  anErr.close();

  // The model: every line on its own.
  std::string anExpectedOut;
  std::string anExpectedErr;
  if (aSetup.batch.header && !aConversion.output.json)
  {
    formatHeader(anExpectedOut, aConversion.output);
    FUZZ_CHECK(anExpectedOut.size() > 1 && anExpectedOut[0] == '#' && anExpectedOut.back() == '\n' &&
                   anExpectedOut.find('\n') + 1 == anExpectedOut.size() &&
                   isPrintableAscii(anExpectedOut.substr(0, anExpectedOut.size() - 1)),
               "--header: not one '#' line", printable(anExpectedOut));
  }
  long long aLineNumber = 0;
  long long aRefused = 0;
  const char* aCursor = anInput;
  while (aCursor < anInputEnd)
  {
    const char* aNewline = static_cast<const char*>(std::memchr(aCursor, '\n', anInputEnd - aCursor));
    const char* aLineEnd = aNewline != nullptr ? aNewline : anInputEnd;
    const char* aLine = aCursor;
    aCursor = aNewline != nullptr ? aNewline + 1 : anInputEnd;
    ++aLineNumber;
    Record aRecord;
    InputError anError;
    RecordStatus aStatus = RecordStatus::Bad;
    if (static_cast<std::size_t>(aLineEnd - aLine) > aSetup.batch.maxLineLength)
    {
      anError.message = "longer than " + std::to_string(aSetup.batch.maxLineLength) + " characters";
    }
    else
    {
      aStatus = convertRecord(aLine, aLineEnd, aConversion, aRecord, anError);
    }
    if (static_cast<std::size_t>(aLineEnd - aLine) <= aSetup.batch.maxLineLength)
    {
      checkAgainstStrtod(aLine, aLineEnd, aConversion, aStatus, anError, aRecord);
    }
    if (aStatus == RecordStatus::Blank)
    {
      continue;
    }
    if (aStatus == RecordStatus::Bad)
    {
      const std::string aMessage = errorMessage(aLineNumber, aConversion.from, anError);
      checkRefusal(aLine, aLineEnd, aConversion.from, anError, aLineNumber, aMessage);
      anExpectedErr += aMessage;
      ++aRefused;
      if (!aSetup.batch.keepGoing)
      {
        break;
      }
      continue;
    }
    std::string aText;
    formatLine(aText, aRecord, aConversion.output, aLineNumber);
    FUZZ_CHECK(!aText.empty() && aText.back() == '\n' && aText.find('\n') + 1 == aText.size(),
               "a converted line gives other than one line", printable(aText));
    FUZZ_CHECK(isPrintableAscii(aText.substr(0, aText.size() - 1)), "a record holds bytes outside printable ASCII",
               printable(aText));
    std::vector<std::string_view> aTexts;
    const std::string_view aBody = std::string_view(aText).substr(0, aText.size() - 1);
    if (aConversion.output.json)
    {
      checkJsonRecord(aBody, aRecord, aConversion.output, aLineNumber, aTexts);
    }
    else
    {
      checkTextRecord(aText, aRecord, aConversion.output, aTexts);
    }
    checkQuaternionRoundTrip(aConversion, aRecord, aTexts, aText, aLineNumber);
    checkBlock(aRecord, aConversion.output);
    anExpectedOut += aText;
  }
  if (aSetup.batch.keepGoing && aRefused > 0)
  {
    anExpectedErr += "gprot: " + std::to_string(aRefused) + " of " + std::to_string(aLineNumber) + " lines refused\n";
  }
  const int anExpectedCode = aRefused > 0 ? kExitBadInput : kExitOk;
  FUZZ_CHECK(aCode == anExpectedCode, "the exit status is not the model's",
             std::to_string(aCode) + " instead of " + std::to_string(anExpectedCode));
  FUZZ_CHECK(anOutText == anExpectedOut, "stdout is not the records of the converted lines",
             "stdout " + printable(anOutText) + "\ngprot fuzz: model  " + printable(anExpectedOut));
  FUZZ_CHECK(anErrText == anExpectedErr, "stderr is not the messages of the refused lines",
             "stderr " + printable(anErrText) + "\ngprot fuzz: model  " + printable(anExpectedErr));
  gCurrentSetup = nullptr;
  return 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* theData, std::size_t theSize)
{
  return runOne(theData, theSize);
}
