// TKMath-lite comparison cases: the Standard_Integer helpers against OCCT 7.6.3: the arithmetic ones around the
// int limits, and the hashes of every integer overload.
#include "harness/Compare_Build.hxx"

#include <climits>
#include <cstdint>

#include <Standard_Integer.hxx>

CMP_SIDE_BEGIN

//! A positive upper bound for the integer HashCode overloads (a zero bound is a division trap).
CMP_BUILDER static int positiveBound(cmp::In& in)
{
  static const int kBounds[] = {1, 2, 7, 100, 1000003, INT_MAX};
  return in.pick(2) == 0 ? kBounds[in.pick(6)] : 1 + in.pick(INT_MAX - 1);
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

CMP_CASE(Standard_Integer, "Abs(Standard_Integer)", random)
{
  const int aValue = anyInt(in);
  if (aValue == INT_MIN)
  {
    out.put(0); // -INT_MIN overflows: undefined behaviour, not compared
    return;
  }
  out.put(Abs(aValue));
}
CMP_CASE(Standard_Integer, "IsEven(Standard_Integer)", random) { out.put(static_cast<bool>(IsEven(anyInt(in)))); }
CMP_CASE(Standard_Integer, "IsOdd(Standard_Integer)", random) { out.put(static_cast<bool>(IsOdd(anyInt(in)))); }
CMP_CASE(Standard_Integer, "Max(Standard_Integer, Standard_Integer)", random)
{
  const int anA = anyInt(in);
  out.put(Max(anA, anyInt(in)));
}
CMP_CASE(Standard_Integer, "Min(Standard_Integer, Standard_Integer)", random)
{
  const int anA = anyInt(in);
  out.put(Min(anA, anyInt(in)));
}
CMP_CASE(Standard_Integer, "Modulus(Standard_Integer, Standard_Integer)", random)
{
  const int aValue = anyInt(in);
  int aDivisor = anyInt(in);
  if (aDivisor == 0 || (aDivisor == -1 && aValue == INT_MIN))
  {
    aDivisor = 7; // a zero divisor and INT_MIN % -1 trap on x86-64 on both sides
  }
  out.put(Modulus(aValue, aDivisor));
}
CMP_CASE(Standard_Integer, "Square(Standard_Integer)", random)
{
  const int aValue = in.pick(201) - 100 + (in.flag() ? 0 : 46240); // |x| <= 46340: no overflow (undefined)
  out.put(Square(aValue));
}
CMP_CASE_N(Standard_Integer, "IntegerFirst()", constant, 1)
{
  (void)in;
  out.put(IntegerFirst());
}
CMP_CASE_N(Standard_Integer, "IntegerLast()", constant, 1)
{
  (void)in;
  out.put(IntegerLast());
}
CMP_CASE_N(Standard_Integer, "IntegerSize()", constant, 1)
{
  (void)in;
  out.put(IntegerSize());
}
CMP_CASE(Standard_Integer, "HashCode(Standard_Integer, Standard_Integer)", random)
{
  const int aValue = anyInt(in);
  out.put(HashCode(aValue, positiveBound(in)));
}
CMP_CASE(Standard_Integer, "IsEqual(Standard_Integer, Standard_Integer)", random)
{
  const int anA = anyInt(in);
  const int aB = in.flag() ? anA : anyInt(in);
  out.put(static_cast<bool>(IsEqual(anA, aB)));
}
CMP_CASE(Standard_Integer, "HashCode(unsigned int, Standard_Integer)", random)
{
  const unsigned int aValue = static_cast<unsigned int>(anyInt(in));
  out.put(HashCode(aValue, positiveBound(in)));
}
CMP_CASE(Standard_Integer, "HashCode(long long int, Standard_Integer)", random)
{
  const long long int aValue =
      in.flag() ? static_cast<long long int>(in.next()) : static_cast<long long int>(anyInt(in));
  out.put(HashCode(aValue, positiveBound(in)));
}
CMP_CASE(Standard_Integer, "IsEqual(Standard_Utf32Char, Standard_Utf32Char)", random)
{
  const Standard_Utf32Char anA = static_cast<Standard_Utf32Char>(anyInt(in));
  const Standard_Utf32Char aB = in.flag() ? anA : static_cast<Standard_Utf32Char>(anyInt(in));
  out.put(static_cast<bool>(IsEqual(anA, aB)));
}
// The template overload for Standard_Utf32Char is not a listed member id; it rides along here.
CMP_CASE(Standard_Integer, "HashCode(Standard_Integer, Standard_Integer)", utf32)
{
  const Standard_Utf32Char aValue = static_cast<Standard_Utf32Char>(anyInt(in));
  out.put(HashCode(aValue, positiveBound(in)));
}

CMP_SIDE_END
