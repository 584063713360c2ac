// TKMath-lite: internal helpers shared by gp_Ax2 and gp_Ax3 (not installed, not public API).
#ifndef TKMathLite_TKMathLite_Frames_hxx
#define TKMathLite_TKMathLite_Frames_hxx

#include <string>

#include "Standard_OStream.hxx"
#include "Standard_SStream.hxx"
#include "Standard_TypeDef.hxx"
#include "TKMathLite_Json.hxx"
#include "gp_Ax1.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_XYZ.hxx"

TKMATHLITE_NS_BEGIN

//! What a right-handed frame (gp_Ax2) and a frame of either hand (gp_Ax3) do the same way: the X
//! direction chosen from the main direction alone, and the four-field JSON record.
namespace TKMathLite_Frames
{

//! A direction normal to theV: the component of smallest magnitude is zeroed and the other two are
//! swapped with one sign change. A NaN component falls through to the last case.
//! Throws Standard_ConstructionError when theV is the null vector.
inline gp_Dir NormalTo(const gp_Dir& theV)
{
  const Standard_Real aX = theV.X();
  const Standard_Real aY = theV.Y();
  const Standard_Real aZ = theV.Z();
  const Standard_Real aAbsX = Abs(aX);
  const Standard_Real aAbsY = Abs(aY);
  const Standard_Real aAbsZ = Abs(aZ);
  // The components are chosen first and the direction built once: with one construction the compiler
  // inlines it, where six would each become a call writing the result to memory for the caller to read
  // back (a store-forwarding stall).
  Standard_Real aU, aV, aW;
  if (aAbsY <= aAbsX && aAbsY <= aAbsZ)
  {
    const bool isXLarger = aAbsX > aAbsZ;
    aU = isXLarger ? -aZ : aZ;
    aV = 0.;
    aW = isXLarger ? aX : -aX;
  }
  else if (aAbsX <= aAbsY && aAbsX <= aAbsZ)
  {
    const bool isYLarger = aAbsY > aAbsZ;
    aU = 0.;
    aV = isYLarger ? -aZ : aZ;
    aW = isYLarger ? aY : -aY;
  }
  else
  {
    const bool isXLarger = aAbsX > aAbsY;
    aU = isXLarger ? -aY : aY;
    aV = isXLarger ? aX : -aX;
    aW = 0.;
  }
  return gp_Dir(aU, aV, aW);
}

//! Writes the frame's record: "Location", "Direction", "XDirection", "YDirection", in that order.
inline void DumpJson(Standard_OStream& theOStream, const gp_Ax1& theAxis, const gp_Dir& theXDir, const gp_Dir& theYDir)
{
  const gp_Pnt& aP = theAxis.Location();
  const gp_Dir& aN = theAxis.Direction();
  const Standard_Real aLocation[3] = {aP.X(), aP.Y(), aP.Z()};
  const Standard_Real aDirection[3] = {aN.X(), aN.Y(), aN.Z()};
  const Standard_Real aXDirection[3] = {theXDir.X(), theXDir.Y(), theXDir.Z()};
  const Standard_Real aYDirection[3] = {theYDir.X(), theYDir.Y(), theYDir.Z()};
  TKMathLite_Json::DumpRealValues(theOStream, "Location", aLocation, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "Direction", aDirection, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "XDirection", aXDirection, 3);
  TKMathLite_Json::DumpRealValues(theOStream, "YDirection", aYDirection, 3);
}

//! Reads one `"theName": [x, y, z]` field at thePos into theValue (values read before a failure
//! stay stored). Same position and exception rules as ProcessStreamName and InitRealValues.
inline Standard_Boolean ReadTriple(const std::string& theText, const char* theName, Standard_Integer& thePos,
                                   gp_XYZ& theValue)
{
  return TKMathLite_Json::ProcessStreamName(theText, theName, thePos) &&
         TKMathLite_Json::InitRealValues(theText, thePos, 3, theValue.ChangeData());
}

//! The frame's InitFromJson: reads "Location", then "Direction", "XDirection" and "YDirection" from
//! 1-based theStreamPos. The location is stored as soon as it is read; the directions, once all
//! three are read, as read, one by one, without making them agree (a null one throws
//! Standard_ConstructionError). False when a field is missing, or when the stored main direction
//! differs from the one read by more than theTolerance (it normalized to NaN); theStreamPos moves
//! past the record only on success.
inline Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos,
                                     gp_Ax1& theAxis, gp_Dir& theXDir, gp_Dir& theYDir,
                                     const Standard_Real theTolerance)
{
  const std::string aText = TKMathLite_Json::Text(theSStream);
  Standard_Integer aPos = theStreamPos;

  gp_XYZ aLocation;
  if (!ReadTriple(aText, "Location", aPos, aLocation))
  {
    return Standard_False;
  }
  theAxis.SetLocation(gp_Pnt(aLocation));

  gp_XYZ aDirection, aXDirection, aYDirection;
  if (!ReadTriple(aText, "Direction", aPos, aDirection) || !ReadTriple(aText, "XDirection", aPos, aXDirection) ||
      !ReadTriple(aText, "YDirection", aPos, aYDirection))
  {
    return Standard_False;
  }
  theAxis.SetDirection(gp_Dir(aDirection));
  theXDir = gp_Dir(aXDirection);
  theYDir = gp_Dir(aYDirection);
  if (!theAxis.Direction().IsEqual(gp_Dir(aDirection), theTolerance))
  {
    return Standard_False;
  }

  theStreamPos = aPos;
  return Standard_True;
}

} // namespace TKMathLite_Frames

TKMATHLITE_NS_END

#endif
