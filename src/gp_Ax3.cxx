// TKMath-lite: out-of-line members of gp_Ax3 (construction from one direction, mirrors, JSON).
#include "gp_Ax3.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_XYZ.hxx"
#include "Precision.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! A direction normal to theV, chosen exactly as gp_Ax2(P, V) chooses its X direction (before
//! that constructor re-projects it). Throws Standard_ConstructionError for a null theV.
gp_Dir pickXDirection(const gp_Dir& theV)
{
  const Standard_Real aX = theV.X();
  const Standard_Real aY = theV.Y();
  const Standard_Real aZ = theV.Z();
  const Standard_Real aAbsX = Abs(aX);
  const Standard_Real aAbsY = Abs(aY);
  const Standard_Real aAbsZ = Abs(aZ);
  if (aAbsY <= aAbsX && aAbsY <= aAbsZ)
  {
    return aAbsX > aAbsZ ? gp_Dir(-aZ, 0., aX) : gp_Dir(aZ, 0., -aX);
  }
  if (aAbsX <= aAbsY && aAbsX <= aAbsZ)
  {
    return aAbsY > aAbsZ ? gp_Dir(0., -aZ, aY) : gp_Dir(0., aZ, -aY);
  }
  return aAbsX > aAbsY ? gp_Dir(-aY, aX, 0.) : gp_Dir(aY, -aX, 0.);
}
} // namespace

gp_Ax3::gp_Ax3(const gp_Pnt& theP, const gp_Dir& theV)
    : axis(theP, theV)
{
  // Unlike gp_Ax2(P, V), X is kept as chosen, without a projection through theV.
  vxdir = pickXDirection(theV);
  vydir = theV.Crossed(vxdir);
}

void gp_Ax3::Mirror(const gp_Pnt& theP)
{
  axis.Mirror(theP);
  vxdir.Reverse();
  vydir.Reverse();
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Pnt& theP) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theP);
  return aCopy;
}

void gp_Ax3::Mirror(const gp_Ax1& theA1)
{
  vydir.Mirror(theA1);
  vxdir.Mirror(theA1);
  axis.Mirror(theA1);
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Ax1& theA1) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theA1);
  return aCopy;
}

void gp_Ax3::Mirror(const gp_Ax2& theA2)
{
  vydir.Mirror(theA2);
  vxdir.Mirror(theA2);
  axis.Mirror(theA2);
}

gp_Ax3 gp_Ax3::Mirrored(const gp_Ax2& theA2) const
{
  gp_Ax3 aCopy = *this;
  aCopy.Mirror(theA2);
  return aCopy;
}

void gp_Ax3::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  const gp_Pnt&       aP = axis.Location();
  const gp_Dir&       aN = axis.Direction();
  const Standard_Real aLocation[3]   = {aP.X(), aP.Y(), aP.Z()};
  const Standard_Real aDirection[3]  = {aN.X(), aN.Y(), aN.Z()};
  const Standard_Real aXDirection[3] = {vxdir.X(), vxdir.Y(), vxdir.Z()};
  const Standard_Real aYDirection[3] = {vydir.X(), vydir.Y(), vydir.Z()};
  TKMathLite_Json::DumpRealValues(theOStream, "Location", aLocation, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "Direction", aDirection, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "XDirection", aXDirection, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "YDirection", aYDirection, 3);
}

Standard_Boolean gp_Ax3::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  const std::string aText = TKMathLite_Json::Text(theSStream);
  Standard_Integer  aPos  = theStreamPos;

  gp_XYZ aLocation;
  if (!TKMathLite_Json::ProcessStreamName(aText, "Location", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 3, aLocation.ChangeData()))
  {
    return Standard_False;
  }
  SetLocation(gp_Pnt(aLocation));

  gp_XYZ aDirection, aXDirection, aYDirection;
  if (!TKMathLite_Json::ProcessStreamName(aText, "Direction", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 3, aDirection.ChangeData()))
  {
    return Standard_False;
  }
  if (!TKMathLite_Json::ProcessStreamName(aText, "XDirection", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 3, aXDirection.ChangeData()))
  {
    return Standard_False;
  }
  if (!TKMathLite_Json::ProcessStreamName(aText, "YDirection", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 3, aYDirection.ChangeData()))
  {
    return Standard_False;
  }

  // Stored as read, one by one, without making the three directions agree.
  axis.SetDirection(gp_Dir(aDirection));
  vxdir = gp_Dir(aXDirection);
  vydir = gp_Dir(aYDirection);

  // Rejects a main direction that normalized to NaN or to the null vector.
  if (!axis.Direction().IsEqual(gp_Dir(aDirection), Precision::Angular()))
  {
    return Standard_False;
  }

  theStreamPos = aPos;
  return Standard_True;
}

TKMATHLITE_NS_END
