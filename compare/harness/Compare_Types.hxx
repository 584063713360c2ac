// TKMath-lite comparison suite: side-neutral types shared by both sides and the runner.
#ifndef TKMathLite_Compare_Types_hxx
#define TKMathLite_Compare_Types_hxx

#include "harness/Compare_Input.hxx"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace cmp
{

//! Cases each comparison runs unless it asks for another count.
const int kDefaultCases = 2000;

//! Steps of one operation-sequence case (family `sequence`) at most; a draw picks 1..kMaxSequenceSteps.
const int kMaxSequenceSteps = 12;

//! What one call produced on one side: the doubles it emitted, its text, and how it ended.
struct Out
{
  std::vector<double> values;
  std::string textOut;          //!< every piece given to text(), one per line
  std::string outcome = "none"; //!< "none", or the class name of the exception that escaped
  std::vector<double> inputs;   //!< the call's inputs as the case noted them: printed with a failure, not compared

  void put(double theValue) { values.push_back(theValue); }
  void put(int theValue) { values.push_back(static_cast<double>(theValue)); }
  void put(bool theValue) { values.push_back(theValue ? 1.0 : 0.0); }
  void put(long long theValue) { values.push_back(static_cast<double>(theValue)); }
  //! Appends a piece of text (a DumpJson result, say), kept apart from earlier pieces by a line break.
  void text(const std::string& thePiece)
  {
    textOut += thePiece;
    textOut += '\n';
  }
};

typedef void (*CaseBody)(In& theIn, Out& theOut);
//! Runs a body on one side, turning an escaping exception into the outcome.
typedef void (*SideRunner)(CaseBody theBody, In& theIn, Out& theOut);

//! One comparison case as one side registered it.
struct Scenario
{
  int side = 0; //!< 0: OCCT, 1: clone
  std::string cls;
  std::string member;
  std::string family;
  int cases = kDefaultCases;
  std::uint64_t maxUlp = 0; //!< tolerance; 0 unless the case says why bits cannot match
  CaseBody body = nullptr;
  SideRunner runner = nullptr;
  std::string file;
  int line = 0;
};

//! Every case of both sides, in registration order.
std::vector<Scenario>& registry();

//! Adds a case to the registry at static-initialisation time.
struct Registrar
{
  Registrar(int theSide, const char* theClass, const char* theMember, const char* theFamily, int theCases,
            std::uint64_t theMaxUlp, CaseBody theBody, SideRunner theRunner, const char* theFile, int theLine);
};

//! A member that a case file leaves out for the OCCT it is compiled against (CMP_LEFT_OUT), and why.
struct LeftOut
{
  int side = 0;
  std::string cls;
  std::string member;
  std::string reason;
  std::string file;
  int line = 0;
};

//! Every left-out note of both sides, in registration order.
std::vector<LeftOut>& leftOutRegistry();

//! Adds a left-out note at static-initialisation time.
struct LeftOutRegistrar
{
  LeftOutRegistrar(int theSide, const char* theClass, const char* theMember, const char* theReason, const char* theFile,
                   int theLine);
};

//! The left-out notes, one per member; a note made on one side only is a problem to report.
std::vector<LeftOut> leftOutMembers(std::vector<std::string>& theProblems);

//! The reference OCCT of this build, described by the OCCT side of the suite (harness/Compare_Reference.cxx);
//! empty where that file is not linked in.
struct Reference
{
  std::string version;   //!< OCC_VERSION_COMPLETE of the headers, with the development tag if any
  int versionHex = 0;    //!< OCC_VERSION_HEX of the headers
  std::string headers;   //!< the include directory the OCCT side was compiled against
  std::string library;   //!< the TKMath file this process loaded
  std::string buildType; //!< OCCT's own build type, as its CMake package states it
  //! 1 when OCCT's compiled members raise their exceptions (probe: gp_Trsf::SetScale with a null factor), 0 when
  //! that OCCT was built without them (No_Exception), -1 when unknown.
  int (*compiledMembersRaise)() = nullptr;
};
Reference& reference();

//! The two sides of one case, paired by class, member and family.
struct Pair
{
  const Scenario* occt = nullptr;
  const Scenario* clone = nullptr;
};

//! Pairs the registered cases; a case missing on one side or registered twice is a problem to report.
std::vector<Pair> pairedCases(std::vector<std::string>& theProblems);

//! How one call compared.
struct CallDiff
{
  bool identical = true;       //!< same values bit for bit (any NaN equals any NaN), same text, same outcome
  bool outcomeDiffers = false; //!< the exception class (or its absence) differs
  std::uint64_t ulp = 0;       //!< largest ULP distance over the values; UINT64_MAX for a shape/NaN/text difference
  std::string detail;          //!< a readable description of the first difference
};

//! Distance in units in the last place between two doubles; 0 for two NaNs, UINT64_MAX for NaN vs number.
std::uint64_t ulpDistance(double theA, double theB);
//! "0x1.921fb54442d18p+0" style.
std::string hexDouble(double theValue);
CallDiff compareOutputs(const Out& theOcct, const Out& theClone);

//! Totals of one case over all its calls.
struct CaseResult
{
  int calls = 0;
  int identical = 0;
  int outcomeMismatches = 0;
  int beyondTolerance = 0; //!< calls that differ by more than the case's tolerance (or in outcome/shape)
  std::uint64_t maxUlp = 0;
  std::vector<std::string> firstFailures; //!< up to a few readable failures
  std::vector<int> mismatchCalls;         //!< call indices of the first calls beyond tolerance (RunOptions)
};

//! How runPair runs a case.
struct RunOptions
{
  int rounds = 1;                 //!< calls: rounds times the case's count (call indices 0 .. rounds * count - 1)
  std::size_t keptMismatches = 3; //!< call indices of the first differing calls kept in CaseResult::mismatchCalls
  //! Called every kProgressStride calls and at the end with the calls made so far in this case; may be empty.
  std::function<void(long long theCallsDone)> progress;
};

//! Calls between two progress callbacks of runPair.
const int kProgressStride = 4096;

//! Runs every call of a paired case on both sides with the same inputs.
CaseResult runPair(const Pair& thePair);
CaseResult runPair(const Pair& thePair, const RunOptions& theOptions);

//! The calls runPair makes for a case with theRounds rounds.
long long callCount(const Pair& thePair, int theRounds);

//! "Class::member [family]": the name of a case (a call's id adds " #call").
std::string caseKey(const Scenario& theCase);

//! The seed of a case's draws: the suite seed mixed with a hash of its name.
std::uint64_t caseSeed(const Scenario& theCase);

//! One call of a case run again with the draw logs attached, for the report: its inputs, both outputs and how
//! they compare. The two sides draw alike until their results part (a case may draw according to a result).
struct CallReplay
{
  int call = 0;
  std::vector<Draw> drawsOcct;
  std::vector<Draw> drawsClone;
  Out occt;
  Out clone;
  CallDiff diff;
  bool beyondTolerance = false; //!< differs by more than the case's tolerance, or in outcome, shape or text
};
CallReplay replayCall(const Pair& thePair, int theCall);

//! "real 0x1.8p+1", "pick(6) 3", "unit (0x1p+0, 0x0p+0, -0x0p+0)": one draw, exactly.
std::string describeDraw(const Draw& theDraw);
//! "[0x1p+0, -0x1.8p+1]": emitted values in %a.
std::string describeValues(const std::vector<double>& theValues);

//! The seed of the suite (printed by the runners): 20261213, or TKML_COMPARE_SEED, or what setSuiteSeed gave.
std::uint64_t suiteSeed();
//! Replaces the suite seed (the report's --seed); call before any case runs.
void setSuiteSeed(std::uint64_t theSeed);
//! The seed the suite uses when neither TKML_COMPARE_SEED nor setSuiteSeed says otherwise.
const std::uint64_t kDefaultSuiteSeed = 20261213ULL;

//! Member ids "Class::member" required by the coverage check, read from the generated list.
std::vector<std::string> requiredMembers(const std::string& theListFile, std::string& theError);

//! The coverage check: required members no case covers, members a left-out note accounts for, and cases or
//! notes naming a member not in the list.
struct Coverage
{
  std::vector<std::string> uncovered;
  std::vector<LeftOut> leftOut; //!< required members without a case, left out for this OCCT with a reason
  std::vector<std::string> unknown;
};
Coverage checkCoverage(const std::vector<Pair>& thePairs, const std::vector<std::string>& theRequired,
                       const std::vector<LeftOut>& theLeftOut = std::vector<LeftOut>());
} // namespace cmp

#endif
