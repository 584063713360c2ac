// TKMath-lite: out-of-line members of gp_Hypr (mirrors).
#include "gp_Hypr.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"

TKMATHLITE_NS_BEGIN

void gp_Hypr::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Hypr gp_Hypr::Mirrored(const gp_Pnt& theP) const
{
  gp_Hypr aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Hypr::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Hypr gp_Hypr::Mirrored(const gp_Ax1& theA1) const
{
  gp_Hypr aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Hypr::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Hypr gp_Hypr::Mirrored(const gp_Ax2& theA2) const
{
  gp_Hypr aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
