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

TEST(Coverage, EveryPublicMemberHasAComparison)
{
  std::string anError;
  const std::vector<std::string> aRequired = cmp::requiredMembers(TKML_MEMBERS_FILE, anError);
  ASSERT_TRUE(anError.empty()) << anError;
  const cmp::Coverage aCoverage = cmp::checkCoverage(allPairs(), aRequired);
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
