// TKMath-lite: the out-of-line members of gp_Pnt2d.

#include "gp_Pnt2d.hxx"

#include "gp_Ax2d.hxx"
#include "gp_Trsf2d.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! Name of the record written by DumpJson.
const char* const kRecordName = "gp_Pnt2d";
} // namespace

void gp_Pnt2d::Transform(const gp_Trsf2d& theT)
{
  switch (theT.Form())
  {
  case gp_Identity:
    break;
  case gp_Translation:
    coord.Add(theT.TranslationPart());
    break;
  case gp_Scale:
    coord.Multiply(theT.ScaleFactor());
    coord.Add(theT.TranslationPart());
    break;
  case gp_PntMirror:
    coord.Reverse();
    coord.Add(theT.TranslationPart());
    break;
  default:
    theT.Transforms(coord);
    break;
  }
}

void gp_Pnt2d::Mirror(const gp_Pnt2d& theP)
{
  // p -> -p + 2 theP; theP is read after the negation, so theP = this point gives -3 p.
  coord.Reverse();
  gp_XY aTwice = theP.coord;
  aTwice.Multiply(2.0);
  coord.Add(aTwice);
}

gp_Pnt2d gp_Pnt2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Pnt2d aMirrored = *this;
  aMirrored.Mirror(theP);
  return aMirrored;
}

void gp_Pnt2d::Mirror(const gp_Ax2d& theA)
{
  gp_Trsf2d aReflection;
  aReflection.SetMirror(theA);
  aReflection.Transforms(coord);
}

gp_Pnt2d gp_Pnt2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Pnt2d aMirrored = *this;
  aMirrored.Mirror(theA);
  return aMirrored;
}

void gp_Pnt2d::DumpJson(Standard_OStream& theOStream, Standard_Integer /*theDepth*/) const
{
  const Standard_Real aValues[2] = {coord.X(), coord.Y()};
  TKMathLite_Json::DumpRealValues(theOStream, kRecordName, aValues, 2);
}

TKMATHLITE_NS_END
