// TKMath-lite: gp_Sphere, a sphere, carried by a gp_Ax3.
#ifndef TKMathLite_gp_Sphere_hxx
#define TKMathLite_gp_Sphere_hxx

#include "Standard_ConstructionError.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax3.hxx"

TKMATHLITE_NS_BEGIN

//! The points at Radius from the origin of its frame. The frame orients the
//! surface and gives the origin of its parameters (longitude u from X around
//! the main direction, latitude v from the XY plane). The default sphere has
//! the standard frame and the radius RealLast().
class gp_Sphere
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame and the radius RealLast(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Sphere() : radius(RealLast()) {}

  //! The sphere of radius theRadius centred on theA3's location.
  //! Standard_ConstructionError for a negative radius (0 and NaN are accepted).
  TKMATHLITE_CHECKED_INLINE gp_Sphere(const gp_Ax3& theA3, const Standard_Real theRadius)
      : pos(theA3), radius(theRadius)
  {
    Standard_ConstructionError_Raise_if(theRadius < 0.0, "gp_Sphere() - negative radius");
  }

  //! Moves the centre to theLoc.
  void SetLocation(const gp_Pnt& theLoc) { pos.SetLocation(theLoc); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax3& theA3) { pos = theA3; }

  //! Changes the radius; Standard_ConstructionError for a negative one.
  TKMATHLITE_CHECKED_INLINE void SetRadius(const Standard_Real theR)
  {
    Standard_ConstructionError_Raise_if(theR < 0.0, "gp_Sphere::SetRadius() - negative radius");
    radius = theR;
  }

  //! The surface area, 4 * pi * r * r.
  Standard_Real Area() const { return 4.0 * M_PI * radius * radius; }

  //! The coefficients of the implicit equation in absolute coordinates,
  //! A1 x^2 + A2 y^2 + A3 z^2 + 2 (B1 xy + B2 xz + B3 yz) + 2 (C1 x + C2 y + C3
  //! z) + D = 0.
  Standard_EXPORT void Coefficients(Standard_Real& theA1, Standard_Real& theA2, Standard_Real& theA3,
                                    Standard_Real& theB1, Standard_Real& theB2, Standard_Real& theB3,
                                    Standard_Real& theC1, Standard_Real& theC2, Standard_Real& theC3,
                                    Standard_Real& theD) const;

  //! Reverses the u parametrization (flips Y).
  void UReverse() { pos.YReverse(); }

  //! Reverses the v parametrization (flips the main direction).
  void VReverse() { pos.ZReverse(); }

  //! True when the frame is right-handed.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean Direct() const { return pos.Direct(); }

  //! The centre.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The frame.
  const gp_Ax3& Position() const { return pos; }

  //! The radius.
  Standard_Real Radius() const { return radius; }

  //! The enclosed volume, 4/3 * pi * r^3.
  Standard_Real Volume() const { return (4.0 * M_PI * radius * radius * radius) / 3.0; }

  //! The axis through the centre along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The axis through the centre along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Sphere Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Sphere Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Sphere Mirrored(const gp_Ax2& theA2) const;

  //! Turns the sphere by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Sphere Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Sphere aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; the radius is multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Sphere Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; the radius is multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Sphere Transformed(const gp_Trsf& theT) const;

  //! Moves the sphere by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Sphere Translated(const gp_Vec& theV) const
  {
    gp_Sphere aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the sphere by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Sphere Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Sphere aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax3 pos;
  Standard_Real radius;
};

inline void gp_Sphere::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  pos.Scale(theP, theS);
  radius *= theS;
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Sphere gp_Sphere::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Sphere aCopy = *this;
  aCopy.pos.Scale(theP, theS);
  aCopy.radius *= theS;
  if (aCopy.radius < 0)
  {
    aCopy.radius = -aCopy.radius;
  }
  return aCopy;
}

inline void gp_Sphere::Transform(const gp_Trsf& theT)
{
  pos.Transform(theT);
  radius *= theT.ScaleFactor();
  if (radius < 0)
  {
    radius = -radius;
  }
}

inline gp_Sphere gp_Sphere::Transformed(const gp_Trsf& theT) const
{
  gp_Sphere aCopy = *this;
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
