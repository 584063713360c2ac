// TKMath-lite comparison cases: gp_Ax22d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"
#include "harness/Compare_JsonText.hxx"

#include <cmath>

#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>

CMP_SIDE_BEGIN

//! A frame whose directions are not exactly normal or unit any more (after a mirror in a line and a general
//! transformation), or not even of the sense the setters assume: the members take them as they are.
CMP_BUILDER static gp_Ax22d anyAx22d(cmp::In& in)
{
  gp_Ax22d aFrame = ax22d(in);
  switch (in.pick(6))
  {
  case 0:
    aFrame.Mirror(ax2d(in));
    break;
  case 1:
    aFrame.Transform(anyTrsf2d(in));
    break;
  default:
    break;
  }
  return aFrame;
}

CMP_CASE(gp_Ax22d, "gp_Ax22d()", zero)
{
  (void)in;
  emit(out, gp_Ax22d());
}

CMP_CASE(gp_Ax22d, "gp_Ax22d(gp_Pnt2d, gp_Dir2d, gp_Dir2d)", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Dir2d aX = in.flag() ? dir2d(in) : anyAx22d(in).XDirection();
  const gp_Dir2d aY = relatedDir2d(in, aX);
  note(out, aX);
  note(out, aY);
  emit(out, gp_Ax22d(aP, aX, aY));
}

CMP_CASE(gp_Ax22d, "gp_Ax22d(gp_Pnt2d, gp_Dir2d, Standard_Boolean)", random)
{
  const gp_Pnt2d aP = pnt2d(in);
  const gp_Dir2d aV = dir2d(in);
  if (in.flag())
  {
    emit(out, gp_Ax22d(aP, aV));
    return;
  }
  emit(out, gp_Ax22d(aP, aV, in.flag()));
}

CMP_CASE(gp_Ax22d, "gp_Ax22d(gp_Ax2d, Standard_Boolean)", random)
{
  const gp_Ax2d anA = ax2d(in);
  if (in.flag())
  {
    emit(out, gp_Ax22d(anA));
    return;
  }
  emit(out, gp_Ax22d(anA, in.flag()));
}

CMP_CASE(gp_Ax22d, "SetAxis(gp_Ax22d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  aFrame.SetAxis(anyAx22d(in));
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "SetXAxis(gp_Ax2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Ax2d anA = in.flag() ? ax2d(in) : gp_Ax2d(pnt2d(in), relatedDir2d(in, aFrame.XDirection()));
  note(out, aFrame);
  note(out, anA);
  aFrame.SetXAxis(anA);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "SetYAxis(gp_Ax2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Ax2d anA = in.flag() ? ax2d(in) : gp_Ax2d(pnt2d(in), relatedDir2d(in, aFrame.YDirection()));
  note(out, aFrame);
  note(out, anA);
  aFrame.SetYAxis(anA);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "SetLocation(gp_Pnt2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  aFrame.SetLocation(pnt2d(in));
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "SetXDirection(gp_Dir2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Dir2d aD = in.flag() ? dir2d(in) : relatedDir2d(in, aFrame.YDirection());
  note(out, aFrame);
  note(out, aD);
  aFrame.SetXDirection(aD);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "SetYDirection(gp_Dir2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Dir2d aD = in.flag() ? dir2d(in) : relatedDir2d(in, aFrame.XDirection());
  note(out, aFrame);
  note(out, aD);
  aFrame.SetYDirection(aD);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "XAxis() const", random) { emit(out, anyAx22d(in).XAxis()); }

CMP_CASE(gp_Ax22d, "YAxis() const", random) { emit(out, anyAx22d(in).YAxis()); }

CMP_CASE(gp_Ax22d, "Location() const", random) { emit(out, anyAx22d(in).Location()); }

CMP_CASE(gp_Ax22d, "XDirection() const", random) { emit(out, anyAx22d(in).XDirection()); }

CMP_CASE(gp_Ax22d, "YDirection() const", random) { emit(out, anyAx22d(in).YDirection()); }

CMP_CASE(gp_Ax22d, "Mirror(gp_Pnt2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP = pnt2d(in);
  note(out, aFrame);
  note(out, aP);
  aFrame.Mirror(aP);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Mirror(gp_Pnt2d)", self)
{
  gp_Ax22d aFrame = anyAx22d(in);
  note(out, aFrame);
  aFrame.Mirror(aFrame.Location());
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Mirrored(gp_Pnt2d) const", random)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  emit(out, aFrame.Mirrored(pnt2d(in)));
}

CMP_CASE(gp_Ax22d, "Mirror(gp_Ax2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Ax2d anA = in.pick(3) == 0 ? aFrame.XAxis() : ax2d(in);
  note(out, aFrame);
  note(out, anA);
  aFrame.Mirror(anA);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  emit(out, aFrame.Mirrored(ax2d(in)));
}

CMP_CASE(gp_Ax22d, "Rotate(gp_Pnt2d, Standard_Real)", angles)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? aFrame.Location() : pnt2d(in);
  const double anAngle = in.angle();
  note(out, aFrame);
  note(out, aP);
  out.inputs.push_back(anAngle);
  aFrame.Rotate(aP, anAngle);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Rotated(gp_Pnt2d, Standard_Real) const", angles)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP = pnt2d(in);
  emit(out, aFrame.Rotated(aP, in.angle()));
}

CMP_CASE(gp_Ax22d, "Scale(gp_Pnt2d, Standard_Real)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? aFrame.Location() : pnt2d(in);
  const double aS = in.pick(4) == 0 ? (in.flag() ? -0.0 : 0.0) : in.real();
  note(out, aFrame);
  note(out, aP);
  out.inputs.push_back(aS);
  aFrame.Scale(aP, aS);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Scaled(gp_Pnt2d, Standard_Real) const", random)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP = pnt2d(in);
  emit(out, aFrame.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax22d, "Transform(gp_Trsf2d)", forms)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  note(out, aFrame);
  note(out, aT);
  aFrame.Transform(aT);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  emit(out, aFrame.Transformed(trsf2dOfCase(in)));
}

CMP_CASE(gp_Ax22d, "Translate(gp_Vec2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  aFrame.Translate(vec2d(in));
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Translated(gp_Vec2d) const", random)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  emit(out, aFrame.Translated(vec2d(in)));
}

CMP_CASE(gp_Ax22d, "Translate(gp_Pnt2d, gp_Pnt2d)", random)
{
  gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  aFrame.Translate(aP1, aP2);
  emit(out, aFrame);
}

CMP_CASE(gp_Ax22d, "Translated(gp_Pnt2d, gp_Pnt2d) const", random)
{
  const gp_Ax22d aFrame = anyAx22d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  emit(out, aFrame.Translated(aP1, aP2));
}

CMP_CASE(gp_Ax22d, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, anyAx22d(in), 2);
}

CMP_CASE(gp_Ax22d, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  dumpIntoStreams(in, out, anyAx22d(in));
}

CMP_SIDE_END
