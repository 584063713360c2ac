// TKMath-lite: the out-of-line member of gp_XY.

#include "gp_XY.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! False only when |theA - theB| is certainly above theTolerance (a NaN difference passes).
bool withinTolerance(const Standard_Real theA, const Standard_Real theB, const Standard_Real theTolerance)
{
  Standard_Real aGap = theA - theB;
  if (aGap < 0)
  {
    aGap = -aGap;
  }
  return !(aGap > theTolerance);
}
} // namespace

Standard_Boolean gp_XY::IsEqual(const gp_XY& theOther, const Standard_Real theTolerance) const
{
  return withinTolerance(x, theOther.x, theTolerance) && withinTolerance(y, theOther.y, theTolerance);
}

TKMATHLITE_NS_END
