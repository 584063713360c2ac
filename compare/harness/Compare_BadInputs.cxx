// TKMath-lite comparison suite: the bad-input table (docs/bad-inputs.md), made from the calls the report makes.
//
// Per class, member, case family and input mode: the outcomes seen on each side (none, or the exception class)
// and how many results held a NaN or an infinity.
#include "harness/Compare_ReportData.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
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

} // namespace

namespace report
{
int writeBadInputs(const std::vector<cmp::Pair>& thePairs, const char* thePath, const char* theUserDefines)
{
  typedef std::map<std::string, std::map<int, BadRow>> ByFamily; // family -> mode -> row
  std::map<std::string, std::map<std::string, ByFamily>> aRows;  // class -> member -> ...
  BadRow aModeTotals[5];
  long long aTotalCalls = 0, aTotalDiffering = 0;
  for (const cmp::Pair& aPair : thePairs)
  {
    const cmp::Scenario& aCase = *aPair.occt;
    const std::uint64_t aSeed = cmp::caseSeed(aCase);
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
       << ", user-side defines: " << (std::strlen(theUserDefines) == 0 ? "none" : theUserDefines)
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
} // namespace report
