// TKMath-lite comparison: gp_QuaternionNLerp against OCCT 7.6.3, bit for bit and exception class.
#include "harness/Compare_Lerp.hxx"

#include <gp_Quaternion.hxx>
#include <gp_QuaternionNLerp.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_QuaternionNLerp, "Interpolate(gp_Quaternion, gp_Quaternion, Standard_Real)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  emit(out, gp_QuaternionNLerp::Interpolate(aStart, anEnd, lerpParam(in)));
}

CMP_CASE(gp_QuaternionNLerp, "gp_QuaternionNLerp()", random)
{
  // The default tool holds two identities: usable as it is, and again after Init.
  gp_QuaternionNLerp aTool;
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  aTool.Init(aStart, anEnd);
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "gp_QuaternionNLerp(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  const gp_QuaternionNLerp aTool(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "Init(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool(gp_Quaternion(), gp_Quaternion(1.0, 0.0, 0.0, 0.0));
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", random)
{
  // Ends taken as given, unit or not.
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool;
  aTool.InitFromUnit(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", unit)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionNLerp aTool;
  aTool.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionNLerp, "Interpolate(Standard_Real, gp_Quaternion) const", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  const gp_QuaternionNLerp aTool(aStart, anEnd);
  gp_Quaternion aResult = lerpQuat(in);
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_SIDE_END
