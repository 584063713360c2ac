// TKMath-lite: gp_Cylinder, an infinite circular cylinder, carried by a gp_Ax3.
#ifndef TKMathLite_gp_Cylinder_hxx
#define TKMathLite_gp_Cylinder_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax3.hxx"

TKMATHLITE_NS_BEGIN

//! The points at Radius from the main axis of its frame. The frame's location
//! and X direction are the origin of the parameters (u around the axis from X,
//! v along it); its handedness orients the surface. The default cylinder has
//! the standard frame and the radius RealLast().
class gp_Cylinder
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame and the radius RealLast(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Cylinder() { radius = RealLast(); }

  //! The cylinder of radius theRadius around the main axis of theA3.
  //! Standard_ConstructionError for a negative radius (0 and NaN are accepted).
  TKMATHLITE_CHECKED_INLINE gp_Cylinder(const gp_Ax3& theA3, const Standard_Real theRadius)
      : pos(theA3), radius(theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Cylinder() - negative radius");
  }

  //! Moves the main axis to theA1, keeping X as close as it can; when theA1
  //! runs along the old X, the old Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the frame's origin to theLoc.
  void SetLocation(const gp_Pnt& theLoc) { pos.SetLocation(theLoc); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax3& theA3) { pos = theA3; }

  //! Changes the radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetRadius(const Standard_Real theR)
  {
    Standard_ConstructionError_Raise_if(theR < 0.0, "gp_Cylinder::SetRadius() - negative radius");
    radius = theR;
  }

  //! Reverses the u parametrization (flips Y).
  void UReverse() { pos.YReverse(); }

  //! Reverses the v parametrization (flips the main direction).
  void VReverse() { pos.ZReverse(); }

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

  //! The radius.
  Standard_Real Radius() const { return radius; }

  //! The axis through the origin along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The axis through the origin along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Cylinder Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Cylinder Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Cylinder Mirrored(const gp_Ax2& theA2) const;

  //! Turns the cylinder by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Cylinder Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Cylinder aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the radius is multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Cylinder Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; the radius is multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Cylinder Transformed(const gp_Trsf& theT) const;

  //! Moves the cylinder by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Cylinder Translated(const gp_Vec& theV) const
  {
    gp_Cylinder aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the cylinder by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Cylinder Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Cylinder aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax3 pos;
  Standard_Real radius;
};

inline void gp_Cylinder::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  pos.Scale(theP, theS);
  radius *= theS;
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Cylinder gp_Cylinder::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Cylinder aCopy = *this;
  aCopy.pos.Scale(theP, theS);
  aCopy.radius *= theS;
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  return aCopy;
}

inline void gp_Cylinder::Transform(const gp_Trsf& theT)
{
  pos.Transform(theT);
  radius *= theT.ScaleFactor();
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Cylinder gp_Cylinder::Transformed(const gp_Trsf& theT) const
{
  gp_Cylinder aCopy = *this;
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
