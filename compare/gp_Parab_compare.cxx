// TKMath-lite comparison cases: gp_Parab against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Parab.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Parab, "gp_Parab()", random)
{
  (void)in;
  emit(out, gp_Parab());
}

CMP_CASE(gp_Parab, "gp_Parab(gp_Ax2, Standard_Real)", random)
{
  const gp_Ax2 aFrame = frame2(in);
  emit(out, gp_Parab(aFrame, cmp::radius(in)));
}

CMP_CASE(gp_Parab, "gp_Parab(gp_Ax1, gp_Pnt)", random)
{
  // The focus anywhere, on the directrix (no normal: throws), or at its location.
  const gp_Ax1 aDirectrix = ax1(in);
  gp_Pnt aFocus = pnt(in);
  switch (in.pick(6))
  {
  case 0:
    aFocus = aDirectrix.Location();
    break;
  case 1:
  {
    const double aT = in.real();
    const gp_Pnt& aP = aDirectrix.Location();
    const gp_Dir& aD = aDirectrix.Direction();
    aFocus = gp_Pnt(aP.X() + aT * aD.X(), aP.Y() + aT * aD.Y(), aP.Z() + aT * aD.Z());
    break;
  }
  default:
    break;
  }
  emit(out, gp_Parab(aDirectrix, aFocus));
}

CMP_CASE(gp_Parab, "SetAxis(gp_Ax1)", random)
{
  gp_Parab aP = parab(in);
  const gp_Ax1 anAxis = axisNear(in, aP.Position());
  emitAfter(out, aP, [&] { aP.SetAxis(anAxis); });
}

CMP_CASE(gp_Parab, "SetFocal(Standard_Real)", random)
{
  gp_Parab aP = parab(in);
  const double aFocal = cmp::radius(in);
  emitAfter(out, aP, [&] { aP.SetFocal(aFocal); });
}

CMP_CASE(gp_Parab, "SetLocation(gp_Pnt)", random)
{
  gp_Parab aP = parab(in);
  aP.SetLocation(pnt(in));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "SetPosition(gp_Ax2)", random)
{
  gp_Parab aP = parab(in);
  aP.SetPosition(frame2(in));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Axis() const", random) { emit(out, parab(in).Axis()); }

CMP_CASE(gp_Parab, "Directrix() const", random) { emit(out, parab(in).Directrix()); }

CMP_CASE(gp_Parab, "Focal() const", random) { out.put(parab(in).Focal()); }

CMP_CASE(gp_Parab, "Focus() const", random) { emit(out, parab(in).Focus()); }

CMP_CASE(gp_Parab, "Location() const", random) { emit(out, parab(in).Location()); }

CMP_CASE(gp_Parab, "Parameter() const", random) { out.put(parab(in).Parameter()); }

CMP_CASE(gp_Parab, "Position() const", random) { emit(out, parab(in).Position()); }

CMP_CASE(gp_Parab, "XAxis() const", random) { emit(out, parab(in).XAxis()); }

CMP_CASE(gp_Parab, "YAxis() const", random) { emit(out, parab(in).YAxis()); }

CMP_CASE(gp_Parab, "Mirror(gp_Pnt)", random)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(pnt(in)); });
}

CMP_CASE(gp_Parab, "Mirror(gp_Pnt)", self)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Location()); });
}

CMP_CASE(gp_Parab, "Mirrored(gp_Pnt) const", random)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Mirrored(pnt(in)));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Mirror(gp_Ax1)", random)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(axisNear(in, aP.Position())); });
}

CMP_CASE(gp_Parab, "Mirror(gp_Ax1)", self)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Axis()); });
}

CMP_CASE(gp_Parab, "Mirrored(gp_Ax1) const", random)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Mirrored(axisNear(in, aP.Position())));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Mirrored(gp_Ax1) const", self)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Mirrored(aP.Axis()));
}

CMP_CASE(gp_Parab, "Mirror(gp_Ax2)", random)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(frame2(in)); });
}

CMP_CASE(gp_Parab, "Mirror(gp_Ax2)", self)
{
  gp_Parab aP = parab(in);
  emitAfter(out, aP, [&] { aP.Mirror(aP.Position()); });
}

CMP_CASE(gp_Parab, "Mirrored(gp_Ax2) const", random)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Mirrored(frame2(in)));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Mirrored(gp_Ax2) const", self)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Mirrored(aP.Position()));
}

CMP_CASE(gp_Parab, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Parab aP = parab(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aP, [&] { aP.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Parab, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Parab aP = parab(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aP.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Parab, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Parab aP = parab(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aP, [&] { aP.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Parab, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Parab aP = parab(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aP.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Parab, "Transform(gp_Trsf)", random)
{
  gp_Parab aP = parab(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aP, [&] { aP.Transform(aT); });
}

CMP_CASE(gp_Parab, "Transformed(gp_Trsf) const", random)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Transformed(trsf(in)));
}

CMP_CASE(gp_Parab, "Translate(gp_Vec)", random)
{
  gp_Parab aP = parab(in);
  aP.Translate(vec(in));
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Translated(gp_Vec) const", random)
{
  const gp_Parab aP = parab(in);
  emit(out, aP.Translated(vec(in)));
}

CMP_CASE(gp_Parab, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Parab aP = parab(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aP.Translate(aFrom, aTo);
  emit(out, aP);
}

CMP_CASE(gp_Parab, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Parab aP = parab(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aP.Translated(aFrom, aTo));
}

CMP_SIDE_END
