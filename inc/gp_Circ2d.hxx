// TKMath-lite: gp_Circ2d, a circle of the plane, carried by a gp_Ax22d.
#ifndef TKMathLite_gp_Circ2d_hxx
#define TKMathLite_gp_Circ2d_hxx

#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A circle of the plane: the points at Radius from the frame's location. The frame's X direction is the
//! origin of the parameter, its sense (direct or indirect) the orientation. The default circle has the
//! standard frame and the radius RealLast().
class gp_Circ2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame and the radius RealLast(): a placeholder rather than a usable circle.
  TKMATHLITE_CHECKED_INLINE gp_Circ2d() : radius(RealLast()) {}

  //! The circle centred on theXAxis's location, X along it, counter-clockwise when theIsSense is true.
  //! Standard_ConstructionError for a negative radius (0 and NaN are accepted).
  TKMATHLITE_CHECKED_INLINE gp_Circ2d(const gp_Ax2d& theXAxis, const Standard_Real theRadius,
                                      const Standard_Boolean theIsSense = Standard_True)
      : radius(theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Circ2d() - negative radius");
    pos = gp_Ax22d(theXAxis, theIsSense);
  }

  //! The circle of radius theRadius in the frame theAxis. Standard_ConstructionError for a negative radius.
  TKMATHLITE_CHECKED_INLINE gp_Circ2d(const gp_Ax22d& theAxis, const Standard_Real theRadius)
      : pos(theAxis), radius(theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Circ2d() - negative radius");
  }

  //! Moves the centre to theP.
  void SetLocation(const gp_Pnt2d& theP) { pos.SetLocation(theP); }

  //! Moves the centre and X onto theA; Y is renewed normal to X in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetXAxis(const gp_Ax2d& theA) { pos.SetXAxis(theA); }

  //! Replaces the frame.
  void SetAxis(const gp_Ax22d& theA) { pos.SetAxis(theA); }

  //! Moves the centre and Y onto theA; X is renewed normal to Y in the frame's sense.
  TKMATHLITE_CHECKED_INLINE void SetYAxis(const gp_Ax2d& theA) { pos.SetYAxis(theA); }

  //! Changes the radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetRadius(const Standard_Real theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Circ2d::SetRadius() - negative radius");
    radius = theRadius;
  }

  //! The enclosed area, pi * r * r.
  Standard_Real Area() const { return M_PI * radius * radius; }

  //! The implicit equation A x^2 + B y^2 + 2C xy + 2D x + 2E y + F = 0: A = B = 1, C = 0, (D, E) minus the
  //! centre, F = |centre|^2 - r^2.
  void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                    Standard_Real& theE, Standard_Real& theF) const;

  //! True when theP lies within theLinearTolerance of the circle (the curve, not the disc).
  Standard_Boolean Contains(const gp_Pnt2d& theP, const Standard_Real theLinearTolerance) const
  {
    return Distance(theP) <= theLinearTolerance;
  }

  //! The distance from theP to the circle, |r - |P - centre||.
  Standard_Real Distance(const gp_Pnt2d& theP) const;

  //! The square of (r - |P - centre|).
  Standard_Real SquareDistance(const gp_Pnt2d& theP) const;

  //! The circumference, 2 * pi * r.
  Standard_Real Length() const { return 2. * M_PI * radius; }

  //! The centre.
  const gp_Pnt2d& Location() const { return pos.Location(); }

  //! The radius.
  Standard_Real Radius() const { return radius; }

  //! The frame (the same as Position()).
  const gp_Ax22d& Axis() const { return pos; }

  //! The frame.
  const gp_Ax22d& Position() const { return pos; }

  //! The axis through the centre along X.
  gp_Ax2d XAxis() const { return gp_Ax2d(pos.XAxis()); }

  //! The axis through the centre along Y.
  gp_Ax2d YAxis() const { return gp_Ax2d(pos.YAxis()); }

  //! Reverses the orientation: Y is flipped (and renormalised), X and the centre are kept.
  TKMATHLITE_CHECKED_INLINE void Reverse()
  {
    gp_Dir2d aFlipped = pos.YDirection();
    aFlipped.Reverse();
    pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  }

  //! A copy of reversed orientation.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Circ2d Reversed() const;

  //! True when the frame is direct (X ^ Y >= 0).
  Standard_Boolean IsDirect() const { return (pos.XDirection().Crossed(pos.YDirection())) >= 0.0; }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Circ2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflection in the line theA (the orientation changes).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Circ2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns the circle about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng) { pos.Rotate(theP, theAng); }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Circ2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Circ2d aCopy = *this;
    aCopy.pos.Rotate(theP, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the radius is multiplied by |theS|.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Circ2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const;

  //! Applies theT; the radius is multiplied by |scale factor|.
  void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Circ2d Transformed(const gp_Trsf2d& theT) const;

  //! Moves the circle by theV.
  void Translate(const gp_Vec2d& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Circ2d Translated(const gp_Vec2d& theV) const
  {
    gp_Circ2d aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the circle by the vector from theP1 to theP2.
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Circ2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Circ2d aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax22d pos;
  Standard_Real radius;
};

inline void gp_Circ2d::Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                                    Standard_Real& theE, Standard_Real& theF) const
{
  Standard_Real aCx = pos.Location().X();
  Standard_Real aCy = pos.Location().Y();
  theA = 1.0;
  theB = 1.0;
  theC = 0.0;
  theD = -aCx;
  theE = -aCy;
  theF = aCx * aCx + aCy * aCy - radius * radius;
}

inline Standard_Real gp_Circ2d::Distance(const gp_Pnt2d& theP) const
{
  gp_XY anOffset = theP.XY();
  anOffset.Subtract(pos.Location().XY());
  Standard_Real aDist = radius - anOffset.Modulus();
  if (aDist < 0)
  {
    aDist = -aDist;
  }
  return aDist;
}

TKMATHLITE_CHECKED_INLINE gp_Circ2d gp_Circ2d::Reversed() const
{
  gp_Circ2d aCopy = *this;
  gp_Dir2d aFlipped = pos.YDirection();
  aFlipped.Reverse();
  aCopy.pos.SetAxis(gp_Ax22d(pos.Location(), pos.XDirection(), aFlipped));
  return aCopy;
}

inline Standard_Real gp_Circ2d::SquareDistance(const gp_Pnt2d& theP) const
{
  gp_XY anOffset = theP.XY();
  anOffset.Subtract(pos.Location().XY());
  Standard_Real aDiff = radius - anOffset.Modulus();
  return aDiff * aDiff;
}

inline void gp_Circ2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  radius *= theS;
  if (radius < 0)
  {
    radius = -radius;
  }
  pos.Scale(theP, theS);
}

inline gp_Circ2d gp_Circ2d::Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
{
  gp_Circ2d aCopy = *this;
  aCopy.radius *= theS;
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  aCopy.pos.Scale(theP, theS);
  return aCopy;
}

inline void gp_Circ2d::Transform(const gp_Trsf2d& theT)
{
  radius *= theT.ScaleFactor();
  if (radius < 0)
  {
    radius = -radius;
  }
  pos.Transform(theT);
}

inline gp_Circ2d gp_Circ2d::Transformed(const gp_Trsf2d& theT) const
{
  gp_Circ2d aCopy = *this;
  aCopy.radius *= theT.ScaleFactor();
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  aCopy.pos.Transform(theT);
  return aCopy;
}

TKMATHLITE_NS_END

#endif
