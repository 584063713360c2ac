// TKMath-lite: out-of-line members of gp_Ax2 (construction from one direction, mirrors, JSON).
#include "gp_Ax2.hxx"

#include "gp_Ax1.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"
#include "Precision.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! A direction normal to theV: the component of smallest magnitude is zeroed and the other two
//! swapped with one sign change. A NaN component falls through to the last case.
//! Throws Standard_ConstructionError when theV is the null vector.
gp_Dir pickNormalTo(const gp_Dir& theV)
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

gp_Ax2::gp_Ax2(const gp_Pnt& P, const gp_Dir& V)
    : axis(P, V)
{
  SetXDirection(pickNormalTo(V));
}

void gp_Ax2::Mirror(const gp_Pnt& P)
{
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(P);
  axis.SetLocation(aOrigin);
  vxdir.Reverse();
  vydir.Reverse();
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Pnt& P) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(P);
  return aCopy;
}

void gp_Ax2::Mirror(const gp_Ax1& A1)
{
  vydir.Mirror(A1);
  vxdir.Mirror(A1);
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(A1);
  axis.SetLocation(aOrigin);
  // The frame stays right-handed: the main direction is rebuilt from the mirrored X and Y.
  axis.SetDirection(vxdir.Crossed(vydir));
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Ax1& A1) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(A1);
  return aCopy;
}

void gp_Ax2::Mirror(const gp_Ax2& A2)
{
  vydir.Mirror(A2);
  vxdir.Mirror(A2);
  gp_Pnt aOrigin = axis.Location();
  aOrigin.Mirror(A2);
  axis.SetLocation(aOrigin);
  axis.SetDirection(vxdir.Crossed(vydir));
}

gp_Ax2 gp_Ax2::Mirrored(const gp_Ax2& A2) const
{
  gp_Ax2 aCopy = *this;
  aCopy.Mirror(A2);
  return aCopy;
}

void gp_Ax2::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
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

Standard_Boolean gp_Ax2::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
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
  if (!axis.Direction().IsEqual(gp_Dir(aDirection), Precision::Confusion()))
  {
    return Standard_False;
  }

  theStreamPos = aPos;
  return Standard_True;
}

TKMATHLITE_NS_END
