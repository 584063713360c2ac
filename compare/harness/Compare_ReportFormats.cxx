// TKMath-lite comparison suite: the report's output formats besides the table: the text block of a differing
// call (shared by the table and the JUnit file), JSON and JUnit XML.
#include "harness/Compare_ReportData.hxx"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string ulpText(std::uint64_t theUlp) { return theUlp == UINT64_MAX ? std::string("n/a") : std::to_string(theUlp); }

//! A shell word: the text in single quotes (a quote inside closes, escapes and reopens).
std::string shellQuoted(const std::string& theText)
{
  std::string aQuoted = "'";
  for (const char aChar : theText)
  {
    aQuoted += aChar == '\'' ? std::string("'\\''") : std::string(1, aChar);
  }
  return aQuoted + "'";
}

//! Pieces joined with ", " into lines of at most about kWidth characters, each line after theIndent; past
//! theMaxPieces (0: no limit), a note of how many more there are.
std::string wrapped(const std::vector<std::string>& thePieces, std::size_t theMaxPieces, const std::string& theIndent,
                    const char* theMoreNote)
{
  const std::size_t kWidth = 110;
  const std::size_t aShown =
      theMaxPieces == 0 ? thePieces.size() : std::min<std::size_t>(thePieces.size(), theMaxPieces);
  std::string aText;
  std::string aLine;
  for (std::size_t i = 0; i < aShown; ++i)
  {
    const std::string aPiece = thePieces[i] + (i + 1 < thePieces.size() ? "," : "");
    if (!aLine.empty() && aLine.size() + 1 + aPiece.size() > kWidth)
    {
      aText += theIndent + aLine + "\n";
      aLine.clear();
    }
    aLine += (aLine.empty() ? "" : " ") + aPiece;
  }
  if (aShown < thePieces.size())
  {
    aLine += (aLine.empty() ? "" : " ") + std::string("... ") + std::to_string(thePieces.size() - aShown) + " more" +
             theMoreNote;
  }
  if (!aLine.empty())
  {
    aText += theIndent + aLine + "\n";
  }
  return aText;
}

std::vector<std::string> hexPieces(const std::vector<double>& theValues)
{
  std::vector<std::string> aPieces;
  for (const double aValue : theValues)
  {
    aPieces.push_back(cmp::hexDouble(aValue));
  }
  return aPieces;
}

//! What one side did: "returned [..]" or "threw Standard_ConstructionError, emitted [..]" on the first line after
//! theLabel, the values wrapped below it when there are many, the text (escaped) last.
std::string outcomeLines(const std::string& theLabel, const cmp::Out& theOut, const std::string& theMore)
{
  const std::size_t kInlineValues = 4;
  std::string aHead = theLabel + (theOut.outcome == "none" ? std::string("returned") : "threw " + theOut.outcome);
  std::string aBody;
  if (theOut.values.size() <= kInlineValues)
  {
    if (theOut.outcome == "none" || !theOut.values.empty())
    {
      aHead += (theOut.outcome == "none" ? " " : ", emitted ") + cmp::describeValues(theOut.values);
    }
  }
  else
  {
    aHead += (theOut.outcome == "none" ? " " : ", emitted ") + std::to_string(theOut.values.size()) + " values:";
    aBody = wrapped(hexPieces(theOut.values), 0, theMore, "");
  }
  std::string aText = aHead + "\n" + aBody;
  if (!theOut.textOut.empty())
  {
    std::string anEscaped;
    for (const char aChar : theOut.textOut)
    {
      anEscaped += aChar == '\n' ? std::string("\\n") : std::string(1, aChar);
    }
    aText += theMore + "text \"" + anEscaped + "\"\n";
  }
  return aText;
}

//! The draws, wrapped (see wrapped).
std::string drawLines(const std::vector<cmp::Draw>& theDraws, std::size_t theMaxDraws, const std::string& theIndent)
{
  std::vector<std::string> aPieces;
  for (const cmp::Draw& aDraw : theDraws)
  {
    aPieces.push_back(cmp::describeDraw(aDraw));
  }
  const std::string aText = wrapped(aPieces, theMaxDraws, theIndent, " (--repro lists them all)");
  return aText.empty() ? theIndent + "(no draws)\n" : aText;
}

//! Index of the first draw where the two logs part, or the common length when one is a prefix of the other.
std::size_t firstDifferentDraw(const std::vector<cmp::Draw>& theA, const std::vector<cmp::Draw>& theB)
{
  const std::size_t aCommon = std::min(theA.size(), theB.size());
  for (std::size_t i = 0; i < aCommon; ++i)
  {
    if (cmp::describeDraw(theA[i]) != cmp::describeDraw(theB[i]))
    {
      return i;
    }
  }
  return aCommon;
}

const char* modeName(cmp::Mode theMode)
{
  switch (theMode)
  {
  case cmp::Mode::Wide:
    return "huge/tiny";
  case cmp::Mode::Special:
    return "special";
  case cmp::Mode::Mixed:
    return "mixed";
  case cmp::Mode::Ties:
    return "ties";
  default:
    return "ordinary";
  }
}

// ---- JSON ----

std::string jsonString(const std::string& theText)
{
  std::string aQuoted = "\"";
  for (const char aChar : theText)
  {
    const unsigned char aByte = static_cast<unsigned char>(aChar);
    if (aChar == '"' || aChar == '\\')
    {
      aQuoted += '\\';
      aQuoted += aChar;
    }
    else if (aChar == '\n')
    {
      aQuoted += "\\n";
    }
    else if (aChar == '\t')
    {
      aQuoted += "\\t";
    }
    else if (aByte < 0x20)
    {
      char aBuffer[8];
      std::snprintf(aBuffer, sizeof(aBuffer), "\\u%04x", aByte);
      aQuoted += aBuffer;
    }
    else
    {
      aQuoted += aChar;
    }
  }
  return aQuoted + "\"";
}

std::string jsonUlp(std::uint64_t theUlp)
{
  return theUlp == UINT64_MAX ? std::string("null") : std::to_string(theUlp);
}

std::string jsonStrings(const std::vector<std::string>& theItems)
{
  std::string aText = "[";
  for (std::size_t i = 0; i < theItems.size(); ++i)
  {
    aText += (i == 0 ? "" : ", ") + jsonString(theItems[i]);
  }
  return aText + "]";
}

std::string jsonOut(const cmp::Out& theOut)
{
  std::vector<std::string> aValues;
  for (const double aValue : theOut.values)
  {
    aValues.push_back(cmp::hexDouble(aValue));
  }
  return "{\"outcome\": " + jsonString(theOut.outcome) + ", \"values\": " + jsonStrings(aValues) +
         ", \"text\": " + jsonString(theOut.textOut) + "}";
}

std::string jsonDraws(const std::vector<cmp::Draw>& theDraws)
{
  std::vector<std::string> aTexts;
  for (const cmp::Draw& aDraw : theDraws)
  {
    aTexts.push_back(cmp::describeDraw(aDraw));
  }
  return jsonStrings(aTexts);
}

// ---- JUnit ----

std::string xmlEscaped(const std::string& theText)
{
  std::string anEscaped;
  for (const char aChar : theText)
  {
    switch (aChar)
    {
    case '&':
      anEscaped += "&amp;";
      break;
    case '<':
      anEscaped += "&lt;";
      break;
    case '>':
      anEscaped += "&gt;";
      break;
    case '"':
      anEscaped += "&quot;";
      break;
    default:
      // control characters other than tab and line breaks are not allowed in XML 1.0
      if (static_cast<unsigned char>(aChar) < 0x20 && aChar != '\n' && aChar != '\t' && aChar != '\r')
      {
        anEscaped += '?';
      }
      else
      {
        anEscaped += aChar;
      }
    }
  }
  return anEscaped;
}

std::string summaryOf(const report::MemberRow& theRow)
{
  return std::to_string(theRow.calls - theRow.identical) + " of " + std::to_string(theRow.calls) +
         " calls differ, max ulp " + ulpText(theRow.maxUlp) + ", " + std::to_string(theRow.outcomeMismatches) +
         " outcome mismatches";
}
} // namespace

namespace report
{
long long Run::calls() const
{
  long long aSum = 0;
  for (const MemberRow& aRow : rows)
  {
    aSum += aRow.calls;
  }
  return aSum;
}

long long Run::identical() const
{
  long long aSum = 0;
  for (const MemberRow& aRow : rows)
  {
    aSum += aRow.identical;
  }
  return aSum;
}

long long Run::outcomeMismatches() const
{
  long long aSum = 0;
  for (const MemberRow& aRow : rows)
  {
    aSum += aRow.outcomeMismatches;
  }
  return aSum;
}

long long Run::beyond() const
{
  long long aSum = 0;
  for (const MemberRow& aRow : rows)
  {
    aSum += aRow.beyond;
  }
  return aSum;
}

std::size_t Run::mismatchingMembers() const
{
  std::size_t aCount = 0;
  for (const MemberRow& aRow : rows)
  {
    aCount += aRow.mismatch() ? 1 : 0;
  }
  return aCount;
}

bool Run::coverageClean() const
{
  return coverage.uncovered.empty() && coverage.unknown.empty() && problems.empty() && cases > 0;
}

int Run::exitStatus() const
{
  if (!coverageClean())
  {
    return 1;
  }
  return mismatchingMembers() == 0 || expectDifferences ? 0 : 1;
}

std::string Run::reproCommand(const std::string& theId) const
{
  std::string aCommand = program;
  if (seed != cmp::kDefaultSuiteSeed)
  {
    aCommand += " --seed " + std::to_string(seed);
  }
  return aCommand + " --repro " + shellQuoted(theId);
}

std::string callBlock(const Run& theRun, const ShownCall& theCall, const std::string& theIndent,
                      std::size_t theMaxDraws)
{
  const cmp::CallReplay& aReplay = theCall.replay;
  const std::string aMore = theIndent + "         ";
  std::string aText = theIndent + "call   " + theCall.id + " (input mode " + modeName(cmp::In(0, aReplay.call).mode()) +
                      ", " + std::to_string(aReplay.drawsOcct.size()) + " draws)\n";
  aText += theIndent + "inputs\n" + drawLines(aReplay.drawsOcct, theMaxDraws, aMore);
  const std::size_t aParting = firstDifferentDraw(aReplay.drawsOcct, aReplay.drawsClone);
  if (aParting != aReplay.drawsOcct.size() || aParting != aReplay.drawsClone.size())
  {
    const std::vector<cmp::Draw> aRest(aReplay.drawsClone.begin() + static_cast<std::ptrdiff_t>(aParting),
                                       aReplay.drawsClone.end());
    aText += theIndent + "clone's draws from draw " + std::to_string(aParting + 1) +
             " on (after a result that differs)\n" + drawLines(aRest, theMaxDraws, aMore);
  }
  aText += outcomeLines(theIndent + "OCCT   ", aReplay.occt, aMore);
  aText += outcomeLines(theIndent + "clone  ", aReplay.clone, aMore);
  aText +=
      theIndent + "first  " +
      (aReplay.diff.identical ? std::string("no difference: the call is identical to OCCT") : aReplay.diff.detail) +
      "\n";
  aText += theIndent + "repro  " + theRun.reproCommand(theCall.id) + "\n";
  return aText;
}

std::string mismatchBlock(const Run& theRun, const MemberRow& theRow)
{
  std::string aText = theRow.cls + "::" + theRow.member + ": " + summaryOf(theRow) + "\n";
  for (const ShownCall& aCall : theRow.shown)
  {
    aText += callBlock(theRun, aCall, "  ", kListedDraws);
  }
  return aText;
}

std::string jsonCall(const ShownCall& theCall)
{
  const cmp::CallReplay& aReplay = theCall.replay;
  return "{\"id\": " + jsonString(theCall.id) + ", \"call\": " + std::to_string(aReplay.call) +
         ", \"identical\": " + (aReplay.diff.identical ? "true" : "false") +
         ", \"beyond_tolerance\": " + (aReplay.beyondTolerance ? "true" : "false") +
         ", \"detail\": " + jsonString(aReplay.diff.detail) + ", \"inputs\": " + jsonDraws(aReplay.drawsOcct) +
         ", \"clone_inputs\": " + jsonDraws(aReplay.drawsClone) + ", \"occt\": " + jsonOut(aReplay.occt) +
         ", \"clone\": " + jsonOut(aReplay.clone) + "}";
}

std::string jsonReport(const Run& theRun)
{
  std::ostringstream aJson;
  const cmp::Reference& aRef = theRun.reference;
  aJson << "{\n  \"tool\": \"tkml_compare_report\",\n"
        << "  \"reference\": {\"occt_version\": " << jsonString(aRef.version)
        << ", \"headers\": " << jsonString(aRef.headers) << ", \"library\": " << jsonString(aRef.library)
        << ", \"build_type\": " << jsonString(aRef.buildType) << ", \"compiled_members_raise\": "
        << (theRun.compiledMembersRaise < 0 ? "null" : (theRun.compiledMembersRaise == 1 ? "true" : "false")) << "},\n"
        << "  \"seed\": " << theRun.seed << ",\n  \"rounds\": " << theRun.rounds << ",\n"
        << "  \"classes\": " << jsonString(theRun.classes)
        << ",\n  \"members_selected\": " << jsonString(theRun.members)
        << ",\n  \"user_defines\": " << jsonString(theRun.userDefines) << ",\n"
        << "  \"summary\": {\"members\": " << theRun.rows.size() << ", \"cases\": " << theRun.cases
        << ", \"calls\": " << theRun.calls() << ", \"identical\": " << theRun.identical()
        << ", \"outcome_mismatches\": " << theRun.outcomeMismatches() << ", \"beyond_tolerance\": " << theRun.beyond()
        << ", \"mismatching_members\": " << theRun.mismatchingMembers() << ", \"public_members\": " << theRun.required
        << ", \"uncovered\": " << theRun.coverage.uncovered.size()
        << ", \"left_out\": " << theRun.coverage.leftOut.size() << ", \"unknown\": " << theRun.coverage.unknown.size()
        << "},\n  \"members\": [\n";
  for (std::size_t i = 0; i < theRun.rows.size(); ++i)
  {
    const MemberRow& aRow = theRun.rows[i];
    aJson << "    {\"class\": " << jsonString(aRow.cls) << ", \"member\": " << jsonString(aRow.member)
          << ", \"cases\": " << aRow.cases << ", \"calls\": " << aRow.calls << ", \"identical\": " << aRow.identical
          << ", \"max_ulp\": " << jsonUlp(aRow.maxUlp) << ", \"outcome_mismatches\": " << aRow.outcomeMismatches
          << ", \"beyond_tolerance\": " << aRow.beyond << ", \"status\": "
          << (aRow.mismatch() ? "\"mismatch\"" : (aRow.differs() ? "\"within tolerance\"" : "\"identical\""))
          << ", \"first_mismatch\": " << (aRow.shown.empty() ? std::string("null") : jsonCall(aRow.shown.front()))
          << "}" << (i + 1 < theRun.rows.size() ? "," : "") << "\n";
  }
  aJson << "  ],\n  \"left_out\": [";
  for (std::size_t i = 0; i < theRun.coverage.leftOut.size(); ++i)
  {
    const cmp::LeftOut& aNote = theRun.coverage.leftOut[i];
    aJson << (i == 0 ? "" : ", ") << "{\"class\": " << jsonString(aNote.cls)
          << ", \"member\": " << jsonString(aNote.member) << ", \"reason\": " << jsonString(aNote.reason) << "}";
  }
  aJson << "],\n  \"uncovered\": " << jsonStrings(theRun.coverage.uncovered)
        << ",\n  \"unknown\": " << jsonStrings(theRun.coverage.unknown)
        << ",\n  \"problems\": " << jsonStrings(theRun.problems) << ",\n  \"exit_status\": " << theRun.exitStatus()
        << "\n}\n";
  return aJson.str();
}

std::string junitReport(const Run& theRun)
{
  // one test suite per class, in the order of the rows
  std::map<std::string, std::vector<const MemberRow*>> aByClass;
  for (const MemberRow& aRow : theRun.rows)
  {
    aByClass[aRow.cls].push_back(&aRow);
  }
  std::map<std::string, std::vector<const cmp::LeftOut*>> aLeftOut;
  for (const cmp::LeftOut& aNote : theRun.coverage.leftOut)
  {
    aLeftOut[aNote.cls].push_back(&aNote);
    aByClass[aNote.cls];
  }
  std::map<std::string, std::vector<std::string>> anUncovered;
  for (const std::string& aMember : theRun.coverage.uncovered)
  {
    const std::string::size_type aColons = aMember.find("::");
    const std::string aClass = aColons == std::string::npos ? aMember : aMember.substr(0, aColons);
    anUncovered[aClass].push_back(aColons == std::string::npos ? aMember : aMember.substr(aColons + 2));
    aByClass[aClass];
  }

  std::ostringstream aSuites;
  std::size_t aTests = 0, aFailures = 0, aSkipped = 0;
  double aSeconds = 0.0;
  for (const auto& aClass : aByClass)
  {
    std::ostringstream aCases;
    std::size_t aClassTests = 0, aClassFailures = 0, aClassSkipped = 0;
    double aClassSeconds = 0.0;
    for (const MemberRow* aRow : aClass.second)
    {
      ++aClassTests;
      aClassSeconds += aRow->seconds;
      aCases << "    <testcase classname=\"" << xmlEscaped(aRow->cls) << "\" name=\"" << xmlEscaped(aRow->member)
             << "\" time=\"" << aRow->seconds << "\"";
      if (!aRow->mismatch())
      {
        aCases << "/>\n";
        continue;
      }
      ++aClassFailures;
      aCases << ">\n      <failure type=\"mismatch\" message=\"" << xmlEscaped(summaryOf(*aRow)) << "\">"
             << xmlEscaped(mismatchBlock(theRun, *aRow)) << "</failure>\n    </testcase>\n";
    }
    for (const cmp::LeftOut* aNote : aLeftOut[aClass.first])
    {
      ++aClassTests;
      ++aClassSkipped;
      aCases << "    <testcase classname=\"" << xmlEscaped(aNote->cls) << "\" name=\"" << xmlEscaped(aNote->member)
             << "\" time=\"0\">\n      <skipped message=\"" << xmlEscaped("left out: " + aNote->reason)
             << "\"/>\n    </testcase>\n";
    }
    for (const std::string& aMember : anUncovered[aClass.first])
    {
      ++aClassTests;
      ++aClassFailures;
      aCases << "    <testcase classname=\"" << xmlEscaped(aClass.first) << "\" name=\"" << xmlEscaped(aMember)
             << "\" time=\"0\">\n      <failure type=\"coverage\" message=\"no comparison for this member\"/>\n"
             << "    </testcase>\n";
    }
    aSuites << "  <testsuite name=\"" << xmlEscaped(aClass.first) << "\" tests=\"" << aClassTests << "\" failures=\""
            << aClassFailures << "\" errors=\"0\" skipped=\"" << aClassSkipped << "\" time=\"" << aClassSeconds
            << "\">\n"
            << aCases.str() << "  </testsuite>\n";
    aTests += aClassTests;
    aFailures += aClassFailures;
    aSkipped += aClassSkipped;
    aSeconds += aClassSeconds;
  }
  if (!theRun.problems.empty() || !theRun.coverage.unknown.empty())
  {
    std::string aText;
    for (const std::string& aProblem : theRun.problems)
    {
      aText += aProblem + "\n";
    }
    for (const std::string& aMember : theRun.coverage.unknown)
    {
      aText += "unknown member id in a case: " + aMember + "\n";
    }
    ++aTests;
    ++aFailures;
    aSuites << "  <testsuite name=\"harness\" tests=\"1\" failures=\"1\" errors=\"0\" skipped=\"0\" time=\"0\">\n"
            << "    <testcase classname=\"harness\" name=\"pairing and coverage\" time=\"0\">\n"
            << "      <failure type=\"harness\" message=\"harness problems\">" << xmlEscaped(aText)
            << "</failure>\n    </testcase>\n  </testsuite>\n";
  }
  std::ostringstream aXml;
  aXml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<testsuites name=\"" << xmlEscaped("TKMath-lite against OpenCASCADE " + theRun.reference.version)
       << "\" tests=\"" << aTests << "\" failures=\"" << aFailures << "\" errors=\"0\" skipped=\"" << aSkipped
       << "\" time=\"" << aSeconds << "\">\n"
       << aSuites.str() << "</testsuites>\n";
  return aXml.str();
}
} // namespace report
