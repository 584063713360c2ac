// TKMath-lite comparison cases: gp_Ax2 against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_Frames.hxx"
#include "harness/Compare_JsonText.hxx"

#include <cmath>
#include <iomanip>
#include <sstream>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Ax2, "gp_Ax2()", random)
{
  (void)in;
  emit(out, gp_Ax2());
}

CMP_CASE(gp_Ax2, "gp_Ax2(gp_Pnt, gp_Dir, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  const gp_Dir aX = in.pick(4) == 0 ? nearDir(in, aN) : dir(in);
  emit(out, gp_Ax2(aP, aN, aX));
}

CMP_CASE(gp_Ax2, "gp_Ax2(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  emit(out, gp_Ax2(aP, aN));
}

CMP_CASE(gp_Ax2, "gp_Ax2(gp_Pnt, gp_Dir)", branches)
{
  // Components built so that every comparison of magnitudes goes each way, with ties, zeros,
  // signed zeros and NaN; gp_Dir(1e300, ...) gives a null direction, which the constructor refuses.
  static const double kParts[] = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, 3.0, -3.0, 1e300};
  const int aCount = static_cast<int>(sizeof(kParts) / sizeof(kParts[0]));
  double aC[3];
  for (int i = 0; i < 3; ++i)
  {
    aC[i] = in.pick(12) == 0 ? in.real() : kParts[in.pick(aCount)];
  }
  const gp_Dir aN(aC[0], aC[1], aC[2]);
  emit(out, aN);
  emit(out, gp_Ax2(gp_Pnt(1., 2., 3.), aN));
}

CMP_CASE(gp_Ax2, "SetAxis(gp_Ax1)", random)
{
  gp_Ax2 aF = ax2(in);
  const gp_Pnt aP = pnt(in);
  aF.SetAxis(gp_Ax1(aP, branchDir(in, aF)));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "SetDirection(gp_Dir)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.SetDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "SetLocation(gp_Pnt)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.SetLocation(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "SetXDirection(gp_Dir)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.SetXDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "SetYDirection(gp_Dir)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.SetYDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Angle(gp_Ax2) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Ax2 aG = ax2(in);
  out.put(aF.Angle(aG));
}

CMP_CASE(gp_Ax2, "Axis() const", random) { emit(out, ax2(in).Axis()); }

CMP_CASE(gp_Ax2, "Direction() const", random) { emit(out, ax2(in).Direction()); }

CMP_CASE(gp_Ax2, "Location() const", random) { emit(out, ax2(in).Location()); }

CMP_CASE(gp_Ax2, "XDirection() const", random) { emit(out, ax2(in).XDirection()); }

CMP_CASE(gp_Ax2, "YDirection() const", random) { emit(out, ax2(in).YDirection()); }

CMP_CASE(gp_Ax2, "IsCoplanar(gp_Ax2, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Ax2 aG = in.pick(2) == 0 ? gp_Ax2(pointNearPlane(in, aF), nearDir(in, aF.Direction())) : ax2(in);
  const double aLin = cmp::tolerance(in);
  const double anAng = cmp::tolerance(in);
  out.put(aF.IsCoplanar(aG, aLin, anAng));
}

CMP_CASE(gp_Ax2, "IsCoplanar(gp_Ax1, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Ax1 anA = in.pick(2) == 0 ? gp_Ax1(pointNearPlane(in, aF), nearDir(in, aF.XDirection())) : ax1(in);
  const double aLin = cmp::tolerance(in);
  const double anAng = cmp::tolerance(in);
  out.put(aF.IsCoplanar(anA, aLin, anAng));
}

CMP_CASE(gp_Ax2, "Mirror(gp_Pnt)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirror(gp_Pnt)", self)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(aF.Location());
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirrored(gp_Pnt) const", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, aF.Mirrored(pnt(in)));
}

CMP_CASE(gp_Ax2, "Mirror(gp_Ax1)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(ax1(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirror(gp_Ax1)", self)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(aF.Axis());
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirror(gp_Ax1)", parallel)
{
  // A frame read from text with X = Y: the rebuilt main direction is null and Crossed throws.
  std::stringstream aStream;
  aStream << "\"Location\": [0, 0, 0], \"Direction\": [0, 0, 1], \"XDirection\": [1, 0, 0], "
             "\"YDirection\": [1, 0, 0]";
  gp_Ax2 aF;
  int aPos = 1;
  out.put(aF.InitFromJson(aStream, aPos));
  aF.Mirror(ax1(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirrored(gp_Ax1) const", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, aF.Mirrored(ax1(in)));
}

CMP_CASE(gp_Ax2, "Mirror(gp_Ax2)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(ax2(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirror(gp_Ax2)", self)
{
  gp_Ax2 aF = ax2(in);
  aF.Mirror(aF);
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Mirrored(gp_Ax2) const", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, aF.Mirrored(ax2(in)));
}

CMP_CASE(gp_Ax2, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Ax2 aF = ax2(in);
  const gp_Ax1 anAxis = ax1(in);
  aF.Rotate(anAxis, in.angle());
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aF.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Ax2, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Ax2 aF = ax2(in);
  const gp_Pnt aP = pnt(in);
  aF.Scale(aP, in.real());
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Pnt aP = pnt(in);
  emit(out, aF.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax2, "Transform(gp_Trsf)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.Transform(trsf(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Transformed(gp_Trsf) const", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, aF.Transformed(trsf(in)));
}

CMP_CASE(gp_Ax2, "Translate(gp_Vec)", random)
{
  gp_Ax2 aF = ax2(in);
  aF.Translate(vec(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Translated(gp_Vec) const", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, aF.Translated(vec(in)));
}

CMP_CASE(gp_Ax2, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Ax2 aF = ax2(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  aF.Translate(aP1, aP2);
  emit(out, aF);
}

CMP_CASE(gp_Ax2, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Ax2 aF = ax2(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, aF.Translated(aP1, aP2));
}

CMP_CASE(gp_Ax2, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  const gp_Ax2 aF = ax2(in);
  dumpIntoStreams(in, out, aF);
}

CMP_CASE(gp_Ax2, "InitFromJson(Standard_SStream, Standard_Integer)", texts)
{
  static const char* const kFields[] = {"Location", "Direction", "XDirection", "YDirection"};
  readFromText(in, out, ax2(in), kFields, 4);
}

CMP_CASE(gp_Ax2, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip) { roundTrip(in, out, ax2(in)); }

CMP_SIDE_END

CMP_SIDE_BEGIN

// Found by fuzz/compare (regressions/gp_Ax2-DumpJson-plus-nan.bin): a frame whose directions hold NaN,
// dumped with std::showpos, prints "+nan" and "-nan" with signs no algorithm fixes; the text must still
// compare equal, NaN for NaN, and everything else bit for bit.
CMP_CASE_N(gp_Ax2, "DumpJson(Standard_OStream, Standard_Integer) const", nan_showpos, 200)
{
  const double aNan = std::nan("");
  const double aNaNs[2] = {in.flag() ? aNan : -aNan, in.flag() ? aNan : -aNan};
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN(aNaNs[0], in.flag() ? 0.0 : aNaNs[1], 1.0);
  const gp_Ax2 aFrame(aP, aN);
  std::stringstream aText;
  aText << std::showpos << std::setprecision(17);
  aFrame.DumpJson(aText);
  out.text(aText.str());
  emit(out, aFrame);
}

CMP_SIDE_END
