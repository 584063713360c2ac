// TKMath-lite comparison cases: gp_Ax1 against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_Frames.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! A second axis built to be coaxial with theA, or nearly: its location slides along theA's line
//! (sometimes off it by a hair), its direction is theA's, reversed, or tilted by a hair.
CMP_BUILDER static gp_Ax1 nearlyCoaxial(cmp::In& in, const gp_Ax1& theA)
{
  const gp_Pnt& aP = theA.Location();
  const gp_Dir& aN = theA.Direction();
  const double aT = in.pick(3) == 0 ? 0.0 : in.ordinary();
  double aX = aP.X() + aT * aN.X();
  double aY = aP.Y() + aT * aN.Y();
  double aZ = aP.Z() + aT * aN.Z();
  switch (in.pick(4))
  {
  case 0:
    aX += 1e-9;
    break;
  case 1:
    aY -= 1e-5;
    break;
  default:
    break;
  }
  double aDX = aN.X(), aDY = aN.Y(), aDZ = aN.Z();
  switch (in.pick(5))
  {
  case 0:
    aDX = -aDX;
    aDY = -aDY;
    aDZ = -aDZ;
    break;
  case 1:
    aDX += 1e-13;
    break;
  case 2:
    aDZ += 1e-6;
    break;
  default:
    break;
  }
  return gp_Ax1(gp_Pnt(aX, aY, aZ), gp_Dir(aDX, aDY, aDZ));
}

CMP_CASE(gp_Ax1, "gp_Ax1()", random)
{
  (void)in;
  const gp_Ax1 anA;
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "gp_Ax1(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aD = dir(in);
  emit(out, gp_Ax1(aP, aD));
}

CMP_CASE(gp_Ax1, "SetDirection(gp_Dir)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.SetDirection(dir(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "SetLocation(gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.SetLocation(pnt(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Direction() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Direction());
}

CMP_CASE(gp_Ax1, "Location() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Location());
}

CMP_CASE(gp_Ax1, "IsCoaxial(gp_Ax1, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = ax1(in);
  const double anAng = cmp::tolerance(in);
  const double aLin = cmp::tolerance(in);
  out.put(anA.IsCoaxial(aB, anAng, aLin));
}

CMP_CASE(gp_Ax1, "IsCoaxial(gp_Ax1, Standard_Real, Standard_Real) const", coaxial)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = nearlyCoaxial(in, anA);
  const double anAng = cmp::tolerance(in);
  const double aLin = cmp::tolerance(in);
  out.put(anA.IsCoaxial(aB, anAng, aLin));
  out.put(aB.IsCoaxial(anA, anAng, aLin));
}

CMP_CASE(gp_Ax1, "IsNormal(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = ax1(in);
  out.put(anA.IsNormal(aB, cmp::tolerance(in)));
}

CMP_CASE(gp_Ax1, "IsOpposite(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = in.pick(2) == 0 ? anA.Reversed() : ax1(in);
  out.put(anA.IsOpposite(aB, cmp::tolerance(in)));
}

CMP_CASE(gp_Ax1, "IsParallel(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = in.pick(2) == 0 ? nearlyCoaxial(in, anA) : ax1(in);
  out.put(anA.IsParallel(aB, cmp::tolerance(in)));
}

CMP_CASE(gp_Ax1, "Angle(gp_Ax1) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB = in.pick(3) == 0 ? nearlyCoaxial(in, anA) : ax1(in);
  out.put(anA.Angle(aB));
}

CMP_CASE(gp_Ax1, "Reverse()", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Reverse();
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Reversed() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Reversed());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(pnt(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Pnt)", self)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(anA.Location());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Pnt) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(pnt(in)));
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax1)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(ax1(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax1)", self)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(anA);
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Ax1) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(ax1(in)));
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax2)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(ax2(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Ax2) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(ax2(in)));
}

CMP_CASE(gp_Ax1, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Ax1 anAxis = ax1(in);
  anA.Rotate(anAxis, in.angle());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, anA.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Ax1, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Pnt aP = pnt(in);
  anA.Scale(aP, in.real());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Pnt aP = pnt(in);
  emit(out, anA.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax1, "Transform(gp_Trsf)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Transform(trsf(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Transformed(gp_Trsf) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Transformed(trsf(in)));
}

CMP_CASE(gp_Ax1, "Translate(gp_Vec)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Translate(vec(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Translated(gp_Vec) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Translated(vec(in)));
}

CMP_CASE(gp_Ax1, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  anA.Translate(aP1, aP2);
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, anA.Translated(aP1, aP2));
}

CMP_CASE(gp_Ax1, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  const gp_Ax1 anA = ax1(in);
  dumpIntoStreams(in, out, anA);
}

CMP_CASE(gp_Ax1, "InitFromJson(Standard_SStream, Standard_Integer)", texts)
{
  static const char* const kFields[] = {"Location", "Direction"};
  readFromText(in, out, ax1(in), kFields, 2);
}

CMP_CASE(gp_Ax1, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip) { roundTrip(in, out, ax1(in)); }

CMP_SIDE_END
