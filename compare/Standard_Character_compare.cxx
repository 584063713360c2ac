// TKMath-lite comparison cases: the Standard_Character helpers against OCCT 7.6.3: every one of the 256 byte values
// (those above 127 negative as char), in the C locale, in a UTF-8 locale with ',' as decimal separator, and in
// C.UTF-8.
#include "harness/Compare_Build.hxx"

#include <clocale>
#include <cstdlib>
#include <string>

#include <Standard_Character.hxx>

#if !defined(TKML_COMMA_LOCALE_NAME)
#define TKML_COMMA_LOCALE_NAME ""
#define TKML_COMMA_LOCALE_DIR ""
#endif

CMP_SIDE_BEGIN

//! Cases per member: each byte value in each of the three locales.
static const int kCharacterCases = 3 * 256;

//! Sets the process locale for the case (the byte's third of the case range picks it) and puts it back after.
class ByteLocale
{
public:
  explicit ByteLocale(const int theMode)
  {
    const char* aCurrent = std::setlocale(LC_ALL, nullptr);
    mySaved = aCurrent != nullptr ? aCurrent : "C";
    if (theMode == 1 && TKML_COMMA_LOCALE_NAME[0] != '\0')
    {
      const char* aLocPath = std::getenv("LOCPATH");
      const std::string aSavedLocPath = aLocPath != nullptr ? aLocPath : "";
      if (TKML_COMMA_LOCALE_DIR[0] != '\0')
      {
        setenv("LOCPATH", TKML_COMMA_LOCALE_DIR, 1);
      }
      std::setlocale(LC_ALL, TKML_COMMA_LOCALE_NAME);
      if (aLocPath != nullptr)
      {
        setenv("LOCPATH", aSavedLocPath.c_str(), 1);
      }
      else
      {
        unsetenv("LOCPATH");
      }
    }
    else if (theMode == 2)
    {
      std::setlocale(LC_ALL, "C.UTF-8");
    }
  }
  ~ByteLocale() { std::setlocale(LC_ALL, mySaved.c_str()); }
  ByteLocale(const ByteLocale&) = delete;
  ByteLocale& operator=(const ByteLocale&) = delete;

private:
  std::string mySaved;
};

//! The byte of this case, as a char.
CMP_BUILDER static Standard_Character caseByte(const cmp::In& in)
{
  return static_cast<Standard_Character>(static_cast<unsigned char>(in.caseIndex() % 256));
}

#define CMP_CHARACTER_CASE(theMember, theCall)                                                                         \
  CMP_CASE_N(Standard_Character, theMember, every_byte, kCharacterCases)                                               \
  {                                                                                                                    \
    const ByteLocale aLocale(in.caseIndex() / 256 % 3);                                                                \
    const Standard_Character aChar = caseByte(in);                                                                     \
    out.put(static_cast<int>(theCall));                                                                                \
  }

CMP_CHARACTER_CASE("IsAlphabetic(Standard_Character)", IsAlphabetic(aChar))
CMP_CHARACTER_CASE("IsDigit(Standard_Character)", IsDigit(aChar))
CMP_CHARACTER_CASE("IsXDigit(Standard_Character)", IsXDigit(aChar))
CMP_CHARACTER_CASE("IsAlphanumeric(Standard_Character)", IsAlphanumeric(aChar))
CMP_CHARACTER_CASE("IsControl(Standard_Character)", IsControl(aChar))
CMP_CHARACTER_CASE("IsGraphic(Standard_Character)", IsGraphic(aChar))
CMP_CHARACTER_CASE("IsLowerCase(Standard_Character)", IsLowerCase(aChar))
CMP_CHARACTER_CASE("IsPrintable(Standard_Character)", IsPrintable(aChar))
CMP_CHARACTER_CASE("IsPunctuation(Standard_Character)", IsPunctuation(aChar))
CMP_CHARACTER_CASE("IsSpace(Standard_Character)", IsSpace(aChar))
CMP_CHARACTER_CASE("IsUpperCase(Standard_Character)", IsUpperCase(aChar))
CMP_CHARACTER_CASE("LowerCase(Standard_Character)", LowerCase(aChar))
CMP_CHARACTER_CASE("UpperCase(Standard_Character)", UpperCase(aChar))
#undef CMP_CHARACTER_CASE

CMP_CASE_N(Standard_Character, "IsEqual(Standard_Character, Standard_Character)", every_byte, 512)
{
  const Standard_Character aChar = caseByte(in);
  const Standard_Character anOther =
      in.flag() ? aChar : static_cast<Standard_Character>(static_cast<unsigned char>(in.pick(256)));
  out.put(static_cast<bool>(IsEqual(aChar, anOther)));
}

CMP_SIDE_END
