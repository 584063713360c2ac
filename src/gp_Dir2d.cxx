// TKMath-lite: the out-of-line members of gp_Dir2d.
//
// Nothing here throws: the angle works on the stored coordinates without dividing, and Transform
// renormalises without a check (a null image gives NaN).

#include "gp_Dir2d.hxx"

#include "gp_Ax2d.hxx"
#include "gp_Trsf2d.hxx"
#include "TKMathLite_Angle2d.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! Name of the record written by DumpJson.
const char* const kRecordName = "gp_Dir2d";

//! theXY reflected in the line of theLine's stored coordinates (A, B): 2 d d^T - I with d = (A, B) unit or
//! not, each product formed as (2 * A) * B; not renormalised.
gp_XY reflectedIn(const gp_XY& theLine, const gp_XY& theXY)
{
  const Standard_Real aA = theLine.X();
  const Standard_Real aB = theLine.Y();
  const Standard_Real aX = theXY.X();
  const Standard_Real aY = theXY.Y();
  const Standard_Real aMixed = (2.0 * aA) * aB;
  return gp_XY(((2.0 * aA) * aA - 1.0) * aX + aMixed * aY, aMixed * aX + ((2.0 * aB) * aB - 1.0) * aY);
}
} // namespace

Standard_Real gp_Dir2d::Angle(const gp_Dir2d& theOther) const
{
  return TKMathLite_Angle2d::AngleOf(coord.Dot(theOther.coord), coord.Crossed(theOther.coord));
}

void gp_Dir2d::Mirror(const gp_Dir2d& theV) { coord = reflectedIn(theV.coord, coord); }

gp_Dir2d gp_Dir2d::Mirrored(const gp_Dir2d& theV) const
{
  gp_Dir2d aMirrored = *this;
  aMirrored.Mirror(theV);
  return aMirrored;
}

void gp_Dir2d::Mirror(const gp_Ax2d& theA) { coord = reflectedIn(theA.Direction().XY(), coord); }

gp_Dir2d gp_Dir2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Dir2d aMirrored = *this;
  aMirrored.Mirror(theA);
  return aMirrored;
}

void gp_Dir2d::Transform(const gp_Trsf2d& theT)
{
  const gp_TrsfForm aForm = theT.Form();
  if (aForm == gp_Identity || aForm == gp_Translation)
  {
    return;
  }
  if (aForm == gp_PntMirror)
  {
    coord.Reverse();
    return;
  }
  if (aForm == gp_Scale)
  {
    if (theT.ScaleFactor() < 0.0)
    {
      coord.Reverse();
    }
    return;
  }
  // The raw matrix (the scale's sign is applied afterwards), then back to unit length.
  coord.Multiply(theT.HVectorialPart());
  const Standard_Real aLength = coord.Modulus();
  coord.Divide(aLength);
  if (theT.ScaleFactor() < 0.0)
  {
    coord.Reverse();
  }
}

void gp_Dir2d::DumpJson(Standard_OStream& theOStream, Standard_Integer /*theDepth*/) const
{
  const Standard_Real aValues[2] = {coord.X(), coord.Y()};
  TKMathLite_Json::DumpRealValues(theOStream, kRecordName, aValues, 2);
}

TKMATHLITE_NS_END
