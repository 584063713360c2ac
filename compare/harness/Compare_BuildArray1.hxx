// TKMath-lite comparison suite: builders and emitters for NCollection_Array1<Standard_Real> (TColStd_Array1OfReal),
// for the cases of NCollection_Array1 and NCollection_StlIterator.
#ifndef TKMathLite_Compare_BuildArray1_hxx
#define TKMathLite_Compare_BuildArray1_hxx

#include "harness/Compare_BuildNCollection.hxx"

#include <climits>
#include <memory>

#include <NCollection_Array1.hxx>
#include <TColStd_Array1OfReal.hxx>

//! 1 when the user-side code has the bounds checks of the array constructors and Resize compiled out.
#if defined(No_Exception) || defined(No_Standard_RangeError)
#define CMP_RANGE_CHECKS_OFF 1
#else
#define CMP_RANGE_CHECKS_OFF 0
#endif

//! 1 when the user-side code has the length check of NCollection_Array1::Assign compiled out.
#if defined(No_Exception) || defined(No_Standard_DimensionMismatch)
#define CMP_DIMENSION_CHECKS_OFF 1
#else
#define CMP_DIMENSION_CHECKS_OFF 0
#endif

namespace CMP_SIDE_NS
{

//! Items of a borrowed buffer at most (the C array constructor's buffer).
static const int kArrayBufferSize = 12;

//! Bounds: small ones around 0, ones at the ends of the int range, and inverted ones (theUpper < theLower, which
//! the constructors and Resize reject with Standard_RangeError; with that check compiled out only the empty
//! theUpper = theLower - 1 is drawn, for Resize none: OCCT's Resize would then free storage it still uses).
//! Lengths never exceed kArrayBufferSize.
CMP_BUILDER inline void arrayBounds(cmp::In& in, int& theLower, int& theUpper, const bool theForResize = false)
{
  switch (in.pick(8))
  {
  case 0:
  {
    const int aLength = 1 + in.pick(4);
    if (in.flag())
    {
      theUpper = INT_MAX;
      theLower = INT_MAX - aLength + 1;
    }
    else
    {
      theLower = INT_MIN;
      theUpper = INT_MIN + aLength - 1;
    }
    return;
  }
  case 1:
  {
    theLower = in.pick(21) - 10;
    const int aShort = 1 + in.pick(3);
    theUpper = theLower - aShort; // inverted
#if CMP_RANGE_CHECKS_OFF
    theUpper = theForResize ? theLower : theLower - 1;
#else
    (void)theForResize;
#endif
    return;
  }
  default:
    theLower = in.pick(21) - 10;
    theUpper = theLower + in.pick(8);
    return;
  }
}

//! A value for an item (the case family's draws).
CMP_BUILDER inline double arrayItem(cmp::In& in) { return in.real(); }

//! Sets every item of theArray from the draws, through SetValue. The loops over indices count in 64 bits: an
//! int counter that stops at INT_MAX has been seen compiled into an address computed from INT_MAX + 1.
CMP_BUILDER inline void fillArray(cmp::In& in, TColStd_Array1OfReal& theArray)
{
  for (long long anIndex = theArray.Lower(); anIndex <= theArray.Upper(); ++anIndex)
  {
    theArray.SetValue(static_cast<int>(anIndex), arrayItem(in));
  }
}

//! An array of doubles with every item set: owned (the bounds constructor), borrowed (on theBuffer, which must
//! outlive it, kArrayBufferSize items), a copy of either, or empty (the default constructor). Throws as the
//! constructors do for inverted bounds.
CMP_BUILDER inline std::unique_ptr<TColStd_Array1OfReal> makeArray(cmp::In& in, double* theBuffer)
{
  for (int i = 0; i < kArrayBufferSize; ++i)
  {
    theBuffer[i] = arrayItem(in);
  }
  int aLower = 1, anUpper = 0;
  switch (in.pick(6))
  {
  case 0:
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal());
  case 1:
  case 2:
  {
    arrayBounds(in, aLower, anUpper);
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal(theBuffer[0], aLower, anUpper));
  }
  case 3:
  {
    arrayBounds(in, aLower, anUpper);
    TColStd_Array1OfReal anOriginal(aLower, anUpper);
    fillArray(in, anOriginal);
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal(anOriginal));
  }
  default:
  {
    arrayBounds(in, aLower, anUpper);
    std::unique_ptr<TColStd_Array1OfReal> anArray(new TColStd_Array1OfReal(aLower, anUpper));
    fillArray(in, *anArray);
    return anArray;
  }
  }
}

//! Bounds, length, emptiness and ownership of theArray, then its items (from Lower() up, through Value).
inline void emitArray(cmp::Out& out, const TColStd_Array1OfReal& theArray)
{
  out.put(theArray.Lower());
  out.put(theArray.Upper());
  out.put(theArray.Length());
  out.put(theArray.Size());
  out.put(theArray.IsEmpty());
  out.put(theArray.IsDeletable());
  out.put(theArray.IsAllocated());
  if (theArray.Length() <= 0 || theArray.Length() > kArrayBufferSize)
  {
    return;
  }
  for (long long anIndex = theArray.Lower(); anIndex <= theArray.Upper(); ++anIndex)
  {
    out.put(theArray.Value(static_cast<int>(anIndex)));
  }
}

//! An index for a checked access: inside the bounds mostly, one or two outside, INT_MIN and INT_MAX. With the
//! index check compiled out (OCCT would read outside the array), an index inside the bounds instead.
CMP_BUILDER inline int arrayIndex(cmp::In& in, const TColStd_Array1OfReal& theArray)
{
  int anIndex = theArray.Lower();
  switch (in.pick(8))
  {
  case 0:
  {
    const long long aBelow = static_cast<long long>(theArray.Lower()) - 1 - in.pick(2);
    anIndex = aBelow < INT_MIN ? INT_MAX : static_cast<int>(aBelow);
    break;
  }
  case 1:
  {
    const long long anAbove = static_cast<long long>(theArray.Upper()) + 1 + in.pick(2);
    anIndex = anAbove > INT_MAX ? INT_MIN : static_cast<int>(anAbove);
    break;
  }
  case 2:
    anIndex = in.flag() ? INT_MIN : INT_MAX;
    break;
  default:
    anIndex = theArray.Length() > 0 ? theArray.Lower() + in.pick(theArray.Length()) : 0;
    break;
  }
#if CMP_INDEX_CHECKS_OFF
  if (theArray.Length() <= 0)
  {
    return theArray.Lower(); // no valid index: the case must not access the array
  }
  if (anIndex < theArray.Lower() || anIndex > theArray.Upper())
  {
    const long long anOffset = (static_cast<long long>(anIndex) - theArray.Lower()) % theArray.Length();
    anIndex = theArray.Lower() + static_cast<int>(anOffset < 0 ? -anOffset : anOffset);
  }
#endif
  return anIndex;
}

//! True when an access at theIndex is one OCCT and the clone may both make: inside the bounds, or outside while
//! the check is compiled in (it throws then).
inline bool accessAllowed(const TColStd_Array1OfReal& theArray, int theIndex)
{
#if CMP_INDEX_CHECKS_OFF
  return theArray.Length() > 0 && theIndex >= theArray.Lower() && theIndex <= theArray.Upper();
#else
  (void)theArray;
  (void)theIndex;
  return true;
#endif
}

} // namespace CMP_SIDE_NS

#endif
