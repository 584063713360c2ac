// TKMath-lite: internal helper shared by gp_Vec and gp_Dir (not installed, not public API).
#ifndef TKMathLite_TKMathLite_Reflect_hxx
#define TKMathLite_TKMathLite_Reflect_hxx

#include "Standard_TypeDef.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Forwarding.hxx"

TKMATHLITE_NS_BEGIN

namespace TKMathLite_Reflect
{

//! Replaces theXYZ by its reflection through the line along (theA, theB, theC), taken as unit (not
//! checked): v' = 2 (n . v) n - v written as the symmetric matrix 2 n n^T - I, each product rounded
//! alone and each row summed left to right, from the old coordinates; x and y written as a pair.
inline void ThroughLine(gp_XYZ& theXYZ, const Standard_Real theA, const Standard_Real theB, const Standard_Real theC)
{
  const Standard_Real anAB = 2.0 * theA * theB;
  const Standard_Real anAC = 2.0 * theA * theC;
  const Standard_Real aBC = 2.0 * theB * theC;
  const Standard_Real aDiagA = 2.0 * theA * theA - 1.0;
  const Standard_Real aDiagB = 2.0 * theB * theB - 1.0;
  const Standard_Real aDiagC = 2.0 * theC * theC - 1.0;
  const Standard_Real aX = theXYZ.X();
  const Standard_Real aY = theXYZ.Y();
  const Standard_Real aZ = theXYZ.Z();
  Standard_Real* aTarget = theXYZ.ChangeData();
  TKMathLite_Forwarding::StorePair(aTarget, aDiagA * aX + anAB * aY + anAC * aZ, anAB * aX + aDiagB * aY + aBC * aZ);
  aTarget[2] = anAC * aX + aBC * aY + aDiagC * aZ;
}

} // namespace TKMathLite_Reflect

TKMATHLITE_NS_END

#endif
