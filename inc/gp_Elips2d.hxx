// TKMath-lite: gp_Elips2d, an ellipse of the plane, carried by a gp_Ax22d.
#ifndef TKMathLite_gp_Elips2d_hxx
#define TKMathLite_gp_Elips2d_hxx

#include "gp.hxx"
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! An ellipse of the plane centred on its frame's location, the major axis along X, the minor one along
//! Y (major radius >= minor radius >= 0); the frame's sense orients it. The default ellipse has the
//! standard frame, major radius RealLast() and minor radius RealSmall().
class gp_Elips2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, major radius RealLast(), minor radius RealSmall(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Elips2d() : majorRadius(RealLast()), minorRadius(RealSmall()) {}

  //! The ellipse centred on theMajorAxis's location, major axis along it, counter-clockwise when theIsSense
  //! is true. Standard_ConstructionError when the minor radius is negative or beyond the major one.
  TKMATHLITE_CHECKED_INLINE gp_Elips2d(const gp_Ax2d& theMajorAxis, const Standard_Real theMajorRadius,
                                       const Standard_Real theMinorRadius,
                                       const Standard_Boolean theIsSense = Standard_True)
      : majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    pos = gp_Ax22d(theMajorAxis, theIsSense);
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < theMinorRadius,
                                        "gp_Elips2d() - radii out of order or negative");
  }

  //! The ellipse of the given radii in the frame theA. Standard_ConstructionError when the minor radius is
  //! negative or beyond the major one.
  TKMATHLITE_CHECKED_INLINE gp_Elips2d(const gp_Ax22d& theA, const Standard_Real theMajorRadius,
                                       const Standard_Real theMinorRadius)
      : pos(theA), majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < theMinorRadius,
                                        "gp_Elips2d() - radii out of order or negative");
  }

  //! Moves the centre to theP.
  void SetLocation(const gp_Pnt2d& theP) { pos.SetLocation(theP); }

  //! Changes the major radius; Standard_ConstructionError when it is below the minor radius.
  TKMATHLITE_CHECKED_INLINE void SetMajorRadius(const Standard_Real theMajorRadius)
  {
    Standard_ConstructionError_Raise_if(theMajorRadius < minorRadius,
                                        "gp_Elips2d::SetMajorRadius() - below the minor radius");
    majorRadius = theMajorRadius;
  }

  //! Changes the minor radius; Standard_ConstructionError when it is negative or beyond the major radius.
  TKMATHLITE_CHECKED_INLINE void SetMinorRadius(const Standard_Real theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || majorRadius < theMinorRadius,
                                        "gp_Elips2d::SetMinorRadius() - negative or beyond the major radius");
    minorRadius = theMinorRadius;
  }

  //! Replaces the frame.
  void SetAxis(const gp_Ax22d& theA) { pos.SetAxis(theA); }

  //! Moves the centre and X onto theA; Y is renewed normal to X in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetXAxis(const gp_Ax2d& theA) { pos.SetXAxis(theA); }

  //! Moves the centre and Y onto theA; X is renewed normal to Y in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetYAxis(const gp_Ax2d& theA) { pos.SetYAxis(theA); }

  //! The enclosed area, pi * a * b.
  Standard_Real Area() const { return M_PI * majorRadius * minorRadius; }

  //! The implicit equation A x^2 + B y^2 + 2C xy + 2D x + 2E y + F = 0 in the plane's coordinates. Both
  //! radii at most sqrt(gp::Resolution()): all six are 0; a null minor radius only: the doubled major axis.
  Standard_EXPORT void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                                    Standard_Real& theE, Standard_Real& theF) const;

  //! The directrix on the positive X side, at a / e from the centre, along Y. Standard_ConstructionError for
  //! an eccentricity at or below gp::Resolution() (a circle).
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Directrix1() const;

  //! The directrix on the negative X side. Standard_ConstructionError for a circle.
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Directrix2() const;

  //! sqrt(a * a - b * b) / a, in [0, 1); 0 for a null major radius.
  Standard_Real Eccentricity() const;

  //! The distance between the foci, 2 * sqrt(a * a - b * b).
  Standard_Real Focal() const { return 2.0 * __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius); }

  //! The focus on the positive X side.
  gp_Pnt2d Focus1() const;

  //! The focus on the negative X side.
  gp_Pnt2d Focus2() const;

  //! The centre.
  const gp_Pnt2d& Location() const { return pos.Location(); }

  //! The major radius a.
  Standard_Real MajorRadius() const { return majorRadius; }

  //! The minor radius b.
  Standard_Real MinorRadius() const { return minorRadius; }

  //! The parameter (semi-latus rectum) b * b / a; 0 for a null major radius.
  Standard_Real Parameter() const;

  //! The frame.
  const gp_Ax22d& Axis() const { return pos; }

  //! The major axis: through the centre along X.
  gp_Ax2d XAxis() const { return pos.XAxis(); }

  //! The minor axis: through the centre along Y.
  gp_Ax2d YAxis() const { return pos.YAxis(); }

  //! Reverses the orientation: Y is flipped (and renormalised), X and the centre are kept.
  TKMATHLITE_CHECKED_INLINE void Reverse()
  {
    gp_Dir2d aFlipped = pos.YDirection();
    aFlipped.Reverse();
    pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  }

  //! A copy of reversed orientation.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Elips2d Reversed() const;

  //! True when the frame is direct (X ^ Y >= 0).
  Standard_Boolean IsDirect() const { return (pos.XDirection().Crossed(pos.YDirection())) >= 0.0; }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Elips2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflection in the line theA (the orientation changes).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Elips2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns the ellipse about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng) { pos.Rotate(theP, theAng); }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Elips2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Elips2d aCopy = *this;
    aCopy.pos.Rotate(theP, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; both radii are multiplied by |theS|.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Elips2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const;

  //! Applies theT; both radii are multiplied by |scale factor| (taken once, before the products).
  void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT (each radius multiplied by the scale factor, then made non-negative).
  Standard_NODISCARD gp_Elips2d Transformed(const gp_Trsf2d& theT) const;

  //! Moves the ellipse by theV.
  void Translate(const gp_Vec2d& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Elips2d Translated(const gp_Vec2d& theV) const
  {
    gp_Elips2d aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the ellipse by the vector from theP1 to theP2.
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Elips2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Elips2d aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax22d pos;
  Standard_Real majorRadius;
  Standard_Real minorRadius;
};

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Elips2d::Directrix1() const
{
  Standard_Real anE = Eccentricity();
  Standard_ConstructionError_Raise_if(anE <= gp::Resolution(), "gp_Elips2d::Directrix1() - a circle has no directrix");
  gp_XY anOrigin = pos.XDirection().XY();
  anOrigin.Multiply(majorRadius / anE);
  anOrigin.Add(pos.Location().XY());
  return gp_Ax2d(gp_Pnt2d(anOrigin), gp_Dir2d(pos.YDirection()));
}

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Elips2d::Directrix2() const
{
  Standard_Real anE = Eccentricity();
  Standard_ConstructionError_Raise_if(anE <= gp::Resolution(), "gp_Elips2d::Directrix2() - a circle has no directrix");
  gp_XY anOrigin = pos.XDirection().XY();
  anOrigin.Multiply(-majorRadius / anE);
  anOrigin.Add(pos.Location().XY());
  return gp_Ax2d(gp_Pnt2d(anOrigin), gp_Dir2d(pos.YDirection()));
}

inline Standard_Real gp_Elips2d::Eccentricity() const
{
  if (majorRadius == 0.0)
  {
    return 0.0;
  }
  else
  {
    return __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius) / majorRadius;
  }
}

inline gp_Pnt2d gp_Elips2d::Focus1() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius);
  const gp_Pnt2d& aCentre = pos.Location();
  const gp_Dir2d& aMajorDir = pos.XDirection();
  return gp_Pnt2d(aCentre.X() + aC * aMajorDir.X(), aCentre.Y() + aC * aMajorDir.Y());
}

inline gp_Pnt2d gp_Elips2d::Focus2() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius);
  const gp_Pnt2d& aCentre = pos.Location();
  const gp_Dir2d& aMajorDir = pos.XDirection();
  return gp_Pnt2d(aCentre.X() - aC * aMajorDir.X(), aCentre.Y() - aC * aMajorDir.Y());
}

inline void gp_Elips2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  majorRadius *= theS;
  if (majorRadius < 0)
  {
    majorRadius = -majorRadius;
  }
  minorRadius *= theS;
  if (minorRadius < 0)
  {
    minorRadius = -minorRadius;
  }
  pos.Scale(theP, theS);
}

inline gp_Elips2d gp_Elips2d::Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
{
  gp_Elips2d aCopy = *this;
  aCopy.majorRadius *= theS;
  if (aCopy.majorRadius < 0)
  {
    aCopy.majorRadius = -aCopy.majorRadius;
  }
  aCopy.minorRadius *= theS;
  if (aCopy.minorRadius < 0)
  {
    aCopy.minorRadius = -aCopy.minorRadius;
  }
  aCopy.pos.Scale(theP, theS);
  return aCopy;
}

inline Standard_Real gp_Elips2d::Parameter() const
{
  if (majorRadius == 0.0)
  {
    return 0.0;
  }
  else
  {
    return (minorRadius * minorRadius) / majorRadius;
  }
}

TKMATHLITE_CHECKED_INLINE gp_Elips2d gp_Elips2d::Reversed() const
{
  gp_Elips2d aCopy = *this;
  gp_Dir2d aFlipped = pos.YDirection();
  aFlipped.Reverse();
  aCopy.pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  return aCopy;
}

inline void gp_Elips2d::Transform(const gp_Trsf2d& theT)
{
  Standard_Real aScale = theT.ScaleFactor();
  if (aScale < 0.0)
  {
    aScale = -aScale;
  }
  majorRadius *= aScale;
  minorRadius *= aScale;
  pos.Transform(theT);
}

inline gp_Elips2d gp_Elips2d::Transformed(const gp_Trsf2d& theT) const
{
  gp_Elips2d aCopy = *this;
  aCopy.majorRadius *= theT.ScaleFactor();
  if (aCopy.majorRadius < 0)
  {
    aCopy.majorRadius = -aCopy.majorRadius;
  }
  aCopy.minorRadius *= theT.ScaleFactor();
  if (aCopy.minorRadius < 0)
  {
    aCopy.minorRadius = -aCopy.minorRadius;
  }
  aCopy.pos.Transform(theT);
  return aCopy;
}

TKMATHLITE_NS_END

#endif
