// TKMath-lite: NCollection_StlIterator, an STL iterator made of an NCollection-style iterator.
#ifndef TKMathLite_NCollection_StlIterator_hxx
#define TKMathLite_NCollection_StlIterator_hxx

#include <cstddef>
#include <iterator>
// What OCCT's assertion header (not part of this library) brings along.
#include "Standard_Failure.hxx"
#include "Standard_ProgramError.hxx"
#include "Standard_DefineException.hxx"
#include "Standard_Integer.hxx"

TKMATHLITE_NS_BEGIN

//! Type selection for the iterator's pointer and reference types, written here instead of <type_traits>.
namespace TKMathLite_StlIterator
{
template <bool theCondition, typename TheIfTrue, typename TheIfFalse> struct Select
{
  typedef TheIfTrue type;
};
template <typename TheIfTrue, typename TheIfFalse> struct Select<false, TheIfTrue, TheIfFalse>
{
  typedef TheIfFalse type;
};
template <bool theValue> struct BoolTag
{
};
} // namespace TKMathLite_StlIterator

//! Wraps BaseIterator (More, Next, Value, ChangeValue, IsEqual; Previous for bidirectional; Offset and Differ
//! for random access) as an STL iterator of category Category over ItemType, read-only when IsConstant.
//! Two iterators are equal when both are past the end, or both are not and IsEqual says so.
template <class Category, class BaseIterator, class ItemType, bool IsConstant> class NCollection_StlIterator
{
public:
  typedef Category iterator_category;
  typedef ItemType value_type;
  typedef ptrdiff_t difference_type;
  typedef typename TKMathLite_StlIterator::Select<IsConstant, const ItemType*, ItemType*>::type pointer;
  typedef typename TKMathLite_StlIterator::Select<IsConstant, const ItemType&, ItemType&>::type reference;

  //! An iterator on a default BaseIterator.
  NCollection_StlIterator() {}

  //! Wraps theIterator.
  NCollection_StlIterator(const BaseIterator& theIterator) : myIterator(theIterator) {}

  //! The read-only iterator at the same place as a writable one.
  NCollection_StlIterator(const NCollection_StlIterator<Category, BaseIterator, ItemType, false>& theIterator)
      : myIterator(theIterator.Iterator())
  {
  }

  //! Moves to the place of a writable iterator.
  NCollection_StlIterator&
  operator=(const NCollection_StlIterator<Category, BaseIterator, ItemType, false>& theIterator)
  {
    myIterator = theIterator.Iterator();
    return *this;
  }

  //! The wrapped iterator.
  const BaseIterator& Iterator() const { return myIterator; }

  //! The wrapped iterator, writable.
  BaseIterator& ChangeIterator() { return myIterator; }

  bool operator==(const NCollection_StlIterator& theOther) const
  {
    return myIterator.More() == theOther.myIterator.More() &&
           (!myIterator.More() || myIterator.IsEqual(theOther.myIterator));
  }

  bool operator!=(const NCollection_StlIterator& theOther) const { return !(*this == theOther); }

  //! The current item (Value for a read-only iterator, ChangeValue otherwise).
  reference operator*() const { return itemOf(myIterator, TKMathLite_StlIterator::BoolTag<IsConstant>()); }

  pointer operator->() const { return &itemOf(myIterator, TKMathLite_StlIterator::BoolTag<IsConstant>()); }

  NCollection_StlIterator& operator++()
  {
    myIterator.Next();
    return *this;
  }

  NCollection_StlIterator operator++(int)
  {
    const NCollection_StlIterator aBefore(*this);
    ++(*this);
    return aBefore;
  }

  NCollection_StlIterator& operator--()
  {
    static_assert(TKMathLite_Traits::IsSame<std::bidirectional_iterator_tag, Category>::value ||
                      TKMathLite_Traits::IsSame<std::random_access_iterator_tag, Category>::value,
                  "NCollection_StlIterator: -- needs a bidirectional or random access iterator");
    myIterator.Previous();
    return *this;
  }

  NCollection_StlIterator operator--(int)
  {
    NCollection_StlIterator aBefore(*this);
    --(*this);
    return aBefore;
  }

  NCollection_StlIterator& operator+=(typename NCollection_StlIterator::difference_type theOffset)
  {
    static_assert(TKMathLite_Traits::IsSame<std::random_access_iterator_tag, Category>::value,
                  "NCollection_StlIterator: += needs a random access iterator");
    myIterator.Offset(theOffset);
    return *this;
  }

  NCollection_StlIterator operator+(typename NCollection_StlIterator::difference_type theOffset) const
  {
    NCollection_StlIterator aMoved(*this);
    return aMoved += theOffset;
  }

  NCollection_StlIterator& operator-=(typename NCollection_StlIterator::difference_type theOffset)
  {
    return *this += -theOffset;
  }

  NCollection_StlIterator operator-(typename NCollection_StlIterator::difference_type theOffset) const
  {
    NCollection_StlIterator aMoved(*this);
    return aMoved += -theOffset;
  }

  //! The number of steps from theOther to this.
  typename NCollection_StlIterator::difference_type operator-(const NCollection_StlIterator& theOther) const
  {
    static_assert(TKMathLite_Traits::IsSame<std::random_access_iterator_tag, Category>::value,
                  "NCollection_StlIterator: difference needs a random access iterator");
    return myIterator.Differ(theOther.myIterator);
  }

  typename NCollection_StlIterator::reference
  operator[](typename NCollection_StlIterator::difference_type theOffset) const
  {
    return *(*this + theOffset);
  }

  bool operator<(const NCollection_StlIterator& theOther) const { return (*this - theOther) < 0; }

  bool operator>(const NCollection_StlIterator& theOther) const { return theOther < *this; }

  bool operator<=(const NCollection_StlIterator& theOther) const { return !(theOther < *this); }

  bool operator>=(const NCollection_StlIterator& theOther) const { return !(*this < theOther); }

private:
  static const ItemType& itemOf(const BaseIterator& theIterator, TKMathLite_StlIterator::BoolTag<true>)
  {
    return theIterator.Value();
  }
  static ItemType& itemOf(const BaseIterator& theIterator, TKMathLite_StlIterator::BoolTag<false>)
  {
    return theIterator.ChangeValue();
  }

  BaseIterator myIterator;
};

TKMATHLITE_NS_END

#endif
