// TKMath-lite comparison suite: the report, the project's main job.
//
// Runs every paired case on OCCT and on the clone and prints, per class and member, the calls made,
// how many were bit-identical, the largest ULP distance and the outcome mismatches; then the coverage
// check. Exits non-zero when anything differs beyond a case's stated tolerance or a member is uncovered.

#include "harness/Compare_Types.hxx"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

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

std::string ulpText(std::uint64_t theUlp)
{
  return theUlp == UINT64_MAX ? std::string("n/a") : std::to_string(theUlp);
}
} // namespace

int main(int argc, char** argv)
{
  bool aVerbose = true; // every member row; --summary prints the class rows only
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--summary") == 0)
    {
      aVerbose = false;
    }
  }

  std::vector<std::string> aProblems;
  const std::vector<cmp::Pair> aPairs = cmp::pairedCases(aProblems);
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
