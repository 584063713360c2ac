// TKMath-lite: out-of-line members of gp_Cone (mirrors, implicit equation).
#include "gp_Cone.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

void gp_Cone::Coefficients(Standard_Real& theA1, Standard_Real& theA2, Standard_Real& theA3, Standard_Real& theB1,
                           Standard_Real& theB2, Standard_Real& theB3, Standard_Real& theC1, Standard_Real& theC2,
                           Standard_Real& theC3, Standard_Real& theD) const
{
  // Local coordinates x', y' (rows 1 and 2 of T) and z' scaled by tan(semi-angle) (row 3 times k); the
  // surface is x'^2 + y'^2 = (r + k z')^2, expanded in the absolute coordinates.
  gp_Trsf aToLocal;
  aToLocal.SetTransformation(pos);
  const Standard_Real aSlope = Tan(semiAngle);
  const Standard_Real aT11 = aToLocal.Value(1, 1), aT12 = aToLocal.Value(1, 2), aT13 = aToLocal.Value(1, 3),
                      aT14 = aToLocal.Value(1, 4);
  const Standard_Real aT21 = aToLocal.Value(2, 1), aT22 = aToLocal.Value(2, 2), aT23 = aToLocal.Value(2, 3),
                      aT24 = aToLocal.Value(2, 4);
  const Standard_Real aU1 = aToLocal.Value(3, 1) * aSlope, aU2 = aToLocal.Value(3, 2) * aSlope,
                      aU3 = aToLocal.Value(3, 3) * aSlope, aU4 = aToLocal.Value(3, 4) * aSlope;
  theA1 = aT11 * aT11 + aT21 * aT21 - aU1 * aU1;
  theA2 = aT12 * aT12 + aT22 * aT22 - aU2 * aU2;
  theA3 = aT13 * aT13 + aT23 * aT23 - aU3 * aU3;
  theB1 = aT11 * aT12 + aT21 * aT22 - aU1 * aU2;
  theB2 = aT11 * aT13 + aT21 * aT23 - aU1 * aU3;
  theB3 = aT12 * aT13 + aT22 * aT23 - aU2 * aU3;
  theC1 = aT11 * aT14 + aT21 * aT24 - aU1 * (radius + aU4);
  theC2 = aT12 * aT14 + aT22 * aT24 - aU2 * (radius + aU4);
  theC3 = aT13 * aT14 + aT23 * aT24 - aU3 * (radius + aU4);
  theD = aT14 * aT14 + aT24 * aT24 - radius * radius - aU4 * aU4 - 2.0 * radius * aU4;
}

void gp_Cone::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Cone gp_Cone::Mirrored(const gp_Pnt& theP) const
{
  gp_Cone aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Cone::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Cone gp_Cone::Mirrored(const gp_Ax1& theA1) const
{
  gp_Cone aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Cone::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Cone gp_Cone::Mirrored(const gp_Ax2& theA2) const
{
  gp_Cone aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
