// TKMath-lite: out-of-line members of gp_Ax1 (coaxiality, mirrors, JSON).
#include "gp_Ax1.hxx"

#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"

TKMATHLITE_NS_BEGIN

Standard_Boolean gp_Ax1::IsCoaxial(const gp_Ax1& Other, const Standard_Real AngularTolerance,
                                   const Standard_Real LinearTolerance) const
{
  // Distance of this location from the other line, then of the other location from this line.
  gp_XYZ aFromOther = loc.XYZ();
  aFromOther.Subtract(Other.loc.XYZ());
  aFromOther.Cross(Other.vdir.XYZ());
  const Standard_Real aDistToOther = aFromOther.Modulus();

  gp_XYZ aFromThis = Other.loc.XYZ();
  aFromThis.Subtract(loc.XYZ());
  aFromThis.Cross(vdir.XYZ());
  const Standard_Real aDistToThis = aFromThis.Modulus();

  return vdir.IsEqual(Other.vdir, AngularTolerance) && aDistToOther <= LinearTolerance &&
         aDistToThis <= LinearTolerance;
}

void gp_Ax1::Mirror(const gp_Pnt& P)
{
  loc.Mirror(P);
  vdir.Reverse();
}

gp_Ax1 gp_Ax1::Mirrored(const gp_Pnt& P) const
{
  gp_Ax1 aCopy = *this;
  aCopy.Mirror(P);
  return aCopy;
}

void gp_Ax1::Mirror(const gp_Ax1& A1)
{
  loc.Mirror(A1);
  // The direction goes through the overload taking a direction, not the one taking the axis.
  vdir.Mirror(A1.vdir);
}

gp_Ax1 gp_Ax1::Mirrored(const gp_Ax1& A1) const
{
  gp_Ax1 aCopy = *this;
  aCopy.Mirror(A1);
  return aCopy;
}

void gp_Ax1::Mirror(const gp_Ax2& A2)
{
  loc.Mirror(A2);
  vdir.Mirror(A2);
}

gp_Ax1 gp_Ax1::Mirrored(const gp_Ax2& A2) const
{
  gp_Ax1 aCopy = *this;
  aCopy.Mirror(A2);
  return aCopy;
}

void gp_Ax1::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  const Standard_Real aLocation[3] = {loc.X(), loc.Y(), loc.Z()};
  const Standard_Real aDirection[3] = {vdir.X(), vdir.Y(), vdir.Z()};
  TKMathLite_Json::DumpRealValues(theOStream, "Location", aLocation, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "Direction", aDirection, 3);
}

Standard_Boolean gp_Ax1::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  const std::string aText = TKMathLite_Json::Text(theSStream);
  Standard_Integer aPos = theStreamPos;

  // The location is written straight into the point, value by value.
  if (!TKMathLite_Json::ProcessStreamName(aText, "Location", aPos) ||
      !TKMathLite_Json::InitRealValues(aText, aPos, 3, loc.ChangeCoord().ChangeData()))
  {
    return Standard_False;
  }

  gp_XYZ aDirection;
  if (!TKMathLite_Json::ProcessStreamName(aText, "Direction", aPos) ||
      !TKMathLite_Json::InitRealValues(aText, aPos, 3, aDirection.ChangeData()))
  {
    return Standard_False;
  }
  vdir = gp_Dir(aDirection);

  theStreamPos = aPos;
  return Standard_True;
}

TKMATHLITE_NS_END
