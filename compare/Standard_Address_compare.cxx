// TKMath-lite comparison cases: the hash and equality of Standard_Address against OCCT 7.6.3: null, addresses of
// real objects, and any 64-bit pattern as a pointer value (never dereferenced).
#include "harness/Compare_Build.hxx"

#include <climits>
#include <cstdint>

#include <Standard_Address.hxx>

CMP_SIDE_BEGIN

//! A pointer value: null, the address of a local, of a heap block, or any bit pattern.
CMP_BUILDER static void* anyAddress(cmp::In& in, void* theLocal)
{
  static const std::uint64_t kPatterns[] = {0x1ULL,
                                            0x80000000ULL,
                                            0xFFFFFFFFULL,
                                            0x100000000ULL,
                                            0x7FFFFFFFFFFFFFFFULL,
                                            0x8000000000000000ULL,
                                            0xFFFFFFFFFFFFFFFFULL,
                                            0x00007FFFFFFFF000ULL};
  switch (in.pick(5))
  {
  case 0:
    return nullptr;
  case 1:
    return theLocal;
  case 2:
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(kPatterns[in.pick(8)]));
  default:
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(in.next()));
  }
}

//! Bounds: positive mostly; negative ones, whose remainder C defines too (0 traps on both sides).
CMP_BUILDER static int addressHashBound(cmp::In& in)
{
  static const int kBounds[] = {1, 2, 7, 100, 1000003, INT_MAX, -1, -7};
  return in.pick(3) == 0 ? kBounds[in.pick(8)] : 1 + in.pick(INT_MAX - 1);
}

CMP_CASE_N(Standard_Address, "HashCode(void*, Standard_Integer)", random, 4000)
{
  // The same pointer value on both sides: a local's address is not one (each side has its own frame, and
  // ASan moves locals to a fake stack), so null, patterns and drawn bits only.
  const void* const aPointer = anyAddress(in, nullptr);
  out.put(HashCode(aPointer, addressHashBound(in)));
}

CMP_CASE_N(Standard_Address, "IsEqual(Standard_Address, Standard_Address)", random, 1000)
{
  int aLocal = 0;
  const Standard_Address aFirst = anyAddress(in, &aLocal);
  const Standard_Address aSecond = in.flag() ? aFirst : anyAddress(in, &aLocal);
  out.put(static_cast<bool>(IsEqual(aFirst, aSecond)));
}

CMP_SIDE_END
