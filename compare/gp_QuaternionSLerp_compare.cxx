// TKMath-lite comparison: gp_QuaternionSLerp against OCCT 7.6.3, bit for bit and exception class.
#include "harness/Compare_Build.hxx"

#include <gp_Quaternion.hxx>
#include <gp_QuaternionSLerp.hxx>

CMP_SIDE_BEGIN

namespace
{

//! A builder quaternion or four raw draws.
gp_Quaternion slerpQuat(cmp::In& in)
{
  if (in.flag())
  {
    return quat(in);
  }
  const double aX = in.real(), aY = in.real(), aZ = in.real(), aW = in.real();
  return gp_Quaternion(aX, aY, aZ, aW);
}

//! Interpolation parameters: mostly in [0, 1] with its ends, sometimes any draw.
double slerpParam(cmp::In& in)
{
  switch (in.pick(5))
  {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return in.real();
    default: return in.unitInterval();
  }
}

//! Two ends: independent, close to each other (the capped cosine), or nearly opposite (negated end).
void slerpEnds(cmp::In& in, gp_Quaternion& theStart, gp_Quaternion& theEnd)
{
  theStart = slerpQuat(in);
  switch (in.pick(4))
  {
    case 0: theEnd = theStart; break;
    case 1: {
      const double aHair = (in.flag() ? 1e-3 : 1e-9) * (in.flag() ? 1.0 : -1.0);
      theEnd = gp_Quaternion(theStart.X() + aHair, theStart.Y(), theStart.Z() - aHair, theStart.W());
      if (in.flag())
      {
        theEnd = -theEnd;
      }
      break;
    }
    default: theEnd = slerpQuat(in); break;
  }
}

} // namespace

CMP_CASE(gp_QuaternionSLerp, "Interpolate(gp_Quaternion, gp_Quaternion, Standard_Real)", random)
{
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  emit(out, gp_QuaternionSLerp::Interpolate(aStart, anEnd, slerpParam(in)));
}

CMP_CASE(gp_QuaternionSLerp, "gp_QuaternionSLerp()", random)
{
  // The default tool has no ends; it is only usable after Init.
  gp_QuaternionSLerp aTool;
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "gp_QuaternionSLerp(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  const gp_QuaternionSLerp aTool(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "Init(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool(gp_Quaternion(), gp_Quaternion(1.0, 0.0, 0.0, 0.0));
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", random)
{
  // Ends taken as given, unit or not.
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool;
  aTool.InitFromUnit(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", unit)
{
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool;
  aTool.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  gp_Quaternion aResult;
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "Interpolate(Standard_Real, gp_Quaternion) const", random)
{
  gp_Quaternion aStart, anEnd;
  slerpEnds(in, aStart, anEnd);
  const gp_QuaternionSLerp aTool(aStart, anEnd);
  gp_Quaternion aResult = slerpQuat(in);
  aTool.Interpolate(slerpParam(in), aResult);
  emit(out, aResult);
}

CMP_SIDE_END
