// TKMath-lite: out-of-line members of gp_Circ2d (mirrors).
#include "gp_Circ2d.hxx"

#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"

TKMATHLITE_NS_BEGIN

void gp_Circ2d::Mirror(const gp_Pnt2d& theP) { pos.Mirror(theP); }

gp_Circ2d gp_Circ2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Circ2d aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Circ2d::Mirror(const gp_Ax2d& theA) { pos.Mirror(theA); }

gp_Circ2d gp_Circ2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Circ2d aCopy = *this;
  aCopy.pos.Mirror(theA);
  return aCopy;
}

TKMATHLITE_NS_END
