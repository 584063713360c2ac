// TKMath-lite: the out-of-line members of gp_Ax22d.

#include "gp_Ax22d.hxx"

#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

void gp_Ax22d::Mirror(const gp_Pnt2d& theP)
{
  // The origin is mirrored as a copy, so theP may be this frame's own origin.
  gp_Pnt2d anOrigin = point;
  anOrigin.Mirror(theP);
  point = anOrigin;
  vxdir.Reverse();
  vydir.Reverse();
}

gp_Ax22d gp_Ax22d::Mirrored(const gp_Pnt2d& theP) const
{
  gp_Ax22d aMirrored = *this;
  aMirrored.Mirror(theP);
  return aMirrored;
}

void gp_Ax22d::Mirror(const gp_Ax2d& theA)
{
  // Y first, then X, each reflected on its own (neither is derived from the other).
  vydir.Mirror(theA);
  vxdir.Mirror(theA);
  gp_Pnt2d anOrigin = point;
  anOrigin.Mirror(theA);
  point = anOrigin;
}

gp_Ax22d gp_Ax22d::Mirrored(const gp_Ax2d& theA) const
{
  gp_Ax22d aMirrored = *this;
  aMirrored.Mirror(theA);
  return aMirrored;
}

void gp_Ax22d::DumpJson(Standard_OStream& theOStream, Standard_Integer /*theDepth*/) const
{
  const Standard_Real aLocation[2] = {point.X(), point.Y()};
  const Standard_Real anXAxis[2] = {vxdir.X(), vxdir.Y()};
  const Standard_Real anYAxis[2] = {vydir.X(), vydir.Y()};
  TKMathLite_Json::DumpRealValues(theOStream, "Location", aLocation, 2);
  TKMathLite_Json::DumpRealValues(theOStream, "XAxis", anXAxis, 2);
  TKMathLite_Json::DumpRealValues(theOStream, "YAxis", anYAxis, 2);
}

TKMATHLITE_NS_END
