// TKMath-lite comparison suite: the report, the project's main job.
//
// Runs every paired case on OCCT and on the clone and prints, per class and member, the calls made,
// how many were bit-identical, the largest ULP distance and the outcome mismatches; then the coverage
// check. Exits non-zero when anything differs beyond a case's stated tolerance or a member is uncovered.
//
// With --bad-inputs [FILE], writes instead the bad-input table (docs/bad-inputs.md): per class, member,
// case family and input mode, the outcomes seen on each side and how many results held NaN or infinity.

#include "harness/Compare_Input.hxx"
#include "harness/Compare_Types.hxx"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef TKML_USER_DEFINES_TEXT
#define TKML_USER_DEFINES_TEXT ""
#endif

namespace
{
struct Row
{
  int cases = 0;
  long long calls = 0;
  long long identical = 0;
  long long outcomeMismatches = 0;
  long long beyond = 0;
  std::uint64_t maxUlp = 0;
};

std::string ulpText(std::uint64_t theUlp) { return theUlp == UINT64_MAX ? std::string("n/a") : std::to_string(theUlp); }

// ---- the bad-input table ----

//! The seed runPair gives a case (the suite seed mixed with an FNV-1a hash of the case's name), so the table
//! is made from the very calls the comparison makes.
std::uint64_t caseSeed(const cmp::Scenario& theCase)
{
  std::uint64_t aHash = 0xcbf29ce484222325ULL;
  for (const char aChar : theCase.cls + "::" + theCase.member + "|" + theCase.family)
  {
    aHash ^= static_cast<unsigned char>(aChar);
    aHash *= 0x100000001b3ULL;
  }
  return cmp::suiteSeed() ^ aHash;
}

//! The input modes of cmp::In, in the order of the table, with what each feeds the draws.
const char* const kModeNames[] = {"ordinary", "huge/tiny", "special", "mixed", "ties"};
const char* const kModeMeaning[] = {
    "values uniform in [-10, 10] (and whatever the case family builds: zero vectors, indices, ...)",
    "magnitudes from 1e-300 to 1e300, either sign, a quarter of them ordinary",
    "the special-value table: +-0, denormals (4.9e-324, 1e-310), +-inf, NaN, DBL_MIN, DBL_MAX, 1 +- eps, ...",
    "each draw from any of the families above",
    "small integers and halves: exact zeros, equal components, zero and parallel vectors"};

int modeIndex(cmp::Mode theMode)
{
  switch (theMode)
  {
  case cmp::Mode::Ordinary:
    return 0;
  case cmp::Mode::Wide:
    return 1;
  case cmp::Mode::Special:
    return 2;
  case cmp::Mode::Mixed:
    return 3;
  default:
    return 4;
  }
}

//! What the calls of one (class, member, family, mode) did on one side.
struct SideTally
{
  std::map<std::string, long long> outcomes; //!< outcome ("none" or exception class) -> calls
  long long withNan = 0;                     //!< calls whose emitted values or text held a NaN
  long long withInf = 0;                     //!< ... an infinity
};

struct BadRow
{
  long long calls = 0;
  long long differing = 0; //!< calls not identical to OCCT (0 while the suite is green)
  SideTally side[2];
};

bool textHas(const std::string& theText, const char* theWord) { return theText.find(theWord) != std::string::npos; }

void tally(SideTally& theTally, const cmp::Out& theOut)
{
  ++theTally.outcomes[theOut.outcome];
  bool aNan = textHas(theOut.textOut, "nan"), anInf = textHas(theOut.textOut, "inf");
  for (const double aValue : theOut.values)
  {
    aNan = aNan || std::isnan(aValue);
    anInf = anInf || std::isinf(aValue);
  }
  theTally.withNan += aNan ? 1 : 0;
  theTally.withInf += anInf ? 1 : 0;
}

//! "none 180, Standard_ConstructionError 20", most frequent first.
std::string outcomeText(const SideTally& theTally)
{
  std::vector<std::pair<long long, std::string>> anOrder;
  for (const auto& anEntry : theTally.outcomes)
  {
    anOrder.emplace_back(-anEntry.second, anEntry.first);
  }
  std::sort(anOrder.begin(), anOrder.end());
  std::string aText;
  for (const auto& anEntry : anOrder)
  {
    aText += (aText.empty() ? "" : ", ") + anEntry.second + " " + std::to_string(-anEntry.first);
  }
  return aText;
}

std::string nonFiniteText(const SideTally& theTally)
{
  if (theTally.withNan == 0 && theTally.withInf == 0)
  {
    return "-";
  }
  std::string aText;
  if (theTally.withNan > 0)
  {
    aText += "NaN " + std::to_string(theTally.withNan);
  }
  if (theTally.withInf > 0)
  {
    aText += (aText.empty() ? "" : ", ") + std::string("inf ") + std::to_string(theTally.withInf);
  }
  return aText;
}

//! The clone's cell: "same" when it says what OCCT's says.
std::string cloneText(const std::string& theOcct, const std::string& theClone)
{
  return theOcct == theClone ? std::string("same") : theClone;
}

//! A table row is worth printing when some call threw or gave a non-finite result on either side.
bool remarkable(const BadRow& theRow)
{
  for (const SideTally& aSide : theRow.side)
  {
    if (aSide.withNan > 0 || aSide.withInf > 0 || aSide.outcomes.size() > 1 ||
        (aSide.outcomes.size() == 1 && aSide.outcomes.begin()->first != "none"))
    {
      return true;
    }
  }
  return theRow.differing > 0;
}

std::string cell(const std::string& theText)
{
  std::string aCell;
  for (const char aChar : theText)
  {
    if (aChar == '|')
    {
      aCell += '\\';
    }
    aCell += aChar;
  }
  return aCell;
}

//! Runs every call of every case once more, keeping per-call outcomes, and writes the Markdown table.
int writeBadInputs(const std::vector<cmp::Pair>& thePairs, const char* thePath)
{
  typedef std::map<std::string, std::map<int, BadRow>> ByFamily; // family -> mode -> row
  std::map<std::string, std::map<std::string, ByFamily>> aRows;  // class -> member -> ...
  BadRow aModeTotals[5];
  long long aTotalCalls = 0, aTotalDiffering = 0;
  for (const cmp::Pair& aPair : thePairs)
  {
    const cmp::Scenario& aCase = *aPair.occt;
    const std::uint64_t aSeed = caseSeed(aCase);
    const int aCount = std::max(aCase.cases, aPair.clone->cases);
    for (int aCall = 0; aCall < aCount; ++aCall)
    {
      cmp::In anInOcct(aSeed, aCall);
      cmp::In anInClone(aSeed, aCall);
      cmp::Out anOutOcct;
      cmp::Out anOutClone;
      aCase.runner(aCase.body, anInOcct, anOutOcct);
      aPair.clone->runner(aPair.clone->body, anInClone, anOutClone);
      const bool aSame = cmp::compareOutputs(anOutOcct, anOutClone).ulp <= aCase.maxUlp;
      const int aMode = modeIndex(cmp::In(aSeed, aCall).mode());
      for (BadRow* aRow : {&aRows[aCase.cls][aCase.member][aCase.family][aMode], &aModeTotals[aMode]})
      {
        ++aRow->calls;
        aRow->differing += aSame ? 0 : 1;
        tally(aRow->side[0], anOutOcct);
        tally(aRow->side[1], anOutClone);
      }
      ++aTotalCalls;
      aTotalDiffering += aSame ? 0 : 1;
    }
  }

  std::ostringstream aDoc;
  aDoc << "# Bad inputs: what OCCT 7.6.3 and TKMath-lite do\n\n"
       << "Generated by `tkml_compare_report --bad-inputs docs/bad-inputs.md` from the comparison suite "
       << "(seed " << cmp::suiteSeed()
       << ", user-side defines: " << (std::strlen(TKML_USER_DEFINES_TEXT) == 0 ? "none" : TKML_USER_DEFINES_TEXT)
       << "); do not edit by hand. Every call of every case ran on both libraries in one process: " << aTotalCalls
       << " calls, " << aTotalDiffering << " not identical to OCCT.\n\n"
       << "An outcome is `none` (the call returned) or the class of the exception that escaped. "
       << "\"NaN\" and \"inf\" count the calls whose results (every value the case emitted, and its text) held "
       << "at least one NaN or infinity. Inputs are grouped by the case family (the third argument of "
       << "`CMP_CASE`: `indices` draws indices 0, 4, -1, 5, -3, INT_MIN and INT_MAX besides 1..3; `zero`, "
       << "`parallel`, `tiny`, `nullscale`, `gimbal`, `boundary`, ... build the degenerate input they name; "
       << "`random` draws through the builders, which mix in zero and parallel vectors, singular matrices and "
       << "enum values outside their range) and by the input mode of the call:\n\n"
       << "| input mode | draws |\n| --- | --- |\n";
  for (int aMode = 0; aMode < 5; ++aMode)
  {
    aDoc << "| " << kModeNames[aMode] << " | " << cell(kModeMeaning[aMode]) << " |\n";
  }
  aDoc << "\nThe clone's columns say \"same\" where its outcomes or NaN/inf counts equal OCCT's.\n"
       << "\n## All members, by input mode\n\n"
       << "| input mode | calls | OCCT outcomes | clone | NaN/inf, OCCT | clone |\n"
       << "| --- | ---: | --- | --- | --- | --- |\n";
  for (int aMode = 0; aMode < 5; ++aMode)
  {
    const BadRow& aRow = aModeTotals[aMode];
    aDoc << "| " << kModeNames[aMode] << " | " << aRow.calls << " | " << outcomeText(aRow.side[0]) << " | "
         << cloneText(outcomeText(aRow.side[0]), outcomeText(aRow.side[1])) << " | " << nonFiniteText(aRow.side[0])
         << " | " << cloneText(nonFiniteText(aRow.side[0]), nonFiniteText(aRow.side[1])) << " |\n";
  }

  long long aQuiet = 0, aShown = 0;
  std::ostringstream aTable;
  aTable << "| class | member | family | input mode | calls | OCCT outcomes | clone | NaN/inf, OCCT | clone |\n"
         << "| --- | --- | --- | --- | ---: | --- | --- | --- | --- |\n";
  for (const auto& aClass : aRows)
  {
    for (const auto& aMember : aClass.second)
    {
      for (const auto& aFamily : aMember.second)
      {
        for (const auto& aMode : aFamily.second)
        {
          const BadRow& aRow = aMode.second;
          if (!remarkable(aRow))
          {
            ++aQuiet;
            continue;
          }
          ++aShown;
          aTable << "| " << aClass.first << " | `" << cell(aMember.first) << "` | " << aFamily.first << " | "
                 << kModeNames[aMode.first] << " | " << aRow.calls << " | " << outcomeText(aRow.side[0])
                 << (aRow.differing > 0 ? " **(" + std::to_string(aRow.differing) + " calls differ)**" : "") << " | "
                 << cloneText(outcomeText(aRow.side[0]), outcomeText(aRow.side[1])) << " | "
                 << nonFiniteText(aRow.side[0]) << " | "
                 << cloneText(nonFiniteText(aRow.side[0]), nonFiniteText(aRow.side[1])) << " |\n";
        }
      }
    }
  }
  aDoc << "\n## Per member\n\n"
       << aShown << " rows where some call threw or gave a NaN or an infinity; the other " << aQuiet
       << " (class, member, family, mode) groups returned finite results on every call, on both sides.\n\n"
       << aTable.str();

  if (thePath == nullptr)
  {
    std::cout << aDoc.str();
    return aTotalDiffering == 0 ? 0 : 1;
  }
  std::ofstream aFile(thePath, std::ios::binary);
  aFile << aDoc.str();
  if (!aFile)
  {
    std::fprintf(stderr, "cannot write %s\n", thePath);
    return 2;
  }
  std::printf("wrote %s: %lld calls, %lld rows, %lld calls not identical to OCCT\n", thePath, aTotalCalls, aShown,
              aTotalDiffering);
  return aTotalDiffering == 0 ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  bool aVerbose = true; // every member row; --summary prints the class rows only
  bool aBadInputs = false;
  const char* aBadInputsPath = nullptr; // --bad-inputs alone prints the table
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--summary") == 0)
    {
      aVerbose = false;
    }
    else if (std::strcmp(argv[i], "--bad-inputs") == 0)
    {
      aBadInputs = true;
      if (i + 1 < argc && argv[i + 1][0] != '-')
      {
        aBadInputsPath = argv[++i];
      }
    }
  }

  std::vector<std::string> aProblems;
  const std::vector<cmp::Pair> aPairs = cmp::pairedCases(aProblems);
  if (aBadInputs)
  {
    for (const std::string& aProblem : aProblems)
    {
      std::fprintf(stderr, "harness: %s\n", aProblem.c_str());
    }
    return writeBadInputs(aPairs, aBadInputsPath);
  }
  std::map<std::string, std::map<std::string, Row>> aTable;
  std::vector<std::string> aFailures;
  for (const cmp::Pair& aPair : aPairs)
  {
    const cmp::CaseResult aResult = cmp::runPair(aPair);
    Row& aRow = aTable[aPair.occt->cls][aPair.occt->member];
    ++aRow.cases;
    aRow.calls += aResult.calls;
    aRow.identical += aResult.identical;
    aRow.outcomeMismatches += aResult.outcomeMismatches;
    aRow.beyond += aResult.beyondTolerance;
    aRow.maxUlp = std::max(aRow.maxUlp, aResult.maxUlp);
    if (aResult.beyondTolerance > 0 || aResult.outcomeMismatches > 0)
    {
      for (const std::string& aText : aResult.firstFailures)
      {
        aFailures.push_back(aPair.occt->cls + "::" + aPair.occt->member + " [" + aPair.occt->family + "] " + aText);
      }
    }
  }

  std::printf("TKMath-lite against OpenCASCADE 7.6.3, same process, seed %" PRIu64 "\n\n", cmp::suiteSeed());
  std::printf("%-18s %-62s %5s %9s %9s %7s %8s\n", "class", "member", "cases", "calls", "identical", "max ulp",
              "outcome");
  std::printf("%-18s %-62s %5s %9s %9s %7s %8s\n", "", "", "", "", "", "", "mismatch");
  long long aTotalCalls = 0, aTotalIdentical = 0, aTotalOutcome = 0, aTotalBeyond = 0;
  std::size_t aTotalMembers = 0;
  for (const auto& aClass : aTable)
  {
    Row aClassRow;
    for (const auto& aMember : aClass.second)
    {
      const Row& aRow = aMember.second;
      if (aVerbose || aRow.identical != aRow.calls)
      {
        std::printf("%-18s %-62s %5d %9lld %9lld %7s %8lld\n", aClass.first.c_str(), aMember.first.c_str(), aRow.cases,
                    aRow.calls, aRow.identical, ulpText(aRow.maxUlp).c_str(), aRow.outcomeMismatches);
      }
      aClassRow.cases += aRow.cases;
      aClassRow.calls += aRow.calls;
      aClassRow.identical += aRow.identical;
      aClassRow.outcomeMismatches += aRow.outcomeMismatches;
      aClassRow.maxUlp = std::max(aClassRow.maxUlp, aRow.maxUlp);
      aTotalBeyond += aRow.beyond;
    }
    std::printf("%-18s %-62s %5d %9lld %9lld %7s %8lld\n", aClass.first.c_str(),
                ("(all " + std::to_string(aClass.second.size()) + " members)").c_str(), aClassRow.cases,
                aClassRow.calls, aClassRow.identical, ulpText(aClassRow.maxUlp).c_str(), aClassRow.outcomeMismatches);
    aTotalCalls += aClassRow.calls;
    aTotalIdentical += aClassRow.identical;
    aTotalOutcome += aClassRow.outcomeMismatches;
    aTotalMembers += aClass.second.size();
  }
  std::printf("\ntotal: %zu members, %zu cases, %lld calls, %lld bit-identical, %lld outcome mismatches, %lld beyond "
              "tolerance\n",
              aTotalMembers, aPairs.size(), aTotalCalls, aTotalIdentical, aTotalOutcome, aTotalBeyond);

  std::string anError;
  const std::vector<std::string> aRequired = cmp::requiredMembers(TKML_MEMBERS_FILE, anError);
  const cmp::Coverage aCoverage = cmp::checkCoverage(aPairs, aRequired);
  std::printf("coverage: %zu public members in scope, %zu without a comparison, %zu unknown ids\n", aRequired.size(),
              aCoverage.uncovered.size(), aCoverage.unknown.size());
  for (const std::string& aMember : aCoverage.uncovered)
  {
    std::printf("  not compared: %s\n", aMember.c_str());
  }
  for (const std::string& aMember : aCoverage.unknown)
  {
    std::printf("  unknown member id in a case: %s\n", aMember.c_str());
  }
  for (const std::string& aProblem : aProblems)
  {
    std::printf("  harness: %s\n", aProblem.c_str());
  }
  if (!anError.empty())
  {
    std::printf("  %s\n", anError.c_str());
  }
  for (const std::string& aFailure : aFailures)
  {
    std::printf("  DIFFERS: %s\n", aFailure.c_str());
  }

  const bool aClean = aTotalBeyond == 0 && aTotalOutcome == 0 && aCoverage.uncovered.empty() &&
                      aCoverage.unknown.empty() && aProblems.empty() && anError.empty() && !aPairs.empty();
  std::printf("\n%s\n", aClean ? "RESULT: every member covered, every call identical to OCCT"
                               : "RESULT: differences found (see above)");
  return aClean ? 0 : 1;
}
