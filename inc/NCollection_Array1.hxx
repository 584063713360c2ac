// TKMath-lite: NCollection_Array1, an array of fixed length with user-chosen bounds Lower()..Upper().
#ifndef TKMathLite_NCollection_Array1_hxx
#define TKMathLite_NCollection_Array1_hxx

#include "Standard_DimensionMismatch.hxx"
#include "Standard_OutOfMemory.hxx"
#include "Standard_OutOfRange.hxx"

#include "NCollection_DefineAlloc.hxx"
#include "NCollection_StlIterator.hxx"

TKMATHLITE_NS_BEGIN

//! Items indexed Lower()..Upper() (any int bounds, Upper() >= Lower() - 1), either owned (allocated with new[]
//! by the bounds constructor, copies and Resize) or borrowed from a caller's buffer (the C array constructor;
//! the buffer must outlive the array). Checked access throws Standard_OutOfRange outside the bounds, inverted
//! bounds throw Standard_RangeError, and assigning arrays of different lengths Standard_DimensionMismatch.
template <class TheItemType> class NCollection_Array1
{
public:
  typedef TheItemType value_type;

public:
  //! Walks the items from the first to the last by pointer.
  class Iterator
  {
  public:
    //! An iterator on nothing (More() is false).
    Iterator(void) : myPtrCur(NULL), myPtrEnd(NULL) {}

    //! An iterator on the first item of theArray, or past its last one when theToEnd.
    Iterator(const NCollection_Array1& theArray, Standard_Boolean theToEnd = Standard_False)
        : myPtrEnd(theArray.pastLast())
    {
      myPtrCur = theToEnd ? myPtrEnd : theArray.first();
    }

    //! Restarts on the first item of theArray.
    void Init(const NCollection_Array1& theArray)
    {
      myPtrCur = theArray.first();
      myPtrEnd = theArray.pastLast();
    }

    //! True while the iterator is on an item.
    Standard_Boolean More(void) const { return myPtrCur < myPtrEnd; }

    //! Moves to the next item.
    void Next(void) { ++myPtrCur; }

    //! Moves to the previous item.
    void Previous() { --myPtrCur; }

    //! Moves theOffset items on (back for a negative one).
    void Offset(ptrdiff_t theOffset) { myPtrCur += theOffset; }

    //! Number of items from theOther to this one.
    ptrdiff_t Differ(const Iterator& theOther) const { return myPtrCur - theOther.myPtrCur; }

    //! The current item.
    const TheItemType& Value(void) const { return *myPtrCur; }

    //! The current item, writable.
    TheItemType& ChangeValue(void) const { return *myPtrCur; }

    //! True when both are at the same place.
    Standard_Boolean IsEqual(const Iterator& theOther) const { return myPtrCur == theOther.myPtrCur; }

  private:
    TheItemType* myPtrCur; //!< the current item
    TheItemType* myPtrEnd; //!< one past the last item
  };

  typedef NCollection_StlIterator<std::random_access_iterator_tag, Iterator, TheItemType, false> iterator;

  typedef NCollection_StlIterator<std::random_access_iterator_tag, Iterator, TheItemType, true> const_iterator;

  //! STL iterator on the first item.
  iterator begin() const { return Iterator(*this, false); }

  //! STL iterator past the last item.
  iterator end() const { return Iterator(*this, true); }

  //! Read-only STL iterator on the first item.
  const_iterator cbegin() const { return Iterator(*this, false); }

  //! Read-only STL iterator past the last item.
  const_iterator cend() const { return Iterator(*this, true); }

public:
  //! An empty array with bounds 1..0 and no storage (Resize or Move give it some).
  NCollection_Array1() : myLowerBound(1), myUpperBound(0), myDeletable(Standard_False), myData(NULL) {}

  //! An owned array of theUpper - theLower + 1 default-initialised items; throws Standard_RangeError when
  //! theUpper < theLower.
  TKMATHLITE_CHECKED_INLINE NCollection_Array1(const Standard_Integer theLower, const Standard_Integer theUpper)
      : myLowerBound(theLower), myUpperBound(theUpper), myDeletable(Standard_True)
  {
    Standard_RangeError_Raise_if(theUpper < theLower, "NCollection_Array1: upper bound below lower bound");
    TheItemType* aStorage = new TheItemType[Length()];
    myData = aStorage - theLower;
  }

  //! An owned copy of theOther, with its bounds.
  TKMATHLITE_CHECKED_INLINE NCollection_Array1(const NCollection_Array1& theOther)
      : myLowerBound(theOther.Lower()), myUpperBound(theOther.Upper()), myDeletable(Standard_True)
  {
    TheItemType* aStorage = new TheItemType[Length()];
    myData = aStorage - myLowerBound;
    Assign(theOther);
  }

  //! Takes theOther's storage and bounds; theOther keeps them but no longer owns the storage.
  NCollection_Array1(NCollection_Array1&& theOther)
      : myLowerBound(theOther.myLowerBound), myUpperBound(theOther.myUpperBound), myDeletable(theOther.myDeletable),
        myData(theOther.myData)
  {
    theOther.myDeletable = false;
  }

  //! A borrowed array on the caller's buffer whose first item is theBegin (at least theUpper - theLower + 1
  //! items); throws Standard_RangeError when theUpper < theLower.
  TKMATHLITE_CHECKED_INLINE NCollection_Array1(const TheItemType& theBegin, const Standard_Integer theLower,
                                               const Standard_Integer theUpper)
      : myLowerBound(theLower), myUpperBound(theUpper), myDeletable(Standard_False)
  {
    Standard_RangeError_Raise_if(theUpper < theLower, "NCollection_Array1: upper bound below lower bound");
    myData = const_cast<TheItemType*>(&theBegin) - theLower;
  }

  //! Sets every item to theValue.
  void Init(const TheItemType& theValue)
  {
    const Standard_Integer aLength = Length();
    if (aLength <= 0)
    {
      return;
    }
    TheItemType* anItems = first();
    for (Standard_Integer anOffset = 0; anOffset < aLength; ++anOffset)
    {
      anItems[anOffset] = theValue;
    }
  }

  //! Number of items, Upper() - Lower() + 1.
  Standard_Integer Size(void) const { return Length(); }

  //! Number of items, Upper() - Lower() + 1.
  Standard_Integer Length(void) const { return (myUpperBound - myLowerBound + 1); }

  //! True when the array holds no item (Upper() < Lower()).
  Standard_Boolean IsEmpty() const { return myUpperBound < myLowerBound; }

  Standard_Integer Lower(void) const { return myLowerBound; }

  Standard_Integer Upper(void) const { return myUpperBound; }

  //! True when the array owns its storage (and frees it when destroyed).
  Standard_Boolean IsDeletable(void) const { return myDeletable; }

  //! Same as IsDeletable.
  Standard_Boolean IsAllocated(void) const { return myDeletable; }

  //! Copies theOther's items into this array, whose bounds stay; throws Standard_DimensionMismatch when the
  //! lengths differ. Assigning an array to itself, or to an array without storage, changes nothing.
  TKMATHLITE_CHECKED_INLINE NCollection_Array1& Assign(const NCollection_Array1& theOther)
  {
    if (&theOther == this)
    {
      return *this;
    }
    Standard_DimensionMismatch_Raise_if(Length() != theOther.Length(), "NCollection_Array1: lengths differ");
    if (myData == NULL)
    {
      return *this;
    }
    // With the length check compiled out, at most this array's length is copied.
    const Standard_Integer aCount = Length() < theOther.Length() ? Length() : theOther.Length();
    if (aCount <= 0)
    {
      return *this;
    }
    TheItemType* anItems = first();
    const TheItemType* anOtherItems = theOther.first();
    for (Standard_Integer anOffset = 0; anOffset < aCount; ++anOffset)
    {
      anItems[anOffset] = anOtherItems[anOffset];
    }
    return *this;
  }

  //! Takes theOther's storage and bounds (freeing this array's own storage first); theOther keeps them but no
  //! longer owns the storage.
  NCollection_Array1& Move(NCollection_Array1& theOther)
  {
    if (&theOther == this)
    {
      return *this;
    }
    if (myDeletable)
    {
      delete[] & myData[myLowerBound];
    }
    myLowerBound = theOther.myLowerBound;
    myUpperBound = theOther.myUpperBound;
    myDeletable = theOther.myDeletable;
    myData = theOther.myData;
    theOther.myDeletable = Standard_False;
    return *this;
  }

  //! Same as Assign.
  TKMATHLITE_CHECKED_INLINE NCollection_Array1& operator=(const NCollection_Array1& theOther)
  {
    return Assign(theOther);
  }

  //! Same as Move.
  NCollection_Array1& operator=(NCollection_Array1&& theOther) { return Move(theOther); }

  //! The item at Lower(), unchecked.
  const TheItemType& First() const { return myData[myLowerBound]; }

  //! The item at Lower(), writable, unchecked.
  TheItemType& ChangeFirst() { return myData[myLowerBound]; }

  //! The item at Upper(), unchecked.
  const TheItemType& Last() const { return myData[myUpperBound]; }

  //! The item at Upper(), writable, unchecked.
  TheItemType& ChangeLast() { return myData[myUpperBound]; }

  //! The item at theIndex; throws Standard_OutOfRange outside Lower()..Upper().
  TKMATHLITE_CHECKED_INLINE const TheItemType& Value(const Standard_Integer theIndex) const
  {
    Standard_OutOfRange_Raise_if(theIndex < myLowerBound || theIndex > myUpperBound,
                                 "NCollection_Array1::Value: index outside the bounds");
    return myData[theIndex];
  }

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE const TheItemType& operator()(const Standard_Integer theIndex) const
  {
    return Value(theIndex);
  }

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE const TheItemType& operator[](Standard_Integer theIndex) const { return Value(theIndex); }

  //! The item at theIndex, writable; throws Standard_OutOfRange outside Lower()..Upper().
  TKMATHLITE_CHECKED_INLINE TheItemType& ChangeValue(const Standard_Integer theIndex)
  {
    Standard_OutOfRange_Raise_if(theIndex < myLowerBound || theIndex > myUpperBound,
                                 "NCollection_Array1::ChangeValue: index outside the bounds");
    return myData[theIndex];
  }

  //! Same as ChangeValue.
  TKMATHLITE_CHECKED_INLINE TheItemType& operator()(const Standard_Integer theIndex) { return ChangeValue(theIndex); }

  //! Same as ChangeValue.
  TKMATHLITE_CHECKED_INLINE TheItemType& operator[](Standard_Integer theIndex) { return ChangeValue(theIndex); }

  //! Sets the item at theIndex; throws Standard_OutOfRange outside Lower()..Upper().
  TKMATHLITE_CHECKED_INLINE void SetValue(const Standard_Integer theIndex, const TheItemType& theItem)
  {
    Standard_OutOfRange_Raise_if(theIndex < myLowerBound || theIndex > myUpperBound,
                                 "NCollection_Array1::SetValue: index outside the bounds");
    myData[theIndex] = theItem;
  }

  //! New bounds theLower..theUpper. The same length keeps the storage and the items (renumbered); another one
  //! allocates new storage, then copies the first min(old, new) items when theToCopyData (the others are
  //! default-initialised). Throws Standard_RangeError, changing nothing, when theUpper < theLower.
  TKMATHLITE_CHECKED_INLINE void Resize(const Standard_Integer theLower, const Standard_Integer theUpper,
                                        const Standard_Boolean theToCopyData)
  {
    Standard_RangeError_Raise_if(theUpper < theLower, "NCollection_Array1::Resize: upper bound below lower bound");
    const Standard_Integer anOldLength = Length();
    const Standard_Integer aNewLength = theUpper - theLower + 1;

    TheItemType* anOldStorage = myData != NULL ? &myData[myLowerBound] : NULL;
    myLowerBound = theLower;
    myUpperBound = theUpper;
    if (aNewLength == anOldLength)
    {
      myData = anOldStorage != NULL ? anOldStorage - theLower : NULL;
      return;
    }

    if (!theToCopyData && myDeletable)
    {
      delete[] anOldStorage;
    }
    TheItemType* aNewStorage = new TheItemType[aNewLength];
    myData = aNewStorage - theLower;
    if (!theToCopyData)
    {
      myDeletable = Standard_True;
      return;
    }

    const Standard_Integer aCopied = anOldLength < aNewLength ? anOldLength : aNewLength;
    for (Standard_Integer anOffset = 0; anOffset < aCopied; ++anOffset)
    {
      aNewStorage[anOffset] = anOldStorage[anOffset];
    }
    if (myDeletable)
    {
      delete[] anOldStorage;
    }
    myDeletable = Standard_True;
  }

  //! Frees the storage when the array owns it.
  ~NCollection_Array1(void)
  {
    if (myDeletable)
    {
      delete[] & (myData[myLowerBound]);
    }
  }

private:
  //! The first item, or null for an array without storage.
  TheItemType* first() const { return myData != NULL ? myData + myLowerBound : NULL; }
  //! One past the last item, or null for an array without storage.
  TheItemType* pastLast() const { return myData != NULL ? myData + myUpperBound + 1 : NULL; }

protected:
  Standard_Integer myLowerBound;
  Standard_Integer myUpperBound;
  Standard_Boolean myDeletable; //!< true when the array allocated its storage and frees it
  TheItemType* myData;          //!< the storage shifted so that myData[Lower()] is the first item
};

TKMATHLITE_NS_END

#endif
