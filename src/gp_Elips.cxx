// TKMath-lite: out-of-line members of gp_Elips (mirrors).
#include "gp_Elips.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

void gp_Elips::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Elips gp_Elips::Mirrored(const gp_Pnt& theP) const
{
  gp_Elips aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Elips::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Elips gp_Elips::Mirrored(const gp_Ax1& theA1) const
{
  gp_Elips aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Elips::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Elips gp_Elips::Mirrored(const gp_Ax2& theA2) const
{
  gp_Elips aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
