// TKMath-lite: gp_Pnt2d, a point of the plane given by its Cartesian coordinates.
#ifndef TKMathLite_gp_Pnt2d_hxx
#define TKMathLite_gp_Pnt2d_hxx

#include "Standard.hxx"
#include "Standard_DefineAlloc.hxx"
#include "gp_XY.hxx"
#include "Standard_Real.hxx"
#include "Standard_Integer.hxx"
#include "Standard_Boolean.hxx"

TKMATHLITE_NS_BEGIN

class Standard_OutOfRange;
class gp_XY;
class gp_Ax2d;
class gp_Trsf2d;
class gp_Vec2d;

//! A plane point (X, Y) with distances, mirrors, rotations, scalings, translations and transformations.
class gp_Pnt2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The origin (0, 0).
  gp_Pnt2d() {}

  //! The point located at theCoord.
  gp_Pnt2d(const gp_XY& theCoord) : coord(theCoord) {}

  //! The point (theXp, theYp).
  gp_Pnt2d(const Standard_Real theXp, const Standard_Real theYp) : coord(theXp, theYp) {}

  //! Sets coordinate theIndex (1..2); throws Standard_OutOfRange for any other index (No_Exception: Y).
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    coord.SetCoord(theIndex, theXi);
  }

  //! Sets both coordinates.
  void SetCoord(const Standard_Real theXp, const Standard_Real theYp) { coord.SetCoord(theXp, theYp); }

  //! Sets one coordinate.
  void SetX(const Standard_Real theX) { coord.SetX(theX); }
  void SetY(const Standard_Real theY) { coord.SetY(theY); }

  //! Sets both coordinates from theCoord.
  void SetXY(const gp_XY& theCoord) { coord = theCoord; }

  //! Coordinate theIndex (1..2); throws Standard_OutOfRange for any other index (No_Exception: Y).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return coord.Coord(theIndex); }

  //! Copies both coordinates out.
  void Coord(Standard_Real& theXp, Standard_Real& theYp) const { coord.Coord(theXp, theYp); }

  Standard_Real X() const { return coord.X(); }
  Standard_Real Y() const { return coord.Y(); }

  //! The coordinates as a pair.
  const gp_XY& XY() const { return coord; }

  //! The coordinates as a pair (same as XY).
  const gp_XY& Coord() const { return coord; }

  //! The coordinates, writable.
  gp_XY& ChangeCoord() { return coord; }

  //! True when Distance(theOther) <= theLinearTolerance.
  Standard_Boolean IsEqual(const gp_Pnt2d& theOther, const Standard_Real theLinearTolerance) const
  {
    return Distance(theOther) <= theLinearTolerance;
  }

  //! The Euclidean distance to theOther (no scaling: overflows to inf beyond ~1e154).
  Standard_Real Distance(const gp_Pnt2d& theOther) const;

  //! The squared distance to theOther.
  Standard_Real SquareDistance(const gp_Pnt2d& theOther) const;

  //! Reflects this through the point theP (p -> 2 theP - p); theP may be this point (which gives -3 p).
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Pnt2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflects this in the line theA.
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Pnt2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns this about theP by theAng radians (counter-clockwise).
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng);

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Pnt2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Pnt2d aTurned = *this;
    aTurned.Rotate(theP, theAng);
    return aTurned;
  }

  //! Scales this about theP by the factor theS (p -> theS p + (1 - theS) theP).
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Pnt2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
  {
    gp_Pnt2d aScaled = *this;
    aScaled.Scale(theP, theS);
    return aScaled;
  }

  //! Applies theT.
  Standard_EXPORT void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Pnt2d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Pnt2d aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Moves this by theV.
  void Translate(const gp_Vec2d& theV);

  //! A copy moved by theV.
  Standard_NODISCARD gp_Pnt2d Translated(const gp_Vec2d& theV) const;

  //! Moves this by the vector from theP1 to theP2 (adds theP2, then subtracts theP1).
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2)
  {
    coord.Add(theP2.coord);
    coord.Subtract(theP1.coord);
  }

  //! A copy moved as Translate(theP1, theP2) does.
  Standard_NODISCARD gp_Pnt2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Pnt2d aMoved = *this;
    aMoved.Translate(theP1, theP2);
    return aMoved;
  }

  //! Writes the record "gp_Pnt2d": [X, Y] with the stream's own number format, preceded by ", " when the
  //! stream already holds unread text; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_XY coord;
};

TKMATHLITE_NS_END

#include "gp_Vec2d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Trsf2d.hxx"

TKMATHLITE_NS_BEGIN

inline Standard_Real gp_Pnt2d::Distance(const gp_Pnt2d& theOther) const
{
  const gp_XY& anOther = theOther.coord;
  const Standard_Real aDx = coord.X() - anOther.X();
  const Standard_Real aDy = coord.Y() - anOther.Y();
  return __builtin_sqrt(aDx * aDx + aDy * aDy);
}

inline Standard_Real gp_Pnt2d::SquareDistance(const gp_Pnt2d& theOther) const
{
  const gp_XY& anOther = theOther.coord;
  const Standard_Real aDx = coord.X() - anOther.X();
  const Standard_Real aDy = coord.Y() - anOther.Y();
  return (aDx * aDx + aDy * aDy);
}

inline void gp_Pnt2d::Rotate(const gp_Pnt2d& theP, const Standard_Real theAng)
{
  gp_Trsf2d aRotation;
  aRotation.SetRotation(theP, theAng);
  aRotation.Transforms(coord);
}

inline void gp_Pnt2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  gp_XY aShift = theP.coord;
  aShift.Multiply(1.0 - theS);
  coord.Multiply(theS);
  coord.Add(aShift);
}

inline void gp_Pnt2d::Translate(const gp_Vec2d& theV) { coord.Add(theV.XY()); }

inline gp_Pnt2d gp_Pnt2d::Translated(const gp_Vec2d& theV) const
{
  gp_Pnt2d aMoved = *this;
  aMoved.coord.Add(theV.XY());
  return aMoved;
}

TKMATHLITE_NS_END

#endif
