// TKMath-lite: gp_XY, a pair of doubles (X, Y) for plane coordinate algebra.
#ifndef TKMathLite_gp_XY_hxx
#define TKMathLite_gp_XY_hxx

#include "gp.hxx"
#include "gp_Mat2d.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

//! Two Cartesian coordinates with the usual vector operations; no invariant is kept.
class gp_XY
{
public:
  DEFINE_STANDARD_ALLOC

  //! The pair (0, 0).
  gp_XY() : x(0.), y(0.) {}

  //! The pair (theX, theY).
  gp_XY(const Standard_Real theX, const Standard_Real theY) : x(theX), y(theY) {}

  //! Replaces coordinate theIndex (1 = X, 2 = Y); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..2 replaces Y.
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 2, "gp_XY::SetCoord: index outside 1..2");
    (&x)[offsetOf(theIndex)] = theXi;
  }

  //! Replaces both coordinates.
  void SetCoord(const Standard_Real theX, const Standard_Real theY)
  {
    x = theX;
    y = theY;
  }

  void SetX(const Standard_Real theX) { x = theX; }
  void SetY(const Standard_Real theY) { y = theY; }

  //! Coordinate theIndex (1 = X, 2 = Y); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..2 reads Y.
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 2, "gp_XY::Coord: index outside 1..2");
    return (&x)[offsetOf(theIndex)];
  }

  //! Writable coordinate theIndex (1 = X, 2 = Y); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..2 gives Y.
  TKMATHLITE_CHECKED_INLINE Standard_Real& ChangeCoord(const Standard_Integer theIndex)
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 2, "gp_XY::ChangeCoord: index outside 1..2");
    return (&x)[offsetOf(theIndex)];
  }

  //! Copies both coordinates out.
  void Coord(Standard_Real& theX, Standard_Real& theY) const
  {
    theX = x;
    theY = y;
  }

  Standard_Real X() const { return x; }
  Standard_Real Y() const { return y; }

  //! The Euclidean length sqrt(X*X + Y*Y), no scaling (overflows to inf beyond ~1e154).
  Standard_Real Modulus() const { return __builtin_sqrt(x * x + y * y); }

  //! X*X + Y*Y.
  Standard_Real SquareModulus() const { return x * x + y * y; }

  //! True when both coordinates differ from theOther's by at most theTolerance (inclusive);
  //! a NaN difference or a NaN tolerance never makes it false.
  Standard_EXPORT Standard_Boolean IsEqual(const gp_XY& theOther, const Standard_Real theTolerance) const;

  //! Adds theOther coordinate by coordinate.
  void Add(const gp_XY& theOther)
  {
    x += theOther.x;
    y += theOther.y;
  }

  void operator+=(const gp_XY& theOther) { Add(theOther); }

  //! The sum this + theOther.
  Standard_NODISCARD gp_XY Added(const gp_XY& theOther) const { return gp_XY(x + theOther.x, y + theOther.y); }

  Standard_NODISCARD gp_XY operator+(const gp_XY& theOther) const { return Added(theOther); }

  //! The scalar cross product X*Y' - Y*X' (the Z of the 3D cross product).
  Standard_NODISCARD Standard_Real Crossed(const gp_XY& theOther) const { return x * theOther.y - y * theOther.x; }

  Standard_NODISCARD Standard_Real operator^(const gp_XY& theOther) const { return Crossed(theOther); }

  //! |X*Y' - Y*X'| (the sign of a zero result is dropped, a NaN stays NaN).
  Standard_Real CrossMagnitude(const gp_XY& theRight) const
  {
    const Standard_Real aCross = x * theRight.y - y * theRight.x;
    return aCross < 0 ? -aCross : aCross;
  }

  //! (X*Y' - Y*X') squared.
  Standard_Real CrossSquareMagnitude(const gp_XY& theRight) const
  {
    const Standard_Real aCross = x * theRight.y - y * theRight.x;
    return aCross * aCross;
  }

  //! Divides both coordinates by theScalar (no check: 0 gives inf or NaN).
  void Divide(const Standard_Real theScalar)
  {
    x /= theScalar;
    y /= theScalar;
  }

  void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! The pair divided by theScalar (no check).
  Standard_NODISCARD gp_XY Divided(const Standard_Real theScalar) const { return gp_XY(x / theScalar, y / theScalar); }

  Standard_NODISCARD gp_XY operator/(const Standard_Real theScalar) const { return Divided(theScalar); }

  //! The scalar product X*X' + Y*Y'.
  Standard_Real Dot(const gp_XY& theOther) const { return x * theOther.x + y * theOther.y; }

  Standard_Real operator*(const gp_XY& theOther) const { return Dot(theOther); }

  //! Multiplies both coordinates by theScalar.
  void Multiply(const Standard_Real theScalar)
  {
    x *= theScalar;
    y *= theScalar;
  }

  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! Multiplies coordinate by coordinate (X*X', Y*Y').
  void Multiply(const gp_XY& theOther)
  {
    x *= theOther.x;
    y *= theOther.y;
  }

  void operator*=(const gp_XY& theOther) { Multiply(theOther); }

  //! Replaces this by theMatrix * this.
  void Multiply(const gp_Mat2d& theMatrix);

  void operator*=(const gp_Mat2d& theMatrix) { Multiply(theMatrix); }

  //! The pair times theScalar.
  Standard_NODISCARD gp_XY Multiplied(const Standard_Real theScalar) const
  {
    return gp_XY(x * theScalar, y * theScalar);
  }

  Standard_NODISCARD gp_XY operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! The coordinate-by-coordinate product.
  Standard_NODISCARD gp_XY Multiplied(const gp_XY& theOther) const { return gp_XY(x * theOther.x, y * theOther.y); }

  //! The product theMatrix * this.
  Standard_NODISCARD gp_XY Multiplied(const gp_Mat2d& theMatrix) const
  {
    const Standard_Real(*aM)[2] = theMatrix.myMat;
    return gp_XY(aM[0][0] * x + aM[0][1] * y, aM[1][0] * x + aM[1][1] * y);
  }

  Standard_NODISCARD gp_XY operator*(const gp_Mat2d& theMatrix) const { return Multiplied(theMatrix); }

  //! Divides by Modulus(); throws Standard_ConstructionError when Modulus() <= gp::Resolution()
  //! (a NaN modulus passes and gives NaN).
  void Normalize();

  //! This divided by Modulus(); throws as Normalize.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_XY Normalized() const
  {
    const Standard_Real aLength = Modulus();
    Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_XY::Normalized: null vector");
    return gp_XY(x / aLength, y / aLength);
  }

  //! Negates both coordinates (+0 becomes -0).
  void Reverse()
  {
    x = -x;
    y = -y;
  }

  //! The negated pair.
  Standard_NODISCARD gp_XY Reversed() const
  {
    gp_XY aResult = *this;
    aResult.Reverse();
    return aResult;
  }

  Standard_NODISCARD gp_XY operator-() const { return Reversed(); }

  //! Sets this to theA1*theXY1 + theA2*theXY2.
  void SetLinearForm(const Standard_Real theA1, const gp_XY& theXY1, const Standard_Real theA2, const gp_XY& theXY2)
  {
    x = theA1 * theXY1.x + theA2 * theXY2.x;
    y = theA1 * theXY1.y + theA2 * theXY2.y;
  }

  //! Sets this to theA1*theXY1 + theA2*theXY2 + theXY3, summed left to right.
  void SetLinearForm(const Standard_Real theA1, const gp_XY& theXY1, const Standard_Real theA2, const gp_XY& theXY2,
                     const gp_XY& theXY3)
  {
    x = theA1 * theXY1.x + theA2 * theXY2.x + theXY3.x;
    y = theA1 * theXY1.y + theA2 * theXY2.y + theXY3.y;
  }

  //! Sets this to theA1*theXY1 + theXY2.
  void SetLinearForm(const Standard_Real theA1, const gp_XY& theXY1, const gp_XY& theXY2)
  {
    x = theA1 * theXY1.x + theXY2.x;
    y = theA1 * theXY1.y + theXY2.y;
  }

  //! Sets this to theXY1 + theXY2.
  void SetLinearForm(const gp_XY& theXY1, const gp_XY& theXY2)
  {
    x = theXY1.x + theXY2.x;
    y = theXY1.y + theXY2.y;
  }

  //! Subtracts theOther coordinate by coordinate.
  void Subtract(const gp_XY& theOther)
  {
    x -= theOther.x;
    y -= theOther.y;
  }

  void operator-=(const gp_XY& theOther) { Subtract(theOther); }

  //! The difference this - theOther.
  Standard_NODISCARD gp_XY Subtracted(const gp_XY& theOther) const
  {
    gp_XY aResult = *this;
    aResult.Subtract(theOther);
    return aResult;
  }

  Standard_NODISCARD gp_XY operator-(const gp_XY& theOther) const { return Subtracted(theOther); }

private:
  //! Offset of coordinate theIndex from x: theIndex - 1 for 1..2, else 1 (Y), so that an accessor whose range
  //! check is compiled out never leaves the object. Behind the check, it folds to theIndex - 1.
  static Standard_Integer offsetOf(const Standard_Integer theIndex)
  {
    return static_cast<unsigned int>(theIndex) - 1u < 2u ? theIndex - 1 : 1;
  }

  Standard_Real x;
  Standard_Real y;
};

inline void gp_XY::Multiply(const gp_Mat2d& theMatrix)
{
  const Standard_Real(*aM)[2] = theMatrix.myMat;
  const Standard_Real aNewX = aM[0][0] * x + aM[0][1] * y;
  y = aM[1][0] * x + aM[1][1] * y;
  x = aNewX;
}

TKMATHLITE_CHECKED_INLINE void gp_XY::Normalize()
{
  const Standard_Real aLength = Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_XY::Normalize: null vector");
  x = x / aLength;
  y = y / aLength;
}

//! theMatrix * theCoord1.
inline gp_XY operator*(const gp_Mat2d& theMatrix, const gp_XY& theCoord1) { return theCoord1.Multiplied(theMatrix); }

//! theScalar times both coordinates of theCoord1.
inline gp_XY operator*(const Standard_Real theScalar, const gp_XY& theCoord1)
{
  return theCoord1.Multiplied(theScalar);
}

TKMATHLITE_NS_END

#endif
