// TKMath-lite: NCollection_Mat4, a 4x4 matrix of any arithmetic type, stored column by column.
#ifndef TKMathLite_NCollection_Mat4_hxx
#define TKMathLite_NCollection_Mat4_hxx

#include "NCollection_Vec4.hxx"
#include "NCollection_Mat3.hxx"

TKMATHLITE_NS_BEGIN

//! A 4x4 matrix as sixteen elements in column-major order (element (row, col) at col * 4 + row), for
//! projection and model-view transformations. The default constructor gives the identity. Indices are 0-based
//! and not checked; products accumulate from 0 in Element_t arithmetic, one rounding per operation.
template <typename Element_t> class NCollection_Mat4
{
public:
  //! Number of rows: 4.
  static size_t Rows() { return 4; }

  //! Number of columns: 4.
  static size_t Cols() { return 4; }

  //! The identity matrix.
  static NCollection_Mat4 Identity() { return NCollection_Mat4(); }

  //! The zero matrix.
  static NCollection_Mat4 Zero()
  {
    NCollection_Mat4 aMat;
    aMat.InitZero();
    return aMat;
  }

public:
  //! The identity matrix.
  NCollection_Mat4() { InitIdentity(); }

  //! Each element of theOtherMat4 converted with static_cast.
  template <typename OtherElement_t> explicit NCollection_Mat4(const NCollection_Mat4<OtherElement_t>& theOtherMat4)
  {
    ConvertFrom(theOtherMat4);
  }

  //! Element (theRow, theCol), 0-based, not checked.
  Element_t GetValue(const size_t theRow, const size_t theCol) const { return myMat[theCol * 4 + theRow]; }

  //! Element (theRow, theCol), writable.
  Element_t& ChangeValue(const size_t theRow, const size_t theCol) { return myMat[theCol * 4 + theRow]; }

  //! Sets element (theRow, theCol) to theValue.
  void SetValue(const size_t theRow, const size_t theCol, const Element_t theValue)
  {
    myMat[theCol * 4 + theRow] = theValue;
  }

  //! Element (theRow, theCol), writable.
  Element_t& operator()(const size_t theRow, const size_t theCol) { return ChangeValue(theRow, theCol); }

  //! Element (theRow, theCol).
  Element_t operator()(const size_t theRow, const size_t theCol) const { return GetValue(theRow, theCol); }

  //! Row theRow as a vector.
  NCollection_Vec4<Element_t> GetRow(const size_t theRow) const
  {
    return NCollection_Vec4<Element_t>(GetValue(theRow, 0), GetValue(theRow, 1), GetValue(theRow, 2),
                                       GetValue(theRow, 3));
  }

  //! Sets the first three elements of row theRow to theVec.
  void SetRow(const size_t theRow, const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(theRow, 0, theVec.x());
    SetValue(theRow, 1, theVec.y());
    SetValue(theRow, 2, theVec.z());
  }

  //! Sets row theRow to theVec.
  void SetRow(const size_t theRow, const NCollection_Vec4<Element_t>& theVec)
  {
    SetValue(theRow, 0, theVec.x());
    SetValue(theRow, 1, theVec.y());
    SetValue(theRow, 2, theVec.z());
    SetValue(theRow, 3, theVec.w());
  }

  //! Column theCol as a vector.
  NCollection_Vec4<Element_t> GetColumn(const size_t theCol) const
  {
    return NCollection_Vec4<Element_t>(GetValue(0, theCol), GetValue(1, theCol), GetValue(2, theCol),
                                       GetValue(3, theCol));
  }

  //! Sets the first three elements of column theCol to theVec.
  void SetColumn(const size_t theCol, const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(0, theCol, theVec.x());
    SetValue(1, theCol, theVec.y());
    SetValue(2, theCol, theVec.z());
  }

  //! Sets column theCol to theVec.
  void SetColumn(const size_t theCol, const NCollection_Vec4<Element_t>& theVec)
  {
    SetValue(0, theCol, theVec.x());
    SetValue(1, theCol, theVec.y());
    SetValue(2, theCol, theVec.z());
    SetValue(3, theCol, theVec.w());
  }

  //! The diagonal (0, 0) .. (3, 3).
  NCollection_Vec4<Element_t> GetDiagonal() const
  {
    return NCollection_Vec4<Element_t>(GetValue(0, 0), GetValue(1, 1), GetValue(2, 2), GetValue(3, 3));
  }

  //! Sets the first three diagonal elements to theVec.
  void SetDiagonal(const NCollection_Vec3<Element_t>& theVec)
  {
    SetValue(0, 0, theVec.x());
    SetValue(1, 1, theVec.y());
    SetValue(2, 2, theVec.z());
  }

  //! Sets the diagonal to theVec.
  void SetDiagonal(const NCollection_Vec4<Element_t>& theVec)
  {
    SetValue(0, 0, theVec.x());
    SetValue(1, 1, theVec.y());
    SetValue(2, 2, theVec.z());
    SetValue(3, 3, theVec.w());
  }

  //! The upper-left 3x3 block.
  NCollection_Mat3<Element_t> GetMat3() const
  {
    NCollection_Mat3<Element_t> aBlock;
    aBlock.SetColumn(0, GetColumn(0).xyz());
    aBlock.SetColumn(1, GetColumn(1).xyz());
    aBlock.SetColumn(2, GetColumn(2).xyz());
    return aBlock;
  }

  //! Every element +0.
  void InitZero() { std::memcpy(this, MyZeroArray, sizeof(NCollection_Mat4)); }

  //! True when the bytes are those of the zero matrix (so -0 is not zero here).
  bool IsZero() const { return std::memcmp(this, MyZeroArray, sizeof(NCollection_Mat4)) == 0; }

  //! The identity.
  void InitIdentity() { std::memcpy(this, MyIdentityArray, sizeof(NCollection_Mat4)); }

  //! True when the bytes are those of the identity (-0 off the diagonal is not).
  bool IsIdentity() const { return std::memcmp(this, MyIdentityArray, sizeof(NCollection_Mat4)) == 0; }

  //! Byte-wise equality: -0 differs from +0, a NaN equals the same NaN bits.
  bool IsEqual(const NCollection_Mat4& theOther) const
  {
    return std::memcmp(this, &theOther, sizeof(NCollection_Mat4)) == 0;
  }

  bool operator==(const NCollection_Mat4& theOther) const { return IsEqual(theOther); }

  bool operator!=(const NCollection_Mat4& theOther) const { return !IsEqual(theOther); }

  //! The sixteen elements, column by column.
  const Element_t* GetData() const { return myMat; }
  Element_t* ChangeData() { return myMat; }

  //! The product M * theVec (each row: four products summed left to right).
  NCollection_Vec4<Element_t> operator*(const NCollection_Vec4<Element_t>& theVec) const
  {
    return NCollection_Vec4<Element_t>(GetValue(0, 0) * theVec.x() + GetValue(0, 1) * theVec.y() +
                                           GetValue(0, 2) * theVec.z() + GetValue(0, 3) * theVec.w(),
                                       GetValue(1, 0) * theVec.x() + GetValue(1, 1) * theVec.y() +
                                           GetValue(1, 2) * theVec.z() + GetValue(1, 3) * theVec.w(),
                                       GetValue(2, 0) * theVec.x() + GetValue(2, 1) * theVec.y() +
                                           GetValue(2, 2) * theVec.z() + GetValue(2, 3) * theVec.w(),
                                       GetValue(3, 0) * theVec.x() + GetValue(3, 1) * theVec.y() +
                                           GetValue(3, 2) * theVec.z() + GetValue(3, 3) * theVec.w());
  }

  //! The product theMatA * theMatB: each element starts at 0 and adds its four products in turn.
  static NCollection_Mat4 Multiply(const NCollection_Mat4& theMatA, const NCollection_Mat4& theMatB)
  {
    NCollection_Mat4 aProduct;
    size_t aTerm;
    for (size_t anElem = 0; anElem < 16; ++anElem)
    {
      aProduct.myMat[anElem] = (Element_t)0;
      for (aTerm = 0; aTerm < 4; ++aTerm)
      {
        aProduct.myMat[anElem] += theMatA.GetValue(anElem % 4, aTerm) * theMatB.GetValue(aTerm, anElem / 4);
      }
    }
    return aProduct;
  }

  //! Replaces this by this * theMat (theMat may be this matrix).
  void Multiply(const NCollection_Mat4& theMat) { *this = Multiply(*this, theMat); }

  //! Replaces this by this * theMat.
  NCollection_Mat4& operator*=(const NCollection_Mat4& theMat)
  {
    Multiply(theMat);
    return *this;
  }

  //! The product this * theMat.
  Standard_NODISCARD NCollection_Mat4 operator*(const NCollection_Mat4& theMat) const { return Multiplied(theMat); }

  //! The product this * theMat.
  Standard_NODISCARD NCollection_Mat4 Multiplied(const NCollection_Mat4& theMat) const
  {
    NCollection_Mat4 aCopy(*this);
    aCopy *= theMat;
    return aCopy;
  }

  //! Multiplies every element by theFactor.
  void Multiply(const Element_t theFactor)
  {
    for (size_t i = 0; i < 16; ++i)
    {
      myMat[i] *= theFactor;
    }
  }

  //! Multiplies every element by theFactor.
  NCollection_Mat4& operator*=(const Element_t theFactor)
  {
    Multiply(theFactor);
    return *this;
  }

  //! Every element multiplied by theFactor.
  Standard_NODISCARD NCollection_Mat4 operator*(const Element_t theFactor) const { return Multiplied(theFactor); }

  //! Every element multiplied by theFactor.
  Standard_NODISCARD NCollection_Mat4 Multiplied(const Element_t theFactor) const
  {
    NCollection_Mat4 aCopy(*this);
    aCopy *= theFactor;
    return aCopy;
  }

  //! Divides every element by theFactor (a true division for every element type).
  void Divide(const Element_t theFactor)
  {
    for (size_t i = 0; i < 16; ++i)
    {
      myMat[i] /= theFactor;
    }
  }

  //! Divides every element by theScalar.
  NCollection_Mat4& operator/=(const Element_t theScalar)
  {
    Divide(theScalar);
    return *this;
  }

  //! Every element divided by theScalar.
  Standard_NODISCARD NCollection_Mat4 Divided(const Element_t theScalar) const
  {
    NCollection_Mat4 aCopy(*this);
    aCopy /= theScalar;
    return aCopy;
  }

  //! Every element divided by theScalar.
  Standard_NODISCARD NCollection_Mat4 operator/(const Element_t theScalar) const { return Divided(theScalar); }

  //! Adds theMat element by element.
  void Add(const NCollection_Mat4& theMat)
  {
    for (size_t i = 0; i < 16; ++i)
    {
      myMat[i] += theMat.myMat[i];
    }
  }

  //! Adds theMat element by element.
  NCollection_Mat4& operator+=(const NCollection_Mat4& theMat)
  {
    Add(theMat);
    return *this;
  }

  //! Subtracts theMat element by element.
  void Subtract(const NCollection_Mat4& theMat)
  {
    for (size_t i = 0; i < 16; ++i)
    {
      myMat[i] -= theMat.myMat[i];
    }
  }

  //! Subtracts theMat element by element.
  NCollection_Mat4& operator-=(const NCollection_Mat4& theMat)
  {
    Subtract(theMat);
    return *this;
  }

  //! The element-wise sum.
  Standard_NODISCARD NCollection_Mat4 Added(const NCollection_Mat4& theMat) const
  {
    NCollection_Mat4 aSum(*this);
    aSum += theMat;
    return aSum;
  }

  //! The element-wise sum.
  Standard_NODISCARD NCollection_Mat4 operator+(const NCollection_Mat4& theMat) const { return Added(theMat); }

  //! The element-wise difference.
  Standard_NODISCARD NCollection_Mat4 Subtracted(const NCollection_Mat4& theMat) const
  {
    NCollection_Mat4 aDifference(*this);
    aDifference -= theMat;
    return aDifference;
  }

  //! The element-wise difference.
  Standard_NODISCARD NCollection_Mat4 operator-(const NCollection_Mat4& theMat) const { return Subtracted(theMat); }

  //! Every element negated.
  Standard_NODISCARD NCollection_Mat4 Negated() const
  {
    NCollection_Mat4 aNegated;
    for (size_t i = 0; i < 16; ++i)
    {
      aNegated.myMat[i] = -myMat[i];
    }
    return aNegated;
  }

  //! Every element negated.
  Standard_NODISCARD NCollection_Mat4 operator-() const { return Negated(); }

  //! Replaces this by this * T, T the identity with theVec as the first three elements of its last column.
  void Translate(const NCollection_Vec3<Element_t>& theVec)
  {
    NCollection_Mat4 aTranslation;
    aTranslation.SetColumn(3, theVec);
    this->Multiply(aTranslation);
  }

  //! The transpose (rows of the result set from the columns of this).
  Standard_NODISCARD NCollection_Mat4 Transposed() const
  {
    NCollection_Mat4 aTransposed;
    aTransposed.SetRow(0, GetColumn(0));
    aTransposed.SetRow(1, GetColumn(1));
    aTransposed.SetRow(2, GetColumn(2));
    aTransposed.SetRow(3, GetColumn(3));
    return aTransposed;
  }

  //! Replaces this by its transpose.
  void Transpose() { *this = Transposed(); }

  //! Writes the sixteen cofactors into theOutMx in storage order, then theDet = the first row of this dotted
  //! with the first column of cofactors; unless theDet is exactly 0 (then false, the cofactors left in
  //! theOutMx), multiplies them by 1 / theDet. theOutMx may be this matrix: each cofactor then reads the
  //! elements as the earlier ones left them.
  bool Inverted(NCollection_Mat4<Element_t>& theOutMx, Element_t& theDet) const
  {
    // Cofactor k (storage order) is m[p] * (m[a] * m[b] - m[c] * m[d]) - m[q] * (...) - m[r] * (...), the 2x2
    // minors of the three other rows of its column: per k, the fifteen indices p a b c d, q ..., r ....
    static const unsigned char kTerms[16][15] = {
        {5, 10, 15, 11, 14, 9, 6, 15, 7, 14, 13, 7, 10, 6, 11}, {1, 11, 14, 10, 15, 9, 3, 14, 2, 15, 13, 2, 11, 3, 10},
        {1, 6, 15, 7, 14, 5, 2, 15, 3, 14, 13, 3, 6, 2, 7},     {1, 7, 10, 6, 11, 5, 3, 10, 2, 11, 9, 2, 7, 3, 6},
        {4, 11, 14, 10, 15, 8, 7, 14, 6, 15, 12, 6, 11, 7, 10}, {0, 10, 15, 11, 14, 8, 2, 15, 3, 14, 12, 3, 10, 2, 11},
        {0, 7, 14, 6, 15, 4, 3, 14, 2, 15, 12, 2, 7, 3, 6},     {0, 6, 11, 7, 10, 4, 2, 11, 3, 10, 8, 3, 6, 2, 7},
        {4, 9, 15, 11, 13, 8, 5, 15, 7, 13, 12, 7, 9, 5, 11},   {0, 11, 13, 9, 15, 8, 3, 13, 1, 15, 12, 1, 11, 3, 9},
        {0, 5, 15, 7, 13, 4, 1, 15, 3, 13, 12, 3, 5, 1, 7},     {0, 7, 9, 5, 11, 4, 3, 9, 1, 11, 8, 1, 7, 3, 5},
        {4, 10, 13, 9, 14, 8, 6, 13, 5, 14, 12, 5, 10, 6, 9},   {0, 9, 14, 10, 13, 8, 1, 14, 2, 13, 12, 2, 9, 1, 10},
        {0, 6, 13, 5, 14, 4, 2, 13, 1, 14, 12, 1, 6, 2, 5},     {0, 5, 10, 6, 9, 4, 1, 10, 2, 9, 8, 2, 5, 1, 6}};
    Element_t* aCofactors = theOutMx.myMat;
    const Element_t* anElems = myMat;
    for (int k = 0; k < 16; ++k)
    {
      const unsigned char* t = kTerms[k];
      aCofactors[k] = anElems[t[0]] * (anElems[t[1]] * anElems[t[2]] - anElems[t[3]] * anElems[t[4]]) -
                      anElems[t[5]] * (anElems[t[6]] * anElems[t[7]] - anElems[t[8]] * anElems[t[9]]) -
                      anElems[t[10]] * (anElems[t[11]] * anElems[t[12]] - anElems[t[13]] * anElems[t[14]]);
    }

    theDet = anElems[0] * aCofactors[0] + anElems[1] * aCofactors[4] + anElems[2] * aCofactors[8] +
             anElems[3] * aCofactors[12];
    if (theDet == 0)
    {
      return false;
    }

    const Element_t aReciprocal = (Element_t)1. / theDet;
    for (int i = 0; i < 16; ++i)
    {
      aCofactors[i] *= aReciprocal;
    }
    return true;
  }

  //! As Inverted(theOutMx, theDet), without the determinant.
  bool Inverted(NCollection_Mat4<Element_t>& theOutMx) const
  {
    Element_t aDet;
    return Inverted(theOutMx, aDet);
  }

  //! The inverse; throws Standard_ConstructionError for a determinant of exactly 0.
  TKMATHLITE_CHECKED_INLINE NCollection_Mat4 Inverted() const
  {
    NCollection_Mat4 anInverse;
    if (!Inverted(anInverse))
    {
      throw Standard_ConstructionError("NCollection_Mat4::Inverted(): the determinant is 0");
    }
    return anInverse;
  }

  //! The determinant of the upper-left 3x3 block (as NCollection_Mat3::Determinant).
  Element_t DeterminantMat3() const
  {
    return (GetValue(0, 0) * GetValue(1, 1) * GetValue(2, 2) + GetValue(0, 1) * GetValue(1, 2) * GetValue(2, 0) +
            GetValue(0, 2) * GetValue(1, 0) * GetValue(2, 1)) -
           (GetValue(0, 2) * GetValue(1, 1) * GetValue(2, 0) + GetValue(0, 0) * GetValue(1, 2) * GetValue(2, 1) +
            GetValue(0, 1) * GetValue(1, 0) * GetValue(2, 2));
  }

  //! The signed cofactors, row by row, each row the generalised cross product of the three other rows.
  Standard_NODISCARD NCollection_Mat4<Element_t> Adjoint() const
  {
    NCollection_Mat4<Element_t> aCofactors;
    aCofactors.SetRow(0, crossVec4(GetRow(1), GetRow(2), GetRow(3)));
    aCofactors.SetRow(1, crossVec4(-GetRow(0), GetRow(2), GetRow(3)));
    aCofactors.SetRow(2, crossVec4(GetRow(0), GetRow(1), GetRow(3)));
    aCofactors.SetRow(3, crossVec4(-GetRow(0), GetRow(1), GetRow(2)));
    return aCofactors;
  }

  //! Sets every element from theFrom's, converted with static_cast.
  template <typename Other_t> void ConvertFrom(const NCollection_Mat4<Other_t>& theFrom)
  {
    for (int anIndex = 0; anIndex < 16; ++anIndex)
    {
      myMat[anIndex] = static_cast<Element_t>(theFrom.myMat[anIndex]);
    }
  }

  //! Same as ConvertFrom.
  template <typename Other_t> void Convert(const NCollection_Mat4<Other_t>& theFrom) { ConvertFrom(theFrom); }

  //! The sixteen elements at theData, seen as a matrix (column by column), without a copy.
  static NCollection_Mat4<Element_t>& Map(Element_t* theData)
  {
    return *reinterpret_cast<NCollection_Mat4<Element_t>*>(theData);
  }

  //! The sixteen elements at theData, seen as a matrix (column by column), without a copy.
  static const NCollection_Mat4<Element_t>& Map(const Element_t* theData)
  {
    return *reinterpret_cast<const NCollection_Mat4<Element_t>*>(theData);
  }

  //! Writes `"NCollection_Mat4": [...]`, the sixteen elements row by row as doubles; the depth is ignored.
  void DumpJson(Standard_OStream& theOStream, Standard_Integer) const
  {
    Standard_Real aValues[16];
    for (size_t aRow = 0; aRow < 4; ++aRow)
    {
      for (size_t aCol = 0; aCol < 4; ++aCol)
      {
        aValues[aRow * 4 + aCol] = static_cast<Standard_Real>(GetValue(aRow, aCol));
      }
    }
    TKMathLite_Json::DumpRealValues(theOStream, "NCollection_Mat4", aValues, 16);
  }

private:
  //! The row of cofactors of theA against theB and theC, from the six 2x2 minors of theB and theC.
  static NCollection_Vec4<Element_t> crossVec4(const NCollection_Vec4<Element_t>& theA,
                                               const NCollection_Vec4<Element_t>& theB,
                                               const NCollection_Vec4<Element_t>& theC)
  {
    const Element_t aZW = (theB.z() * theC.w()) - (theB.w() * theC.z());
    const Element_t aYW = (theB.y() * theC.w()) - (theB.w() * theC.y());
    const Element_t aYZ = (theB.y() * theC.z()) - (theB.z() * theC.y());
    const Element_t aXW = (theB.x() * theC.w()) - (theB.w() * theC.x());
    const Element_t aXZ = (theB.x() * theC.z()) - (theB.z() * theC.x());
    const Element_t aXY = (theB.x() * theC.y()) - (theB.y() * theC.x());

    NCollection_Vec4<Element_t> aRow;
    aRow.x() = -theA.y() * aZW + theA.z() * aYW - theA.w() * aYZ;
    aRow.y() = theA.x() * aZW - theA.z() * aXW + theA.w() * aXZ;
    aRow.z() = -theA.x() * aYW + theA.y() * aXW - theA.w() * aXY;
    aRow.w() = theA.x() * aYZ - theA.y() * aXZ + theA.z() * aXY;
    return aRow;
  }

private:
  Element_t myMat[16];

private:
  static const Element_t MyZeroArray[16];
  static const Element_t MyIdentityArray[16];

  // ConvertFrom reads the elements of the other instantiations.
  template <class OtherType> friend class NCollection_Mat4;
};

template <typename Element_t>
const Element_t NCollection_Mat4<Element_t>::MyZeroArray[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

template <typename Element_t>
const Element_t NCollection_Mat4<Element_t>::MyIdentityArray[] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

TKMATHLITE_NS_END

#endif
