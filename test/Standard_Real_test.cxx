// Unit tests of the Standard_Real helpers: values from first principles, the boundaries of every check, and every
// exception path.

#include <Standard_NullValue.hxx>
#include <Standard_NumericError.hxx>
#include <Standard_RangeError.hxx>
#include <Standard_Real.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>

namespace
{
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kDenormMin = std::numeric_limits<double>::denorm_min();
//! The doubles next to 1: one ulp above is 1 + DBL_EPSILON, one ulp below is 1 - DBL_EPSILON / 2.
const double kOnePlusUlp = 1.0 + DBL_EPSILON;
const double kOnePlusTwoUlp = 1.0 + 2.0 * DBL_EPSILON;
const double kOneMinusUlp = 1.0 - DBL_EPSILON / 2.0;
} // namespace

// ---------------------------------------------------------------- ACos / ASin

TEST(Standard_Real, ACosOrdinaryValuesAreAcos)
{
  EXPECT_IDENTICAL_BITS(0x1.0c152382d7366p+0, ACos(0.5)); // pi/3, as glibc rounds it
  EXPECT_IDENTICAL_BITS(M_PI_2, ACos(0.0));
  EXPECT_IDENTICAL_BITS(0.0, ACos(1.0));
  EXPECT_IDENTICAL_BITS(M_PI, ACos(-1.0));
}

TEST(Standard_Real, ACosClampsOneUlpOutsideTheRange)
{
  EXPECT_IDENTICAL_BITS(0.0, ACos(kOnePlusUlp));
  EXPECT_IDENTICAL_BITS(M_PI, ACos(-kOnePlusUlp));
}

TEST(Standard_Real, ACosThrowsRangeErrorTwoUlpOutside)
{
  EXPECT_THROW(ACos(kOnePlusTwoUlp), Standard_RangeError);
  EXPECT_THROW(ACos(-kOnePlusTwoUlp), Standard_RangeError);
  EXPECT_THROW(ACos(2.0), Standard_RangeError);
  EXPECT_THROW(ACos(kInf), Standard_RangeError);
  EXPECT_THROW(ACos(-kInf), Standard_RangeError);
}

TEST(Standard_Real, ACosAndASinLetNaNThrough)
{
  EXPECT_TRUE(std::isnan(ACos(kNaN)));
  EXPECT_TRUE(std::isnan(ASin(kNaN)));
}

TEST(Standard_Real, ASinClampsAndThrowsLikeACos)
{
  EXPECT_IDENTICAL_BITS(M_PI_2, ASin(kOnePlusUlp));
  EXPECT_IDENTICAL_BITS(-M_PI_2, ASin(-kOnePlusUlp));
  EXPECT_IDENTICAL_BITS(-0.0, ASin(-0.0));
  EXPECT_IDENTICAL_BITS(0x1.02be9ce0b87cdp-2, ASin(0.25));
  EXPECT_THROW(ASin(kOnePlusTwoUlp), Standard_RangeError);
  EXPECT_THROW(ASin(-kInf), Standard_RangeError);
}

TEST(Standard_Real, RangeErrorIsADomainError)
{
  EXPECT_THROW(ACos(3.0), Standard_DomainError);
  EXPECT_THROW(ASin(3.0), Standard_Failure);
}

// ---------------------------------------------------------------- ACosApprox

TEST(Standard_Real, ACosApproxIsCloseToAcosInsideTheRange)
{
  // The fit is crude: about 2.1e-2 radian off at 0, much better towards +-1 (but see below).
  const double kWorstError = 2.2e-2;
  for (int i = -99; i <= 99; ++i)
  {
    const double aX = i / 100.0;
    // a distance, not bits: the property is how close the fitted polynomial stays to acos
    EXPECT_NEAR(std::acos(aX), ACosApprox(aX), kWorstError) << "x = " << aX;
  }
  EXPECT_NEAR(std::acos(0.5), ACosApprox(0.5), 1e-3); // a distance to acos, as above
}

TEST(Standard_Real, ACosApproxIsMirroredThroughHalfPi)
{
  for (const double aX : {0.1, 0.3, 0.5, 0.77, 0.9, 0.999})
  {
    // Both branches see the same distance t = 1 - |x| (exact here), so the mirror is exact.
    EXPECT_IDENTICAL_BITS(M_PI - ACosApprox(aX), ACosApprox(-aX)) << "x = " << aX;
  }
  // -0 takes the positive branch.
  EXPECT_IDENTICAL_BITS(ACosApprox(0.0), ACosApprox(-0.0));
}

TEST(Standard_Real, ACosApproxIsZeroAtAndBeyondBothEnds)
{
  for (const double aX : {1.0, kOnePlusUlp, 2.0, 1e300, kInf, -1.0, -kOnePlusUlp, -2.0, -kInf})
  {
    EXPECT_IDENTICAL_BITS(0.0, ACosApprox(aX)) << "x = " << tkml_test::hex(aX);
  }
  EXPECT_TRUE(std::isnan(ACosApprox(kNaN)));
}

TEST(Standard_Real, ACosApproxDipsBelowZeroJustUnderOne)
{
  // p(0) < 0, so the value behaves like p(0) / sqrt(2 t) as t = 1 - x goes to 0.
  EXPECT_LT(ACosApprox(kOneMinusUlp), -400.0);
  EXPECT_LT(ACosApprox(1.0 - 1e-6), 0.0);
  EXPECT_GT(ACosApprox(1.0 - 1e-4), 0.0);
}

// ---------------------------------------------------------------- ATan2

TEST(Standard_Real, ATan2ThrowsNullValueOnlyForTwoZeros)
{
  EXPECT_THROW(ATan2(0.0, 0.0), Standard_NullValue);
  EXPECT_THROW(ATan2(-0.0, 0.0), Standard_NullValue);
  EXPECT_THROW(ATan2(0.0, -0.0), Standard_NullValue);
  EXPECT_THROW(ATan2(-0.0, -0.0), Standard_NullValue);
  EXPECT_IDENTICAL_BITS(M_PI_2, ATan2(kDenormMin, 0.0));
  EXPECT_IDENTICAL_BITS(0.0, ATan2(0.0, kDenormMin));
  EXPECT_IDENTICAL_BITS(M_PI, ATan2(0.0, -1.0));
  EXPECT_IDENTICAL_BITS(-M_PI, ATan2(-0.0, -1.0));
  EXPECT_TRUE(std::isnan(ATan2(kNaN, 0.0)));
  EXPECT_TRUE(std::isnan(ATan2(0.0, kNaN)));
}

TEST(Standard_Real, NullValueIsARangeError) { EXPECT_THROW(ATan2(0.0, 0.0), Standard_RangeError); }

// ---------------------------------------------------------------- NextAfter and Epsilon

TEST(Standard_Real, NextAfterStepsOneUlp)
{
  EXPECT_IDENTICAL_BITS(kOnePlusUlp, NextAfter(1.0, 2.0));
  EXPECT_IDENTICAL_BITS(kOneMinusUlp, NextAfter(1.0, 0.0));
  EXPECT_IDENTICAL_BITS(-kOnePlusUlp, NextAfter(-1.0, -2.0));
  EXPECT_IDENTICAL_BITS(-kOneMinusUlp, NextAfter(-1.0, 0.0));
  EXPECT_IDENTICAL_BITS(2.0 * kDenormMin, NextAfter(kDenormMin, 1.0));
  EXPECT_IDENTICAL_BITS(0.0, NextAfter(kDenormMin, 0.0));
  EXPECT_IDENTICAL_BITS(-0.0, NextAfter(-kDenormMin, 0.0));
  EXPECT_IDENTICAL_BITS(kInf, NextAfter(DBL_MAX, kInf));
  EXPECT_IDENTICAL_BITS(DBL_MAX, NextAfter(kInf, 0.0));
  EXPECT_IDENTICAL_BITS(-DBL_MAX, NextAfter(-kInf, 0.0));
}

TEST(Standard_Real, NextAfterOfEqualArgumentsIsTheArgument)
{
  EXPECT_IDENTICAL_BITS(1.0, NextAfter(1.0, 1.0));
  EXPECT_IDENTICAL_BITS(DBL_MAX, NextAfter(DBL_MAX, DBL_MAX));
  EXPECT_IDENTICAL_BITS(kInf, NextAfter(kInf, kInf));
}

TEST(Standard_Real, NextAfterOfZeroIsDblMinWhateverTheDirection)
{
  for (const double aY : {1.0, -1.0, 0.0, -0.0, kNaN, -kInf})
  {
    EXPECT_IDENTICAL_BITS(DBL_MIN, NextAfter(0.0, aY)) << "towards " << tkml_test::hex(aY);
    EXPECT_IDENTICAL_BITS(DBL_MIN, NextAfter(-0.0, aY)) << "towards " << tkml_test::hex(aY);
  }
}

TEST(Standard_Real, NextAfterTowardsNaNStepsTowardsZero)
{
  EXPECT_IDENTICAL_BITS(kOneMinusUlp, NextAfter(1.0, kNaN));
  EXPECT_IDENTICAL_BITS(-kOneMinusUlp, NextAfter(-1.0, kNaN));
  EXPECT_IDENTICAL_BITS(DBL_MAX, NextAfter(kInf, kNaN));
  EXPECT_TRUE(std::isnan(NextAfter(kNaN, 1.0)));
}

TEST(Standard_Real, EpsilonIsTheGapAwayFromZero)
{
  EXPECT_IDENTICAL_BITS(DBL_EPSILON, Epsilon(1.0));
  EXPECT_IDENTICAL_BITS(DBL_EPSILON, Epsilon(-1.0));
  EXPECT_IDENTICAL_BITS(2.0 * DBL_EPSILON, Epsilon(2.0));
  EXPECT_IDENTICAL_BITS(kDenormMin, Epsilon(kDenormMin));
  EXPECT_IDENTICAL_BITS(kDenormMin, Epsilon(DBL_MIN));
  EXPECT_IDENTICAL_BITS(DBL_MIN, Epsilon(0.0));
  EXPECT_IDENTICAL_BITS(DBL_MIN, Epsilon(-0.0));
  EXPECT_IDENTICAL_BITS(0.0, Epsilon(DBL_MAX)); // DBL_MAX towards DBL_MAX stays put
  EXPECT_IDENTICAL_BITS(-kInf, Epsilon(kInf));  // DBL_MAX - inf
  EXPECT_TRUE(std::isnan(Epsilon(kNaN)));
}

// ---------------------------------------------------------------- Sign

TEST(Standard_Real, SignTakesTheSignOfTheSecondArgument)
{
  EXPECT_IDENTICAL_BITS(3.0, Sign(3.0, 2.0));
  EXPECT_IDENTICAL_BITS(3.0, Sign(-3.0, 2.0));
  EXPECT_IDENTICAL_BITS(-3.0, Sign(3.0, -2.0));
  EXPECT_IDENTICAL_BITS(3.0, Sign(3.0, -0.0));  // -0 >= 0
  EXPECT_IDENTICAL_BITS(-3.0, Sign(3.0, kNaN)); // NaN is not >= 0
  EXPECT_IDENTICAL_BITS(0.0, Sign(-0.0, 1.0));
  EXPECT_IDENTICAL_BITS(-0.0, Sign(0.0, -1.0));
}

// ---------------------------------------------------------------- hyperbolic

TEST(Standard_Real, ATanhThrowsOutsideTheOpenInterval)
{
  // glibc's atanh at run time (the correctly rounded value, which a compiler folds, is one ulp above).
  EXPECT_IDENTICAL_BITS(0x1.193ea7aad030ap-1, ATanh(0.5));
  EXPECT_IDENTICAL_BITS(-0.0, ATanh(-0.0));
  EXPECT_TRUE(std::isfinite(ATanh(kOneMinusUlp)));
  EXPECT_TRUE(std::isnan(ATanh(kNaN)));
  for (const double aX : {1.0, -1.0, kOnePlusUlp, 2.0, kInf, -kInf})
  {
    EXPECT_THROW(ATanh(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
  }
}

TEST(Standard_Real, ACoshThrowsBelowOne)
{
  EXPECT_IDENTICAL_BITS(0.0, ACosh(1.0));
  // glibc's acosh at run time (the correctly rounded value is one ulp above).
  EXPECT_IDENTICAL_BITS(0x1.5124271980434p+0, ACosh(2.0));
  EXPECT_IDENTICAL_BITS(kInf, ACosh(kInf));
  EXPECT_TRUE(std::isnan(ACosh(kNaN)));
  for (const double aX : {kOneMinusUlp, 0.5, 0.0, -1.0, -kInf})
  {
    EXPECT_THROW(ACosh(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
  }
}

TEST(Standard_Real, SinhAndCoshThrowBeyondTheirOverflowPoint)
{
  const double kLimit = 0x1.633ce8fb9f87ep+9; // ~ ln(DBL_MAX) + ln(2)
  const double kAbove = std::nextafter(kLimit, kInf);
  EXPECT_TRUE(std::isfinite(Sinh(710.0)));
  EXPECT_TRUE(std::isfinite(Cosh(-710.4)));
  // At the limit itself the check passes and glibc's result is already infinite.
  EXPECT_IDENTICAL_BITS(kInf, Sinh(kLimit));
  EXPECT_IDENTICAL_BITS(kInf, Cosh(-kLimit));
  for (const double aX : {kAbove, -kAbove, 1000.0, kInf, -kInf})
  {
    EXPECT_THROW(Sinh(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
    EXPECT_THROW(Cosh(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
  }
  EXPECT_IDENTICAL_BITS(-0.0, Sinh(-0.0));
  EXPECT_IDENTICAL_BITS(1.0, Cosh(-0.0));
  EXPECT_TRUE(std::isnan(Sinh(kNaN)));
  EXPECT_TRUE(std::isnan(Cosh(kNaN)));
}

// ---------------------------------------------------------------- Log and Sqrt

TEST(Standard_Real, LogThrowsForZeroAndNegatives)
{
  EXPECT_IDENTICAL_BITS(M_LN2, Log(2.0));
  EXPECT_IDENTICAL_BITS(-0x1.74385446d71c3p+9, Log(kDenormMin)); // -1074 ln 2
  EXPECT_IDENTICAL_BITS(kInf, Log(kInf));
  EXPECT_TRUE(std::isnan(Log(kNaN)));
  for (const double aX : {0.0, -0.0, -kDenormMin, -1.0, -kInf})
  {
    EXPECT_THROW(Log(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
  }
}

TEST(Standard_Real, SqrtThrowsForNegativesButNotMinusZero)
{
  EXPECT_IDENTICAL_BITS(-0.0, Sqrt(-0.0));
  EXPECT_IDENTICAL_BITS(0x1p-537, Sqrt(kDenormMin));
  EXPECT_IDENTICAL_BITS(kInf, Sqrt(kInf));
  EXPECT_TRUE(std::isnan(Sqrt(kNaN)));
  for (const double aX : {-kDenormMin, -1.0, -kInf})
  {
    EXPECT_THROW(Sqrt(aX), Standard_NumericError) << "x = " << tkml_test::hex(aX);
  }
}

TEST(Standard_Real, NumericErrorsCarryTheirMessage)
{
  try
  {
    Sqrt(-1.0);
    FAIL() << "Sqrt(-1) returned";
  }
  catch (const Standard_NumericError& theError)
  {
    EXPECT_STREQ("Illegal argument in Sqrt", theError.GetMessageString());
  }
  try
  {
    Sinh(1000.0);
    FAIL() << "Sinh(1000) returned";
  }
  catch (const Standard_NumericError& theError)
  {
    EXPECT_STREQ("Result of Sinh exceeds the maximum value Standard_Real", theError.GetMessageString());
  }
}

// ---------------------------------------------------------------- HashCode

TEST(Standard_Real, HashCodeFoldsTheTwoHalves)
{
  // 1.5 is 0x3FF80000'00000000: the folded word is 0x3FF80000 = 1073217536.
  EXPECT_EQ(1073217536 % 100 + 1, HashCode(1.5, 100));
  EXPECT_EQ(1, HashCode(0.0, 100));
  EXPECT_EQ(1, HashCode(-0.0, 100)); // the sign bit drops out
  EXPECT_EQ(HashCode(2.5, 1000003), HashCode(-2.5, 1000003));
  EXPECT_EQ(2, HashCode(kDenormMin, 7)); // folded word 1
  EXPECT_EQ(1, HashCode(123.456, 1));
}

TEST(Standard_Real, HashCodeStaysInItsRange)
{
  for (const double aX : {0.1, 1e300, -1e-300, kInf, kNaN, DBL_MAX, kDenormMin})
  {
    for (const int anUpper : {1, 2, 17, INT_MAX})
    {
      const int aHash = HashCode(aX, anUpper);
      EXPECT_GE(aHash, 1);
      EXPECT_LE(aHash, anUpper);
    }
  }
}

TEST(Standard_Real, HashCodeThrowsRangeErrorForAnUpperBoundBelowOne)
{
  EXPECT_THROW(HashCode(1.5, 0), Standard_RangeError);
  EXPECT_THROW(HashCode(1.5, -1), Standard_RangeError);
  EXPECT_THROW(HashCode(kNaN, INT_MIN), Standard_RangeError);
}

// ---------------------------------------------------------------- inline Standard_Real helpers

TEST(Standard_Real, RoundIsHalfAwayFromZero)
{
  EXPECT_IDENTICAL_BITS(3.0, Round(2.5));
  EXPECT_IDENTICAL_BITS(-3.0, Round(-2.5));
  EXPECT_IDENTICAL_BITS(-0.0, Round(-0.4));
  EXPECT_IDENTICAL_BITS(-0.0, Round(0.0)); // 0 + (-0.5) truncates to -0
  // 0.49999999999999994 + 0.5 rounds up to 1 in double: the formula's known quirk.
  EXPECT_IDENTICAL_BITS(1.0, Round(0.49999999999999994));
}

TEST(Standard_Real, IntegerAndRealParts)
{
  EXPECT_IDENTICAL_BITS(2.0, IntegerPart(2.75));
  EXPECT_IDENTICAL_BITS(-2.0, IntegerPart(-2.75));
  EXPECT_IDENTICAL_BITS(0.75, RealPart(2.75));
  EXPECT_IDENTICAL_BITS(0.75, RealPart(-2.75));
}

TEST(Standard_Real, RealToIntSaturates)
{
  EXPECT_EQ(INT_MAX, RealToInt(1e10));
  EXPECT_EQ(INT_MIN, RealToInt(-1e10));
  EXPECT_EQ(-2, RealToInt(-2.9));
  EXPECT_EQ(INT_MAX, RealToInt(2147483647.5)); // within range after truncation
  EXPECT_EQ(FLT_MAX, RealToShortReal(1e300));  // clamped to the largest float, exactly
  EXPECT_EQ(-FLT_MAX, RealToShortReal(-kInf));
}

TEST(Standard_Real, MaxAndMinKeepTheFirstOnTiesAndTheSecondWhenUnordered)
{
  EXPECT_IDENTICAL_BITS(0.0, Max(0.0, -0.0));
  EXPECT_IDENTICAL_BITS(-0.0, Max(-0.0, 0.0));
  EXPECT_IDENTICAL_BITS(-0.0, Min(-0.0, 0.0));
  // A comparison with NaN is false, so the second argument comes back.
  EXPECT_TRUE(std::isnan(Max(1.0, kNaN)));
  EXPECT_IDENTICAL_BITS(1.0, Max(kNaN, 1.0));
  EXPECT_TRUE(std::isnan(Min(1.0, kNaN)));
  EXPECT_IDENTICAL_BITS(1.0, Min(kNaN, 1.0));
}

TEST(Standard_Real, IsEqualMeansCloserThanDblMin)
{
  EXPECT_TRUE(IsEqual(1.0, 1.0));
  EXPECT_TRUE(IsEqual(0.0, kDenormMin));
  EXPECT_FALSE(IsEqual(0.0, DBL_MIN));
  EXPECT_FALSE(IsEqual(kInf, kInf)); // inf - inf is NaN
}

TEST(Standard_Real, MachineConstants)
{
  EXPECT_EQ(DBL_MIN, RealSmall());
  EXPECT_EQ(DBL_EPSILON, RealEpsilon());
  EXPECT_EQ(-DBL_MAX, RealFirst());
  EXPECT_EQ(DBL_MAX, RealLast());
  EXPECT_EQ(15, RealDigits());
  EXPECT_EQ(53, RealMantissa());
  EXPECT_EQ(2, RealRadix());
  EXPECT_EQ(64, RealSize());
  EXPECT_EQ(-307, RealFirst10Exp());
  EXPECT_EQ(308, RealLast10Exp());
}
