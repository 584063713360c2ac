// TKMath-lite: gp_Pnt, a point of 3D space given by its Cartesian coordinates.
#ifndef TKMathLite_gp_Pnt_hxx
#define TKMathLite_gp_Pnt_hxx

#include "gp_XYZ.hxx"
#include "Standard.hxx"
#include "Standard_Boolean.hxx"
#include "Standard_DefineAlloc.hxx"
#include "Standard_Integer.hxx"
#include "Standard_Real.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf;
class gp_Vec;
class gp_Ax2;
class gp_Ax1;

//! A point (X, Y, Z) with distances, barycentres, mirrors, rotations, scalings and transformations.
class gp_Pnt
{
public:
  DEFINE_STANDARD_ALLOC

  //! The origin (0, 0, 0).
  gp_Pnt() {}

  //! The point located at theCoord.
  gp_Pnt(const gp_XYZ& theCoord) : myXYZ(theCoord) {}

  //! The point (theXp, theYp, theZp).
  gp_Pnt(const Standard_Real theXp, const Standard_Real theYp, const Standard_Real theZp) : myXYZ(theXp, theYp, theZp)
  {
  }

  //! Sets coordinate theIndex (1..3); throws Standard_OutOfRange for any other index (No_Exception: Z).
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    myXYZ.SetCoord(theIndex, theXi);
  }

  //! Sets the three coordinates.
  void SetCoord(const Standard_Real theXp, const Standard_Real theYp, const Standard_Real theZp)
  {
    myXYZ.SetCoord(theXp, theYp, theZp);
  }

  //! Sets one coordinate.
  void SetX(const Standard_Real theX) { myXYZ.SetX(theX); }
  void SetY(const Standard_Real theY) { myXYZ.SetY(theY); }
  void SetZ(const Standard_Real theZ) { myXYZ.SetZ(theZ); }

  //! Overwrites X, Y and Z from theCoord.
  void SetXYZ(const gp_XYZ& theCoord) { myXYZ = theCoord; }

  //! Coordinate theIndex (1..3); throws Standard_OutOfRange for any other index (No_Exception: Z).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return myXYZ.Coord(theIndex); }

  //! Writes X, Y and Z into theXp, theYp, theZp.
  void Coord(Standard_Real& theXp, Standard_Real& theYp, Standard_Real& theZp) const
  {
    myXYZ.Coord(theXp, theYp, theZp);
  }

  //! One coordinate.
  Standard_Real X() const { return myXYZ.X(); }
  Standard_Real Y() const { return myXYZ.Y(); }
  Standard_Real Z() const { return myXYZ.Z(); }

  //! The coordinates as a gp_XYZ.
  const gp_XYZ& XYZ() const { return myXYZ; }

  //! The coordinates as a gp_XYZ (same as XYZ()).
  const gp_XYZ& Coord() const { return myXYZ; }

  //! Writable access to the coordinates.
  gp_XYZ& ChangeCoord() { return myXYZ; }

  //! Moves this to the barycentre of itself (weight theAlpha) and theP (weight theBeta); a zero weight sum is not
  //! checked.
  void BaryCenter(const Standard_Real theAlpha, const gp_Pnt& theP, const Standard_Real theBeta)
  {
    myXYZ.SetLinearForm(theAlpha, myXYZ, theBeta, theP.myXYZ);
    myXYZ.Divide(theAlpha + theBeta);
  }

  //! True when the distance to theOther is at most theLinearTolerance.
  Standard_Boolean IsEqual(const gp_Pnt& theOther, const Standard_Real theLinearTolerance) const
  {
    return Distance(theOther) <= theLinearTolerance;
  }

  //! The Euclidean distance to theOther.
  Standard_Real Distance(const gp_Pnt& theOther) const;

  //! The squared Euclidean distance to theOther.
  Standard_Real SquareDistance(const gp_Pnt& theOther) const;

  //! Reflects this through the point theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Pnt Mirrored(const gp_Pnt& theP) const;

  //! Reflects this through the line theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected through the line theA1.
  Standard_NODISCARD Standard_EXPORT gp_Pnt Mirrored(const gp_Ax1& theA1) const;

  //! Reflects this in the plane of theA2 (through its location, normal to its main direction).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Pnt Mirrored(const gp_Ax2& theA2) const;

  //! Rotates this by theAng radians about the line theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng);

  //! A copy rotated by theAng radians about the line theA1.
  Standard_NODISCARD gp_Pnt Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Pnt aTurned = *this;
    aTurned.Rotate(theA1, theAng);
    return aTurned;
  }

  //! Scales this by theS about the centre theP.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled by theS about the centre theP.
  Standard_NODISCARD gp_Pnt Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Pnt aScaled = *this;
    aScaled.Scale(theP, theS);
    return aScaled;
  }

  //! Maps this through theT (rotation, scale and translation parts all apply).
  Standard_EXPORT void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Pnt Transformed(const gp_Trsf& theT) const
  {
    gp_Pnt aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Translates this by theV.
  void Translate(const gp_Vec& theV);

  //! A copy translated by theV.
  Standard_NODISCARD gp_Pnt Translated(const gp_Vec& theV) const;

  //! Translates this by the vector from theP1 to theP2 (adds theP2, then subtracts theP1).
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2)
  {
    myXYZ.Add(theP2.myXYZ);
    myXYZ.Subtract(theP1.myXYZ);
  }

  //! A copy translated by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Pnt Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Pnt aMoved = *this;
    aMoved.Translate(theP1, theP2);
    return aMoved;
  }

  //! Writes the JSON record "gp_Pnt": [x, y, z] with the stream's own formatting; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads a "gp_Pnt" record at theStreamPos (1-based); false if none is there, Standard_OutOfRange on
  //! malformed text.
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

private:
  gp_XYZ myXYZ;
};

TKMATHLITE_NS_END

#include "gp_Vec.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

inline Standard_Real gp_Pnt::Distance(const gp_Pnt& theOther) const { return __builtin_sqrt(SquareDistance(theOther)); }

inline Standard_Real gp_Pnt::SquareDistance(const gp_Pnt& theOther) const
{
  // Accumulated from +0, one coordinate at a time, and each step as its own statement (difference, square, sum)
  // as in OCCT's inline body: a compiler that fuses a*b + c only within a statement then fuses nothing here.
  Standard_Real aSum = 0.0;
  Standard_Real aDelta = myXYZ.X();
  aDelta -= theOther.myXYZ.X();
  aDelta *= aDelta;
  aSum += aDelta;
  aDelta = myXYZ.Y();
  aDelta -= theOther.myXYZ.Y();
  aDelta *= aDelta;
  aSum += aDelta;
  aDelta = myXYZ.Z();
  aDelta -= theOther.myXYZ.Z();
  aDelta *= aDelta;
  aSum += aDelta;
  return aSum;
}

inline void gp_Pnt::Rotate(const gp_Ax1& theA1, const Standard_Real theAng)
{
  gp_Trsf aRotation;
  aRotation.SetRotation(theA1, theAng);
  aRotation.Transforms(myXYZ);
}

inline void gp_Pnt::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  gp_XYZ aCentrePart = theP.myXYZ;
  aCentrePart.Multiply(1.0 - theS);
  myXYZ.Multiply(theS);
  myXYZ.Add(aCentrePart);
}

inline void gp_Pnt::Translate(const gp_Vec& theV) { myXYZ.Add(theV.XYZ()); }

inline gp_Pnt gp_Pnt::Translated(const gp_Vec& theV) const
{
  gp_Pnt aMoved = *this;
  aMoved.myXYZ.Add(theV.XYZ());
  return aMoved;
}

TKMATHLITE_NS_END

#endif
