// TKMath-lite: gp_Hypr2d, one branch of a hyperbola of the plane, carried by a gp_Ax22d.
#ifndef TKMathLite_gp_Hypr2d_hxx
#define TKMathLite_gp_Hypr2d_hxx

#include "gp.hxx"
#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "Standard_DomainError.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! The branch of a hyperbola x^2 / a^2 - y^2 / b^2 = 1 (in its frame) on the positive X side, centred on
//! the frame's location; the frame's sense orients it. Both radii are non-negative, in any order. The
//! default hyperbola has the standard frame and both radii RealLast().
class gp_Hypr2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, both radii RealLast(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d() : majorRadius(RealLast()), minorRadius(RealLast()) {}

  //! The hyperbola centred on theMajorAxis's location, X along it, counter-clockwise when theIsSense is
  //! true. Standard_ConstructionError when a radius is negative (NaN is accepted).
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d(const gp_Ax2d& theMajorAxis, const Standard_Real theMajorRadius,
                                      const Standard_Real theMinorRadius,
                                      const Standard_Boolean theIsSense = Standard_True)
      : majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    pos = gp_Ax22d(theMajorAxis, theIsSense);
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < 0.0, "gp_Hypr2d() - negative radius");
  }

  //! The hyperbola of the given radii in the frame theA. Standard_ConstructionError when a radius is
  //! negative.
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d(const gp_Ax22d& theA, const Standard_Real theMajorRadius,
                                      const Standard_Real theMinorRadius)
      : pos(theA), majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < 0.0, "gp_Hypr2d() - negative radius");
  }

  //! Moves the centre to theP.
  void SetLocation(const gp_Pnt2d& theP) { pos.SetLocation(theP); }

  //! Changes the major radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetMajorRadius(const Standard_Real theMajorRadius)
  {
    Standard_ConstructionError_Raise_if(theMajorRadius < 0.0, "gp_Hypr2d::SetMajorRadius() - negative radius");
    majorRadius = theMajorRadius;
  }

  //! Changes the minor radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetMinorRadius(const Standard_Real theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0, "gp_Hypr2d::SetMinorRadius() - negative radius");
    minorRadius = theMinorRadius;
  }

  //! Replaces the frame.
  void SetAxis(const gp_Ax22d& theA) { pos.SetAxis(theA); }

  //! Moves the centre and X onto theA; Y is renewed normal to X in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetXAxis(const gp_Ax2d& theA) { pos.SetXAxis(theA); }

  //! Moves the centre and Y onto theA; X is renewed normal to Y in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetYAxis(const gp_Ax2d& theA) { pos.SetYAxis(theA); }

  //! The first asymptote, through the centre; as in OCCT 7.6.3 its direction is Y + (b / a) Y normalised,
  //! i.e. Y itself for b / a > -1. Standard_ConstructionError for a <= gp::Resolution() or a null sum.
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Asymptote1() const;

  //! The second asymptote, through the centre, along Y - (b / a) Y normalised (as in OCCT 7.6.3).
  //! Standard_ConstructionError for a <= gp::Resolution() or a null difference (b = a).
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Asymptote2() const;

  //! The implicit equation A x^2 + B y^2 + 2C xy + 2D x + 2E y + F = 0 in the plane's coordinates. Both
  //! radii at most sqrt(gp::Resolution()): all six are 0; a null minor radius only: the doubled major axis.
  Standard_EXPORT void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                                    Standard_Real& theE, Standard_Real& theF) const;

  //! The branch on the positive Y side of the conjugate hyperbola (radii swapped, X along this Y, same
  //! sense). Standard_ConstructionError when a radius is negative.
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d ConjugateBranch1() const
  {
    gp_Dir2d aMajorDir(pos.YDirection());
    Standard_Boolean isDirect = (pos.XDirection().Crossed(pos.YDirection())) >= 0.0;
    return gp_Hypr2d(gp_Ax2d(pos.Location(), aMajorDir), minorRadius, majorRadius, isDirect);
  }

  //! The branch on the negative Y side of the conjugate hyperbola (X along minus this Y, same sense).
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d ConjugateBranch2() const
  {
    gp_Dir2d aMajorDir(pos.YDirection().Reversed());
    Standard_Boolean isDirect = (pos.XDirection().Crossed(pos.YDirection())) >= 0.0;
    return gp_Hypr2d(gp_Ax2d(pos.Location(), aMajorDir), minorRadius, majorRadius, isDirect);
  }

  //! The directrix of this branch, at a / e from the centre along X, parallel to Y.
  //! Standard_DomainError for a <= gp::Resolution().
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Directrix1() const;

  //! The directrix of the other branch, placed as OCCT 7.6.3 does: Focus1 + (Parameter / e) X, parallel to
  //! Y. Standard_DomainError for a <= gp::Resolution().
  TKMATHLITE_CHECKED_INLINE gp_Ax2d Directrix2() const;

  //! sqrt(a * a + b * b) / a, at least 1. Standard_DomainError for a <= gp::Resolution().
  TKMATHLITE_CHECKED_INLINE Standard_Real Eccentricity() const
  {
    Standard_DomainError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr2d::Eccentricity() - null major radius");
    return __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius) / majorRadius;
  }

  //! The distance between the foci, 2 * sqrt(a * a + b * b).
  Standard_Real Focal() const { return 2.0 * __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius); }

  //! The focus of this branch, on the positive X side.
  gp_Pnt2d Focus1() const
  {
    Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius);
    return gp_Pnt2d(pos.Location().X() + aC * pos.XDirection().X(), pos.Location().Y() + aC * pos.XDirection().Y());
  }

  //! The focus of the other branch, on the negative X side.
  gp_Pnt2d Focus2() const
  {
    Standard_Real aC = __builtin_sqrt(majorRadius * majorRadius + minorRadius * minorRadius);
    return gp_Pnt2d(pos.Location().X() - aC * pos.XDirection().X(), pos.Location().Y() - aC * pos.XDirection().Y());
  }

  //! The centre.
  const gp_Pnt2d& Location() const { return pos.Location(); }

  //! The major radius a (centre to apex).
  Standard_Real MajorRadius() const { return majorRadius; }

  //! The minor radius b.
  Standard_Real MinorRadius() const { return minorRadius; }

  //! The other branch: X reversed, the same radii and sense. Standard_ConstructionError when a radius is
  //! negative.
  TKMATHLITE_CHECKED_INLINE gp_Hypr2d OtherBranch() const
  {
    Standard_Boolean isDirect = (pos.XDirection().Crossed(pos.YDirection())) >= 0.0;
    return gp_Hypr2d(gp_Ax2d(pos.Location(), pos.XDirection().Reversed()), majorRadius, minorRadius, isDirect);
  }

  //! The parameter (semi-latus rectum) b * b / a. Standard_DomainError for a <= gp::Resolution().
  TKMATHLITE_CHECKED_INLINE Standard_Real Parameter() const
  {
    Standard_DomainError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr2d::Parameter() - null major radius");
    return (minorRadius * minorRadius) / majorRadius;
  }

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
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Hypr2d Reversed() const;

  //! True when the frame is direct (X ^ Y >= 0).
  Standard_Boolean IsDirect() const { return (pos.XDirection().Crossed(pos.YDirection())) >= 0.0; }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Hypr2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflection in the line theA (the orientation changes).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Hypr2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns the hyperbola about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng) { pos.Rotate(theP, theAng); }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Hypr2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Hypr2d aCopy = *this;
    aCopy.pos.Rotate(theP, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; both radii are multiplied by |theS|.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Hypr2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const;

  //! Applies theT; both radii are multiplied by |scale factor|.
  void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Hypr2d Transformed(const gp_Trsf2d& theT) const;

  //! Moves the hyperbola by theV.
  void Translate(const gp_Vec2d& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Hypr2d Translated(const gp_Vec2d& theV) const
  {
    gp_Hypr2d aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the hyperbola by the vector from theP1 to theP2.
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Hypr2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Hypr2d aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax22d pos;
  Standard_Real majorRadius;
  Standard_Real minorRadius;
};

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Hypr2d::Asymptote1() const
{
  Standard_ConstructionError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr2d::Asymptote1() - null major radius");
  gp_Dir2d aDir = pos.XDirection();
  gp_XY aSum(pos.YDirection().XY());
  gp_XY aPart = aSum.Multiplied(minorRadius / majorRadius);
  aSum.Add(aPart);
  aDir.SetXY(aSum);
  return gp_Ax2d(pos.Location(), aDir);
}

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Hypr2d::Asymptote2() const
{
  Standard_ConstructionError_Raise_if(majorRadius <= gp::Resolution(), "gp_Hypr2d::Asymptote2() - null major radius");
  gp_Vec2d aDir = pos.XDirection();
  gp_XY aSum(pos.YDirection().XY());
  gp_XY aPart = aSum.Multiplied(-minorRadius / majorRadius);
  aSum.Add(aPart);
  aDir.SetXY(aSum);
  return gp_Ax2d(pos.Location(), aDir);
}

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Hypr2d::Directrix1() const
{
  Standard_Real anE = Eccentricity();
  gp_XY anOrigin = pos.XDirection().XY();
  anOrigin.Multiply(majorRadius / anE);
  anOrigin.Add(pos.Location().XY());
  return gp_Ax2d(gp_Pnt2d(anOrigin), gp_Dir2d(pos.YDirection()));
}

TKMATHLITE_CHECKED_INLINE gp_Ax2d gp_Hypr2d::Directrix2() const
{
  Standard_Real anE = Eccentricity();
  gp_XY anOrigin = pos.XDirection().XY();
  anOrigin.Multiply(Parameter() / anE);
  anOrigin.Add(Focus1().XY());
  return gp_Ax2d(gp_Pnt2d(anOrigin), gp_Dir2d(pos.YDirection()));
}

TKMATHLITE_CHECKED_INLINE gp_Hypr2d gp_Hypr2d::Reversed() const
{
  gp_Hypr2d aCopy = *this;
  gp_Dir2d aFlipped = pos.YDirection();
  aFlipped.Reverse();
  aCopy.pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  return aCopy;
}

inline void gp_Hypr2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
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

inline gp_Hypr2d gp_Hypr2d::Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
{
  gp_Hypr2d aCopy = *this;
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

inline void gp_Hypr2d::Transform(const gp_Trsf2d& theT)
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

inline gp_Hypr2d gp_Hypr2d::Transformed(const gp_Trsf2d& theT) const
{
  gp_Hypr2d aCopy = *this;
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
