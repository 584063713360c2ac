// TKMath-lite comparison cases: gp_Lin against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildElementary.hxx"
#include "harness/Compare_Frames.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Lin.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! A line near theL: the same, reversed or a hair off in direction (both parallelism tests of
//! Distance(gp_Lin) from both sides), through a point of theL or anywhere; or any line, or one whose
//! direction is stored as (0, 0, 0).
CMP_BUILDER static gp_Lin otherLine(cmp::In& in, const gp_Lin& theL)
{
  switch (in.pick(6))
  {
  case 0:
    return lin(in);
  case 1:
    return gp_Lin(pnt(in), gp_Dir(1e300, 1., 0.));
  default:
  {
    const gp_Dir aD = nearDir(in, theL.Direction());
    if (in.flag())
    {
      const double aT = in.real();
      const gp_Pnt& aP = theL.Location();
      const gp_Dir& aU = theL.Direction();
      return gp_Lin(gp_Pnt(aP.X() + aT * aU.X(), aP.Y() + aT * aU.Y(), aP.Z() + aT * aU.Z()), aD);
    }
    return gp_Lin(pnt(in), aD);
  }
  }
}

//! A point on theL, by a hair off it, at its origin, or anywhere.
CMP_BUILDER static gp_Pnt pointNearLine(cmp::In& in, const gp_Lin& theL)
{
  const gp_Pnt& aP = theL.Location();
  const gp_Dir& aU = theL.Direction();
  switch (in.pick(5))
  {
  case 0:
    return aP;
  case 1:
  case 2:
  {
    const double aT = in.real();
    static const double kOff[] = {0.0, 1e-300, 1e-9, -1e-3};
    const double anOff = kOff[in.pick(4)];
    return gp_Pnt(aP.X() + aT * aU.X() + anOff, aP.Y() + aT * aU.Y(), aP.Z() + aT * aU.Z() - anOff);
  }
  default:
    return pnt(in);
  }
}

CMP_CASE(gp_Lin, "gp_Lin()", random)
{
  (void)in;
  emit(out, gp_Lin());
}

CMP_CASE(gp_Lin, "gp_Lin(gp_Ax1)", random) { emit(out, gp_Lin(ax1(in))); }

CMP_CASE(gp_Lin, "gp_Lin(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aD = dir(in);
  emit(out, gp_Lin(aP, aD));
}

CMP_CASE(gp_Lin, "Reverse()", random)
{
  gp_Lin aL = lin(in);
  aL.Reverse();
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Reversed() const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Reversed());
  emit(out, aL);
}

CMP_CASE(gp_Lin, "SetDirection(gp_Dir)", random)
{
  gp_Lin aL = lin(in);
  aL.SetDirection(dir(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "SetLocation(gp_Pnt)", random)
{
  gp_Lin aL = lin(in);
  aL.SetLocation(pnt(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "SetPosition(gp_Ax1)", random)
{
  gp_Lin aL = lin(in);
  aL.SetPosition(ax1(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Direction() const", random) { emit(out, lin(in).Direction()); }

CMP_CASE(gp_Lin, "Location() const", random) { emit(out, lin(in).Location()); }

CMP_CASE(gp_Lin, "Position() const", random) { emit(out, lin(in).Position()); }

CMP_CASE(gp_Lin, "Angle(gp_Lin) const", random)
{
  const gp_Lin aL = lin(in);
  out.put(aL.Angle(otherLine(in, aL)));
}

CMP_CASE(gp_Lin, "Contains(gp_Pnt, Standard_Real) const", random)
{
  const gp_Lin aL = lin(in);
  const gp_Pnt aP = pointNearLine(in, aL);
  out.put(aL.Contains(aP, cmp::tolerance(in)));
}

CMP_CASE(gp_Lin, "Distance(gp_Pnt) const", random)
{
  const gp_Lin aL = lin(in);
  out.put(aL.Distance(pointNearLine(in, aL)));
}

CMP_CASE(gp_Lin, "Distance(gp_Lin) const", random)
{
  const gp_Lin aL = lin(in);
  out.put(aL.Distance(otherLine(in, aL)));
}

CMP_CASE(gp_Lin, "Distance(gp_Lin) const", self)
{
  const gp_Lin aL = lin(in);
  out.put(aL.Distance(aL));
  out.put(aL.Distance(aL.Reversed()));
}

CMP_CASE(gp_Lin, "Distance(gp_Lin) const", nulldir)
{
  // A direction stored as (0, 0, 0): the angle is pi/2 and the common normal has no length.
  const gp_Lin aL(pnt(in), gp_Dir(1e300, 1., 0.));
  out.put(aL.Distance(in.flag() ? lin(in) : aL));
}

CMP_CASE(gp_Lin, "SquareDistance(gp_Pnt) const", random)
{
  const gp_Lin aL = lin(in);
  out.put(aL.SquareDistance(pointNearLine(in, aL)));
}

CMP_CASE(gp_Lin, "SquareDistance(gp_Lin) const", random)
{
  const gp_Lin aL = lin(in);
  out.put(aL.SquareDistance(otherLine(in, aL)));
}

CMP_CASE(gp_Lin, "Normal(gp_Pnt) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Normal(pointNearLine(in, aL)));
}

CMP_CASE(gp_Lin, "Mirror(gp_Pnt)", random)
{
  gp_Lin aL = lin(in);
  emitAfter(out, aL, [&] { aL.Mirror(pnt(in)); });
}

CMP_CASE(gp_Lin, "Mirror(gp_Pnt)", self)
{
  gp_Lin aL = lin(in);
  emitAfter(out, aL, [&] { aL.Mirror(aL.Location()); });
}

CMP_CASE(gp_Lin, "Mirrored(gp_Pnt) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Mirrored(pnt(in)));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Mirror(gp_Ax1)", random)
{
  gp_Lin aL = lin(in);
  emitAfter(out, aL, [&] { aL.Mirror(ax1(in)); });
}

CMP_CASE(gp_Lin, "Mirror(gp_Ax1)", self)
{
  gp_Lin aL = lin(in);
  emitAfter(out, aL, [&] { aL.Mirror(aL.Position()); });
}

CMP_CASE(gp_Lin, "Mirrored(gp_Ax1) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Mirrored(ax1(in)));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Mirrored(gp_Ax1) const", self)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Mirrored(aL.Position()));
}

CMP_CASE(gp_Lin, "Mirror(gp_Ax2)", random)
{
  gp_Lin aL = lin(in);
  emitAfter(out, aL, [&] { aL.Mirror(frame2(in)); });
}

CMP_CASE(gp_Lin, "Mirrored(gp_Ax2) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Mirrored(frame2(in)));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Lin aL = lin(in);
  const gp_Ax1 anAxis = ax1(in);
  emitAfter(out, aL, [&] { aL.Rotate(anAxis, in.angle()); });
}

CMP_CASE(gp_Lin, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Lin aL = lin(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aL.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Lin, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Lin aL = lin(in);
  const gp_Pnt aCentre = pnt(in);
  emitAfter(out, aL, [&] { aL.Scale(aCentre, in.real()); });
}

CMP_CASE(gp_Lin, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Lin aL = lin(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aL.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Lin, "Transform(gp_Trsf)", random)
{
  gp_Lin aL = lin(in);
  const gp_Trsf aT = trsf(in);
  emitAfter(out, aL, [&] { aL.Transform(aT); });
}

CMP_CASE(gp_Lin, "Transformed(gp_Trsf) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Transformed(trsf(in)));
}

CMP_CASE(gp_Lin, "Translate(gp_Vec)", random)
{
  gp_Lin aL = lin(in);
  aL.Translate(vec(in));
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Translated(gp_Vec) const", random)
{
  const gp_Lin aL = lin(in);
  emit(out, aL.Translated(vec(in)));
}

CMP_CASE(gp_Lin, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Lin aL = lin(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  aL.Translate(aFrom, aTo);
  emit(out, aL);
}

CMP_CASE(gp_Lin, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Lin aL = lin(in);
  const gp_Pnt aFrom = pnt(in);
  const gp_Pnt aTo = pnt(in);
  emit(out, aL.Translated(aFrom, aTo));
}

CMP_SIDE_END
