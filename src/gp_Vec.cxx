// TKMath-lite: the out-of-line members of gp_Vec (equality, mirrors, transformation, JSON record).
#include "gp_Vec.hxx"

#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Trsf.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{

//! Replaces theXYZ by its reflection through the line along the unit vector (theA, theB, theC):
//! v' = 2 (n . v) n - v written as the symmetric matrix 2 n n^T - I, every product rounded alone.
void reflectThroughLine(gp_XYZ& theXYZ, const Standard_Real theA, const Standard_Real theB, const Standard_Real theC)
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
  theXYZ.SetX(aDiagA * aX + anAB * aY + anAC * aZ);
  theXYZ.SetY(anAB * aX + aDiagB * aY + aBC * aZ);
  theXYZ.SetZ(anAC * aX + aBC * aY + aDiagC * aZ);
}

} // namespace

Standard_Boolean gp_Vec::IsEqual(const gp_Vec& theOther, const Standard_Real theLinearTolerance,
                                 const Standard_Real theAngularTolerance) const
{
  const Standard_Real aMyLength = Magnitude();
  const Standard_Real anOtherLength = theOther.Magnitude();
  Standard_Real aLengthGap = aMyLength - anOtherLength;
  if (aLengthGap < 0.0)
  {
    aLengthGap = -aLengthGap;
  }
  if (aMyLength <= theLinearTolerance || anOtherLength <= theLinearTolerance)
  {
    // A vector shorter than the tolerance has no meaningful direction: compare lengths only.
    return aLengthGap <= theLinearTolerance;
  }
  return aLengthGap <= theLinearTolerance && Angle(theOther) <= theAngularTolerance;
}

void gp_Vec::Mirror(const gp_Vec& theV)
{
  const Standard_Real aLength = theV.myXYZ.Modulus();
  if (aLength > gp::Resolution())
  {
    reflectThroughLine(myXYZ, theV.myXYZ.X() / aLength, theV.myXYZ.Y() / aLength, theV.myXYZ.Z() / aLength);
  }
}

gp_Vec gp_Vec::Mirrored(const gp_Vec& theV) const
{
  gp_Vec aResult = *this;
  aResult.Mirror(theV);
  return aResult;
}

void gp_Vec::Mirror(const gp_Ax1& theA1)
{
  const gp_XYZ& anAxis = theA1.Direction().XYZ();
  reflectThroughLine(myXYZ, anAxis.X(), anAxis.Y(), anAxis.Z());
}

gp_Vec gp_Vec::Mirrored(const gp_Ax1& theA1) const
{
  gp_Vec aResult = *this;
  aResult.Mirror(theA1);
  return aResult;
}

void gp_Vec::Mirror(const gp_Ax2& theA2)
{
  const gp_XYZ aNormal = theA2.Direction().XYZ();
  const gp_XYZ anOut = aNormal.Crossed(myXYZ);
  if (anOut.Modulus() <= gp::Resolution())
  {
    // This is along the normal: the plane mirror simply flips it.
    Reverse();
    return;
  }
  // In-plane direction of this: reflecting through that line is the plane mirror.
  const gp_XYZ anInPlane = aNormal.Crossed(anOut);
  Mirror(gp_Vec(anInPlane));
}

gp_Vec gp_Vec::Mirrored(const gp_Ax2& theA2) const
{
  gp_Vec aResult = *this;
  aResult.Mirror(theA2);
  return aResult;
}

void gp_Vec::Transform(const gp_Trsf& theT)
{
  switch (theT.Form())
  {
    case gp_Identity:
    case gp_Translation:
      break;
    case gp_PntMirror:
      myXYZ.Reverse();
      break;
    case gp_Scale:
      myXYZ.Multiply(theT.ScaleFactor());
      break;
    default:
      myXYZ.Multiply(theT.VectorialPart());
      break;
  }
}

void gp_Vec::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Json::DumpRealValues(theOStream, "gp_Vec", myXYZ.GetData(), 3);
}

TKMATHLITE_NS_END
