// TKMath-lite comparison cases: gp_Dir2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"
#include "harness/Compare_JsonText.hxx"

#include <cfloat>
#include <cmath>

#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! An angular tolerance: zero, small, pi/2, pi, negative, special draws.
CMP_BUILDER static double angularTol(cmp::In& in)
{
  static const double kTable[] = {0.0, 1e-12, 1e-9, M_PI_2, M_PI, -1e-9};
  if (in.pick(2) == 0)
  {
    return kTable[in.pick(6)];
  }
  return in.pick(2) == 0 ? std::fabs(in.angle()) : in.angle();
}

//! A pair for the normalising constructors and setters: a draw, null (either sign of zero), tiny ones whose
//! squares underflow, huge ones whose squares overflow.
CMP_BUILDER static gp_XY pairOrNull(cmp::In& in)
{
  switch (in.pick(8))
  {
  case 0:
    return gp_XY(in.flag() ? -0.0 : 0.0, in.flag() ? -0.0 : 0.0);
  case 1:
  {
    static const double kOdd[] = {DBL_MIN, 1e-170, 4.9406564584124654e-324, 1e200, -1e300};
    return gp_XY(kOdd[in.pick(5)], in.flag() ? 0.0 : kOdd[in.pick(5)]);
  }
  default:
    return xy(in);
  }
}

//! A direction that is not unit any more: the results of Mirror and Transform are stored as they are, and a
//! transformation to NaN leaves NaN; the other members take them as they are.
CMP_BUILDER static gp_Dir2d anyDir2d(cmp::In& in)
{
  gp_Dir2d aD = dir2d(in);
  switch (in.pick(6))
  {
  case 0:
    aD.Mirror(dir2d(in));
    break;
  case 1:
    aD.Transform(anyTrsf2d(in));
    break;
  default:
    break;
  }
  return aD;
}

CMP_CASE(gp_Dir2d, "gp_Dir2d()", zero)
{
  (void)in;
  emit(out, gp_Dir2d());
}

CMP_CASE(gp_Dir2d, "gp_Dir2d(gp_Vec2d)", random)
{
  const gp_Vec2d aV(pairOrNull(in));
  note(out, aV);
  emit(out, gp_Dir2d(aV));
}

CMP_CASE(gp_Dir2d, "gp_Dir2d(gp_XY)", random)
{
  const gp_XY aV = pairOrNull(in);
  note(out, aV);
  emit(out, gp_Dir2d(aV));
}

CMP_CASE(gp_Dir2d, "gp_Dir2d(Standard_Real, Standard_Real)", random)
{
  const gp_XY aV = pairOrNull(in);
  note(out, aV);
  emit(out, gp_Dir2d(aV.X(), aV.Y()));
}

CMP_CASE_N(gp_Dir2d, "SetCoord(Standard_Integer, Standard_Real)", indices, 600)
{
  gp_Dir2d aD = dir2d(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.pick(4) == 0 ? 0.0 : in.real();
  note(out, aD);
  out.inputs.push_back(anIndex);
  out.inputs.push_back(aValue);
  try
  {
    aD.SetCoord(anIndex, aValue);
  }
  catch (...)
  {
    emit(out, aD);
    throw;
  }
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "SetCoord(Standard_Real, Standard_Real)", random)
{
  gp_Dir2d aD = dir2d(in);
  const gp_XY aV = pairOrNull(in);
  note(out, aV);
  try
  {
    aD.SetCoord(aV.X(), aV.Y());
  }
  catch (...)
  {
    emit(out, aD);
    throw;
  }
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "SetX(Standard_Real)", random)
{
  gp_Dir2d aD = dir2d(in);
  const double aValue = in.pick(4) == 0 ? 0.0 : in.real();
  note(out, aD);
  out.inputs.push_back(aValue);
  aD.SetX(aValue);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "SetY(Standard_Real)", random)
{
  gp_Dir2d aD = dir2d(in);
  const double aValue = in.pick(4) == 0 ? 0.0 : in.real();
  note(out, aD);
  out.inputs.push_back(aValue);
  aD.SetY(aValue);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "SetXY(gp_XY)", random)
{
  gp_Dir2d aD = dir2d(in);
  const gp_XY aV = pairOrNull(in);
  note(out, aV);
  try
  {
    aD.SetXY(aV);
  }
  catch (...)
  {
    emit(out, aD);
    throw;
  }
  emit(out, aD);
}

CMP_CASE_N(gp_Dir2d, "Coord(Standard_Integer) const", indices, 400)
{
  const gp_Dir2d aD = dir2d(in);
  out.put(aD.Coord(validIndexWhenUnchecked(in.index(), 2)));
}

CMP_CASE(gp_Dir2d, "Coord(Standard_Real, Standard_Real) const", random)
{
  const gp_Dir2d aD = dir2d(in);
  double aX = 1.0, aY = 2.0;
  aD.Coord(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_Dir2d, "X() const", random) { out.put(dir2d(in).X()); }

CMP_CASE(gp_Dir2d, "Y() const", random) { out.put(dir2d(in).Y()); }

CMP_CASE(gp_Dir2d, "XY() const", random) { emit(out, dir2d(in).XY()); }

CMP_CASE(gp_Dir2d, "IsEqual(gp_Dir2d, Standard_Real) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  const double anAng = angularTol(in);
  note(out, aD);
  note(out, anE);
  out.inputs.push_back(anAng);
  out.put(aD.IsEqual(anE, anAng));
}

CMP_CASE(gp_Dir2d, "IsNormal(gp_Dir2d, Standard_Real) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  const double anAng = angularTol(in);
  note(out, aD);
  note(out, anE);
  out.inputs.push_back(anAng);
  out.put(aD.IsNormal(anE, anAng));
}

CMP_CASE(gp_Dir2d, "IsOpposite(gp_Dir2d, Standard_Real) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  const double anAng = angularTol(in);
  note(out, aD);
  note(out, anE);
  out.inputs.push_back(anAng);
  out.put(aD.IsOpposite(anE, anAng));
}

CMP_CASE(gp_Dir2d, "IsParallel(gp_Dir2d, Standard_Real) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  const double anAng = angularTol(in);
  note(out, aD);
  note(out, anE);
  out.inputs.push_back(anAng);
  out.put(aD.IsParallel(anE, anAng));
}

CMP_CASE(gp_Dir2d, "Angle(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  gp_Dir2d anE = relatedDir2d(in, aD);
  if (in.pick(4) == 0)
  {
    // cosines at the switch between acos and asin, +-0.70710678118655
    const double anAngle = (in.flag() ? 1.0 : -1.0) * (in.flag() ? M_PI_4 : 3.0 * M_PI_4) + 1e-15 * in.ordinary();
    anE = aD.Rotated(anAngle);
  }
  note(out, aD);
  note(out, anE);
  out.put(aD.Angle(anE));
}

CMP_CASE(gp_Dir2d, "Crossed(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  out.put(aD.Crossed(anE));
}

CMP_CASE(gp_Dir2d, "operator^(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  out.put(aD ^ anE);
}

CMP_CASE(gp_Dir2d, "Dot(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  out.put(aD.Dot(anE));
}

CMP_CASE(gp_Dir2d, "operator*(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  out.put(aD * anE);
}

CMP_CASE(gp_Dir2d, "Reverse()", random)
{
  gp_Dir2d aD = anyDir2d(in);
  aD.Reverse();
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Reversed() const", random) { emit(out, anyDir2d(in).Reversed()); }

CMP_CASE(gp_Dir2d, "operator-() const", random) { emit(out, -anyDir2d(in)); }

CMP_CASE(gp_Dir2d, "Mirror(gp_Dir2d)", random)
{
  gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = in.flag() ? relatedDir2d(in, aD) : anyDir2d(in);
  note(out, aD);
  note(out, anE);
  aD.Mirror(anE);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Mirror(gp_Dir2d)", self)
{
  gp_Dir2d aD = anyDir2d(in);
  note(out, aD);
  aD.Mirror(aD);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Mirrored(gp_Dir2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Dir2d anE = relatedDir2d(in, aD);
  emit(out, aD.Mirrored(anE));
}

CMP_CASE(gp_Dir2d, "Mirror(gp_Ax2d)", random)
{
  gp_Dir2d aD = anyDir2d(in);
  const gp_Ax2d anA = in.flag() ? ax2d(in) : gp_Ax2d(pnt2d(in), relatedDir2d(in, aD));
  note(out, aD);
  note(out, anA);
  aD.Mirror(anA);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Dir2d aD = anyDir2d(in);
  const gp_Ax2d anA = ax2d(in);
  emit(out, aD.Mirrored(anA));
}

CMP_CASE(gp_Dir2d, "Rotate(Standard_Real)", angles)
{
  gp_Dir2d aD = anyDir2d(in);
  const double anAngle = in.angle();
  note(out, aD);
  out.inputs.push_back(anAngle);
  aD.Rotate(anAngle);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Rotated(Standard_Real) const", angles)
{
  const gp_Dir2d aD = anyDir2d(in);
  const double anAngle = in.angle();
  emit(out, aD.Rotated(anAngle));
}

CMP_CASE(gp_Dir2d, "Transform(gp_Trsf2d)", forms)
{
  gp_Dir2d aD = anyDir2d(in);
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  note(out, aD);
  note(out, aT);
  aD.Transform(aT);
  emit(out, aD);
}

CMP_CASE(gp_Dir2d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Dir2d aD = dir2d(in);
  const gp_Trsf2d aT = trsf2dOfCase(in);
  note(out, aD);
  note(out, aT);
  emit(out, aD.Transformed(aT));
}

CMP_CASE(gp_Dir2d, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, anyDir2d(in), 1);
}

CMP_CASE(gp_Dir2d, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  dumpIntoStreams(in, out, anyDir2d(in));
}

CMP_SIDE_END
