// TKMath-lite: the out-of-line members of gp_Dir (angles, mirrors, transformation, JSON record).
#include "gp_Dir.hxx"

#include "gp.hxx"
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"
#include "TKMathLite_Forwarding.hxx"
#include "TKMathLite_Json.hxx"
#include "TKMathLite_Reflect.hxx"

#include <cmath>

#if defined(TKMATHLITE_COMPARE_ALTERED_MEMBER)
#include "TKMathLite_Bits.hxx"
#endif

TKMATHLITE_NS_BEGIN

namespace
{

//! Beyond this cosine (about cos(pi/4), written to 14 decimals as the reference has it) acos loses
//! accuracy, so the angle is taken from the sine (length of the cross product) instead.
const Standard_Real kAcosLimit = 0.70710678118655;

//! True when acos(theCos) is accurate enough to be the angle (the cosine is away from +-1).
bool isAcosAccurate(const Standard_Real theCos) { return -kAcosLimit < theCos && theCos < kAcosLimit; }

//! The angle in [0, pi] whose sine is theSin, on the side of pi/2 given by the sign of theCos;
//! a NaN cosine counts as non-negative.
Standard_Real angleFromSine(const Standard_Real theCos, const Standard_Real theSin)
{
  if (theCos < 0.0)
  {
    return M_PI - asin(theSin);
  }
  return asin(theSin);
}

} // namespace

// Kept out of line: gp_Vec::Angle builds its two directions for this call, and with them in memory
// the compiler divides two coordinates at once (as in the reference, whose member is a library call);
// inlined, all six divisions of the two normalizations run one by one, and the divider is the
// bottleneck of that member (measured: 10% slower). The coordinates are read one by one: a caller
// writes a direction as a pair and a single coordinate, which a load of the last two cannot take.
Standard_NOINLINE Standard_Real gp_Dir::Angle(const gp_Dir& theOther) const
{
  const gp_XYZ aMine = TKMathLite_Forwarding::LoadXYZ(myXYZ);
  const gp_XYZ anOther = TKMathLite_Forwarding::LoadXYZ(theOther.myXYZ);
  const Standard_Real aCos = aMine.Dot(anOther);
  if (isAcosAccurate(aCos))
  {
    return acos(aCos);
  }
  return angleFromSine(aCos, aMine.Crossed(anOther).Modulus());
}

Standard_Real gp_Dir::AngleWithRef(const gp_Dir& theOther, const gp_Dir& theVRef) const
{
  const gp_XYZ aMine = TKMathLite_Forwarding::LoadXYZ(myXYZ);
  const gp_XYZ anOther = TKMathLite_Forwarding::LoadXYZ(theOther.myXYZ);
  const gp_XYZ aCross = aMine.Crossed(anOther);
  const Standard_Real aCos = aMine.Dot(anOther);
  const Standard_Real anAngle = isAcosAccurate(aCos) ? acos(aCos) : angleFromSine(aCos, aCross.Modulus());
  // The sign says on which side of the reference the rotation from this to theOther goes.
  if (aCross.Dot(theVRef.myXYZ) >= 0.0)
  {
#if defined(TKMATHLITE_COMPARE_ALTERED_MEMBER)
    // Only in the comparison report's self-test (compare/CMakeLists.txt, tkml_compare_report_altered), never in
    // the library: the last bit of this result flipped on purpose, so that CI sees the report find, name and
    // reproduce a difference.
    return TKMathLite_Bits::RealOfBits(TKMathLite_Bits::BitsOf(anAngle) ^ 1U);
#else
    return anAngle;
#endif
  }
  return -anAngle;
}

void gp_Dir::Mirror(const gp_Dir& theV)
{
  TKMathLite_Reflect::ThroughLine(myXYZ, theV.myXYZ.X(), theV.myXYZ.Y(), theV.myXYZ.Z());
}

gp_Dir gp_Dir::Mirrored(const gp_Dir& theV) const
{
  gp_Dir aResult = *this;
  aResult.Mirror(theV);
  return aResult;
}

void gp_Dir::Mirror(const gp_Ax1& theA1)
{
  // Reproduces OCCT 7.6.3: the axis' Y coordinate is used where its Z coordinate belongs.
  const gp_XYZ& anAxis = theA1.Direction().XYZ();
  TKMathLite_Reflect::ThroughLine(myXYZ, anAxis.X(), anAxis.Y(), anAxis.Y());
}

gp_Dir gp_Dir::Mirrored(const gp_Ax1& theA1) const
{
  gp_Dir aResult = *this;
  aResult.Mirror(theA1);
  return aResult;
}

void gp_Dir::Mirror(const gp_Ax2& theA2)
{
  // The plane mirror is the line mirror through the normal, then a half turn.
  Mirror(theA2.Direction());
  Reverse();
}

gp_Dir gp_Dir::Mirrored(const gp_Ax2& theA2) const
{
  gp_Dir aResult = *this;
  aResult.Mirror(theA2);
  return aResult;
}

void gp_Dir::Transform(const gp_Trsf& theT)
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
    if (theT.ScaleFactor() < 0.0)
    {
      myXYZ.Reverse();
    }
    break;
  default:
  {
    myXYZ.Multiply(theT.HVectorialPart());
    // No check: a degenerate matrix gives NaN coordinates, as in the reference.
    const Standard_Real aLength = myXYZ.Modulus();
    myXYZ.Divide(aLength);
    if (theT.ScaleFactor() < 0.0)
    {
      myXYZ.Reverse();
    }
    break;
  }
  }
}

void gp_Dir::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Json::DumpRealValues(theOStream, "gp_Dir", myXYZ.GetData(), 3);
}

Standard_Boolean gp_Dir::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  return TKMathLite_Json::InitVector(theSStream, "gp_Dir", theStreamPos, 3, myXYZ.ChangeData());
}

TKMATHLITE_NS_END
