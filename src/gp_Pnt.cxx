// TKMath-lite: the out-of-line members of gp_Pnt (mirrors, transformation, JSON record).
#include "gp_Pnt.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Trsf.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

void gp_Pnt::Mirror(const gp_Pnt& theP)
{
  // Each coordinate c becomes (-c) + 2 * (centre coordinate). The centre is read after this is
  // negated, as in the reference: mirroring a point through itself gives -3 times it.
  myXYZ.Reverse();
  gp_XYZ aTwiceCentre = theP.myXYZ;
  aTwiceCentre.Multiply(2.0);
  myXYZ.Add(aTwiceCentre);
}

gp_Pnt gp_Pnt::Mirrored(const gp_Pnt& theP) const
{
  gp_Pnt aResult = *this;
  aResult.Mirror(theP);
  return aResult;
}

void gp_Pnt::Mirror(const gp_Ax1& theA1)
{
  gp_Trsf aMirror;
  aMirror.SetMirror(theA1);
  aMirror.Transforms(myXYZ);
}

gp_Pnt gp_Pnt::Mirrored(const gp_Ax1& theA1) const
{
  gp_Pnt aResult = *this;
  aResult.Mirror(theA1);
  return aResult;
}

void gp_Pnt::Mirror(const gp_Ax2& theA2)
{
  gp_Trsf aMirror;
  aMirror.SetMirror(theA2);
  aMirror.Transforms(myXYZ);
}

gp_Pnt gp_Pnt::Mirrored(const gp_Ax2& theA2) const
{
  gp_Pnt aResult = *this;
  aResult.Mirror(theA2);
  return aResult;
}

void gp_Pnt::Transform(const gp_Trsf& theT)
{
  // The same steps on a local copy, written back once.
  gp_XYZ aCoord = myXYZ;
  switch (theT.Form())
  {
  case gp_Identity:
    return;
  case gp_Translation:
    aCoord.Add(theT.TranslationPart());
    break;
  case gp_Scale:
    aCoord.Multiply(theT.ScaleFactor());
    aCoord.Add(theT.TranslationPart());
    break;
  case gp_PntMirror:
    aCoord.Reverse();
    aCoord.Add(theT.TranslationPart());
    break;
  default:
    theT.Transforms(aCoord);
    break;
  }
  myXYZ = aCoord;
}

void gp_Pnt::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Json::DumpRealValues(theOStream, "gp_Pnt", myXYZ.GetData(), 3);
}

Standard_Boolean gp_Pnt::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  return TKMathLite_Json::InitVector(theSStream, "gp_Pnt", theStreamPos, 3, myXYZ.ChangeData());
}

TKMATHLITE_NS_END
