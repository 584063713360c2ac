// TKMath-lite comparison cases: gp_Circ2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2dCurves.hxx"

#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Circ2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Circ2d, "gp_Circ2d()", zero)
{
  (void)in;
  emit(out, gp_Circ2d());
}

CMP_CASE(gp_Circ2d, "gp_Circ2d(gp_Ax2d, Standard_Real, Standard_Boolean)", random)
{
  const gp_Ax2d anAxis = ax2d(in);
  const double aRadius = cmp::radius(in);
  if (in.flag())
  {
    emit(out, gp_Circ2d(anAxis, aRadius));
    return;
  }
  emit(out, gp_Circ2d(anAxis, aRadius, in.flag()));
}

CMP_CASE(gp_Circ2d, "gp_Circ2d(gp_Ax22d, Standard_Real)", random)
{
  const gp_Ax22d aFrame = curveFrame(in);
  emit(out, gp_Circ2d(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Circ2d, "SetLocation(gp_Pnt2d)", random) { caseSetLocation(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "SetXAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, circ2d, true); }

CMP_CASE(gp_Circ2d, "SetAxis(gp_Ax22d)", random) { caseSetAxis(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "SetYAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, circ2d, false); }

CMP_CASE(gp_Circ2d, "SetRadius(Standard_Real)", random)
{
  gp_Circ2d aC = circ2d(in);
  const double aRadius = cmp::radius(in);
  emitAfterStep(out, aC, [&] { aC.SetRadius(aRadius); });
}

CMP_CASE(gp_Circ2d, "Area() const", random) { out.put(circ2d(in).Area()); }

CMP_CASE(gp_Circ2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         random)
{
  emitCoefficients(out, circ2d(in));
}

CMP_CASE(gp_Circ2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         aliased)
{
  emitAliasedCoefficients(out, circ2d(in), in.caseIndex());
}

CMP_CASE(gp_Circ2d, "Contains(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Circ2d aC = circ2d(in);
  const gp_Pnt2d aP = pointNear(in, aC);
  out.put(aC.Contains(aP, in.pick(3) == 0 ? 0.0 : std::fabs(in.real())));
}

CMP_CASE(gp_Circ2d, "Distance(gp_Pnt2d) const", random)
{
  const gp_Circ2d aC = circ2d(in);
  out.put(aC.Distance(pointNear(in, aC)));
}

CMP_CASE(gp_Circ2d, "SquareDistance(gp_Pnt2d) const", random)
{
  const gp_Circ2d aC = circ2d(in);
  out.put(aC.SquareDistance(pointNear(in, aC)));
}

CMP_CASE(gp_Circ2d, "Length() const", random) { out.put(circ2d(in).Length()); }

CMP_CASE(gp_Circ2d, "Location() const", random) { emit(out, circ2d(in).Location()); }

CMP_CASE(gp_Circ2d, "Radius() const", random) { out.put(circ2d(in).Radius()); }

CMP_CASE(gp_Circ2d, "Axis() const", random) { emit(out, circ2d(in).Axis()); }

CMP_CASE(gp_Circ2d, "Position() const", random) { emit(out, circ2d(in).Position()); }

CMP_CASE(gp_Circ2d, "XAxis() const", random) { emit(out, circ2d(in).XAxis()); }

CMP_CASE(gp_Circ2d, "YAxis() const", random) { emit(out, circ2d(in).YAxis()); }

CMP_CASE(gp_Circ2d, "Reverse()", random) { caseReverse(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Reversed() const", random) { caseReversed(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "IsDirect() const", random) { caseIsDirect(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Mirror(gp_Pnt2d)", random) { caseMirrorPoint(in, out, circ2d, false); }

CMP_CASE(gp_Circ2d, "Mirror(gp_Pnt2d)", self) { caseMirrorPoint(in, out, circ2d, true); }

CMP_CASE(gp_Circ2d, "Mirrored(gp_Pnt2d) const", random) { caseMirroredPoint(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Mirror(gp_Ax2d)", random) { caseMirrorAxis(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Mirrored(gp_Ax2d) const", random) { caseMirroredAxis(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Rotate(gp_Pnt2d, Standard_Real)", random) { caseRotate(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Rotated(gp_Pnt2d, Standard_Real) const", random) { caseRotated(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Scale(gp_Pnt2d, Standard_Real)", random) { caseScale(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Scaled(gp_Pnt2d, Standard_Real) const", random) { caseScaled(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Transform(gp_Trsf2d)", forms) { caseTransform(in, out, circ2d, true); }

CMP_CASE(gp_Circ2d, "Transform(gp_Trsf2d)", random) { caseTransform(in, out, circ2d, false); }

CMP_CASE(gp_Circ2d, "Transformed(gp_Trsf2d) const", forms) { caseTransformed(in, out, circ2d, true); }

CMP_CASE(gp_Circ2d, "Transformed(gp_Trsf2d) const", random) { caseTransformed(in, out, circ2d, false); }

CMP_CASE(gp_Circ2d, "Translate(gp_Vec2d)", random) { caseTranslateVec(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Translated(gp_Vec2d) const", random) { caseTranslatedVec(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random) { caseTranslatePoints(in, out, circ2d); }

CMP_CASE(gp_Circ2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random) { caseTranslatedPoints(in, out, circ2d); }

CMP_SIDE_END
