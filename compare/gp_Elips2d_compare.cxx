// TKMath-lite comparison cases: gp_Elips2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2dCurves.hxx"

#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Elips2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Elips2d, "gp_Elips2d()", zero)
{
  (void)in;
  emit(out, gp_Elips2d());
}

CMP_CASE(gp_Elips2d, "gp_Elips2d(gp_Ax2d, Standard_Real, Standard_Real, Standard_Boolean)", random)
{
  const gp_Ax2d anAxis = ax2d(in);
  const double aMajor = cmp::radius(in);
  const double aMinor = in.flag() ? cmp::radius(in) : aMajor;
  if (in.flag())
  {
    emit(out, gp_Elips2d(anAxis, aMajor, aMinor));
    return;
  }
  emit(out, gp_Elips2d(anAxis, aMajor, aMinor, in.flag()));
}

CMP_CASE(gp_Elips2d, "gp_Elips2d(gp_Ax22d, Standard_Real, Standard_Real)", random)
{
  const gp_Ax22d aFrame = curveFrame(in);
  const double aMajor = cmp::radius(in);
  emit(out, gp_Elips2d(aFrame, aMajor, cmp::radius(in)));
}

CMP_CASE(gp_Elips2d, "gp_Elips2d(gp_Ax22d, Standard_Real, Standard_Real)", ordered)
{
  // Through the builder: radii in order mostly, equal, null or tiny.
  emit(out, elips2d(in));
}

CMP_CASE(gp_Elips2d, "SetMajorRadius(Standard_Real)", random)
{
  gp_Elips2d anE = elips2d(in);
  const double aRadius = in.flag() ? cmp::radius(in) : anE.MinorRadius();
  emitAfterStep(out, anE, [&] { anE.SetMajorRadius(aRadius); });
}

CMP_CASE(gp_Elips2d, "SetMinorRadius(Standard_Real)", random)
{
  gp_Elips2d anE = elips2d(in);
  const double aRadius = in.flag() ? cmp::radius(in) : anE.MajorRadius();
  emitAfterStep(out, anE, [&] { anE.SetMinorRadius(aRadius); });
}

CMP_CASE(gp_Elips2d, "Area() const", random) { out.put(elips2d(in).Area()); }

CMP_CASE(gp_Elips2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         edges)
{
  // The examples of the spec: a circle-free ellipse, its flat case, both radii null, tiny radii.
  static const double kRadii[][2] = {{3.0, 2.0}, {3.0, 0.0}, {0.0, 0.0}, {1e-155, 1e-156}, {1e-150, 1e-160}};
  const double* aRow = kRadii[in.caseIndex() % 5];
  const gp_Ax2d anAxis = in.flag() ? gp_Ax2d(gp_Pnt2d(1.0, 2.0), gp_Dir2d(1.0, 0.0)) : ax2d(in);
  emitCoefficients(out, gp_Elips2d(anAxis, aRow[0], aRow[1], in.flag()));
}

CMP_CASE(gp_Elips2d, "Directrix1() const", random) { emit(out, elips2d(in).Directrix1()); }

CMP_CASE(gp_Elips2d, "Directrix2() const", random) { emit(out, elips2d(in).Directrix2()); }

CMP_CASE(gp_Elips2d, "Eccentricity() const", random) { out.put(elips2d(in).Eccentricity()); }

CMP_CASE(gp_Elips2d, "Focal() const", random) { out.put(elips2d(in).Focal()); }

CMP_CASE(gp_Elips2d, "Focus1() const", random) { emit(out, elips2d(in).Focus1()); }

CMP_CASE(gp_Elips2d, "Focus2() const", random) { emit(out, elips2d(in).Focus2()); }

CMP_CASE(gp_Elips2d, "Location() const", random) { emit(out, elips2d(in).Location()); }

CMP_CASE(gp_Elips2d, "MajorRadius() const", random) { out.put(elips2d(in).MajorRadius()); }

CMP_CASE(gp_Elips2d, "MinorRadius() const", random) { out.put(elips2d(in).MinorRadius()); }

CMP_CASE(gp_Elips2d, "Parameter() const", random) { out.put(elips2d(in).Parameter()); }

CMP_CASE(gp_Elips2d, "SetLocation(gp_Pnt2d)", random) { caseSetLocation(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "SetAxis(gp_Ax22d)", random) { caseSetAxis(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "SetXAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, elips2d, true); }

CMP_CASE(gp_Elips2d, "SetYAxis(gp_Ax2d)", random) { caseSetXYAxis(in, out, elips2d, false); }

CMP_CASE(gp_Elips2d, "Axis() const", random) { emit(out, elips2d(in).Axis()); }

CMP_CASE(gp_Elips2d, "XAxis() const", random) { emit(out, elips2d(in).XAxis()); }

CMP_CASE(gp_Elips2d, "YAxis() const", random) { emit(out, elips2d(in).YAxis()); }

CMP_CASE(gp_Elips2d, "Reverse()", random) { caseReverse(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Reversed() const", random) { caseReversed(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "IsDirect() const", random) { caseIsDirect(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Mirror(gp_Pnt2d)", random) { caseMirrorPoint(in, out, elips2d, false); }

CMP_CASE(gp_Elips2d, "Mirror(gp_Pnt2d)", self) { caseMirrorPoint(in, out, elips2d, true); }

CMP_CASE(gp_Elips2d, "Mirrored(gp_Pnt2d) const", random) { caseMirroredPoint(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Mirror(gp_Ax2d)", random) { caseMirrorAxis(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Mirrored(gp_Ax2d) const", random) { caseMirroredAxis(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Rotate(gp_Pnt2d, Standard_Real)", random) { caseRotate(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Rotated(gp_Pnt2d, Standard_Real) const", random) { caseRotated(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Scale(gp_Pnt2d, Standard_Real)", random) { caseScale(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Scaled(gp_Pnt2d, Standard_Real) const", random) { caseScaled(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Transform(gp_Trsf2d)", forms) { caseTransform(in, out, elips2d, true); }

CMP_CASE(gp_Elips2d, "Transform(gp_Trsf2d)", random) { caseTransform(in, out, elips2d, false); }

CMP_CASE(gp_Elips2d, "Transformed(gp_Trsf2d) const", forms) { caseTransformed(in, out, elips2d, true); }

CMP_CASE(gp_Elips2d, "Transformed(gp_Trsf2d) const", random) { caseTransformed(in, out, elips2d, false); }

CMP_CASE(gp_Elips2d, "Translate(gp_Vec2d)", random) { caseTranslateVec(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Translated(gp_Vec2d) const", random) { caseTranslatedVec(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random) { caseTranslatePoints(in, out, elips2d); }

CMP_CASE(gp_Elips2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random) { caseTranslatedPoints(in, out, elips2d); }

CMP_CASE(gp_Elips2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         random)
{
  emitCoefficients(out, elips2d(in));
}

CMP_CASE(gp_Elips2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         aliased)
{
  emitAliasedCoefficients(out, elips2d(in), in.caseIndex());
}

CMP_SIDE_END
