// TKMath-lite comparison cases: gp_Elips against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Elips.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Elips, "gp_Elips()", random)
{
  (void)in;
  emit(out, gp_Elips());
}

CMP_CASE(gp_Elips, "gp_Elips(gp_Ax2, Standard_Real, Standard_Real)", random)
{
  const gp_Ax2 aFrame = frame2(in);
  const double aMajor = cmp::radius(in);
  emit(out, gp_Elips(aFrame, aMajor, cmp::radius(in)));
}

CMP_CASE(gp_Elips, "gp_Elips(gp_Ax2, Standard_Real, Standard_Real)", ordered)
{
  // Through the builder: radii in order mostly, equal, a null minor radius.
  emit(out, elips(in));
}

CMP_CASE(gp_Elips, "SetAxis(gp_Ax1)", random)
{
  gp_Elips anE = elips(in);
  const gp_Ax1 anAxis = axisNear(in, anE.Position());
  emitAfter(out, anE, [&] { anE.SetAxis(anAxis); });
}

CMP_CASE(gp_Elips, "SetLocation(gp_Pnt)", random)
{
  gp_Elips anE = elips(in);
  anE.SetLocation(pnt(in));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "SetMajorRadius(Standard_Real)", random)
{
  gp_Elips anE = elips(in);
  const double aRadius = in.flag() ? cmp::radius(in) : anE.MinorRadius();
  emitAfter(out, anE, [&] { anE.SetMajorRadius(aRadius); });
}

CMP_CASE(gp_Elips, "SetMinorRadius(Standard_Real)", random)
{
  gp_Elips anE = elips(in);
  const double aRadius = in.flag() ? cmp::radius(in) : anE.MajorRadius();
  emitAfter(out, anE, [&] { anE.SetMinorRadius(aRadius); });
}

CMP_CASE(gp_Elips, "SetPosition(gp_Ax2)", random)
{
  gp_Elips anE = elips(in);
  anE.SetPosition(frame2(in));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Area() const", random) { out.put(elips(in).Area()); }

CMP_CASE(gp_Elips, "Axis() const", random) { emit(out, elips(in).Axis()); }

CMP_CASE(gp_Elips, "Directrix1() const", random) { emit(out, elips(in).Directrix1()); }

CMP_CASE(gp_Elips, "Directrix2() const", random) { emit(out, elips(in).Directrix2()); }

CMP_CASE(gp_Elips, "Eccentricity() const", random) { out.put(elips(in).Eccentricity()); }

CMP_CASE(gp_Elips, "Focal() const", random) { out.put(elips(in).Focal()); }

CMP_CASE(gp_Elips, "Focus1() const", random) { emit(out, elips(in).Focus1()); }

CMP_CASE(gp_Elips, "Focus2() const", random) { emit(out, elips(in).Focus2()); }

CMP_CASE(gp_Elips, "Location() const", random) { emit(out, elips(in).Location()); }

CMP_CASE(gp_Elips, "MajorRadius() const", random) { out.put(elips(in).MajorRadius()); }

CMP_CASE(gp_Elips, "MinorRadius() const", random) { out.put(elips(in).MinorRadius()); }

CMP_CASE(gp_Elips, "Parameter() const", random) { out.put(elips(in).Parameter()); }

CMP_CASE(gp_Elips, "Position() const", random) { emit(out, elips(in).Position()); }

CMP_CASE(gp_Elips, "XAxis() const", random) { emit(out, elips(in).XAxis()); }

CMP_CASE(gp_Elips, "YAxis() const", random) { emit(out, elips(in).YAxis()); }

CMP_CASE(gp_Elips, "Mirror(gp_Pnt)", random)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(pnt(in)); });
}

CMP_CASE(gp_Elips, "Mirror(gp_Pnt)", self)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(anE.Location()); });
}

CMP_CASE(gp_Elips, "Mirrored(gp_Pnt) const", random)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Mirrored(pnt(in)));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Mirror(gp_Ax1)", random)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(axisNear(in, anE.Position())); });
}

CMP_CASE(gp_Elips, "Mirror(gp_Ax1)", self)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(anE.Axis()); });
}

CMP_CASE(gp_Elips, "Mirrored(gp_Ax1) const", random)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Mirrored(axisNear(in, anE.Position())));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Mirrored(gp_Ax1) const", self)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Mirrored(anE.Axis()));
}

CMP_CASE(gp_Elips, "Mirror(gp_Ax2)", random)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(frame2(in)); });
}

CMP_CASE(gp_Elips, "Mirror(gp_Ax2)", self)
{
  gp_Elips anE = elips(in);
  emitAfter(out, anE, [&] { anE.Mirror(anE.Position()); });
}

CMP_CASE(gp_Elips, "Mirrored(gp_Ax2) const", random)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Mirrored(frame2(in)));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Mirrored(gp_Ax2) const", self)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Mirrored(anE.Position()));
}

CMP_CASE(gp_Elips, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Elips anE = elips(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, anE, [&] { anE.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Elips, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Elips anE = elips(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, anE.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Elips, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Elips anE = elips(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, anE, [&] { anE.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Elips, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Elips anE = elips(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, anE.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Elips, "Transform(gp_Trsf)", random)
{
  gp_Elips anE = elips(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, anE, [&] { anE.Transform(aT); });
}

CMP_CASE(gp_Elips, "Transformed(gp_Trsf) const", random)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Transformed(trsf(in)));
}

CMP_CASE(gp_Elips, "Translate(gp_Vec)", random)
{
  gp_Elips anE = elips(in);
  anE.Translate(vec(in));
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Translated(gp_Vec) const", random)
{
  const gp_Elips anE = elips(in);
  emit(out, anE.Translated(vec(in)));
}

CMP_CASE(gp_Elips, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Elips anE = elips(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  anE.Translate(aFrom, aTo);
  emit(out, anE);
}

CMP_CASE(gp_Elips, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Elips anE = elips(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, anE.Translated(aFrom, aTo));
}

CMP_SIDE_END
