// TKMath-lite: gp_Circ, a circle in 3D space, carried by a gp_Ax2.
#ifndef TKMathLite_gp_Circ_hxx
#define TKMathLite_gp_Circ_hxx

#include "Standard_ConstructionError.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"

TKMATHLITE_NS_BEGIN

//! A circle: the points at Radius from the frame's location in its XY plane;
//! the frame's main direction is the circle's axis and orients it, X is the
//! origin of its parameter. The default circle has the standard frame and the
//! radius RealLast().
class gp_Circ
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame and the radius RealLast(): a placeholder rather than a
  //! usable circle.
  TKMATHLITE_CHECKED_INLINE gp_Circ() : radius(RealLast()) {}

  //! The circle of radius theRadius in the XY plane of theA2.
  //! Standard_ConstructionError for a negative radius (0 and NaN are accepted).
  TKMATHLITE_CHECKED_INLINE gp_Circ(const gp_Ax2& theA2, const Standard_Real theRadius) : pos(theA2), radius(theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Circ() - negative radius");
  }

  //! Moves the axis to theA1, keeping X as close as it can; when theA1 runs
  //! along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the centre to theP.
  void SetLocation(const gp_Pnt& theP) { pos.SetLocation(theP); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax2& theA2) { pos = theA2; }

  //! Changes the radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetRadius(const Standard_Real theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Circ::SetRadius() - negative radius");
    radius = theRadius;
  }

  //! The enclosed area, pi * r * r.
  Standard_Real Area() const { return M_PI * radius * radius; }

  //! The axis: the centre and the main direction.
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The circumference, 2 * pi * r.
  Standard_Real Length() const { return 2. * M_PI * radius; }

  //! The centre.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The frame.
  const gp_Ax2& Position() const { return pos; }

  //! The radius.
  Standard_Real Radius() const { return radius; }

  //! The axis through the centre along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The axis through the centre along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Distance from theP to the circle (the curve, not the disc).
  Standard_Real Distance(const gp_Pnt& theP) const { return __builtin_sqrt(SquareDistance(theP)); }

  //! Square of the distance from theP to the circle: in-plane offset from the
  //! radius, plus height.
  Standard_Real SquareDistance(const gp_Pnt& theP) const
  {
    gp_Vec anOffset(Location(), theP);
    Standard_Real aX = anOffset.Dot(pos.XDirection());
    Standard_Real aY = anOffset.Dot(pos.YDirection());
    Standard_Real aZ = anOffset.Dot(pos.Direction());
    Standard_Real aRadial = __builtin_sqrt(aX * aX + aY * aY) - radius;
    return (aRadial * aRadial + aZ * aZ);
  }

  //! True when theP lies within theLinearTolerance of the circle.
  Standard_Boolean Contains(const gp_Pnt& theP, const Standard_Real theLinearTolerance) const
  {
    return Distance(theP) <= theLinearTolerance;
  }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Circ Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Circ Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Circ Mirrored(const gp_Ax2& theA2) const;

  //! Turns the circle by theAng radians about theA1.
  TKMATHLITE_CHECKED_INLINE void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Circ Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Circ aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the radius becomes |theS| * r, a negative
  //! factor also turns the frame.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Circ Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; the radius is multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Circ Transformed(const gp_Trsf& theT) const;

  //! Moves the circle by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Circ Translated(const gp_Vec& theV) const
  {
    gp_Circ aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the circle by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Circ Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Circ aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax2 pos;
  Standard_Real radius;
};

inline void gp_Circ::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  radius *= theS;
  if (radius < 0)
  {
    radius = -radius;
  }
  pos.Scale(theP, theS);
}

inline gp_Circ gp_Circ::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Circ aCopy = *this;
  aCopy.radius *= theS;
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  aCopy.pos.Scale(theP, theS);
  return aCopy;
}

TKMATHLITE_CHECKED_INLINE void gp_Circ::Transform(const gp_Trsf& theT)
{
  radius *= theT.ScaleFactor();
  if (radius < 0)
  {
    radius = -radius;
  }
  pos.Transform(theT);
}

TKMATHLITE_CHECKED_INLINE gp_Circ gp_Circ::Transformed(const gp_Trsf& theT) const
{
  gp_Circ aCopy = *this;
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
