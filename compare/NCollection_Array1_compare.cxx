// TKMath-lite comparison cases: NCollection_Array1 (as TColStd_Array1OfReal) against OCCT 7.6.3, every public
// member and its nested Iterator: bounds (ordinary, at the ends of the int range, inverted), checked access
// inside and outside them, owned and borrowed storage, copies, assignment of mismatched lengths, moves, Resize.
#include "harness/Compare_BuildArray1.hxx"

#include <utility>

#include <NCollection_Array1.hxx>
#include <TColStd_Array1OfReal.hxx>

CMP_SIDE_BEGIN

//! A non-empty array with every item set (bounds redrawn until they are valid). Every case that takes an
//! Iterator or begin()/end() of an array uses it: on the empty array OCCT binds a reference to its null data.
CMP_BUILDER static std::unique_ptr<TColStd_Array1OfReal> nonEmptyArray(cmp::In& in, double* theBuffer)
{
  int aLower = 0, anUpper = 0;
  do
  {
    arrayBounds(in, aLower, anUpper);
  } while (anUpper < aLower);
  for (int i = 0; i < kArrayBufferSize; ++i)
  {
    theBuffer[i] = arrayItem(in);
  }
  if (in.flag())
  {
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal(theBuffer[0], aLower, anUpper));
  }
  std::unique_ptr<TColStd_Array1OfReal> anArray(new TColStd_Array1OfReal(aLower, anUpper));
  fillArray(in, *anArray);
  return anArray;
}

CMP_CASE_N(NCollection_Array1, "NCollection_Array1()", empty, 20)
{
  (void)in;
  const TColStd_Array1OfReal anArray;
  emitArray(out, anArray);
}

CMP_CASE_N(NCollection_Array1, "NCollection_Array1(Standard_Integer, Standard_Integer)", bounds, 1000)
{
  int aLower = 0, anUpper = 0;
  arrayBounds(in, aLower, anUpper);
  TColStd_Array1OfReal anArray(aLower, anUpper);
  fillArray(in, anArray);
  emitArray(out, anArray);
}

CMP_CASE_N(NCollection_Array1, "NCollection_Array1(TheItemType, Standard_Integer, Standard_Integer)", bounds, 1000)
{
  double aBuffer[kArrayBufferSize];
  for (int i = 0; i < kArrayBufferSize; ++i)
  {
    aBuffer[i] = arrayItem(in);
  }
  int aLower = 0, anUpper = 0;
  arrayBounds(in, aLower, anUpper);
  TColStd_Array1OfReal anArray(aBuffer[0], aLower, anUpper);
  emitArray(out, anArray);
  if (anArray.Length() > 0)
  {
    // the array reads and writes the caller's buffer
    out.put(&anArray.First() == &aBuffer[0]);
    anArray.ChangeLast() = arrayItem(in);
    out.put(aBuffer[anArray.Length() - 1]);
  }
}

// Copy construction (an owned copy, whatever the source) and move construction (the storage changes hands).
CMP_CASE_N(NCollection_Array1, "NCollection_Array1(NCollection_Array1)", storage, 1000)
{
  double aBuffer[kArrayBufferSize];
  std::unique_ptr<TColStd_Array1OfReal> aSource = makeArray(in, aBuffer);
  if (in.flag())
  {
    const TColStd_Array1OfReal aCopy(*aSource);
    emitArray(out, aCopy);
    out.put(aCopy.Length() > 0 && &aCopy.First() == &aSource->First());
  }
  else
  {
    const bool wasDeletable = aSource->IsDeletable();
    const TColStd_Array1OfReal aMoved(std::move(*aSource));
    emitArray(out, aMoved);
    out.put(wasDeletable);
    out.put(aSource->IsDeletable());
    out.put(aSource->Lower());
    out.put(aSource->Upper());
  }
}

CMP_CASE_N(NCollection_Array1, "Init(TheItemType)", storage, 1000)
{
  double aBuffer[kArrayBufferSize];
  std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  anArray->Init(arrayItem(in));
  emitArray(out, *anArray);
}

CMP_CASE_N(NCollection_Array1, "Size() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->Size());
}

CMP_CASE_N(NCollection_Array1, "Length() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->Length());
}

CMP_CASE_N(NCollection_Array1, "IsEmpty() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->IsEmpty());
}

CMP_CASE_N(NCollection_Array1, "Lower() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->Lower());
}

CMP_CASE_N(NCollection_Array1, "Upper() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->Upper());
}

CMP_CASE_N(NCollection_Array1, "IsDeletable() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->IsDeletable());
}

CMP_CASE_N(NCollection_Array1, "IsAllocated() const", storage, 300)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  out.put(anArray->IsAllocated());
}

//! A target for an assignment from theSource: theSource itself, or an array of the same length mostly, of another
//! length sometimes (only shorter sources with the length check compiled out: OCCT would write past the target).
CMP_BUILDER static std::unique_ptr<TColStd_Array1OfReal>
assignTarget(cmp::In& in, const TColStd_Array1OfReal& theSource, double* theBuffer)
{
  for (int i = 0; i < kArrayBufferSize; ++i)
  {
    theBuffer[i] = arrayItem(in);
  }
  int aLength = theSource.Length();
  if (in.pick(3) == 0)
  {
    aLength = in.pick(6);
  }
#if CMP_DIMENSION_CHECKS_OFF
  if (aLength < theSource.Length())
  {
    aLength = theSource.Length();
  }
#endif
  if (aLength <= 0)
  {
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal());
  }
  const int aLower = in.pick(11) - 5;
  if (in.flag())
  {
    return std::unique_ptr<TColStd_Array1OfReal>(new TColStd_Array1OfReal(theBuffer[0], aLower, aLower + aLength - 1));
  }
  std::unique_ptr<TColStd_Array1OfReal> aTarget(new TColStd_Array1OfReal(aLower, aLower + aLength - 1));
  aTarget->Init(-1.0);
  return aTarget;
}

CMP_CASE_N(NCollection_Array1, "Assign(NCollection_Array1)", lengths, 1500)
{
  double aSourceBuffer[kArrayBufferSize];
  double aTargetBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> aSource = makeArray(in, aSourceBuffer);
  if (in.pick(8) == 0)
  {
    TColStd_Array1OfReal& aResult = aSource->Assign(*aSource);
    out.put(&aResult == aSource.get());
    emitArray(out, *aSource);
    return;
  }
  std::unique_ptr<TColStd_Array1OfReal> aTarget = assignTarget(in, *aSource, aTargetBuffer);
  try
  {
    TColStd_Array1OfReal& aResult = aTarget->Assign(*aSource);
    out.put(&aResult == aTarget.get());
  }
  catch (...)
  {
    emitArray(out, *aTarget);
    throw;
  }
  emitArray(out, *aTarget);
}

// Move: the target frees its own storage and takes the source's; the source keeps its bounds, no longer owns.
CMP_CASE_N(NCollection_Array1, "Move(NCollection_Array1)", storage, 1000)
{
  double aSourceBuffer[kArrayBufferSize];
  double aTargetBuffer[kArrayBufferSize];
  std::unique_ptr<TColStd_Array1OfReal> aSource = makeArray(in, aSourceBuffer);
  if (in.pick(8) == 0)
  {
    TColStd_Array1OfReal& aResult = aSource->Move(*aSource);
    out.put(&aResult == aSource.get());
    emitArray(out, *aSource);
    return;
  }
  std::unique_ptr<TColStd_Array1OfReal> aTarget = makeArray(in, aTargetBuffer);
  TColStd_Array1OfReal& aResult = aTarget->Move(*aSource);
  out.put(&aResult == aTarget.get());
  emitArray(out, *aTarget);
  out.put(aSource->IsDeletable());
  out.put(aSource->Lower());
  out.put(aSource->Upper());
}

// Copy assignment (as Assign) and move assignment (as Move).
CMP_CASE_N(NCollection_Array1, "operator=(NCollection_Array1)", lengths, 1500)
{
  double aSourceBuffer[kArrayBufferSize];
  double aTargetBuffer[kArrayBufferSize];
  std::unique_ptr<TColStd_Array1OfReal> aSource = makeArray(in, aSourceBuffer);
  std::unique_ptr<TColStd_Array1OfReal> aTarget = assignTarget(in, *aSource, aTargetBuffer);
  if (in.flag())
  {
    TColStd_Array1OfReal& aResult = (*aTarget = std::move(*aSource));
    out.put(&aResult == aTarget.get());
    emitArray(out, *aTarget);
    out.put(aSource->IsDeletable());
    return;
  }
  try
  {
    TColStd_Array1OfReal& aResult = (*aTarget = *aSource);
    out.put(&aResult == aTarget.get());
  }
  catch (...)
  {
    emitArray(out, *aTarget);
    throw;
  }
  emitArray(out, *aTarget);
}

CMP_CASE_N(NCollection_Array1, "First() const", storage, 500)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const TColStd_Array1OfReal& aConst = *anArray;
  out.put(aConst.First());
  out.put(&aConst.First() == &aConst.Value(aConst.Lower()));
}

CMP_CASE_N(NCollection_Array1, "ChangeFirst()", storage, 500)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  anArray->ChangeFirst() = arrayItem(in);
  emitArray(out, *anArray);
}

CMP_CASE_N(NCollection_Array1, "Last() const", storage, 500)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const TColStd_Array1OfReal& aConst = *anArray;
  out.put(aConst.Last());
  out.put(&aConst.Last() == &aConst.Value(aConst.Upper()));
}

CMP_CASE_N(NCollection_Array1, "ChangeLast()", storage, 500)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  anArray->ChangeLast() = arrayItem(in);
  emitArray(out, *anArray);
}

//! A checked read through theRead(array, index) at an index in or out of the bounds.
#define CMP_ARRAY1_READ(theMember, theRead)                                                                            \
  CMP_CASE_N(NCollection_Array1, theMember, indices, 1500)                                                             \
  {                                                                                                                    \
    double aBuffer[kArrayBufferSize];                                                                                  \
    const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);                                      \
    const TColStd_Array1OfReal& aConst = *anArray;                                                                     \
    const int anIndex = arrayIndex(in, aConst);                                                                        \
    out.put(anIndex);                                                                                                  \
    if (accessAllowed(aConst, anIndex))                                                                                \
    {                                                                                                                  \
      out.put(theRead);                                                                                                \
    }                                                                                                                  \
  }

CMP_ARRAY1_READ("Value(Standard_Integer) const", aConst.Value(anIndex))
CMP_ARRAY1_READ("operator()(Standard_Integer) const", aConst(anIndex))
CMP_ARRAY1_READ("operator[](Standard_Integer) const", aConst[anIndex])

//! A checked write through theWrite (an expression assigning aValue at anIndex) in or out of the bounds.
#define CMP_ARRAY1_WRITE(theMember, theWrite)                                                                          \
  CMP_CASE_N(NCollection_Array1, theMember, indices, 1500)                                                             \
  {                                                                                                                    \
    double aBuffer[kArrayBufferSize];                                                                                  \
    const std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);                                      \
    TColStd_Array1OfReal& aTarget = *anArray;                                                                          \
    const int anIndex = arrayIndex(in, aTarget);                                                                       \
    const double aValue = arrayItem(in);                                                                               \
    out.put(anIndex);                                                                                                  \
    if (accessAllowed(aTarget, anIndex))                                                                               \
    {                                                                                                                  \
      theWrite;                                                                                                        \
    }                                                                                                                  \
    emitArray(out, aTarget);                                                                                           \
  }

CMP_ARRAY1_WRITE("ChangeValue(Standard_Integer)", aTarget.ChangeValue(anIndex) = aValue)
CMP_ARRAY1_WRITE("operator()(Standard_Integer)", aTarget(anIndex) = aValue)
CMP_ARRAY1_WRITE("operator[](Standard_Integer)", aTarget[anIndex] = aValue)
CMP_ARRAY1_WRITE("SetValue(Standard_Integer, TheItemType)", aTarget.SetValue(anIndex, aValue))

// Resize to the same length (the items renumbered), shorter or longer, with or without the old items; inverted
// bounds throw Standard_RangeError with the array unchanged.
CMP_CASE_N(NCollection_Array1, "Resize(Standard_Integer, Standard_Integer, Standard_Boolean)", bounds, 2000)
{
  double aBuffer[kArrayBufferSize];
  std::unique_ptr<TColStd_Array1OfReal> anArray = makeArray(in, aBuffer);
  const int anOldLength = anArray->Length();
  int aLower = 0, anUpper = 0;
  if (in.pick(3) == 0 && anOldLength > 0)
  {
    aLower = in.pick(21) - 10;
    anUpper = aLower + anOldLength - 1;
  }
  else
  {
    arrayBounds(in, aLower, anUpper, true);
  }
  const bool toCopy = in.flag();
  try
  {
    anArray->Resize(aLower, anUpper, toCopy);
  }
  catch (...)
  {
    emitArray(out, *anArray);
    throw;
  }
  out.put(anArray->Lower());
  out.put(anArray->Upper());
  out.put(anArray->Length());
  out.put(anArray->IsDeletable());
  // the items kept: all of them for the same length, the first min(old, new) when copied; the others are
  // default-initialised doubles (indeterminate), not read
  const int aKept = anOldLength == anArray->Length() ? anOldLength
                    : toCopy ? (anOldLength < anArray->Length() ? anOldLength : anArray->Length())
                             : 0;
  for (long long anOffset = 0; anOffset < aKept; ++anOffset)
  {
    out.put(anArray->Value(static_cast<int>(anArray->Lower() + anOffset)));
  }
  anArray->Init(arrayItem(in));
  emitArray(out, *anArray);
}

// ---------------------------------------------------------------- the nested Iterator and the STL iterators

//! The items from theIterator to the end, through More / Value / Next.
static void emitIteration(cmp::Out& out, TColStd_Array1OfReal::Iterator& theIterator)
{
  int aCount = 0;
  for (; theIterator.More() && aCount <= kArrayBufferSize; theIterator.Next(), ++aCount)
  {
    out.put(theIterator.Value());
  }
  out.put(aCount);
}

CMP_CASE_N(NCollection_Array1, "Iterator::Iterator()", empty, 20)
{
  (void)in;
  const TColStd_Array1OfReal::Iterator anIterator;
  out.put(anIterator.More());
  out.put(static_cast<long long>(anIterator.Differ(TColStd_Array1OfReal::Iterator())));
}

CMP_CASE_N(NCollection_Array1, "Iterator::Iterator(NCollection_Array1, Standard_Boolean)", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const bool toEnd = in.pick(3) == 0;
  TColStd_Array1OfReal::Iterator anIterator =
      in.flag() ? TColStd_Array1OfReal::Iterator(*anArray, toEnd) : TColStd_Array1OfReal::Iterator(*anArray);
  emitIteration(out, anIterator);
}

CMP_CASE_N(NCollection_Array1, "Iterator::Init(NCollection_Array1)", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  double anOtherBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const std::unique_ptr<TColStd_Array1OfReal> anOther = nonEmptyArray(in, anOtherBuffer);
  TColStd_Array1OfReal::Iterator anIterator(*anOther, true);
  anIterator.Init(*anArray);
  emitIteration(out, anIterator);
}

CMP_CASE_N(NCollection_Array1, "Iterator::More() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const TColStd_Array1OfReal::Iterator aBegin(*anArray);
  const TColStd_Array1OfReal::Iterator anEnd(*anArray, true);
  out.put(aBegin.More());
  out.put(anEnd.More());
}

CMP_CASE_N(NCollection_Array1, "Iterator::Next()", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator anIterator(*anArray);
  emitIteration(out, anIterator);
}

CMP_CASE_N(NCollection_Array1, "Iterator::Previous()", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator anIterator(*anArray, true);
  const int aSteps = 1 + in.pick(anArray->Length());
  for (int i = 0; i < aSteps; ++i)
  {
    anIterator.Previous();
  }
  out.put(anIterator.More());
  out.put(anIterator.Value());
  emitIteration(out, anIterator);
}

CMP_CASE_N(NCollection_Array1, "Iterator::Offset(ptrdiff_t)", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator anIterator(*anArray);
  anIterator.Offset(in.pick(anArray->Length() + 1));
  if (in.flag())
  {
    TColStd_Array1OfReal::Iterator anEnd(*anArray, true);
    anEnd.Offset(-1 - in.pick(anArray->Length()));
    out.put(anEnd.Value());
  }
  emitIteration(out, anIterator);
}

CMP_CASE_N(NCollection_Array1, "Iterator::Differ(Iterator) const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator aFirst(*anArray);
  TColStd_Array1OfReal::Iterator aSecond(*anArray);
  aFirst.Offset(in.pick(anArray->Length() + 1));
  aSecond.Offset(in.pick(anArray->Length() + 1));
  out.put(static_cast<long long>(aFirst.Differ(aSecond)));
  out.put(static_cast<long long>(aSecond.Differ(aFirst)));
}

CMP_CASE_N(NCollection_Array1, "Iterator::Value() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator anIterator(*anArray);
  anIterator.Offset(in.pick(anArray->Length()));
  out.put(anIterator.Value());
}

CMP_CASE_N(NCollection_Array1, "Iterator::ChangeValue() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const TColStd_Array1OfReal::Iterator anIterator(*anArray);
  anIterator.ChangeValue() = arrayItem(in);
  emitArray(out, *anArray);
}

CMP_CASE_N(NCollection_Array1, "Iterator::IsEqual(Iterator) const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  TColStd_Array1OfReal::Iterator aFirst(*anArray);
  TColStd_Array1OfReal::Iterator aSecond(*anArray, in.flag());
  aFirst.Offset(in.pick(anArray->Length() + 1));
  out.put(aFirst.IsEqual(aSecond));
}

//! The items in STL order between two iterators.
template <typename TheIterator> static void emitRange(cmp::Out& out, TheIterator theBegin, TheIterator theEnd)
{
  int aCount = 0;
  for (; theBegin != theEnd && aCount <= kArrayBufferSize; ++theBegin, ++aCount)
  {
    out.put(*theBegin);
  }
  out.put(aCount);
}

CMP_CASE_N(NCollection_Array1, "begin() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  const TColStd_Array1OfReal& aConst = *anArray;
  emitRange(out, aConst.begin(), aConst.end());
  if (!aConst.IsEmpty())
  {
    *aConst.begin() = arrayItem(in); // begin() of a const array still writes
    out.put(aConst.First());
  }
}

CMP_CASE_N(NCollection_Array1, "end() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  out.put(static_cast<long long>(anArray->end() - anArray->begin()));
  out.put(anArray->end() == anArray->begin());
}

CMP_CASE_N(NCollection_Array1, "cbegin() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  emitRange(out, anArray->cbegin(), anArray->cend());
}

CMP_CASE_N(NCollection_Array1, "cend() const", storage, 600)
{
  double aBuffer[kArrayBufferSize];
  const std::unique_ptr<TColStd_Array1OfReal> anArray = nonEmptyArray(in, aBuffer);
  out.put(static_cast<long long>(anArray->cend() - anArray->cbegin()));
  out.put(anArray->cend() == anArray->cbegin());
}

CMP_SIDE_END
