// TKMath-lite: internal helper of gp_Vec2d and gp_Dir2d (not installed, not public API): the signed plane
// angle from its cosine and sine.
#ifndef TKMathLite_TKMathLite_Angle2d_hxx
#define TKMathLite_TKMathLite_Angle2d_hxx

#include "Standard_Macro.hxx"
#include "Standard_TypeDef.hxx"

#include <cmath>

TKMATHLITE_NS_BEGIN

namespace TKMathLite_Angle2d
{
//! Below this |cosine|, the angle is taken from acos (accurate there), above it from asin of the sine. The
//! reference's constant: a 14-digit decimal near sqrt(1/2), not sqrt(1/2) itself.
const Standard_Real kCosineLimit = 0.70710678118655;

//! The signed angle in [-pi, pi] whose cosine and sine are theCos and theSin (not necessarily on the unit
//! circle): acos(theCos) signed by theSin strictly inside (-kCosineLimit, kCosineLimit), else asin(theSin)
//! folded into the half plane of theCos. A NaN cosine takes the second group, which ends in -pi - asin.
inline Standard_Real AngleOf(const Standard_Real theCos, const Standard_Real theSin)
{
  if (theCos > -kCosineLimit && theCos < kCosineLimit)
  {
    return theSin > 0.0 ? std::acos(theCos) : -std::acos(theCos);
  }
  if (theCos > 0.0)
  {
    return std::asin(theSin);
  }
  if (theSin > 0.0)
  {
    return M_PI - std::asin(theSin);
  }
  return -M_PI - std::asin(theSin);
}
} // namespace TKMathLite_Angle2d

TKMATHLITE_NS_END

#endif
