// TKMath-lite comparison cases: NCollection_Lerp against OCCT 7.6.3, every public member of the template, for
// double, float, gp_XYZ and gp_Vec values (gp_TrsfNLerp, the gp_Trsf specialisation, has its own file).
#include "harness/Compare_BuildNCollection.hxx"

#include <cfloat>
#include <cmath>

#include <NCollection_Lerp.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

CMP_SIDE_BEGIN

//! Interpolation parameters: 0 and 1 exactly, inside, just outside, far outside [0, 1], NaN and infinities.
CMP_BUILDER static double lerpT(cmp::In& in)
{
  static const double kParams[] = {0.0, 1.0, -0.0, 0.5, 1.0 + DBL_EPSILON, -DBL_EPSILON, 2.0, -1.0, 1e300};
  switch (in.pick(4))
  {
  case 0:
    return kParams[in.pick(static_cast<int>(sizeof(kParams) / sizeof(kParams[0])))];
  case 1:
    return in.real();
  default:
    return in.unitInterval();
  }
}

CMP_BUILDER static void lerpValue(cmp::In& in, double& theValue) { theValue = in.real(); }
CMP_BUILDER static void lerpValue(cmp::In& in, float& theValue) { theValue = static_cast<float>(in.real()); }
CMP_BUILDER static void lerpValue(cmp::In& in, gp_XYZ& theValue) { theValue = xyz(in); }
CMP_BUILDER static void lerpValue(cmp::In& in, gp_Vec& theValue) { theValue = vec(in); }
static void emitValue(cmp::Out& out, double theValue) { out.put(theValue); }
static void emitValue(cmp::Out& out, float theValue) { out.put(static_cast<double>(theValue)); }
static void emitValue(cmp::Out& out, const gp_XYZ& theValue) { emit(out, theValue); }
static void emitValue(cmp::Out& out, const gp_Vec& theValue) { emit(out, theValue); }

//! One case body per value type: theBody(in, out, a value of the type) decides what to call.
#define CMP_LERP_CASES(theMember, theBody)                                                                             \
  CMP_CASE_COUNTED(NCollection_Lerp, theMember, double, 600) { theBody<double>(in, out); }                             \
  CMP_CASE_COUNTED(NCollection_Lerp, theMember, float, 600) { theBody<float>(in, out); }                               \
  CMP_CASE_COUNTED(NCollection_Lerp, theMember, gp_XYZ, 600) { theBody<gp_XYZ>(in, out); }                             \
  CMP_CASE_COUNTED(NCollection_Lerp, theMember, gp_Vec, 600) { theBody<gp_Vec>(in, out); }

template <typename T> static void staticInterpolate(cmp::In& in, cmp::Out& out)
{
  T aStart, anEnd;
  lerpValue(in, aStart);
  if (in.pick(5) == 0)
  {
    anEnd = aStart;
  }
  else
  {
    lerpValue(in, anEnd);
  }
  emitValue(out, NCollection_Lerp<T>::Interpolate(aStart, anEnd, lerpT(in)));
}

template <typename T> static void defaultLerp(cmp::In& in, cmp::Out& out)
{
  const NCollection_Lerp<T> aLerp;
  T aResult;
  lerpValue(in, aResult);
  aLerp.Interpolate(lerpT(in), aResult);
  emitValue(out, aResult);
}

template <typename T> static void constructedLerp(cmp::In& in, cmp::Out& out)
{
  T aStart, anEnd;
  lerpValue(in, aStart);
  lerpValue(in, anEnd);
  const NCollection_Lerp<T> aLerp(aStart, anEnd);
  for (int i = 0; i < 2; ++i)
  {
    T aResult;
    aLerp.Interpolate(lerpT(in), aResult);
    emitValue(out, aResult);
  }
}

template <typename T> static void initLerp(cmp::In& in, cmp::Out& out)
{
  T aStart, anEnd;
  lerpValue(in, aStart);
  lerpValue(in, anEnd);
  NCollection_Lerp<T> aLerp(anEnd, aStart);
  aLerp.Init(aStart, anEnd);
  T aResult;
  aLerp.Interpolate(lerpT(in), aResult);
  emitValue(out, aResult);
}

template <typename T> static void memberInterpolate(cmp::In& in, cmp::Out& out)
{
  T aStart, anEnd;
  lerpValue(in, aStart);
  lerpValue(in, anEnd);
  const NCollection_Lerp<T> aLerp(aStart, anEnd);
  T aResult;
  lerpValue(in, aResult);
  aLerp.Interpolate(lerpT(in), aResult);
  emitValue(out, aResult);
}

CMP_LERP_CASES("Interpolate(T, T, double)", staticInterpolate)
CMP_LERP_CASES("NCollection_Lerp()", defaultLerp)
CMP_LERP_CASES("NCollection_Lerp(T, T)", constructedLerp)
CMP_LERP_CASES("Init(T, T)", initLerp)
CMP_LERP_CASES("Interpolate(double, T) const", memberInterpolate)

CMP_SIDE_END
