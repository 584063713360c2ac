// TKMath-lite: out-of-line members of gp_Lin2d (the line from its implicit equation, mirrors).
#include "gp_Lin2d.hxx"

#include "gp.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

gp_Lin2d::gp_Lin2d(const Standard_Real theA, const Standard_Real theB, const Standard_Real theC)
{
  // The squared length of the normal (theA, theB); at or below gp::Resolution() there is no line (a NaN
  // passes and propagates). Nothing guards against overflow: the reference does not either.
  const Standard_Real aNormSq = theA * theA + theB * theB;
  if (aNormSq <= gp::Resolution())
  {
    throw Standard_ConstructionError(" ");
  }
  // The foot of the normal from the origin: -C / |n|^2 times the normal, each product divided once.
  const gp_Pnt2d aFoot(((-theA) * theC) / aNormSq, ((-theB) * theC) / aNormSq);
  pos = gp_Ax2d(aFoot, gp_Dir2d(-theB, theA));
}

void gp_Lin2d::Mirror(const gp_Pnt2d& theP) { pos.Mirror(theP); }

gp_Lin2d gp_Lin2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Lin2d aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Lin2d::Mirror(const gp_Ax2d& theA) { pos.Mirror(theA); }

gp_Lin2d gp_Lin2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Lin2d aCopy = *this;
  aCopy.pos.Mirror(theA);
  return aCopy;
}

TKMATHLITE_NS_END
