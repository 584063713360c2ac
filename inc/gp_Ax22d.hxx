// TKMath-lite: gp_Ax22d, a frame of the plane (an origin and two directions, of either sense).
#ifndef TKMathLite_gp_Ax22d_hxx
#define TKMathLite_gp_Ax22d_hxx

#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A plane coordinate system: a location, an X direction and a Y direction a quarter turn from it, counter-
//! clockwise (direct sense) or clockwise. The setters keep Y normal to X; mirrors and transformations move
//! both as they are.
class gp_Ax22d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The direct frame at (0, 0) with X (1, 0) and Y (0, 1).
  TKMATHLITE_CHECKED_INLINE gp_Ax22d() : vydir(0., 1.) {}

  //! The frame at theP with X = theVx, and Y normal to it on the side of theVy (counter-clockwise when
  //! theVx ^ theVy >= 0, which includes parallel directions).
  TKMATHLITE_CHECKED_INLINE gp_Ax22d(const gp_Pnt2d& theP, const gp_Dir2d& theVx, const gp_Dir2d& theVy)
      : point(theP), vydir(theVy), vxdir(theVx)
  {
    const Standard_Real aSense = theVx.Crossed(theVy);
    if (aSense >= 0.0)
    {
      vydir.SetCoord(-vxdir.Y(), vxdir.X());
    }
    else
    {
      vydir.SetCoord(vxdir.Y(), -vxdir.X());
    }
  }

  //! The frame at theP with X = theV and Y a quarter turn counter-clockwise from it (clockwise when
  //! theIsSense is false).
  TKMATHLITE_CHECKED_INLINE gp_Ax22d(const gp_Pnt2d& theP, const gp_Dir2d& theV,
                                     const Standard_Boolean theIsSense = Standard_True)
      : point(theP), vxdir(theV)
  {
    if (theIsSense)
    {
      vydir.SetCoord(-theV.Y(), theV.X());
    }
    else
    {
      vydir.SetCoord(theV.Y(), -theV.X());
    }
  }

  //! The frame at theA's location with X along theA, Y as in the constructor above.
  TKMATHLITE_CHECKED_INLINE gp_Ax22d(const gp_Ax2d& theA, const Standard_Boolean theIsSense = Standard_True)
      : point(theA.Location()), vxdir(theA.Direction())
  {
    if (theIsSense)
    {
      vydir.SetCoord(-vxdir.Y(), vxdir.X());
    }
    else
    {
      vydir.SetCoord(vxdir.Y(), -vxdir.X());
    }
  }

  //! Copies the location and both directions of theA1.
  void SetAxis(const gp_Ax22d& theA1)
  {
    point = theA1.Location();
    vxdir = theA1.XDirection();
    vydir = theA1.YDirection();
  }

  //! Moves the origin and the X direction onto theA1, Y renewed normal to it in the frame's sense.
  void SetXAxis(const gp_Ax2d& theA1);

  //! Moves the origin and the Y direction onto theA1, X renewed normal to it in the frame's sense.
  void SetYAxis(const gp_Ax2d& theA1);

  //! Replaces the origin.
  void SetLocation(const gp_Pnt2d& theP) { point = theP; }

  //! Replaces X by theVx, Y renewed normal to it in the frame's sense.
  void SetXDirection(const gp_Dir2d& theVx);

  //! Replaces Y by theVy, X renewed normal to it in the frame's sense.
  void SetYDirection(const gp_Dir2d& theVy);

  //! The axis through the origin along X.
  gp_Ax2d XAxis() const { return gp_Ax2d(point, vxdir); }

  //! The axis through the origin along Y.
  gp_Ax2d YAxis() const { return gp_Ax2d(point, vydir); }

  const gp_Pnt2d& Location() const { return point; }
  const gp_Dir2d& XDirection() const { return vxdir; }
  const gp_Dir2d& YDirection() const { return vydir; }

  //! Reflects this through the point theP: the origin is mirrored, both directions reversed.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Ax22d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflects this in the line theA (the sense of the frame changes).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Ax22d Mirrored(const gp_Ax2d& theA) const;

  //! Turns this about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng);

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Ax22d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Ax22d aTurned = *this;
    aTurned.Rotate(theP, theAng);
    return aTurned;
  }

  //! Scales the origin about theP by theS; a negative theS reverses both directions.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Ax22d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
  {
    gp_Ax22d aScaled = *this;
    aScaled.Scale(theP, theS);
    return aScaled;
  }

  //! Applies theT to the origin and to both directions.
  void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Ax22d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Ax22d aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Moves the origin by theV.
  void Translate(const gp_Vec2d& theV) { point.Translate(theV); }

  //! A copy with the origin moved by theV.
  Standard_NODISCARD gp_Ax22d Translated(const gp_Vec2d& theV) const
  {
    gp_Ax22d aMoved = *this;
    aMoved.Translate(theV);
    return aMoved;
  }

  //! Moves the origin by the vector from theP1 to theP2 (adds theP2, then subtracts theP1).
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { point.Translate(theP1, theP2); }

  //! A copy with the origin moved as Translate(theP1, theP2) does.
  Standard_NODISCARD gp_Ax22d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Ax22d aMoved = *this;
    aMoved.Translate(theP1, theP2);
    return aMoved;
  }

  //! Writes the records "Location", "XAxis" and "YAxis" (the origin and the two directions) with the
  //! stream's own number format; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_Pnt2d point;
  gp_Dir2d vydir;
  gp_Dir2d vxdir;
};

TKMATHLITE_CHECKED_INLINE void gp_Ax22d::SetXAxis(const gp_Ax2d& theA1)
{
  const Standard_Boolean isDirect = (vxdir.Crossed(vydir)) >= 0.0;
  point = theA1.Location();
  vxdir = theA1.Direction();
  if (isDirect)
  {
    vydir.SetCoord(-vxdir.Y(), vxdir.X());
  }
  else
  {
    vydir.SetCoord(vxdir.Y(), -vxdir.X());
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax22d::SetYAxis(const gp_Ax2d& theA1)
{
  const Standard_Boolean isDirect = (vxdir.Crossed(vydir)) >= 0.0;
  point = theA1.Location();
  vydir = theA1.Direction();
  if (isDirect)
  {
    vxdir.SetCoord(vydir.Y(), -vydir.X());
  }
  else
  {
    vxdir.SetCoord(-vydir.Y(), vydir.X());
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax22d::SetXDirection(const gp_Dir2d& theVx)
{
  const Standard_Boolean isDirect = (vxdir.Crossed(vydir)) >= 0.0;
  vxdir = theVx;
  if (isDirect)
  {
    vydir.SetCoord(-theVx.Y(), theVx.X());
  }
  else
  {
    vydir.SetCoord(theVx.Y(), -theVx.X());
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax22d::SetYDirection(const gp_Dir2d& theVy)
{
  const Standard_Boolean isDirect = (vxdir.Crossed(vydir)) >= 0.0;
  vydir = theVy;
  if (isDirect)
  {
    vxdir.SetCoord(theVy.Y(), -theVy.X());
  }
  else
  {
    vxdir.SetCoord(-theVy.Y(), theVy.X());
  }
}

inline void gp_Ax22d::Rotate(const gp_Pnt2d& theP, const Standard_Real theAng)
{
  gp_Pnt2d anOrigin = point;
  anOrigin.Rotate(theP, theAng);
  point = anOrigin;
  vxdir.Rotate(theAng);
  vydir.Rotate(theAng);
}

inline void gp_Ax22d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  gp_Pnt2d anOrigin = point;
  anOrigin.Scale(theP, theS);
  point = anOrigin;
  if (theS < 0.0)
  {
    vxdir.Reverse();
    vydir.Reverse();
  }
}

inline void gp_Ax22d::Transform(const gp_Trsf2d& theT)
{
  gp_Pnt2d anOrigin = point;
  anOrigin.Transform(theT);
  point = anOrigin;
  vxdir.Transform(theT);
  vydir.Transform(theT);
}

TKMATHLITE_NS_END

#endif
