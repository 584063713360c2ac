// TKMath-lite comparison cases: gp_Parab2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2dCurves.hxx"

#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Parab2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Parab2d, "gp_Parab2d()", zero)
{
  (void)in;
  emit(out, gp_Parab2d());
}

CMP_CASE(gp_Parab2d, "gp_Parab2d(gp_Ax2d, Standard_Real, Standard_Boolean)", random)
{
  const gp_Ax2d anAxis = ax2d(in);
  const double aFocal = cmp::radius(in);
  if (in.flag())
  {
    emit(out, gp_Parab2d(anAxis, aFocal));
    return;
  }
  emit(out, gp_Parab2d(anAxis, aFocal, in.flag()));
}

CMP_CASE(gp_Parab2d, "gp_Parab2d(gp_Ax22d, Standard_Real)", random)
{
  const gp_Ax22d aFrame = curveFrame(in);
  emit(out, gp_Parab2d(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Parab2d, "gp_Parab2d(gp_Ax2d, gp_Pnt2d, Standard_Boolean)", random)
{
  const gp_Ax2d aDirectrix = ax2d(in);
  const gp_Pnt2d aFocus = focusFor(in, aDirectrix);
  note(out, aDirectrix);
  note(out, aFocus);
  if (in.flag())
  {
    emit(out, gp_Parab2d(aDirectrix, aFocus));
    return;
  }
  emit(out, gp_Parab2d(aDirectrix, aFocus, in.flag()));
}

CMP_CASE(gp_Parab2d, "gp_Parab2d(gp_Ax2d, gp_Pnt2d, Standard_Boolean)", edges)
{
  // The examples of the spec: focus off, on the directrix (either sense), NaN, a null directrix direction
  // (the (0, 0) a gp_Dir2d can hold), an offset whose square overflows.
  const int aKind = in.caseIndex() % 6;
  const gp_Ax2d aDirectrix(gp_Pnt2d(0.0, 0.0), aKind == 0 ? gp_Dir2d(0.0, 1.0) : gp_Dir2d(1.0, 0.0));
  switch (aKind)
  {
  case 0:
    emit(out, gp_Parab2d(aDirectrix, gp_Pnt2d(2.0, 0.0)));
    break;
  case 1:
  case 2:
    emit(out, gp_Parab2d(aDirectrix, gp_Pnt2d(0.0, 0.0), aKind == 1));
    break;
  case 3:
    emit(out, gp_Parab2d(aDirectrix, gp_Pnt2d(std::numeric_limits<double>::quiet_NaN(), 1.0), in.flag()));
    break;
  case 4:
  {
    // gp_Dir2d(1e300, 1e300) divides by an infinite length: the direction (0, 0).
    const gp_Ax2d aNullDirectrix(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1e300, 1e300));
    emit(out, gp_Parab2d(aNullDirectrix, gp_Pnt2d(0.0, 0.0), in.flag()));
    break;
  }
  default:
  {
    // Along (1, -1) the foot of (1e300, 1e300) is the origin: the offset's square overflows, X is (0, 0).
    const gp_Ax2d aDiagonal(gp_Pnt2d(0.0, 0.0), gp_Dir2d(1.0, -1.0));
    emit(out, gp_Parab2d(aDiagonal, gp_Pnt2d(1e300, 1e300), in.flag()));
    break;
  }
  }
}

CMP_CASE(gp_Parab2d, "SetFocal(Standard_Real)", random)
{
  gp_Parab2d aP = parab2d(in);
  const double aFocal = cmp::radius(in);
  emitAfterStep(out, aP, [&] { aP.SetFocal(aFocal); });
}

CMP_CASE(gp_Parab2d, "SetMirrorAxis(gp_Ax2d)", random)
{
  gp_Parab2d aP = parab2d(in);
  const gp_Ax2d anAxis = axisNear2d(in, aP.Axis());
  emitAfterStep(out, aP, [&] { aP.SetMirrorAxis(anAxis); });
}

CMP_CASE(gp_Parab2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         edges)
{
  // The spec's example parabola, and focal lengths whose parameter or doubled parameter overflows or whose products
  // with the translation part are subnormal.
  static const double kFocal[] = {1.0, 0.0, 1e308, 6e307, 1e-320, 5e-324};
  const double aFocal = kFocal[in.caseIndex() % 6];
  if (in.caseIndex() % 6 == 0)
  {
    emitCoefficients(out, gp_Parab2d(gp_Ax2d(gp_Pnt2d(0.0, 0.0), gp_Dir2d(0.0, 1.0)), gp_Pnt2d(2.0, 0.0)));
    return;
  }
  const gp_Ax2d anAxis = ax2d(in);
  emitCoefficients(out, gp_Parab2d(anAxis, aFocal, in.flag()));
}

CMP_CASE(gp_Parab2d, "Directrix() const", random) { emit(out, parab2d(in).Directrix()); }

CMP_CASE(gp_Parab2d, "Focal() const", random) { out.put(parab2d(in).Focal()); }

CMP_CASE(gp_Parab2d, "Focus() const", random) { emit(out, parab2d(in).Focus()); }

CMP_CASE(gp_Parab2d, "Location() const", random) { emit(out, parab2d(in).Location()); }

CMP_CASE(gp_Parab2d, "MirrorAxis() const", random) { emit(out, parab2d(in).MirrorAxis()); }

CMP_CASE(gp_Parab2d, "Parameter() const", random) { out.put(parab2d(in).Parameter()); }

CMP_CASE(gp_Parab2d, "SetLocation(gp_Pnt2d)", random) { caseSetLocation(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "SetAxis(gp_Ax22d)", random) { caseSetAxis(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Axis() const", random) { emit(out, parab2d(in).Axis()); }

CMP_CASE(gp_Parab2d, "Reverse()", random) { caseReverse(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Reversed() const", random) { caseReversed(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "IsDirect() const", random) { caseIsDirect(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Mirror(gp_Pnt2d)", random) { caseMirrorPoint(in, out, parab2d, false); }

CMP_CASE(gp_Parab2d, "Mirror(gp_Pnt2d)", self) { caseMirrorPoint(in, out, parab2d, true); }

CMP_CASE(gp_Parab2d, "Mirrored(gp_Pnt2d) const", random) { caseMirroredPoint(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Mirror(gp_Ax2d)", random) { caseMirrorAxis(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Mirrored(gp_Ax2d) const", random) { caseMirroredAxis(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Rotate(gp_Pnt2d, Standard_Real)", random) { caseRotate(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Rotated(gp_Pnt2d, Standard_Real) const", random) { caseRotated(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Scale(gp_Pnt2d, Standard_Real)", random) { caseScale(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Scaled(gp_Pnt2d, Standard_Real) const", random) { caseScaled(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Transform(gp_Trsf2d)", forms) { caseTransform(in, out, parab2d, true); }

CMP_CASE(gp_Parab2d, "Transform(gp_Trsf2d)", random) { caseTransform(in, out, parab2d, false); }

CMP_CASE(gp_Parab2d, "Transformed(gp_Trsf2d) const", forms) { caseTransformed(in, out, parab2d, true); }

CMP_CASE(gp_Parab2d, "Transformed(gp_Trsf2d) const", random) { caseTransformed(in, out, parab2d, false); }

CMP_CASE(gp_Parab2d, "Translate(gp_Vec2d)", random) { caseTranslateVec(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Translated(gp_Vec2d) const", random) { caseTranslatedVec(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random) { caseTranslatePoints(in, out, parab2d); }

CMP_CASE(gp_Parab2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random) { caseTranslatedPoints(in, out, parab2d); }

CMP_CASE(gp_Parab2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         random)
{
  emitCoefficients(out, parab2d(in));
}

CMP_CASE(gp_Parab2d,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real) const",
         aliased)
{
  emitAliasedCoefficients(out, parab2d(in), in.caseIndex());
}

CMP_SIDE_END
