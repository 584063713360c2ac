// TKMath-lite: the out-of-line members of gp_Vec (equality, mirrors, transformation, JSON record).
#include "gp_Vec.hxx"

#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Trsf.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"
#include "TKMathLite_Reflect.hxx"

TKMATHLITE_NS_BEGIN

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
    TKMathLite_Reflect::ThroughLine(myXYZ, theV.myXYZ.X() / aLength, theV.myXYZ.Y() / aLength,
                                    theV.myXYZ.Z() / aLength);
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
  TKMathLite_Reflect::ThroughLine(myXYZ, anAxis.X(), anAxis.Y(), anAxis.Z());
}

gp_Vec gp_Vec::Mirrored(const gp_Ax1& theA1) const
{
  gp_Vec aResult = *this;
  aResult.Mirror(theA1);
  return aResult;
}

TKMATHLITE_SCALAR_LOADS void gp_Vec::Mirror(const gp_Ax2& theA2)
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
