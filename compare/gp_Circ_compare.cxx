// TKMath-lite comparison cases: gp_Circ against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! A point on theC (or a hair off it), its centre, a point on its axis, or anywhere.
CMP_BUILDER static gp_Pnt pointNearCircle(cmp::In& in, const gp_Circ& theC)
{
  const gp_Ax2& aF = theC.Position();
  const gp_Pnt& aO = aF.Location();
  switch (in.pick(5))
  {
  case 0:
    return aO;
  case 1:
  case 2:
  {
    const double anU = in.angle();
    static const double kOff[] = {0.0, 1e-9, -1e-3, 0.5};
    const double aR = theC.Radius() + kOff[in.pick(4)];
    const double aC = std::cos(anU) * aR, aS = std::sin(anU) * aR;
    const double aH = in.pick(3) == 0 ? in.real() : 0.0;
    const gp_Dir& aX = aF.XDirection();
    const gp_Dir& aY = aF.YDirection();
    const gp_Dir& aN = aF.Direction();
    return gp_Pnt(aO.X() + aC * aX.X() + aS * aY.X() + aH * aN.X(), aO.Y() + aC * aX.Y() + aS * aY.Y() + aH * aN.Y(),
                  aO.Z() + aC * aX.Z() + aS * aY.Z() + aH * aN.Z());
  }
  default:
    return pnt(in);
  }
}

CMP_CASE(gp_Circ, "gp_Circ()", random)
{
  (void)in;
  emit(out, gp_Circ());
}

CMP_CASE(gp_Circ, "gp_Circ(gp_Ax2, Standard_Real)", random)
{
  const gp_Ax2 aFrame = frame2(in);
  emit(out, gp_Circ(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Circ, "SetAxis(gp_Ax1)", random)
{
  gp_Circ aC = circ(in);
  const gp_Ax1 anAxis = axisNear(in, aC.Position());
  emitAfter(out, aC, [&] { aC.SetAxis(anAxis); });
}

CMP_CASE(gp_Circ, "SetLocation(gp_Pnt)", random)
{
  gp_Circ aC = circ(in);
  aC.SetLocation(pnt(in));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "SetPosition(gp_Ax2)", random)
{
  gp_Circ aC = circ(in);
  aC.SetPosition(frame2(in));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "SetRadius(Standard_Real)", random)
{
  gp_Circ aC = circ(in);
  const double aRadius = cmp::radius(in);
  emitAfter(out, aC, [&] { aC.SetRadius(aRadius); });
}

CMP_CASE(gp_Circ, "Area() const", random) { out.put(circ(in).Area()); }

CMP_CASE(gp_Circ, "Axis() const", random) { emit(out, circ(in).Axis()); }

CMP_CASE(gp_Circ, "Length() const", random) { out.put(circ(in).Length()); }

CMP_CASE(gp_Circ, "Location() const", random) { emit(out, circ(in).Location()); }

CMP_CASE(gp_Circ, "Position() const", random) { emit(out, circ(in).Position()); }

CMP_CASE(gp_Circ, "Radius() const", random) { out.put(circ(in).Radius()); }

CMP_CASE(gp_Circ, "XAxis() const", random) { emit(out, circ(in).XAxis()); }

CMP_CASE(gp_Circ, "YAxis() const", random) { emit(out, circ(in).YAxis()); }

CMP_CASE(gp_Circ, "Distance(gp_Pnt) const", random)
{
  const gp_Circ aC = circ(in);
  out.put(aC.Distance(pointNearCircle(in, aC)));
}

CMP_CASE(gp_Circ, "SquareDistance(gp_Pnt) const", random)
{
  const gp_Circ aC = circ(in);
  out.put(aC.SquareDistance(pointNearCircle(in, aC)));
}

CMP_CASE(gp_Circ, "Contains(gp_Pnt, Standard_Real) const", random)
{
  const gp_Circ aC = circ(in);
  const gp_Pnt aP = pointNearCircle(in, aC);
  out.put(aC.Contains(aP, cmp::tolerance(in)));
}

CMP_CASE(gp_Circ, "Mirror(gp_Pnt)", random)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(pnt(in)); });
}

CMP_CASE(gp_Circ, "Mirror(gp_Pnt)", self)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Location()); });
}

CMP_CASE(gp_Circ, "Mirrored(gp_Pnt) const", random)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Mirrored(pnt(in)));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "Mirror(gp_Ax1)", random)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(axisNear(in, aC.Position())); });
}

CMP_CASE(gp_Circ, "Mirror(gp_Ax1)", self)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Axis()); });
}

CMP_CASE(gp_Circ, "Mirrored(gp_Ax1) const", random)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Mirrored(axisNear(in, aC.Position())));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "Mirrored(gp_Ax1) const", self)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Mirrored(aC.Axis()));
}

CMP_CASE(gp_Circ, "Mirror(gp_Ax2)", random)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(frame2(in)); });
}

CMP_CASE(gp_Circ, "Mirror(gp_Ax2)", self)
{
  gp_Circ aC = circ(in);
  emitAfter(out, aC, [&] { aC.Mirror(aC.Position()); });
}

CMP_CASE(gp_Circ, "Mirrored(gp_Ax2) const", random)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Mirrored(frame2(in)));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "Mirrored(gp_Ax2) const", self)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Mirrored(aC.Position()));
}

CMP_CASE(gp_Circ, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Circ aC = circ(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aC, [&] { aC.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Circ, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Circ aC = circ(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aC.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Circ, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Circ aC = circ(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aC, [&] { aC.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Circ, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Circ aC = circ(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aC.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Circ, "Transform(gp_Trsf)", random)
{
  gp_Circ aC = circ(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aC, [&] { aC.Transform(aT); });
}

CMP_CASE(gp_Circ, "Transformed(gp_Trsf) const", random)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Transformed(trsf(in)));
}

CMP_CASE(gp_Circ, "Translate(gp_Vec)", random)
{
  gp_Circ aC = circ(in);
  aC.Translate(vec(in));
  emit(out, aC);
}

CMP_CASE(gp_Circ, "Translated(gp_Vec) const", random)
{
  const gp_Circ aC = circ(in);
  emit(out, aC.Translated(vec(in)));
}

CMP_CASE(gp_Circ, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Circ aC = circ(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aC.Translate(aFrom, aTo);
  emit(out, aC);
}

CMP_CASE(gp_Circ, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Circ aC = circ(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aC.Translated(aFrom, aTo));
}

CMP_SIDE_END
