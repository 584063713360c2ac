// TKMath-lite: gp_Parab, a parabola in 3D space, carried by a gp_Ax2.
#ifndef TKMathLite_gp_Parab_hxx
#define TKMathLite_gp_Parab_hxx

#include "Standard_ConstructionError.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Lin.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

//! The parabola y^2 = 4 f x in the XY plane of its frame: the apex at the
//! frame's location, the axis of symmetry along X, f = the focal length (>= 0).
//! The default parabola has the focal length RealLast().
class gp_Parab
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame and the focal length RealLast(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Parab() : focalLength(RealLast()) {}

  //! The parabola of focal length theFocal in the XY plane of theA2, apex at
  //! its location, opening towards X. Standard_ConstructionError for a negative
  //! focal length.
  TKMATHLITE_CHECKED_INLINE gp_Parab(const gp_Ax2& theA2, const Standard_Real theFocal)
      : pos(theA2), focalLength(theFocal)
  {
    Standard_ConstructionError_Raise_if(theFocal < 0.0, "gp_Parab() - negative focal length");
  }

  //! The parabola of directrix theD and focus theF: the apex halfway between
  //! them, X from the directrix to the focus, Y along the directrix.
  //! Standard_ConstructionError for a focus on the directrix.
  gp_Parab(const gp_Ax1& theD, const gp_Pnt& theF);

  //! Moves the axis to theA1, keeping X as close as it can; when theA1 runs
  //! along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Changes the focal length; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetFocal(const Standard_Real theFocal)
  {
    Standard_ConstructionError_Raise_if(theFocal < 0.0, "gp_Parab::SetFocal() - negative focal length");
    focalLength = theFocal;
  }

  //! Moves the apex to theP.
  void SetLocation(const gp_Pnt& theP) { pos.SetLocation(theP); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax2& theA2) { pos = theA2; }

  //! The axis: the apex and the main direction (normal to the parabola's
  //! plane).
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The directrix: the line along Y at distance f from the apex on the
  //! negative X side.
  gp_Ax1 Directrix() const;

  //! The focal length f (apex to focus).
  Standard_Real Focal() const { return focalLength; }

  //! The focus, at f from the apex along X.
  gp_Pnt Focus() const;

  //! The apex.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The parameter 2 f (focus to directrix).
  Standard_Real Parameter() const { return 2.0 * focalLength; }

  //! The frame.
  const gp_Ax2& Position() const { return pos; }

  //! The axis of symmetry: through the apex along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The tangent at the apex: through it along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Parab Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Parab Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Parab Mirrored(const gp_Ax2& theA2) const;

  //! Turns the parabola by theAng radians about theA1.
  TKMATHLITE_CHECKED_INLINE void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Parab Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Parab aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the focal length is multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Parab Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; the focal length is multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Parab Transformed(const gp_Trsf& theT) const;

  //! Moves the parabola by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Parab Translated(const gp_Vec& theV) const
  {
    gp_Parab aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the parabola by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Parab Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Parab aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax2 pos;
  Standard_Real focalLength;
};

TKMATHLITE_CHECKED_INLINE gp_Parab::gp_Parab(const gp_Ax1& theD, const gp_Pnt& theF)
{
  gp_Lin aDirectrix(theD);
  focalLength = aDirectrix.Distance(theF) / 2.;
  gp_Ax1 aToFocus = aDirectrix.Normal(theF).Position();
  gp_Ax1 anAlong = aDirectrix.Position();
  const gp_Dir& aToFocusDir = aToFocus.Direction();
  pos = gp_Ax2(gp_Pnt(theF.X() - focalLength * aToFocusDir.X(), theF.Y() - focalLength * aToFocusDir.Y(),
                      theF.Z() - focalLength * aToFocusDir.Z()),
               aToFocus.Direction().Crossed(anAlong.Direction()), aToFocus.Direction());
}

inline gp_Ax1 gp_Parab::Directrix() const
{
  const gp_Pnt& anApex = pos.Location();
  const gp_Dir& anAxisDir = pos.XDirection();
  gp_Pnt aP(anApex.X() - focalLength * anAxisDir.X(), anApex.Y() - focalLength * anAxisDir.Y(),
            anApex.Z() - focalLength * anAxisDir.Z());
  return gp_Ax1(aP, pos.YDirection());
}

inline gp_Pnt gp_Parab::Focus() const
{
  const gp_Pnt& anApex = pos.Location();
  const gp_Dir& anAxisDir = pos.XDirection();
  return gp_Pnt(anApex.X() + focalLength * anAxisDir.X(), anApex.Y() + focalLength * anAxisDir.Y(),
                anApex.Z() + focalLength * anAxisDir.Z());
}

inline void gp_Parab::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  focalLength *= theS;
  if (focalLength < 0)
  {
    focalLength = -focalLength;
  }
  pos.Scale(theP, theS);
}

inline gp_Parab gp_Parab::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Parab aCopy = *this;
  aCopy.focalLength *= theS;
  if (aCopy.focalLength < 0)
  {
    aCopy.focalLength = -aCopy.focalLength;
  }
  aCopy.pos.Scale(theP, theS);
  return aCopy;
}

TKMATHLITE_CHECKED_INLINE void gp_Parab::Transform(const gp_Trsf& theT)
{
  focalLength *= theT.ScaleFactor();
  if (focalLength < 0)
  {
    focalLength = -focalLength;
  }
  pos.Transform(theT);
}

TKMATHLITE_CHECKED_INLINE gp_Parab gp_Parab::Transformed(const gp_Trsf& theT) const
{
  gp_Parab aCopy = *this;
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
