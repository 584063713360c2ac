// TKMath-lite: gp_Mat, a 3x3 matrix of doubles for vector and matrix algebra.
#ifndef TKMathLite_gp_Mat_hxx
#define TKMathLite_gp_Mat_hxx

#include "gp.hxx"
#include "Standard_OutOfRange.hxx"
#include "Standard_OStream.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

class gp_GTrsf;
class gp_Trsf;
class gp_XYZ;

//! A 3x3 matrix; rows and columns are numbered 1..3. Entries are stored row by row.
class gp_Mat
{
public:
  DEFINE_STANDARD_ALLOC

  //! The null matrix (all nine entries +0).
  gp_Mat()
  {
    for (int aRow = 0; aRow < 3; ++aRow)
    {
      myMat[aRow][0] = 0.0;
      myMat[aRow][1] = 0.0;
      myMat[aRow][2] = 0.0;
    }
  }

  //! The matrix with the nine entries given row by row (theAij is row i, column j).
  gp_Mat(const Standard_Real theA11, const Standard_Real theA12, const Standard_Real theA13, const Standard_Real theA21,
         const Standard_Real theA22, const Standard_Real theA23, const Standard_Real theA31, const Standard_Real theA32,
         const Standard_Real theA33);

  //! The matrix whose columns 1, 2, 3 are theCol1, theCol2, theCol3.
  Standard_EXPORT gp_Mat(const gp_XYZ& theCol1, const gp_XYZ& theCol2, const gp_XYZ& theCol3);

  //! Replaces column theCol by theValue; never throws: an index other than 1 or 2 selects column 3.
  Standard_EXPORT void SetCol(const Standard_Integer theCol, const gp_XYZ& theValue);

  //! Replaces the three columns at once.
  Standard_EXPORT void SetCols(const gp_XYZ& theCol1, const gp_XYZ& theCol2, const gp_XYZ& theCol3);

  //! Makes this the skew-symmetric matrix K of theRef, so that K * v = theRef ^ v; the diagonal is +0.
  Standard_EXPORT void SetCross(const gp_XYZ& theRef);

  //! Replaces the three diagonal entries; the others are kept.
  void SetDiagonal(const Standard_Real theX1, const Standard_Real theX2, const Standard_Real theX3)
  {
    myMat[0][0] = theX1;
    myMat[1][1] = theX2;
    myMat[2][2] = theX3;
  }

  //! Makes this the symmetric outer product theRef * theRef^T (entry (i, j) = ref_i * ref_j).
  Standard_EXPORT void SetDot(const gp_XYZ& theRef);

  //! Makes this the identity matrix.
  void SetIdentity() { SetScale(1.0); }

  //! Makes this the rotation by theAng radians about theAxis (Rodrigues form); never throws:
  //! a null axis gives NaN entries.
  Standard_EXPORT void SetRotation(const gp_XYZ& theAxis, const Standard_Real theAng);

  //! Replaces row theRow by theValue; never throws: an index other than 1 or 2 selects row 3.
  Standard_EXPORT void SetRow(const Standard_Integer theRow, const gp_XYZ& theValue);

  //! Replaces the three rows at once.
  Standard_EXPORT void SetRows(const gp_XYZ& theRow1, const gp_XYZ& theRow2, const gp_XYZ& theRow3);

  //! Makes this theS times the identity (off-diagonal entries +0).
  void SetScale(const Standard_Real theS)
  {
    myMat[0][0] = theS;
    myMat[1][1] = theS;
    myMat[2][2] = theS;
    myMat[0][1] = 0.0;
    myMat[0][2] = 0.0;
    myMat[1][0] = 0.0;
    myMat[1][2] = 0.0;
    myMat[2][0] = 0.0;
    myMat[2][1] = 0.0;
  }

  //! Sets entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..3.
  //! With No_Exception, a row or column outside 1..3 means row or column 3.
  TKMATHLITE_CHECKED_INLINE void SetValue(const Standard_Integer theRow, const Standard_Integer theCol,
                                          const Standard_Real theValue)
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 3,
                                 "gp_Mat::SetValue: index outside 1..3");
    myMat[offsetOf(theRow)][offsetOf(theCol)] = theValue;
  }

  //! Column theCol as a triple; never throws: an index other than 1 or 2 gives column 3.
  Standard_EXPORT gp_XYZ Column(const Standard_Integer theCol) const;

  //! The determinant, expanded along the first row.
  Standard_Real Determinant() const
  {
    const Standard_Real aMinor1 = myMat[1][1] * myMat[2][2] - myMat[2][1] * myMat[1][2];
    const Standard_Real aMinor2 = myMat[1][0] * myMat[2][2] - myMat[2][0] * myMat[1][2];
    const Standard_Real aMinor3 = myMat[1][0] * myMat[2][1] - myMat[2][0] * myMat[1][1];
    return myMat[0][0] * aMinor1 - myMat[0][1] * aMinor2 + myMat[0][2] * aMinor3;
  }

  //! The diagonal (M11, M22, M33) as a triple.
  Standard_EXPORT gp_XYZ Diagonal() const;

  //! Row theRow as a triple; never throws: an index other than 1 or 2 gives row 3.
  Standard_EXPORT gp_XYZ Row(const Standard_Integer theRow) const;

  //! Entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..3.
  //! With No_Exception, a row or column outside 1..3 means row or column 3.
  TKMATHLITE_CHECKED_INLINE const Standard_Real& Value(const Standard_Integer theRow,
                                                       const Standard_Integer theCol) const
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 3,
                                 "gp_Mat::Value: index outside 1..3");
    return myMat[offsetOf(theRow)][offsetOf(theCol)];
  }

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE const Standard_Real& operator()(const Standard_Integer theRow,
                                                            const Standard_Integer theCol) const
  {
    return Value(theRow, theCol);
  }

  //! Writable entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..3.
  //! With No_Exception, a row or column outside 1..3 means row or column 3.
  TKMATHLITE_CHECKED_INLINE Standard_Real& ChangeValue(const Standard_Integer theRow, const Standard_Integer theCol)
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 3 || theCol < 1 || theCol > 3,
                                 "gp_Mat::ChangeValue: index outside 1..3");
    return myMat[offsetOf(theRow)][offsetOf(theCol)];
  }

  //! Same as ChangeValue.
  TKMATHLITE_CHECKED_INLINE Standard_Real& operator()(const Standard_Integer theRow, const Standard_Integer theCol)
  {
    return ChangeValue(theRow, theCol);
  }

  //! True when |Determinant()| <= gp::Resolution() (nearly exactly zero); false for a NaN determinant.
  Standard_Boolean IsSingular() const
  {
    Standard_Real aDet = Determinant();
    if (aDet < 0)
    {
      aDet = -aDet;
    }
    return aDet <= gp::Resolution();
  }

  //! Adds theOther entry by entry.
  void Add(const gp_Mat& theOther);

  void operator+=(const gp_Mat& theOther) { Add(theOther); }

  //! The entrywise sum of this and theOther.
  Standard_NODISCARD gp_Mat Added(const gp_Mat& theOther) const;

  Standard_NODISCARD gp_Mat operator+(const gp_Mat& theOther) const { return Added(theOther); }

  //! Multiplies every entry by 1 / theScalar; throws Standard_ConstructionError when
  //! |theScalar| <= gp::Resolution().
  void Divide(const Standard_Real theScalar);

  TKMATHLITE_CHECKED_INLINE void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! A copy with every entry multiplied by 1 / theScalar; throws as Divide.
  Standard_NODISCARD gp_Mat Divided(const Standard_Real theScalar) const;

  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Mat operator/(const Standard_Real theScalar) const
  {
    return Divided(theScalar);
  }

  //! Replaces this by its inverse (adjugate over determinant); never throws: a singular
  //! matrix gives inf and NaN entries.
  Standard_EXPORT void Invert();

  //! The inverse, computed as Invert does; never throws.
  Standard_NODISCARD Standard_EXPORT gp_Mat Inverted() const;

  //! The product this * theOther.
  Standard_NODISCARD gp_Mat Multiplied(const gp_Mat& theOther) const
  {
    gp_Mat aProduct = *this;
    aProduct.Multiply(theOther);
    return aProduct;
  }

  Standard_NODISCARD gp_Mat operator*(const gp_Mat& theOther) const { return Multiplied(theOther); }

  //! Replaces this by this * theOther.
  void Multiply(const gp_Mat& theOther);

  void operator*=(const gp_Mat& theOther) { Multiply(theOther); }

  //! Replaces this by theOther * this.
  void PreMultiply(const gp_Mat& theOther);

  //! A copy with every entry multiplied by theScalar.
  Standard_NODISCARD gp_Mat Multiplied(const Standard_Real theScalar) const;

  Standard_NODISCARD gp_Mat operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! Multiplies every entry by theScalar.
  void Multiply(const Standard_Real theScalar);

  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! Raises this to the integer power N by repeated squaring; 0 gives the identity, a negative
  //! power inverts first (never throws: a singular matrix gives inf and NaN entries).
  Standard_EXPORT void Power(const Standard_Integer N);

  //! A copy raised to the power theN, as Power does.
  Standard_NODISCARD gp_Mat Powered(const Standard_Integer theN) const
  {
    gp_Mat aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Subtracts theOther entry by entry.
  void Subtract(const gp_Mat& theOther);

  void operator-=(const gp_Mat& theOther) { Subtract(theOther); }

  //! The entrywise difference this - theOther.
  Standard_NODISCARD gp_Mat Subtracted(const gp_Mat& theOther) const;

  Standard_NODISCARD gp_Mat operator-(const gp_Mat& theOther) const { return Subtracted(theOther); }

  //! Swaps entry (i, j) with entry (j, i).
  void Transpose();

  //! The transposed copy.
  Standard_NODISCARD gp_Mat Transposed() const
  {
    gp_Mat aResult = *this;
    aResult.Transpose();
    return aResult;
  }

  //! Writes the record "gp_Mat": [M11, M12, ..., M33] (row by row) with the stream's own number
  //! format, preceded by ", " when the stream already holds unread text; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  // These classes read and write the entries directly.
  friend class gp_GTrsf;
  friend class gp_Trsf;
  friend class gp_XYZ;

private:
  //! Array offset of row or column theIndex: theIndex - 1 for 1..3, else 2, so that an accessor whose range
  //! check is compiled out never leaves the matrix. Behind the check, it folds to theIndex - 1.
  static Standard_Integer offsetOf(const Standard_Integer theIndex)
  {
    return static_cast<unsigned int>(theIndex) - 1u < 3u ? theIndex - 1 : 2;
  }

  Standard_Real myMat[3][3];
};

inline gp_Mat::gp_Mat(const Standard_Real theA11, const Standard_Real theA12, const Standard_Real theA13,
                      const Standard_Real theA21, const Standard_Real theA22, const Standard_Real theA23,
                      const Standard_Real theA31, const Standard_Real theA32, const Standard_Real theA33)
    : myMat{{theA11, theA12, theA13}, {theA21, theA22, theA23}, {theA31, theA32, theA33}}
{
}

inline void gp_Mat::Add(const gp_Mat& theOther)
{
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] += theOther.myMat[aRow][aCol];
    }
  }
}

inline gp_Mat gp_Mat::Added(const gp_Mat& theOther) const
{
  gp_Mat aSum;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aSum.myMat[aRow][aCol] = myMat[aRow][aCol] + theOther.myMat[aRow][aCol];
    }
  }
  return aSum;
}

TKMATHLITE_CHECKED_INLINE void gp_Mat::Divide(const Standard_Real theScalar)
{
  Standard_Real aMagnitude = theScalar;
  if (aMagnitude < 0)
  {
    aMagnitude = -aMagnitude;
  }
  Standard_ConstructionError_Raise_if(aMagnitude <= gp::Resolution(), "gp_Mat::Divide: null divisor");
  const Standard_Real aFactor = 1.0 / theScalar;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] *= aFactor;
    }
  }
}

TKMATHLITE_CHECKED_INLINE gp_Mat gp_Mat::Divided(const Standard_Real theScalar) const
{
  Standard_Real aMagnitude = theScalar;
  if (aMagnitude < 0)
  {
    aMagnitude = -aMagnitude;
  }
  Standard_ConstructionError_Raise_if(aMagnitude <= gp::Resolution(), "gp_Mat::Divided: null divisor");
  gp_Mat aQuotient;
  const Standard_Real aFactor = 1.0 / theScalar;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aQuotient.myMat[aRow][aCol] = myMat[aRow][aCol] * aFactor;
    }
  }
  return aQuotient;
}

inline void gp_Mat::Multiply(const gp_Mat& theOther)
{
  Standard_Real aProd[3][3];
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aProd[aRow][aCol] = myMat[aRow][0] * theOther.myMat[0][aCol] + myMat[aRow][1] * theOther.myMat[1][aCol] +
                          myMat[aRow][2] * theOther.myMat[2][aCol];
    }
  }
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] = aProd[aRow][aCol];
    }
  }
}

inline void gp_Mat::PreMultiply(const gp_Mat& theOther)
{
  Standard_Real aProd[3][3];
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aProd[aRow][aCol] = theOther.myMat[aRow][0] * myMat[0][aCol] + theOther.myMat[aRow][1] * myMat[1][aCol] +
                          theOther.myMat[aRow][2] * myMat[2][aCol];
    }
  }
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] = aProd[aRow][aCol];
    }
  }
}

inline gp_Mat gp_Mat::Multiplied(const Standard_Real theScalar) const
{
  gp_Mat aScaled;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aScaled.myMat[aRow][aCol] = theScalar * myMat[aRow][aCol];
    }
  }
  return aScaled;
}

inline void gp_Mat::Multiply(const Standard_Real theScalar)
{
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] *= theScalar;
    }
  }
}

inline void gp_Mat::Subtract(const gp_Mat& theOther)
{
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] -= theOther.myMat[aRow][aCol];
    }
  }
}

inline gp_Mat gp_Mat::Subtracted(const gp_Mat& theOther) const
{
  gp_Mat aDiff;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aDiff.myMat[aRow][aCol] = myMat[aRow][aCol] - theOther.myMat[aRow][aCol];
    }
  }
  return aDiff;
}

inline void gp_Mat::Transpose()
{
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = aRow + 1; aCol < 3; ++aCol)
    {
      const Standard_Real aSwap = myMat[aRow][aCol];
      myMat[aRow][aCol] = myMat[aCol][aRow];
      myMat[aCol][aRow] = aSwap;
    }
  }
}

//! theScalar times every entry of theMat3D.
inline gp_Mat operator*(const Standard_Real theScalar, const gp_Mat& theMat3D)
{
  return theMat3D.Multiplied(theScalar);
}

TKMATHLITE_NS_END

#endif
