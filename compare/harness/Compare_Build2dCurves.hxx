// TKMath-lite comparison suite: builders and emitters of the 2D curves (gp_Lin2d, gp_Circ2d, gp_Elips2d,
// gp_Hypr2d, gp_Parab2d), for their comparison cases.
//
// Compiled once per side like Compare_Build2d.hxx: the builders use only constructors and setters (and the
// mirrors and transformations of gp_Ax22d, for frames whose directions are no longer exactly unit or
// normal), so both sides build the same objects from the same draws. Besides the families of the 2D
// builders, they draw frames of either sense, zero, negative, NaN and infinite radii and focal lengths,
// lines from implicit equations, parabolas from a directrix and a focus (the focus on the directrix
// included), and points on the curve, at its centre and at its foci.
#ifndef TKMathLite_Compare_Build2dCurves_hxx
#define TKMathLite_Compare_Build2dCurves_hxx

#include "harness/Compare_Build2d.hxx"
#include "harness/Compare_BuildElementary.hxx"

#include <cmath>
#include <limits>

#include <gp_Circ2d.hxx>
#include <gp_Elips2d.hxx>
#include <gp_Hypr2d.hxx>
#include <gp_Lin2d.hxx>
#include <gp_Parab2d.hxx>

namespace CMP_SIDE_NS
{

//! Plane frames of every kind ax22d() gives, and one time in five a frame moved by a mirror in a line or
//! by a transformation of any kind (its directions then need not be unit, normal, or of the setters' sense).
CMP_BUILDER inline gp_Ax22d curveFrame(cmp::In& in)
{
  gp_Ax22d aFrame = ax22d(in);
  switch (in.pick(10))
  {
  case 0:
    aFrame.Mirror(ax2d(in));
    break;
  case 1:
    aFrame.Transform(anyTrsf2d(in));
    break;
  default:
    break;
  }
  return aFrame;
}

//! Coefficients of an implicit line: random draws, axis-parallel ones (a null first or second
//! coefficient), both null (throws), and tiny ones whose squares underflow below gp::Resolution().
CMP_BUILDER inline void lineCoefficients(cmp::In& in, double& theA, double& theB, double& theC)
{
  theA = in.real();
  theB = in.real();
  theC = in.real();
  switch (in.pick(8))
  {
  case 0:
    theA = in.flag() ? 0.0 : -0.0;
    break;
  case 1:
    theB = in.flag() ? 0.0 : -0.0;
    break;
  case 2:
    theA = 0.0;
    theB = 0.0;
    break;
  case 3:
    theA *= 1e-160;
    theB *= 1e-160;
    break;
  default:
    break;
  }
}

CMP_BUILDER inline gp_Lin2d lin2d(cmp::In& in)
{
  switch (in.pick(8))
  {
  case 0:
    return gp_Lin2d();
  case 1:
  {
    const gp_Pnt2d aP = pnt2d(in);
    const gp_Dir2d aD = dir2d(in);
    return gp_Lin2d(aP, aD);
  }
  case 2:
  {
    double anA = 0.0, aB = 0.0, aC = 0.0;
    lineCoefficients(in, anA, aB, aC);
    return gp_Lin2d(anA, aB, aC);
  }
  case 3:
  {
    gp_Ax2d anAxis = ax2d(in);
    anAxis.Transform(anyTrsf2d(in)); // a direction no longer exactly unit
    return gp_Lin2d(anAxis);
  }
  default:
    return gp_Lin2d(ax2d(in));
  }
}

//! A second line related to theL: the same, reversed, moved along its normal, turned a hair, normal, or a draw.
CMP_BUILDER inline gp_Lin2d relatedLin2d(cmp::In& in, const gp_Lin2d& theL)
{
  switch (in.pick(8))
  {
  case 0:
    return theL;
  case 1:
    return theL.Reversed();
  case 2:
  {
    const gp_Dir2d& aD = theL.Direction();
    const double anOffset = in.real();
    return gp_Lin2d(gp_Pnt2d(theL.Location().X() - anOffset * aD.Y(), theL.Location().Y() + anOffset * aD.X()),
                    in.flag() ? aD : aD.Reversed());
  }
  case 3:
  {
    const gp_Pnt2d aP = pnt2d(in);
    return gp_Lin2d(aP, relatedDir2d(in, theL.Direction()));
  }
  default:
    return lin2d(in);
  }
}

CMP_BUILDER inline gp_Circ2d circ2d(cmp::In& in)
{
  switch (in.pick(12))
  {
  case 0:
    return gp_Circ2d();
  case 1:
  case 2:
  case 3:
  {
    const gp_Ax2d anAxis = ax2d(in);
    const double aRadius = cmp::builtRadius(in);
    return gp_Circ2d(anAxis, aRadius, in.flag());
  }
  default:
  {
    const gp_Ax22d aFrame = curveFrame(in);
    return gp_Circ2d(aFrame, cmp::builtRadius(in));
  }
  }
}

//! Two radii for an ellipse: in order mostly, equal (a circle), a null minor radius (a segment), both
//! null, tiny ones whose squares fall below gp::Resolution(), or as drawn (then out of order may throw).
CMP_BUILDER inline void ellipseRadii(cmp::In& in, double& theMajor, double& theMinor)
{
  theMajor = cmp::builtRadius(in);
  theMinor = cmp::builtRadius(in);
  switch (in.pick(10))
  {
  case 0:
    break;
  case 1:
    theMinor = theMajor;
    break;
  case 2:
    theMinor = 0.0;
    break;
  case 3:
    theMajor = 0.0;
    theMinor = 0.0;
    break;
  case 4:
    theMajor = 1e-155 * (1.0 + in.unitInterval());
    theMinor = in.flag() ? 1e-156 : 0.0;
    break;
  default:
    if (theMinor > theMajor)
    {
      const double aSwap = theMajor;
      theMajor = theMinor;
      theMinor = aSwap;
    }
    break;
  }
}

CMP_BUILDER inline gp_Elips2d elips2d(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Elips2d();
  }
  double aMajor = 0.0, aMinor = 0.0;
  ellipseRadii(in, aMajor, aMinor);
  if (in.pick(3) == 0)
  {
    const gp_Ax2d anAxis = ax2d(in);
    return gp_Elips2d(anAxis, aMajor, aMinor, in.flag());
  }
  const gp_Ax22d aFrame = curveFrame(in);
  return gp_Elips2d(aFrame, aMajor, aMinor);
}

//! Two radii for a hyperbola: any non-negative draws, in either order, equal, one or both null, or tiny.
CMP_BUILDER inline void hyperbolaRadii(cmp::In& in, double& theMajor, double& theMinor)
{
  theMajor = cmp::builtRadius(in);
  theMinor = cmp::builtRadius(in);
  switch (in.pick(10))
  {
  case 0:
    theMinor = theMajor;
    break;
  case 1:
    theMinor = 0.0;
    break;
  case 2:
    theMajor = 0.0;
    break;
  case 3:
    theMajor = 1e-155 * (1.0 + in.unitInterval());
    theMinor = in.flag() ? 1e-156 : 0.0;
    break;
  default:
    break;
  }
}

CMP_BUILDER inline gp_Hypr2d hypr2d(cmp::In& in)
{
  if (in.pick(12) == 0)
  {
    return gp_Hypr2d();
  }
  double aMajor = 0.0, aMinor = 0.0;
  hyperbolaRadii(in, aMajor, aMinor);
  if (in.pick(3) == 0)
  {
    const gp_Ax2d anAxis = ax2d(in);
    return gp_Hypr2d(anAxis, aMajor, aMinor, in.flag());
  }
  const gp_Ax22d aFrame = curveFrame(in);
  return gp_Hypr2d(aFrame, aMajor, aMinor);
}

//! A focus for a parabola of directrix theD: a draw, on the directrix (its location or further along it),
//! a hair off it, or far off it (whose squared distance overflows).
CMP_BUILDER inline gp_Pnt2d focusFor(cmp::In& in, const gp_Ax2d& theD)
{
  const gp_Pnt2d& aL = theD.Location();
  const gp_Dir2d& aD = theD.Direction();
  switch (in.pick(8))
  {
  case 0:
    return aL;
  case 1:
  {
    const double t = in.real();
    return gp_Pnt2d(aL.X() + t * aD.X(), aL.Y() + t * aD.Y());
  }
  case 2:
  {
    const double anOffset = in.flag() ? 1e-300 : 1e-12;
    return gp_Pnt2d(aL.X() - anOffset * aD.Y(), aL.Y() + anOffset * aD.X());
  }
  case 3:
    return gp_Pnt2d(aL.X() + (in.flag() ? 1e300 : -1e300), aL.Y() + 1e300);
  default:
    return pnt2d(in);
  }
}

CMP_BUILDER inline gp_Parab2d parab2d(cmp::In& in)
{
  switch (in.pick(12))
  {
  case 0:
    return gp_Parab2d();
  case 1:
  case 2:
  case 3:
  {
    const gp_Ax2d aDirectrix = ax2d(in);
    const gp_Pnt2d aFocus = focusFor(in, aDirectrix);
    return gp_Parab2d(aDirectrix, aFocus, in.flag());
  }
  case 4:
  case 5:
  {
    const gp_Ax2d anAxis = ax2d(in);
    const double aFocal = cmp::builtRadius(in);
    return gp_Parab2d(anAxis, aFocal, in.flag());
  }
  default:
  {
    const gp_Ax22d aFrame = curveFrame(in);
    return gp_Parab2d(aFrame, cmp::builtRadius(in));
  }
  }
}

//! The point of the frame theFrame at local coordinates (theU, theV), written out so that both sides
//! compute the same bits from the same frame.
CMP_BUILDER inline gp_Pnt2d framePoint(const gp_Ax22d& theFrame, const double theU, const double theV)
{
  const gp_Pnt2d& aC = theFrame.Location();
  const gp_Dir2d& aX = theFrame.XDirection();
  const gp_Dir2d& aY = theFrame.YDirection();
  return gp_Pnt2d(aC.X() + theU * aX.X() + theV * aY.X(), aC.Y() + theU * aX.Y() + theV * aY.Y());
}

//! A curve parameter: ordinary values, 0, +-pi, +-pi/2, +-inf and NaN.
CMP_BUILDER inline double curveParameter(cmp::In& in)
{
  static const double kEdges[] = {0.0,
                                  -0.0,
                                  M_PI,
                                  -M_PI,
                                  M_PI_2,
                                  -M_PI_2,
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN()};
  if (in.pick(3) == 0)
  {
    return kEdges[in.pick(static_cast<int>(sizeof(kEdges) / sizeof(kEdges[0])))];
  }
  return in.angle();
}

//! A point for the distance members of a circle: a draw, the centre, a point on the circle (at a parameter
//! of curveParameter()), or one a hair inside or outside it.
CMP_BUILDER inline gp_Pnt2d pointNear(cmp::In& in, const gp_Circ2d& theC)
{
  switch (in.pick(6))
  {
  case 0:
    return theC.Location();
  case 1:
  case 2:
  {
    const double t = curveParameter(in);
    const double aR = theC.Radius() * (in.flag() ? 1.0 : 1.0 + (in.flag() ? 1e-12 : -1e-12));
    return framePoint(theC.Position(), aR * std::cos(t), aR * std::sin(t));
  }
  default:
    return pnt2d(in);
  }
}

//! A point for the distance members of a line: a draw, its location, a point on it (at a parameter of
//! curveParameter() or a draw), or a hair off it.
CMP_BUILDER inline gp_Pnt2d pointNear(cmp::In& in, const gp_Lin2d& theL)
{
  const gp_Pnt2d& aL = theL.Location();
  const gp_Dir2d& aD = theL.Direction();
  switch (in.pick(6))
  {
  case 0:
    return aL;
  case 1:
  case 2:
  {
    const double t = in.flag() ? curveParameter(in) : in.real();
    const double anOff = in.flag() ? 0.0 : (in.flag() ? 1e-12 : -1e-300);
    return gp_Pnt2d(aL.X() + t * aD.X() - anOff * aD.Y(), aL.Y() + t * aD.Y() + anOff * aD.X());
  }
  default:
    return pnt2d(in);
  }
}

//! A centre for Scale and Rotate: a draw, the curve's location, or the origin.
template <class Curve> CMP_BUILDER gp_Pnt2d centreFor(cmp::In& in, const Curve& theCurve)
{
  switch (in.pick(5))
  {
  case 0:
    return theCurve.Location();
  case 1:
    return gp_Pnt2d(0.0, 0.0);
  default:
    return pnt2d(in);
  }
}

//! A scale factor: the family's draws, and also 1, -1, +-0, +-inf and NaN.
CMP_BUILDER inline double scaleFactor(cmp::In& in)
{
  static const double kEdges[] = {1.0,
                                  -1.0,
                                  0.0,
                                  -0.0,
                                  2.0,
                                  -0.5,
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN()};
  if (in.pick(4) == 0)
  {
    return kEdges[in.pick(static_cast<int>(sizeof(kEdges) / sizeof(kEdges[0])))];
  }
  return in.real();
}

//! A mirror axis for a curve of frame theFrame: a draw, or through its location along one of its (or a
//! related) direction.
CMP_BUILDER inline gp_Ax2d axisNear2d(cmp::In& in, const gp_Ax22d& theFrame)
{
  if (in.pick(3) == 0)
  {
    return ax2d(in);
  }
  const gp_Pnt2d aP = in.flag() ? theFrame.Location() : pnt2d(in);
  return gp_Ax2d(aP, relatedDir2d(in, in.flag() ? theFrame.XDirection() : theFrame.YDirection()));
}

inline void emit(cmp::Out& out, const gp_Lin2d& theL) { emit(out, theL.Position()); }
inline void emit(cmp::Out& out, const gp_Circ2d& theC)
{
  emit(out, theC.Position());
  out.put(theC.Radius());
}
inline void emit(cmp::Out& out, const gp_Elips2d& theE)
{
  emit(out, theE.Axis());
  out.put(theE.MajorRadius());
  out.put(theE.MinorRadius());
}
inline void emit(cmp::Out& out, const gp_Hypr2d& theH)
{
  emit(out, theH.Axis());
  out.put(theH.MajorRadius());
  out.put(theH.MinorRadius());
}
inline void emit(cmp::Out& out, const gp_Parab2d& theP)
{
  emit(out, theP.Axis());
  out.put(theP.Focal());
}

//! The six coefficients of a conic's implicit equation, each written to its own variable.
template <class Conic> void emitCoefficients(cmp::Out& out, const Conic& theConic)
{
  double anA = 0.0, aB = 0.0, aC = 0.0, aD = 0.0, anE = 0.0, aF = 0.0;
  theConic.Coefficients(anA, aB, aC, aD, anE, aF);
  out.put(anA);
  out.put(aB);
  out.put(aC);
  out.put(aD);
  out.put(anE);
  out.put(aF);
}

//! The same with outputs that alias: all six in one variable, or pairs sharing one (the last write wins).
template <class Conic> void emitAliasedCoefficients(cmp::Out& out, const Conic& theConic, const int theKind)
{
  double aV1 = 7.0, aV2 = 7.0, aV3 = 7.0;
  switch (theKind % 3)
  {
  case 0:
    theConic.Coefficients(aV1, aV1, aV1, aV1, aV1, aV1);
    break;
  case 1:
    theConic.Coefficients(aV1, aV2, aV1, aV2, aV1, aV2);
    break;
  default:
    theConic.Coefficients(aV1, aV2, aV3, aV3, aV2, aV1);
    break;
  }
  out.put(aV1);
  out.put(aV2);
  out.put(aV3);
}

//! Runs theStep, which changes theCurve in place, and emits theCurve after it, also when it throws.
template <class Curve, class Step> void emitAfterStep(cmp::Out& out, Curve& theCurve, Step theStep)
{
  try
  {
    theStep();
  }
  catch (const Standard_Failure&)
  {
    emit(out, theCurve);
    throw;
  }
  emit(out, theCurve);
}

// Case bodies shared by the four conics (the members of the same name and signature): each takes the
// builder of the conic and draws everything else itself.

template <class Conic> void caseSetLocation(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  aC.SetLocation(pnt2d(in));
  emit(out, aC);
}

template <class Conic> void caseSetAxis(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  aC.SetAxis(curveFrame(in));
  emit(out, aC);
}

//! SetXAxis or SetYAxis (theIsX), with an axis along, against or normal to the frame's directions, or a draw.
template <class Conic> void caseSetXYAxis(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&), const bool theIsX)
{
  Conic aC = theBuild(in);
  const gp_Ax2d anAxis = axisNear2d(in, aC.Axis());
  emitAfterStep(out, aC, [&] { theIsX ? aC.SetXAxis(anAxis) : aC.SetYAxis(anAxis); });
}

template <class Conic> void caseReverse(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  emitAfterStep(out, aC, [&] { aC.Reverse(); });
}

template <class Conic> void caseReversed(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  emit(out, theBuild(in).Reversed());
}

template <class Conic> void caseIsDirect(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  out.put(theBuild(in).IsDirect());
}

//! Mirror(gp_Pnt2d): a draw, or (theSelf) the conic's own location, handed on as a reference into it.
template <class Conic> void caseMirrorPoint(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&), const bool theSelf)
{
  Conic aC = theBuild(in);
  if (theSelf)
  {
    emitAfterStep(out, aC, [&] { aC.Mirror(aC.Axis().Location()); });
    return;
  }
  const gp_Pnt2d aP = centreFor(in, aC);
  emitAfterStep(out, aC, [&] { aC.Mirror(aP); });
}

template <class Conic> void caseMirroredPoint(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  emit(out, aC.Mirrored(centreFor(in, aC)));
  emit(out, aC);
}

template <class Conic> void caseMirrorAxis(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  const gp_Ax2d anAxis = axisNear2d(in, aC.Axis());
  emitAfterStep(out, aC, [&] { aC.Mirror(anAxis); });
}

template <class Conic> void caseMirroredAxis(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  emit(out, aC.Mirrored(axisNear2d(in, aC.Axis())));
  emit(out, aC);
}

template <class Conic> void caseRotate(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  const gp_Pnt2d aCentre = centreFor(in, aC);
  aC.Rotate(aCentre, curveParameter(in));
  emit(out, aC);
}

template <class Conic> void caseRotated(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  const gp_Pnt2d aCentre = centreFor(in, aC);
  emit(out, aC.Rotated(aCentre, curveParameter(in)));
}

template <class Conic> void caseScale(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  const gp_Pnt2d aCentre = centreFor(in, aC);
  aC.Scale(aCentre, scaleFactor(in));
  emit(out, aC);
}

template <class Conic> void caseScaled(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  const gp_Pnt2d aCentre = centreFor(in, aC);
  emit(out, aC.Scaled(aCentre, scaleFactor(in)));
}

//! Transform with a transformation of the kind the case index selects (theEveryForm) or of any kind.
template <class Conic>
void caseTransform(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&), const bool theEveryForm)
{
  Conic aC = theBuild(in);
  const gp_Trsf2d aT = theEveryForm ? trsf2dOfCase(in) : anyTrsf2d(in);
  aC.Transform(aT);
  emit(out, aC);
}

template <class Conic>
void caseTransformed(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&), const bool theEveryForm)
{
  const Conic aC = theBuild(in);
  const gp_Trsf2d aT = theEveryForm ? trsf2dOfCase(in) : anyTrsf2d(in);
  emit(out, aC.Transformed(aT));
}

template <class Conic> void caseTranslateVec(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  aC.Translate(vec2d(in));
  emit(out, aC);
}

template <class Conic> void caseTranslatedVec(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  emit(out, aC.Translated(vec2d(in)));
}

template <class Conic> void caseTranslatePoints(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  Conic aC = theBuild(in);
  const gp_Pnt2d aFrom = pnt2d(in);
  const gp_Pnt2d aTo = pnt2d(in);
  aC.Translate(aFrom, aTo);
  emit(out, aC);
}

template <class Conic> void caseTranslatedPoints(cmp::In& in, cmp::Out& out, Conic (*theBuild)(cmp::In&))
{
  const Conic aC = theBuild(in);
  const gp_Pnt2d aFrom = pnt2d(in);
  const gp_Pnt2d aTo = pnt2d(in);
  emit(out, aC.Translated(aFrom, aTo));
}

} // namespace CMP_SIDE_NS

#endif
