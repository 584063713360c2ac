// TKMath-lite comparison cases: NCollection_StlIterator against OCCT 7.6.3, every public member, as the
// random-access iterator and const_iterator of TColStd_Array1OfReal (every position from begin() to end()).
#include "harness/Compare_BuildArray1.hxx"

#include <NCollection_StlIterator.hxx>
#include <TColStd_Array1OfReal.hxx>

CMP_SIDE_BEGIN

typedef TColStd_Array1OfReal::iterator ArrayIterator;
typedef TColStd_Array1OfReal::const_iterator ArrayConstIterator;

//! A non-empty array with every item set.
CMP_BUILDER static std::unique_ptr<TColStd_Array1OfReal> iteratedArray(cmp::In& in, double* theBuffer)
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

//! An offset from begin() to a position in [begin(), end()].
CMP_BUILDER static int position(cmp::In& in, const TColStd_Array1OfReal& theArray)
{
  return in.pick(theArray.Length() + 1);
}

//! Where theIterator stands: its offset from theArray's begin() and, before end(), the item there.
template <typename TheIterator>
static void emitPlace(cmp::Out& out, const TColStd_Array1OfReal& theArray, const TheIterator& theIterator)
{
  const ArrayConstIterator aBegin = theArray.cbegin();
  const ArrayConstIterator aHere(theIterator);
  const long long anOffset = static_cast<long long>(aHere - aBegin);
  out.put(anOffset);
  if (anOffset >= 0 && anOffset < theArray.Length())
  {
    out.put(*aHere);
  }
}

#define CMP_STL_ARRAY                                                                                                  \
  double aBuffer[kArrayBufferSize];                                                                                    \
  const std::unique_ptr<TColStd_Array1OfReal> anArray = iteratedArray(in, aBuffer);

CMP_CASE_N(NCollection_StlIterator, "NCollection_StlIterator()", empty, 20)
{
  (void)in;
  const ArrayIterator anIterator;
  const ArrayIterator anOther;
  out.put(anIterator == anOther);
  out.put(static_cast<long long>(anIterator - anOther));
}

CMP_CASE_N(NCollection_StlIterator, "NCollection_StlIterator(BaseIterator)", storage, 600)
{
  CMP_STL_ARRAY
  TColStd_Array1OfReal::Iterator aBase(*anArray);
  aBase.Offset(position(in, *anArray));
  const ArrayIterator anIterator(aBase);
  const ArrayConstIterator aConstIterator(aBase);
  emitPlace(out, *anArray, anIterator);
  emitPlace(out, *anArray, aConstIterator);
}

CMP_CASE_N(NCollection_StlIterator,
           "NCollection_StlIterator(NCollection_StlIterator<Category, BaseIterator, ItemType, false>)", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anIterator = anArray->begin() + position(in, *anArray);
  const ArrayConstIterator aConstIterator(anIterator);
  const ArrayIterator aCopy(anIterator);
  emitPlace(out, *anArray, aConstIterator);
  emitPlace(out, *anArray, aCopy);
}

CMP_CASE_N(NCollection_StlIterator, "operator=(NCollection_StlIterator<Category, BaseIterator, ItemType, false>)",
           storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anIterator = anArray->begin() + position(in, *anArray);
  ArrayIterator anAssigned = anArray->end();
  ArrayIterator& aResult = (anAssigned = anIterator);
  out.put(&aResult == &anAssigned);
  emitPlace(out, *anArray, anAssigned);
}

CMP_CASE_N(NCollection_StlIterator, "Iterator() const", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anIterator = anArray->begin() + position(in, *anArray);
  const TColStd_Array1OfReal::Iterator& aBase = anIterator.Iterator();
  out.put(aBase.More());
  if (aBase.More())
  {
    out.put(aBase.Value());
  }
}

CMP_CASE_N(NCollection_StlIterator, "ChangeIterator()", storage, 600)
{
  CMP_STL_ARRAY
  ArrayIterator anIterator = anArray->begin();
  anIterator.ChangeIterator().Offset(position(in, *anArray));
  emitPlace(out, *anArray, anIterator);
}

//! Two iterators at drawn positions of the same array (sometimes the same position).
#define CMP_STL_PAIR                                                                                                   \
  CMP_STL_ARRAY                                                                                                        \
  const ArrayIterator aFirst = anArray->begin() + position(in, *anArray);                                              \
  const ArrayIterator aSecond = in.pick(4) == 0 ? aFirst : anArray->begin() + position(in, *anArray);

CMP_CASE_N(NCollection_StlIterator, "operator==(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst == aSecond);
  out.put(ArrayConstIterator(aFirst) == ArrayConstIterator(aSecond));
}

CMP_CASE_N(NCollection_StlIterator, "operator!=(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst != aSecond);
}

CMP_CASE_N(NCollection_StlIterator, "operator*() const", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anIterator = anArray->begin() + in.pick(anArray->Length());
  out.put(*anIterator);
  *anIterator = arrayItem(in);
  out.put(*ArrayConstIterator(anIterator));
  emitArray(out, *anArray);
}

CMP_CASE_N(NCollection_StlIterator, "operator->() const", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anIterator = anArray->begin() + in.pick(anArray->Length());
  const ArrayConstIterator aConstIterator(anIterator);
  out.put(anIterator.operator->() == &*anIterator);
  out.put(*aConstIterator.operator->());
}

CMP_CASE_N(NCollection_StlIterator, "operator++()", storage, 600)
{
  CMP_STL_ARRAY
  ArrayIterator anIterator = anArray->begin() + in.pick(anArray->Length());
  ArrayIterator& aResult = ++anIterator;
  out.put(&aResult == &anIterator);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator++(int)", storage, 600)
{
  CMP_STL_ARRAY
  ArrayIterator anIterator = anArray->begin() + in.pick(anArray->Length());
  const ArrayIterator aBefore = anIterator++;
  emitPlace(out, *anArray, aBefore);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator--()", storage, 600)
{
  CMP_STL_ARRAY
  ArrayIterator anIterator = anArray->begin() + 1 + in.pick(anArray->Length());
  ArrayIterator& aResult = --anIterator;
  out.put(&aResult == &anIterator);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator--(int)", storage, 600)
{
  CMP_STL_ARRAY
  ArrayIterator anIterator = anArray->begin() + 1 + in.pick(anArray->Length());
  const ArrayIterator aBefore = anIterator--;
  emitPlace(out, *anArray, aBefore);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator+=(typename NCollection_StlIterator::difference_type)", storage, 600)
{
  CMP_STL_ARRAY
  const int aStart = position(in, *anArray);
  ArrayIterator anIterator = anArray->begin();
  anIterator += aStart;
  ArrayIterator& aResult = (anIterator += in.pick(anArray->Length() - aStart + 1));
  out.put(&aResult == &anIterator);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator+(typename NCollection_StlIterator::difference_type) const", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayConstIterator aBegin = anArray->cbegin();
  emitPlace(out, *anArray, aBegin + position(in, *anArray));
}

CMP_CASE_N(NCollection_StlIterator, "operator-=(typename NCollection_StlIterator::difference_type)", storage, 600)
{
  CMP_STL_ARRAY
  const int aStart = position(in, *anArray);
  ArrayIterator anIterator = anArray->begin() + aStart;
  ArrayIterator& aResult = (anIterator -= in.pick(aStart + 1));
  out.put(&aResult == &anIterator);
  emitPlace(out, *anArray, anIterator);
}

CMP_CASE_N(NCollection_StlIterator, "operator-(typename NCollection_StlIterator::difference_type) const", storage, 600)
{
  CMP_STL_ARRAY
  const ArrayIterator anEnd = anArray->end();
  emitPlace(out, *anArray, anEnd - position(in, *anArray));
}

CMP_CASE_N(NCollection_StlIterator, "operator-(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(static_cast<long long>(aFirst - aSecond));
  out.put(static_cast<long long>(aSecond - aFirst));
}

CMP_CASE_N(NCollection_StlIterator, "operator[](typename NCollection_StlIterator::difference_type) const", storage, 600)
{
  CMP_STL_ARRAY
  const int aStart = in.pick(anArray->Length());
  const ArrayIterator anIterator = anArray->begin() + aStart;
  const int anOffset = in.pick(anArray->Length() - aStart) - (in.flag() ? in.pick(aStart + 1) : 0);
  out.put(anIterator[anOffset]);
  anIterator[anOffset] = arrayItem(in);
  emitArray(out, *anArray);
}

CMP_CASE_N(NCollection_StlIterator, "operator<(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst < aSecond);
}

CMP_CASE_N(NCollection_StlIterator, "operator>(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst > aSecond);
}

CMP_CASE_N(NCollection_StlIterator, "operator<=(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst <= aSecond);
}

CMP_CASE_N(NCollection_StlIterator, "operator>=(NCollection_StlIterator) const", storage, 600)
{
  CMP_STL_PAIR
  out.put(aFirst >= aSecond);
}

CMP_SIDE_END
