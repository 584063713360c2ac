// TKMath-lite: out-of-line members of gp_Sphere (mirrors, implicit equation).
#include "gp_Sphere.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

void gp_Sphere::Coefficients(Standard_Real& theA1, Standard_Real& theA2, Standard_Real& theA3, Standard_Real& theB1,
                             Standard_Real& theB2, Standard_Real& theB3, Standard_Real& theC1, Standard_Real& theC2,
                             Standard_Real& theC3, Standard_Real& theD) const
{
  // Local coordinates x', y', z' (the three rows of T); the surface is x'^2 + y'^2 + z'^2 = r^2,
  // expanded in the absolute coordinates.
  gp_Trsf aToLocal;
  aToLocal.SetTransformation(pos);
  const Standard_Real aT11 = aToLocal.Value(1, 1), aT12 = aToLocal.Value(1, 2), aT13 = aToLocal.Value(1, 3),
                      aT14 = aToLocal.Value(1, 4);
  const Standard_Real aT21 = aToLocal.Value(2, 1), aT22 = aToLocal.Value(2, 2), aT23 = aToLocal.Value(2, 3),
                      aT24 = aToLocal.Value(2, 4);
  const Standard_Real aT31 = aToLocal.Value(3, 1), aT32 = aToLocal.Value(3, 2), aT33 = aToLocal.Value(3, 3),
                      aT34 = aToLocal.Value(3, 4);
  theA1 = aT11 * aT11 + aT21 * aT21 + aT31 * aT31;
  theA2 = aT12 * aT12 + aT22 * aT22 + aT32 * aT32;
  theA3 = aT13 * aT13 + aT23 * aT23 + aT33 * aT33;
  theB1 = aT11 * aT12 + aT21 * aT22 + aT31 * aT32;
  theB2 = aT11 * aT13 + aT21 * aT23 + aT31 * aT33;
  theB3 = aT12 * aT13 + aT22 * aT23 + aT32 * aT33;
  theC1 = aT11 * aT14 + aT21 * aT24 + aT31 * aT34;
  theC2 = aT12 * aT14 + aT22 * aT24 + aT32 * aT34;
  theC3 = aT13 * aT14 + aT23 * aT24 + aT33 * aT34;
  theD = aT14 * aT14 + aT24 * aT24 + aT34 * aT34 - radius * radius;
}

void gp_Sphere::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Sphere gp_Sphere::Mirrored(const gp_Pnt& theP) const
{
  gp_Sphere aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Sphere::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Sphere gp_Sphere::Mirrored(const gp_Ax1& theA1) const
{
  gp_Sphere aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Sphere::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Sphere gp_Sphere::Mirrored(const gp_Ax2& theA2) const
{
  gp_Sphere aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
