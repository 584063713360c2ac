// TKMath-lite comparison cases: gp_TrsfNLerp (NCollection_Lerp<gp_Trsf>) against OCCT 7.6.3, every public member:
// ends of every form, parameters 0 and 1 exactly and within Precision::Confusion() of them, inside and outside
// [0, 1], NaN and infinities, scales interpolating through 0 (SetScaleFactor then throws).
#include "harness/Compare_Build.hxx"

#include <cfloat>
#include <limits>

#include <gp_Trsf.hxx>
#include <gp_TrsfNLerp.hxx>

CMP_SIDE_BEGIN

//! Parameters: the ends, a hair inside and outside the Confusion() window around them, its edge, inside,
//! outside, NaN and infinities, and the draws.
CMP_BUILDER static double trsfLerpT(cmp::In& in)
{
  static const double kParams[] = {0.0,
                                   1.0,
                                   -0.0,
                                   5e-8,
                                   -5e-8,
                                   1.0 - 5e-8,
                                   1.0 + 5e-8,
                                   1e-7,
                                   1.0 + 1e-7,
                                   0.5,
                                   0.25,
                                   2.0,
                                   -1.0,
                                   std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity()};
  switch (in.pick(3))
  {
  case 0:
    return kParams[in.pick(static_cast<int>(sizeof(kParams) / sizeof(kParams[0])))];
  case 1:
    return in.real();
  default:
    return in.unitInterval();
  }
}

//! An end: the builder's transformations of every form, sometimes a uniform scale (so that two ends of opposite
//! scales interpolate through 0).
CMP_BUILDER static gp_Trsf lerpEnd(cmp::In& in)
{
  if (in.pick(4) == 0)
  {
    gp_Trsf aScale;
    const gp_Pnt aCentre = pnt(in);
    aScale.SetScale(aCentre, in.flag() ? 1.0 : -1.0);
    return aScale;
  }
  return trsf(in);
}

CMP_CASE_N(NCollection_Lerp<gp_Trsf>, "NCollection_Lerp()", zero, 200)
{
  const gp_TrsfNLerp aLerp;
  gp_Trsf aResult = lerpEnd(in);
  aLerp.Interpolate(trsfLerpT(in), aResult);
  emit(out, aResult);
}

CMP_CASE(NCollection_Lerp<gp_Trsf>, "NCollection_Lerp(gp_Trsf, gp_Trsf)", random)
{
  const gp_Trsf aStart = lerpEnd(in);
  const gp_Trsf anEnd = in.pick(5) == 0 ? aStart : lerpEnd(in);
  const gp_TrsfNLerp aLerp(aStart, anEnd);
  gp_Trsf aResult;
  aLerp.Interpolate(trsfLerpT(in), aResult);
  emit(out, aResult);
}

CMP_CASE(NCollection_Lerp<gp_Trsf>, "Init(gp_Trsf, gp_Trsf)", random)
{
  const gp_Trsf aStart = lerpEnd(in);
  const gp_Trsf anEnd = lerpEnd(in);
  gp_TrsfNLerp aLerp(anEnd, aStart);
  aLerp.Init(aStart, anEnd);
  gp_Trsf aResult;
  aLerp.Interpolate(trsfLerpT(in), aResult);
  emit(out, aResult);
}

CMP_CASE(NCollection_Lerp<gp_Trsf>, "Interpolate(double, gp_Trsf) const", random)
{
  const gp_Trsf aStart = lerpEnd(in);
  const gp_Trsf anEnd = lerpEnd(in);
  const gp_TrsfNLerp aLerp(aStart, anEnd);
  gp_Trsf aResult = lerpEnd(in);
  try
  {
    aLerp.Interpolate(trsfLerpT(in), aResult);
  }
  catch (...)
  {
    emit(out, aResult); // the rotation and translation already set
    throw;
  }
  emit(out, aResult);
  // a second parameter on the same tool
  aLerp.Interpolate(trsfLerpT(in), aResult);
  emit(out, aResult);
}

CMP_SIDE_END
