// TKMath-lite: the out-of-line member of gp_XY.

#include "gp_XY.hxx"

#include <cmath>

TKMATHLITE_NS_BEGIN

namespace
{
//! False only when |theA - theB| is certainly above theTolerance (a NaN difference passes); as gp_XYZ's.
bool withinTolerance(const Standard_Real theA, const Standard_Real theB, const Standard_Real theTolerance)
{
  return !(std::fabs(theA - theB) > theTolerance);
}
} // namespace

Standard_Boolean gp_XY::IsEqual(const gp_XY& theOther, const Standard_Real theTolerance) const
{
  return withinTolerance(x, theOther.x, theTolerance) && withinTolerance(y, theOther.y, theTolerance);
}

TKMATHLITE_NS_END
