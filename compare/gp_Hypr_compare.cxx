// TKMath-lite comparison cases: gp_Hypr against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Hypr.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Hypr, "gp_Hypr()", random)
{
  (void)in;
  emit(out, gp_Hypr());
}

CMP_CASE(gp_Hypr, "gp_Hypr(gp_Ax2, Standard_Real, Standard_Real)", random)
{
  const gp_Ax2 aFrame = frame2(in);
  const double aMajor = cmp::radius(in);
  emit(out, gp_Hypr(aFrame, aMajor, cmp::radius(in)));
}

CMP_CASE(gp_Hypr, "SetAxis(gp_Ax1)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Ax1 anAxis = axisNear(in, aH.Position());
  emitAfter(out, aH, [&] { aH.SetAxis(anAxis); });
}

CMP_CASE(gp_Hypr, "SetLocation(gp_Pnt)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Pnt aP = pnt(in);
  emitAfter(out, aH, [&] { aH.SetLocation(aP); });
}

CMP_CASE(gp_Hypr, "SetMajorRadius(Standard_Real)", random)
{
  gp_Hypr aH = hypr(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aH, [&] { aH.SetMajorRadius(aRadius); });
}

CMP_CASE(gp_Hypr, "SetMinorRadius(Standard_Real)", random)
{
  gp_Hypr aH = hypr(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aH, [&] { aH.SetMinorRadius(aRadius); });
}

CMP_CASE(gp_Hypr, "SetPosition(gp_Ax2)", random)
{
  gp_Hypr aH = hypr(in);
  aH.SetPosition(frame2(in));
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Asymptote1() const", random) { emit(out, hypr(in).Asymptote1()); }

CMP_CASE(gp_Hypr, "Asymptote2() const", random) { emit(out, hypr(in).Asymptote2()); }

CMP_CASE(gp_Hypr, "Axis() const", random) { emit(out, hypr(in).Axis()); }

CMP_CASE(gp_Hypr, "ConjugateBranch1() const", random) { emit(out, hypr(in).ConjugateBranch1()); }

CMP_CASE(gp_Hypr, "ConjugateBranch2() const", random) { emit(out, hypr(in).ConjugateBranch2()); }

CMP_CASE(gp_Hypr, "Directrix1() const", random) { emit(out, hypr(in).Directrix1()); }

CMP_CASE(gp_Hypr, "Directrix2() const", random) { emit(out, hypr(in).Directrix2()); }

CMP_CASE(gp_Hypr, "Eccentricity() const", random) { out.put(hypr(in).Eccentricity()); }

CMP_CASE(gp_Hypr, "Focal() const", random) { out.put(hypr(in).Focal()); }

CMP_CASE(gp_Hypr, "Focus1() const", random) { emit(out, hypr(in).Focus1()); }

CMP_CASE(gp_Hypr, "Focus2() const", random) { emit(out, hypr(in).Focus2()); }

CMP_CASE(gp_Hypr, "Location() const", random) { emit(out, hypr(in).Location()); }

CMP_CASE(gp_Hypr, "MajorRadius() const", random) { out.put(hypr(in).MajorRadius()); }

CMP_CASE(gp_Hypr, "MinorRadius() const", random) { out.put(hypr(in).MinorRadius()); }

CMP_CASE(gp_Hypr, "OtherBranch() const", random) { emit(out, hypr(in).OtherBranch()); }

CMP_CASE(gp_Hypr, "Parameter() const", random) { out.put(hypr(in).Parameter()); }

CMP_CASE(gp_Hypr, "Position() const", random) { emit(out, hypr(in).Position()); }

CMP_CASE(gp_Hypr, "XAxis() const", random) { emit(out, hypr(in).XAxis()); }

CMP_CASE(gp_Hypr, "YAxis() const", random) { emit(out, hypr(in).YAxis()); }

CMP_CASE(gp_Hypr, "Mirror(gp_Pnt)", random)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(pnt(in)); });
}

CMP_CASE(gp_Hypr, "Mirror(gp_Pnt)", self)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(aH.Location()); });
}

CMP_CASE(gp_Hypr, "Mirrored(gp_Pnt) const", random)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Mirrored(pnt(in)));
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Mirror(gp_Ax1)", random)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(axisNear(in, aH.Position())); });
}

CMP_CASE(gp_Hypr, "Mirror(gp_Ax1)", self)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(aH.Axis()); });
}

CMP_CASE(gp_Hypr, "Mirrored(gp_Ax1) const", random)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Mirrored(axisNear(in, aH.Position())));
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Mirrored(gp_Ax1) const", self)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Mirrored(aH.Axis()));
}

CMP_CASE(gp_Hypr, "Mirror(gp_Ax2)", random)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(frame2(in)); });
}

CMP_CASE(gp_Hypr, "Mirror(gp_Ax2)", self)
{
  gp_Hypr aH = hypr(in);
  emitAfter(out, aH, [&] { aH.Mirror(aH.Position()); });
}

CMP_CASE(gp_Hypr, "Mirrored(gp_Ax2) const", random)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Mirrored(frame2(in)));
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Mirrored(gp_Ax2) const", self)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Mirrored(aH.Position()));
}

CMP_CASE(gp_Hypr, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aH, [&] { aH.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Hypr, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Hypr aH = hypr(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aH.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Hypr, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aH, [&] { aH.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Hypr, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Hypr aH = hypr(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aH.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Hypr, "Transform(gp_Trsf)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aH, [&] { aH.Transform(aT); });
}

CMP_CASE(gp_Hypr, "Transformed(gp_Trsf) const", random)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Transformed(trsf(in)));
}

CMP_CASE(gp_Hypr, "Translate(gp_Vec)", random)
{
  gp_Hypr aH = hypr(in);
  aH.Translate(vec(in));
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Translated(gp_Vec) const", random)
{
  const gp_Hypr aH = hypr(in);
  emit(out, aH.Translated(vec(in)));
}

CMP_CASE(gp_Hypr, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Hypr aH = hypr(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aH.Translate(aFrom, aTo);
  emit(out, aH);
}

CMP_CASE(gp_Hypr, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Hypr aH = hypr(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aH.Translated(aFrom, aTo));
}

CMP_SIDE_END
