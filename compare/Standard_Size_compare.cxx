// TKMath-lite comparison cases: the equality and the hash template of Standard_Size against OCCT 7.6.3.
#include "harness/Compare_Build.hxx"

#include <climits>
#include <cstdint>

#include <Standard_Size.hxx>

CMP_SIDE_BEGIN

//! Any size: small ones, the extremes, powers of two and random 64-bit patterns.
CMP_BUILDER static Standard_Size anySize(cmp::In& in)
{
  static const Standard_Size kValues[] = {
      0,       1, 2, 3, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0x100000000, SIZE_MAX / 2, SIZE_MAX / 2 + 1, SIZE_MAX - 1,
      SIZE_MAX};
  switch (in.pick(4))
  {
  case 0:
    return kValues[in.pick(sizeof(kValues) / sizeof(kValues[0]))];
  case 1:
    return static_cast<Standard_Size>(in.pick(1000));
  case 2:
    return Standard_Size(1) << in.pick(64);
  default:
    return static_cast<Standard_Size>(in.next());
  }
}

CMP_CASE_N(Standard_Size, "IsEqual(Standard_Size, Standard_Size)", random, 1000)
{
  const Standard_Size aFirst = anySize(in);
  const Standard_Size aSecond = in.flag() ? aFirst : anySize(in);
  out.put(static_cast<bool>(IsEqual(aFirst, aSecond)));
}

// The HashCode template for Standard_Size is not a listed member id (the lister leaves templates out); it rides
// along here. Bounds: positive, INT_MAX, and negative ones, which the template turns into huge unsigned bounds.
CMP_CASE_N(Standard_Size, "IsEqual(Standard_Size, Standard_Size)", hash_template, 4000)
{
  static const int kBounds[] = {1, 2, 7, 100, 1000003, INT_MAX, -1, -7, INT_MIN};
  const Standard_Size aValue = anySize(in);
  const int aBound = in.pick(3) == 0 ? kBounds[in.pick(9)] : 1 + in.pick(INT_MAX - 1);
  out.put(HashCode(aValue, aBound));
}

CMP_SIDE_END
