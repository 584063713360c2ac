// TKMath-lite: gp_Mat2d, a 2x2 matrix of doubles for plane vector and matrix algebra.
#ifndef TKMathLite_gp_Mat2d_hxx
#define TKMathLite_gp_Mat2d_hxx

#include "gp.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf2d;
class gp_GTrsf2d;
class gp_XY;

//! A 2x2 matrix; rows and columns are numbered 1..2. Entries are stored row by row.
class gp_Mat2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The null matrix (all four entries +0).
  gp_Mat2d() { myMat[0][0] = myMat[0][1] = myMat[1][0] = myMat[1][1] = 0.0; }

  //! The matrix whose columns 1 and 2 are theCol1 and theCol2.
  Standard_EXPORT gp_Mat2d(const gp_XY& theCol1, const gp_XY& theCol2);

  //! Replaces column theCol by theValue; never throws: any index other than 1 selects column 2.
  Standard_EXPORT void SetCol(const Standard_Integer theCol, const gp_XY& theValue);

  //! Replaces both columns at once.
  Standard_EXPORT void SetCols(const gp_XY& theCol1, const gp_XY& theCol2);

  //! Replaces the two diagonal entries; the others are kept.
  void SetDiagonal(const Standard_Real theX1, const Standard_Real theX2)
  {
    myMat[0][0] = theX1;
    myMat[1][1] = theX2;
  }

  //! Makes this the identity matrix.
  void SetIdentity()
  {
    myMat[0][0] = myMat[1][1] = 1.0;
    myMat[0][1] = myMat[1][0] = 0.0;
  }

  //! Makes this the rotation by theAng radians (counter-clockwise): rows (cos, -sin), (sin, cos).
  void SetRotation(const Standard_Real theAng);

  //! Replaces row theRow by theValue; never throws: any index other than 1 selects row 2.
  Standard_EXPORT void SetRow(const Standard_Integer theRow, const gp_XY& theValue);

  //! Replaces both rows at once.
  Standard_EXPORT void SetRows(const gp_XY& theRow1, const gp_XY& theRow2);

  //! Makes this theS times the identity (off-diagonal entries +0).
  void SetScale(const Standard_Real theS)
  {
    myMat[0][0] = myMat[1][1] = theS;
    myMat[0][1] = myMat[1][0] = 0.0;
  }

  //! Sets entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..2.
  //! With No_Exception, a row or column outside 1..2 means row or column 2.
  TKMATHLITE_CHECKED_INLINE void SetValue(const Standard_Integer theRow, const Standard_Integer theCol,
                                          const Standard_Real theValue)
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 2,
                                 "gp_Mat2d::SetValue: index outside 1..2");
    myMat[offsetOf(theRow)][offsetOf(theCol)] = theValue;
  }

  //! Column theCol as a pair; never throws: any index other than 1 gives column 2.
  Standard_EXPORT gp_XY Column(const Standard_Integer theCol) const;

  //! The determinant M11 * M22 - M21 * M12.
  Standard_Real Determinant() const { return myMat[0][0] * myMat[1][1] - myMat[1][0] * myMat[0][1]; }

  //! The diagonal (M11, M22) as a pair.
  Standard_EXPORT gp_XY Diagonal() const;

  //! Row theRow as a pair; never throws: any index other than 1 gives row 2.
  Standard_EXPORT gp_XY Row(const Standard_Integer theRow) const;

  //! Entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..2.
  //! With No_Exception, a row or column outside 1..2 means row or column 2.
  TKMATHLITE_CHECKED_INLINE const Standard_Real& Value(const Standard_Integer theRow,
                                                       const Standard_Integer theCol) const
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 2,
                                 "gp_Mat2d::Value: index outside 1..2");
    return myMat[offsetOf(theRow)][offsetOf(theCol)];
  }

  //! Same as Value.
  TKMATHLITE_CHECKED_INLINE const Standard_Real& operator()(const Standard_Integer theRow,
                                                            const Standard_Integer theCol) const
  {
    return Value(theRow, theCol);
  }

  //! Writable entry (theRow, theCol); throws Standard_OutOfRange for an index outside 1..2.
  //! With No_Exception, a row or column outside 1..2 means row or column 2.
  TKMATHLITE_CHECKED_INLINE Standard_Real& ChangeValue(const Standard_Integer theRow, const Standard_Integer theCol)
  {
    Standard_OutOfRange_Raise_if(theRow < 1 || theRow > 2 || theCol < 1 || theCol > 2,
                                 "gp_Mat2d::ChangeValue: index outside 1..2");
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
  void Add(const gp_Mat2d& theOther);

  void operator+=(const gp_Mat2d& theOther) { Add(theOther); }

  //! The entrywise sum of this and theOther.
  Standard_NODISCARD gp_Mat2d Added(const gp_Mat2d& theOther) const;

  Standard_NODISCARD gp_Mat2d operator+(const gp_Mat2d& theOther) const { return Added(theOther); }

  //! Divides every entry by theScalar; no check (0 gives inf or NaN entries).
  void Divide(const Standard_Real theScalar);

  void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! A copy with every entry divided by theScalar; no check.
  Standard_NODISCARD gp_Mat2d Divided(const Standard_Real theScalar) const;

  Standard_NODISCARD gp_Mat2d operator/(const Standard_Real theScalar) const { return Divided(theScalar); }

  //! Replaces this by its inverse (adjugate times 1 / det); never throws: a singular matrix gives
  //! inf and NaN entries.
  Standard_EXPORT void Invert();

  //! The inverse, computed as Invert does; never throws.
  Standard_NODISCARD gp_Mat2d Inverted() const
  {
    gp_Mat2d anInverse = *this;
    anInverse.Invert();
    return anInverse;
  }

  //! The product this * theOther.
  Standard_NODISCARD gp_Mat2d Multiplied(const gp_Mat2d& theOther) const
  {
    gp_Mat2d aProduct = *this;
    aProduct.Multiply(theOther);
    return aProduct;
  }

  Standard_NODISCARD gp_Mat2d operator*(const gp_Mat2d& theOther) const { return Multiplied(theOther); }

  //! Replaces this by this * theOther. With theOther this very matrix, the second column is formed
  //! from the already-updated first row, so the result differs from the square in M22.
  void Multiply(const gp_Mat2d& theOther);

  //! Replaces this by theOther * this (same caveat when theOther is this matrix).
  void PreMultiply(const gp_Mat2d& theOther);

  //! A copy with every entry multiplied by theScalar.
  Standard_NODISCARD gp_Mat2d Multiplied(const Standard_Real theScalar) const;

  Standard_NODISCARD gp_Mat2d operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! Multiplies every entry by theScalar.
  void Multiply(const Standard_Real theScalar);

  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! Raises this to the integer power theN by repeated squaring; 0 gives the identity, a negative
  //! power inverts first (never throws: a singular matrix gives inf and NaN entries).
  Standard_EXPORT void Power(const Standard_Integer theN);

  //! A copy raised to the power theN, as Power does.
  Standard_NODISCARD gp_Mat2d Powered(const Standard_Integer theN) const
  {
    gp_Mat2d aResult = *this;
    aResult.Power(theN);
    return aResult;
  }

  //! Subtracts theOther entry by entry.
  void Subtract(const gp_Mat2d& theOther);

  void operator-=(const gp_Mat2d& theOther) { Subtract(theOther); }

  //! The entrywise difference this - theOther.
  Standard_NODISCARD gp_Mat2d Subtracted(const gp_Mat2d& theOther) const;

  Standard_NODISCARD gp_Mat2d operator-(const gp_Mat2d& theOther) const { return Subtracted(theOther); }

  //! Swaps M12 and M21.
  void Transpose();

  //! The transposed copy.
  Standard_NODISCARD gp_Mat2d Transposed() const;

  // These classes read and write the entries directly.
  friend class gp_Trsf2d;
  friend class gp_GTrsf2d;
  friend class gp_XY;

private:
  //! Array offset of row or column theIndex: theIndex - 1 for 1..2, else 1, so that an accessor whose range
  //! check is compiled out never leaves the matrix. Behind the check, it folds to theIndex - 1.
  static Standard_Integer offsetOf(const Standard_Integer theIndex)
  {
    return static_cast<unsigned int>(theIndex) - 1u < 2u ? theIndex - 1 : 1;
  }

  Standard_Real myMat[2][2];
};

inline void gp_Mat2d::SetRotation(const Standard_Real theAng)
{
  const Standard_Real aSin = __builtin_sin(theAng);
  const Standard_Real aCos = __builtin_cos(theAng);
  myMat[0][0] = myMat[1][1] = aCos;
  myMat[0][1] = -aSin;
  myMat[1][0] = aSin;
}

inline void gp_Mat2d::Add(const gp_Mat2d& theOther)
{
  myMat[0][0] += theOther.myMat[0][0];
  myMat[0][1] += theOther.myMat[0][1];
  myMat[1][0] += theOther.myMat[1][0];
  myMat[1][1] += theOther.myMat[1][1];
}

inline gp_Mat2d gp_Mat2d::Added(const gp_Mat2d& theOther) const
{
  gp_Mat2d aSum;
  aSum.myMat[0][0] = myMat[0][0] + theOther.myMat[0][0];
  aSum.myMat[0][1] = myMat[0][1] + theOther.myMat[0][1];
  aSum.myMat[1][0] = myMat[1][0] + theOther.myMat[1][0];
  aSum.myMat[1][1] = myMat[1][1] + theOther.myMat[1][1];
  return aSum;
}

inline void gp_Mat2d::Divide(const Standard_Real theScalar)
{
  myMat[0][0] /= theScalar;
  myMat[0][1] /= theScalar;
  myMat[1][0] /= theScalar;
  myMat[1][1] /= theScalar;
}

inline gp_Mat2d gp_Mat2d::Divided(const Standard_Real theScalar) const
{
  gp_Mat2d aQuotient;
  aQuotient.myMat[0][0] = myMat[0][0] / theScalar;
  aQuotient.myMat[0][1] = myMat[0][1] / theScalar;
  aQuotient.myMat[1][0] = myMat[1][0] / theScalar;
  aQuotient.myMat[1][1] = myMat[1][1] / theScalar;
  return aQuotient;
}

inline void gp_Mat2d::Multiply(const gp_Mat2d& theOther)
{
  // The first column is kept aside; the second is stored at once, so an alias sees the new M12.
  const Standard_Real aNew11 = myMat[0][0] * theOther.myMat[0][0] + myMat[0][1] * theOther.myMat[1][0];
  const Standard_Real aNew21 = myMat[1][0] * theOther.myMat[0][0] + myMat[1][1] * theOther.myMat[1][0];
  myMat[0][1] = myMat[0][0] * theOther.myMat[0][1] + myMat[0][1] * theOther.myMat[1][1];
  myMat[1][1] = myMat[1][0] * theOther.myMat[0][1] + myMat[1][1] * theOther.myMat[1][1];
  myMat[0][0] = aNew11;
  myMat[1][0] = aNew21;
}

inline void gp_Mat2d::PreMultiply(const gp_Mat2d& theOther)
{
  // Column by column; M21 and M22 are stored at once, so an alias sees the new M21.
  const Standard_Real aNew11 = theOther.myMat[0][0] * myMat[0][0] + theOther.myMat[0][1] * myMat[1][0];
  myMat[1][0] = theOther.myMat[1][0] * myMat[0][0] + theOther.myMat[1][1] * myMat[1][0];
  const Standard_Real aNew12 = theOther.myMat[0][0] * myMat[0][1] + theOther.myMat[0][1] * myMat[1][1];
  myMat[1][1] = theOther.myMat[1][0] * myMat[0][1] + theOther.myMat[1][1] * myMat[1][1];
  myMat[0][0] = aNew11;
  myMat[0][1] = aNew12;
}

inline gp_Mat2d gp_Mat2d::Multiplied(const Standard_Real theScalar) const
{
  gp_Mat2d aScaled;
  aScaled.myMat[0][0] = myMat[0][0] * theScalar;
  aScaled.myMat[0][1] = myMat[0][1] * theScalar;
  aScaled.myMat[1][0] = myMat[1][0] * theScalar;
  aScaled.myMat[1][1] = myMat[1][1] * theScalar;
  return aScaled;
}

inline void gp_Mat2d::Multiply(const Standard_Real theScalar)
{
  myMat[0][0] *= theScalar;
  myMat[0][1] *= theScalar;
  myMat[1][0] *= theScalar;
  myMat[1][1] *= theScalar;
}

inline void gp_Mat2d::Subtract(const gp_Mat2d& theOther)
{
  myMat[0][0] -= theOther.myMat[0][0];
  myMat[0][1] -= theOther.myMat[0][1];
  myMat[1][0] -= theOther.myMat[1][0];
  myMat[1][1] -= theOther.myMat[1][1];
}

inline gp_Mat2d gp_Mat2d::Subtracted(const gp_Mat2d& theOther) const
{
  gp_Mat2d aDiff;
  aDiff.myMat[0][0] = myMat[0][0] - theOther.myMat[0][0];
  aDiff.myMat[0][1] = myMat[0][1] - theOther.myMat[0][1];
  aDiff.myMat[1][0] = myMat[1][0] - theOther.myMat[1][0];
  aDiff.myMat[1][1] = myMat[1][1] - theOther.myMat[1][1];
  return aDiff;
}

inline void gp_Mat2d::Transpose()
{
  const Standard_Real aSwap = myMat[0][1];
  myMat[0][1] = myMat[1][0];
  myMat[1][0] = aSwap;
}

inline gp_Mat2d gp_Mat2d::Transposed() const
{
  gp_Mat2d aResult;
  aResult.myMat[0][0] = myMat[0][0];
  aResult.myMat[0][1] = myMat[1][0];
  aResult.myMat[1][0] = myMat[0][1];
  aResult.myMat[1][1] = myMat[1][1];
  return aResult;
}

//! theScalar times every entry of theMat2D.
inline gp_Mat2d operator*(const Standard_Real theScalar, const gp_Mat2d& theMat2D)
{
  return theMat2D.Multiplied(theScalar);
}

TKMATHLITE_NS_END

#endif
