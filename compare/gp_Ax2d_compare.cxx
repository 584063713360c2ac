// TKMath-lite comparison cases: gp_Ax2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"
#include "harness/Compare_JsonText.hxx"

#include <climits>
#include <cmath>
#include <sstream>

#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

//! A second axis related to theA: the same line (either sense, another point on it), parallel lines, normal
//! ones, one through the same point, a hair off, or an independent one.
CMP_BUILDER static gp_Ax2d relatedAx2d(cmp::In& in, const gp_Ax2d& theA)
{
  const gp_Pnt2d& aP = theA.Location();
  const gp_Dir2d& aD = theA.Direction();
  switch (in.pick(7))
  {
  case 0:
  {
    const double aT = in.pick(2) == 0 ? in.ordinary() : 0.0;
    const gp_Pnt2d aQ(aP.X() + aT * aD.X(), aP.Y() + aT * aD.Y());
    return gp_Ax2d(aQ, in.flag() ? aD : aD.Reversed());
  }
  case 1:
  {
    const double anOffset = in.pick(2) == 0 ? 1e-9 : in.ordinary();
    const gp_Pnt2d aQ(aP.X() - anOffset * aD.Y(), aP.Y() + anOffset * aD.X());
    return gp_Ax2d(aQ, aD);
  }
  case 2:
    return gp_Ax2d(aP, relatedDir2d(in, aD));
  case 3:
    return gp_Ax2d(pnt2d(in), relatedDir2d(in, aD));
  default:
    return ax2d(in);
  }
}

//! A tolerance: zero, small, ordinary, negative, special.
CMP_BUILDER static double tolerance(cmp::In& in)
{
  static const double kTable[] = {0.0, 1e-12, 1e-9, 1e-7, M_PI, -1e-9};
  if (in.pick(2) == 0)
  {
    return kTable[in.pick(6)];
  }
  return in.pick(2) == 0 ? std::fabs(in.real()) : in.real();
}

CMP_CASE(gp_Ax2d, "gp_Ax2d()", zero)
{
  (void)in;
  emit(out, gp_Ax2d());
}

CMP_CASE(gp_Ax2d, "gp_Ax2d(gp_Pnt2d, gp_Dir2d)", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Dir2d aD = dir2d(in);
  emit(out, gp_Ax2d(aP, aD));
}

CMP_CASE(gp_Ax2d, "SetLocation(gp_Pnt2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  anA.SetLocation(pnt2d(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "SetDirection(gp_Dir2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  anA.SetDirection(dir2d(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Location() const", random) { emit(out, ax2d(in).Location()); }

CMP_CASE(gp_Ax2d, "Direction() const", random) { emit(out, ax2d(in).Direction()); }

CMP_CASE(gp_Ax2d, "IsCoaxial(gp_Ax2d, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  const double anAng = tolerance(in);
  const double aLin = tolerance(in);
  note(out, anA);
  note(out, aB);
  out.inputs.push_back(anAng);
  out.inputs.push_back(aLin);
  out.put(anA.IsCoaxial(aB, anAng, aLin));
}

CMP_CASE(gp_Ax2d, "IsNormal(gp_Ax2d, Standard_Real) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  const double anAng = tolerance(in);
  out.put(anA.IsNormal(aB, anAng));
}

CMP_CASE(gp_Ax2d, "IsOpposite(gp_Ax2d, Standard_Real) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  const double anAng = tolerance(in);
  out.put(anA.IsOpposite(aB, anAng));
}

CMP_CASE(gp_Ax2d, "IsParallel(gp_Ax2d, Standard_Real) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  const double anAng = tolerance(in);
  out.put(anA.IsParallel(aB, anAng));
}

CMP_CASE(gp_Ax2d, "Angle(gp_Ax2d) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  note(out, anA);
  note(out, aB);
  out.put(anA.Angle(aB));
}

CMP_CASE(gp_Ax2d, "Reverse()", random)
{
  gp_Ax2d anA = ax2d(in);
  anA.Reverse();
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Reversed() const", random) { emit(out, ax2d(in).Reversed()); }

CMP_CASE(gp_Ax2d, "Mirror(gp_Pnt2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? anA.Location() : pnt2d(in);
  note(out, anA);
  note(out, aP);
  anA.Mirror(aP);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Mirror(gp_Pnt2d)", self)
{
  // the axis's own location as the centre: the point mirror then reads it after negating it
  gp_Ax2d anA = ax2d(in);
  note(out, anA);
  anA.Mirror(anA.Location());
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Mirrored(gp_Pnt2d) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = pnt2d(in);
  emit(out, anA.Mirrored(aP));
}

CMP_CASE(gp_Ax2d, "Mirror(gp_Ax2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  note(out, anA);
  note(out, aB);
  anA.Mirror(aB);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Mirror(gp_Ax2d)", self)
{
  gp_Ax2d anA = ax2d(in);
  note(out, anA);
  anA.Mirror(anA);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Ax2d aB = relatedAx2d(in, anA);
  emit(out, anA.Mirrored(aB));
}

CMP_CASE(gp_Ax2d, "Rotate(gp_Pnt2d, Standard_Real)", angles)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? anA.Location() : pnt2d(in);
  const double anAngle = in.angle();
  note(out, anA);
  note(out, aP);
  out.inputs.push_back(anAngle);
  anA.Rotate(aP, anAngle);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Rotated(gp_Pnt2d, Standard_Real) const", angles)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = pnt2d(in);
  const double anAngle = in.angle();
  emit(out, anA.Rotated(aP, anAngle));
}

CMP_CASE(gp_Ax2d, "Scale(gp_Pnt2d, Standard_Real)", random)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? anA.Location() : pnt2d(in);
  const double aS = in.pick(4) == 0 ? (in.flag() ? -0.0 : 0.0) : in.real();
  note(out, anA);
  note(out, aP);
  out.inputs.push_back(aS);
  anA.Scale(aP, aS);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Scaled(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP = pnt2d(in);
  const double aS = in.real();
  emit(out, anA.Scaled(aP, aS));
}

CMP_CASE(gp_Ax2d, "Transform(gp_Trsf2d)", forms)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  note(out, anA);
  note(out, aT);
  anA.Transform(aT);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Ax2d anA = ax2d(in);
  const gp_Trsf2d aT = trsf2dOfCase(in);
  emit(out, anA.Transformed(aT));
}

CMP_CASE(gp_Ax2d, "Translate(gp_Vec2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  anA.Translate(vec2d(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Translated(gp_Vec2d) const", random)
{
  const gp_Ax2d anA = ax2d(in);
  emit(out, anA.Translated(vec2d(in)));
}

CMP_CASE(gp_Ax2d, "Translate(gp_Pnt2d, gp_Pnt2d)", random)
{
  gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  note(out, anA);
  note(out, aP1);
  note(out, aP2);
  anA.Translate(aP1, aP2);
  emit(out, anA);
}

CMP_CASE(gp_Ax2d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random)
{
  // the copy moves by the vector P2 - P1, formed first: other bits than Translate's P2, then - P1
  const gp_Ax2d anA = ax2d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  note(out, anA);
  note(out, aP1);
  note(out, aP2);
  emit(out, anA.Translated(aP1, aP2));
}

CMP_CASE(gp_Ax2d, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, ax2d(in), 2);
}

CMP_CASE(gp_Ax2d, "DumpJson(Standard_OStream, Standard_Integer) const", streams) { dumpIntoStreams(in, out, ax2d(in)); }

CMP_CASE(gp_Ax2d, "DumpJson(Standard_OStream, Standard_Integer) const", depths)
{
  // every depth DumpJson distinguishes: 0 (no nested records), the default, positive, INT_MIN and INT_MAX
  static const int kDepths[] = {0, -1, 1, 2, -2, INT_MIN, INT_MAX};
  const gp_Ax2d anA = ax2d(in);
  const int aDepth = kDepths[in.pick(7)];
  std::stringstream aStream;
  aStream.precision(in.flag() ? 17 : 6);
  anA.DumpJson(aStream, aDepth);
  out.text(aStream.str());
}

CMP_SIDE_END
