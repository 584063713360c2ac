// TKMath-lite comparison cases: gp_Pnt2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"
#include "harness/Compare_JsonText.hxx"

#include <cmath>

#include <gp_Ax2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! A second point: a draw, the same one, one a hair away, or the origin.
CMP_BUILDER static gp_Pnt2d relatedPnt2d(cmp::In& in, const gp_Pnt2d& theP)
{
  switch (in.pick(5))
  {
  case 0:
    return theP;
  case 1:
    return gp_Pnt2d(theP.X() + 1e-9 * in.ordinary(), theP.Y());
  case 2:
    return gp_Pnt2d(0.0, 0.0);
  default:
    return pnt2d(in);
  }
}

//! A length tolerance: zero, ordinary, negative, special.
CMP_BUILDER static double linearTol(cmp::In& in)
{
  switch (in.pick(5))
  {
  case 0:
    return 0.0;
  case 1:
    return 1e-7;
  case 2:
    return std::fabs(in.ordinary());
  default:
    return in.real();
  }
}

CMP_CASE(gp_Pnt2d, "gp_Pnt2d()", zero)
{
  (void)in;
  emit(out, gp_Pnt2d());
}

CMP_CASE(gp_Pnt2d, "gp_Pnt2d(gp_XY)", random) { emit(out, gp_Pnt2d(xy(in))); }

CMP_CASE(gp_Pnt2d, "gp_Pnt2d(Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real();
  emit(out, gp_Pnt2d(aX, aY));
}

CMP_CASE_N(gp_Pnt2d, "SetCoord(Standard_Integer, Standard_Real)", indices, 400)
{
  gp_Pnt2d aP = pnt2d(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  out.inputs.push_back(anIndex);
  aP.SetCoord(anIndex, aValue);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "SetCoord(Standard_Real, Standard_Real)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  const double aX = in.real(), aY = in.real();
  aP.SetCoord(aX, aY);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "SetX(Standard_Real)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  aP.SetX(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "SetY(Standard_Real)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  aP.SetY(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "SetXY(gp_XY)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  aP.SetXY(xy(in));
  emit(out, aP);
}

CMP_CASE_N(gp_Pnt2d, "Coord(Standard_Integer) const", indices, 400)
{
  const gp_Pnt2d aP = pnt2d(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  out.inputs.push_back(anIndex);
  out.put(aP.Coord(anIndex));
}

CMP_CASE(gp_Pnt2d, "Coord(Standard_Real, Standard_Real) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  double aX = 1.0, aY = 2.0;
  aP.Coord(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_Pnt2d, "X() const", random) { out.put(pnt2d(in).X()); }

CMP_CASE(gp_Pnt2d, "Y() const", random) { out.put(pnt2d(in).Y()); }

CMP_CASE(gp_Pnt2d, "XY() const", random) { emit(out, pnt2d(in).XY()); }

CMP_CASE(gp_Pnt2d, "Coord() const", random) { emit(out, pnt2d(in).Coord()); }

CMP_CASE(gp_Pnt2d, "ChangeCoord()", random)
{
  gp_Pnt2d aP = pnt2d(in);
  aP.ChangeCoord().SetY(in.real());
  aP.ChangeCoord().Multiply(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "IsEqual(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aQ = relatedPnt2d(in, aP);
  const double aTol = linearTol(in);
  note(out, aP);
  note(out, aQ);
  out.inputs.push_back(aTol);
  out.put(aP.IsEqual(aQ, aTol));
}

CMP_CASE(gp_Pnt2d, "Distance(gp_Pnt2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aQ = relatedPnt2d(in, aP);
  note(out, aP);
  note(out, aQ);
  out.put(aP.Distance(aQ));
}

CMP_CASE(gp_Pnt2d, "SquareDistance(gp_Pnt2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aQ = relatedPnt2d(in, aP);
  note(out, aP);
  note(out, aQ);
  out.put(aP.SquareDistance(aQ));
}

CMP_CASE(gp_Pnt2d, "Mirror(gp_Pnt2d)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aQ = relatedPnt2d(in, aP);
  note(out, aP);
  note(out, aQ);
  aP.Mirror(aQ);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Mirror(gp_Pnt2d)", self)
{
  gp_Pnt2d aP = pnt2d(in);
  note(out, aP);
  aP.Mirror(aP);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Mirrored(gp_Pnt2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aQ = relatedPnt2d(in, aP);
  note(out, aP);
  note(out, aQ);
  emit(out, aP.Mirrored(aQ));
}

CMP_CASE(gp_Pnt2d, "Mirrored(gp_Pnt2d) const", self)
{
  const gp_Pnt2d aP = pnt2d(in);
  emit(out, aP.Mirrored(aP));
}

CMP_CASE(gp_Pnt2d, "Mirror(gp_Ax2d)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Ax2d anA = in.pick(4) == 0 ? gp_Ax2d(aP, dir2d(in)) : ax2d(in);
  note(out, aP);
  note(out, anA);
  aP.Mirror(anA);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Ax2d anA = ax2d(in);
  note(out, aP);
  note(out, anA);
  emit(out, aP.Mirrored(anA));
}

CMP_CASE(gp_Pnt2d, "Rotate(gp_Pnt2d, Standard_Real)", angles)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aCentre = relatedPnt2d(in, aP);
  const double anAngle = in.angle();
  note(out, aP);
  note(out, aCentre);
  out.inputs.push_back(anAngle);
  aP.Rotate(aCentre, anAngle);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Rotated(gp_Pnt2d, Standard_Real) const", angles)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aCentre = relatedPnt2d(in, aP);
  const double anAngle = in.angle();
  emit(out, aP.Rotated(aCentre, anAngle));
}

CMP_CASE(gp_Pnt2d, "Scale(gp_Pnt2d, Standard_Real)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aCentre = relatedPnt2d(in, aP);
  const double aS = in.real();
  note(out, aP);
  note(out, aCentre);
  out.inputs.push_back(aS);
  aP.Scale(aCentre, aS);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Scaled(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aCentre = relatedPnt2d(in, aP);
  const double aS = in.real();
  emit(out, aP.Scaled(aCentre, aS));
}

CMP_CASE(gp_Pnt2d, "Transform(gp_Trsf2d)", forms)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  note(out, aP);
  note(out, aT);
  aP.Transform(aT);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Trsf2d aT = trsf2dOfCase(in);
  note(out, aP);
  note(out, aT);
  emit(out, aP.Transformed(aT));
}

CMP_CASE(gp_Pnt2d, "Translate(gp_Vec2d)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  aP.Translate(vec2d(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Translated(gp_Vec2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  emit(out, aP.Translated(vec2d(in)));
}

CMP_CASE(gp_Pnt2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random)
{
  gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = relatedPnt2d(in, aP1);
  note(out, aP);
  note(out, aP1);
  note(out, aP2);
  aP.Translate(aP1, aP2);
  emit(out, aP);
}

CMP_CASE(gp_Pnt2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = relatedPnt2d(in, aP1);
  emit(out, aP.Translated(aP1, aP2));
}

CMP_CASE(gp_Pnt2d, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, pnt2d(in), 2);
}

CMP_CASE(gp_Pnt2d, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  dumpIntoStreams(in, out, pnt2d(in));
}

CMP_SIDE_END
