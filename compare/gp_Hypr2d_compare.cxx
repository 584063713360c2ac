// TKMath-lite comparison cases: gp_Hypr2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2dCurves.hxx"

#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Hypr2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Hypr2d, "gp_Hypr2d()", zero)
{
  (void)in;
  emit(out, gp_Hypr2d());
}

CMP_CASE(gp_Hypr2d, "gp_Hypr2d(gp_Ax2d, Standard_Real, Standard_Real, Standard_Boolean)", random)
{
  const gp_Ax2d anAxis = ax2d(in);
  const double aMajor = cmp::radius(in);
  const double aMinor = cmp::radius(in);
  if (in.flag())
  {
    emit(out, gp_Hypr2d(anAxis, aMajor, aMinor));
    return;
  }
  emit(out, gp_Hypr2d(anAxis, aMajor, aMinor, in.flag()));
}

CMP_CASE(gp_Hypr2d, "gp_Hypr2d(gp_Ax22d, Standard_Real, Standard_Real)", random)
{
  const gp_Ax22d aFrame = curveFrame(in);
  const double aMajor = cmp::radius(in);
  emit(out, gp_Hypr2d(aFrame, aMajor, cmp::radius(in)));
}

CMP_CASE(gp_Hypr2d, "SetMajorRadius(Standard_Real)", random)
{
  gp_Hypr2d aH = hypr2d(in);
  const double aRadius = cmp::radius(in);
  emitAfterStep(out, aH, [&] { aH.SetMajorRadius(aRadius); });
}

CMP_CASE(gp_Hypr2d, "SetMinorRadius(Standard_Real)", random)
{
  gp_Hypr2d aH = hypr2d(in);
  const double aRadius = cmp::radius(in);
  emitAfterStep(out, aH, [&] { aH.SetMinorRadius(aRadius); });
}

CMP_CASE(gp_Hypr2d, "Asymptote1() const", random) { emit(out, hypr2d(in).Asymptote1()); }

CMP_CASE(gp_Hypr2d, "Asymptote2() const", random) { emit(out, hypr2d(in).Asymptote2()); }

CMP_CASE(gp_Hypr2d, "Asymptote2() const", equal)
{
  // Equal radii: Y - (b / a) Y is the null vector (throws).
  gp_Hypr2d aH = hypr2d(in);
  aH.SetMinorRadius(aH.MajorRadius());
  emit(out, aH.Asymptote2());
}

CMP_CASE(gp_Hypr2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         edges)
{
  static const double kRadii[][2] = {{3.0, 2.0}, {3.0, 0.0}, {0.0, 0.0}, {1e-155, 1e-156}, {1e-160, 1e-150}};
  const double* aRow = kRadii[in.caseIndex() % 5];
  const gp_Ax2d anAxis = in.flag() ? gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)) : ax2d(in);
  emitCoefficients(out, gp_Hypr2d(anAxis, aRow[0], aRow[1], in.flag()));
}

CMP_CASE(gp_Hypr2d, "ConjugateBranch1() const", random) { emit(out, hypr2d(in).ConjugateBranch1()); }

CMP_CASE(gp_Hypr2d, "ConjugateBranch2() const", random) { emit(out, hypr2d(in).ConjugateBranch2()); }

CMP_CASE(gp_Hypr2d, "Directrix1() const", random) { emit(out, hypr2d(in).Directrix1()); }

CMP_CASE(gp_Hypr2d, "Directrix2() const", random) { emit(out, hypr2d(in).Directrix2()); }

CMP_CASE(gp_Hypr2d, "Eccentricity() const", random) { out.put(hypr2d(in).Eccentricity()); }

CMP_CASE(gp_Hypr2d, "Focal() const", random) { out.put(hypr2d(in).Focal()); }

CMP_CASE(gp_Hypr2d, "Focus1() const", random) { emit(out, hypr2d(in).Focus1()); }

CMP_CASE(gp_Hypr2d, "Focus2() const", random) { emit(out, hypr2d(in).Focus2()); }

CMP_CASE(gp_Hypr2d, "Location() const", random) { emit(out, hypr2d(in).Location()); }

CMP_CASE(gp_Hypr2d, "MajorRadius() const", random) { out.put(hypr2d(in).MajorRadius()); }

CMP_CASE(gp_Hypr2d, "MinorRadius() const", random) { out.put(hypr2d(in).MinorRadius()); }

CMP_CASE(gp_Hypr2d, "OtherBranch() const", random) { emit(out, hypr2d(in).OtherBranch()); }

CMP_CASE(gp_Hypr2d, "Parameter() const", random) { out.put(hypr2d(in).Parameter()); }

CMP_CASE(gp_Hypr2d, "SetLocation(gp_Pnt2d)", random) { caseSetLocation(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "SetAxis(gp_Ax22d)", random) { caseSetAxis(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "SetXAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, hypr2d, true); }

CMP_CASE(gp_Hypr2d, "SetYAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, hypr2d, false); }

CMP_CASE(gp_Hypr2d, "Axis() const", random) { emit(out, hypr2d(in).Axis()); }

CMP_CASE(gp_Hypr2d, "XAxis() const", random) { emit(out, hypr2d(in).XAxis()); }

CMP_CASE(gp_Hypr2d, "YAxis() const", random) { emit(out, hypr2d(in).YAxis()); }

CMP_CASE(gp_Hypr2d, "Reverse()", random) { caseReverse(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Reversed() const", random) { caseReversed(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "IsDirect() const", random) { caseIsDirect(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Mirror(gp_Pnt2d)", random) { caseMirrorPoint(in, out, hypr2d, false); }

CMP_CASE(gp_Hypr2d, "Mirror(gp_Pnt2d)", self) { caseMirrorPoint(in, out, hypr2d, true); }

CMP_CASE(gp_Hypr2d, "Mirrored(gp_Pnt2d) const", random) { caseMirroredPoint(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Mirror(gp_Ax2d)", random) { caseMirrorAxis(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Mirrored(gp_Ax2d) const", random) { caseMirroredAxis(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Rotate(gp_Pnt2d, Standard_Real)", random) { caseRotate(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Rotated(gp_Pnt2d, Standard_Real) const", random) { caseRotated(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Scale(gp_Pnt2d, Standard_Real)", random) { caseScale(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Scaled(gp_Pnt2d, Standard_Real) const", random) { caseScaled(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Transform(gp_Trsf2d)", forms) { caseTransform(in, out, hypr2d, true); }

CMP_CASE(gp_Hypr2d, "Transform(gp_Trsf2d)", random) { caseTransform(in, out, hypr2d, false); }

CMP_CASE(gp_Hypr2d, "Transformed(gp_Trsf2d) const", forms) { caseTransformed(in, out, hypr2d, true); }

CMP_CASE(gp_Hypr2d, "Transformed(gp_Trsf2d) const", random) { caseTransformed(in, out, hypr2d, false); }

CMP_CASE(gp_Hypr2d, "Translate(gp_Vec2d)", random) { caseTranslateVec(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Translated(gp_Vec2d) const", random) { caseTranslatedVec(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random) { caseTranslatePoints(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random) { caseTranslatedPoints(in, out, hypr2d); }

CMP_CASE(gp_Hypr2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         random)
{
  emitCoefficients(out, hypr2d(in));
}

CMP_CASE(gp_Hypr2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         aliased)
{
  emitAliasedCoefficients(out, hypr2d(in), in.caseIndex());
}

CMP_SIDE_END
