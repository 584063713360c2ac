// TKMath-lite: out-of-line members of gp_Torus (the quartic implicit equation, mirrors).
#include "gp_Torus.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! How many coefficients the quartic equation of a torus has (every monomial of degree 4 or less in
//! x, y, z).
const Standard_Integer kTorusCoefficients = 35;
} // namespace

void gp_Torus::Coefficients(TColStd_Array1OfReal& theCoef) const
{
  if (theCoef.Length() < kTorusCoefficients)
  {
    throw Standard_DimensionError("gp_Torus::Coefficients() - fewer than 35 places in the array");
  }
  // With local coordinates p' = T p (T the transformation to the frame), the torus is
  // (|p'|^2 + R^2 - r^2)^2 = 4 R^2 (x'^2 + y'^2); expanded in the absolute coordinates, the columns of T
  // enter through their dot products q (a column with itself) and p (two columns), column 4 being the
  // translation.
  gp_Trsf aToLocal;
  aToLocal.SetTransformation(pos);
  const Standard_Real aT11 = aToLocal.Value(1, 1), aT12 = aToLocal.Value(1, 2), aT13 = aToLocal.Value(1, 3),
                      aT14 = aToLocal.Value(1, 4);
  const Standard_Real aT21 = aToLocal.Value(2, 1), aT22 = aToLocal.Value(2, 2), aT23 = aToLocal.Value(2, 3),
                      aT24 = aToLocal.Value(2, 4);
  const Standard_Real aT31 = aToLocal.Value(3, 1), aT32 = aToLocal.Value(3, 2), aT33 = aToLocal.Value(3, 3),
                      aT34 = aToLocal.Value(3, 4);

  const Standard_Real aQ1 = aT11 * aT11 + aT21 * aT21 + aT31 * aT31;
  const Standard_Real aQ2 = aT12 * aT12 + aT22 * aT22 + aT32 * aT32;
  const Standard_Real aQ3 = aT13 * aT13 + aT23 * aT23 + aT33 * aT33;
  const Standard_Real aQ4 = aT14 * aT14 + aT24 * aT24 + aT34 * aT34;
  const Standard_Real aP12 = aT11 * aT12 + aT21 * aT22 + aT31 * aT32;
  const Standard_Real aP13 = aT11 * aT13 + aT21 * aT23 + aT31 * aT33;
  const Standard_Real aP23 = aT12 * aT13 + aT22 * aT23 + aT32 * aT33;
  const Standard_Real aP14 = aT11 * aT14 + aT21 * aT24 + aT31 * aT34;
  const Standard_Real aP24 = aT12 * aT14 + aT22 * aT24 + aT32 * aT34;
  const Standard_Real aP34 = aT13 * aT14 + aT23 * aT24 + aT33 * aT34;

  const Standard_Real aSum = majorRadius * majorRadius + minorRadius * minorRadius;
  const Standard_Real aDiff = majorRadius * majorRadius - minorRadius * minorRadius;

  const Standard_Integer aLow = theCoef.Lower();
  // degree 4
  theCoef(aLow) = aQ1 * aQ1;
  theCoef(aLow + 1) = aQ2 * aQ2;
  theCoef(aLow + 2) = aQ3 * aQ3;
  theCoef(aLow + 3) = 4.0 * aQ1 * aP12;
  theCoef(aLow + 4) = 4.0 * aQ1 * aP13;
  theCoef(aLow + 5) = 4.0 * aQ2 * aP12;
  theCoef(aLow + 6) = 4.0 * aQ2 * aP23;
  theCoef(aLow + 7) = 4.0 * aQ3 * aP13;
  theCoef(aLow + 8) = 4.0 * aQ3 * aP23;
  theCoef(aLow + 9) = 2.0 * (aQ1 * aQ2 + 2.0 * aP12 * aP12);
  theCoef(aLow + 10) = 2.0 * (aQ1 * aQ3 + 2.0 * aP13 * aP13);
  theCoef(aLow + 11) = 2.0 * (aQ2 * aQ3 + 2.0 * aP23 * aP23);
  theCoef(aLow + 12) = 4.0 * (aQ1 * aP23 + 2.0 * aP12 * aP13);
  theCoef(aLow + 13) = 4.0 * (aQ2 * aP13 + 2.0 * aP12 * aP23);
  theCoef(aLow + 14) = 4.0 * (aQ3 * aP12 + 2.0 * aP13 * aP23);
  // degree 3
  theCoef(aLow + 15) = 4.0 * aQ1 * aP14;
  theCoef(aLow + 16) = 4.0 * aQ2 * aP24;
  theCoef(aLow + 17) = 4.0 * aQ3 * aP34;
  theCoef(aLow + 18) = 4.0 * (aQ1 * aP24 + 2.0 * aP14 * aP12);
  theCoef(aLow + 19) = 4.0 * (aQ1 * aP34 + 2.0 * aP14 * aP13);
  theCoef(aLow + 20) = 4.0 * (aQ2 * aP14 + 2.0 * aP24 * aP12);
  theCoef(aLow + 21) = 4.0 * (aQ2 * aP34 + 2.0 * aP24 * aP23);
  theCoef(aLow + 22) = 4.0 * (aQ3 * aP14 + 2.0 * aP34 * aP13);
  theCoef(aLow + 23) = 4.0 * (aQ3 * aP24 + 2.0 * aP34 * aP23);
  theCoef(aLow + 24) = 8.0 * (aP12 * aP34 + aP23 * aP14 + aP24 * aP13);
  // degree 2
  theCoef(aLow + 25) = 2.0 * (aDiff * aT31 * aT31 - aSum * (aT11 * aT11 + aT21 * aT21) + aQ4 * aQ1 + 2.0 * aP14 * aP14);
  theCoef(aLow + 26) = 2.0 * (aDiff * aT32 * aT32 - aSum * (aT12 * aT12 + aT22 * aT22) + aQ4 * aQ2 + 2.0 * aP24 * aP24);
  theCoef(aLow + 27) = 2.0 * (aDiff * aT33 * aT33 - aSum * (aT13 * aT13 + aT23 * aT23) + aQ4 * aQ3 + 2.0 * aP34 * aP34);
  theCoef(aLow + 28) =
      4.0 * (aDiff * aT31 * aT32 - aSum * (aT11 * aT12 + aT21 * aT22) + aQ4 * aP12 + 2.0 * aP14 * aP24);
  theCoef(aLow + 29) =
      4.0 * (aDiff * aT31 * aT33 - aSum * (aT11 * aT13 + aT21 * aT23) + aQ4 * aP13 + 2.0 * aP14 * aP34);
  theCoef(aLow + 30) =
      4.0 * (aDiff * aT32 * aT33 - aSum * (aT12 * aT13 + aT22 * aT23) + aQ4 * aP23 + 2.0 * aP24 * aP34);
  // degree 1
  theCoef(aLow + 31) = 4.0 * (aQ4 * aP14 + aDiff * aT31 * aT34 - aSum * (aT11 * aT14 + aT21 * aT24));
  theCoef(aLow + 32) = 4.0 * (aQ4 * aP24 + aDiff * aT32 * aT34 - aSum * (aT12 * aT14 + aT22 * aT24));
  theCoef(aLow + 33) = 4.0 * (aQ4 * aP34 + aDiff * aT33 * aT34 - aSum * (aT13 * aT14 + aT23 * aT24));
  // degree 0
  theCoef(aLow + 34) = 2.0 * aDiff * aT34 * aT34 - 2.0 * aSum * (aT14 * aT14 + aT24 * aT24) + aQ4 * aQ4 + aDiff * aDiff;
}

void gp_Torus::Mirror(const gp_Pnt& theP) { pos.Mirror(theP); }

gp_Torus gp_Torus::Mirrored(const gp_Pnt& theP) const
{
  gp_Torus aCopy = *this;
  aCopy.pos.Mirror(theP);
  return aCopy;
}

void gp_Torus::Mirror(const gp_Ax1& theA1) { pos.Mirror(theA1); }

gp_Torus gp_Torus::Mirrored(const gp_Ax1& theA1) const
{
  gp_Torus aCopy = *this;
  aCopy.pos.Mirror(theA1);
  return aCopy;
}

void gp_Torus::Mirror(const gp_Ax2& theA2) { pos.Mirror(theA2); }

gp_Torus gp_Torus::Mirrored(const gp_Ax2& theA2) const
{
  gp_Torus aCopy = *this;
  aCopy.pos.Mirror(theA2);
  return aCopy;
}

TKMATHLITE_NS_END
