// TKMath-lite: gp_Hypr, one branch of a hyperbola in 3D space, carried by a
// gp_Ax2.
#ifndef TKMathLite_gp_Hypr_hxx
#define TKMathLite_gp_Hypr_hxx

#include "Standard_ConstructionError.hxx"
#include "Standard_DomainError.hxx"
#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

//! The branch of the hyperbola x^2 / a^2 - y^2 / b^2 = 1 on the positive X side
//! of its frame's XY plane, centred on the frame's location (a = major radius
//! along X, b = minor radius along Y, both >= 0; b may exceed a). The default
//! hyperbola has major radius RealLast() and minor radius RealFirst()
//! (negative).
class gp_Hypr
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, major radius RealLast(), minor radius RealFirst(): a
  //! placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Hypr() : majorRadius(RealLast()), minorRadius(RealFirst()) {}

  //! The branch of the given radii in the XY plane of theA2;
  //! Standard_ConstructionError for a negative radius.
  TKMATHLITE_CHECKED_INLINE gp_Hypr(const gp_Ax2& theA2, const Standard_Real theMajorRadius,
                                    const Standard_Real theMinorRadius)
      : pos(theA2), majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < 0.0, "gp_Hypr() - negative radius");
  }

  //! Moves the axis to theA1, keeping X as close as it can; when theA1 runs
  //! along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the centre to theP; the frame is rebuilt from the main and X
  //! directions.
  TKMATHLITE_CHECKED_INLINE void SetLocation(const gp_Pnt& theP)
  {
    pos = gp_Ax2(theP, pos.Direction(), pos.XDirection());
  }

  //! Changes the major radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetMajorRadius(const Standard_Real theMajorRadius)
  {
    Standard_ConstructionError_Raise_if(theMajorRadius < 0.0, "gp_Hypr::SetMajorRadius() - negative radius");
    majorRadius = theMajorRadius;
  }

  //! Changes the minor radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetMinorRadius(const Standard_Real theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0, "gp_Hypr::SetMinorRadius() - negative radius");
    minorRadius = theMinorRadius;
  }

  //! Replaces the frame.
  void SetPosition(const gp_Ax2& theA2) { pos = theA2; }

  //! The asymptote through the centre along a * X + b * Y.
  //! Standard_ConstructionError for a major radius at or below
  //! gp::Resolution().
  gp_Ax1 Asymptote1() const;

  //! The asymptote through the centre along a * X - b * Y.
  //! Standard_ConstructionError for a major radius at or below
  //! gp::Resolution().
  gp_Ax1 Asymptote2() const;

  //! The axis: the centre and the main direction.
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The conjugate branch on the positive Y side: X becomes Y, the radii swap.
  TKMATHLITE_CHECKED_INLINE gp_Hypr ConjugateBranch1() const
  {
    return gp_Hypr(gp_Ax2(pos.Location(), pos.Direction(), pos.YDirection()), minorRadius, majorRadius);
  }

  //! The conjugate branch on the negative Y side: X becomes -Y, the radii swap.
  TKMATHLITE_CHECKED_INLINE gp_Hypr ConjugateBranch2() const
  {
    gp_Dir aNewX = pos.YDirection();
    aNewX.Reverse();
    return gp_Hypr(gp_Ax2(pos.Location(), pos.Direction(), aNewX), minorRadius, majorRadius);
  }

  //! The directrix of this branch, at a / e from the centre, along Y
  //! (Standard_DomainError for a major radius at or below gp::Resolution()).
  gp_Ax1 Directrix1() const;

  //! The directrix of the other branch, at -a / e (Standard_DomainError as
  //! Directrix1).
  gp_Ax1 Directrix2() const;

  //! sqrt(a * a + b * b) / a, > 1; Standard_DomainError for a major radius at
  //! or below gp::Resolution().
  TKMATHLITE_CHECKED_INLINE Standard_Real Eccentricity() const
  {
    Standard_DomainError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr::Eccentricity() - null major radius");
    return __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius) / majorRadius;
  }

  //! The distance between the foci, 2 * sqrt(a * a + b * b).
  Standard_Real Focal() const { return 2.0 * __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius); }

  //! The focus of this branch.
  gp_Pnt Focus1() const;

  //! The focus of the other branch.
  gp_Pnt Focus2() const;

  //! The centre.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The major radius a.
  Standard_Real MajorRadius() const { return majorRadius; }

  //! The minor radius b.
  Standard_Real MinorRadius() const { return minorRadius; }

  //! The other branch (on the negative X side): X is reversed.
  TKMATHLITE_CHECKED_INLINE gp_Hypr OtherBranch() const
  {
    gp_Dir aNewX = pos.XDirection();
    aNewX.Reverse();
    return gp_Hypr(gp_Ax2(pos.Location(), pos.Direction(), aNewX), majorRadius, minorRadius);
  }

  //! The parameter (semi-latus rectum) b * b / a; Standard_DomainError for a
  //! major radius at or below gp::Resolution().
  TKMATHLITE_CHECKED_INLINE Standard_Real Parameter() const
  {
    Standard_DomainError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr::Parameter() - null major radius");
    return (minorRadius * minorRadius) / majorRadius;
  }

  //! The frame.
  const gp_Ax2& Position() const { return pos; }

  //! The major axis: through the centre along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The minor axis: through the centre along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Hypr Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Hypr Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Hypr Mirrored(const gp_Ax2& theA2) const;

  //! Turns the hyperbola by theAng radians about theA1.
  TKMATHLITE_CHECKED_INLINE void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Hypr Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Hypr aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; both radii are multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Hypr Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; both radii are multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Hypr Transformed(const gp_Trsf& theT) const;

  //! Moves the hyperbola by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Hypr Translated(const gp_Vec& theV) const
  {
    gp_Hypr aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the hyperbola by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Hypr Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Hypr aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax2 pos;
  Standard_Real majorRadius;
  Standard_Real minorRadius;
};

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Hypr::Asymptote1() const
{
  Standard_ConstructionError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr::Asymptote1() - null major radius");
  gp_Vec aSlope = gp_Vec(pos.YDirection());
  aSlope.Multiply(minorRadius / majorRadius);
  gp_Vec aDirection = gp_Vec(pos.XDirection());
  aDirection.Add(aSlope);
  return gp_Ax1(pos.Location(), gp_Dir(aDirection));
}

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Hypr::Asymptote2() const
{
  Standard_ConstructionError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr::Asymptote2() - null major radius");
  gp_Vec aSlope = gp_Vec(pos.YDirection());
  aSlope.Multiply(-minorRadius / majorRadius);
  gp_Vec aDirection = gp_Vec(pos.XDirection());
  aDirection.Add(aSlope);
  return gp_Ax1(pos.Location(), gp_Dir(aDirection));
}

inline gp_Pnt gp_Hypr::Focus1() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius);
  const gp_Pnt& aCentre = pos.Location();
  const gp_Dir& aMajorDir = pos.XDirection();
  return gp_Pnt(aCentre.X() + aC * aMajorDir.X(), aCentre.Y() + aC * aMajorDir.Y(), aCentre.Z() + aC * aMajorDir.Z());
}

inline gp_Pnt gp_Hypr::Focus2() const
{
  Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius);
  const gp_Pnt& aCentre = pos.Location();
  const gp_Dir& aMajorDir = pos.XDirection();
  return gp_Pnt(aCentre.X() - aC * aMajorDir.X(), aCentre.Y() - aC * aMajorDir.Y(), aCentre.Z() - aC * aMajorDir.Z());
}

inline void gp_Hypr::Scale(const gp_Pnt& theP, const Standard_Real theS)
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

inline gp_Hypr gp_Hypr::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Hypr aCopy = *this;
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

TKMATHLITE_CHECKED_INLINE void gp_Hypr::Transform(const gp_Trsf& theT)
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

TKMATHLITE_CHECKED_INLINE gp_Hypr gp_Hypr::Transformed(const gp_Trsf& theT) const
{
  gp_Hypr aCopy = *this;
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

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Hypr::Directrix1() const
{
  Standard_Real anE = Eccentricity();
  gp_XYZ anOrigin = pos.XDirection().XYZ();
  anOrigin.Multiply(majorRadius / anE);
  anOrigin.Add(pos.Location().XYZ());
  return gp_Ax1(gp_Pnt(anOrigin), pos.YDirection());
}

TKMATHLITE_CHECKED_INLINE gp_Ax1 gp_Hypr::Directrix2() const
{
  Standard_Real anE = Eccentricity();
  gp_XYZ anOrigin = pos.XDirection().XYZ();
  anOrigin.Multiply(-majorRadius / anE);
  anOrigin.Add(pos.Location().XYZ());
  return gp_Ax1(gp_Pnt(anOrigin), pos.YDirection());
}

TKMATHLITE_NS_END

#endif
