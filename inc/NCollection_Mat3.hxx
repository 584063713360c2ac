// TKMath-lite: NCollection_Mat3, a 3x3 matrix of any arithmetic type, stored column by column.
#ifndef TKMathLite_NCollection_Mat3_hxx
#define TKMathLite_NCollection_Mat3_hxx

#include "NCollection_Vec3.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A 3x3 matrix as nine elements in column-major order (element (row, col) at col * 3 + row), for exchange
//! with graphics buffers. The default constructor gives the identity. Indices are 0-based and not checked;
//! products accumulate from 0 in Element_t arithmetic, one rounding per operation.
template <typename Element_t> class NCollection_Mat3
{
public:
  //! The identity matrix.
  static NCollection_Mat3 Identity() { return NCollection_Mat3(); }

  //! The zero matrix.
  static NCollection_Mat3 Zero()
  {
    NCollection_Mat3 aMat;
    aMat.InitZero();
    return aMat;
  }

public:
  //! The identity matrix.
  NCollection_Mat3() { InitIdentity(); }

  //! Each element of theOtherMat3 converted with static_cast.
  template <typename OtherElement_t> explicit NCollection_Mat3(const NCollection_Mat3<OtherElement_t>& theOtherMat3)
  {
    ConvertFrom(theOtherMat3);
  }

  //! Element (theRow, theCol), 0-based, not checked.
  Element_t GetValue(const size_t theRow, const size_t theCol) const { return myMat[theCol * 3 + theRow]; }

  //! Element (theRow, theCol), writable.
  Element_t& ChangeValue(const size_t theRow, const size_t theCol) { return myMat[theCol * 3 + theRow]; }

  //! Sets element (theRow, theCol) to theValue.
  void SetValue(const size_t theRow, const size_t theCol, const Element_t theValue)
  {
    myMat[theCol * 3 + theRow] = theValue;
  }

  //! Element (theRow, theCol), writable.
  Element_t& operator()(const size_t theRow, const size_t theCol) { return ChangeValue(theRow, theCol); }

  //! Element (theRow, theCol).
  Element_t operator()(const size_t theRow, const size_t theCol) const { return GetValue(theRow, theCol); }

  //! Row theRow as a vector.
  NCollection_Vec3<Element_t> GetRow(const size_t theRow) const
  {
    return NCollection_Vec3<Element_t>(GetValue(theRow, 0), GetValue(theRow, 1), GetValue(theRow, 2));
  }

  //! Sets row theRow to theVec.
  void SetRow(const size_t theRow, const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(theRow, 0, theVec.x());
    SetValue(theRow, 1, theVec.y());
    SetValue(theRow, 2, theVec.z());
  }

  //! Column theCol as a vector.
  NCollection_Vec3<Element_t> GetColumn(const size_t theCol) const
  {
    return NCollection_Vec3<Element_t>(GetValue(0, theCol), GetValue(1, theCol), GetValue(2, theCol));
  }

  //! Sets column theCol to theVec.
  void SetColumn(const size_t theCol, const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(0, theCol, theVec.x());
    SetValue(1, theCol, theVec.y());
    SetValue(2, theCol, theVec.z());
  }

  //! The diagonal (0, 0), (1, 1), (2, 2).
  NCollection_Vec3<Element_t> GetDiagonal() const
  {
    return NCollection_Vec3<Element_t>(GetValue(0, 0), GetValue(1, 1), GetValue(2, 2));
  }

  //! Sets the diagonal to theVec, the other elements unchanged.
  void SetDiagonal(const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(0, 0, theVec.x());
    SetValue(1, 1, theVec.y());
    SetValue(2, 2, theVec.z());
  }

  //! Every element +0.
  void InitZero() { std::memcpy(this, MyZeroArray, sizeof(NCollection_Mat3)); }

  //! True when the bytes are those of the zero matrix (so -0 is not zero here).
  bool IsZero() const { return std::memcmp(this, MyZeroArray, sizeof(NCollection_Mat3)) == 0; }

  //! The identity.
  void InitIdentity() { std::memcpy(this, MyIdentityArray, sizeof(NCollection_Mat3)); }

  //! True when the bytes are those of the identity (-0 off the diagonal is not).
  bool IsIdentity() const { return std::memcmp(this, MyIdentityArray, sizeof(NCollection_Mat3)) == 0; }

  //! Byte-wise equality: -0 differs from +0, a NaN equals the same NaN bits.
  bool IsEqual(const NCollection_Mat3& theOther) const
  {
    return std::memcmp(this, &theOther, sizeof(NCollection_Mat3)) == 0;
  }

  bool operator==(const NCollection_Mat3& theMat) const { return IsEqual(theMat); }

  bool operator!=(const NCollection_Mat3& theOther) const { return !IsEqual(theOther); }

  //! The nine elements, column by column.
  const Element_t* GetData() const { return myMat; }
  Element_t* ChangeData() { return myMat; }

  //! The product M * theVec (each row: three products summed left to right).
  NCollection_Vec3<Element_t> operator*(const NCollection_Vec3<Element_t>& theVec) const
  {
    return NCollection_Vec3<Element_t>(
        GetValue(0, 0) * theVec.x() + GetValue(0, 1) * theVec.y() + GetValue(0, 2) * theVec.z(),
        GetValue(1, 0) * theVec.x() + GetValue(1, 1) * theVec.y() + GetValue(1, 2) * theVec.z(),
        GetValue(2, 0) * theVec.x() + GetValue(2, 1) * theVec.y() + GetValue(2, 2) * theVec.z());
  }

  //! The product theMatA * theMatB: each element starts at 0 and adds its three products in turn.
  static NCollection_Mat3 Multiply(const NCollection_Mat3& theMatA, const NCollection_Mat3& theMatB)
  {
    NCollection_Mat3 aProduct;
    size_t aTerm;
    for (size_t anElem = 0; anElem < 9; ++anElem)
    {
      aProduct.myMat[anElem] = (Element_t)0;
      for (aTerm = 0; aTerm < 3; ++aTerm)
      {
        aProduct.myMat[anElem] += theMatA.GetValue(anElem % 3, aTerm) * theMatB.GetValue(aTerm, anElem / 3);
      }
    }
    return aProduct;
  }

  //! Replaces this by this * theMat (theMat may be this matrix).
  void Multiply(const NCollection_Mat3& theMat) { *this = Multiply(*this, theMat); }

  //! Replaces this by this * theMat.
  NCollection_Mat3& operator*=(const NCollection_Mat3& theMat)
  {
    Multiply(theMat);
    return *this;
  }

  //! The product this * theMat.
  Standard_NODISCARD NCollection_Mat3 operator*(const NCollection_Mat3& theMat) const { return Multiplied(theMat); }

  //! The product this * theMat.
  Standard_NODISCARD NCollection_Mat3 Multiplied(const NCollection_Mat3& theMat) const
  {
    NCollection_Mat3 aCopy(*this);
    aCopy *= theMat;
    return aCopy;
  }

  //! Multiplies every element by theFactor.
  void Multiply(const Element_t theFactor)
  {
    for (size_t i = 0; i < 9; ++i)
    {
      myMat[i] *= theFactor;
    }
  }

  //! Multiplies every element by theFactor.
  NCollection_Mat3& operator*=(const Element_t theFactor)
  {
    Multiply(theFactor);
    return *this;
  }

  //! Every element multiplied by theFactor.
  Standard_NODISCARD NCollection_Mat3 operator*(const Element_t theFactor) const { return Multiplied(theFactor); }

  //! Every element multiplied by theFactor.
  Standard_NODISCARD NCollection_Mat3 Multiplied(const Element_t theFactor) const
  {
    NCollection_Mat3 aCopy(*this);
    aCopy *= theFactor;
    return aCopy;
  }

  //! Divides every element by theFactor (a true division for every element type).
  void Divide(const Element_t theFactor)
  {
    for (size_t i = 0; i < 9; ++i)
    {
      myMat[i] /= theFactor;
    }
  }

  //! Divides every element by theScalar.
  NCollection_Mat3& operator/=(const Element_t theScalar)
  {
    Divide(theScalar);
    return *this;
  }

  //! Every element divided by theScalar.
  Standard_NODISCARD NCollection_Mat3 Divided(const Element_t theScalar) const
  {
    NCollection_Mat3 aCopy(*this);
    aCopy /= theScalar;
    return aCopy;
  }

  //! Every element divided by theScalar.
  Standard_NODISCARD NCollection_Mat3 operator/(const Element_t theScalar) const { return Divided(theScalar); }

  //! Adds theMat element by element.
  void Add(const NCollection_Mat3& theMat)
  {
    for (size_t i = 0; i < 9; ++i)
    {
      myMat[i] += theMat.myMat[i];
    }
  }

  //! Adds theMat element by element.
  NCollection_Mat3& operator+=(const NCollection_Mat3& theMat)
  {
    Add(theMat);
    return *this;
  }

  //! Subtracts theMat element by element.
  void Subtract(const NCollection_Mat3& theMat)
  {
    for (size_t i = 0; i < 9; ++i)
    {
      myMat[i] -= theMat.myMat[i];
    }
  }

  //! Subtracts theMat element by element.
  NCollection_Mat3& operator-=(const NCollection_Mat3& theMat)
  {
    Subtract(theMat);
    return *this;
  }

  //! The element-wise sum.
  Standard_NODISCARD NCollection_Mat3 Added(const NCollection_Mat3& theMat) const
  {
    NCollection_Mat3 aSum(*this);
    aSum += theMat;
    return aSum;
  }

  //! The element-wise sum.
  Standard_NODISCARD NCollection_Mat3 operator+(const NCollection_Mat3& theMat) const { return Added(theMat); }

  //! The element-wise difference.
  Standard_NODISCARD NCollection_Mat3 Subtracted(const NCollection_Mat3& theMat) const
  {
    NCollection_Mat3 aDifference(*this);
    aDifference -= theMat;
    return aDifference;
  }

  //! The element-wise difference.
  Standard_NODISCARD NCollection_Mat3 operator-(const NCollection_Mat3& theMat) const { return Subtracted(theMat); }

  //! Every element negated.
  Standard_NODISCARD NCollection_Mat3 Negated() const
  {
    NCollection_Mat3 aNegated;
    for (size_t i = 0; i < 9; ++i)
    {
      aNegated.myMat[i] = -myMat[i];
    }
    return aNegated;
  }

  //! Every element negated.
  Standard_NODISCARD NCollection_Mat3 operator-() const { return Negated(); }

  //! The transpose (rows of the result set from the columns of this).
  Standard_NODISCARD NCollection_Mat3 Transposed() const
  {
    NCollection_Mat3 aTransposed;
    aTransposed.SetRow(0, GetColumn(0));
    aTransposed.SetRow(1, GetColumn(1));
    aTransposed.SetRow(2, GetColumn(2));
    return aTransposed;
  }

  //! Replaces this by its transpose.
  void Transpose() { *this = Transposed(); }

  //! The determinant: the three positive diagonal products summed, minus the three negative ones summed.
  Element_t Determinant() const
  {
    return (GetValue(0, 0) * GetValue(1, 1) * GetValue(2, 2) + GetValue(0, 1) * GetValue(1, 2) * GetValue(2, 0) +
            GetValue(0, 2) * GetValue(1, 0) * GetValue(2, 1)) -
           (GetValue(0, 2) * GetValue(1, 1) * GetValue(2, 0) + GetValue(0, 0) * GetValue(1, 2) * GetValue(2, 1) +
            GetValue(0, 1) * GetValue(1, 0) * GetValue(2, 2));
  }

  //! The matrix of cofactors: row i is the cross product of the two rows after it (cyclically).
  Standard_NODISCARD NCollection_Mat3 Adjoint() const
  {
    NCollection_Mat3 aCofactors;
    aCofactors.SetRow(0, NCollection_Vec3<Element_t>::Cross(GetRow(1), GetRow(2)));
    aCofactors.SetRow(1, NCollection_Vec3<Element_t>::Cross(GetRow(2), GetRow(0)));
    aCofactors.SetRow(2, NCollection_Vec3<Element_t>::Cross(GetRow(0), GetRow(1)));
    return aCofactors;
  }

  //! Sets theDet to the determinant (first cofactor row . first row) and, unless it is exactly 0 (then
  //! false, theInv unchanged), theInv to the transposed cofactors divided by it. NaN passes the test.
  bool Inverted(NCollection_Mat3& theInv, Element_t& theDet) const
  {
    const NCollection_Mat3 aCofactors = Adjoint();
    theDet = aCofactors.GetRow(0).Dot(GetRow(0));
    if (theDet == Element_t(0))
    {
      return false;
    }
    theInv = aCofactors.Transposed() / theDet;
    return true;
  }

  //! As Inverted(theInv, theDet), without the determinant.
  bool Inverted(NCollection_Mat3& theInv) const
  {
    Element_t aDet;
    return Inverted(theInv, aDet);
  }

  //! The inverse; throws Standard_ConstructionError for a determinant of exactly 0.
  TKMATHLITE_CHECKED_INLINE NCollection_Mat3 Inverted() const
  {
    NCollection_Mat3 anInverse;
    if (!Inverted(anInverse))
    {
      throw Standard_ConstructionError("NCollection_Mat3::Inverted(): the determinant is 0");
    }
    return anInverse;
  }

  //! Sets every element from theFrom's, converted with static_cast.
  template <typename Other_t> void ConvertFrom(const NCollection_Mat3<Other_t>& theFrom)
  {
    for (int anIndex = 0; anIndex < 9; ++anIndex)
    {
      myMat[anIndex] = static_cast<Element_t>(theFrom.myMat[anIndex]);
    }
  }

  //! The nine elements at theData, seen as a matrix (column by column), without a copy.
  static NCollection_Mat3<Element_t>& Map(Element_t* theData)
  {
    return *reinterpret_cast<NCollection_Mat3<Element_t>*>(theData);
  }

  //! The nine elements at theData, seen as a matrix (column by column), without a copy.
  static const NCollection_Mat3<Element_t>& Map(const Element_t* theData)
  {
    return *reinterpret_cast<const NCollection_Mat3<Element_t>*>(theData);
  }

  //! Writes `"NCollection_Mat3": [...]`, the nine elements row by row as doubles; the depth is ignored.
  void DumpJson(Standard_OStream& theOStream, Standard_Integer) const
  {
    const Standard_Real aValues[9] = {
        static_cast<Standard_Real>(GetValue(0, 0)), static_cast<Standard_Real>(GetValue(0, 1)),
        static_cast<Standard_Real>(GetValue(0, 2)), static_cast<Standard_Real>(GetValue(1, 0)),
        static_cast<Standard_Real>(GetValue(1, 1)), static_cast<Standard_Real>(GetValue(1, 2)),
        static_cast<Standard_Real>(GetValue(2, 0)), static_cast<Standard_Real>(GetValue(2, 1)),
        static_cast<Standard_Real>(GetValue(2, 2))};
    TKMathLite_Json::DumpRealValues(theOStream, "NCollection_Mat3", aValues, 9);
  }

private:
  Element_t myMat[9];

private:
  static const Element_t MyZeroArray[9];
  static const Element_t MyIdentityArray[9];

  // ConvertFrom reads the elements of the other instantiations.
  template <class OtherType> friend class NCollection_Mat3;
};

template <typename Element_t> const Element_t NCollection_Mat3<Element_t>::MyZeroArray[] = {0, 0, 0, 0, 0, 0, 0, 0, 0};

template <typename Element_t>
const Element_t NCollection_Mat3<Element_t>::MyIdentityArray[] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

TKMATHLITE_NS_END

#endif
