// TKMath-lite comparison suite: every paired case as a GoogleTest test, plus the coverage check.

#include "harness/Compare_Types.hxx"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
//! A test name GoogleTest accepts: letters, digits and underscores.
std::string testName(const std::string& theMember, const std::string& theFamily)
{
  std::string aName;
  for (const char aChar : theMember + "__" + theFamily)
  {
    const bool aPlain =
        (aChar >= 'a' && aChar <= 'z') || (aChar >= 'A' && aChar <= 'Z') || (aChar >= '0' && aChar <= '9');
    if (aPlain)
    {
      aName += aChar;
    }
    else
    {
      // operator symbols become words, so that operator+ and operator- do not share a name
      static const char* const kWords[][2] = {{"+", "plus"},  {"-", "minus"}, {"*", "times"}, {"/", "div"},
                                              {"=", "eq"},    {"!", "not"},   {"^", "xor"},   {"&", ""},
                                              {"~", "tilde"}, {"<", "lt"},    {">", "gt"},    {"%", "mod"}};
      const char* aWord = "";
      for (const auto& aPair : kWords)
      {
        if (aChar == aPair[0][0])
        {
          aWord = aPair[1];
        }
      }
      if (*aWord != '\0')
      {
        aName += aWord;
      }
      else if (!aName.empty() && aName.back() != '_')
      {
        aName += '_';
      }
    }
  }
  return aName;
}

class PairTest : public testing::Test
{
public:
  explicit PairTest(cmp::Pair thePair) : myPair(thePair) {}

  void TestBody() override
  {
    const cmp::CaseResult aResult = cmp::runPair(myPair);
    EXPECT_EQ(aResult.beyondTolerance, 0)
        << aResult.beyondTolerance << " of " << aResult.calls
        << " calls differ from OCCT (outcome mismatches: " << aResult.outcomeMismatches
        << ", max ulp: " << aResult.maxUlp << "), seed " << cmp::suiteSeed() << ", case at " << myPair.occt->file << ":"
        << myPair.occt->line << "\n  "
        << (aResult.firstFailures.empty() ? std::string() : aResult.firstFailures.front())
        << (aResult.firstFailures.size() > 1 ? "\n  " + aResult.firstFailures[1] : std::string());
    EXPECT_EQ(aResult.outcomeMismatches, 0);
  }

private:
  cmp::Pair myPair;
};

std::vector<std::string>& pairingProblems()
{
  static std::vector<std::string> aProblems;
  return aProblems;
}

std::vector<cmp::Pair>& allPairs()
{
  static std::vector<cmp::Pair> aPairs = cmp::pairedCases(pairingProblems());
  return aPairs;
}
} // namespace

TEST(Harness, EveryCaseRunsOnBothSides)
{
  allPairs();
  for (const std::string& aProblem : pairingProblems())
  {
    ADD_FAILURE() << aProblem;
  }
  EXPECT_FALSE(allPairs().empty());
}

TEST(Harness, UlpDistanceCountsRepresentableSteps)
{
  EXPECT_EQ(cmp::ulpDistance(1.0, 1.0), 0u);
  EXPECT_EQ(cmp::ulpDistance(1.0, 1.0000000000000002), 1u);
  EXPECT_EQ(cmp::ulpDistance(0.0, -0.0), 1u);
  EXPECT_EQ(cmp::ulpDistance(4.9406564584124654e-324, -4.9406564584124654e-324), 3u);
  EXPECT_EQ(cmp::ulpDistance(std::nan(""), -std::nan("")), 0u);
  EXPECT_EQ(cmp::ulpDistance(std::nan(""), 1.0), UINT64_MAX);
}

TEST(Harness, SignOfZeroIsADifference)
{
  cmp::Out anA, aB;
  anA.put(0.0);
  aB.put(-0.0);
  EXPECT_FALSE(cmp::compareOutputs(anA, aB).identical);
  cmp::Out aC, aD;
  aC.put(std::nan(""));
  aD.put(-std::nan(""));
  aC.text("[nan, 1]");
  aD.text("[-nan, 1]");
  EXPECT_TRUE(cmp::compareOutputs(aC, aD).identical);
  aD.outcome = "Standard_OutOfRange";
  EXPECT_TRUE(cmp::compareOutputs(aC, aD).outcomeDiffers);
}

TEST(Harness, DrawLogKeepsEveryTopLevelDrawAndChangesNone)
{
  cmp::In aPlain(cmp::kDefaultSuiteSeed, 7);
  cmp::In aRecorded(cmp::kDefaultSuiteSeed, 7);
  std::vector<cmp::Draw> aLog;
  aRecorded.recordDraws(&aLog);
  double aX = 0.0, aY = 0.0, aZ = 0.0, aRx = 0.0, aRy = 0.0, aRz = 0.0;
  EXPECT_EQ(cmp::hexDouble(aPlain.real()), cmp::hexDouble(aRecorded.real()));
  EXPECT_EQ(aPlain.pick(6), aRecorded.pick(6));
  aPlain.unit(aX, aY, aZ);
  aRecorded.unit(aRx, aRy, aRz);
  EXPECT_EQ(cmp::hexDouble(aX) + cmp::hexDouble(aY) + cmp::hexDouble(aZ),
            cmp::hexDouble(aRx) + cmp::hexDouble(aRy) + cmp::hexDouble(aRz));
  EXPECT_EQ(aPlain.flag(), aRecorded.flag());
  EXPECT_EQ(aPlain.index(), aRecorded.index());
  // real() draws a pick and an ordinary() inside: one entry, not three
  ASSERT_EQ(aLog.size(), 5u);
  EXPECT_EQ(cmp::describeDraw(aLog[0]).rfind("real 0x", 0), 0u) << cmp::describeDraw(aLog[0]);
  EXPECT_EQ(cmp::describeDraw(aLog[1]).rfind("pick(6) ", 0), 0u) << cmp::describeDraw(aLog[1]);
  EXPECT_EQ(cmp::describeDraw(aLog[2]),
            "unit (" + cmp::hexDouble(aRx) + ", " + cmp::hexDouble(aRy) + ", " + cmp::hexDouble(aRz) + ")");
  EXPECT_EQ(cmp::describeDraw(aLog[3]).rfind("flag ", 0), 0u);
  EXPECT_EQ(cmp::describeDraw(aLog[4]).rfind("index ", 0), 0u);
}

TEST(Harness, ReplayGivesTheCallTheRunMade)
{
  const cmp::Pair& aPair = allPairs().front();
  const cmp::CallReplay aReplay = cmp::replayCall(aPair, 3);
  EXPECT_TRUE(aReplay.diff.identical) << aReplay.diff.detail;
  EXPECT_EQ(aReplay.call, 3);
  ASSERT_EQ(aReplay.drawsOcct.size(), aReplay.drawsClone.size());
  for (std::size_t i = 0; i < aReplay.drawsOcct.size(); ++i)
  {
    EXPECT_EQ(cmp::describeDraw(aReplay.drawsOcct[i]), cmp::describeDraw(aReplay.drawsClone[i]));
  }
}

TEST(Coverage, LeftOutMembersAreListedApartNotUncovered)
{
  cmp::Scenario aCase;
  aCase.cls = "gp_Foo";
  aCase.member = "Bar() const";
  cmp::Pair aPair;
  aPair.occt = &aCase;
  aPair.clone = &aCase;
  cmp::LeftOut aNote;
  aNote.cls = "gp_Foo";
  aNote.member = "Baz()";
  aNote.reason = "not in this OCCT";
  cmp::LeftOut aStray = aNote;
  aStray.member = "NoSuchMember()";
  const cmp::Coverage aCoverage =
      cmp::checkCoverage({aPair}, {"gp_Foo::Bar() const", "gp_Foo::Baz()", "gp_Foo::Qux()"}, {aNote, aStray});
  ASSERT_EQ(aCoverage.leftOut.size(), 1u);
  EXPECT_EQ(aCoverage.leftOut[0].member, "Baz()");
  EXPECT_EQ(aCoverage.uncovered, std::vector<std::string>{"gp_Foo::Qux()"});
  EXPECT_EQ(aCoverage.unknown, std::vector<std::string>{"gp_Foo::NoSuchMember()"});
}

TEST(Coverage, EveryPublicMemberHasAComparison)
{
  std::string anError;
  const std::vector<std::string> aRequired = cmp::requiredMembers(TKML_MEMBERS_FILE, anError);
  ASSERT_TRUE(anError.empty()) << anError;
  // members left out for this OCCT (CMP_LEFT_OUT, with a reason) are no failure; the report lists them
  std::vector<std::string> aProblems;
  const cmp::Coverage aCoverage = cmp::checkCoverage(allPairs(), aRequired, cmp::leftOutMembers(aProblems));
  for (const std::string& aProblem : aProblems)
  {
    ADD_FAILURE() << aProblem;
  }
  for (const std::string& aMember : aCoverage.uncovered)
  {
    ADD_FAILURE() << "no comparison for " << aMember;
  }
  for (const std::string& aMember : aCoverage.unknown)
  {
    ADD_FAILURE() << "a case names a member that is not in the public headers: " << aMember;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  std::printf("comparison seed: %" PRIu64 "\n", cmp::suiteSeed());
  for (const cmp::Pair& aPair : allPairs())
  {
    const cmp::Scenario& aCase = *aPair.occt;
    testing::RegisterTest(aCase.cls.c_str(), testName(aCase.member, aCase.family).c_str(), nullptr, nullptr,
                          aCase.file.c_str(), aCase.line, [aPair]() -> testing::Test* { return new PairTest(aPair); });
  }
  return RUN_ALL_TESTS();
}
