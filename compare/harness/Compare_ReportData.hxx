// TKMath-lite comparison suite: what one run of the report found, as the output formats read it.
#ifndef TKMathLite_Compare_ReportData_hxx
#define TKMathLite_Compare_ReportData_hxx

#include "harness/Compare_Types.hxx"

#include <cstdint>
#include <string>
#include <vector>

namespace report
{
//! Differing calls of one member that the report shows in full (inputs, both results), at most.
const std::size_t kShownMismatches = 3;
//! Draws of one call listed in the report and the JUnit file; --repro lists them all.
const std::size_t kListedDraws = 24;

//! One differing call, run again with its draws recorded.
struct ShownCall
{
  std::string id; //!< "Class::member [family] #call", what --repro takes
  cmp::CallReplay replay;
};

//! The totals of one member over all its cases (families).
struct MemberRow
{
  std::string cls;
  std::string member;
  int cases = 0;
  long long calls = 0;
  long long identical = 0;
  long long outcomeMismatches = 0;
  long long beyond = 0; //!< calls beyond the case's tolerance (0 ulp unless it says why), outcome ones included
  std::uint64_t maxUlp = 0;
  double seconds = 0.0;
  std::vector<ShownCall> shown;

  //! Some call was not bit-identical (within a stated tolerance or not).
  bool differs() const { return identical != calls; }
  //! Some call differs beyond tolerance or in its outcome: a mismatch.
  bool mismatch() const { return beyond > 0 || outcomeMismatches > 0; }
};

//! One run of the report: the reference, the selection, every member's row, the coverage check.
struct Run
{
  std::string program; //!< argv[0], for the repro commands
  cmp::Reference reference;
  int compiledMembersRaise = -1; //!< the reference probe's answer; -1 when unknown
  std::uint64_t seed = 0;
  int rounds = 1;
  std::string classes; //!< "all", or the selected classes
  std::string members; //!< "all", or the member patterns
  std::string userDefines;
  bool expectDifferences = false;
  bool filtered = false;

  std::size_t cases = 0;
  std::vector<MemberRow> rows; //!< by class, then member
  std::size_t required = 0;    //!< public members in scope (of the selection)
  cmp::Coverage coverage;
  std::vector<std::string> problems; //!< harness problems (pairing, left-out notes, the member list)

  long long calls() const;
  long long identical() const;
  long long outcomeMismatches() const;
  long long beyond() const;
  std::size_t mismatchingMembers() const;
  //! Nothing stops a clean result but the comparison itself: every selected member covered or left out with a
  //! reason, no harness problem, some case run.
  bool coverageClean() const;
  //! 0: clean; 1: a mismatch (unless expectDifferences) or a coverage/harness problem.
  int exitStatus() const;
  //! The command that re-runs one call.
  std::string reproCommand(const std::string& theId) const;
};

//! The readable block of one differing call: inputs in %a, both results and outcomes, the first difference, the
//! repro command; every line starts with theIndent. theMaxDraws limits the listed draws (0: all).
std::string callBlock(const Run& theRun, const ShownCall& theCall, const std::string& theIndent,
                      std::size_t theMaxDraws);
//! The blocks of a member's shown calls, after a line with its totals.
std::string mismatchBlock(const Run& theRun, const MemberRow& theRow);

//! The run as one JSON document: summary, one record per member, the coverage lists.
std::string jsonReport(const Run& theRun);
//! One call as a JSON object (--repro --json).
std::string jsonCall(const ShownCall& theCall);
//! The run as JUnit XML: one test suite per class, one test case per member.
std::string junitReport(const Run& theRun);

//! Writes the bad-input table (docs/bad-inputs.md) of the given cases to thePath, or stdout when null.
int writeBadInputs(const std::vector<cmp::Pair>& thePairs, const char* thePath, const char* theUserDefines);
} // namespace report

#endif
