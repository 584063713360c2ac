// TKMath-lite unit tests: Standard_Integer.hxx, the integer helpers and the hash of every integer type.
#include <Standard_Integer.hxx>

#include <gtest/gtest.h>

#include <climits>
#include <type_traits>

namespace
{

//! Our integer trait must say what std::is_integral says, bool aside.
template <typename TheType> constexpr bool agreesWithStd()
{
  return TKMathLite_Traits::IsInteger<TheType>::value ==
         (std::is_integral<TheType>::value && !std::is_same<typename std::remove_cv<TheType>::type, bool>::value);
}

#define TKML_CHECK_TRAIT(theType)                                                                                      \
  static_assert(agreesWithStd<theType>(), "IsInteger disagrees with std for " #theType);                               \
  static_assert(agreesWithStd<const theType>(), "IsInteger disagrees with std for const " #theType);                   \
  static_assert(agreesWithStd<volatile theType>(), "IsInteger disagrees with std for volatile " #theType);

enum THE_ENUM
{
  THE_ENUM_VALUE
};
enum class THE_SCOPED_ENUM
{
  Value
};

TKML_CHECK_TRAIT(bool)
TKML_CHECK_TRAIT(char)
TKML_CHECK_TRAIT(signed char)
TKML_CHECK_TRAIT(unsigned char)
TKML_CHECK_TRAIT(wchar_t)
TKML_CHECK_TRAIT(char16_t)
TKML_CHECK_TRAIT(char32_t)
TKML_CHECK_TRAIT(short)
TKML_CHECK_TRAIT(unsigned short)
TKML_CHECK_TRAIT(int)
TKML_CHECK_TRAIT(unsigned int)
TKML_CHECK_TRAIT(long)
TKML_CHECK_TRAIT(unsigned long)
TKML_CHECK_TRAIT(long long)
TKML_CHECK_TRAIT(unsigned long long)
TKML_CHECK_TRAIT(float)
TKML_CHECK_TRAIT(double)
TKML_CHECK_TRAIT(long double)
TKML_CHECK_TRAIT(int*)
TKML_CHECK_TRAIT(THE_ENUM)
TKML_CHECK_TRAIT(THE_SCOPED_ENUM)
#if defined(__SIZEOF_INT128__)
TKML_CHECK_TRAIT(__int128)
TKML_CHECK_TRAIT(unsigned __int128)
#endif
#if defined(__cpp_char8_t)
TKML_CHECK_TRAIT(char8_t)
#endif
static_assert(agreesWithStd<int&>(), "references are not integers, for either");

TEST(Standard_Integer, IntegerHashCodeTakesEveryIntegerType)
{
  // Masked with the sign bit dropped, modulo 10, plus 1, whatever the integer type.
  EXPECT_EQ(IntegerHashCode(static_cast<short>(-3), static_cast<short>(0x7fff), 10), (0x7ffd % 10) + 1);
  EXPECT_EQ(IntegerHashCode(static_cast<unsigned char>(200), static_cast<unsigned char>(0xff), 7), 200 % 7 + 1);
  EXPECT_EQ(IntegerHashCode(123456789012345LL, 0x7fffffffffffffffLL, 1000), 345 + 1);
}

TEST(Standard_Integer, ParityOfNegatives)
{
  EXPECT_TRUE(IsOdd(3));
  EXPECT_FALSE(IsOdd(-3)); // -3 % 2 == -1
  EXPECT_TRUE(IsEven(-4));
  EXPECT_FALSE(IsEven(-3));
  EXPECT_TRUE(IsEven(0));
}

TEST(Standard_Integer, HashCodeDropsTheSignBit)
{
  EXPECT_EQ(6, HashCode(5, 100));
  EXPECT_EQ((INT_MAX - 4) % 100 + 1, HashCode(-5, 100)); // -5 & INT_MAX == INT_MAX - 4
  EXPECT_EQ(1, HashCode(INT_MIN, 100));
  EXPECT_EQ(HashCode(-5, 100), HashCode(static_cast<unsigned int>(-5), 100));
  EXPECT_EQ(static_cast<int>((0x7fffffffffffffffLL - 4) % 100 + 1), HashCode(-5LL, 100));
  EXPECT_EQ(66, HashCode(static_cast<Standard_Utf32Char>(65), 100));
}

TEST(Standard_Integer, OtherHelpers)
{
  EXPECT_EQ(7, Abs(-7));
  EXPECT_EQ(-1, Modulus(-7, 3));
  EXPECT_EQ(49, Square(-7));
  EXPECT_EQ(3, Max(3, -4));
  EXPECT_EQ(-4, Min(3, -4));
  EXPECT_EQ(INT_MIN, IntegerFirst());
  EXPECT_EQ(INT_MAX, IntegerLast());
  EXPECT_EQ(32, IntegerSize());
  EXPECT_TRUE(IsEqual(3, 3));
  EXPECT_FALSE(IsEqual(3, -3));
  EXPECT_TRUE(IsEqual(static_cast<Standard_Utf32Char>(65), static_cast<Standard_Utf32Char>(65)));
}

} // namespace
