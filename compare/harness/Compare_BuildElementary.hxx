// TKMath-lite comparison suite: builders and emitters of the elementary 3D geometry (lines, planes,
// conics, elementary surfaces), for the gp_Lin ... gp_Torus cases.
//
// Like Compare_Build.hxx, compiled once per side: the builders use only constructors and setters, so both
// sides build the same objects from the same draws. Besides the families of the axis builders, they draw
// frames whose X direction is parallel (or a hair from parallel) to the main one, zero, negative, NaN and
// infinite radii, minor radii beyond the major one, and cone semi-angles at 0, +-pi/2 and beyond.
#ifndef TKMathLite_Compare_BuildElementary_hxx
#define TKMathLite_Compare_BuildElementary_hxx

#include "harness/Compare_Build.hxx"
#include "harness/Compare_Frames.hxx"

#include <cfloat>
#include <cmath>
#include <limits>

#include <gp_Circ.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Elips.hxx>
#include <gp_Hypr.hxx>
#include <gp_Lin.hxx>
#include <gp_Parab.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

namespace cmp
{

//! A length as a constructor or setter of a radius gets it: mostly non-negative draws of the family (NaN,
//! infinities, denormals and zeros included), sometimes exactly 0, negative, or the raw draw.
CMP_BUILDER inline double radius(In& in)
{
  switch (in.pick(10))
  {
  case 0:
    return 0.0;
  case 1:
    return -std::fabs(in.ordinary());
  case 2:
    return in.real();
  case 3:
    return std::fabs(in.ordinary()) + 1.0;
  default:
    return std::fabs(in.real());
  }
}

//! A cone semi-angle: valid ones mostly, also the edges of the valid range (0, +-gp::Resolution(), +-pi/2
//! and one ulp inside), angles beyond it (pi, 2, -3, 1e300), specials, and any draw of the family.
CMP_BUILDER inline double semiAngle(In& in)
{
  static const double kEdges[] = {0.0,
                                  -0.0,
                                  DBL_MIN,
                                  -DBL_MIN,
                                  2.0 * DBL_MIN,
                                  4.9406564584124654e-324,
                                  1e-300,
                                  M_PI_2,
                                  -M_PI_2,
                                  1.5707963267948963, // pi/2 one ulp down: valid, tan ~ 1.6e16
                                  -1.5707963267948963,
                                  1.5707963267948961, // two ulps down
                                  1.5707963267948968, // one ulp up: invalid
                                  M_PI_4,
                                  -M_PI_4,
                                  M_PI,
                                  -M_PI,
                                  2.0,
                                  -3.0,
                                  1e300,
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN()};
  switch (in.pick(6))
  {
  case 0:
    return kEdges[in.pick(static_cast<int>(sizeof(kEdges) / sizeof(kEdges[0])))];
  case 1:
    return in.angle();
  case 2:
    return in.real();
  default:
  {
    const double anAngle = 0.01 + 1.55 * in.unitInterval();
    return in.flag() ? -anAngle : anAngle;
  }
  }
}

//! A length for the builders of the objects other members are called on: the family of radius() with
//! fewer negative draws, so that most objects get built (the constructor and setter cases take radius()).
CMP_BUILDER inline double builtRadius(In& in) { return in.pick(4) == 0 ? radius(in) : std::fabs(in.real()); }

//! A semi-angle the cone constructor accepts: ordinary ones of either sign, and the valid ends of the
//! range (2 * gp::Resolution(), 1e-300, one and two ulps below pi/2); sometimes any semiAngle() draw.
CMP_BUILDER inline double validSemiAngle(In& in)
{
  static const double kValidEdges[] = {2.0 * DBL_MIN,      1e-300, 1e-8,  1.5707963267948963,
                                       1.5707963267948961, 1.5,    M_PI_4};
  switch (in.pick(8))
  {
  case 0:
    return semiAngle(in);
  case 1:
    return kValidEdges[in.pick(static_cast<int>(sizeof(kValidEdges) / sizeof(kValidEdges[0])))] *
           (in.flag() ? 1.0 : -1.0);
  default:
  {
    const double anAngle = 0.01 + 1.55 * in.unitInterval();
    return in.flag() ? -anAngle : anAngle;
  }
  }
}

} // namespace cmp

namespace CMP_SIDE_NS
{

//! Right-handed frames of every kind ax2() gives, and frames whose X direction is (nearly) the main one:
//! exactly parallel or opposite throws Standard_ConstructionError on both sides.
CMP_BUILDER inline gp_Ax2 frame2(cmp::In& in)
{
  if (in.pick(8) != 0)
  {
    return ax2(in);
  }
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  return gp_Ax2(aP, aN, nearDir(in, aN));
}

//! Frames of either handedness, of every kind ax3() gives, and with X (nearly) along the main direction.
CMP_BUILDER inline gp_Ax3 frame3(cmp::In& in)
{
  if (in.pick(8) != 0)
  {
    return ax3(in);
  }
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  gp_Ax3 aFrame(aP, aN, nearDir(in, aN));
  if (in.flag())
  {
    aFrame.YReverse();
  }
  return aFrame;
}

//! An axis along (or a hair from) a direction of theFrame, or a draw: for SetAxis and the mirrors.
template <class Frame> CMP_BUILDER gp_Ax1 axisNear(cmp::In& in, const Frame& theFrame)
{
  const gp_Pnt aP = in.pick(3) == 0 ? theFrame.Location() : pnt(in);
  return gp_Ax1(aP, branchDir(in, theFrame));
}

CMP_BUILDER inline gp_Lin lin(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
    return gp_Lin();
  case 1:
  {
    const gp_Pnt aP = pnt(in);
    const gp_Dir aD = dir(in);
    return gp_Lin(aP, aD);
  }
  default:
    return gp_Lin(ax1(in));
  }
}

CMP_BUILDER inline gp_Pln pln(cmp::In& in)
{
  switch (in.pick(8))
  {
  case 0:
    return gp_Pln();
  case 1:
  {
    const gp_Pnt aP = pnt(in);
    const gp_Dir aN = dir(in);
    return gp_Pln(aP, aN);
  }
  case 2:
  {
    const double anA = in.real(), aB = in.real(), aC = in.real(), aD = in.real();
    return gp_Pln(anA, aB, aC, aD);
  }
  default:
    return gp_Pln(frame3(in));
  }
}

CMP_BUILDER inline gp_Circ circ(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Circ();
  }
  const gp_Ax2 aFrame = frame2(in);
  return gp_Circ(aFrame, cmp::builtRadius(in));
}

//! Ellipses: the radii drawn in order mostly, sometimes as they come (a minor radius beyond the major one
//! throws), equal radii (a circle), a null minor radius (a segment).
CMP_BUILDER inline gp_Elips elips(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Elips();
  }
  const gp_Ax2 aFrame = frame2(in);
  double aMajor = cmp::builtRadius(in);
  double aMinor = cmp::builtRadius(in);
  switch (in.pick(8))
  {
  case 0:
    break;
  case 1:
    aMinor = aMajor;
    break;
  case 2:
    aMinor = 0.0;
    break;
  default:
    if (aMinor > aMajor)
    {
      const double aSwap = aMajor;
      aMajor = aMinor;
      aMinor = aSwap;
    }
    break;
  }
  return gp_Elips(aFrame, aMajor, aMinor);
}

CMP_BUILDER inline gp_Hypr hypr(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Hypr(); // its minor radius is RealFirst(), a negative number
  }
  const gp_Ax2 aFrame = frame2(in);
  const double aMajor = cmp::builtRadius(in);
  return gp_Hypr(aFrame, aMajor, cmp::builtRadius(in));
}

CMP_BUILDER inline gp_Parab parab(cmp::In& in)
{
  switch (in.pick(12))
  {
  case 0:
    return gp_Parab();
  case 1:
  case 2:
  {
    // from a directrix and a focus (the focus on the directrix throws)
    const gp_Ax1 aDirectrix = ax1(in);
    const gp_Pnt aFocus = in.pick(6) == 0 ? aDirectrix.Location() : pnt(in);
    return gp_Parab(aDirectrix, aFocus);
  }
  default:
  {
    const gp_Ax2 aFrame = frame2(in);
    return gp_Parab(aFrame, cmp::builtRadius(in));
  }
  }
}

CMP_BUILDER inline gp_Cylinder cylinder(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Cylinder();
  }
  const gp_Ax3 aFrame = frame3(in);
  return gp_Cylinder(aFrame, cmp::builtRadius(in));
}

CMP_BUILDER inline gp_Cone cone(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Cone();
  }
  const gp_Ax3 aFrame = frame3(in);
  const double anAngle = cmp::validSemiAngle(in);
  gp_Cone aCone(aFrame, anAngle, cmp::builtRadius(in));
  if (in.pick(4) == 0)
  {
    aCone.VReverse(); // the semi-angle changes sign with the axis
  }
  return aCone;
}

CMP_BUILDER inline gp_Sphere sphere(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Sphere();
  }
  const gp_Ax3 aFrame = frame3(in);
  return gp_Sphere(aFrame, cmp::builtRadius(in));
}

//! Tori: radii in any order (a minor radius beyond the major one makes a self-intersecting torus), equal
//! radii, a null major or minor radius.
CMP_BUILDER inline gp_Torus torus(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Torus();
  }
  const gp_Ax3 aFrame = frame3(in);
  double aMajor = cmp::builtRadius(in);
  double aMinor = cmp::builtRadius(in);
  switch (in.pick(6))
  {
  case 0:
    aMinor = aMajor;
    break;
  case 1:
    aMinor = aMajor + std::fabs(in.ordinary()); // minor beyond major
    break;
  default:
    break;
  }
  return gp_Torus(aFrame, aMajor, aMinor);
}

CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Lin& theL) { emit(out, theL.Position()); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Pln& theP) { emit(out, theP.Position()); }
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Circ& theC)
{
  emit(out, theC.Position());
  out.put(theC.Radius());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Elips& theE)
{
  emit(out, theE.Position());
  out.put(theE.MajorRadius());
  out.put(theE.MinorRadius());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Hypr& theH)
{
  emit(out, theH.Position());
  out.put(theH.MajorRadius());
  out.put(theH.MinorRadius());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Parab& theP)
{
  emit(out, theP.Position());
  out.put(theP.Focal());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Cylinder& theC)
{
  emit(out, theC.Position());
  out.put(theC.Radius());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Cone& theC)
{
  emit(out, theC.Position());
  out.put(theC.RefRadius());
  out.put(theC.SemiAngle());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Sphere& theS)
{
  emit(out, theS.Position());
  out.put(theS.Radius());
}
CMP_HARNESS_NOINLINE inline void emit(cmp::Out& out, const gp_Torus& theT)
{
  emit(out, theT.Position());
  out.put(theT.MajorRadius());
  out.put(theT.MinorRadius());
}

//! Runs theStep, which changes theShape in place, and emits theShape after it, also when it throws (a
//! failed step may leave the object partly changed: that state is compared too).
template <class Shape, class Step> void emitAfter(cmp::Out& out, Shape& theShape, Step theStep)
{
  try
  {
    theStep();
  }
  catch (const Standard_Failure&)
  {
    emit(out, theShape);
    throw;
  }
  emit(out, theShape);
}

} // namespace CMP_SIDE_NS

#endif
