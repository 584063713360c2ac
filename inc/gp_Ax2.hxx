// TKMath-lite: gp_Ax2, a located orthonormal frame whose X, Y and main direction form a direct triad.
#ifndef TKMathLite_gp_Ax2_hxx
#define TKMathLite_gp_Ax2_hxx

#include "Precision.hxx"
#include "gp_Ax1.hxx"
#include "gp_Dir.hxx"

TKMATHLITE_NS_BEGIN

class gp_Pnt;
class gp_Vec;
class gp_Trsf;
class Standard_ConstructionError;

//! A right-handed frame: a location, a main direction N and the X and Y directions, with
//! X x Y = N. The default frame is the standard one at the origin.
class gp_Ax2
{
public:
  DEFINE_STANDARD_ALLOC

  //! The frame at (0, 0, 0) with N = (0, 0, 1), X = (1, 0, 0), Y = (0, 1, 0).
  TKMATHLITE_CHECKED_INLINE gp_Ax2() : vydir(0., 1., 0.) {}

  //! Origin P, main direction N; X is Vx with its N component removed, renormalized.
  //! Vx along N leaves no such component: Standard_ConstructionError.
  TKMATHLITE_CHECKED_INLINE gp_Ax2(const gp_Pnt& P, const gp_Dir& N, const gp_Dir& Vx) : axis(P, N), vydir(N), vxdir(N)
  {
    vxdir.CrossCross(Vx, N);
    vydir.Cross(vxdir);
  }

  //! Origin P, main direction V; X and Y are picked automatically from V's smallest component.
  //! A zero-length V cannot be normalized: Standard_ConstructionError.
  Standard_EXPORT gp_Ax2(const gp_Pnt& P, const gp_Dir& V);

  //! Moves the main axis to theA1, keeping X as close as possible to the old one.
  void SetAxis(const gp_Ax1& theA1);

  //! Changes the main direction to theV, keeping X as close as possible to the old one.
  void SetDirection(const gp_Dir& theV);

  //! Moves the frame to theP.
  void SetLocation(const gp_Pnt& theP) { axis.SetLocation(theP); }

  //! X becomes theVx minus its N component, renormalized; Y is then N x X.
  //! With theVx along N nothing is left to normalize: Standard_ConstructionError.
  TKMATHLITE_CHECKED_INLINE void SetXDirection(const gp_Dir& theVx)
  {
    vxdir = axis.Direction().CrossCrossed(theVx, axis.Direction());
    vydir = axis.Direction().Crossed(vxdir);
  }

  //! X becomes theVy x N and Y = N x X; theVy along N gives a zero cross product: Standard_ConstructionError.
  TKMATHLITE_CHECKED_INLINE void SetYDirection(const gp_Dir& theVy)
  {
    vxdir = theVy.Crossed(axis.Direction());
    vydir = (axis.Direction()).Crossed(vxdir);
  }

  //! How far N is turned from theOther's N, in radians within [0, pi].
  Standard_Real Angle(const gp_Ax2& theOther) const { return axis.Angle(theOther.axis); }

  //! The main axis (location and N).
  const gp_Ax1& Axis() const { return axis; }

  //! N, the unit normal of the frame's XY plane.
  const gp_Dir& Direction() const { return axis.Direction(); }

  //! The origin of the frame.
  const gp_Pnt& Location() const { return axis.Location(); }

  //! X, a unit vector normal to N.
  const gp_Dir& XDirection() const { return vxdir; }

  //! Y, the unit vector N x X.
  const gp_Dir& YDirection() const { return vydir; }

  //! True when Other's location is within LinearTolerance of this XY plane and the main
  //! directions are parallel within AngularTolerance.
  Standard_Boolean IsCoplanar(const gp_Ax2& Other, const Standard_Real LinearTolerance,
                              const Standard_Real AngularTolerance) const;

  //! True when A1's location is within LinearTolerance of this XY plane and A1 is normal to N
  //! within AngularTolerance.
  Standard_Boolean IsCoplanar(const gp_Ax1& A1, const Standard_Real LinearTolerance,
                              const Standard_Real AngularTolerance) const;

  //! Point reflection through P: X and Y are flipped, N is kept (the frame stays right-handed).
  Standard_EXPORT void Mirror(const gp_Pnt& P);

  //! A copy reflected through the point P.
  Standard_NODISCARD Standard_EXPORT gp_Ax2 Mirrored(const gp_Pnt& P) const;

  //! Reflection about the axis A1; N is rebuilt as X x Y.
  Standard_EXPORT void Mirror(const gp_Ax1& A1);

  //! A copy reflected about the axis A1.
  Standard_NODISCARD Standard_EXPORT gp_Ax2 Mirrored(const gp_Ax1& A1) const;

  //! Reflection in the plane of A2; N is rebuilt as X x Y.
  Standard_EXPORT void Mirror(const gp_Ax2& A2);

  //! A copy reflected in the plane of A2.
  Standard_NODISCARD Standard_EXPORT gp_Ax2 Mirrored(const gp_Ax2& A2) const;

  //! Rotates the frame by theAng radians around theA1; N is rebuilt as X x Y.
  TKMATHLITE_CHECKED_INLINE void Rotate(const gp_Ax1& theA1, const Standard_Real theAng)
  {
    gp_Pnt aOrigin = axis.Location();
    aOrigin.Rotate(theA1, theAng);
    axis.SetLocation(aOrigin);
    vxdir.Rotate(theA1, theAng);
    vydir.Rotate(theA1, theAng);
    axis.SetDirection(vxdir.Crossed(vydir));
  }

  //! A copy rotated by theAng radians around theA1.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Ax2 Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Ax2 aCopy = *this;
    aCopy.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales the location about theP by theS; a negative factor flips X and Y (N kept).
  void Scale(const gp_Pnt& theP, const Standard_Real theS)
  {
    gp_Pnt aOrigin = axis.Location();
    aOrigin.Scale(theP, theS);
    axis.SetLocation(aOrigin);
    if (theS < 0.0)
    {
      vxdir.Reverse();
      vydir.Reverse();
    }
  }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Ax2 Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Ax2 aCopy = *this;
    aCopy.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the location, X and Y; N is rebuilt as X x Y.
  TKMATHLITE_CHECKED_INLINE void Transform(const gp_Trsf& theT)
  {
    gp_Pnt aOrigin = axis.Location();
    aOrigin.Transform(theT);
    axis.SetLocation(aOrigin);
    vxdir.Transform(theT);
    vydir.Transform(theT);
    axis.SetDirection(vxdir.Crossed(vydir));
  }

  //! A copy transformed by theT.
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Ax2 Transformed(const gp_Trsf& theT) const
  {
    gp_Ax2 aCopy = *this;
    aCopy.Transform(theT);
    return aCopy;
  }

  //! Moves the location by theV.
  void Translate(const gp_Vec& theV) { axis.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Ax2 Translated(const gp_Vec& theV) const
  {
    gp_Ax2 aCopy = *this;
    aCopy.Translate(theV);
    return aCopy;
  }

  //! Moves the location by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { axis.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Ax2 Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Ax2 aCopy = *this;
    aCopy.Translate(theP1, theP2);
    return aCopy;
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

// The two setters below keep OCCT's branch layout (the special case first, every assignment where OCCT makes
// it): on FMA targets the user's compiler then vectorises and fuses the cross products alike.
TKMATHLITE_CHECKED_INLINE void gp_Ax2::SetAxis(const gp_Ax1& theA1)
{
  const Standard_Real aCos = theA1.Direction() * vxdir;
  if (Abs(Abs(aCos) - 1.) <= Precision::Angular())
  {
    // The new N is (anti)parallel to the old X, which cannot be projected: hand the roles on.
    if (aCos > 0.)
    {
      vxdir = vydir;
      vydir = axis.Direction();
      axis = theA1;
    }
    else
    {
      vxdir = axis.Direction();
      axis = theA1;
    }
  }
  else
  {
    // General case: re-project the old X onto the new XY plane.
    axis = theA1;
    vxdir = axis.Direction().CrossCrossed(vxdir, axis.Direction());
    vydir = axis.Direction().Crossed(vxdir);
  }
}

TKMATHLITE_CHECKED_INLINE void gp_Ax2::SetDirection(const gp_Dir& theV)
{
  const Standard_Real aCos = theV * vxdir;
  if (Abs(Abs(aCos) - 1.) <= Precision::Angular())
  {
    // The new N is (anti)parallel to the old X, which cannot be projected: hand the roles on.
    if (aCos > 0.)
    {
      vxdir = vydir;
      vydir = axis.Direction();
      axis.SetDirection(theV);
    }
    else
    {
      vxdir = axis.Direction();
      axis.SetDirection(theV);
    }
  }
  else
  {
    // General case: re-project the old X onto the new XY plane.
    axis.SetDirection(theV);
    vxdir = theV.CrossCrossed(vxdir, theV);
    vydir = theV.Crossed(vxdir);
  }
}

inline Standard_Boolean gp_Ax2::IsCoplanar(const gp_Ax2& theOther, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const
{
  const gp_Dir& aN = axis.Direction();
  const gp_Pnt& aOwn = axis.Location();
  const gp_Pnt& aOther = theOther.axis.Location();
  Standard_Real aDist =
      (aN.X() * (aOther.X() - aOwn.X()) + aN.Y() * (aOther.Y() - aOwn.Y()) + aN.Z() * (aOther.Z() - aOwn.Z()));
  if (aDist < 0)
  {
    aDist = -aDist;
  }
  return aDist <= theLinearTolerance && axis.IsParallel(theOther.axis, theAngularTolerance);
}

inline Standard_Boolean gp_Ax2::IsCoplanar(const gp_Ax1& theA, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const
{
  const gp_Dir& aN = axis.Direction();
  const gp_Pnt& aOwn = axis.Location();
  const gp_Pnt& aOther = theA.Location();
  Standard_Real aDist =
      (aN.X() * (aOther.X() - aOwn.X()) + aN.Y() * (aOther.Y() - aOwn.Y()) + aN.Z() * (aOther.Z() - aOwn.Z()));
  if (aDist < 0)
  {
    aDist = -aDist;
  }
  return aDist <= theLinearTolerance && axis.IsNormal(theA, theAngularTolerance);
}

TKMATHLITE_NS_END

#endif
