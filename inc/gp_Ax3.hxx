// TKMath-lite: gp_Ax3, a located orthonormal frame of either handedness.
#ifndef TKMathLite_gp_Ax3_hxx
#define TKMathLite_gp_Ax3_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf;

//! A frame: a location, a main direction N and X, Y directions normal to it. X x Y is either N
//! (a direct frame) or -N (an indirect one). The default frame is the standard one at the origin.
class gp_Ax3
{
public:
  DEFINE_STANDARD_ALLOC

  //! The direct frame at (0, 0, 0) with N = (0, 0, 1), X = (1, 0, 0), Y = (0, 1, 0).
  TKMATHLITE_CHECKED_INLINE gp_Ax3() : vydir(0., 1., 0.) {}

  //! The same frame as theA (always direct).
  gp_Ax3(const gp_Ax2& theA);

  //! Direct frame with origin theP and main direction theN; X is theVx stripped of its theN
  //! component, renormalized. theVx along theN: Standard_ConstructionError.
  TKMATHLITE_CHECKED_INLINE gp_Ax3(const gp_Pnt& theP, const gp_Dir& theN, const gp_Dir& theVx)
      : axis(theP, theN), vydir(theN), vxdir(theN)
  {
    vxdir.CrossCross(theVx, theN);
    vydir.Cross(vxdir);
  }

  //! The direct frame at theP with main direction theV and X chosen from theV's smallest
  //! component. Throws Standard_ConstructionError when theV has a null modulus.
  Standard_EXPORT gp_Ax3(const gp_Pnt& theP, const gp_Dir& theV);

  //! Flips X (the handedness changes).
  void XReverse() { vxdir.Reverse(); }

  //! Flips Y (the handedness changes).
  void YReverse() { vydir.Reverse(); }

  //! Flips N (the handedness changes).
  void ZReverse() { axis.Reverse(); }

  //! Moves the main axis to theA1 (location and direction), keeping the handedness.
  void SetAxis(const gp_Ax1& theA1);

  //! Changes the main direction to theV, keeping X as close as possible and the handedness.
  void SetDirection(const gp_Dir& theV);

  //! Moves the frame to theP.
  void SetLocation(const gp_Pnt& theP) { axis.SetLocation(theP); }

  //! Changes X to the projection of theVx on the plane normal to N, keeping the handedness.
  void SetXDirection(const gp_Dir& theVx);

  //! Changes Y to the projection of theVy on the plane normal to N, keeping the handedness.
  void SetYDirection(const gp_Dir& theVy);

  //! How far N is turned from theOther's N, in radians within [0, pi].
  Standard_Real Angle(const gp_Ax3& theOther) const { return axis.Angle(theOther.axis); }

  //! The main axis (location and N).
  const gp_Ax1& Axis() const { return axis; }

  //! The right-handed frame with the same location and X; its N is -N for an indirect frame.
  gp_Ax2 Ax2() const;

  //! N, the unit normal of the frame's XY plane.
  const gp_Dir& Direction() const { return axis.Direction(); }

  //! Where the frame sits (the point its three axes go through).
  const gp_Pnt& Location() const { return axis.Location(); }

  //! X, a unit vector normal to N.
  const gp_Dir& XDirection() const { return vxdir; }

  //! Y, a unit vector normal to N and X (N x X or X x N, by handedness).
  const gp_Dir& YDirection() const { return vydir; }

  //! True when the frame is right-handed: (X x Y) . N > 0.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean Direct() const
  {
    return (vxdir.Crossed(vydir).Dot(axis.Direction()) > 0.);
  }

  //! True when each location lies within theLinearTolerance of the other XY plane and the main
  //! directions are parallel within theAngularTolerance.
  Standard_Boolean IsCoplanar(const gp_Ax3& theOther, const Standard_Real theLinearTolerance,
                              const Standard_Real theAngularTolerance) const;

  //! True when theA1 lies in this XY plane within theLinearTolerance and is normal to N within
  //! theAngularTolerance.
  Standard_Boolean IsCoplanar(const gp_Ax1& theA1, const Standard_Real theLinearTolerance,
                              const Standard_Real theAngularTolerance) const;

  //! Point reflection through theP: every direction is flipped (the handedness changes).
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Ax3 Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1; every direction is mirrored on its own.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Ax3 Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (the handedness changes).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Ax3 Mirrored(const gp_Ax2& theA2) const;

  //! Rotates the frame by theAng radians around theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng)
  {
    axis.Rotate(theA1, theAng);
    vxdir.Rotate(theA1, theAng);
    vydir.Rotate(theA1, theAng);
  }

  //! A copy rotated by theAng radians around theA1.
  Standard_NODISCARD gp_Ax3 Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Ax3 aCopy = *this;
    aCopy.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales the location about theP by theS; a negative factor flips every direction.
  void Scale(const gp_Pnt& theP, const Standard_Real theS)
  {
    axis.Scale(theP, theS);
    if (theS < 0.)
    {
      vxdir.Reverse();
      vydir.Reverse();
    }
  }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Ax3 Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Ax3 aCopy = *this;
    aCopy.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the location and to each direction.
  void Transform(const gp_Trsf& theT)
  {
    axis.Transform(theT);
    vxdir.Transform(theT);
    vydir.Transform(theT);
  }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Ax3 Transformed(const gp_Trsf& theT) const
  {
    gp_Ax3 aCopy = *this;
    aCopy.Transform(theT);
    return aCopy;
  }

  //! Moves the location by theV.
  void Translate(const gp_Vec& theV) { axis.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Ax3 Translated(const gp_Vec& theV) const
  {
    gp_Ax3 aCopy = *this;
    aCopy.Translate(theV);
    return aCopy;
  }

  //! Moves the location by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { Translate(gp_Vec(theP1, theP2)); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Ax3 Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    return Translated(gp_Vec(theP1, theP2));
  }

  //! Writes "Location", "Direction", "XDirection", "YDirection" as JSON fields; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads the fields written by DumpJson starting at theStreamPos; false when they are missing or
  //! the main direction is unusable. Throws Standard_ConstructionError for a null direction.
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

private:
  gp_Ax1 axis;
  gp_Dir vydir;
  gp_Dir vxdir;
};

inline gp_Ax3::gp_Ax3(const gp_Ax2& theA) : axis(theA.Axis()), vydir(theA.YDirection()), vxdir(theA.XDirection()) {}

TKMATHLITE_CHECKED_INLINE gp_Ax2 gp_Ax3::Ax2() const
{
  gp_Dir aMain = axis.Direction();
  if (!Direct())
  {
    aMain.Reverse();
  }
  return gp_Ax2(axis.Location(), aMain, vxdir);
}

TKMATHLITE_CHECKED_INLINE void gp_Ax3::SetAxis(const gp_Ax1& theA1)
{
  axis.SetLocation(theA1.Location());
  SetDirection(theA1.Direction());
}

// The three setters below keep OCCT's branch layout (the special case first, every assignment where OCCT makes
// it): on FMA targets the user's compiler then vectorises and fuses the cross products alike.
TKMATHLITE_CHECKED_INLINE void gp_Ax3::SetDirection(const gp_Dir& theV)
{
  const Standard_Real aCos = theV.Dot(vxdir);
  if (1. - Abs(aCos) <= Precision::Angular())
  {
    // The new N is (anti)parallel to the old X: hand the roles on.
    if (aCos > 0)
    {
      vxdir = vydir;
      vydir = axis.Direction();
    }
    else
    {
      vxdir = axis.Direction();
    }
    axis.SetDirection(theV);
  }
  else
  {
    // Re-project the old X; Y keeps the handedness the system had.
    const Standard_Boolean isRightHanded = Direct();
    axis.SetDirection(theV);
    vxdir = theV.CrossCrossed(vxdir, theV);
    if (isRightHanded)
    {
      vydir = theV.Crossed(vxdir);
    }
    else
    {
      vydir = vxdir.Crossed(theV);
    }
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax3::SetXDirection(const gp_Dir& theVx)
{
  const Standard_Real aCos = theVx.Dot(axis.Direction());
  if (1. - Abs(aCos) <= Precision::Angular())
  {
    // theVx along N: the old X becomes N (Y flips when theVx points along N), theVx becomes X.
    if (aCos > 0)
    {
      axis.SetDirection(vxdir);
      vydir = -vydir;
    }
    else
    {
      axis.SetDirection(vxdir);
    }
    vxdir = theVx;
  }
  else
  {
    const Standard_Boolean isRightHanded = Direct();
    vxdir = axis.Direction().CrossCrossed(theVx, axis.Direction());
    if (isRightHanded)
    {
      vydir = axis.Direction().Crossed(vxdir);
    }
    else
    {
      vydir = vxdir.Crossed(axis.Direction());
    }
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax3::SetYDirection(const gp_Dir& theVy)
{
  const Standard_Real aCos = theVy.Dot(axis.Direction());
  if (1. - Abs(aCos) <= Precision::Angular())
  {
    // theVy along N: the old Y becomes N (X flips when theVy points along N), theVy becomes Y.
    if (aCos > 0)
    {
      axis.SetDirection(vydir);
      vxdir = -vxdir;
    }
    else
    {
      axis.SetDirection(vydir);
    }
    vydir = theVy;
  }
  else
  {
    const Standard_Boolean isRightHanded = Direct();
    vxdir = theVy.Crossed(axis.Direction());
    vydir = (axis.Direction()).Crossed(vxdir);
    if (!isRightHanded)
    {
      vxdir.Reverse();
    }
  }
}

inline Standard_Boolean gp_Ax3::IsCoplanar(const gp_Ax3& theOther, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const
{
  gp_Vec aBetween(axis.Location(), theOther.axis.Location());
  Standard_Real aDistOwn = gp_Vec(axis.Direction()).Dot(aBetween);
  if (aDistOwn < 0)
  {
    aDistOwn = -aDistOwn;
  }
  Standard_Real aDistOther = gp_Vec(theOther.axis.Direction()).Dot(aBetween);
  if (aDistOther < 0)
  {
    aDistOther = -aDistOther;
  }
  return (aDistOwn <= theLinearTolerance && aDistOther <= theLinearTolerance &&
          axis.IsParallel(theOther.axis, theAngularTolerance));
}

inline Standard_Boolean gp_Ax3::IsCoplanar(const gp_Ax1& theA1, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const
{
  gp_Vec aBetween(axis.Location(), theA1.Location());
  Standard_Real aDistPlane = gp_Vec(axis.Direction()).Dot(aBetween);
  if (aDistPlane < 0)
  {
    aDistPlane = -aDistPlane;
  }
  Standard_Real aDistLine = (gp_Vec(theA1.Direction()).Crossed(aBetween)).Magnitude();
  if (aDistLine < 0)
  {
    aDistLine = -aDistLine;
  }
  return (aDistPlane <= theLinearTolerance && aDistLine <= theLinearTolerance &&
          axis.IsNormal(theA1, theAngularTolerance));
}

TKMATHLITE_NS_END

#endif
