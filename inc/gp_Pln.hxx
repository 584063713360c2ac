// TKMath-lite: gp_Pln, a plane in 3D space, carried by a gp_Ax3.
#ifndef TKMathLite_gp_Pln_hxx
#define TKMathLite_gp_Pln_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax3.hxx"
#include "gp_Lin.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A plane: the XY plane of its frame. The frame's origin and X, Y directions parametrize it, its main
//! direction is the normal, and its handedness gives the plane an orientation (direct or indirect).
//! The default plane is the XY plane of the standard frame.
class gp_Pln
{
public:
  DEFINE_STANDARD_ALLOC

  //! The XY plane through the origin, normal (0, 0, 1).
  TKMATHLITE_CHECKED_INLINE gp_Pln() {}

  //! The XY plane of theA3: its main direction is the normal, its location the origin.
  gp_Pln(const gp_Ax3& theA3) : pos(theA3) {}

  //! The plane through theP normal to theV, with an X direction picked from theV's smallest component.
  Standard_EXPORT gp_Pln(const gp_Pnt& theP, const gp_Dir& theV);

  //! The plane theA * x + theB * y + theC * z + theD = 0, located on a coordinate axis.
  //! Standard_ConstructionError when (theA, theB, theC) has a modulus at or below gp::Resolution().
  Standard_EXPORT gp_Pln(const Standard_Real theA, const Standard_Real theB, const Standard_Real theC,
                         const Standard_Real theD);

  //! The coefficients of the equation theA * x + theB * y + theC * z + theD = 0, with (theA, theB, theC)
  //! the unit normal, turned round for an indirect frame.
  void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD) const;

  //! Moves the normal axis to theA1, keeping X as close as it can; when theA1 runs along the old X, the old
  //! Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the plane's origin to theLoc.
  void SetLocation(const gp_Pnt& theLoc) { pos.SetLocation(theLoc); }

  //! Replaces the frame.
  void SetPosition(const gp_Ax3& theA3) { pos = theA3; }

  //! Reverses the U parametrization (flips X).
  void UReverse() { pos.XReverse(); }

  //! Reverses the V parametrization (flips Y).
  void VReverse() { pos.YReverse(); }

  //! True when the frame is right-handed.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean Direct() const { return pos.Direct(); }

  //! The normal axis (origin and main direction).
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The plane's origin.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The frame of the plane.
  const gp_Ax3& Position() const { return pos; }

  //! Distance from theP to the plane.
  Standard_Real Distance(const gp_Pnt& theP) const;

  //! Distance from theL to the plane: that of its origin when theL is parallel to the plane (normal to its
  //! normal within gp::Resolution()), else 0.
  Standard_Real Distance(const gp_Lin& theL) const;

  //! Distance between two planes: that of theOther's origin when the normals are parallel within
  //! gp::Resolution(), else 0.
  Standard_Real Distance(const gp_Pln& theOther) const;

  //! Square of Distance(theP).
  Standard_Real SquareDistance(const gp_Pnt& theP) const
  {
    Standard_Real aDist = Distance(theP);
    return aDist * aDist;
  }

  //! Square of Distance(theL).
  Standard_Real SquareDistance(const gp_Lin& theL) const
  {
    Standard_Real aDist = Distance(theL);
    return aDist * aDist;
  }

  //! Square of Distance(theOther).
  Standard_Real SquareDistance(const gp_Pln& theOther) const
  {
    Standard_Real aDist = Distance(theOther);
    return aDist * aDist;
  }

  //! The X axis of the plane's frame.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The Y axis of the plane's frame.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! True when theP lies within theLinearTolerance of the plane (false for NaN input).
  Standard_Boolean Contains(const gp_Pnt& theP, const Standard_Real theLinearTolerance) const
  {
    return Distance(theP) <= theLinearTolerance;
  }

  //! True when theL's origin lies within theLinearTolerance of the plane and theL is normal to the
  //! plane's normal within theAngularTolerance.
  Standard_Boolean Contains(const gp_Lin& theL, const Standard_Real theLinearTolerance,
                            const Standard_Real theAngularTolerance) const
  {
    return Contains(theL.Location(), theLinearTolerance) &&
           pos.Direction().IsNormal(theL.Direction(), theAngularTolerance);
  }

  //! Point reflection through theP: the normal, X and Y are all flipped (the handedness changes).
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Pln Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1; each direction of the frame is mirrored on its own.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Pln Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2; each direction of the frame is mirrored on its own.
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Pln Mirrored(const gp_Ax2& theA2) const;

  //! Turns the plane by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Pln Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Pln aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales the frame's location about theP by theS; a negative factor flips every direction.
  void Scale(const gp_Pnt& theP, const Standard_Real theS) { pos.Scale(theP, theS); }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Pln Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Pln aCopy = *this;
    aCopy.pos.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the frame's location and directions.
  void Transform(const gp_Trsf& theT) { pos.Transform(theT); }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Pln Transformed(const gp_Trsf& theT) const
  {
    gp_Pln aCopy = *this;
    aCopy.pos.Transform(theT);
    return aCopy;
  }

  //! Moves the plane by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Pln Translated(const gp_Vec& theV) const
  {
    gp_Pln aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the plane by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Pln Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Pln aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

  //! Writes the frame as a nested JSON record "pos"; nothing at all for theDepth = 0.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_Ax3 pos;
};

TKMATHLITE_CHECKED_INLINE void gp_Pln::Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC,
                                                    Standard_Real& theD) const
{
  const gp_Dir& aNormal = pos.Direction();
  if (pos.Direct())
  {
    theA = aNormal.X();
    theB = aNormal.Y();
    theC = aNormal.Z();
  }
  else
  {
    theA = -aNormal.X();
    theB = -aNormal.Y();
    theC = -aNormal.Z();
  }
  const gp_Pnt& anOrigin = pos.Location();
  theD = -(theA * anOrigin.X() + theB * anOrigin.Y() + theC * anOrigin.Z());
}

inline Standard_Real gp_Pln::Distance(const gp_Pnt& theP) const
{
  const gp_Pnt& anOrigin = pos.Location();
  const gp_Dir& aNormal = pos.Direction();
  Standard_Real aDist = (aNormal.X() * (theP.X() - anOrigin.X()) + aNormal.Y() * (theP.Y() - anOrigin.Y()) +
                         aNormal.Z() * (theP.Z() - anOrigin.Z()));
  if (aDist < 0)
  {
    aDist = -aDist;
  }
  return aDist;
}

inline Standard_Real gp_Pln::Distance(const gp_Lin& theL) const
{
  Standard_Real aDist = 0.0;
  if ((pos.Direction()).IsNormal(theL.Direction(), gp::Resolution()))
  {
    const gp_Pnt& aP = theL.Location();
    const gp_Pnt& anOrigin = pos.Location();
    const gp_Dir& aNormal = pos.Direction();
    aDist = (aNormal.X() * (aP.X() - anOrigin.X()) + aNormal.Y() * (aP.Y() - anOrigin.Y()) +
             aNormal.Z() * (aP.Z() - anOrigin.Z()));
    if (aDist < 0)
    {
      aDist = -aDist;
    }
  }
  return aDist;
}

inline Standard_Real gp_Pln::Distance(const gp_Pln& theOther) const
{
  Standard_Real aDist = 0.0;
  if ((pos.Direction()).IsParallel(theOther.pos.Direction(), gp::Resolution()))
  {
    const gp_Pnt& aP = theOther.pos.Location();
    const gp_Pnt& anOrigin = pos.Location();
    const gp_Dir& aNormal = pos.Direction();
    aDist = (aNormal.X() * (aP.X() - anOrigin.X()) + aNormal.Y() * (aP.Y() - anOrigin.Y()) +
             aNormal.Z() * (aP.Z() - anOrigin.Z()));
    if (aDist < 0)
    {
      aDist = -aDist;
    }
  }
  return aDist;
}

TKMATHLITE_NS_END

#endif
