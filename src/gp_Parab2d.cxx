// TKMath-lite: out-of-line members of gp_Parab2d (the parabola from its directrix and focus, the implicit
// equation, mirrors).
#include "gp_Parab2d.hxx"

#include "gp_Ax22d.hxx"
#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec2d.hxx"
#include "gp_XY.hxx"

TKMATHLITE_NS_BEGIN

gp_Parab2d::gp_Parab2d(const gp_Ax2d& theDirectrix, const gp_Pnt2d& theFocus, const Standard_Boolean theSense)
{
  const gp_Pnt2d& aLoc = theDirectrix.Location();
  const gp_Dir2d& aDir = theDirectrix.Direction();
  // The foot of the focus on the directrix, and the apex halfway between the two.
  const Standard_Real anAlong = gp_Vec2d(aLoc, theFocus).Dot(gp_Vec2d(aDir));
  const gp_XY aFoot = aLoc.XY() + aDir.XY() * anAlong;
  const gp_XY anApex = (aFoot + theFocus.XY()) * 0.5;
  focalLength = 0.5 * gp_Pnt2d(aFoot).Distance(theFocus);
  // X points from the foot to the focus; for a focus on the directrix (or a NaN distance) the directrix
  // turned a quarter clockwise (counter-clockwise when theSense is false) stands in.
  const gp_Dir2d anX = focalLength > 0.0 ? gp_Dir2d(theFocus.XY() - aFoot)
                                         : theDirectrix.Rotated(aLoc, theSense ? -M_PI_2 : M_PI_2).Direction();
  pos = gp_Ax22d(gp_Pnt2d(anApex), anX, aDir);
}

void gp_Parab2d::Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC, Standard_Real& theD,
                              Standard_Real& theE, Standard_Real& theF) const
{
  // In the frame of the mirror axis, u = t11 x + t12 y + t13 and v = t21 x + t22 y + t23: v^2 - 2 p u = 0.
  const Standard_Real aParam = 2.0 * focalLength;
  gp_Trsf2d aToLocal;
  aToLocal.SetTransformation(pos.XAxis());
  const Standard_Real t11 = aToLocal.Value(1, 1);
  const Standard_Real t12 = aToLocal.Value(1, 2);
  const Standard_Real t13 = aToLocal.Value(1, 3);
  const Standard_Real t21 = aToLocal.Value(2, 1);
  const Standard_Real t22 = aToLocal.Value(2, 2);
  const Standard_Real t23 = aToLocal.Value(2, 3);
  theA = t21 * t21;
  theB = t22 * t22;
  theC = t21 * t22;
  theD = t21 * t23 - aParam * t11;
  theE = t22 * t23 - aParam * t12;
  theF = t23 * t23 - (2.0 * aParam) * t13;
}

void gp_Parab2d::Mirror(const gp_Pnt2d& theP) { pos.Mirror(theP); }

gp_Parab2d gp_Parab2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Parab2d aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Parab2d::Mirror(const gp_Ax2d& theA) { pos.Mirror(theA); }

gp_Parab2d gp_Parab2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Parab2d aCopy = *this;
  aCopy.pos.Mirror(theA);
  return aCopy;
}

TKMATHLITE_NS_END
