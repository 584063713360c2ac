// TKMath-lite: out-of-line members of gp_Lin (distance between lines, mirrors).
#include "gp_Lin.hxx"

#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"

TKMATHLITE_NS_BEGIN

Standard_Real gp_Lin::Distance(const gp_Lin& theOther) const
{
  // Directions this close to equal or opposite (gp::Resolution(), i.e. next to exact) count as parallel:
  // every point of one line is then as far from the other.
  const Standard_Real anAngle = pos.Direction().Angle(theOther.pos.Direction());
  if (anAngle <= gp::Resolution() || M_PI - anAngle <= gp::Resolution())
  {
    return theOther.Distance(pos.Location());
  }
  // Otherwise the offset between the two origins, projected on the common normal. The normal is bound by
  // reference: g++ then keeps it in registers, where a named copy made it go through the stack.
  const gp_Dir& aNormal = pos.Direction().Crossed(theOther.pos.Direction());
  const gp_Vec anOffset(pos.Location(), theOther.pos.Location());
  const Standard_Real aProjection =
      anOffset.X() * aNormal.X() + anOffset.Y() * aNormal.Y() + anOffset.Z() * aNormal.Z();
  return aProjection < 0 ? -aProjection : aProjection;
}

void gp_Lin::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Lin gp_Lin::Mirrored(const gp_Pnt& theP) const
{
  gp_Lin aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Lin::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Lin gp_Lin::Mirrored(const gp_Ax1& theA1) const
{
  gp_Lin aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Lin::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Lin gp_Lin::Mirrored(const gp_Ax2& theA2) const
{
  gp_Lin aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
