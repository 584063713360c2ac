// TKMath-lite comparison: gp_QuaternionNLerp against OCCT 7.6.3, bit for bit and exception class.
#include "harness/Compare_Build.hxx"

#include <gp_Quaternion.hxx>
#include <gp_QuaternionNLerp.hxx>

CMP_SIDE_BEGIN

namespace
{

//! A builder quaternion or four raw draws.
gp_Quaternion nlerpQuat(cmp::In& in)
{
  if (in.flag())
  {
    return quat(in);
  }
  const double aX = in.real(), aY = in.real(), aZ = in.real(), aW = in.real();
  return gp_Quaternion(aX, aY, aZ, aW);
}

//! Interpolation parameters: mostly in [0, 1] with its ends, sometimes any draw.
double nlerpParam(cmp::In& in)
{
  switch (in.pick(5))
  {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return in.real();
    default: return in.unitInterval();
  }
}

//! Two ends: independent, close to each other, or nearly opposite (negated end).
void nlerpEnds(cmp::In& in, gp_Quaternion& theStart, gp_Quaternion& theEnd)
{
  theStart = nlerpQuat(in);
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
    default: theEnd = nlerpQuat(in); break;
  }
}

} // namespace

CMP_CASE(gp_QuaternionNLerp, "Interpolate(gp_Quaternion, gp_Quaternion, Standard_Real)", random)
{
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  emit(out, gp_QuaternionNLerp::Interpolate(aStart, anEnd, nlerpParam(in)));
}

CMP_CASE(gp_QuaternionNLerp, "gp_QuaternionNLerp()", random)
{
  // The default tool holds two identities: usable as it is, and again after Init.
  gp_QuaternionNLerp aTool;
  gp_Quaternion aResult;
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  aTool.Init(aStart, anEnd);
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "gp_QuaternionNLerp(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  const gp_QuaternionNLerp aTool(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "Init(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool(gp_Quaternion(), gp_Quaternion(1.0, 0.0, 0.0, 0.0));
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", random)
{
  // Ends taken as given, unit or not.
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool;
  aTool.InitFromUnit(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", unit)
{
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool;
  aTool.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  gp_Quaternion aResult;
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "Interpolate(Standard_Real, gp_Quaternion) const", random)
{
  gp_Quaternion aStart, anEnd;
  nlerpEnds(in, aStart, anEnd);
  const gp_QuaternionNLerp aTool(aStart, anEnd);
  gp_Quaternion aResult = nlerpQuat(in);
  aTool.Interpolate(nlerpParam(in), aResult);
  emit(out, aResult);
}

CMP_SIDE_END
