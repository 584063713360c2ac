// TKMath-lite comparison suite: side-neutral types shared by both sides and the runner.
#ifndef TKMathLite_Compare_Types_hxx
#define TKMathLite_Compare_Types_hxx

#include <cstdint>
#include <string>
#include <vector>

namespace cmp
{
class In;

//! Cases each comparison runs unless it asks for another count.
const int kDefaultCases = 2000;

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
};

//! Runs every call of a paired case on both sides with the same inputs.
CaseResult runPair(const Pair& thePair);

//! The fixed seed of the suite (printed by the runners); TKML_COMPARE_SEED overrides it.
std::uint64_t suiteSeed();

//! Member ids "Class::member" required by the coverage check, read from the generated list.
std::vector<std::string> requiredMembers(const std::string& theListFile, std::string& theError);

//! The coverage check: required members no case covers, and cases naming a member not in the list.
struct Coverage
{
  std::vector<std::string> uncovered;
  std::vector<std::string> unknown;
};
Coverage checkCoverage(const std::vector<Pair>& thePairs, const std::vector<std::string>& theRequired);
} // namespace cmp

#endif
