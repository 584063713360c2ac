// TKMath-lite: the out-of-line members of gp_Vec2d.
//
// The reference compiles this file with its index checks switched off; Angle throws its
// gp_VectorWithNullMagnitude unconditionally, whatever the user defines.

#include "gp_Vec2d.hxx"

#include "gp_Ax2d.hxx"
#include "gp_Dir2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_VectorWithNullMagnitude.hxx"
#include "TKMathLite_Angle2d.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! theXY reflected in the line of (theA, theB): the matrix 2 d d^T - I applied to theXY, with d = (theA, theB)
//! as given (unit or not), each product formed as (2 * A) * B.
gp_XY reflectedIn(const Standard_Real theA, const Standard_Real theB, const gp_XY& theXY)
{
  const Standard_Real aX = theXY.X();
  const Standard_Real aY = theXY.Y();
  const Standard_Real aMixed = (2.0 * theA) * theB;
  return gp_XY(((2.0 * theA) * theA - 1.0) * aX + aMixed * aY, aMixed * aX + ((2.0 * theB) * theB - 1.0) * aY);
}
} // namespace

Standard_Boolean gp_Vec2d::IsEqual(const gp_Vec2d& theOther, const Standard_Real theLinearTolerance,
                                   const Standard_Real theAngularTolerance) const
{
  const Standard_Real aLength = coord.Modulus();
  const Standard_Real anOtherLength = theOther.coord.Modulus();
  Standard_Real aGap = aLength - anOtherLength;
  if (aGap < 0.0)
  {
    aGap = -aGap;
  }
  const Standard_Boolean isSameLength = aGap <= theLinearTolerance;
  if (aLength > theLinearTolerance && anOtherLength > theLinearTolerance)
  {
    // The angle is computed even when the lengths already differ (and may throw for a null vector).
    Standard_Real anAngle = Angle(theOther);
    if (anAngle < 0.0)
    {
      anAngle = -anAngle;
    }
    return isSameLength && anAngle <= theAngularTolerance;
  }
  return isSameLength;
}

Standard_Real gp_Vec2d::Angle(const gp_Vec2d& theOther) const
{
  const Standard_Real aLength = coord.Modulus();
  const Standard_Real anOtherLength = theOther.coord.Modulus();
  if (aLength <= gp::Resolution() || anOtherLength <= gp::Resolution())
  {
    throw gp_VectorWithNullMagnitude();
  }
  const Standard_Real aProduct = aLength * anOtherLength;
  const Standard_Real aCos = coord.Dot(theOther.coord) / aProduct;
  const Standard_Real aSin = coord.Crossed(theOther.coord) / aProduct;
  return TKMathLite_Angle2d::AngleOf(aCos, aSin);
}

void gp_Vec2d::Mirror(const gp_Vec2d& theV)
{
  const Standard_Real aLength = theV.coord.Modulus();
  if (aLength > gp::Resolution())
  {
    // The unit direction of theV, and theV itself as the vector reflected: the old coordinates of this
    // vector take no part (the reference's behaviour, which gives back theV up to rounding).
    const Standard_Real aA = theV.coord.X() / aLength;
    const Standard_Real aB = theV.coord.Y() / aLength;
    coord = reflectedIn(aA, aB, theV.coord);
  }
}

gp_Vec2d gp_Vec2d::Mirrored(const gp_Vec2d& theV) const
{
  gp_Vec2d aMirrored = *this;
  aMirrored.Mirror(theV);
  return aMirrored;
}

void gp_Vec2d::Mirror(const gp_Ax2d& theA1)
{
  const gp_XY& aDir = theA1.Direction().XY();
  coord = reflectedIn(aDir.X(), aDir.Y(), coord);
}

gp_Vec2d gp_Vec2d::Mirrored(const gp_Ax2d& theA1) const
{
  gp_Vec2d aMirrored = *this;
  aMirrored.Mirror(theA1);
  return aMirrored;
}

void gp_Vec2d::Transform(const gp_Trsf2d& theT)
{
  switch (theT.Form())
  {
  case gp_Identity:
  case gp_Translation:
    break;
  case gp_PntMirror:
    coord.Reverse();
    break;
  case gp_Scale:
    coord.Multiply(theT.ScaleFactor());
    break;
  default:
    coord.Multiply(theT.VectorialPart());
    break;
  }
}

TKMATHLITE_NS_END
