// TKMath-lite comparison cases: the Standard_Real helpers against OCCT 7.6.3, the checked out-of-line ones
// (around every boundary of their checks) and the inline ones.
#include "harness/Compare_Build.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <Standard_Real.hxx>

CMP_SIDE_BEGIN

//! theValue moved theSteps doubles up (positive) or down (negative), with glibc's nextafter.
static double stepped(double theValue, int theSteps)
{
  for (; theSteps > 0; --theSteps)
  {
    theValue = std::nextafter(theValue, HUGE_VAL);
  }
  for (; theSteps < 0; ++theSteps)
  {
    theValue = std::nextafter(theValue, -HUGE_VAL);
  }
  return theValue;
}

//! A value a few doubles from theCentre (either sign of theCentre), or a draw of the case family.
CMP_BUILDER static double around(cmp::In& in, const double theCentre)
{
  if (in.pick(3) == 0)
  {
    return in.real();
  }
  const double aCentre = in.flag() ? theCentre : -theCentre;
  return stepped(aCentre, in.pick(9) - 4);
}

//! Arguments for the arc functions: inside (-1, 1), at +-1 and a few ulps around, far outside.
CMP_BUILDER static double arcArgument(cmp::In& in)
{
  switch (in.pick(4))
  {
  case 0:
    return -1.0 + 2.0 * in.unitInterval();
  case 1:
    return around(in, 1.0);
  default:
    return in.real();
  }
}

//! Arguments for Sinh/Cosh: ordinary, around the overflow point, and the family's draws.
CMP_BUILDER static double hyperbolicArgument(cmp::In& in)
{
  static const double kLimit = 710.475860073944; // the largest |x| OCCT accepts
  switch (in.pick(5))
  {
  case 0:
    return in.ordinary() * 80.0;
  case 1:
  case 2:
    return around(in, kLimit);
  case 3:
    return around(in, 709.782712893384); // ln(DBL_MAX)
  default:
    return in.real();
  }
}

//! Arguments for Log/Sqrt: around 0 (denormals, both zeros), around 1, and the family's draws.
CMP_BUILDER static double nearZeroArgument(cmp::In& in)
{
  switch (in.pick(4))
  {
  case 0:
    return around(in, 0.0);
  case 1:
    return around(in, 4.9406564584124654e-324);
  case 2:
    return around(in, 1.0);
  default:
    return in.real();
  }
}

//! Upper bounds for HashCode: positive mostly, also 1, 0, negatives, INT_MIN and INT_MAX.
CMP_BUILDER static int upperBound(cmp::In& in)
{
  static const int kBounds[] = {1, 2, 7, 100, 1000003, INT_MAX, 0, -1, -100, INT_MIN};
  if (in.pick(3) == 0)
  {
    return kBounds[in.pick(10)];
  }
  return 1 + in.pick(INT_MAX - 1);
}

//! Any int: small ones, the extremes, and random 32-bit patterns.
CMP_BUILDER static int anyInt(cmp::In& in)
{
  static const int kValues[] = {0, 1, -1, 2, -2, 3, -3, INT_MAX, INT_MIN, INT_MIN + 1, 46340, 46341, -46341};
  switch (in.pick(3))
  {
  case 0:
    return kValues[in.pick(13)];
  case 1:
    return in.pick(201) - 100;
  default:
    return static_cast<int>(static_cast<std::uint32_t>(in.next()));
  }
}

//! A double with random bits: every sign, exponent and NaN payload.
CMP_BUILDER static double anyBits(cmp::In& in)
{
  const std::uint64_t aBits = in.next();
  double aValue = 0.0;
  std::memcpy(&aValue, &aBits, sizeof(aValue));
  return aValue;
}

// ---------------------------------------------------------------- checked, out of line

CMP_CASE_N(Standard_Real, "HashCode(Standard_Real, Standard_Integer)", random, 4000)
{
  const double aValue = in.pick(2) == 0 ? anyBits(in) : in.real();
  out.put(HashCode(aValue, upperBound(in)));
}

CMP_CASE_N(Standard_Real, "ACos(Standard_Real)", boundary, 4000) { out.put(ACos(arcArgument(in))); }

CMP_CASE_N(Standard_Real, "ACosApprox(Standard_Real)", boundary, 4000) { out.put(ACosApprox(arcArgument(in))); }

CMP_CASE_N(Standard_Real, "ACosApprox(Standard_Real)", sweep, 20000)
{
  // dense in (-1, 1), with extra points within 1e-12 of either end where the polynomial blows up
  double aX = -1.0 + 2.0 * in.unitInterval();
  if (in.pick(4) == 0)
  {
    aX = (in.flag() ? 1.0 : -1.0) * (1.0 - std::ldexp(in.unitInterval(), -in.pick(53)));
  }
  out.put(ACosApprox(aX));
}

CMP_CASE_N(Standard_Real, "ASin(Standard_Real)", boundary, 4000) { out.put(ASin(arcArgument(in))); }

CMP_CASE_N(Standard_Real, "ATan2(Standard_Real, Standard_Real)", random, 4000)
{
  const double aY = in.pick(4) == 0 ? around(in, 0.0) : in.real();
  const double aX = in.pick(4) == 0 ? around(in, 0.0) : in.real();
  out.put(ATan2(aY, aX));
}

CMP_CASE_N(Standard_Real, "NextAfter(Standard_Real, Standard_Real)", random, 6000)
{
  const double aX = in.pick(3) == 0 ? anyBits(in) : in.real();
  double aY = 0.0;
  switch (in.pick(4))
  {
  case 0:
    aY = aX;
    break;
  case 1:
    aY = -aX;
    break;
  case 2:
    aY = anyBits(in);
    break;
  default:
    aY = in.real();
    break;
  }
  out.put(NextAfter(aX, aY));
}

CMP_CASE_N(Standard_Real, "Sign(Standard_Real, Standard_Real)", random, 4000)
{
  const double anA = in.real();
  const double aB = in.pick(2) == 0 ? in.special() : in.real();
  out.put(Sign(anA, aB));
}

CMP_CASE_N(Standard_Real, "ATanh(Standard_Real)", boundary, 4000) { out.put(ATanh(arcArgument(in))); }

CMP_CASE_N(Standard_Real, "ACosh(Standard_Real)", boundary, 4000)
{
  double aX = arcArgument(in);
  if (in.pick(3) == 0)
  {
    aX = 1.0 + std::fabs(in.ordinary()) * (in.flag() ? 1.0 : 1e150);
  }
  out.put(ACosh(aX));
}

CMP_CASE_N(Standard_Real, "Sinh(Standard_Real)", boundary, 4000) { out.put(Sinh(hyperbolicArgument(in))); }

CMP_CASE_N(Standard_Real, "Cosh(Standard_Real)", boundary, 4000) { out.put(Cosh(hyperbolicArgument(in))); }

CMP_CASE_N(Standard_Real, "Log(Standard_Real)", boundary, 4000) { out.put(Log(nearZeroArgument(in))); }

CMP_CASE_N(Standard_Real, "Sqrt(Standard_Real)", boundary, 4000) { out.put(Sqrt(nearZeroArgument(in))); }

// ---------------------------------------------------------------- inline, machine constants

CMP_CASE_N(Standard_Real, "RealSmall()", constant, 1)
{
  (void)in;
  out.put(RealSmall());
}
CMP_CASE_N(Standard_Real, "RealDigits()", constant, 1)
{
  (void)in;
  out.put(RealDigits());
}
CMP_CASE_N(Standard_Real, "RealEpsilon()", constant, 1)
{
  (void)in;
  out.put(RealEpsilon());
}
CMP_CASE_N(Standard_Real, "RealFirst()", constant, 1)
{
  (void)in;
  out.put(RealFirst());
}
CMP_CASE_N(Standard_Real, "RealFirst10Exp()", constant, 1)
{
  (void)in;
  out.put(RealFirst10Exp());
}
CMP_CASE_N(Standard_Real, "RealLast()", constant, 1)
{
  (void)in;
  out.put(RealLast());
}
CMP_CASE_N(Standard_Real, "RealLast10Exp()", constant, 1)
{
  (void)in;
  out.put(RealLast10Exp());
}
CMP_CASE_N(Standard_Real, "RealMantissa()", constant, 1)
{
  (void)in;
  out.put(RealMantissa());
}
CMP_CASE_N(Standard_Real, "RealRadix()", constant, 1)
{
  (void)in;
  out.put(RealRadix());
}
CMP_CASE_N(Standard_Real, "RealSize()", constant, 1)
{
  (void)in;
  out.put(RealSize());
}

// ---------------------------------------------------------------- inline, one argument

CMP_CASE(Standard_Real, "Abs(Standard_Real)", random) { out.put(Abs(in.real())); }
CMP_CASE(Standard_Real, "IntToReal(Standard_Integer)", random) { out.put(IntToReal(anyInt(in))); }
CMP_CASE(Standard_Real, "ATan(Standard_Real)", random) { out.put(ATan(in.real())); }
CMP_CASE(Standard_Real, "Ceiling(Standard_Real)", random) { out.put(Ceiling(in.real())); }
CMP_CASE(Standard_Real, "Cos(Standard_Real)", random) { out.put(Cos(in.angle())); }
CMP_CASE(Standard_Real, "Exp(Standard_Real)", random) { out.put(Exp(hyperbolicArgument(in))); }
CMP_CASE(Standard_Real, "Floor(Standard_Real)", random) { out.put(Floor(in.real())); }
CMP_CASE(Standard_Real, "IntegerPart(Standard_Real)", random) { out.put(IntegerPart(in.real())); }
CMP_CASE(Standard_Real, "Log10(Standard_Real)", random) { out.put(Log10(nearZeroArgument(in))); }
CMP_CASE(Standard_Real, "RealPart(Standard_Real)", random) { out.put(RealPart(in.real())); }
CMP_CASE(Standard_Real, "Sin(Standard_Real)", random) { out.put(Sin(in.angle())); }
CMP_CASE(Standard_Real, "ASinh(Standard_Real)", random) { out.put(ASinh(in.real())); }
CMP_CASE(Standard_Real, "Square(Standard_Real)", random) { out.put(Square(in.real())); }
CMP_CASE(Standard_Real, "Tan(Standard_Real)", random) { out.put(Tan(in.angle())); }
CMP_CASE(Standard_Real, "Tanh(Standard_Real)", random) { out.put(Tanh(hyperbolicArgument(in))); }

CMP_CASE_N(Standard_Real, "Epsilon(Standard_Real)", random, 4000)
{
  out.put(Epsilon(in.pick(3) == 0 ? anyBits(in) : in.real()));
}

//! Values for the rounding helpers: halves, a hair beside them, the int limits, huge and special.
CMP_BUILDER static double roundingArgument(cmp::In& in)
{
  static const double kValues[] = {0.5,
                                   -0.5,
                                   1.5,
                                   2.5,
                                   0.49999999999999994,
                                   -0.49999999999999994,
                                   4503599627370496.5,
                                   4503599627370497.0,
                                   9007199254740993.0,
                                   2147483647.0,
                                   2147483647.5,
                                   2147483648.0,
                                   -2147483648.0,
                                   -2147483648.5,
                                   -2147483649.0,
                                   3.4028234663852886e38,
                                   3.4028235677973366e38,
                                   -3.4028235677973366e38,
                                   1e-46};
  switch (in.pick(3))
  {
  case 0:
    return kValues[in.pick(static_cast<int>(sizeof(kValues) / sizeof(kValues[0])))] * (in.flag() ? 1.0 : -1.0);
  case 1:
    return static_cast<double>(in.pick(4001) - 2000) / 4.0;
  default:
    return in.real();
  }
}

CMP_CASE(Standard_Real, "Round(Standard_Real)", ties) { out.put(Round(roundingArgument(in))); }
CMP_CASE(Standard_Real, "RealToInt(Standard_Real)", ties) { out.put(RealToInt(roundingArgument(in))); }
CMP_CASE(Standard_Real, "RealToShortReal(Standard_Real)", ties)
{
  out.put(static_cast<double>(RealToShortReal(roundingArgument(in))));
}

// ---------------------------------------------------------------- inline, two arguments

CMP_CASE(Standard_Real, "IsEqual(Standard_Real, Standard_Real)", random)
{
  const double anA = in.real();
  const double aB = in.pick(3) == 0 ? stepped(anA, in.pick(3) - 1) : in.real();
  out.put(static_cast<bool>(IsEqual(anA, aB)));
}

CMP_CASE(Standard_Real, "Max(Standard_Real, Standard_Real)", random)
{
  const double anA = in.real();
  const double aB = in.pick(4) == 0 ? -anA : in.real();
  out.put(Max(anA, aB));
}

CMP_CASE(Standard_Real, "Min(Standard_Real, Standard_Real)", random)
{
  const double anA = in.real();
  const double aB = in.pick(4) == 0 ? -anA : in.real();
  out.put(Min(anA, aB));
}

CMP_CASE(Standard_Real, "Pow(Standard_Real, Standard_Real)", random)
{
  const double aBase = in.real();
  const double anExp = in.pick(2) == 0 ? static_cast<double>(in.integer()) : in.real();
  out.put(Pow(aBase, anExp));
}

CMP_SIDE_END
