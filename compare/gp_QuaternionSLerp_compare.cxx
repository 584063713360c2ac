// TKMath-lite comparison: gp_QuaternionSLerp against OCCT 7.6.3, bit for bit and exception class.
#include "harness/Compare_Lerp.hxx"

#include <gp_Quaternion.hxx>
#include <gp_QuaternionSLerp.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_QuaternionSLerp, "Interpolate(gp_Quaternion, gp_Quaternion, Standard_Real)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  emit(out, gp_QuaternionSLerp::Interpolate(aStart, anEnd, lerpParam(in)));
}

CMP_CASE(gp_QuaternionSLerp, "gp_QuaternionSLerp()", random)
{
  // The default tool has no ends; it is only usable after Init.
  gp_QuaternionSLerp aTool;
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "gp_QuaternionSLerp(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  const gp_QuaternionSLerp aTool(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "Init(gp_Quaternion, gp_Quaternion)", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool(gp_Quaternion(), gp_Quaternion(1.0, 0.0, 0.0, 0.0));
  aTool.Init(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", random)
{
  // Ends taken as given, unit or not.
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool;
  aTool.InitFromUnit(aStart, anEnd);
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "InitFromUnit(gp_Quaternion, gp_Quaternion)", unit)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  gp_QuaternionSLerp aTool;
  aTool.InitFromUnit(aStart.Normalized(), anEnd.Normalized());
  gp_Quaternion aResult;
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_CASE(gp_QuaternionSLerp, "Interpolate(Standard_Real, gp_Quaternion) const", random)
{
  gp_Quaternion aStart, anEnd;
  lerpEnds(in, aStart, anEnd);
  const gp_QuaternionSLerp aTool(aStart, anEnd);
  gp_Quaternion aResult = lerpQuat(in);
  aTool.Interpolate(lerpParam(in), aResult);
  emit(out, aResult);
}

CMP_SIDE_END
