// TKMath-lite comparison cases: gp_Pln against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Lin.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! Components built so that every comparison of magnitudes in the constructors goes each way, with
//! ties, zeros, signed zeros, NaN, and 1e300 (an overflowing modulus stores a null direction).
CMP_BUILDER static double branchPart(cmp::In& in)
{
  static const double kParts[] = {0.0, -0.0, 1.0,  -1.0,  2.0,    -2.0,
                                  0.5, 3.0,  -3.0, 1e300, 1e-300, 4.9406564584124654e-324};
  const int aCount = static_cast<int>(sizeof(kParts) / sizeof(kParts[0]));
  return in.pick(10) == 0 ? in.real() : kParts[in.pick(aCount)];
}

//! A line in the plane of theP (or a hair off it, in position or direction), or any line.
CMP_BUILDER static gp_Lin lineNearPlane(cmp::In& in, const gp_Pln& theP)
{
  if (in.pick(4) == 0)
  {
    return lin(in);
  }
  const gp_Pnt aP = pointNearPlane(in, theP.Position());
  const gp_Dir aD = in.flag() ? nearDir(in, theP.Position().XDirection()) : nearDir(in, theP.Position().Direction());
  return gp_Lin(aP, aD);
}

//! A plane parallel (or a hair from parallel) to theP, or any plane.
CMP_BUILDER static gp_Pln planeNear(cmp::In& in, const gp_Pln& theP)
{
  if (in.pick(4) == 0)
  {
    return pln(in);
  }
  const gp_Pnt aP = in.flag() ? pointNearPlane(in, theP.Position()) : pnt(in);
  return gp_Pln(gp_Ax3(aP, nearDir(in, theP.Position().Direction())));
}

CMP_CASE(gp_Pln, "gp_Pln()", random)
{
  (void)in;
  emit(out, gp_Pln());
}

CMP_CASE(gp_Pln, "gp_Pln(gp_Ax3)", random) { emit(out, gp_Pln(frame3(in))); }

CMP_CASE(gp_Pln, "gp_Pln(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  emit(out, gp_Pln(aP, aN));
}

CMP_CASE(gp_Pln, "gp_Pln(gp_Pnt, gp_Dir)", branches)
{
  const double aX = branchPart(in), aY = branchPart(in), aZ = branchPart(in);
  const gp_Dir aN(aX, aY, aZ);
  emit(out, aN);
  emit(out, gp_Pln(pnt(in), aN));
}

CMP_CASE(gp_Pln, "gp_Pln(Standard_Real, Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double anA = in.real(), aB = in.real(), aC = in.real(), aD = in.real();
  emit(out, gp_Pln(anA, aB, aC, aD));
}

CMP_CASE(gp_Pln, "gp_Pln(Standard_Real, Standard_Real, Standard_Real, Standard_Real)", branches)
{
  const double anA = branchPart(in), aB = branchPart(in), aC = branchPart(in);
  emit(out, gp_Pln(anA, aB, aC, in.real()));
}

CMP_CASE(gp_Pln, "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Pln aP = pln(in);
  double anA = 0., aB = 0., aC = 0., aD = 0.;
  aP.Coefficients(anA, aB, aC, aD);
  out.put(anA);
  out.put(aB);
  out.put(aC);
  out.put(aD);
}

CMP_CASE(gp_Pln, "SetAxis(gp_Ax1)", random)
{
  gp_Pln aP = pln(in);
  const gp_Ax1 anAxis = axisNear(in, aP.Position());
  emitAfter(out, aP, [&] { aP.SetAxis(anAxis); });
}

CMP_CASE(gp_Pln, "SetLocation(gp_Pnt)", random)
{
  gp_Pln aP = pln(in);
  aP.SetLocation(pnt(in));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "SetPosition(gp_Ax3)", random)
{
  gp_Pln aP = pln(in);
  aP.SetPosition(frame3(in));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "UReverse()", random)
{
  gp_Pln aP = pln(in);
  aP.UReverse();
  emit(out, aP);
}

CMP_CASE(gp_Pln, "VReverse()", random)
{
  gp_Pln aP = pln(in);
  aP.VReverse();
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Direct() const", random) { out.put(pln(in).Direct()); }

CMP_CASE(gp_Pln, "Axis() const", random) { emit(out, pln(in).Axis()); }

CMP_CASE(gp_Pln, "Location() const", random) { emit(out, pln(in).Location()); }

CMP_CASE(gp_Pln, "Position() const", random) { emit(out, pln(in).Position()); }

CMP_CASE(gp_Pln, "Distance(gp_Pnt) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.Distance(in.flag() ? pointNearPlane(in, aP.Position()) : pnt(in)));
}

CMP_CASE(gp_Pln, "Distance(gp_Lin) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.Distance(lineNearPlane(in, aP)));
}

CMP_CASE(gp_Pln, "Distance(gp_Pln) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.Distance(planeNear(in, aP)));
}

CMP_CASE(gp_Pln, "SquareDistance(gp_Pnt) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.SquareDistance(in.flag() ? pointNearPlane(in, aP.Position()) : pnt(in)));
}

CMP_CASE(gp_Pln, "SquareDistance(gp_Lin) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.SquareDistance(lineNearPlane(in, aP)));
}

CMP_CASE(gp_Pln, "SquareDistance(gp_Pln) const", random)
{
  const gp_Pln aP = pln(in);
  out.put(aP.SquareDistance(planeNear(in, aP)));
}

CMP_CASE(gp_Pln, "XAxis() const", random) { emit(out, pln(in).XAxis()); }

CMP_CASE(gp_Pln, "YAxis() const", random) { emit(out, pln(in).YAxis()); }

CMP_CASE(gp_Pln, "Contains(gp_Pnt, Standard_Real) const", random)
{
  const gp_Pln aP = pln(in);
  const gp_Pnt aQ = in.flag() ? pointNearPlane(in, aP.Position()) : pnt(in);
  out.put(aP.Contains(aQ, cmp::tolerance(in)));
}

CMP_CASE(gp_Pln, "Contains(gp_Lin, Standard_Real, Standard_Real) const", random)
{
  const gp_Pln aP = pln(in);
  const gp_Lin aL = lineNearPlane(in, aP);
  const double aLin = cmp::tolerance(in);
  out.put(aP.Contains(aL, aLin, cmp::tolerance(in)));
}

CMP_CASE(gp_Pln, "DumpJson(Standard_OStream, Standard_Integer) const", streams) { dumpIntoStreams(in, out, pln(in)); }

CMP_CASE(gp_Pln, "Mirror(gp_Pnt)", random)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(pnt(in)); });
}

CMP_CASE(gp_Pln, "Mirror(gp_Pnt)", self)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Location()); });
}

CMP_CASE(gp_Pln, "Mirrored(gp_Pnt) const", random)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Mirrored(pnt(in)));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Mirror(gp_Ax1)", random)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(axisNear(in, aP.Position())); });
}

CMP_CASE(gp_Pln, "Mirror(gp_Ax1)", self)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Axis()); });
}

CMP_CASE(gp_Pln, "Mirrored(gp_Ax1) const", random)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Mirrored(axisNear(in, aP.Position())));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Mirrored(gp_Ax1) const", self)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Mirrored(aP.Axis()));
}

CMP_CASE(gp_Pln, "Mirror(gp_Ax2)", random)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(frame2(in)); });
}

CMP_CASE(gp_Pln, "Mirror(gp_Ax2)", self)
{
  gp_Pln aP = pln(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Position().Ax2()); });
}

CMP_CASE(gp_Pln, "Mirrored(gp_Ax2) const", random)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Mirrored(frame2(in)));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Mirrored(gp_Ax2) const", self)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Mirrored(aP.Position().Ax2()));
}

CMP_CASE(gp_Pln, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Pln aP = pln(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aP, [&] { aP.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Pln, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Pln aP = pln(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aP.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Pln, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Pln aP = pln(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aP, [&] { aP.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Pln, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Pln aP = pln(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aP.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Pln, "Transform(gp_Trsf)", random)
{
  gp_Pln aP = pln(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aP, [&] { aP.Transform(aT); });
}

CMP_CASE(gp_Pln, "Transformed(gp_Trsf) const", random)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Transformed(trsf(in)));
}

CMP_CASE(gp_Pln, "Translate(gp_Vec)", random)
{
  gp_Pln aP = pln(in);
  aP.Translate(vec(in));
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Translated(gp_Vec) const", random)
{
  const gp_Pln aP = pln(in);
  emit(out, aP.Translated(vec(in)));
}

CMP_CASE(gp_Pln, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Pln aP = pln(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aP.Translate(aFrom, aTo);
  emit(out, aP);
}

CMP_CASE(gp_Pln, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Pln aP = pln(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aP.Translated(aFrom, aTo));
}

CMP_SIDE_END
