// TKMath-lite comparison cases: gp_Cone against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cone.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Cone, "gp_Cone()", random)
{
  (void)in;
  emit(out, gp_Cone());
}

CMP_CASE(gp_Cone, "gp_Cone(gp_Ax3, Standard_Real, Standard_Real)", random)
{
  const gp_Ax3 aFrame = frame3(in);
  const double anAngle = cmp::semiAngle(in);
  emit(out, gp_Cone(aFrame, anAngle, cmp::radius(in)));
}

CMP_CASE(gp_Cone, "SetSemiAngle(Standard_Real)", random)
{
  gp_Cone aC = cone(in);
  const double anAngle = cmp::semiAngle(in);
  emitAfter(out, aC, [&] { aC.SetSemiAngle(anAngle); });
}

CMP_CASE(gp_Cone, "Apex() const", random) { emit(out, cone(in).Apex()); }

CMP_CASE(gp_Cone, "SemiAngle() const", random) { out.put(cone(in).SemiAngle()); }

CMP_CASE(gp_Cone, "SetAxis(gp_Ax1)", random)
{
  gp_Cone aC = cone(in);
  const gp_Ax1 anAxis = axisNear(in, aC.Position());
  emitAfter(out, aC, [&] { aC.SetAxis(anAxis); });
}

CMP_CASE(gp_Cone, "Axis() const", random) { emit(out, cone(in).Axis()); }

CMP_CASE(gp_Cone, "SetLocation(gp_Pnt)", random)
{
  gp_Cone aC = cone(in);
  aC.SetLocation(pnt(in));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "SetPosition(gp_Ax3)", random)
{
  gp_Cone aC = cone(in);
  aC.SetPosition(frame3(in));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "SetRadius(Standard_Real)", random)
{
  gp_Cone aC = cone(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aC, [&] { aC.SetRadius(aRadius); });
}

CMP_CASE(gp_Cone, "UReverse()", random)
{
  gp_Cone aC = cone(in);
  aC.UReverse();
  emit(out, aC);
}

CMP_CASE(gp_Cone, "VReverse()", random)
{
  gp_Cone aC = cone(in);
  aC.VReverse();
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Direct() const", random) { out.put(cone(in).Direct()); }

CMP_CASE(gp_Cone,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real, Standard_Real) const",
         random)
{
  const gp_Cone aC = cone(in);
  double aCoef[10] = {0., 0., 0., 0., 0., 0., 0., 0., 0., 0.};
  aC.Coefficients(aCoef[0], aCoef[1], aCoef[2], aCoef[3], aCoef[4], aCoef[5], aCoef[6], aCoef[7], aCoef[8], aCoef[9]);
  for (int i = 0; i < 10; ++i)
  {
    out.put(aCoef[i]);
  }
}

CMP_CASE(gp_Cone,
         "Coefficients(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real, Standard_Real) const",
         edges)
{
  // The valid semi-angles at the ends of the range: tan is about 2e-308 or 1.6e16 there.
  static const double kAngles[] = {2.0 * DBL_MIN, 1e-300, 1e-8, 1.5707963267948963, 1.5707963267948961, 1.5, M_PI_4};
  const double anAngle = kAngles[in.pick(7)] * (in.flag() ? 1.0 : -1.0);
  const gp_Ax3 aFrame = frame3(in);
  const gp_Cone aC(aFrame, anAngle, cmp::radius(in));
  double aCoef[10] = {0., 0., 0., 0., 0., 0., 0., 0., 0., 0.};
  aC.Coefficients(aCoef[0], aCoef[1], aCoef[2], aCoef[3], aCoef[4], aCoef[5], aCoef[6], aCoef[7], aCoef[8], aCoef[9]);
  for (int i = 0; i < 10; ++i)
  {
    out.put(aCoef[i]);
  }
}

CMP_CASE(gp_Cone, "Location() const", random) { emit(out, cone(in).Location()); }

CMP_CASE(gp_Cone, "Position() const", random) { emit(out, cone(in).Position()); }

CMP_CASE(gp_Cone, "RefRadius() const", random) { out.put(cone(in).RefRadius()); }

CMP_CASE(gp_Cone, "XAxis() const", random) { emit(out, cone(in).XAxis()); }

CMP_CASE(gp_Cone, "YAxis() const", random) { emit(out, cone(in).YAxis()); }

CMP_CASE(gp_Cone, "Mirror(gp_Pnt)", random)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(pnt(in)); });
}

CMP_CASE(gp_Cone, "Mirror(gp_Pnt)", self)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Location()); });
}

CMP_CASE(gp_Cone, "Mirrored(gp_Pnt) const", random)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Mirrored(pnt(in)));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Mirror(gp_Ax1)", random)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(axisNear(in, aC.Position())); });
}

CMP_CASE(gp_Cone, "Mirror(gp_Ax1)", self)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Axis()); });
}

CMP_CASE(gp_Cone, "Mirrored(gp_Ax1) const", random)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Mirrored(axisNear(in, aC.Position())));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Mirrored(gp_Ax1) const", self)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Mirrored(aC.Axis()));
}

CMP_CASE(gp_Cone, "Mirror(gp_Ax2)", random)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(frame2(in)); });
}

CMP_CASE(gp_Cone, "Mirror(gp_Ax2)", self)
{
  gp_Cone aC = cone(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Position().Ax2()); });
}

CMP_CASE(gp_Cone, "Mirrored(gp_Ax2) const", random)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Mirrored(frame2(in)));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Mirrored(gp_Ax2) const", self)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Mirrored(aC.Position().Ax2()));
}

CMP_CASE(gp_Cone, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Cone aC = cone(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aC, [&] { aC.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Cone, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Cone aC = cone(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aC.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Cone, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Cone aC = cone(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aC, [&] { aC.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Cone, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Cone aC = cone(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aC.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Cone, "Transform(gp_Trsf)", random)
{
  gp_Cone aC = cone(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aC, [&] { aC.Transform(aT); });
}

CMP_CASE(gp_Cone, "Transformed(gp_Trsf) const", random)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Transformed(trsf(in)));
}

CMP_CASE(gp_Cone, "Translate(gp_Vec)", random)
{
  gp_Cone aC = cone(in);
  aC.Translate(vec(in));
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Translated(gp_Vec) const", random)
{
  const gp_Cone aC = cone(in);
  emit(out, aC.Translated(vec(in)));
}

CMP_CASE(gp_Cone, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Cone aC = cone(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aC.Translate(aFrom, aTo);
  emit(out, aC);
}

CMP_CASE(gp_Cone, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Cone aC = cone(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aC.Translated(aFrom, aTo));
}

CMP_SIDE_END
