// TKMath-lite: gp_Elips, an ellipse in 3D space, carried by a gp_Ax2.
#ifndef TKMathLite_gp_Elips_hxx
#define TKMathLite_gp_Elips_hxx

#include "Standard_ConstructionError.hxx"
#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

//! An ellipse in the XY plane of its frame, centred on its location, the major
//! axis along X and the minor one along Y (major radius >= minor radius >= 0).
//! The default ellipse has the standard frame, major radius RealLast() and
//! minor radius RealSmall().
class gp_Elips
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, major radius RealLast(), minor radius RealSmall(): a
  //! placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Elips() : majorRadius(RealLast()), minorRadius(RealSmall()) {}

  //! The ellipse of the given radii in the XY plane of theA2, major axis along
  //! X. Standard_ConstructionError when the minor radius is negative or beyond
  //! the major one.
  TKMATHLITE_CHECKED_INLINE gp_Elips(const gp_Ax2& theA2, const Standard_Real theMajorRadius,
                                     const Standard_Real theMinorRadius)
      : pos(theA2), majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < theMinorRadius,
                                        "gp_Elips() - radii out of order or negative");
  }

  //! Moves the axis to theA1, keeping X as close as it can; when theA1 runs
  //! along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the centre to theP.
  void SetLocation(const gp_Pnt& theP) { pos.SetLocation(theP); }

  //! Changes the major radius; Standard_ConstructionError when it is below the
  //! minor radius.
  TKMATHLITE_CHECKED_INLINE void SetMajorRadius(const Standard_Real theMajorRadius)
  {
    Standard_ConstructionError_Raise_if(theMajorRadius < minorRadius,
                                        "gp_Elips::SetMajorRadius() - below the minor radius");
    majorRadius = theMajorRadius;
  }

  //! Changes the minor radius; Standard_ConstructionError when it is negative
  //! or beyond the major radius.
  TKMATHLITE_CHECKED_INLINE void SetMinorRadius(const Standard_Real theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || majorRadius < theMinorRadius,
                                        "gp_Elips::SetMinorRadius() - negative or beyond the major radius");
    minorRadius = theMinorRadius;
  }

  //! Replaces the frame.
  void SetPosition(const gp_Ax2& theA2) { pos = theA2; }

  //! The enclosed area, pi * a * b.
  Standard_Real Area() const { return M_PI * majorRadius * minorRadius; }

  //! The axis: the centre and the main direction.
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The directrix on the positive X side, at a / e from the centre, along Y.
  //! Standard_ConstructionError for an eccentricity at or below
  //! gp::Resolution() (a circle).
  gp_Ax1 Directrix1() const;

  //! The directrix on the negative X side. Standard_ConstructionError for a
  //! circle.
  gp_Ax1 Directrix2() const;

  //! sqrt(a * a - b * b) / a, in [0, 1); 0 for a null major radius.
  Standard_Real Eccentricity() const;

  //! The distance between the foci, 2 * sqrt(a * a - b * b).
  Standard_Real Focal() const { return 2.0 * __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius); }

  //! The focus on the positive X side.
  gp_Pnt Focus1() const;

  //! The focus on the negative X side.
  gp_Pnt Focus2() const;

  //! The centre.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The major radius a.
  Standard_Real MajorRadius() const { return majorRadius; }

  //! The minor radius b.
  Standard_Real MinorRadius() const { return minorRadius; }

  //! The parameter (semi-latus rectum) b * b / a; 0 for a null major radius.
  Standard_Real Parameter() const;

  //! The frame.
  const gp_Ax2& Position() const { return pos; }

  //! The major axis: through the centre along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The minor axis: through the centre along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Elips Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Elips Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Elips Mirrored(const gp_Ax2& theA2) const;

  //! Turns the ellipse by theAng radians about theA1.
  TKMATHLITE_CHECKED_INLINE void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Elips Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Elips aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; both radii are multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Elips Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; both radii are multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Elips Transformed(const gp_Trsf& theT) const;

  //! Moves the ellipse by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Elips Translated(const gp_Vec& theV) const
  {
    gp_Elips aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the ellipse by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Elips Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Elips aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax2 pos;
  Standard_Real majorRadius;
  Standard_Real minorRadius;
};

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Elips::Directrix1() const
{
  Standard_Real anE = Eccentricity();
  Standard_ConstructionError_Raise_if(anE <= gp::Resolution(), "gp_Elips::Directrix1() - a circle has no directrix");
  gp_XYZ anOrigin = pos.XDirection().XYZ();
  anOrigin.Multiply(majorRadius / anE);
  anOrigin.Add(pos.Location().XYZ());
  return gp_Ax1(gp_Pnt(anOrigin), pos.YDirection());
}

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Elips::Directrix2() const
{
  Standard_Real anE = Eccentricity();
  Standard_ConstructionError_Raise_if(anE <= gp::Resolution(), "gp_Elips::Directrix2() - a circle has no directrix");
  gp_XYZ anOrigin = pos.XDirection().XYZ();
  anOrigin.Multiply(-majorRadius / anE);
  anOrigin.Add(pos.Location().XYZ());
  return gp_Ax1(gp_Pnt(anOrigin), pos.YDirection());
}

inline Standard_Real gp_Elips::Eccentricity() const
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

inline gp_Pnt gp_Elips::Focus1() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius);
  const gp_Pnt& aCentre = pos.Location();
  const gp_Dir& aMajorDir = pos.XDirection();
  return gp_Pnt(aCentre.X() + aC * aMajorDir.X(), aCentre.Y() + aC * aMajorDir.Y(), aCentre.Z() + aC * aMajorDir.Z());
}

inline gp_Pnt gp_Elips::Focus2() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius - minorRadius * minorRadius);
  const gp_Pnt& aCentre = pos.Location();
  const gp_Dir& aMajorDir = pos.XDirection();
  return gp_Pnt(aCentre.X() - aC * aMajorDir.X(), aCentre.Y() - aC * aMajorDir.Y(), aCentre.Z() - aC * aMajorDir.Z());
}

inline Standard_Real gp_Elips::Parameter() const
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

inline void gp_Elips::Scale(const gp_Pnt& theP, const Standard_Real theS)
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

inline gp_Elips gp_Elips::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Elips aCopy = *this;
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

TKMATHLITE_CHECKED_INLINE void gp_Elips::Transform(const gp_Trsf& theT)
{
  majorRadius *= theT.ScaleFactor();
  if (majorRadius < 0)
  {
    majorRadius = -majorRadius;
  }
  minorRadius *= theT.ScaleFactor();
  if (minorRadius < 0)
  {
    minorRadius = -minorRadius;
  }
  pos.Transform(theT);
}

TKMATHLITE_CHECKED_INLINE gp_Elips gp_Elips::Transformed(const gp_Trsf& theT) const
{
  gp_Elips aCopy = *this;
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
