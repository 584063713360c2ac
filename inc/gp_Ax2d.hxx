// TKMath-lite: gp_Ax2d, an axis of the plane (a point and a direction).
#ifndef TKMathLite_gp_Ax2d_hxx
#define TKMathLite_gp_Ax2d_hxx

#include "gp_Pnt2d.hxx"
#include "gp_Dir2d.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf2d;
class gp_Vec2d;

//! An oriented line of the plane: a location and a unit direction.
class gp_Ax2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The axis through (0, 0) along (1, 0).
  gp_Ax2d() : loc(0., 0.) {}

  //! The axis through theP along theV.
  gp_Ax2d(const gp_Pnt2d& theP, const gp_Dir2d& theV) : loc(theP), vdir(theV) {}

  //! Replaces the location.
  void SetLocation(const gp_Pnt2d& theP) { loc = theP; }

  //! Replaces the direction.
  void SetDirection(const gp_Dir2d& theV) { vdir = theV; }

  const gp_Pnt2d& Location() const { return loc; }
  const gp_Dir2d& Direction() const { return vdir; }

  //! True when the directions are parallel within theAngularTolerance (either sense) and each location is
  //! within theLinearTolerance of the other axis's line; never throws.
  Standard_EXPORT Standard_Boolean IsCoaxial(const gp_Ax2d& theOther, const Standard_Real theAngularTolerance,
                                             const Standard_Real theLinearTolerance) const;

  //! True when the directions are normal within theAngularTolerance.
  Standard_Boolean IsNormal(const gp_Ax2d& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsNormal(theOther.vdir, theAngularTolerance);
  }

  //! True when the directions are opposite within theAngularTolerance.
  Standard_Boolean IsOpposite(const gp_Ax2d& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsOpposite(theOther.vdir, theAngularTolerance);
  }

  //! True when the directions are parallel (either sense) within theAngularTolerance.
  Standard_Boolean IsParallel(const gp_Ax2d& theOther, const Standard_Real theAngularTolerance) const
  {
    return vdir.IsParallel(theOther.vdir, theAngularTolerance);
  }

  //! The signed angle from this direction to theOther's, in [-pi, pi].
  Standard_Real Angle(const gp_Ax2d& theOther) const { return vdir.Angle(theOther.vdir); }

  //! Reverses the direction.
  void Reverse() { vdir.Reverse(); }

  //! A copy with the direction reversed.
  Standard_NODISCARD gp_Ax2d Reversed() const
  {
    gp_Ax2d aReversed = *this;
    aReversed.Reverse();
    return aReversed;
  }

  //! Reflects this through the point theP: the location is mirrored, the direction reversed.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Ax2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflects this in the line theA (location and direction).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Ax2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns this about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng)
  {
    loc.Rotate(theP, theAng);
    vdir.Rotate(theAng);
  }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Ax2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Ax2d aTurned = *this;
    aTurned.Rotate(theP, theAng);
    return aTurned;
  }

  //! Scales the location about theP by theS; a negative theS reverses the direction.
  Standard_EXPORT void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Ax2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
  {
    gp_Ax2d aScaled = *this;
    aScaled.Scale(theP, theS);
    return aScaled;
  }

  //! Applies theT to the location and to the direction.
  void Transform(const gp_Trsf2d& theT)
  {
    loc.Transform(theT);
    vdir.Transform(theT);
  }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Ax2d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Ax2d aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Moves the location by theV.
  void Translate(const gp_Vec2d& theV) { loc.Translate(theV); }

  //! A copy with the location moved by theV.
  Standard_NODISCARD gp_Ax2d Translated(const gp_Vec2d& theV) const
  {
    gp_Ax2d aMoved = *this;
    (aMoved.loc).Translate(theV);
    return aMoved;
  }

  //! Moves the location by the vector from theP1 to theP2 (adds theP2, then subtracts theP1).
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { loc.Translate(theP1, theP2); }

  //! A copy with the location moved by the vector theP2 - theP1 (computed first, then added).
  Standard_NODISCARD gp_Ax2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Ax2d aMoved = *this;
    (aMoved.loc).Translate(gp_Vec2d(theP1, theP2));
    return aMoved;
  }

  //! Writes "className": "gp_Ax2d", then, unless theDepth is 0, the location and the direction as nested
  //! records "loc" and "vdir" (their numbers always in the default 6-digit format).
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_Pnt2d loc;
  gp_Dir2d vdir;
};

TKMATHLITE_NS_END

#endif
