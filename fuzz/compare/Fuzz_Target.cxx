// TKMath-lite differential fuzz target (libFuzzer): OCCT and the clone, same process, same inputs.
//
// The cases are the comparison suite's own (cmp::registry(), every CMP_CASE of compare/*_compare.cxx,
// both sides linked in). A fuzz input is a sequence of records; each record is one call:
//
//   bytes 0-1  case selector, little-endian, taken modulo the number of cases (sorted by name)
//   bytes 2-3  call index, little-endian (the case index of cmp::In: it picks the input family)
//   byte 4     payload length n (0..255), cut to what is left of the input
//   n bytes    the payload: the case's draws read it in order (cmp::In byte mode), then zeros
//
// A call runs the case on OCCT and on the clone, each with its own cmp::In over the same payload, and the
// outputs go through cmp::compareOutputs. The first difference (bits, any NaN equal to any NaN; text;
// exception class or none) prints the case, the payload and both outputs, then aborts.
#include "harness/Compare_Input.hxx"
#include "harness/Compare_Types.hxx"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
//! Bytes of a record header: case selector and call index (two bytes each), payload length (one byte, so
//! that mutated inputs keep many short records, that is many calls per execution).
const std::size_t kHeaderSize = 5;
//! Seconds between two progress lines with the count of calls.
const double kProgressSeconds = 60.0;

//! A case the fuzzer leaves out, and why.
struct Excluded
{
  const char* key;
  const char* reason;
};
const Excluded kExcluded[] = {
    {"Standard_Failure::Jump() [every_class]", "forks a process per call (OCCT's Jump ends the process)"},
    // ASan without allocator_may_return_null, and libFuzzer's malloc limit, end the process on these requests
    {"Standard::Allocate(Standard_Size) [huge]", "sizes beyond the address space: ASan stops the process"},
    {"Standard::Reallocate(Standard_Address, Standard_Size) [huge]", "sizes beyond the address space"},
    {"Standard::AllocateAligned(Standard_Size, Standard_Size) [huge]", "sizes beyond the address space"},
    {"Standard::AllocateAligned(Standard_Size, Standard_Size) [sizes]",
     "alignments posix_memalign refuses: ASan reports them as errors"},
};

struct FuzzCase
{
  std::string key; //!< "Class::member [family]"
  cmp::Pair pair;
};

std::string keyOf(const cmp::Scenario& theCase)
{
  return theCase.cls + "::" + theCase.member + " [" + theCase.family + "]";
}

//! The paired cases minus the excluded ones, sorted by name so that a selector names the same case
//! whatever the link order.
const std::vector<FuzzCase>& fuzzCases()
{
  static const std::vector<FuzzCase> aCases = []
  {
    std::vector<std::string> aProblems;
    const std::vector<cmp::Pair> aPairs = cmp::pairedCases(aProblems);
    if (!aProblems.empty())
    {
      for (const std::string& aProblem : aProblems)
      {
        std::fprintf(stderr, "tkml_fuzz: %s\n", aProblem.c_str());
      }
      std::abort();
    }
    std::vector<FuzzCase> aList;
    for (const cmp::Pair& aPair : aPairs)
    {
      const std::string aKey = keyOf(*aPair.occt);
      const bool isExcluded = std::any_of(std::begin(kExcluded), std::end(kExcluded),
                                          [&aKey](const Excluded& theEntry) { return aKey == theEntry.key; });
      if (!isExcluded)
      {
        aList.push_back(FuzzCase{aKey, aPair});
      }
    }
    std::sort(aList.begin(), aList.end(),
              [](const FuzzCase& theA, const FuzzCase& theB) { return theA.key < theB.key; });
    return aList;
  }();
  return aCases;
}

struct Counters
{
  std::uint64_t executions = 0;
  std::uint64_t calls = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastReport = start;
};

Counters& counters()
{
  static Counters aCounters;
  return aCounters;
}

double secondsSince(std::chrono::steady_clock::time_point theStart)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - theStart).count();
}

void printCounts(const char* theWhen)
{
  const Counters& aCounters = counters();
  std::fprintf(stderr, "tkml_fuzz %s: %" PRIu64 " executions, %" PRIu64 " calls (one case on both sides), %.0f s\n",
               theWhen, aCounters.executions, aCounters.calls, secondsSince(aCounters.start));
}

std::string describe(const cmp::Out& theOut)
{
  std::string aText = theOut.outcome + " [";
  for (std::size_t i = 0; i < theOut.values.size(); ++i)
  {
    aText += (i == 0 ? "" : ", ") + cmp::hexDouble(theOut.values[i]);
  }
  aText += "]";
  if (!theOut.textOut.empty())
  {
    aText += " text \"" + theOut.textOut + "\"";
  }
  return aText;
}

std::uint16_t readU16(const std::uint8_t* theData)
{
  return static_cast<std::uint16_t>(theData[0] | (theData[1] << 8));
}

//! Runs one record on both sides; aborts with a readable report on a difference.
void runCall(const FuzzCase& theCase, int theCallIndex, const std::uint8_t* thePayload, std::size_t theSize)
{
  cmp::In anInOcct(thePayload, theSize, theCallIndex);
  cmp::In anInClone(thePayload, theSize, theCallIndex);
  cmp::Out anOutOcct;
  cmp::Out anOutClone;
  theCase.pair.occt->runner(theCase.pair.occt->body, anInOcct, anOutOcct);
  theCase.pair.clone->runner(theCase.pair.clone->body, anInClone, anOutClone);
  ++counters().calls;
  const cmp::CallDiff aDiff = cmp::compareOutputs(anOutOcct, anOutClone);
  const std::uint64_t aTolerance = std::max(theCase.pair.occt->maxUlp, theCase.pair.clone->maxUlp);
  if (aDiff.identical || (aTolerance > 0 && aDiff.ulp <= aTolerance))
  {
    return;
  }
  std::string aPayload;
  char aByte[4];
  for (std::size_t i = 0; i < theSize; ++i)
  {
    std::snprintf(aByte, sizeof(aByte), "%02x", thePayload[i]);
    aPayload += aByte;
  }
  std::fprintf(stderr,
               "\ntkml_fuzz: DIFFERENCE between OCCT and the clone\n"
               "  case:       %s (%s:%d)\n"
               "  call index: %d\n"
               "  payload:    %zu bytes, %zu read: %s\n"
               "  first:      %s\n"
               "  OCCT:       %s\n"
               "  clone:      %s\n",
               theCase.key.c_str(), theCase.pair.occt->file.c_str(), theCase.pair.occt->line, theCallIndex, theSize,
               anInOcct.bytesUsed(), aPayload.c_str(), aDiff.detail.c_str(), describe(anOutOcct).c_str(),
               describe(anOutClone).c_str());
  printCounts("at the difference");
  std::fflush(stderr);
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int* theArgc, char*** theArgv)
{
  (void)theArgc;
  (void)theArgv;
  std::fprintf(stderr, "tkml_fuzz: %zu cases (selector modulo %zu), %zu left out\n", fuzzCases().size(),
               fuzzCases().size(), sizeof(kExcluded) / sizeof(kExcluded[0]));
  std::atexit([] { printCounts("final"); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* theData, std::size_t theSize)
{
  const std::vector<FuzzCase>& aCases = fuzzCases();
  Counters& aCounters = counters();
  ++aCounters.executions;
  std::size_t aPos = 0;
  while (theSize - aPos >= kHeaderSize)
  {
    const FuzzCase& aCase = aCases[readU16(theData + aPos) % aCases.size()];
    const int aCallIndex = readU16(theData + aPos + 2);
    const std::size_t aLength = std::min<std::size_t>(theData[aPos + 4], theSize - aPos - kHeaderSize);
    aPos += kHeaderSize;
    runCall(aCase, aCallIndex, theData + aPos, aLength);
    aPos += aLength;
  }
  if ((aCounters.executions & 1023) == 0 && secondsSince(aCounters.lastReport) >= kProgressSeconds)
  {
    aCounters.lastReport = std::chrono::steady_clock::now();
    printCounts("progress");
  }
  return 0;
}
