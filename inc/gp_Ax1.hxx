// TKMath-lite: gp_Ax1, an axis in 3D space: a location point and a unit direction.
#ifndef TKMathLite_gp_Ax1_hxx
#define TKMathLite_gp_Ax1_hxx

#include "gp_Pnt.hxx"
#include "gp_Dir.hxx"

TKMATHLITE_NS_BEGIN

class gp_Vec;
class gp_Trsf;
class gp_Ax2;

//! An oriented line: a point (the location) and a unit vector (the direction).
//! The default axis is the Z axis through the origin.
class gp_Ax1
{
public:
  DEFINE_STANDARD_ALLOC

  //! The axis through (0, 0, 0) along (0, 0, 1).
  TKMATHLITE_CHECKED_INLINE gp_Ax1() : loc(0., 0., 0.), vdir(0., 0., 1.) {}

  //! The axis through theP along theV.
  gp_Ax1(const gp_Pnt& theP, const gp_Dir& theV) : loc(theP), vdir(theV) {}

  //! Replaces the direction; the location is kept.
  void SetDirection(const gp_Dir& theV) { vdir = theV; }

  //! Replaces the location; the direction is kept.
  void SetLocation(const gp_Pnt& theP) { loc = theP; }

  //! The unit direction.
  const gp_Dir& Direction() const { return vdir; }

  //! The point the axis passes through.
  const gp_Pnt& Location() const { return loc; }

  //! True when the directions are within theAngularTolerance of each other and each location lies
  //! within theLinearTolerance of the other line. False when any input is NaN.
  Standard_EXPORT Standard_Boolean IsCoaxial(const gp_Ax1& Other, const Standard_Real AngularTolerance,
                                             const Standard_Real LinearTolerance) const;

  //! True when the directions are perpendicular within theAngularTolerance (locations ignored).
  Standard_Boolean IsNormal(const gp_Ax1& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsNormal(theOther.vdir, theAngularTolerance);
  }

  //! True when the directions are opposite within theAngularTolerance (locations ignored).
  Standard_Boolean IsOpposite(const gp_Ax1& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsOpposite(theOther.vdir, theAngularTolerance);
  }

  //! True when the directions are parallel or opposite within theAngularTolerance.
  Standard_Boolean IsParallel(const gp_Ax1& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsParallel(theOther.vdir, theAngularTolerance);
  }

  //! The angle between the two directions, in [0, pi].
  Standard_Real Angle(const gp_Ax1& theOther) const { return vdir.Angle(theOther.vdir); }

  //! Flips the direction.
  void Reverse() { vdir.Reverse(); }

  //! A copy with the direction flipped.
  Standard_NODISCARD gp_Ax1 Reversed() const
  {
    gp_Dir aFlipped = vdir.Reversed();
    return gp_Ax1(loc, aFlipped);
  }

  //! Point reflection through P: the location is mirrored, the direction flipped.
  Standard_EXPORT void Mirror(const gp_Pnt& P);

  //! A copy reflected through the point P.
  Standard_NODISCARD Standard_EXPORT gp_Ax1 Mirrored(const gp_Pnt& P) const;

  //! Reflection about the axis A1 (a half-turn around it).
  Standard_EXPORT void Mirror(const gp_Ax1& A1);

  //! A copy reflected about the axis A1.
  Standard_NODISCARD Standard_EXPORT gp_Ax1 Mirrored(const gp_Ax1& A1) const;

  //! Reflection in the plane through A2's location normal to A2's main direction.
  Standard_EXPORT void Mirror(const gp_Ax2& A2);

  //! A copy reflected in the plane of A2.
  Standard_NODISCARD Standard_EXPORT gp_Ax1 Mirrored(const gp_Ax2& A2) const;

  //! Turns the whole axis (point and direction) by theAngRad radians about the line theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAngRad)
  {
    loc.Rotate(theA1, theAngRad);
    vdir.Rotate(theA1, theAngRad);
  }

  //! A copy rotated by theAngRad radians around theA1.
  Standard_NODISCARD gp_Ax1 Rotated(const gp_Ax1& theA1, const Standard_Real theAngRad) const
  {
    gp_Ax1 aCopy = *this;
    aCopy.Rotate(theA1, theAngRad);
    return aCopy;
  }

  //! Scales the location about theP by theS; a negative factor also flips the direction.
  void Scale(const gp_Pnt& theP, const Standard_Real theS)
  {
    loc.Scale(theP, theS);
    if (theS < 0.0)
    {
      vdir.Reverse();
    }
  }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Ax1 Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Ax1 aCopy = *this;
    aCopy.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the location (as a point) and to the direction (as a direction).
  void Transform(const gp_Trsf& theT)
  {
    loc.Transform(theT);
    vdir.Transform(theT);
  }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Ax1 Transformed(const gp_Trsf& theT) const
  {
    gp_Ax1 aCopy = *this;
    aCopy.Transform(theT);
    return aCopy;
  }

  //! Moves the location by theV.
  void Translate(const gp_Vec& theV) { loc.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Ax1 Translated(const gp_Vec& theV) const
  {
    gp_Ax1 aCopy = *this;
    aCopy.loc.Translate(theV);
    return aCopy;
  }

  //! Moves the location by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { loc.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Ax1 Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Ax1 aCopy = *this;
    aCopy.loc.Translate(theP1, theP2);
    return aCopy;
  }

  //! Writes "Location" and "Direction" as JSON fields; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads the fields written by DumpJson starting at theStreamPos; false when they are not there.
  //! Throws Standard_ConstructionError for a null direction.
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

private:
  gp_Pnt loc;
  gp_Dir vdir;
};

TKMATHLITE_NS_END

#endif
