// TKMath-lite unit tests: Standard_CString.hxx: the string hashes from their definition (h = 33 h XOR c from 0,
// in 32 bits), IsEqual, and number reading and printing in the C locale whatever the process or thread locale.
#include <Standard_CString.hxx>

#include <gtest/gtest.h>

#include "TestCommaLocale.hxx"

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

namespace
{

//! The hash written out from its definition, for long strings.
std::int32_t referenceHash(const std::string& theText)
{
  std::uint32_t aHash = 0;
  for (char aChar : theText)
  {
    aHash = aHash * 33u ^ static_cast<std::uint32_t>(static_cast<int>(aChar));
  }
  return static_cast<std::int32_t>(aHash);
}

TEST(Standard_CString, HashCodesOfShortStrings)
{
  EXPECT_EQ(HashCodes("", 0), 0);
  EXPECT_EQ(HashCodes("a", 1), 97);
  EXPECT_EQ(HashCodes("ab", 2), (97 * 33) ^ 98);              // 3299
  EXPECT_EQ(HashCodes("ba", 2), (98 * 33) ^ 97);              // 3267: the order counts
  EXPECT_EQ(HashCodes("abc", 3), ((97 * 33) ^ 98) * 33 ^ 99); // 108832
  EXPECT_EQ(HashCodes("ab", 2), 3299);
}

TEST(Standard_CString, HashCodesCountsOnlyTheLengthGiven)
{
  EXPECT_EQ(HashCodes("abc", 2), HashCodes("ab", 2));
  EXPECT_EQ(HashCodes("abc", 0), 0);
  EXPECT_EQ(HashCodes("abc", -1), 0);
  EXPECT_EQ(HashCodes("abc", INT_MIN), 0);
  // a zero byte inside the length counts like any other character
  EXPECT_EQ(HashCodes("a\0b", 3), ((97 * 33) ^ 0) * 33 ^ 98);
}

TEST(Standard_CString, HashCodesTakesHighBytesAsChars)
{
  // a byte above 127 is a negative char where char is signed (x86-64), sign-extended into the hash
  const int aHigh = static_cast<int>(static_cast<char>('\x80'));
  EXPECT_EQ(HashCodes("\x80", 1), aHigh);
  EXPECT_EQ(HashCodes("\xff", 1), static_cast<int>(static_cast<char>('\xff')));
  if (std::is_signed<char>::value)
  {
    EXPECT_EQ(HashCodes("\xff", 1), -1);
  }
}

TEST(Standard_CString, HashCodesWrapsIn32Bits)
{
  std::string aLong(5000, ' ');
  for (size_t i = 0; i < aLong.size(); ++i)
  {
    aLong[i] = static_cast<char>(static_cast<unsigned char>(1 + (i * 37) % 255));
  }
  EXPECT_EQ(HashCodes(aLong.c_str(), static_cast<int>(aLong.size())), referenceHash(aLong));
  EXPECT_EQ(HashCodes("abcdefgh", 8), static_cast<int>(0xad903a88u)); // the first one past 2^31
}

TEST(Standard_CString, HashCodeBoundsAsTheIntHashDoes)
{
  // (h with its sign bit dropped) % upper + 1
  EXPECT_EQ(HashCode("", 100), 1);
  EXPECT_EQ(HashCode("a", 100), 98);
  EXPECT_EQ(HashCode("ab", 100), 3299 % 100 + 1);
  EXPECT_EQ(HashCode("abcdefgh", INT_MAX), static_cast<int>((0xad903a88u & 0x7fffffffu) % INT_MAX + 1));
  EXPECT_EQ(HashCode("\xff", 100), static_cast<int>(static_cast<char>('\xff')) < 0 ? INT_MAX % 100 + 1 : 256);
  EXPECT_EQ(HashCode("ab", 1), 1);
}

TEST(Standard_CString, HashCodeStopsAtTheFirstZero)
{
  EXPECT_EQ(HashCode("ab\0cd", 1000), HashCode("ab", 1000));
  EXPECT_EQ(HashCode("abc", 1000), HashCode("abc", 3, 1000));
}

TEST(Standard_CString, HashCodeOfALengthBoundsHashCodes)
{
  EXPECT_EQ(HashCode("abcdef", 3, 1000), HashCodes("abc", 3) % 1000 + 1);
  EXPECT_EQ(HashCode("abcdef", 0, 1000), 1);
  EXPECT_EQ(HashCode("abcdef", -4, 1000), 1);
}

TEST(Standard_CString, IsEqualComparesUpToTheZero)
{
  EXPECT_TRUE(IsEqual("abc", "abc"));
  EXPECT_TRUE(IsEqual("", ""));
  EXPECT_TRUE(IsEqual("ab\0x", "ab\0y"));
  EXPECT_FALSE(IsEqual("abc", "abd"));
  EXPECT_FALSE(IsEqual("abc", "ab"));
}

// ---------------------------------------------------------------- C locale

TEST(Standard_CString, SprintfInTheCLocale)
{
  char aBuffer[256];
  EXPECT_EQ(Sprintf(aBuffer, "%g|%.3f|%e|%a", 1.5, 2.25, 1e10, 0.5), 29);
  EXPECT_STREQ(aBuffer, "1.5|2.250|1.000000e+10|0x1p-1");
  EXPECT_EQ(Sprintf(aBuffer, "%'d", 1234567), 7); // no thousands grouping in the C locale
  EXPECT_STREQ(aBuffer, "1234567");
}

TEST(Standard_CString, SprintfIgnoresTheProcessLocale)
{
  const tkml_test::ProcessCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char aBuffer[256];
  std::snprintf(aBuffer, sizeof(aBuffer), "%g %'d", 1.5, 1234567);
  ASSERT_STREQ(aBuffer, "1,5 1.234.567"); // the C library itself now prints the German way
  EXPECT_EQ(Sprintf(aBuffer, "%g %'d %.2f", 1.5, 1234567, -0.125), 17);
  EXPECT_STREQ(aBuffer, "1.5 1234567 -0.12");
  EXPECT_STREQ(localeconv()->decimal_point, ","); // and the process locale is still the German one
}

TEST(Standard_CString, SprintfIgnoresTheThreadLocale)
{
  const tkml_test::ThreadCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char aBuffer[256];
  Sprintf(aBuffer, "%g", 2.5);
  EXPECT_STREQ(aBuffer, "2.5");
  EXPECT_EQ(uselocale(static_cast<locale_t>(0)), aLocale.handle()); // the thread keeps its own locale
}

TEST(Standard_CString, SprintfUsesTheCCharacterTypes)
{
  // LC_CTYPE is "C" too: a wide character outside ASCII cannot be converted, and the call fails
  char aBuffer[64];
  EXPECT_EQ(Sprintf(aBuffer, "[%ls]", L"ax"), 4);
  EXPECT_STREQ(aBuffer, "[ax]");
  EXPECT_EQ(Sprintf(aBuffer, "[%ls]", L"\u00e4x"), -1);
}

int callVsprintf(char* theBuffer, const char* theFormat, ...)
{
  va_list anArgs;
  va_start(anArgs, theFormat);
  const int aResult = Vsprintf(theBuffer, theFormat, anArgs);
  va_end(anArgs);
  return aResult;
}

TEST(Standard_CString, VsprintfIgnoresTheProcessLocale)
{
  const tkml_test::ProcessCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char aBuffer[256];
  EXPECT_EQ(callVsprintf(aBuffer, "%s=%.1f", "x", 0.5), 5);
  EXPECT_STREQ(aBuffer, "x=0.5");
}

TEST(Standard_CString, FprintfIgnoresTheProcessLocale)
{
  const tkml_test::ProcessCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char* aText = nullptr;
  size_t aSize = 0;
  FILE* aFile = open_memstream(&aText, &aSize);
  ASSERT_NE(aFile, nullptr);
  EXPECT_EQ(Fprintf(aFile, "%g;%g", 0.25, -3.5), 9);
  std::fclose(aFile);
  EXPECT_EQ(std::string(aText, aSize), "0.25;-3.5");
  std::free(aText);
}

TEST(Standard_CString, PrintfIgnoresTheProcessLocale)
{
  const tkml_test::ProcessCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char* aText = nullptr;
  size_t aSize = 0;
  FILE* aFile = open_memstream(&aText, &aSize);
  ASSERT_NE(aFile, nullptr);
  std::fflush(stdout);
  FILE* const aStdout = stdout;
  stdout = aFile; // glibc's stdout is a variable: Printf writes into the memory stream
  const int aResult = Printf("%.3e", 12345.678);
  stdout = aStdout;
  std::fclose(aFile);
  EXPECT_EQ(aResult, 9);
  EXPECT_EQ(std::string(aText, aSize), "1.235e+04");
  std::free(aText);
}

TEST(Standard_CString, StrtodReadsThePointInACommaLocale)
{
  const tkml_test::ProcessCommaLocale aLocale;
  if (!aLocale.active())
  {
    GTEST_SKIP() << tkml_test::noCommaLocale();
  }
  char* anEnd = nullptr;
  const char* const aText = "1,5";
  EXPECT_EQ(Strtod(aText, &anEnd), 1.0); // the comma ends the number
  EXPECT_EQ(anEnd, aText + 1);
  EXPECT_EQ(Atof("2.75"), 2.75);
  EXPECT_EQ(std::strtod("2,75", nullptr), 2.75); // while the C library reads the comma
}

} // namespace
