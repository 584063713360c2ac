// TKMath-lite comparison suite: draws related to a given axis or frame, for the gp_Ax1/2/3 cases.
//
// Tolerances for the IsCoaxial / IsCoplanar / IsParallel family, directions a hair away from a given one
// and points a hair off a frame's plane, so that every threshold of those tests is met from both sides.
#ifndef TKMathLite_Compare_Frames_hxx
#define TKMathLite_Compare_Frames_hxx

#include "harness/Compare_Build.hxx"

#include <cmath>

namespace cmp
{

//! A tolerance: zero, the library's usual ones, a draw of the family, a NaN or an infinity.
CMP_BUILDER inline double tolerance(In& in)
{
  switch (in.pick(9))
  {
  case 0:
    return 0.0;
  case 1:
    return 1e-12;
  case 2:
    return 1e-7;
  case 3:
    return 1e-3;
  case 4:
    return in.real();
  case 5:
    return std::fabs(in.ordinary());
  case 6:
    return in.pick(2) == 0 ? std::nan("") : HUGE_VAL;
  default:
    return 0.5 * std::fabs(in.ordinary());
  }
}

} // namespace cmp

namespace CMP_SIDE_NS
{

//! theBase itself, reversed, or moved by a hair (inside or outside the 1e-12 angular threshold).
CMP_BUILDER inline gp_Dir nearDir(cmp::In& in, const gp_Dir& theBase)
{
  double aX = theBase.X(), aY = theBase.Y(), aZ = theBase.Z();
  if (in.flag())
  {
    aX = -aX;
    aY = -aY;
    aZ = -aZ;
  }
  static const double kHairs[] = {0.0, 0.0, 1e-7, -1e-7, 1e-5, 2e-6, 1e-16};
  const double aHair = kHairs[in.pick(7)];
  switch (in.pick(3))
  {
  case 0:
    aX += aHair;
    break;
  case 1:
    aY += aHair;
    break;
  default:
    aZ += aHair;
    break;
  }
  return gp_Dir(aX, aY, aZ);
}

//! A direction for the setters of a gp_Ax2 or gp_Ax3: near the frame's X, Y or main direction
//! (every branch of the setters), or a draw.
template <class Frame> CMP_BUILDER gp_Dir branchDir(cmp::In& in, const Frame& theFrame)
{
  switch (in.pick(5))
  {
  case 0:
    return nearDir(in, theFrame.XDirection());
  case 1:
    return nearDir(in, theFrame.YDirection());
  case 2:
    return nearDir(in, theFrame.Direction());
  default:
    return dir(in);
  }
}

//! A point on the plane of a gp_Ax2 or gp_Ax3 (or by a hair off it), for IsCoplanar.
template <class Frame> CMP_BUILDER gp_Pnt pointNearPlane(cmp::In& in, const Frame& theFrame)
{
  const gp_Pnt& aP = theFrame.Location();
  const gp_Dir& aX = theFrame.XDirection();
  const gp_Dir& aY = theFrame.YDirection();
  const gp_Dir& aN = theFrame.Direction();
  const double aU = in.ordinary(), aV = in.ordinary();
  static const double kOff[] = {0.0, 0.0, 1e-9, -1e-7, 1e-3};
  const double anOff = kOff[in.pick(5)];
  return gp_Pnt(aP.X() + aU * aX.X() + aV * aY.X() + anOff * aN.X(),
                aP.Y() + aU * aX.Y() + aV * aY.Y() + anOff * aN.Y(),
                aP.Z() + aU * aX.Z() + aV * aY.Z() + anOff * aN.Z());
}

} // namespace CMP_SIDE_NS

#endif
