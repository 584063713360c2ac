// TKMath-lite comparison suite: the inputs of the two quaternion interpolators (gp_QuaternionSLerp and
// gp_QuaternionNLerp), drawn alike for both so that their cases read the same inputs.
#ifndef TKMathLite_Compare_Lerp_hxx
#define TKMathLite_Compare_Lerp_hxx

#include "harness/Compare_Build.hxx"

namespace CMP_SIDE_NS
{

//! A builder quaternion or four raw draws.
CMP_BUILDER inline gp_Quaternion lerpQuat(cmp::In& in)
{
  if (in.flag())
  {
    return quat(in);
  }
  const double aX = in.real(), aY = in.real(), aZ = in.real(), aW = in.real();
  return gp_Quaternion(aX, aY, aZ, aW);
}

//! Interpolation parameters: mostly in [0, 1] with its ends, sometimes any draw.
CMP_BUILDER inline double lerpParam(cmp::In& in)
{
  switch (in.pick(5))
  {
  case 0:
    return 0.0;
  case 1:
    return 1.0;
  case 2:
    return in.real();
  default:
    return in.unitInterval();
  }
}

//! Two ends: independent, equal, close to each other (where SLerp caps the cosine), or nearly opposite
//! (the close end negated).
CMP_BUILDER inline void lerpEnds(cmp::In& in, gp_Quaternion& theStart, gp_Quaternion& theEnd)
{
  theStart = lerpQuat(in);
  switch (in.pick(4))
  {
  case 0:
    theEnd = theStart;
    break;
  case 1:
  {
    const double aHair = (in.flag() ? 1e-3 : 1e-9) * (in.flag() ? 1.0 : -1.0);
    theEnd = gp_Quaternion(theStart.X() + aHair, theStart.Y(), theStart.Z() - aHair, theStart.W());
    if (in.flag())
    {
      theEnd = -theEnd;
    }
    break;
  }
  default:
    theEnd = lerpQuat(in);
    break;
  }
}

} // namespace CMP_SIDE_NS

#endif
