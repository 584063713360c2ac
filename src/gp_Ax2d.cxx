// TKMath-lite: the out-of-line members of gp_Ax2d.

#include "gp_Ax2d.hxx"

#include "gp_Trsf2d.hxx"
#include "TKMathLite_JsonNested.hxx"

#include <sstream>

TKMATHLITE_NS_BEGIN

Standard_Boolean gp_Ax2d::IsCoaxial(const gp_Ax2d& theOther, const Standard_Real theAngularTolerance,
                                    const Standard_Real theLinearTolerance) const
{
  // The distance of each location to the other axis's line, as the cross product of the offset with that
  // axis's direction; both are computed before any test.
  gp_XY anOffset = loc.XY();
  anOffset.Subtract(theOther.loc.XY());
  Standard_Real aDistance1 = anOffset.Crossed(theOther.vdir.XY());
  if (aDistance1 < 0)
  {
    aDistance1 = -aDistance1;
  }
  gp_XY aBackOffset = theOther.loc.XY();
  aBackOffset.Subtract(loc.XY());
  Standard_Real aDistance2 = aBackOffset.Crossed(vdir.XY());
  if (aDistance2 < 0)
  {
    aDistance2 = -aDistance2;
  }
  return vdir.IsParallel(theOther.vdir, theAngularTolerance) && aDistance1 <= theLinearTolerance &&
         aDistance2 <= theLinearTolerance;
}

void gp_Ax2d::Scale(const gp_Pnt2d& theP, const Standard_Real theS)
{
  loc.Scale(theP, theS);
  if (theS < 0.0)
  {
    vdir.Reverse();
  }
}

void gp_Ax2d::Mirror(const gp_Pnt2d& theP)
{
  loc.Mirror(theP);
  vdir.Reverse();
}

gp_Ax2d gp_Ax2d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Ax2d aMirrored = *this;
  aMirrored.Mirror(theP);
  return aMirrored;
}

void gp_Ax2d::Mirror(const gp_Ax2d& theA)
{
  loc.Mirror(theA);
  vdir.Mirror(theA.vdir);
}

gp_Ax2d gp_Ax2d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Ax2d aMirrored = *this;
  aMirrored.Mirror(theA);
  return aMirrored;
}

void gp_Ax2d::DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth) const
{
  TKMathLite_JsonNested::DumpClassName(theOStream, "gp_Ax2d");
  if (theDepth != 0)
  {
    std::stringstream aLocation;
    loc.DumpJson(aLocation, TKMathLite_JsonNested::InnerDepth(theDepth));
    TKMathLite_JsonNested::DumpNested(theOStream, "loc", aLocation);
  }
  if (theDepth != 0)
  {
    std::stringstream aDirection;
    vdir.DumpJson(aDirection, TKMathLite_JsonNested::InnerDepth(theDepth));
    TKMathLite_JsonNested::DumpNested(theOStream, "vdir", aDirection);
  }
}

TKMATHLITE_NS_END
