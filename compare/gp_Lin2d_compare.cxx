// TKMath-lite comparison cases: gp_Lin2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2dCurves.hxx"

#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Lin2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Lin2d, "gp_Lin2d()", zero)
{
  (void)in;
  emit(out, gp_Lin2d());
}

CMP_CASE(gp_Lin2d, "gp_Lin2d(gp_Ax2d)", random) { emit(out, gp_Lin2d(ax2d(in))); }

CMP_CASE(gp_Lin2d, "gp_Lin2d(gp_Pnt2d, gp_Dir2d)", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Dir2d aD = dir2d(in);
  emit(out, gp_Lin2d(aP, aD));
}

CMP_CASE(gp_Lin2d, "gp_Lin2d(Standard_Real, Standard_Real, Standard_Real)", random)
{
  double anA = 0.0, aB = 0.0, aC = 0.0;
  lineCoefficients(in, anA, aB, aC);
  note(out, gp_XY(anA, aB));
  emit(out, gp_Lin2d(anA, aB, aC));
}

CMP_CASE(gp_Lin2d, "gp_Lin2d(Standard_Real, Standard_Real, Standard_Real)", edges)
{
  // Overflow of the squared normal, a subnormal one (throws), exact axis-parallel lines.
  static const double kCases[][3] = {{1e200, 0.0, 1e200}, {1e-160, 0.0, 1.0},     {0.0, 1.0, -2.0}, {3.0, 4.0, 5.0},
                                     {-0.0, -1.0, 0.0},   {1e154, 1e154, -1e154}, {1.0, 0.0, -0.0}, {0.0, 0.0, 1.0}};
  const double* aRow = kCases[in.caseIndex() % 8];
  emit(out, gp_Lin2d(aRow[0], aRow[1], aRow[2]));
}

CMP_CASE(gp_Lin2d, "Reverse()", random)
{
  gp_Lin2d aL = lin2d(in);
  aL.Reverse();
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Reversed() const", random) { emit(out, lin2d(in).Reversed()); }

CMP_CASE(gp_Lin2d, "SetDirection(gp_Dir2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  aL.SetDirection(dir2d(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "SetLocation(gp_Pnt2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  aL.SetLocation(pnt2d(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "SetPosition(gp_Ax2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  aL.SetPosition(ax2d(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Coefficients(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  double anA = 0.0, aB = 0.0, aC = 0.0;
  lin2d(in).Coefficients(anA, aB, aC);
  out.put(anA);
  out.put(aB);
  out.put(aC);
}

CMP_CASE(gp_Lin2d, "Direction() const", random) { emit(out, lin2d(in).Direction()); }

CMP_CASE(gp_Lin2d, "Location() const", random) { emit(out, lin2d(in).Location()); }

CMP_CASE(gp_Lin2d, "Position() const", random) { emit(out, lin2d(in).Position()); }

CMP_CASE(gp_Lin2d, "Angle(gp_Lin2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  out.put(aL.Angle(relatedLin2d(in, aL)));
}

CMP_CASE(gp_Lin2d, "Contains(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aP = pointNear(in, aL);
  out.put(aL.Contains(aP, in.pick(3) == 0 ? 0.0 : std::fabs(in.real())));
}

CMP_CASE(gp_Lin2d, "Distance(gp_Pnt2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  out.put(aL.Distance(pointNear(in, aL)));
}

CMP_CASE(gp_Lin2d, "Distance(gp_Lin2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  out.put(aL.Distance(relatedLin2d(in, aL)));
}

CMP_CASE(gp_Lin2d, "SquareDistance(gp_Pnt2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  out.put(aL.SquareDistance(pointNear(in, aL)));
}

CMP_CASE(gp_Lin2d, "SquareDistance(gp_Lin2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  out.put(aL.SquareDistance(relatedLin2d(in, aL)));
}

CMP_CASE(gp_Lin2d, "Normal(gp_Pnt2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  emit(out, aL.Normal(pointNear(in, aL)));
}

CMP_CASE(gp_Lin2d, "Mirror(gp_Pnt2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  emitAfterStep(out, aL, [&] { aL.Mirror(pnt2d(in)); });
}

CMP_CASE(gp_Lin2d, "Mirror(gp_Pnt2d)", self)
{
  gp_Lin2d aL = lin2d(in);
  emitAfterStep(out, aL, [&] { aL.Mirror(aL.Location()); });
}

CMP_CASE(gp_Lin2d, "Mirrored(gp_Pnt2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  emit(out, aL.Mirrored(in.flag() ? aL.Location() : pnt2d(in)));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Mirror(gp_Ax2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Ax2d anAxis = in.flag() ? ax2d(in) : gp_Ax2d(aL.Location(), relatedDir2d(in, aL.Direction()));
  emitAfterStep(out, aL, [&] { aL.Mirror(anAxis); });
}

CMP_CASE(gp_Lin2d, "Mirror(gp_Ax2d)", self)
{
  gp_Lin2d aL = lin2d(in);
  emitAfterStep(out, aL, [&] { aL.Mirror(aL.Position()); });
}

CMP_CASE(gp_Lin2d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  emit(out, aL.Mirrored(in.flag() ? aL.Position() : ax2d(in)));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Rotate(gp_Pnt2d, Standard_Real)", random)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aCentre = centreFor(in, aL);
  aL.Rotate(aCentre, curveParameter(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Rotated(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aCentre = centreFor(in, aL);
  emit(out, aL.Rotated(aCentre, curveParameter(in)));
}

CMP_CASE(gp_Lin2d, "Scale(gp_Pnt2d, Standard_Real)", random)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aCentre = centreFor(in, aL);
  aL.Scale(aCentre, scaleFactor(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Scaled(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aCentre = centreFor(in, aL);
  emit(out, aL.Scaled(aCentre, scaleFactor(in)));
}

CMP_CASE(gp_Lin2d, "Transform(gp_Trsf2d)", forms)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Trsf2d aT = trsf2dOfCase(in);
  aL.Transform(aT);
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Transform(gp_Trsf2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Trsf2d aT = anyTrsf2d(in);
  aL.Transform(aT);
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Lin2d aL = lin2d(in);
  emit(out, aL.Transformed(trsf2dOfCase(in)));
}

CMP_CASE(gp_Lin2d, "Translate(gp_Vec2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  aL.Translate(vec2d(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Translated(gp_Vec2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  emit(out, aL.Translated(vec2d(in)));
}

CMP_CASE(gp_Lin2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random)
{
  gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aFrom = pnt2d(in);
  const gp_Pnt2d aTo = pnt2d(in);
  aL.Translate(aFrom, aTo);
  emit(out, aL);
}

CMP_CASE(gp_Lin2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random)
{
  const gp_Lin2d aL = lin2d(in);
  const gp_Pnt2d aFrom = pnt2d(in);
  const gp_Pnt2d aTo = pnt2d(in);
  emit(out, aL.Translated(aFrom, aTo));
}

CMP_SIDE_END
