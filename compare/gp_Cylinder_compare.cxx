// TKMath-lite comparison cases: gp_Cylinder against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Cylinder, "gp_Cylinder()", random)
{
  (void)in;
  emit(out, gp_Cylinder());
}

CMP_CASE(gp_Cylinder, "gp_Cylinder(gp_Ax3, Standard_Real)", random)
{
  const gp_Ax3 aFrame = frame3(in);
  emit(out, gp_Cylinder(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Cylinder, "SetAxis(gp_Ax1)", random)
{
  gp_Cylinder aC = cylinder(in);
  const gp_Ax1 anAxis = axisNear(in, aC.Position());
  emitAfter(out, aC, [&] { aC.SetAxis(anAxis); });
}

CMP_CASE(gp_Cylinder, "Axis() const", random) { emit(out, cylinder(in).Axis()); }

CMP_CASE(gp_Cylinder, "SetLocation(gp_Pnt)", random)
{
  gp_Cylinder aC = cylinder(in);
  aC.SetLocation(pnt(in));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "SetPosition(gp_Ax3)", random)
{
  gp_Cylinder aC = cylinder(in);
  aC.SetPosition(frame3(in));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "SetRadius(Standard_Real)", random)
{
  gp_Cylinder aC = cylinder(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aC, [&] { aC.SetRadius(aRadius); });
}

CMP_CASE(gp_Cylinder, "UReverse()", random)
{
  gp_Cylinder aC = cylinder(in);
  aC.UReverse();
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "VReverse()", random)
{
  gp_Cylinder aC = cylinder(in);
  aC.VReverse();
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Direct() const", random) { out.put(cylinder(in).Direct()); }

CMP_CASE(gp_Cylinder,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real, Standard_Real) const",
         random)
{
  const gp_Cylinder aC = cylinder(in);
  double aCoef[10] = {0., 0., 0., 0., 0., 0., 0., 0., 0., 0.};
  aC.Coefficients(aCoef[0], aCoef[1], aCoef[2], aCoef[3], aCoef[4], aCoef[5], aCoef[6], aCoef[7], aCoef[8], aCoef[9]);
  for (int i = 0; i < 10; ++i)
  {
    out.put(aCoef[i]);
  }
}

CMP_CASE(gp_Cylinder, "Location() const", random) { emit(out, cylinder(in).Location()); }

CMP_CASE(gp_Cylinder, "Position() const", random) { emit(out, cylinder(in).Position()); }

CMP_CASE(gp_Cylinder, "Radius() const", random) { out.put(cylinder(in).Radius()); }

CMP_CASE(gp_Cylinder, "XAxis() const", random) { emit(out, cylinder(in).XAxis()); }

CMP_CASE(gp_Cylinder, "YAxis() const", random) { emit(out, cylinder(in).YAxis()); }

CMP_CASE(gp_Cylinder, "Mirror(gp_Pnt)", random)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(pnt(in)); });
}

CMP_CASE(gp_Cylinder, "Mirror(gp_Pnt)", self)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Location()); });
}

CMP_CASE(gp_Cylinder, "Mirrored(gp_Pnt) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Mirrored(pnt(in)));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Mirror(gp_Ax1)", random)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(axisNear(in, aC.Position())); });
}

CMP_CASE(gp_Cylinder, "Mirror(gp_Ax1)", self)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Axis()); });
}

CMP_CASE(gp_Cylinder, "Mirrored(gp_Ax1) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Mirrored(axisNear(in, aC.Position())));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Mirrored(gp_Ax1) const", self)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Mirrored(aC.Axis()));
}

CMP_CASE(gp_Cylinder, "Mirror(gp_Ax2)", random)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(frame2(in)); });
}

CMP_CASE(gp_Cylinder, "Mirror(gp_Ax2)", self)
{
  gp_Cylinder aC = cylinder(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Position().Ax2()); });
}

CMP_CASE(gp_Cylinder, "Mirrored(gp_Ax2) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Mirrored(frame2(in)));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Mirrored(gp_Ax2) const", self)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Mirrored(aC.Position().Ax2()));
}

CMP_CASE(gp_Cylinder, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Cylinder aC = cylinder(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aC, [&] { aC.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Cylinder, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aC.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Cylinder, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Cylinder aC = cylinder(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aC, [&] { aC.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Cylinder, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aC.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Cylinder, "Transform(gp_Trsf)", random)
{
  gp_Cylinder aC = cylinder(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aC, [&] { aC.Transform(aT); });
}

CMP_CASE(gp_Cylinder, "Transformed(gp_Trsf) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Transformed(trsf(in)));
}

CMP_CASE(gp_Cylinder, "Translate(gp_Vec)", random)
{
  gp_Cylinder aC = cylinder(in);
  aC.Translate(vec(in));
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Translated(gp_Vec) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  emit(out, aC.Translated(vec(in)));
}

CMP_CASE(gp_Cylinder, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Cylinder aC = cylinder(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aC.Translate(aFrom, aTo);
  emit(out, aC);
}

CMP_CASE(gp_Cylinder, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Cylinder aC = cylinder(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aC.Translated(aFrom, aTo));
}

CMP_SIDE_END
