// TKMath-lite comparison suite: the registry of cases, the pairing of sides and the bit comparison.

#include "harness/Compare_Input.hxx"
#include "harness/Compare_Types.hxx"

#include "TKMathLite_Bits.hxx"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace cmp
{

namespace
{
//! FNV-1a: a stable hash of a case's name, so each case has its own fixed seed.
std::uint64_t hashName(const std::string& theText)
{
  std::uint64_t aHash = 0xcbf29ce484222325ULL;
  for (const char aChar : theText)
  {
    aHash ^= static_cast<unsigned char>(aChar);
    aHash *= 0x100000001b3ULL;
  }
  return aHash;
}

//! NaN text prints as "nan", "-nan" or (with showpos) "+nan" depending on a sign no algorithm fixes:
//! any NaN equals any NaN.
std::string withoutNanSigns(std::string theText)
{
  for (const char* aSigned : {"-nan", "+nan"})
  {
    std::string::size_type aPos = 0;
    while ((aPos = theText.find(aSigned, aPos)) != std::string::npos)
    {
      theText.erase(aPos, 1);
    }
  }
  return theText;
}
} // namespace

std::string describeValues(const std::vector<double>& theValues)
{
  std::string aText = "[";
  for (std::size_t i = 0; i < theValues.size(); ++i)
  {
    aText += (i == 0 ? "" : ", ") + hexDouble(theValues[i]);
  }
  return aText + "]";
}

std::vector<Scenario>& registry()
{
  static std::vector<Scenario> aCases;
  return aCases;
}

Registrar::Registrar(int theSide, const char* theClass, const char* theMember, const char* theFamily, int theCases,
                     std::uint64_t theMaxUlp, CaseBody theBody, SideRunner theRunner, const char* theFile, int theLine)
{
  Scenario aCase;
  aCase.side = theSide;
  aCase.cls = theClass;
  aCase.member = theMember;
  aCase.family = theFamily;
  aCase.cases = theCases;
  aCase.maxUlp = theMaxUlp;
  aCase.body = theBody;
  aCase.runner = theRunner;
  aCase.file = theFile;
  aCase.line = theLine;
  registry().push_back(aCase);
}

std::vector<LeftOut>& leftOutRegistry()
{
  static std::vector<LeftOut> aNotes;
  return aNotes;
}

LeftOutRegistrar::LeftOutRegistrar(int theSide, const char* theClass, const char* theMember, const char* theReason,
                                   const char* theFile, int theLine)
{
  LeftOut aNote;
  aNote.side = theSide;
  aNote.cls = theClass;
  aNote.member = theMember;
  aNote.reason = theReason;
  aNote.file = theFile;
  aNote.line = theLine;
  leftOutRegistry().push_back(aNote);
}

std::vector<LeftOut> leftOutMembers(std::vector<std::string>& theProblems)
{
  std::map<std::string, int> aSides; // "Class::member" -> bit 1: OCCT side, bit 2: clone side
  std::vector<LeftOut> aNotes;
  for (const LeftOut& aNote : leftOutRegistry())
  {
    const std::string aKey = aNote.cls + "::" + aNote.member;
    int& aSeen = aSides[aKey];
    if (aSeen == 0)
    {
      aNotes.push_back(aNote);
    }
    aSeen |= aNote.side == 0 ? 1 : 2;
  }
  for (const auto& anEntry : aSides)
  {
    if (anEntry.second != 3)
    {
      theProblems.push_back("member left out on one side only: " + anEntry.first);
    }
  }
  return aNotes;
}

Reference& reference()
{
  static Reference aReference;
  return aReference;
}

std::vector<Pair> pairedCases(std::vector<std::string>& theProblems)
{
  std::map<std::string, Pair> aByName;
  std::vector<std::string> anOrder;
  for (const Scenario& aCase : registry())
  {
    const std::string aKey = caseKey(aCase);
    Pair& aPair = aByName[aKey];
    const Scenario*& aSlot = aCase.side == 0 ? aPair.occt : aPair.clone;
    if (aSlot != nullptr)
    {
      theProblems.push_back("case registered twice: " + aKey + " (" + aCase.file + ":" + std::to_string(aCase.line) +
                            ")");
      continue;
    }
    if (aPair.occt == nullptr && aPair.clone == nullptr)
    {
      anOrder.push_back(aKey);
    }
    aSlot = &aCase;
  }
  std::vector<Pair> aPairs;
  for (const std::string& aKey : anOrder)
  {
    const Pair& aPair = aByName[aKey];
    if (aPair.occt == nullptr || aPair.clone == nullptr)
    {
      theProblems.push_back("case compiled on one side only: " + aKey);
      continue;
    }
    aPairs.push_back(aPair);
  }
  return aPairs;
}

std::uint64_t ulpDistance(double theA, double theB) { return TKMathLite_Bits::UlpDistance(theA, theB); }

std::string hexDouble(double theValue) { return TKMathLite_Bits::HexText(theValue); }

CallDiff compareOutputs(const Out& theOcct, const Out& theClone)
{
  CallDiff aDiff;
  if (theOcct.outcome != theClone.outcome)
  {
    aDiff.identical = false;
    aDiff.outcomeDiffers = true;
    aDiff.ulp = UINT64_MAX;
    aDiff.detail = "outcome: OCCT " + theOcct.outcome + ", clone " + theClone.outcome;
  }
  if (theOcct.values.size() != theClone.values.size())
  {
    aDiff.identical = false;
    aDiff.ulp = UINT64_MAX;
    if (aDiff.detail.empty())
    {
      aDiff.detail = "value count: OCCT " + std::to_string(theOcct.values.size()) + " " +
                     describeValues(theOcct.values) + ", clone " + std::to_string(theClone.values.size()) + " " +
                     describeValues(theClone.values);
    }
  }
  else
  {
    for (std::size_t i = 0; i < theOcct.values.size(); ++i)
    {
      const double anExpected = theOcct.values[i];
      const double aGot = theClone.values[i];
      if (TKMathLite_Bits::SameBitsOrBothNaN(anExpected, aGot))
      {
        continue;
      }
      const std::uint64_t anUlp = ulpDistance(anExpected, aGot);
      aDiff.identical = false;
      aDiff.ulp = std::max(aDiff.ulp, anUlp);
      if (aDiff.detail.empty())
      {
        aDiff.detail = "value " + std::to_string(i) + ": expected " + hexDouble(anExpected) + ", got " +
                       hexDouble(aGot) + ", " +
                       (anUlp == UINT64_MAX ? std::string("NaN vs number") : std::to_string(anUlp) + " ulp");
      }
    }
  }
  if (withoutNanSigns(theOcct.textOut) != withoutNanSigns(theClone.textOut))
  {
    aDiff.identical = false;
    aDiff.ulp = UINT64_MAX;
    if (aDiff.detail.empty())
    {
      aDiff.detail = "text: expected \"" + theOcct.textOut + "\", got \"" + theClone.textOut + "\"";
    }
  }
  return aDiff;
}

std::string caseKey(const Scenario& theCase)
{
  return theCase.cls + "::" + theCase.member + " [" + theCase.family + "]";
}

std::uint64_t caseSeed(const Scenario& theCase)
{
  return suiteSeed() ^ hashName(theCase.cls + "::" + theCase.member + "|" + theCase.family);
}

long long callCount(const Pair& thePair, int theRounds)
{
  return static_cast<long long>(std::max(thePair.occt->cases, thePair.clone->cases)) * theRounds;
}

CaseResult runPair(const Pair& thePair) { return runPair(thePair, RunOptions()); }

CaseResult runPair(const Pair& thePair, const RunOptions& theOptions)
{
  const Scenario& aCase = *thePair.occt;
  const std::uint64_t aSeed = caseSeed(aCase);
  const long long aCount = callCount(thePair, theOptions.rounds);
  CaseResult aResult;
  for (long long aCallIndex = 0; aCallIndex < aCount; ++aCallIndex)
  {
    const int aCall = static_cast<int>(aCallIndex);
    if (theOptions.progress && aCall % kProgressStride == 0 && aCall > 0)
    {
      theOptions.progress(aCall);
    }
    In anInOcct(aSeed, aCall);
    In anInClone(aSeed, aCall);
    Out anOutOcct;
    Out anOutClone;
    aCase.runner(aCase.body, anInOcct, anOutOcct);
    thePair.clone->runner(thePair.clone->body, anInClone, anOutClone);
    const CallDiff aDiff = compareOutputs(anOutOcct, anOutClone);
    ++aResult.calls;
    if (aDiff.identical)
    {
      ++aResult.identical;
      continue;
    }
    if (aDiff.outcomeDiffers)
    {
      ++aResult.outcomeMismatches;
    }
    aResult.maxUlp = std::max(aResult.maxUlp, aDiff.ulp);
    if (aDiff.ulp > aCase.maxUlp)
    {
      ++aResult.beyondTolerance;
      if (aResult.mismatchCalls.size() < theOptions.keptMismatches)
      {
        aResult.mismatchCalls.push_back(aCall);
      }
      if (aResult.firstFailures.size() < 3)
      {
        aResult.firstFailures.push_back(
            "call " + std::to_string(aCall) + ": " + aDiff.detail +
            (anOutOcct.inputs.empty() ? std::string() : "\n    inputs: " + describeValues(anOutOcct.inputs)) +
            "\n    OCCT:  " + anOutOcct.outcome + " " + describeValues(anOutOcct.values) +
            "\n    clone: " + anOutClone.outcome + " " + describeValues(anOutClone.values));
      }
    }
  }
  if (theOptions.progress)
  {
    theOptions.progress(aResult.calls);
  }
  return aResult;
}

CallReplay replayCall(const Pair& thePair, int theCall)
{
  const Scenario& aCase = *thePair.occt;
  const std::uint64_t aSeed = caseSeed(aCase);
  CallReplay aReplay;
  aReplay.call = theCall;
  In anInOcct(aSeed, theCall);
  In anInClone(aSeed, theCall);
  anInOcct.recordDraws(&aReplay.drawsOcct);
  anInClone.recordDraws(&aReplay.drawsClone);
  aCase.runner(aCase.body, anInOcct, aReplay.occt);
  thePair.clone->runner(thePair.clone->body, anInClone, aReplay.clone);
  aReplay.diff = compareOutputs(aReplay.occt, aReplay.clone);
  aReplay.beyondTolerance = !aReplay.diff.identical && aReplay.diff.ulp > aCase.maxUlp;
  return aReplay;
}

std::string describeDraw(const Draw& theDraw)
{
  std::string aText = theDraw.name;
  switch (theDraw.kind)
  {
  case Draw::Kind::Real:
    return aText + " " + hexDouble(theDraw.values[0]);
  case Draw::Kind::Triple:
    return aText + " (" + hexDouble(theDraw.values[0]) + ", " + hexDouble(theDraw.values[1]) + ", " +
           hexDouble(theDraw.values[2]) + ")";
  case Draw::Kind::Integer:
    if (theDraw.count > 0)
    {
      aText += "(" + std::to_string(theDraw.count) + ")";
    }
    return aText + " " + std::to_string(theDraw.integer);
  case Draw::Kind::Flag:
    return aText + (theDraw.integer != 0 ? " true" : " false");
  default:
  {
    char aBuffer[32];
    std::snprintf(aBuffer, sizeof(aBuffer), " 0x%016" PRIx64, theDraw.bits);
    return aText + aBuffer;
  }
  }
}

namespace
{
std::uint64_t& seedSlot()
{
  static std::uint64_t aSeed = []
  {
    const char* anOverride = std::getenv("TKML_COMPARE_SEED");
    return anOverride != nullptr ? std::strtoull(anOverride, nullptr, 0) : kDefaultSuiteSeed;
  }();
  return aSeed;
}
} // namespace

std::uint64_t suiteSeed() { return seedSlot(); }

void setSuiteSeed(std::uint64_t theSeed) { seedSlot() = theSeed; }

std::vector<std::string> requiredMembers(const std::string& theListFile, std::string& theError)
{
  std::vector<std::string> aMembers;
  std::ifstream aFile(theListFile);
  if (!aFile)
  {
    theError = "cannot read the member list " + theListFile;
    return aMembers;
  }
  std::string aLine;
  while (std::getline(aFile, aLine))
  {
    if (!aLine.empty() && aLine[0] != '#')
    {
      aMembers.push_back(aLine);
    }
  }
  if (aMembers.empty())
  {
    theError = "the member list " + theListFile + " is empty";
  }
  return aMembers;
}

Coverage checkCoverage(const std::vector<Pair>& thePairs, const std::vector<std::string>& theRequired,
                       const std::vector<LeftOut>& theLeftOut)
{
  Coverage aCoverage;
  std::map<std::string, int> aCovered;
  for (const Pair& aPair : thePairs)
  {
    ++aCovered[aPair.occt->cls + "::" + aPair.occt->member];
  }
  std::map<std::string, const LeftOut*> aNoted;
  for (const LeftOut& aNote : theLeftOut)
  {
    aNoted[aNote.cls + "::" + aNote.member] = &aNote;
  }
  std::map<std::string, int> aKnown;
  for (const std::string& aMember : theRequired)
  {
    aKnown[aMember] = 1;
    if (aCovered.find(aMember) != aCovered.end())
    {
      continue;
    }
    const auto aNote = aNoted.find(aMember);
    if (aNote != aNoted.end())
    {
      aCoverage.leftOut.push_back(*aNote->second);
    }
    else
    {
      aCoverage.uncovered.push_back(aMember);
    }
  }
  for (const auto& anEntry : aCovered)
  {
    if (aKnown.find(anEntry.first) == aKnown.end())
    {
      aCoverage.unknown.push_back(anEntry.first);
    }
  }
  for (const auto& anEntry : aNoted)
  {
    if (aKnown.find(anEntry.first) == aKnown.end() && aCovered.find(anEntry.first) == aCovered.end())
    {
      aCoverage.unknown.push_back(anEntry.first);
    }
  }
  return aCoverage;
}

} // namespace cmp
