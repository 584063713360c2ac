// TKMath-lite comparison cases: gp_Sphere against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Sphere.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Sphere, "gp_Sphere()", random)
{
  (void)in;
  emit(out, gp_Sphere());
}

CMP_CASE(gp_Sphere, "gp_Sphere(gp_Ax3, Standard_Real)", random)
{
  const gp_Ax3 aFrame = frame3(in);
  emit(out, gp_Sphere(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Sphere, "Area() const", random) { out.put(sphere(in).Area()); }

CMP_CASE(gp_Sphere, "Volume() const", random) { out.put(sphere(in).Volume()); }

CMP_CASE(gp_Sphere, "SetLocation(gp_Pnt)", random)
{
  gp_Sphere aS = sphere(in);
  aS.SetLocation(pnt(in));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "SetPosition(gp_Ax3)", random)
{
  gp_Sphere aS = sphere(in);
  aS.SetPosition(frame3(in));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "SetRadius(Standard_Real)", random)
{
  gp_Sphere aS = sphere(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aS, [&] { aS.SetRadius(aRadius); });
}

CMP_CASE(gp_Sphere, "UReverse()", random)
{
  gp_Sphere aS = sphere(in);
  aS.UReverse();
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "VReverse()", random)
{
  gp_Sphere aS = sphere(in);
  aS.VReverse();
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Direct() const", random) { out.put(sphere(in).Direct()); }

CMP_CASE(gp_Sphere,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real, Standard_Real) const",
         random)
{
  const gp_Sphere aS = sphere(in);
  double aCoef[10] = {0., 0., 0., 0., 0., 0., 0., 0., 0., 0.};
  aS.Coefficients(aCoef[0], aCoef[1], aCoef[2], aCoef[3], aCoef[4], aCoef[5], aCoef[6], aCoef[7], aCoef[8], aCoef[9]);
  for (int i = 0; i < 10; ++i)
  {
    out.put(aCoef[i]);
  }
}

CMP_CASE(gp_Sphere, "Location() const", random) { emit(out, sphere(in).Location()); }

CMP_CASE(gp_Sphere, "Position() const", random) { emit(out, sphere(in).Position()); }

CMP_CASE(gp_Sphere, "Radius() const", random) { out.put(sphere(in).Radius()); }

CMP_CASE(gp_Sphere, "XAxis() const", random) { emit(out, sphere(in).XAxis()); }

CMP_CASE(gp_Sphere, "YAxis() const", random) { emit(out, sphere(in).YAxis()); }

CMP_CASE(gp_Sphere, "Mirror(gp_Pnt)", random)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(pnt(in)); });
}

CMP_CASE(gp_Sphere, "Mirror(gp_Pnt)", self)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(aS.Location()); });
}

CMP_CASE(gp_Sphere, "Mirrored(gp_Pnt) const", random)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Mirrored(pnt(in)));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Mirror(gp_Ax1)", random)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(axisNear(in, aS.Position())); });
}

CMP_CASE(gp_Sphere, "Mirror(gp_Ax1)", self)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(gp_Ax1(aS.Location(), aS.Position().Direction())); });
}

CMP_CASE(gp_Sphere, "Mirrored(gp_Ax1) const", random)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Mirrored(axisNear(in, aS.Position())));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Mirrored(gp_Ax1) const", self)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Mirrored(gp_Ax1(aS.Location(), aS.Position().Direction())));
}

CMP_CASE(gp_Sphere, "Mirror(gp_Ax2)", random)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(frame2(in)); });
}

CMP_CASE(gp_Sphere, "Mirror(gp_Ax2)", self)
{
  gp_Sphere aS = sphere(in);
  emitAfter(out, aS, [&] { aS.Mirror(aS.Position().Ax2()); });
}

CMP_CASE(gp_Sphere, "Mirrored(gp_Ax2) const", random)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Mirrored(frame2(in)));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Mirrored(gp_Ax2) const", self)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Mirrored(aS.Position().Ax2()));
}

CMP_CASE(gp_Sphere, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Sphere aS = sphere(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aS, [&] { aS.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Sphere, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Sphere aS = sphere(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aS.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Sphere, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Sphere aS = sphere(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aS, [&] { aS.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Sphere, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Sphere aS = sphere(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aS.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Sphere, "Transform(gp_Trsf)", random)
{
  gp_Sphere aS = sphere(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aS, [&] { aS.Transform(aT); });
}

CMP_CASE(gp_Sphere, "Transformed(gp_Trsf) const", random)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Transformed(trsf(in)));
}

CMP_CASE(gp_Sphere, "Translate(gp_Vec)", random)
{
  gp_Sphere aS = sphere(in);
  aS.Translate(vec(in));
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Translated(gp_Vec) const", random)
{
  const gp_Sphere aS = sphere(in);
  emit(out, aS.Translated(vec(in)));
}

CMP_CASE(gp_Sphere, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Sphere aS = sphere(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aS.Translate(aFrom, aTo);
  emit(out, aS);
}

CMP_CASE(gp_Sphere, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Sphere aS = sphere(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aS.Translated(aFrom, aTo));
}

CMP_SIDE_END
