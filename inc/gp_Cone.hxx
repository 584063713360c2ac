// TKMath-lite: gp_Cone, an infinite circular cone, carried by a gp_Ax3.
#ifndef TKMathLite_gp_Cone_hxx
#define TKMathLite_gp_Cone_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax3.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

//! A cone around the main axis of its frame: in the frame's XY plane its
//! section is the circle of the reference radius, and it opens by the
//! semi-angle (in (-pi/2, pi/2), not 0) along the main direction. The default
//! cone has the standard frame, the radius RealLast() and the semi-angle pi/4.
class gp_Cone
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, reference radius RealLast(), semi-angle pi/4: a
  //! placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Cone() : radius(RealLast()), semiAngle(M_PI * 0.25) {}

  //! The cone around theA3's main axis, of semi-angle theAng and reference
  //! radius theRadius (the radius of its section by theA3's XY plane).
  //! Standard_ConstructionError for a negative radius or |theAng| within
  //! gp::Resolution() of 0 or beyond pi/2 - gp::Resolution().
  gp_Cone(const gp_Ax3& theA3, const Standard_Real theAng, const Standard_Real theRadius);

  //! Moves the main axis to theA1, keeping X as close as it can; when theA1
  //! runs along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the frame's origin to theLoc.
  void SetLocation(const gp_Pnt& theLoc) { pos.SetLocation(theLoc); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax3& theA3) { pos = theA3; }

  //! Changes the reference radius; Standard_ConstructionError for a negative
  //! one.
  TKMATHLITE_CHECKED_INLINE void SetRadius(const Standard_Real theR)
  {
    Standard_ConstructionError_Raise_if(theR < 0.0, "gp_Cone::SetRadius() - negative radius");
    radius = theR;
  }

  //! Changes the semi-angle; Standard_ConstructionError for |theAng| within
  //! gp::Resolution() of 0 or beyond pi/2 - gp::Resolution().
  void SetSemiAngle(const Standard_Real theAng);

  //! The apex: on the main axis at -radius / tan(semi-angle) from the frame's
  //! origin.
  gp_Pnt Apex() const
  {
    gp_XYZ aCoord = pos.Direction().XYZ();
    aCoord.Multiply(-radius / Tan(semiAngle));
    aCoord.Add(pos.Location().XYZ());
    return gp_Pnt(aCoord);
  }

  //! Reverses the u parametrization (flips Y).
  void UReverse() { pos.YReverse(); }

  //! Reverses the v parametrization: flips the main direction and the sign of
  //! the semi-angle.
  void VReverse()
  {
    pos.ZReverse();
    semiAngle = -semiAngle;
  }

  //! True when the frame is right-handed.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean Direct() const { return pos.Direct(); }

  //! The main axis.
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The coefficients of the implicit equation in absolute coordinates,
  //! A1 x^2 + A2 y^2 + A3 z^2 + 2 (B1 xy + B2 xz + B3 yz) + 2 (C1 x + C2 y + C3
  //! z) + D = 0.
  Standard_EXPORT void Coefficients(Standard_Real& theA1, Standard_Real& theA2, Standard_Real& theA3,
                                    Standard_Real& theB1, Standard_Real& theB2, Standard_Real& theB3,
                                    Standard_Real& theC1, Standard_Real& theC2, Standard_Real& theC3,
                                    Standard_Real& theD) const;

  //! The frame's origin.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The frame.
  const gp_Ax3& Position() const { return pos; }

  //! The reference radius (of the section by the frame's XY plane).
  Standard_Real RefRadius() const { return radius; }

  //! The semi-angle, in (-pi/2, pi/2).
  Standard_Real SemiAngle() const { return semiAngle; }

  //! The axis through the origin along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The axis through the origin along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Cone Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Cone Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Cone Mirrored(const gp_Ax2& theA2) const;

  //! Turns the cone by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Cone Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Cone aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the reference radius is multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Cone Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; the reference radius is multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Cone Transformed(const gp_Trsf& theT) const;

  //! Moves the cone by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Cone Translated(const gp_Vec& theV) const
  {
    gp_Cone aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the cone by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Cone Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Cone aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax3 pos;
  Standard_Real radius;
  Standard_Real semiAngle;
};

TKMATHLITE_CHECKED_INLINE gp_Cone::gp_Cone(const gp_Ax3& theA3, const Standard_Real theAng,
                                           const Standard_Real theRadius)
    : pos(theA3), radius(theRadius), semiAngle(theAng)
{
  Standard_Real aMagnitude = theAng;
  if (aMagnitude < 0)
  {
    aMagnitude = -aMagnitude;
  }
  Standard_ConstructionError_Raise_if(theRadius < 0. || aMagnitude <= gp::Resolution() ||
                                          M_PI * 0.5 - aMagnitude <= gp::Resolution(),
                                      "gp_Cone() - negative radius or semi-angle out of range");
}

TKMATHLITE_CHECKED_INLINE void gp_Cone::SetSemiAngle(const Standard_Real theAng)
{
  Standard_Real aMagnitude = theAng;
  if (aMagnitude < 0)
  {
    aMagnitude = -aMagnitude;
  }
  Standard_ConstructionError_Raise_if(aMagnitude <= gp::Resolution() || M_PI * 0.5 - aMagnitude <= gp::Resolution(),
                                      "gp_Cone::SetSemiAngle() - semi-angle out of range");
  semiAngle = theAng;
}

inline void gp_Cone::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  pos.Scale(theP, theS);
  radius *= theS;
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Cone gp_Cone::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Cone aCopy = *this;
  aCopy.pos.Scale(theP, theS);
  aCopy.radius *= theS;
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  return aCopy;
}

inline void gp_Cone::Transform(const gp_Trsf& theT)
{
  pos.Transform(theT);
  radius *= theT.ScaleFactor();
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Cone gp_Cone::Transformed(const gp_Trsf& theT) const
{
  gp_Cone aCopy = *this;
  aCopy.pos.Transform(theT);
  aCopy.radius *= theT.ScaleFactor();
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  return aCopy;
}

TKMATHLITE_NS_END

#endif
