// TKMath-lite unit tests: Standard_Character.hxx: the classifications and case mappings over all 256 byte values
// in the C locale (ASCII classes, nothing above 127), and bytes above 127 taken as unsigned.
#include <Standard_Character.hxx>

#include <gtest/gtest.h>

#include "TestCommaLocale.hxx"

#include <string>

namespace
{

Standard_Character byteChar(int theByte)
{
  return static_cast<Standard_Character>(static_cast<unsigned char>(theByte));
}

TEST(Standard_Character, AsciiClassesInTheCLocale)
{
  for (int aByte = 0; aByte < 256; ++aByte)
  {
    const Standard_Character aChar = byteChar(aByte);
    const bool isUpper = aByte >= 'A' && aByte <= 'Z';
    const bool isLower = aByte >= 'a' && aByte <= 'z';
    const bool isDigit = aByte >= '0' && aByte <= '9';
    const bool isHex = isDigit || (aByte >= 'a' && aByte <= 'f') || (aByte >= 'A' && aByte <= 'F');
    const bool isControl = aByte < 32 || aByte == 127;
    const bool isPrintable = aByte >= 32 && aByte < 127;
    const bool isGraphic = aByte > 32 && aByte < 127;
    const bool isSpace = aByte == ' ' || (aByte >= '\t' && aByte <= '\r');
    EXPECT_EQ(IsUpperCase(aChar), isUpper) << aByte;
    EXPECT_EQ(IsLowerCase(aChar), isLower) << aByte;
    EXPECT_EQ(IsAlphabetic(aChar), isUpper || isLower) << aByte;
    EXPECT_EQ(IsDigit(aChar), isDigit) << aByte;
    EXPECT_EQ(IsXDigit(aChar), isHex) << aByte;
    EXPECT_EQ(IsAlphanumeric(aChar), isUpper || isLower || isDigit) << aByte;
    EXPECT_EQ(IsControl(aChar), isControl) << aByte;
    EXPECT_EQ(IsPrintable(aChar), isPrintable) << aByte;
    EXPECT_EQ(IsGraphic(aChar), isGraphic) << aByte;
    EXPECT_EQ(IsPunctuation(aChar), isGraphic && !(isUpper || isLower || isDigit)) << aByte;
    EXPECT_EQ(IsSpace(aChar), isSpace) << aByte;
  }
}

TEST(Standard_Character, CaseMappingsInTheCLocale)
{
  for (int aByte = 0; aByte < 256; ++aByte)
  {
    const Standard_Character aChar = byteChar(aByte);
    const bool isUpper = aByte >= 'A' && aByte <= 'Z';
    const bool isLower = aByte >= 'a' && aByte <= 'z';
    EXPECT_EQ(LowerCase(aChar), isUpper ? byteChar(aByte + 32) : aChar) << aByte;
    EXPECT_EQ(UpperCase(aChar), isLower ? byteChar(aByte - 32) : aChar) << aByte;
  }
}

TEST(Standard_Character, HighBytesStayAsTheyAre)
{
  // 0xE4 is 'ä' in Latin-1 but a lone byte of a multibyte sequence in UTF-8: no class, no case, in either locale
  const tkml_test::ProcessCommaLocale aLocale;
  const Standard_Character aChar = byteChar(0xE4);
  EXPECT_FALSE(IsAlphabetic(aChar));
  EXPECT_FALSE(IsPrintable(aChar));
  EXPECT_EQ(UpperCase(aChar), aChar);
  EXPECT_EQ(LowerCase(byteChar(0xC4)), byteChar(0xC4));
}

TEST(Standard_Character, IsEqualIsExact)
{
  EXPECT_TRUE(IsEqual('a', 'a'));
  EXPECT_FALSE(IsEqual('a', 'A'));
  EXPECT_TRUE(IsEqual(byteChar(200), byteChar(200)));
  EXPECT_FALSE(IsEqual(byteChar(200), byteChar(72)));
}

} // namespace
