// TKMath-lite: out-of-line members of gp_Cylinder (mirrors, implicit equation).
#include "gp_Cylinder.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

void gp_Cylinder::Coefficients(Standard_Real& theA1, Standard_Real& theA2, Standard_Real& theA3, Standard_Real& theB1,
                               Standard_Real& theB2, Standard_Real& theB3, Standard_Real& theC1, Standard_Real& theC2,
                               Standard_Real& theC3, Standard_Real& theD) const
{
  // Local coordinates x' = row 1 of T applied to (x, y, z, 1), y' = row 2; the surface is
  // x'^2 + y'^2 = r^2, expanded in the absolute coordinates.
  gp_Trsf aToLocal;
  aToLocal.SetTransformation(pos);
  const Standard_Real aT11 = aToLocal.Value(1, 1), aT12 = aToLocal.Value(1, 2), aT13 = aToLocal.Value(1, 3),
                      aT14 = aToLocal.Value(1, 4);
  const Standard_Real aT21 = aToLocal.Value(2, 1), aT22 = aToLocal.Value(2, 2), aT23 = aToLocal.Value(2, 3),
                      aT24 = aToLocal.Value(2, 4);
  theA1 = aT11 * aT11 + aT21 * aT21;
  theA2 = aT12 * aT12 + aT22 * aT22;
  theA3 = aT13 * aT13 + aT23 * aT23;
  theB1 = aT11 * aT12 + aT21 * aT22;
  theB2 = aT11 * aT13 + aT21 * aT23;
  theB3 = aT12 * aT13 + aT22 * aT23;
  theC1 = aT11 * aT14 + aT21 * aT24;
  theC2 = aT12 * aT14 + aT22 * aT24;
  theC3 = aT13 * aT14 + aT23 * aT24;
  theD = aT14 * aT14 + aT24 * aT24 - radius * radius;
}

void gp_Cylinder::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Cylinder gp_Cylinder::Mirrored(const gp_Pnt& theP) const
{
  gp_Cylinder aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Cylinder::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Cylinder gp_Cylinder::Mirrored(const gp_Ax1& theA1) const
{
  gp_Cylinder aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Cylinder::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Cylinder gp_Cylinder::Mirrored(const gp_Ax2& theA2) const
{
  gp_Cylinder aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
