// gprot: converts a rotation between quaternion, matrix, axis-angle and the 26 Euler-angle conventions of
// OCCT's gp_EulerSequence, computed by TKMath-lite's gp_Quaternion (bit for bit what OCCT 7.6.3 gives).
// One rotation from the command line, or one per line from standard input, streamed in constant memory.
#include "GprotBatch.hxx"
#include "GprotFormat.hxx"
#include "GprotQuote.hxx"
#include "GprotRecord.hxx"
#include "GprotRotation.hxx"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef GPROT_VERSION
#define GPROT_VERSION "unknown"
#endif

namespace
{

using namespace gprot;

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
    "with its line and field (quoted in printable ASCII, other bytes as \\xNN, at most 40 of\n"
    "them), and no partial line is written. Exit status: 0 ok, 1 bad input, 2 bad command line,\n"
    "3 I/O error.\n"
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
  Conversion conversion;
  bool hasFrom = false;
  bool hasDigits = false;
  BatchSettings batch;
  std::vector<std::string> values;
};

[[noreturn]] void usageError(const std::string& theMessage)
{
  std::fprintf(stderr, "gprot: %s\ngprot: try gprot --help\n", theMessage.c_str());
  std::exit(kExitUsage);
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
        usageError("--from: " + quoteField(aName) + " is an output list, not one input form");
      }
      if (!parseForm(aName, anOptions.conversion.from, anError))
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
      anOptions.conversion.input.degrees = anOptions.conversion.output.degrees = true;
    }
    else if (anArg == "--rad")
    {
      anOptions.conversion.input.degrees = anOptions.conversion.output.degrees = false;
    }
    else if (anArg == "--json")
    {
      anOptions.conversion.output.json = true;
    }
    else if (anArg == "--digits")
    {
      const std::string aText = aNextValue();
      char* anEnd = nullptr;
      const long aDigits = std::strtol(aText.c_str(), &anEnd, 10);
      if (aText.empty() || *anEnd != '\0' || aDigits < 1 || aDigits > 17)
      {
        usageError("--digits: " + quoteField(aText) + " is not a whole number from 1 to 17");
      }
      anOptions.conversion.output.style.notation = NumberStyle::Notation::Digits;
      anOptions.conversion.output.style.digits = static_cast<int>(aDigits);
      anOptions.hasDigits = true;
    }
    else if (anArg == "--exact")
    {
      anOptions.conversion.output.style.notation = NumberStyle::Notation::Digits;
      anOptions.conversion.output.style.digits = 17;
      anOptions.hasDigits = true;
    }
    else if (anArg == "--hex")
    {
      anOptions.conversion.output.style.notation = NumberStyle::Notation::Hex;
      anOptions.hasDigits = true;
    }
    else if (anArg == "--tol")
    {
      const std::string aText = aNextValue();
      char* anEnd = nullptr;
      const double aTol = std::strtod(aText.c_str(), &anEnd);
      if (aText.empty() || *anEnd != '\0' || !(aTol >= 0.0) || !std::isfinite(aTol))
      {
        usageError("--tol: " + quoteField(aText) + " is not a finite number >= 0");
      }
      anOptions.conversion.input.orthoTolerance = aTol;
    }
    else if (anArg == "--header")
    {
      anOptions.batch.header = true;
    }
    else if (anArg == "--keep-going")
    {
      anOptions.batch.keepGoing = true;
    }
    else if (anArg == "--progress")
    {
      anOptions.batch.progress = true;
    }
    else
    {
      usageError("unknown option " + escapeField(anArg));
    }
  }
  if (!anOptions.hasFrom)
  {
    usageError("--from FORM is required (quat, quat-wxyz, matrix, axis-angle or euler:<sequence>)");
  }
  std::string aToError;
  if (!parseFormList(aToList, anOptions.conversion.output.forms, aToError))
  {
    usageError("--to: " + aToError);
  }
  if (!anOptions.hasDigits && anOptions.conversion.output.json)
  {
    anOptions.conversion.output.style.notation = NumberStyle::Notation::Shortest;
  }
  return anOptions;
}

int runOne(const Options& theOptions)
{
  std::string aJoined;
  for (const std::string& aValue : theOptions.values)
  {
    aJoined += aValue;
    aJoined += ' ';
  }
  const Conversion& aConversion = theOptions.conversion;
  Record aRecord;
  InputError anError;
  const RecordStatus aStatus =
      convertRecord(aJoined.data(), aJoined.data() + aJoined.size(), aConversion, aRecord, anError);
  if (aStatus != RecordStatus::Ok)
  {
    if (aStatus == RecordStatus::Blank)
    {
      anError.message = "no values";
    }
    std::fputs(errorMessage(0, aConversion.from, anError).c_str(), stderr);
    return kExitBadInput;
  }
  std::string anOut;
  if (aConversion.output.json)
  {
    formatLine(anOut, aRecord, aConversion.output, 0);
  }
  else
  {
    formatBlock(anOut, aRecord, aConversion.output);
  }
  std::fwrite(anOut.data(), 1, anOut.size(), stdout);
  return finishOutput(stdout, stderr, kExitOk);
}

int runBatchOnStdio(const Options& theOptions)
{
  static char anOutBuffer[1 << 16];
  if (!isatty(STDOUT_FILENO))
  {
    std::setvbuf(stdout, anOutBuffer, _IOFBF, sizeof(anOutBuffer));
  }
  return runBatch(stdin, stdout, stderr, theOptions.conversion, theOptions.batch);
}

} // namespace

int main(int theArgc, char** theArgv)
{
  const Options anOptions = parseCommandLine(theArgc, theArgv);
  return anOptions.values.empty() ? runBatchOnStdio(anOptions) : runOne(anOptions);
}
