// gprot: converts a rotation between quaternion, matrix, axis-angle and the 26 Euler-angle conventions of
// OCCT's gp_EulerSequence, computed by TKMath-lite's gp_Quaternion (bit for bit what OCCT 7.6.3 gives).
// One rotation from the command line, or one per line from standard input, streamed in constant memory.
#include "GprotFormat.hxx"
#include "GprotRotation.hxx"

#include <Standard_Failure.hxx>

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#ifndef GPROT_VERSION
#define GPROT_VERSION "unknown"
#endif

namespace
{

using namespace gprot;

//! Exit codes (documented in gprot(1), EXIT STATUS).
enum ExitCode
{
  kExitOk = 0,       //!< every rotation converted
  kExitBadInput = 1, //!< a rotation could not be read or is not a rotation
  kExitUsage = 2,    //!< the command line is wrong
  kExitIo = 3        //!< reading standard input or writing standard output failed
};

//! Input lines longer than this are refused (constant memory whatever the input).
constexpr std::size_t kMaxLineLength = 65535;

//! Lines between two looks at the clock for --progress.
constexpr long long kProgressStride = 8192;

//! Seconds between two --progress reports.
constexpr double kProgressInterval = 1.0;

const char* const kUsage =
    "usage: gprot --from FORM [--to FORMS] [options] [VALUES...]\n"
    "\n"
    "Converts a rotation between quaternion, 3x3 matrix, axis-angle and the 26 Euler-angle\n"
    "conventions of OCCT's gp_EulerSequence, with the bits OCCT 7.6.3's gp_Quaternion gives.\n"
    "With VALUES, converts that one rotation; without, reads one rotation per line from\n"
    "standard input and writes one line per rotation.\n"
    "\n"
    "Forms (FORM, and the comma-separated list FORMS):\n"
    "  quat              x y z w (the order of gp_Quaternion(x, y, z, w)); any non-zero length\n"
    "  quat-wxyz         w x y z\n"
    "  matrix            m11 m12 m13 m21 m22 m23 m31 m32 m33 (row by row); must be a rotation,\n"
    "                    see --tol\n"
    "  axis-angle        x y z angle (any non-zero axis length)\n"
    "  euler:SEQ         alpha beta gamma, as gp_Quaternion::SetEulerAngles(SEQ, alpha, beta, gamma);\n"
    "                    SEQ is a gp_EulerSequence name, with or without gp_, any case:\n"
    "                    gp_EulerAngles, gp_YawPitchRoll, gp_Extrinsic_XYZ ... gp_Intrinsic_ZYZ\n"
    "                    (gprot --list-sequences); \"euler:\" may be left out\n"
    "  euler:all         (output only) all 26 sequences, in enum order\n"
    "  all               (output only) quat,matrix,axis-angle,euler:all (the default --to)\n"
    "\n"
    "Options:\n"
    "  --from FORM       the form of the input (required)\n"
    "  --to FORMS        the forms to print, in this order (default: all)\n"
    "  --deg, --rad      angles in degrees or radians, input and output (default: radians)\n"
    "  --json            one JSON object per rotation and line (default: aligned text)\n"
    "  --digits N        N significant digits, 1..17 (text default 12; JSON default: the\n"
    "                    shortest decimal that reads back to the same double)\n"
    "  --exact           17 significant digits (%.17g): reads back to the same double\n"
    "  --hex             C99 hexadecimal floating point (%a), exact; JSON gets strings\n"
    "  --tol T           matrix input: largest accepted entry of |M^T M - I| (default 2e-6)\n"
    "  --header          text batch output: first a '#' line naming the columns\n"
    "  --keep-going      batch: report a bad line on stderr, skip it and go on (exit 1 at the end)\n"
    "  --progress        batch: lines done and lines per second on stderr, once a second\n"
    "  --list-sequences  print the 26 sequence names and exit\n"
    "  --help, --version\n"
    "\n"
    "Numbers are separated by blanks or commas and may be decimal or %a hexadecimal; in batch\n"
    "input, '#' starts a comment and blank lines are skipped. A bad value is reported on stderr\n"
    "with its line and field, and no partial line is written. Exit status: 0 ok, 1 bad input,\n"
    "2 bad command line, 3 I/O error.\n"
    "\n"
    "Examples:\n"
    "  gprot --from axis-angle 1 0 0 90 --deg --to matrix,euler:gp_YawPitchRoll\n"
    "  gprot --from YawPitchRoll --deg --to quat --json 30 0 0\n"
    "  gprot --from matrix --to axis-angle --deg < matrices.txt > axes.txt\n"
    "\n"
    "See gprot(1).\n";

//! Everything the command line sets.
struct Options
{
  Form from;
  bool hasFrom = false;
  OutputSettings output;
  InputSettings input;
  bool hasDigits = false;
  bool header = false;
  bool keepGoing = false;
  bool progress = false;
  std::vector<std::string> values;
};

[[noreturn]] void usageError(const std::string& theMessage)
{
  std::fprintf(stderr, "gprot: %s\ngprot: try gprot --help\n", theMessage.c_str());
  std::exit(kExitUsage);
}

void addForm(std::vector<Form>& theForms, const Form& theForm)
{
  for (const Form& anExisting : theForms)
  {
    if (anExisting.kind == theForm.kind && (theForm.kind != Kind::Euler || anExisting.sequence == theForm.sequence))
    {
      return; // asked twice: printed once
    }
  }
  theForms.push_back(theForm);
}

void addAllEuler(std::vector<Form>& theForms)
{
  for (int anIndex = 0; anIndex < kSequenceCount; ++anIndex)
  {
    Form aForm;
    aForm.kind = Kind::Euler;
    aForm.sequence = static_cast<gp_EulerSequence>(anIndex);
    addForm(theForms, aForm);
  }
}

void parseToList(const std::string& theList, std::vector<Form>& theForms)
{
  std::size_t aStart = 0;
  while (aStart <= theList.size())
  {
    std::size_t anEnd = theList.find(',', aStart);
    if (anEnd == std::string::npos)
    {
      anEnd = theList.size();
    }
    const std::string anItem = theList.substr(aStart, anEnd - aStart);
    std::string aLower = anItem;
    for (char& aChar : aLower)
    {
      aChar = static_cast<char>(std::tolower(static_cast<unsigned char>(aChar)));
    }
    if (aLower == "all")
    {
      Form aForm;
      aForm.kind = Kind::Quat;
      addForm(theForms, aForm);
      aForm.kind = Kind::Matrix;
      addForm(theForms, aForm);
      aForm.kind = Kind::AxisAngle;
      addForm(theForms, aForm);
      addAllEuler(theForms);
    }
    else if (aLower == "euler:all" || aLower == "euler")
    {
      addAllEuler(theForms);
    }
    else if (anItem.empty())
    {
      usageError("--to: empty item in \"" + theList + "\"");
    }
    else
    {
      Form aForm;
      std::string anError;
      if (!parseForm(anItem, aForm, anError))
      {
        usageError("--to: " + anError);
      }
      addForm(theForms, aForm);
    }
    aStart = anEnd + 1;
  }
}

bool looksLikeNumber(const char* theArg)
{
  const char aFirst = theArg[0];
  if (aFirst == '-' || aFirst == '+')
  {
    return std::isdigit(static_cast<unsigned char>(theArg[1])) || theArg[1] == '.';
  }
  return true; // not an option: a value (checked when read)
}

Options parseCommandLine(int theArgc, char** theArgv)
{
  Options anOptions;
  bool isValuesOnly = false;
  std::string aToList = "all";
  for (int anIndex = 1; anIndex < theArgc; ++anIndex)
  {
    std::string anArg = theArgv[anIndex];
    if (isValuesOnly || looksLikeNumber(anArg.c_str()))
    {
      anOptions.values.push_back(anArg);
      continue;
    }
    std::string aValue;
    bool hasInlineValue = false;
    const std::size_t anEquals = anArg.find('=');
    if (anArg.compare(0, 2, "--") == 0 && anEquals != std::string::npos)
    {
      aValue = anArg.substr(anEquals + 1);
      anArg = anArg.substr(0, anEquals);
      hasInlineValue = true;
    }
    const auto aNextValue = [&]() -> std::string
    {
      if (hasInlineValue)
      {
        return aValue;
      }
      if (anIndex + 1 >= theArgc)
      {
        usageError(anArg + " needs a value");
      }
      return theArgv[++anIndex];
    };
    if (anArg == "--")
    {
      isValuesOnly = true;
    }
    else if (anArg == "--help" || anArg == "-h")
    {
      std::fputs(kUsage, stdout);
      std::exit(kExitOk);
    }
    else if (anArg == "--version")
    {
      std::printf("gprot %s (TKMath-lite: OCCT 7.6.3 gp_Quaternion, bit for bit)\n", GPROT_VERSION);
      std::exit(kExitOk);
    }
    else if (anArg == "--list-sequences")
    {
      for (int aSeq = 0; aSeq < kSequenceCount; ++aSeq)
      {
        std::printf("%s\n", sequenceName(static_cast<gp_EulerSequence>(aSeq)));
      }
      std::exit(kExitOk);
    }
    else if (anArg == "--from")
    {
      std::string anError;
      const std::string aName = aNextValue();
      if (aName == "all" || aName == "euler:all")
      {
        usageError("--from: \"" + aName + "\" is an output list, not one input form");
      }
      if (!parseForm(aName, anOptions.from, anError))
      {
        usageError("--from: " + anError);
      }
      anOptions.hasFrom = true;
    }
    else if (anArg == "--to")
    {
      aToList = aNextValue();
    }
    else if (anArg == "--deg")
    {
      anOptions.input.degrees = anOptions.output.degrees = true;
    }
    else if (anArg == "--rad")
    {
      anOptions.input.degrees = anOptions.output.degrees = false;
    }
    else if (anArg == "--json")
    {
      anOptions.output.json = true;
    }
    else if (anArg == "--digits")
    {
      const std::string aText = aNextValue();
      char* anEnd = nullptr;
      const long aDigits = std::strtol(aText.c_str(), &anEnd, 10);
      if (aText.empty() || *anEnd != '\0' || aDigits < 1 || aDigits > 17)
      {
        usageError("--digits: \"" + aText + "\" is not a whole number from 1 to 17");
      }
      anOptions.output.style.notation = NumberStyle::Notation::Digits;
      anOptions.output.style.digits = static_cast<int>(aDigits);
      anOptions.hasDigits = true;
    }
    else if (anArg == "--exact")
    {
      anOptions.output.style.notation = NumberStyle::Notation::Digits;
      anOptions.output.style.digits = 17;
      anOptions.hasDigits = true;
    }
    else if (anArg == "--hex")
    {
      anOptions.output.style.notation = NumberStyle::Notation::Hex;
      anOptions.hasDigits = true;
    }
    else if (anArg == "--tol")
    {
      const std::string aText = aNextValue();
      char* anEnd = nullptr;
      const double aTol = std::strtod(aText.c_str(), &anEnd);
      if (aText.empty() || *anEnd != '\0' || !(aTol >= 0.0) || !std::isfinite(aTol))
      {
        usageError("--tol: \"" + aText + "\" is not a finite number >= 0");
      }
      anOptions.input.orthoTolerance = aTol;
    }
    else if (anArg == "--header")
    {
      anOptions.header = true;
    }
    else if (anArg == "--keep-going")
    {
      anOptions.keepGoing = true;
    }
    else if (anArg == "--progress")
    {
      anOptions.progress = true;
    }
    else
    {
      usageError("unknown option " + anArg);
    }
  }
  if (!anOptions.hasFrom)
  {
    usageError("--from FORM is required (quat, quat-wxyz, matrix, axis-angle or euler:<sequence>)");
  }
  parseToList(aToList, anOptions.output.forms);
  if (!anOptions.hasDigits && anOptions.output.json)
  {
    anOptions.output.style.notation = NumberStyle::Notation::Shortest;
  }
  return anOptions;
}

//! Where a record came from, for messages: "line 12" or "command line".
struct Origin
{
  long long line = 0; //!< 0: the command line
};

void reportError(const Origin& theOrigin, const Form& theForm, const InputError& theError)
{
  std::string aText = "gprot: ";
  aText += theOrigin.line > 0 ? "line " + std::to_string(theOrigin.line) : std::string("command line");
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
  std::fputs(aText.c_str(), stderr);
}

bool isSeparator(char theChar) { return theChar == ' ' || theChar == '\t' || theChar == ',' || theChar == '\r'; }

//! The token quoted in a message (at most 40 characters of it).
std::string quoted(const char* theBegin, const char* theEnd)
{
  return "\"" + std::string(theBegin, std::min<std::size_t>(static_cast<std::size_t>(theEnd - theBegin), 40)) + "\"";
}

//! Reads one number from [theBegin, theEnd): decimal or %a hexadecimal, optional sign.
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
  if (aCursor == theEnd || *aCursor == '+' || *aCursor == '-')
  {
    theError = quoted(theBegin, theEnd) + " is not a number";
    return false;
  }
  double aValue = 0.0;
  const std::from_chars_result aResult = std::from_chars(aCursor, theEnd, aValue, aFormat);
  if (aResult.ec == std::errc::result_out_of_range)
  {
    theError = quoted(theBegin, theEnd) + " is out of the range of a double";
    return false;
  }
  if (aResult.ec != std::errc() || aResult.ptr != theEnd)
  {
    theError = quoted(theBegin, theEnd) + " is not a number";
    return false;
  }
  if (!std::isfinite(aValue))
  {
    theError = quoted(theBegin, theEnd) + " is not a finite number";
    return false;
  }
  theValue = isNegative ? -aValue : aValue;
  return true;
}

enum class RecordStatus
{
  Ok,
  Blank, //!< nothing but blanks and a comment
  Bad
};

//! Reads the numbers of theForm from [theBegin, theEnd) ('#' ends the text), builds the rotation and
//! computes every output form into theRecord.
RecordStatus convertRecord(const char* theBegin, const char* theEnd, const Options& theOptions, Record& theRecord,
                           InputError& theError)
{
  const Form& aForm = theOptions.from;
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
  if (!toQuaternion(aForm, aValues, theOptions.input, aRotation, theError))
  {
    return RecordStatus::Bad;
  }
  try
  {
    double* anOut = theRecord.values;
    for (const Form& anOutForm : theOptions.output.forms)
    {
      fromQuaternion(aRotation, anOutForm, theOptions.output.degrees, anOut);
      anOut += fieldCount(anOutForm.kind);
    }
  }
  catch (const Standard_Failure& aFailure)
  {
    theError.firstField = theError.lastField = 0;
    theError.message = std::string("the library refused the conversion: ") + aFailure.GetMessageString();
    return RecordStatus::Bad;
  }
  const int aTotal = valueCount(theOptions.output);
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

//! Reads standard input line by line through one fixed buffer: memory does not grow with the input.
class LineReader
{
public:
  enum class Status
  {
    Line,
    TooLong, //!< the line (skipped) is longer than kMaxLineLength
    End,
    Error
  };

  explicit LineReader(std::FILE* theFile) : myFile(theFile), myBuffer(kMaxLineLength + 1) {}

  Status next(const char*& theBegin, const char*& theEnd)
  {
    bool isSkipping = false;
    for (;;)
    {
      const char* aData = myBuffer.data();
      if (const void* aNewline = std::memchr(aData + myStart, '\n', myEnd - myStart))
      {
        const std::size_t aLineEnd = static_cast<const char*>(aNewline) - aData;
        theBegin = aData + myStart;
        theEnd = aData + aLineEnd;
        myStart = aLineEnd + 1;
        if (isSkipping)
        {
          return Status::TooLong;
        }
        return Status::Line;
      }
      if (myIsEof)
      {
        if (myStart == myEnd)
        {
          return isSkipping ? Status::TooLong : Status::End;
        }
        theBegin = aData + myStart; // a last line without '\n'
        theEnd = aData + myEnd;
        myStart = myEnd;
        return isSkipping ? Status::TooLong : Status::Line;
      }
      if (myStart > 0)
      {
        std::memmove(myBuffer.data(), aData + myStart, myEnd - myStart);
        myEnd -= myStart;
        myStart = 0;
      }
      if (myEnd == myBuffer.size())
      {
        isSkipping = true; // no '\n' in a full buffer: drop it and look for the end of the line
        myEnd = 0;
      }
      const std::size_t aRead = std::fread(myBuffer.data() + myEnd, 1, myBuffer.size() - myEnd, myFile);
      myEnd += aRead;
      if (aRead == 0)
      {
        if (std::ferror(myFile))
        {
          return Status::Error;
        }
        myIsEof = true;
      }
    }
  }

private:
  std::FILE* myFile;
  std::vector<char> myBuffer;
  std::size_t myStart = 0;
  std::size_t myEnd = 0;
  bool myIsEof = false;
};

//! --progress: lines done and the rate, on stderr, rewritten in place.
class Progress
{
public:
  explicit Progress(bool theIsOn) : myIsOn(theIsOn), myStart(Clock::now()), myLast(myStart) {}

  void tick(long long theLines)
  {
    if (!myIsOn || theLines % kProgressStride != 0)
    {
      return;
    }
    const Clock::time_point aNow = Clock::now();
    if (std::chrono::duration<double>(aNow - myLast).count() >= kProgressInterval)
    {
      myLast = aNow;
      print(theLines, aNow, '\r');
    }
  }

  void finish(long long theLines)
  {
    if (myIsOn)
    {
      print(theLines, Clock::now(), '\n');
    }
  }

private:
  using Clock = std::chrono::steady_clock;

  void print(long long theLines, Clock::time_point theNow, char theEnd)
  {
    const double aSeconds = std::chrono::duration<double>(theNow - myStart).count();
    const double aRate = aSeconds > 0.0 ? static_cast<double>(theLines) / aSeconds : 0.0;
    std::fprintf(stderr, "gprot: %lld lines, %.0f lines/s, %.1f s%c", theLines, aRate, aSeconds, theEnd);
    std::fflush(stderr);
  }

  bool myIsOn;
  Clock::time_point myStart;
  Clock::time_point myLast;
};

bool writeOut(const std::string& theText)
{
  return std::fwrite(theText.data(), 1, theText.size(), stdout) == theText.size();
}

int finishOutput(int theCode)
{
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
  {
    std::fputs("gprot: error writing standard output\n", stderr);
    return kExitIo;
  }
  return theCode;
}

int runOne(const Options& theOptions)
{
  std::string aJoined;
  for (const std::string& aValue : theOptions.values)
  {
    aJoined += aValue;
    aJoined += ' ';
  }
  Record aRecord;
  InputError anError;
  const Origin anOrigin;
  const RecordStatus aStatus =
      convertRecord(aJoined.data(), aJoined.data() + aJoined.size(), theOptions, aRecord, anError);
  if (aStatus != RecordStatus::Ok)
  {
    if (aStatus == RecordStatus::Blank)
    {
      anError.message = "no values";
    }
    reportError(anOrigin, theOptions.from, anError);
    return kExitBadInput;
  }
  std::string anOut;
  if (theOptions.output.json)
  {
    formatLine(anOut, aRecord, theOptions.output, 0);
  }
  else
  {
    formatBlock(anOut, aRecord, theOptions.output);
  }
  writeOut(anOut);
  return finishOutput(kExitOk);
}

int runBatch(const Options& theOptions)
{
  static char anOutBuffer[1 << 16];
  if (!isatty(STDOUT_FILENO))
  {
    std::setvbuf(stdout, anOutBuffer, _IOFBF, sizeof(anOutBuffer));
  }
  LineReader aReader(stdin);
  Progress aProgress(theOptions.progress);
  Record aRecord;
  std::string anOut;
  anOut.reserve(8192);
  if (theOptions.header && !theOptions.output.json)
  {
    formatHeader(anOut, theOptions.output);
    writeOut(anOut);
  }
  Origin anOrigin;
  long long aBadLines = 0;
  for (;;)
  {
    const char* aBegin = nullptr;
    const char* anEnd = nullptr;
    const LineReader::Status aStatus = aReader.next(aBegin, anEnd);
    if (aStatus == LineReader::Status::End)
    {
      break;
    }
    if (aStatus == LineReader::Status::Error)
    {
      std::fputs("gprot: error reading standard input\n", stderr);
      finishOutput(kExitIo);
      return kExitIo;
    }
    ++anOrigin.line;
    aProgress.tick(anOrigin.line);
    InputError anError;
    RecordStatus aRecordStatus = RecordStatus::Bad;
    if (aStatus == LineReader::Status::TooLong)
    {
      anError.message = "longer than " + std::to_string(kMaxLineLength) + " characters";
    }
    else
    {
      aRecordStatus = convertRecord(aBegin, anEnd, theOptions, aRecord, anError);
    }
    if (aRecordStatus == RecordStatus::Blank)
    {
      continue;
    }
    if (aRecordStatus == RecordStatus::Bad)
    {
      reportError(anOrigin, theOptions.from, anError);
      ++aBadLines;
      if (!theOptions.keepGoing)
      {
        aProgress.finish(anOrigin.line);
        return finishOutput(kExitBadInput);
      }
      continue;
    }
    anOut.clear();
    formatLine(anOut, aRecord, theOptions.output, anOrigin.line);
    if (!writeOut(anOut))
    {
      break; // reported by finishOutput
    }
  }
  aProgress.finish(anOrigin.line);
  if (aBadLines > 0)
  {
    std::fprintf(stderr, "gprot: %lld of %lld lines refused\n", aBadLines, anOrigin.line);
    return finishOutput(kExitBadInput);
  }
  return finishOutput(kExitOk);
}

} // namespace

int main(int theArgc, char** theArgv)
{
  const Options anOptions = parseCommandLine(theArgc, theArgv);
  return anOptions.values.empty() ? runBatch(anOptions) : runOne(anOptions);
}
