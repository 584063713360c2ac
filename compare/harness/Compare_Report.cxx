// TKMath-lite comparison suite: the report, the project's main job.
//
// Runs the paired cases on the reference OCCT and on the clone, every call with the same inputs, and reports per
// class and member the calls made, how many were bit-identical, the largest ULP distance and the outcome
// mismatches, then the coverage check. Options select classes and members, scale the call counts, change the
// seed, pick the output format (table, JSON, JUnit), re-run one recorded call (--repro) or write the bad-input
// table. `tkml_compare_report --help` and compare/tkml_compare_report.1 describe them.

#include "harness/Compare_ReportData.hxx"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fnmatch.h>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

#ifndef TKML_USER_DEFINES_TEXT
#define TKML_USER_DEFINES_TEXT ""
#endif

namespace
{
const char* const kUsage =
    "usage: tkml_compare_report [options]\n"
    "\n"
    "Runs every comparison case on the reference OCCT and on TKMath-lite, in one process, with the same inputs,\n"
    "and reports per member the calls made, the bit-identical ones, the largest ULP distance and the outcome\n"
    "(exception class) mismatches, then whether every public member is compared.\n"
    "\n"
    "selection:\n"
    "  --class NAME           only the cases of class NAME (repeatable; --list shows the names)\n"
    "  --member PATTERN       only the members whose id matches PATTERN, a shell wildcard (* ? [...]) matched\n"
    "                         against the id (\"Angle(gp_Dir) const\") or, with ::, against \"Class::id\"; repeatable\n"
    "  --rounds N             N times every case's call count (calls 0 .. N*count-1; round 1 is the default run)\n"
    "  --seed S               the suite seed, decimal or 0x hexadecimal (default 20261213, or TKML_COMPARE_SEED)\n"
    "output:\n"
    "  --all                  every class and member row, not only those that differ\n"
    "  --summary              every class row, member rows only where they differ\n"
    "  --json                 one JSON document on stdout instead of the table: one record per member\n"
    "  --junit FILE           also write JUnit XML to FILE: one test suite per class, one test case per member\n"
    "  --no-progress          no progress line on stderr (there is one only when stderr is a terminal)\n"
    "other modes:\n"
    "  --repro ID             re-run one call, ID as the report prints it: 'Class::member [family] #call';\n"
    "                         prints every input draw and both results in %a (with --json, as JSON)\n"
    "  --list                 list the selected cases (the ID without #call) and their calls; run nothing\n"
    "  --bad-inputs [FILE]    write the bad-input table (docs/bad-inputs.md) to FILE, or to stdout\n"
    "  --expect-differences   mismatches are data, not failures: exit 0 when calls differ (coverage and\n"
    "                         harness problems still exit 1); for comparing another OCCT build with 7.6.3\n"
    "  --help                 this text\n"
    "\n"
    "exit status: 0 every selected call identical and every selected member compared; 1 a call differs or a\n"
    "member is not compared; 2 bad usage (unknown option, class, member or ID).\n";

struct Options
{
  std::vector<std::string> classes;
  std::vector<std::string> members;
  int rounds = 1;
  bool hasSeed = false;
  std::uint64_t seed = 0;
  bool all = false;
  bool summary = false;
  bool json = false;
  std::string junit;
  bool progress = true;
  bool repro = false;
  std::string reproId;
  bool list = false;
  bool badInputs = false;
  std::string badInputsPath;
  bool expectDifferences = false;
  bool help = false;
};

//! Bad usage: the message on stderr, exit status 2.
int usageError(const std::string& theMessage)
{
  std::fprintf(stderr, "tkml_compare_report: %s\n", theMessage.c_str());
  return 2;
}

//! A whole number in [theLow, theHigh] (decimal, or 0x hexadecimal when theHex), the whole text.
bool parseWhole(const std::string& theText, unsigned long long theLow, unsigned long long theHigh, bool theHex,
                unsigned long long& theValue)
{
  if (theText.empty() || theText[0] == '-' || theText[0] == '+' || theText[0] == ' ')
  {
    return false;
  }
  char* anEnd = nullptr;
  errno = 0;
  const unsigned long long aValue = std::strtoull(theText.c_str(), &anEnd, theHex ? 0 : 10);
  if (errno != 0 || anEnd == nullptr || *anEnd != '\0' || aValue < theLow || aValue > theHigh)
  {
    return false;
  }
  theValue = aValue;
  return true;
}

//! Parses the command line; returns -1 to go on, else the exit status (2 for bad usage).
int parseOptions(int theArgc, char** theArgv, Options& theOptions)
{
  for (int i = 1; i < theArgc; ++i)
  {
    std::string anArg = theArgv[i];
    std::string aValue;
    bool hasInlineValue = false;
    const std::string::size_type anEquals = anArg.find('=');
    if (anArg.compare(0, 2, "--") == 0 && anEquals != std::string::npos)
    {
      aValue = anArg.substr(anEquals + 1);
      anArg = anArg.substr(0, anEquals);
      hasInlineValue = true;
    }
    const auto takeValue = [&](std::string& theTarget) -> bool
    {
      if (hasInlineValue)
      {
        theTarget = aValue;
        return true;
      }
      if (i + 1 >= theArgc)
      {
        return false;
      }
      theTarget = theArgv[++i];
      return true;
    };
    const bool isFlag = anArg == "--all" || anArg == "--summary" || anArg == "--json" || anArg == "--no-progress" ||
                        anArg == "--list" || anArg == "--expect-differences" || anArg == "--help" || anArg == "-h";
    if (isFlag && hasInlineValue)
    {
      return usageError("option " + anArg + " takes no value");
    }
    if (anArg == "--help" || anArg == "-h")
    {
      theOptions.help = true;
    }
    else if (anArg == "--all")
    {
      theOptions.all = true;
    }
    else if (anArg == "--summary")
    {
      theOptions.summary = true;
    }
    else if (anArg == "--json")
    {
      theOptions.json = true;
    }
    else if (anArg == "--no-progress")
    {
      theOptions.progress = false;
    }
    else if (anArg == "--list")
    {
      theOptions.list = true;
    }
    else if (anArg == "--expect-differences")
    {
      theOptions.expectDifferences = true;
    }
    else if (anArg == "--class" || anArg == "--member" || anArg == "--junit" || anArg == "--repro" ||
             anArg == "--rounds" || anArg == "--seed")
    {
      std::string aText;
      if (!takeValue(aText) || aText.empty())
      {
        return usageError("option " + anArg + " needs a value (--help lists the options)");
      }
      if (anArg == "--class")
      {
        theOptions.classes.push_back(aText);
      }
      else if (anArg == "--member")
      {
        theOptions.members.push_back(aText);
      }
      else if (anArg == "--junit")
      {
        theOptions.junit = aText;
      }
      else if (anArg == "--repro")
      {
        theOptions.repro = true;
        theOptions.reproId = aText;
      }
      else if (anArg == "--rounds")
      {
        unsigned long long aRounds = 0;
        if (!parseWhole(aText, 1, 1000000, false, aRounds))
        {
          return usageError("--rounds takes a whole number from 1 to 1000000, not '" + aText + "'");
        }
        theOptions.rounds = static_cast<int>(aRounds);
      }
      else
      {
        unsigned long long aSeed = 0;
        if (!parseWhole(aText, 0, ULLONG_MAX, true, aSeed))
        {
          return usageError("--seed takes a whole number (decimal or 0x hexadecimal), not '" + aText + "'");
        }
        theOptions.hasSeed = true;
        theOptions.seed = aSeed;
      }
    }
    else if (anArg == "--bad-inputs")
    {
      theOptions.badInputs = true;
      if (hasInlineValue)
      {
        theOptions.badInputsPath = aValue;
      }
      else if (i + 1 < theArgc && theArgv[i + 1][0] != '-')
      {
        theOptions.badInputsPath = theArgv[++i];
      }
    }
    else
    {
      return usageError("unknown option '" + std::string(theArgv[i]) + "' (--help lists the options)");
    }
  }
  const int aModes = (theOptions.repro ? 1 : 0) + (theOptions.list ? 1 : 0) + (theOptions.badInputs ? 1 : 0);
  if (aModes > 1)
  {
    return usageError("--repro, --list and --bad-inputs are modes of their own: give one of them");
  }
  if (theOptions.repro && (!theOptions.classes.empty() || !theOptions.members.empty() || theOptions.rounds != 1))
  {
    return usageError("--repro names its call: it takes no --class, --member or --rounds");
  }
  return -1;
}

std::string joined(const std::vector<std::string>& theItems, const char* theSeparator)
{
  std::string aText;
  for (std::size_t i = 0; i < theItems.size(); ++i)
  {
    aText += (i == 0 ? "" : theSeparator) + theItems[i];
  }
  return aText;
}

bool memberMatches(const std::string& theClass, const std::string& theMember,
                   const std::vector<std::string>& thePatterns)
{
  if (thePatterns.empty())
  {
    return true;
  }
  for (const std::string& aPattern : thePatterns)
  {
    const std::string aSubject = aPattern.find("::") != std::string::npos ? theClass + "::" + theMember : theMember;
    if (fnmatch(aPattern.c_str(), aSubject.c_str(), 0) == 0)
    {
      return true;
    }
  }
  return false;
}

//! The progress line on stderr: shown after the first second of a run, only when stderr is a terminal.
class Progress
{
public:
  Progress(bool theWanted, long long theTotalCalls, std::size_t theTotalCases)
      : myOn(theWanted && isatty(STDERR_FILENO) != 0), myTotalCalls(theTotalCalls), myTotalCases(theTotalCases),
        myStart(std::chrono::steady_clock::now()), myLast(myStart)
  {
  }

  void startCase(const std::string& theKey)
  {
    myKey = theKey;
    myCaseCalls = 0;
  }

  void update(long long theCaseCalls)
  {
    myCaseCalls = theCaseCalls;
    if (!myOn)
    {
      return;
    }
    const auto aNow = std::chrono::steady_clock::now();
    if (aNow - myStart < std::chrono::seconds(1) || aNow - myLast < std::chrono::milliseconds(250))
    {
      return;
    }
    myLast = aNow;
    const long long aDone = myCallsBefore + myCaseCalls;
    const double aSeconds = std::chrono::duration<double>(aNow - myStart).count();
    const double aShare = myTotalCalls > 0 ? static_cast<double>(aDone) / static_cast<double>(myTotalCalls) : 0.0;
    const double aLeft = aShare > 0.0 ? aSeconds * (1.0 - aShare) / aShare : 0.0;
    std::string aKey = myKey;
    const std::size_t kKeyWidth = 60;
    if (aKey.size() > kKeyWidth)
    {
      aKey = aKey.substr(0, kKeyWidth - 3) + "...";
    }
    std::fprintf(stderr, "\r\033[K%3.0f%%  case %zu/%zu  %lld/%lld calls  %.0f s, about %.0f s left  %s",
                 100.0 * aShare, myCase + 1, myTotalCases, aDone, myTotalCalls, aSeconds, aLeft, aKey.c_str());
    std::fflush(stderr);
    myShown = true;
  }

  void endCase()
  {
    myCallsBefore += myCaseCalls;
    ++myCase;
  }

  void finish()
  {
    if (myShown)
    {
      std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
    }
  }

private:
  bool myOn;
  bool myShown = false;
  long long myTotalCalls;
  std::size_t myTotalCases;
  std::size_t myCase = 0;
  long long myCallsBefore = 0;
  long long myCaseCalls = 0;
  std::string myKey;
  std::chrono::steady_clock::time_point myStart;
  std::chrono::steady_clock::time_point myLast;
};

std::string ulpText(std::uint64_t theUlp) { return theUlp == UINT64_MAX ? std::string("n/a") : std::to_string(theUlp); }

void printRow(const std::string& theClass, const std::string& theMember, const report::MemberRow& theRow)
{
  std::printf("%-18s %-62s %5d %9lld %9lld %7s %8lld\n", theClass.c_str(), theMember.c_str(), theRow.cases,
              theRow.calls, theRow.identical, ulpText(theRow.maxUlp).c_str(), theRow.outcomeMismatches);
}

//! The header: what is compared with what.
void printHeader(const report::Run& theRun)
{
  const cmp::Reference& aRef = theRun.reference;
  std::printf("TKMath-lite against OpenCASCADE %s, same process\n",
              aRef.version.empty() ? "(version unknown)" : aRef.version.c_str());
  std::printf("  OCCT headers  %s\n", aRef.headers.empty() ? "(unknown)" : aRef.headers.c_str());
  std::printf("  OCCT library  %s (OCCT build type %s; its compiled members raise exceptions: %s)\n",
              aRef.library.empty() ? "(unknown)" : aRef.library.c_str(),
              aRef.buildType.empty() ? "unknown" : aRef.buildType.c_str(),
              theRun.compiledMembersRaise < 0 ? "unknown" : (theRun.compiledMembersRaise == 1 ? "yes" : "no"));
  std::printf("  run           seed %" PRIu64 ", rounds %d, classes: %s, members: %s, user-side defines: %s\n",
              theRun.seed, theRun.rounds, theRun.classes.c_str(), theRun.members.c_str(),
              theRun.userDefines.empty() ? "none" : theRun.userDefines.c_str());
  if (aRef.versionHex != 0 && aRef.versionHex != 0x070603)
  {
    std::printf("  note          the clone reproduces OCCT 7.6.3: what differs below is what OCCT %s changed "
                "(--expect-differences reports it as data)\n",
                aRef.version.c_str());
  }
  if (theRun.compiledMembersRaise == 0)
  {
    std::printf("  note          this OCCT's compiled members do not raise (built with No_Exception): expect outcome "
                "mismatches where OCCT 7.6.3 throws\n");
  }
  std::printf("\n");
}

void printTable(const report::Run& theRun, bool theAll, bool theSummary)
{
  std::map<std::string, std::vector<const report::MemberRow*>> aByClass;
  for (const report::MemberRow& aRow : theRun.rows)
  {
    aByClass[aRow.cls].push_back(&aRow);
  }
  bool hasHeading = false;
  for (const auto& aClass : aByClass)
  {
    report::MemberRow aClassRow;
    bool aClassDiffers = false;
    for (const report::MemberRow* aRow : aClass.second)
    {
      aClassRow.cases += aRow->cases;
      aClassRow.calls += aRow->calls;
      aClassRow.identical += aRow->identical;
      aClassRow.outcomeMismatches += aRow->outcomeMismatches;
      aClassRow.maxUlp = std::max(aClassRow.maxUlp, aRow->maxUlp);
      aClassDiffers = aClassDiffers || aRow->differs();
    }
    if (!theAll && !theSummary && !aClassDiffers)
    {
      continue;
    }
    if (!hasHeading)
    {
      std::printf("%-18s %-62s %5s %9s %9s %7s %8s\n", "class", "member", "cases", "calls", "identical", "max ulp",
                  "outcome");
      std::printf("%-18s %-62s %5s %9s %9s %7s %8s\n", "", "", "", "", "", "", "mismatch");
      hasHeading = true;
    }
    for (const report::MemberRow* aRow : aClass.second)
    {
      if (theAll || aRow->differs())
      {
        printRow(aClass.first, aRow->member, *aRow);
      }
    }
    printRow(aClass.first, "(all " + std::to_string(aClass.second.size()) + " members)", aClassRow);
  }
  if (!hasHeading)
  {
    std::printf("no member differs (--all prints every class and member row)\n");
  }
}

void printSummary(const report::Run& theRun)
{
  std::printf("total: %zu members, %zu cases, %lld calls, %lld bit-identical, %lld outcome mismatches, %lld beyond "
              "tolerance\n",
              theRun.rows.size(), theRun.cases, theRun.calls(), theRun.identical(), theRun.outcomeMismatches(),
              theRun.beyond());
  std::printf("coverage: %zu public members in scope%s, %zu without a comparison, %zu left out for this OCCT, %zu "
              "unknown ids\n",
              theRun.required, theRun.filtered ? " (of the selection)" : "", theRun.coverage.uncovered.size(),
              theRun.coverage.leftOut.size(), theRun.coverage.unknown.size());
  for (const std::string& aMember : theRun.coverage.uncovered)
  {
    std::printf("  not compared: %s\n", aMember.c_str());
  }
  for (const cmp::LeftOut& aNote : theRun.coverage.leftOut)
  {
    std::printf("  left out: %s::%s: %s (%s:%d)\n", aNote.cls.c_str(), aNote.member.c_str(), aNote.reason.c_str(),
                aNote.file.c_str(), aNote.line);
  }
  for (const std::string& aMember : theRun.coverage.unknown)
  {
    std::printf("  unknown member id in a case: %s\n", aMember.c_str());
  }
  for (const std::string& aProblem : theRun.problems)
  {
    std::printf("  harness: %s\n", aProblem.c_str());
  }
  std::printf("\n");
}

//! "1 member", "2 members".
std::string members(std::size_t theCount)
{
  return std::to_string(theCount) + (theCount == 1 ? " member" : " members");
}

void printMismatches(const report::Run& theRun)
{
  const std::size_t aCount = theRun.mismatchingMembers();
  if (aCount == 0)
  {
    return;
  }
  std::printf("\nmismatches: %s; the first %zu differing calls of each, inputs and results in %%a "
              "(--repro ID re-runs one)\n",
              members(aCount).c_str(), report::kShownMismatches);
  for (const report::MemberRow& aRow : theRun.rows)
  {
    if (aRow.mismatch())
    {
      std::printf("\nDIFFERS: %s", report::mismatchBlock(theRun, aRow).c_str());
    }
  }
}

void printResult(const report::Run& theRun)
{
  const std::string aScope = theRun.filtered ? "every selected member" : "every member";
  const std::size_t aMismatching = theRun.mismatchingMembers();
  if (!theRun.coverageClean())
  {
    std::printf("\nRESULT: the comparison is incomplete (members not compared or harness problems, see above)%s\n",
                aMismatching > 0 ? "; calls differ too" : "");
  }
  else if (aMismatching == 0)
  {
    std::printf("\nRESULT: %s covered, every call identical to OCCT\n", aScope.c_str());
  }
  else if (theRun.expectDifferences)
  {
    std::printf("\nRESULT: %s %s from OCCT %s, reported as data (--expect-differences)\n",
                members(aMismatching).c_str(), aMismatching == 1 ? "differs" : "differ",
                theRun.reference.version.c_str());
  }
  else
  {
    std::printf("\nRESULT: differences found: %s %s from OCCT (see above)\n", members(aMismatching).c_str(),
                aMismatching == 1 ? "differs" : "differ");
  }
}

//! "Class::member [family] #call" -> the case key and the call index.
bool parseCallId(const std::string& theId, std::string& theKey, int& theCall)
{
  const std::string::size_type aHash = theId.rfind('#');
  if (aHash == std::string::npos || aHash == 0)
  {
    return false;
  }
  unsigned long long aCall = 0;
  if (!parseWhole(theId.substr(aHash + 1), 0, INT_MAX, false, aCall))
  {
    return false;
  }
  std::string::size_type anEnd = aHash;
  while (anEnd > 0 && theId[anEnd - 1] == ' ')
  {
    --anEnd;
  }
  theKey = theId.substr(0, anEnd);
  theCall = static_cast<int>(aCall);
  return true;
}

std::string callId(const cmp::Scenario& theCase, int theCall)
{
  return cmp::caseKey(theCase) + " #" + std::to_string(theCall);
}

int runRepro(const Options& theOptions, const std::vector<cmp::Pair>& thePairs, const report::Run& theRun)
{
  std::string aKey;
  int aCall = 0;
  if (!parseCallId(theOptions.reproId, aKey, aCall))
  {
    return usageError("--repro takes a call id as the report prints it, 'Class::member [family] #call', not '" +
                      theOptions.reproId + "'");
  }
  const cmp::Pair* aFound = nullptr;
  std::vector<std::string> aSameMember;
  for (const cmp::Pair& aPair : thePairs)
  {
    if (cmp::caseKey(*aPair.occt) == aKey)
    {
      aFound = &aPair;
    }
    else if (aKey.compare(0, aPair.occt->cls.size() + 2 + aPair.occt->member.size(),
                          aPair.occt->cls + "::" + aPair.occt->member) == 0)
    {
      aSameMember.push_back(cmp::caseKey(*aPair.occt));
    }
  }
  if (aFound == nullptr)
  {
    return usageError("no case '" + aKey + "'" +
                      (aSameMember.empty() ? std::string(" (--list shows the cases)")
                                           : "; that member's cases: " + joined(aSameMember, ", ")));
  }
  report::ShownCall aShown;
  aShown.id = callId(*aFound->occt, aCall);
  aShown.replay = cmp::replayCall(*aFound, aCall);
  if (theOptions.json)
  {
    std::printf("%s\n", report::jsonCall(aShown).c_str());
  }
  else
  {
    std::printf("TKMath-lite against OpenCASCADE %s, seed %" PRIu64 ", case at %s:%d\n",
                theRun.reference.version.c_str(), theRun.seed, aFound->occt->file.c_str(), aFound->occt->line);
    std::printf("%s", report::callBlock(theRun, aShown, "", 0).c_str());
    std::printf("RESULT: %s\n", aShown.replay.diff.identical    ? "identical to OCCT"
                                : aShown.replay.beyondTolerance ? "differs from OCCT"
                                                                : "within the case's stated tolerance");
  }
  if (!aShown.replay.beyondTolerance)
  {
    return 0;
  }
  return theOptions.expectDifferences ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  Options anOptions;
  const int aParsed = parseOptions(argc, argv, anOptions);
  if (aParsed >= 0)
  {
    return aParsed;
  }
  if (anOptions.help)
  {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (anOptions.hasSeed)
  {
    cmp::setSuiteSeed(anOptions.seed);
  }

  report::Run aRun;
  aRun.program = argv[0];
  aRun.reference = cmp::reference();
  aRun.seed = cmp::suiteSeed();
  aRun.rounds = anOptions.rounds;
  aRun.userDefines = TKML_USER_DEFINES_TEXT;
  aRun.expectDifferences = anOptions.expectDifferences;

  std::vector<cmp::Pair> aPairs = cmp::pairedCases(aRun.problems);
  const std::vector<cmp::LeftOut> aLeftOut = cmp::leftOutMembers(aRun.problems);
  if (anOptions.repro)
  {
    return runRepro(anOptions, aPairs, aRun);
  }

  // the selection
  std::set<std::string> aKnownClasses;
  for (const cmp::Pair& aPair : aPairs)
  {
    aKnownClasses.insert(aPair.occt->cls);
  }
  for (const cmp::LeftOut& aNote : aLeftOut)
  {
    aKnownClasses.insert(aNote.cls);
  }
  for (const std::string& aClass : anOptions.classes)
  {
    if (aKnownClasses.count(aClass) == 0)
    {
      return usageError("unknown class '" + aClass + "'; the classes: " +
                        joined(std::vector<std::string>(aKnownClasses.begin(), aKnownClasses.end()), " "));
    }
  }
  const auto isSelected = [&anOptions](const std::string& theClass, const std::string& theMember)
  {
    const bool aClassOk = anOptions.classes.empty() || std::find(anOptions.classes.begin(), anOptions.classes.end(),
                                                                 theClass) != anOptions.classes.end();
    return aClassOk && memberMatches(theClass, theMember, anOptions.members);
  };
  std::vector<cmp::Pair> aSelected;
  for (const cmp::Pair& aPair : aPairs)
  {
    if (isSelected(aPair.occt->cls, aPair.occt->member))
    {
      aSelected.push_back(aPair);
    }
  }
  std::vector<cmp::LeftOut> aSelectedLeftOut;
  for (const cmp::LeftOut& aNote : aLeftOut)
  {
    if (isSelected(aNote.cls, aNote.member))
    {
      aSelectedLeftOut.push_back(aNote);
    }
  }
  if (!anOptions.members.empty() && aSelected.empty() && aSelectedLeftOut.empty())
  {
    return usageError("no member" + std::string(anOptions.classes.empty() ? "" : " of the selected classes") +
                      " matches " + joined(anOptions.members, " or ") + " (--list shows the members)");
  }
  aRun.filtered = !anOptions.classes.empty() || !anOptions.members.empty();
  aRun.classes = anOptions.classes.empty() ? "all" : joined(anOptions.classes, " ");
  aRun.members = anOptions.members.empty() ? "all" : joined(anOptions.members, " or ");
  for (const cmp::Pair& aPair : aSelected)
  {
    if (cmp::callCount(aPair, anOptions.rounds) > INT_MAX)
    {
      return usageError("--rounds " + std::to_string(anOptions.rounds) + " gives " + cmp::caseKey(*aPair.occt) +
                        " more than " + std::to_string(INT_MAX) + " calls");
    }
  }

  if (anOptions.list)
  {
    for (const cmp::Pair& aPair : aSelected)
    {
      std::printf("%s\t%lld\n", cmp::caseKey(*aPair.occt).c_str(), cmp::callCount(aPair, anOptions.rounds));
    }
    for (const cmp::LeftOut& aNote : aSelectedLeftOut)
    {
      std::printf("%s::%s\tleft out: %s\n", aNote.cls.c_str(), aNote.member.c_str(), aNote.reason.c_str());
    }
    return 0;
  }
  if (anOptions.badInputs)
  {
    for (const std::string& aProblem : aRun.problems)
    {
      std::fprintf(stderr, "harness: %s\n", aProblem.c_str());
    }
    return report::writeBadInputs(
        aSelected, anOptions.badInputsPath.empty() ? nullptr : anOptions.badInputsPath.c_str(), TKML_USER_DEFINES_TEXT);
  }

  // the run
  aRun.compiledMembersRaise =
      aRun.reference.compiledMembersRaise != nullptr ? aRun.reference.compiledMembersRaise() : -1;
  long long aTotalCalls = 0;
  for (const cmp::Pair& aPair : aSelected)
  {
    aTotalCalls += cmp::callCount(aPair, anOptions.rounds);
  }
  Progress aProgress(anOptions.progress, aTotalCalls, aSelected.size());
  cmp::RunOptions aRunOptions;
  aRunOptions.rounds = anOptions.rounds;
  aRunOptions.keptMismatches = report::kShownMismatches;
  aRunOptions.progress = [&aProgress](long long theCalls) { aProgress.update(theCalls); };
  std::map<std::string, std::map<std::string, report::MemberRow>> aTable;
  for (const cmp::Pair& aPair : aSelected)
  {
    aProgress.startCase(cmp::caseKey(*aPair.occt));
    const auto aStart = std::chrono::steady_clock::now();
    const cmp::CaseResult aResult = cmp::runPair(aPair, aRunOptions);
    const double aSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - aStart).count();
    aProgress.endCase();
    report::MemberRow& aRow = aTable[aPair.occt->cls][aPair.occt->member];
    aRow.cls = aPair.occt->cls;
    aRow.member = aPair.occt->member;
    ++aRow.cases;
    aRow.calls += aResult.calls;
    aRow.identical += aResult.identical;
    aRow.outcomeMismatches += aResult.outcomeMismatches;
    aRow.beyond += aResult.beyondTolerance;
    aRow.maxUlp = std::max(aRow.maxUlp, aResult.maxUlp);
    aRow.seconds += aSeconds;
    for (const int aCall : aResult.mismatchCalls)
    {
      if (aRow.shown.size() < report::kShownMismatches)
      {
        report::ShownCall aShown;
        aShown.id = callId(*aPair.occt, aCall);
        aShown.replay = cmp::replayCall(aPair, aCall);
        aRow.shown.push_back(aShown);
      }
    }
  }
  aProgress.finish();
  for (auto& aClass : aTable)
  {
    for (auto& aMember : aClass.second)
    {
      aRun.rows.push_back(aMember.second);
    }
  }
  aRun.cases = aSelected.size();

  // the coverage of the selection
  std::string aListError;
  std::vector<std::string> aRequired;
  for (const std::string& aMember : cmp::requiredMembers(TKML_MEMBERS_FILE, aListError))
  {
    const std::string::size_type aColons = aMember.find("::");
    if (aColons != std::string::npos && isSelected(aMember.substr(0, aColons), aMember.substr(aColons + 2)))
    {
      aRequired.push_back(aMember);
    }
  }
  if (!aListError.empty())
  {
    aRun.problems.push_back(aListError);
  }
  aRun.required = aRequired.size();
  aRun.coverage = cmp::checkCoverage(aSelected, aRequired, aSelectedLeftOut);

  if (!anOptions.junit.empty())
  {
    std::ofstream aFile(anOptions.junit, std::ios::binary);
    aFile << report::junitReport(aRun);
    if (!aFile)
    {
      std::fprintf(stderr, "tkml_compare_report: cannot write %s\n", anOptions.junit.c_str());
      return 2;
    }
  }
  if (anOptions.json)
  {
    std::fputs(report::jsonReport(aRun).c_str(), stdout);
    return aRun.exitStatus();
  }
  printHeader(aRun);
  printSummary(aRun);
  printTable(aRun, anOptions.all, anOptions.summary);
  printMismatches(aRun);
  printResult(aRun);
  return aRun.exitStatus();
}
