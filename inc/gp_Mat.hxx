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
    // One chained assignment, as OCCT's inline body (the user's compiler sees the same statements).
    myMat[0][0] = myMat[0][1] = myMat[0][2] = myMat[1][0] = myMat[1][1] = myMat[1][2] = myMat[2][0] = myMat[2][1] =
        myMat[2][2] = 0.0;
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
    // One expression, as OCCT's inline body: a compiler that fuses a*b + c only within an expression fuses alike.
    return myMat[0][0] * (myMat[1][1] * myMat[2][2] - myMat[2][1] * myMat[1][2]) -
           myMat[0][1] * (myMat[1][0] * myMat[2][2] - myMat[2][0] * myMat[1][2]) +
           myMat[0][2] * (myMat[1][0] * myMat[2][1] - myMat[2][0] * myMat[1][1]);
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
{
  // Assigned in the body, row by row, as OCCT's inline constructor does (same statements for the user's compiler).
  myMat[0][0] = theA11;
  myMat[0][1] = theA12;
  myMat[0][2] = theA13;
  myMat[1][0] = theA21;
  myMat[1][1] = theA22;
  myMat[1][2] = theA23;
  myMat[2][0] = theA31;
  myMat[2][1] = theA32;
  myMat[2][2] = theA33;
}

// The entrywise members below are written out entry by entry, row by row, and the products term by term, in the
// order of OCCT's inline bodies: where a compiler fuses a*b + c (FMA targets), it then fuses them alike.
inline void gp_Mat::Add(const gp_Mat& theOther)
{
  myMat[0][0] += theOther.myMat[0][0];
  myMat[0][1] += theOther.myMat[0][1];
  myMat[0][2] += theOther.myMat[0][2];
  myMat[1][0] += theOther.myMat[1][0];
  myMat[1][1] += theOther.myMat[1][1];
  myMat[1][2] += theOther.myMat[1][2];
  myMat[2][0] += theOther.myMat[2][0];
  myMat[2][1] += theOther.myMat[2][1];
  myMat[2][2] += theOther.myMat[2][2];
}

inline gp_Mat gp_Mat::Added(const gp_Mat& theOther) const
{
  gp_Mat aSum;
  aSum.myMat[0][0] = myMat[0][0] + theOther.myMat[0][0];
  aSum.myMat[0][1] = myMat[0][1] + theOther.myMat[0][1];
  aSum.myMat[0][2] = myMat[0][2] + theOther.myMat[0][2];
  aSum.myMat[1][0] = myMat[1][0] + theOther.myMat[1][0];
  aSum.myMat[1][1] = myMat[1][1] + theOther.myMat[1][1];
  aSum.myMat[1][2] = myMat[1][2] + theOther.myMat[1][2];
  aSum.myMat[2][0] = myMat[2][0] + theOther.myMat[2][0];
  aSum.myMat[2][1] = myMat[2][1] + theOther.myMat[2][1];
  aSum.myMat[2][2] = myMat[2][2] + theOther.myMat[2][2];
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
  myMat[0][0] *= aFactor;
  myMat[0][1] *= aFactor;
  myMat[0][2] *= aFactor;
  myMat[1][0] *= aFactor;
  myMat[1][1] *= aFactor;
  myMat[1][2] *= aFactor;
  myMat[2][0] *= aFactor;
  myMat[2][1] *= aFactor;
  myMat[2][2] *= aFactor;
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
  aQuotient.myMat[0][0] = myMat[0][0] * aFactor;
  aQuotient.myMat[0][1] = myMat[0][1] * aFactor;
  aQuotient.myMat[0][2] = myMat[0][2] * aFactor;
  aQuotient.myMat[1][0] = myMat[1][0] * aFactor;
  aQuotient.myMat[1][1] = myMat[1][1] * aFactor;
  aQuotient.myMat[1][2] = myMat[1][2] * aFactor;
  aQuotient.myMat[2][0] = myMat[2][0] * aFactor;
  aQuotient.myMat[2][1] = myMat[2][1] * aFactor;
  aQuotient.myMat[2][2] = myMat[2][2] * aFactor;
  return aQuotient;
}

inline void gp_Mat::Multiply(const gp_Mat& theOther)
{
  // Every entry of the product is computed before the first one is stored (theOther may be this matrix).
  const Standard_Real(&aL)[3][3] = myMat;
  const Standard_Real(&aR)[3][3] = theOther.myMat;
  const Standard_Real aP00 = aL[0][0] * aR[0][0] + aL[0][1] * aR[1][0] + aL[0][2] * aR[2][0];
  const Standard_Real aP01 = aL[0][0] * aR[0][1] + aL[0][1] * aR[1][1] + aL[0][2] * aR[2][1];
  const Standard_Real aP02 = aL[0][0] * aR[0][2] + aL[0][1] * aR[1][2] + aL[0][2] * aR[2][2];
  const Standard_Real aP10 = aL[1][0] * aR[0][0] + aL[1][1] * aR[1][0] + aL[1][2] * aR[2][0];
  const Standard_Real aP11 = aL[1][0] * aR[0][1] + aL[1][1] * aR[1][1] + aL[1][2] * aR[2][1];
  const Standard_Real aP12 = aL[1][0] * aR[0][2] + aL[1][1] * aR[1][2] + aL[1][2] * aR[2][2];
  const Standard_Real aP20 = aL[2][0] * aR[0][0] + aL[2][1] * aR[1][0] + aL[2][2] * aR[2][0];
  const Standard_Real aP21 = aL[2][0] * aR[0][1] + aL[2][1] * aR[1][1] + aL[2][2] * aR[2][1];
  const Standard_Real aP22 = aL[2][0] * aR[0][2] + aL[2][1] * aR[1][2] + aL[2][2] * aR[2][2];
  myMat[0][0] = aP00;
  myMat[0][1] = aP01;
  myMat[0][2] = aP02;
  myMat[1][0] = aP10;
  myMat[1][1] = aP11;
  myMat[1][2] = aP12;
  myMat[2][0] = aP20;
  myMat[2][1] = aP21;
  myMat[2][2] = aP22;
}

inline void gp_Mat::PreMultiply(const gp_Mat& theOther)
{
  // As Multiply, with theOther on the left.
  const Standard_Real(&aL)[3][3] = theOther.myMat;
  const Standard_Real(&aR)[3][3] = myMat;
  const Standard_Real aP00 = aL[0][0] * aR[0][0] + aL[0][1] * aR[1][0] + aL[0][2] * aR[2][0];
  const Standard_Real aP01 = aL[0][0] * aR[0][1] + aL[0][1] * aR[1][1] + aL[0][2] * aR[2][1];
  const Standard_Real aP02 = aL[0][0] * aR[0][2] + aL[0][1] * aR[1][2] + aL[0][2] * aR[2][2];
  const Standard_Real aP10 = aL[1][0] * aR[0][0] + aL[1][1] * aR[1][0] + aL[1][2] * aR[2][0];
  const Standard_Real aP11 = aL[1][0] * aR[0][1] + aL[1][1] * aR[1][1] + aL[1][2] * aR[2][1];
  const Standard_Real aP12 = aL[1][0] * aR[0][2] + aL[1][1] * aR[1][2] + aL[1][2] * aR[2][2];
  const Standard_Real aP20 = aL[2][0] * aR[0][0] + aL[2][1] * aR[1][0] + aL[2][2] * aR[2][0];
  const Standard_Real aP21 = aL[2][0] * aR[0][1] + aL[2][1] * aR[1][1] + aL[2][2] * aR[2][1];
  const Standard_Real aP22 = aL[2][0] * aR[0][2] + aL[2][1] * aR[1][2] + aL[2][2] * aR[2][2];
  myMat[0][0] = aP00;
  myMat[0][1] = aP01;
  myMat[0][2] = aP02;
  myMat[1][0] = aP10;
  myMat[1][1] = aP11;
  myMat[1][2] = aP12;
  myMat[2][0] = aP20;
  myMat[2][1] = aP21;
  myMat[2][2] = aP22;
}

inline gp_Mat gp_Mat::Multiplied(const Standard_Real theScalar) const
{
  gp_Mat aScaled;
  aScaled.myMat[0][0] = theScalar * myMat[0][0];
  aScaled.myMat[0][1] = theScalar * myMat[0][1];
  aScaled.myMat[0][2] = theScalar * myMat[0][2];
  aScaled.myMat[1][0] = theScalar * myMat[1][0];
  aScaled.myMat[1][1] = theScalar * myMat[1][1];
  aScaled.myMat[1][2] = theScalar * myMat[1][2];
  aScaled.myMat[2][0] = theScalar * myMat[2][0];
  aScaled.myMat[2][1] = theScalar * myMat[2][1];
  aScaled.myMat[2][2] = theScalar * myMat[2][2];
  return aScaled;
}

inline void gp_Mat::Multiply(const Standard_Real theScalar)
{
  myMat[0][0] *= theScalar;
  myMat[0][1] *= theScalar;
  myMat[0][2] *= theScalar;
  myMat[1][0] *= theScalar;
  myMat[1][1] *= theScalar;
  myMat[1][2] *= theScalar;
  myMat[2][0] *= theScalar;
  myMat[2][1] *= theScalar;
  myMat[2][2] *= theScalar;
}

inline void gp_Mat::Subtract(const gp_Mat& theOther)
{
  myMat[0][0] -= theOther.myMat[0][0];
  myMat[0][1] -= theOther.myMat[0][1];
  myMat[0][2] -= theOther.myMat[0][2];
  myMat[1][0] -= theOther.myMat[1][0];
  myMat[1][1] -= theOther.myMat[1][1];
  myMat[1][2] -= theOther.myMat[1][2];
  myMat[2][0] -= theOther.myMat[2][0];
  myMat[2][1] -= theOther.myMat[2][1];
  myMat[2][2] -= theOther.myMat[2][2];
}

inline gp_Mat gp_Mat::Subtracted(const gp_Mat& theOther) const
{
  gp_Mat aDiff;
  aDiff.myMat[0][0] = myMat[0][0] - theOther.myMat[0][0];
  aDiff.myMat[0][1] = myMat[0][1] - theOther.myMat[0][1];
  aDiff.myMat[0][2] = myMat[0][2] - theOther.myMat[0][2];
  aDiff.myMat[1][0] = myMat[1][0] - theOther.myMat[1][0];
  aDiff.myMat[1][1] = myMat[1][1] - theOther.myMat[1][1];
  aDiff.myMat[1][2] = myMat[1][2] - theOther.myMat[1][2];
  aDiff.myMat[2][0] = myMat[2][0] - theOther.myMat[2][0];
  aDiff.myMat[2][1] = myMat[2][1] - theOther.myMat[2][1];
  aDiff.myMat[2][2] = myMat[2][2] - theOther.myMat[2][2];
  return aDiff;
}

inline void gp_Mat::Transpose()
{
  Standard_Real aSwap = myMat[0][1];
  myMat[0][1] = myMat[1][0];
  myMat[1][0] = aSwap;
  aSwap = myMat[0][2];
  myMat[0][2] = myMat[2][0];
  myMat[2][0] = aSwap;
  aSwap = myMat[1][2];
  myMat[1][2] = myMat[2][1];
  myMat[2][1] = aSwap;
}

//! theScalar times every entry of theMat3D.
inline gp_Mat operator*(const Standard_Real theScalar, const gp_Mat& theMat3D)
{
  return theMat3D.Multiplied(theScalar);
}

TKMATHLITE_NS_END

#endif
