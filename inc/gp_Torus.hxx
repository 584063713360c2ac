// TKMath-lite: gp_Torus, a torus, carried by a gp_Ax3.
#ifndef TKMathLite_gp_Torus_hxx
#define TKMathLite_gp_Torus_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax3.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_DimensionError.hxx"
#include "TColStd_Array1OfReal.hxx"

TKMATHLITE_NS_BEGIN

//! The surface swept by a circle of the minor radius whose centre runs round the circle of the major
//! radius in the XY plane of the frame, around its main axis. The minor radius may exceed the major one
//! (a self-intersecting torus). The default torus has major radius RealLast(), minor radius RealSmall().
class gp_Torus
{
public:
  DEFINE_STANDARD_ALLOC

  //! The standard frame, major radius RealLast(), minor radius RealSmall(): a placeholder.
  TKMATHLITE_CHECKED_INLINE gp_Torus() : majorRadius(RealLast()), minorRadius(RealSmall()) {}

  //! The torus of the given radii around the main axis of theA3. Standard_ConstructionError for a
  //! negative radius; a minor radius beyond the major one is accepted.
  TKMATHLITE_CHECKED_INLINE gp_Torus(const gp_Ax3& theA3, const Standard_Real theMajorRadius,
                                     const Standard_Real theMinorRadius)
      : pos(theA3), majorRadius(theMajorRadius), minorRadius(theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || theMajorRadius < 0.0, "gp_Torus() - negative radius");
  }

  //! Moves the main axis to theA1, keeping X as close as it can; when theA1 runs along the old X, the old
  //! Y and main direction take over as X (and Y).
  TKMATHLITE_CHECKED_INLINE void SetAxis(const gp_Ax1& theA1) { pos.SetAxis(theA1); }

  //! Moves the centre to theLoc.
  void SetLocation(const gp_Pnt& theLoc) { pos.SetLocation(theLoc); }

  //! Changes the major radius; Standard_ConstructionError unless it exceeds the minor radius by more than
  //! gp::Resolution().
  TKMATHLITE_CHECKED_INLINE void SetMajorRadius(const Standard_Real theMajorRadius)
  {
    Standard_ConstructionError_Raise_if(theMajorRadius - minorRadius <= gp::Resolution(),
                                        "gp_Torus::SetMajorRadius() - not beyond the minor radius");
    majorRadius = theMajorRadius;
  }

  //! Changes the minor radius; Standard_ConstructionError when it is negative or not below the major
  //! radius by more than gp::Resolution().
  TKMATHLITE_CHECKED_INLINE void SetMinorRadius(const Standard_Real theMinorRadius)
  {
    Standard_ConstructionError_Raise_if(theMinorRadius < 0.0 || majorRadius - theMinorRadius <= gp::Resolution(),
                                        "gp_Torus::SetMinorRadius() - negative or not below the major radius");
    minorRadius = theMinorRadius;
  }

  //! Replaces the frame.
  void SetPosition(const gp_Ax3& theA3) { pos = theA3; }

  //! The surface area, 4 pi^2 r R.
  Standard_Real Area() const { return 4.0 * M_PI * M_PI * minorRadius * majorRadius; }

  //! Reverses the u parametrization (flips Y).
  void UReverse() { pos.YReverse(); }

  //! Reverses the v parametrization (flips the main direction).
  void VReverse() { pos.ZReverse(); }

  //! True when the frame is right-handed.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean Direct() const { return pos.Direct(); }

  //! The main axis.
  const gp_Ax1& Axis() const { return pos.Axis(); }

  //! The 35 coefficients of the quartic implicit equation in absolute coordinates, written from
  //! theCoef.Lower() on. Standard_DimensionError when theCoef holds fewer than 35 values.
  Standard_EXPORT void Coefficients(TColStd_Array1OfReal& theCoef) const;

  //! The centre.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The frame.
  const gp_Ax3& Position() const { return pos; }

  //! The major radius R (axis to the centre of the tube).
  Standard_Real MajorRadius() const { return majorRadius; }

  //! The minor radius r (of the tube).
  Standard_Real MinorRadius() const { return minorRadius; }

  //! The enclosed volume, (pi r^2) (2 pi R).
  Standard_Real Volume() const { return (M_PI * minorRadius * minorRadius) * (2.0 * M_PI * majorRadius); }

  //! The axis through the centre along X.
  gp_Ax1 XAxis() const { return gp_Ax1(pos.Location(), pos.XDirection()); }

  //! The axis through the centre along Y.
  gp_Ax1 YAxis() const { return gp_Ax1(pos.Location(), pos.YDirection()); }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Torus Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1.
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Torus Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane of theA2 (its location, X and Y directions).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Torus Mirrored(const gp_Ax2& theA2) const;

  //! Turns the torus by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Torus Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Torus aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales about theP by theS; both radii are multiplied by |theS|.
  void Scale(const gp_Pnt& theP, const Standard_Real theS);

  //! A copy scaled about theP by theS; each radius is multiplied by theS, then made non-negative.
  Standard_NODISCARD gp_Torus Scaled(const gp_Pnt& theP, const Standard_Real theS) const;

  //! Applies theT; both radii are multiplied by |scale factor|.
  void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT; each radius is multiplied by the scale factor, then made non-negative.
  Standard_NODISCARD gp_Torus Transformed(const gp_Trsf& theT) const;

  //! Moves the torus by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Torus Translated(const gp_Vec& theV) const
  {
    gp_Torus aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the torus by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Torus Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Torus aCopy = *this;
    aCopy.pos.Translate(theP1, theP2);
    return aCopy;
  }

private:
  gp_Ax3 pos;
  Standard_Real majorRadius;
  Standard_Real minorRadius;
};

inline void gp_Torus::Scale(const gp_Pnt& theP, const Standard_Real theS)
{
  pos.Scale(theP, theS);
  Standard_Real aFactor = theS;
  if (aFactor < 0)
  {
    aFactor = -aFactor;
  }
  majorRadius *= aFactor;
  minorRadius *= aFactor;
}

inline gp_Torus gp_Torus::Scaled(const gp_Pnt& theP, const Standard_Real theS) const
{
  gp_Torus aCopy = *this;
  aCopy.pos.Scale(theP, theS);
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
  return aCopy;
}

inline void gp_Torus::Transform(const gp_Trsf& theT)
{
  pos.Transform(theT);
  Standard_Real aFactor = theT.ScaleFactor();
  if (aFactor < 0)
  {
    aFactor = -aFactor;
  }
  minorRadius *= aFactor;
  majorRadius *= aFactor;
}

inline gp_Torus gp_Torus::Transformed(const gp_Trsf& theT) const
{
  gp_Torus aCopy = *this;
  aCopy.pos.Transform(theT);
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
  return aCopy;
}

TKMATHLITE_NS_END

#endif
