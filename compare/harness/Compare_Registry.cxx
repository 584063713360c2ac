// TKMath-lite comparison suite: the registry of cases, the pairing of sides and the bit comparison.

#include "harness/Compare_Input.hxx"
#include "harness/Compare_Types.hxx"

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

std::uint64_t bitsOf(double theValue)
{
  std::uint64_t aBits = 0;
  std::memcpy(&aBits, &theValue, sizeof(aBits));
  return aBits;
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

std::string describeValues(const std::vector<double>& theValues)
{
  std::string aText = "[";
  for (std::size_t i = 0; i < theValues.size(); ++i)
  {
    aText += (i == 0 ? "" : ", ") + hexDouble(theValues[i]);
  }
  return aText + "]";
}
} // namespace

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

std::vector<Pair> pairedCases(std::vector<std::string>& theProblems)
{
  std::map<std::string, Pair> aByName;
  std::vector<std::string> anOrder;
  for (const Scenario& aCase : registry())
  {
    const std::string aKey = aCase.cls + "::" + aCase.member + " [" + aCase.family + "]";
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

std::uint64_t ulpDistance(double theA, double theB)
{
  const bool aNanA = std::isnan(theA);
  const bool aNanB = std::isnan(theB);
  if (aNanA || aNanB)
  {
    return (aNanA && aNanB) ? 0 : UINT64_MAX;
  }
  // Map the bits onto a line where neighbouring doubles are neighbouring integers (-0 next to +0).
  const auto anOrdered = [](double theValue) -> std::int64_t
  {
    const std::uint64_t aBits = bitsOf(theValue);
    return (aBits >> 63) != 0 ? -static_cast<std::int64_t>(aBits & 0x7fffffffffffffffULL) - 1
                              : static_cast<std::int64_t>(aBits);
  };
  const std::int64_t aA = anOrdered(theA);
  const std::int64_t aB = anOrdered(theB);
  return aA > aB ? static_cast<std::uint64_t>(aA) - static_cast<std::uint64_t>(aB)
                 : static_cast<std::uint64_t>(aB) - static_cast<std::uint64_t>(aA);
}

std::string hexDouble(double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%a", theValue);
  return aBuffer;
}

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
      const bool aSame = (std::isnan(anExpected) && std::isnan(aGot)) || bitsOf(anExpected) == bitsOf(aGot);
      if (aSame)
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

CaseResult runPair(const Pair& thePair)
{
  const Scenario& aCase = *thePair.occt;
  const std::uint64_t aSeed = suiteSeed() ^ hashName(aCase.cls + "::" + aCase.member + "|" + aCase.family);
  const int aCount = std::max(aCase.cases, thePair.clone->cases);
  CaseResult aResult;
  for (int aCall = 0; aCall < aCount; ++aCall)
  {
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
  return aResult;
}

std::uint64_t suiteSeed()
{
  static const std::uint64_t aSeed = []
  {
    const char* anOverride = std::getenv("TKML_COMPARE_SEED");
    return anOverride != nullptr ? std::strtoull(anOverride, nullptr, 0) : 20261213ULL;
  }();
  return aSeed;
}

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

Coverage checkCoverage(const std::vector<Pair>& thePairs, const std::vector<std::string>& theRequired)
{
  Coverage aCoverage;
  std::map<std::string, int> aCovered;
  for (const Pair& aPair : thePairs)
  {
    ++aCovered[aPair.occt->cls + "::" + aPair.occt->member];
  }
  std::map<std::string, int> aKnown;
  for (const std::string& aMember : theRequired)
  {
    aKnown[aMember] = 1;
    if (aCovered.find(aMember) == aCovered.end())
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
  return aCoverage;
}

} // namespace cmp
