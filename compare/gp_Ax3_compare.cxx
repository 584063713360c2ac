// TKMath-lite comparison cases: gp_Ax3 against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_Frames.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! A frame of either handedness, sometimes with only X or Y reversed.
CMP_BUILDER static gp_Ax3 frame(cmp::In& in)
{
  gp_Ax3 aF = ax3(in);
  switch (in.pick(6))
  {
  case 0:
    aF.XReverse();
    break;
  case 1:
    aF.YReverse();
    break;
  default:
    break;
  }
  return aF;
}

CMP_CASE(gp_Ax3, "gp_Ax3()", random)
{
  (void)in;
  emit(out, gp_Ax3());
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Ax2)", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, gp_Ax3(aF));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  const gp_Dir aX = in.pick(4) == 0 ? nearDir(in, aN) : dir(in);
  emit(out, gp_Ax3(aP, aN, aX));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  emit(out, gp_Ax3(aP, aN));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir)", branches)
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
  emit(out, gp_Ax3(gp_Pnt(1., 2., 3.), aN));
}

CMP_CASE(gp_Ax3, "XReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.XReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "YReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.YReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "ZReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.ZReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetAxis(gp_Ax1)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  aF.SetAxis(gp_Ax1(aP, branchDir(in, aF)));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetLocation(gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetLocation(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetXDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetXDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetYDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetYDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Angle(gp_Ax3) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax3 aG = frame(in);
  out.put(aF.Angle(aG));
}

CMP_CASE(gp_Ax3, "Axis() const", random) { emit(out, frame(in).Axis()); }

CMP_CASE(gp_Ax3, "Ax2() const", random) { emit(out, frame(in).Ax2()); }

CMP_CASE(gp_Ax3, "Direction() const", random) { emit(out, frame(in).Direction()); }

CMP_CASE(gp_Ax3, "Location() const", random) { emit(out, frame(in).Location()); }

CMP_CASE(gp_Ax3, "XDirection() const", random) { emit(out, frame(in).XDirection()); }

CMP_CASE(gp_Ax3, "YDirection() const", random) { emit(out, frame(in).YDirection()); }

CMP_CASE(gp_Ax3, "Direct() const", random) { out.put(frame(in).Direct()); }

CMP_CASE(gp_Ax3, "IsCoplanar(gp_Ax3, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax3 aG = in.pick(2) == 0 ? gp_Ax3(pointNearPlane(in, aF), nearDir(in, aF.Direction())) : frame(in);
  const double aLin = cmp::tolerance(in);
  const double anAng = cmp::tolerance(in);
  out.put(aF.IsCoplanar(aG, aLin, anAng));
}

CMP_CASE(gp_Ax3, "IsCoplanar(gp_Ax1, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax1 anA = in.pick(2) == 0 ? gp_Ax1(pointNearPlane(in, aF), nearDir(in, aF.XDirection())) : ax1(in);
  const double aLin = cmp::tolerance(in);
  const double anAng = cmp::tolerance(in);
  out.put(aF.IsCoplanar(anA, aLin, anAng));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirror(gp_Pnt)", self)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(aF.Location());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Pnt) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(pnt(in)));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax1)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(ax1(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax1)", self)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(aF.Axis());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Ax1) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(ax1(in)));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax2)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(ax2(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Ax2) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(ax2(in)));
}

CMP_CASE(gp_Ax3, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Ax1 anAxis = ax1(in);
  aF.Rotate(anAxis, in.angle());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aF.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Ax3, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  aF.Scale(aP, in.real());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  emit(out, aF.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax3, "Transform(gp_Trsf)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Transform(trsf(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Transformed(gp_Trsf) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Transformed(trsf(in)));
}

CMP_CASE(gp_Ax3, "Translate(gp_Vec)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Translate(vec(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Translated(gp_Vec) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Translated(vec(in)));
}

CMP_CASE(gp_Ax3, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  aF.Translate(aP1, aP2);
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, aF.Translated(aP1, aP2));
}

CMP_CASE(gp_Ax3, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  const gp_Ax3 aF = frame(in);
  dumpIntoStreams(in, out, aF);
}

CMP_CASE(gp_Ax3, "InitFromJson(Standard_SStream, Standard_Integer)", texts)
{
  static const char* const kFields[] = {"Location", "Direction", "XDirection", "YDirection"};
  readFromText(in, out, frame(in), kFields, 4);
}

CMP_CASE(gp_Ax3, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip) { roundTrip(in, out, frame(in)); }

// Family `sequence`: a gp_Ax3 through up to cmp::kMaxSequenceSteps transformations, mirrors and direction setters
// picked by the draws, the frame emitted after every step, so that a difference that only shows after a chain (a form
// left stale, a scale carried wrongly, a drift a later step amplifies) is caught at the step that made it.
CMP_CASE_N(gp_Ax3, "Transform(gp_Trsf)", sequence, 1500)
{
  gp_Ax3 aFrame = ax3(in);
  const int aSteps = 1 + in.pick(cmp::kMaxSequenceSteps);
  for (int aStep = 0; aStep < aSteps; ++aStep)
  {
    const int anOp = in.pick(12);
    out.put(anOp);
    switch (anOp)
    {
    case 0:
      aFrame.Transform(trsf(in));
      break;
    case 1:
    {
      const gp_Ax1 anAxis = ax1(in);
      aFrame.Rotate(anAxis, in.angle());
      break;
    }
    case 2:
      aFrame.Translate(vec(in));
      break;
    case 3:
    {
      const gp_Pnt aP = pnt(in);
      aFrame.Scale(aP, in.real());
      break;
    }
    case 4:
      aFrame.Mirror(pnt(in));
      break;
    case 5:
      aFrame.Mirror(ax1(in));
      break;
    case 6:
      aFrame.Mirror(ax2(in));
      break;
    case 7:
      aFrame.SetDirection(dir(in));
      break;
    case 8:
      aFrame.SetXDirection(dir(in));
      break;
    case 9:
      aFrame.SetYDirection(dir(in));
      break;
    case 10:
      aFrame.XReverse();
      break;
    default:
      aFrame.ZReverse();
      break;
    }
    emit(out, aFrame);
  }
}

CMP_SIDE_END
