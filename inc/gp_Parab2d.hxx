// TKMath-lite: gp_Parab2d, a parabola of the plane, carried by a gp_Ax22d.
#ifndef TKMathLite_gp_Parab2d_hxx
#define TKMathLite_gp_Parab2d_hxx

#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A parabola of the plane, y^2 = 4 f x in its frame: the apex at the frame's location, opening along X
//! (the mirror axis), the focus at f along X, the directrix at -f parallel to Y; the frame's sense orients
//! it. The default parabola has the standard frame and the focal length RealLast().
class gp_Parab2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, focal length RealLast(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Parab2d() : focalLength(RealLast()) {}

  //! The parabola with its apex on theMirrorAxis's location, opening along it, counter-clockwise when
  //! theSense is true. Standard_ConstructionError for a negative focal length (0 and NaN are accepted).
  TKMATHLITE_CHECKED_INLINE gp_Parab2d(const gp_Ax2d& theMirrorAxis, const Standard_Real theFocalLength,
                                       const Standard_Boolean theSense = Standard_True)
      : focalLength(theFocalLength)
  {
    pos = gp_Ax22d(theMirrorAxis, theSense);
    Standard_ConstructionError_Raise_if(theFocalLength < 0.0, "gp_Parab2d() - negative focal length");
  }

  //! The parabola of focal length theFocalLength in the frame theAxes. Standard_ConstructionError for a
  //! negative focal length.
  TKMATHLITE_CHECKED_INLINE gp_Parab2d(const gp_Ax22d& theAxes, const Standard_Real theFocalLength)
      : pos(theAxes), focalLength(theFocalLength)
  {
    Standard_ConstructionError_Raise_if(theFocalLength < 0.0, "gp_Parab2d() - negative focal length");
  }

  //! The parabola of directrix theDirectrix and focus theFocus: the apex halfway from the focus to its foot
  //! on the directrix, X towards the focus (the directrix turned by -pi/2, or +pi/2 when theSense is false,
  //! for a focus on the directrix), Y on the side of the directrix's direction. Standard_ConstructionError
  //! when that X is the null vector (a huge focus offset, or a null directrix direction).
  Standard_EXPORT gp_Parab2d(const gp_Ax2d& theDirectrix, const gp_Pnt2d& theFocus,
                             const Standard_Boolean theSense = Standard_True);

  //! Changes the focal length; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetFocal(const Standard_Real theFocal)
  {
    Standard_ConstructionError_Raise_if(theFocal < 0.0, "gp_Parab2d::SetFocal() - negative focal length");
    focalLength = theFocal;
  }

  //! Moves the apex to theP.
  void SetLocation(const gp_Pnt2d& theP) { pos.SetLocation(theP); }

  //! Moves the apex and X onto theA; Y is renewed normal to X in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetMirrorAxis(const gp_Ax2d& theA) { pos.SetXAxis(theA); }

  //! Replaces the frame.
  void SetAxis(const gp_Ax22d& theA) { pos.SetAxis(theA); }

  //! The implicit equation A x^2 + B y^2 + 2C xy + 2D x + 2E y + F = 0 in the plane's coordinates (for
  //! v^2 - 4 f u = 0 in the frame); a null focal length gives the doubled mirror axis.
  Standard_EXPORT void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                                    Standard_Real& theE, Standard_Real& theF) const;

  //! The directrix: through the apex minus f along X, parallel to Y.
  gp_Ax2d Directrix() const;

  //! The focal length f, apex to focus.
  Standard_Real Focal() const { return focalLength; }

  //! The focus: the apex plus f along X.
  gp_Pnt2d Focus() const
  {
    return gp_Pnt2d(pos.Location().X() + focalLength * pos.XDirection().X(),
                    pos.Location().Y() + focalLength * pos.XDirection().Y());
  }

  //! The apex.
  gp_Pnt2d Location() const { return pos.Location(); }

  //! The mirror (symmetry) axis: through the apex along X.
  gp_Ax2d MirrorAxis() const { return pos.XAxis(); }

  //! The frame.
  gp_Ax22d Axis() const { return pos; }

  //! The parameter (semi-latus rectum), 2 f.
  Standard_Real Parameter() const { return 2.0 * focalLength; }

  //! Reverses the orientation: Y is flipped (and renormalised), X and the apex are kept.
  TKMATHLITE_CHECKED_INLINE void Reverse()
  {
    gp_Dir2d aFlipped = pos.YDirection();
    aFlipped.Reverse();
    pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  }

  //! A copy of reversed orientation.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Parab2d Reversed() const;

  //! True when the frame is direct (X ^ Y >= 0).
  Standard_Boolean IsDirect() const { return (pos.XDirection().Crossed(pos.YDirection())) >= 0.0; }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Parab2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflection in the line theA (the orientation changes).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Parab2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns the parabola about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng) { pos.Rotate(theP, theAng); }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Parab2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Parab2d aCopy = *this;
    aCopy.pos.Rotate(theP, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the focal length is multiplied by |theS|.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Parab2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const;

  //! Applies theT; the focal length is multiplied by |scale factor|.
  void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Parab2d Transformed(const gp_Trsf2d& theT) const;

  //! Moves the parabola by theV.
  void Translate(const gp_Vec2d& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Parab2d Translated(const gp_Vec2d& theV) const
  {
    gp_Parab2d aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the parabola by the vector from theP1 to theP2.
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Parab2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Parab2d aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax22d pos;
  Standard_Real focalLength;
};

inline gp_Ax2d gp_Parab2d::Directrix() const
{
  gp_Pnt2d aFoot(pos.Location().X() - focalLength * pos.XDirection().X(),
                 pos.Location().Y() - focalLength * pos.XDirection().Y());
  gp_Dir2d aDir(pos.YDirection());
  return gp_Ax2d(aFoot, aDir);
}

TKMATHLITE_CHECKED_INLINE gp_Parab2d gp_Parab2d::Reversed() const
{
  gp_Parab2d aCopy = *this;
  gp_Dir2d aFlipped = pos.YDirection();
  aFlipped.Reverse();
  aCopy.pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  return aCopy;
}

inline void gp_Parab2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  focalLength *= theS;
  if (focalLength < 0)
  {
    focalLength = -focalLength;
  }
  pos.Scale(theP, theS);
}

inline gp_Parab2d gp_Parab2d::Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
{
  gp_Parab2d aCopy = *this;
  aCopy.focalLength *= theS;
  if (aCopy.focalLength < 0)
  {
    aCopy.focalLength = -aCopy.focalLength;
  }
  aCopy.pos.Scale(theP, theS);
  return aCopy;
}

inline void gp_Parab2d::Transform(const gp_Trsf2d& theT)
{
  focalLength *= theT.ScaleFactor();
  if (focalLength < 0)
  {
    focalLength = -focalLength;
  }
  pos.Transform(theT);
}

inline gp_Parab2d gp_Parab2d::Transformed(const gp_Trsf2d& theT) const
{
  gp_Parab2d aCopy = *this;
  aCopy.focalLength *= theT.ScaleFactor();
  if (aCopy.focalLength < 0)
  {
    aCopy.focalLength = -aCopy.focalLength;
  }
  aCopy.pos.Transform(theT);
  return aCopy;
}

TKMATHLITE_NS_END

#endif
