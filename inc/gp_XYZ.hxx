// TKMath-lite: gp_XYZ, a triple of doubles (X, Y, Z) for coordinate algebra.
#ifndef TKMathLite_gp_XYZ_hxx
#define TKMathLite_gp_XYZ_hxx

#include "gp.hxx"
#include "gp_Mat.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"
#include "Standard_OStream.hxx"
#include "Standard_SStream.hxx"

TKMATHLITE_NS_BEGIN

//! Three Cartesian coordinates with the usual vector operations; no invariant is kept.
class gp_XYZ
{
public:
  DEFINE_STANDARD_ALLOC

  //! The triple (0, 0, 0).
  gp_XYZ() : x(0.), y(0.), z(0.) {}

  //! The triple (theX, theY, theZ).
  gp_XYZ(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ) : x(theX), y(theY), z(theZ) {}

  //! Replaces the three coordinates.
  void SetCoord(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ)
  {
    x = theX;
    y = theY;
    z = theZ;
  }

  //! Replaces coordinate theIndex (1 = X, 2 = Y, 3 = Z); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..3 replaces Z.
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 3, "gp_XYZ::SetCoord: index outside 1..3");
    (&x)[offsetOf(theIndex)] = theXi;
  }

  void SetX(const Standard_Real theX) { x = theX; }
  void SetY(const Standard_Real theY) { y = theY; }
  void SetZ(const Standard_Real theZ) { z = theZ; }

  //! Coordinate theIndex (1 = X, 2 = Y, 3 = Z); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..3 reads Z.
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 3, "gp_XYZ::Coord: index outside 1..3");
    return GetData()[offsetOf(theIndex)];
  }

  //! Writable coordinate theIndex (1 = X, 2 = Y, 3 = Z); throws Standard_OutOfRange otherwise.
  //! With No_Exception, an index outside 1..3 gives Z.
  TKMATHLITE_CHECKED_INLINE Standard_Real& ChangeCoord(const Standard_Integer theIndex)
  {
    Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 3, "gp_XYZ::ChangeCoord: index outside 1..3");
    return (&x)[offsetOf(theIndex)];
  }

  //! Copies the three coordinates out.
  void Coord(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ) const
  {
    theX = x;
    theY = y;
    theZ = z;
  }

  //! The address of X, with Y and Z following it; unchecked.
  const Standard_Real* GetData() const { return &x; }

  //! The writable address of X, with Y and Z following it; unchecked.
  Standard_Real* ChangeData() { return &x; }

  Standard_Real X() const { return x; }
  Standard_Real Y() const { return y; }
  Standard_Real Z() const { return z; }

  //! The Euclidean length __builtin_sqrt(X*X + Y*Y + Z*Z), no scaling (overflows to inf beyond ~1e154).
  Standard_Real Modulus() const { return __builtin_sqrt(SquareModulus()); }

  //! X*X + Y*Y + Z*Z.
  Standard_Real SquareModulus() const { return x * x + y * y + z * z; }

  //! True when every coordinate differs from theOther's by at most theTolerance (inclusive);
  //! a NaN difference or a NaN tolerance never makes it false.
  Standard_EXPORT Standard_Boolean IsEqual(const gp_XYZ& theOther, const Standard_Real theTolerance) const;

  //! Adds theOther coordinate by coordinate.
  void Add(const gp_XYZ& theOther)
  {
    x += theOther.x;
    y += theOther.y;
    z += theOther.z;
  }

  void operator+=(const gp_XYZ& theOther) { Add(theOther); }

  //! The sum this + theOther.
  Standard_NODISCARD gp_XYZ Added(const gp_XYZ& theOther) const
  {
    return gp_XYZ(x + theOther.x, y + theOther.y, z + theOther.z);
  }

  Standard_NODISCARD gp_XYZ operator+(const gp_XYZ& theOther) const { return Added(theOther); }

  //! Replaces this by the cross product this ^ theOther.
  void Cross(const gp_XYZ& theOther);

  void operator^=(const gp_XYZ& theOther) { Cross(theOther); }

  //! The cross product this ^ theOther.
  Standard_NODISCARD gp_XYZ Crossed(const gp_XYZ& theOther) const
  {
    return gp_XYZ(y * theOther.z - z * theOther.y, z * theOther.x - x * theOther.z, x * theOther.y - y * theOther.x);
  }

  Standard_NODISCARD gp_XYZ operator^(const gp_XYZ& theOther) const { return Crossed(theOther); }

  //! The length of this ^ theRight.
  Standard_Real CrossMagnitude(const gp_XYZ& theRight) const;

  //! The squared length of this ^ theRight.
  Standard_Real CrossSquareMagnitude(const gp_XYZ& theRight) const;

  //! Replaces this by this ^ (theCoord1 ^ theCoord2).
  void CrossCross(const gp_XYZ& theCoord1, const gp_XYZ& theCoord2);

  //! The triple product this ^ (theCoord1 ^ theCoord2).
  Standard_NODISCARD gp_XYZ CrossCrossed(const gp_XYZ& theCoord1, const gp_XYZ& theCoord2) const
  {
    gp_XYZ aResult(*this);
    aResult.CrossCross(theCoord1, theCoord2);
    return aResult;
  }

  //! Divides every coordinate by theScalar (no check: 0 gives inf or NaN).
  void Divide(const Standard_Real theScalar)
  {
    x /= theScalar;
    y /= theScalar;
    z /= theScalar;
  }

  void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! The triple divided by theScalar (no check).
  Standard_NODISCARD gp_XYZ Divided(const Standard_Real theScalar) const
  {
    return gp_XYZ(x / theScalar, y / theScalar, z / theScalar);
  }

  Standard_NODISCARD gp_XYZ operator/(const Standard_Real theScalar) const { return Divided(theScalar); }

  //! The scalar product X*X' + Y*Y' + Z*Z'.
  Standard_Real Dot(const gp_XYZ& theOther) const { return x * theOther.x + y * theOther.y + z * theOther.z; }

  Standard_Real operator*(const gp_XYZ& theOther) const { return Dot(theOther); }

  //! The mixed product this . (theCoord1 ^ theCoord2).
  Standard_Real DotCross(const gp_XYZ& theCoord1, const gp_XYZ& theCoord2) const;

  //! Multiplies every coordinate by theScalar.
  void Multiply(const Standard_Real theScalar)
  {
    x *= theScalar;
    y *= theScalar;
    z *= theScalar;
  }

  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! Multiplies coordinate by coordinate (X*X', Y*Y', Z*Z').
  void Multiply(const gp_XYZ& theOther)
  {
    x *= theOther.x;
    y *= theOther.y;
    z *= theOther.z;
  }

  void operator*=(const gp_XYZ& theOther) { Multiply(theOther); }

  //! Replaces this by theMatrix * this.
  void Multiply(const gp_Mat& theMatrix);

  TKMATHLITE_CHECKED_INLINE void operator*=(const gp_Mat& theMatrix) { Multiply(theMatrix); }

  //! The triple times theScalar.
  Standard_NODISCARD gp_XYZ Multiplied(const Standard_Real theScalar) const
  {
    return gp_XYZ(x * theScalar, y * theScalar, z * theScalar);
  }

  Standard_NODISCARD gp_XYZ operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! The coordinate-by-coordinate product.
  Standard_NODISCARD gp_XYZ Multiplied(const gp_XYZ& theOther) const
  {
    return gp_XYZ(x * theOther.x, y * theOther.y, z * theOther.z);
  }

  //! The product theMatrix * this.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_XYZ Multiplied(const gp_Mat& theMatrix) const
  {
    return gp_XYZ(theMatrix.Value(1, 1) * x + theMatrix.Value(1, 2) * y + theMatrix.Value(1, 3) * z,
                  theMatrix.Value(2, 1) * x + theMatrix.Value(2, 2) * y + theMatrix.Value(2, 3) * z,
                  theMatrix.Value(3, 1) * x + theMatrix.Value(3, 2) * y + theMatrix.Value(3, 3) * z);
  }

  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_XYZ operator*(const gp_Mat& theMatrix) const
  {
    return Multiplied(theMatrix);
  }

  //! Divides by Modulus(); throws Standard_ConstructionError when Modulus() <= gp::Resolution()
  //! (a NaN modulus passes and gives NaN).
  void Normalize();

  //! This divided by Modulus(); throws as Normalize.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_XYZ Normalized() const
  {
    const Standard_Real aLength = Modulus();
    Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_XYZ::Normalized: null vector");
    return gp_XYZ(x / aLength, y / aLength, z / aLength);
  }

  //! Negates every coordinate.
  void Reverse()
  {
    x = -x;
    y = -y;
    z = -z;
  }

  //! The negated triple.
  Standard_NODISCARD gp_XYZ Reversed() const { return gp_XYZ(-x, -y, -z); }

  //! Subtracts theOther coordinate by coordinate.
  void Subtract(const gp_XYZ& theOther)
  {
    x -= theOther.x;
    y -= theOther.y;
    z -= theOther.z;
  }

  void operator-=(const gp_XYZ& theOther) { Subtract(theOther); }

  //! The difference this - theOther.
  Standard_NODISCARD gp_XYZ Subtracted(const gp_XYZ& theOther) const
  {
    return gp_XYZ(x - theOther.x, y - theOther.y, z - theOther.z);
  }

  Standard_NODISCARD gp_XYZ operator-(const gp_XYZ& theOther) const { return Subtracted(theOther); }

  //! Sets this to theA1*theXYZ1 + theA2*theXYZ2 + theA3*theXYZ3 + theXYZ4, summed left to right.
  void SetLinearForm(const Standard_Real theA1, const gp_XYZ& theXYZ1, const Standard_Real theA2, const gp_XYZ& theXYZ2,
                     const Standard_Real theA3, const gp_XYZ& theXYZ3, const gp_XYZ& theXYZ4)
  {
    x = theA1 * theXYZ1.x + theA2 * theXYZ2.x + theA3 * theXYZ3.x + theXYZ4.x;
    y = theA1 * theXYZ1.y + theA2 * theXYZ2.y + theA3 * theXYZ3.y + theXYZ4.y;
    z = theA1 * theXYZ1.z + theA2 * theXYZ2.z + theA3 * theXYZ3.z + theXYZ4.z;
  }

  //! Sets this to theA1*theXYZ1 + theA2*theXYZ2 + theA3*theXYZ3.
  void SetLinearForm(const Standard_Real theA1, const gp_XYZ& theXYZ1, const Standard_Real theA2, const gp_XYZ& theXYZ2,
                     const Standard_Real theA3, const gp_XYZ& theXYZ3)
  {
    x = theA1 * theXYZ1.x + theA2 * theXYZ2.x + theA3 * theXYZ3.x;
    y = theA1 * theXYZ1.y + theA2 * theXYZ2.y + theA3 * theXYZ3.y;
    z = theA1 * theXYZ1.z + theA2 * theXYZ2.z + theA3 * theXYZ3.z;
  }

  //! Sets this to theA1*theXYZ1 + theA2*theXYZ2 + theXYZ3.
  void SetLinearForm(const Standard_Real theA1, const gp_XYZ& theXYZ1, const Standard_Real theA2, const gp_XYZ& theXYZ2,
                     const gp_XYZ& theXYZ3)
  {
    x = theA1 * theXYZ1.x + theA2 * theXYZ2.x + theXYZ3.x;
    y = theA1 * theXYZ1.y + theA2 * theXYZ2.y + theXYZ3.y;
    z = theA1 * theXYZ1.z + theA2 * theXYZ2.z + theXYZ3.z;
  }

  //! Sets this to theA1*theXYZ1 + theA2*theXYZ2.
  void SetLinearForm(const Standard_Real theA1, const gp_XYZ& theXYZ1, const Standard_Real theA2, const gp_XYZ& theXYZ2)
  {
    x = theA1 * theXYZ1.x + theA2 * theXYZ2.x;
    y = theA1 * theXYZ1.y + theA2 * theXYZ2.y;
    z = theA1 * theXYZ1.z + theA2 * theXYZ2.z;
  }

  //! Sets this to theA1*theXYZ1 + theXYZ2.
  void SetLinearForm(const Standard_Real theA1, const gp_XYZ& theXYZ1, const gp_XYZ& theXYZ2)
  {
    x = theA1 * theXYZ1.x + theXYZ2.x;
    y = theA1 * theXYZ1.y + theXYZ2.y;
    z = theA1 * theXYZ1.z + theXYZ2.z;
  }

  //! Sets this to theXYZ1 + theXYZ2.
  void SetLinearForm(const gp_XYZ& theXYZ1, const gp_XYZ& theXYZ2)
  {
    x = theXYZ1.x + theXYZ2.x;
    y = theXYZ1.y + theXYZ2.y;
    z = theXYZ1.z + theXYZ2.z;
  }

  //! Writes the record "gp_XYZ": [X, Y, Z] with the stream's own number format, preceded by ", "
  //! when the stream already holds unread text; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads a record "gp_XYZ": [X, Y, Z] starting at theStreamPos (1-based) of the stream's text;
  //! on success moves theStreamPos past the "]" and returns true. Returns false on a wrong name or
  //! an unreadable number, throws Standard_OutOfRange on truncated text; coordinates read before a
  //! failure stay stored.
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

private:
  //! Offset of coordinate theIndex from x: theIndex - 1 for 1..3, else 2 (Z), so that an accessor whose range
  //! check is compiled out never leaves the object. Behind the check, it folds to theIndex - 1.
  static Standard_Integer offsetOf(const Standard_Integer theIndex)
  {
    return static_cast<unsigned int>(theIndex) - 1u < 3u ? theIndex - 1 : 2;
  }

  Standard_Real x;
  Standard_Real y;
  Standard_Real z;
};

inline void gp_XYZ::Cross(const gp_XYZ& theRight)
{
  const Standard_Real aNewX = y * theRight.z - z * theRight.y;
  const Standard_Real aNewY = z * theRight.x - x * theRight.z;
  z = x * theRight.y - y * theRight.x;
  x = aNewX;
  y = aNewY;
}

inline Standard_Real gp_XYZ::CrossMagnitude(const gp_XYZ& theRight) const
{
  return __builtin_sqrt(CrossSquareMagnitude(theRight));
}

inline Standard_Real gp_XYZ::CrossSquareMagnitude(const gp_XYZ& theRight) const
{
  const Standard_Real aCx = y * theRight.z - z * theRight.y;
  const Standard_Real aCy = z * theRight.x - x * theRight.z;
  const Standard_Real aCz = x * theRight.y - y * theRight.x;
  return aCx * aCx + aCy * aCy + aCz * aCz;
}

inline void gp_XYZ::CrossCross(const gp_XYZ& theCoord1, const gp_XYZ& theCoord2)
{
  // The components of theCoord1 ^ theCoord2 are written out inside each product, not held in temporaries, and
  // the products come in this order: where a*b + c is fused, it is fused as in OCCT's inline body.
  const Standard_Real aNewX = y * (theCoord1.x * theCoord2.y - theCoord1.y * theCoord2.x) -
                              z * (theCoord1.z * theCoord2.x - theCoord1.x * theCoord2.z);
  const Standard_Real aNewY = z * (theCoord1.y * theCoord2.z - theCoord1.z * theCoord2.y) -
                              x * (theCoord1.x * theCoord2.y - theCoord1.y * theCoord2.x);
  z = x * (theCoord1.z * theCoord2.x - theCoord1.x * theCoord2.z) -
      y * (theCoord1.y * theCoord2.z - theCoord1.z * theCoord2.y);
  x = aNewX;
  y = aNewY;
}

inline Standard_Real gp_XYZ::DotCross(const gp_XYZ& theCoord1, const gp_XYZ& theCoord2) const
{
  const Standard_Real aWx = theCoord1.y * theCoord2.z - theCoord1.z * theCoord2.y;
  const Standard_Real aWy = theCoord1.z * theCoord2.x - theCoord1.x * theCoord2.z;
  const Standard_Real aWz = theCoord1.x * theCoord2.y - theCoord1.y * theCoord2.x;
  return x * aWx + y * aWy + z * aWz;
}

TKMATHLITE_CHECKED_INLINE void gp_XYZ::Multiply(const gp_Mat& theMatrix)
{
  const Standard_Real aNewX = theMatrix.Value(1, 1) * x + theMatrix.Value(1, 2) * y + theMatrix.Value(1, 3) * z;
  const Standard_Real aNewY = theMatrix.Value(2, 1) * x + theMatrix.Value(2, 2) * y + theMatrix.Value(2, 3) * z;
  z = theMatrix.Value(3, 1) * x + theMatrix.Value(3, 2) * y + theMatrix.Value(3, 3) * z;
  x = aNewX;
  y = aNewY;
}

TKMATHLITE_CHECKED_INLINE void gp_XYZ::Normalize()
{
  const Standard_Real aLength = Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_XYZ::Normalize: null vector");
  x = x / aLength;
  y = y / aLength;
  z = z / aLength;
}

//! theMatrix * theCoord1.
TKMATHLITE_CHECKED_INLINE gp_XYZ operator*(const gp_Mat& theMatrix, const gp_XYZ& theCoord1)
{
  return theCoord1.Multiplied(theMatrix);
}

//! theScalar times every coordinate of theCoord1.
inline gp_XYZ operator*(const Standard_Real theScalar, const gp_XYZ& theCoord1)
{
  return theCoord1.Multiplied(theScalar);
}

TKMATHLITE_NS_END

#endif
