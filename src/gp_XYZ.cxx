// TKMath-lite: the out-of-line members of gp_XYZ.

#include "gp_XYZ.hxx"

#include "TKMathLite_Json.hxx"

#include <cmath>

TKMATHLITE_NS_BEGIN

namespace
{
//! Name of the record written by DumpJson and expected by InitFromJson.
const char* const kRecordName = "gp_XYZ";
const Standard_Integer kCoordCount = 3;

//! False only when |theA - theB| is certainly above theTolerance (a NaN difference passes). The answer is
//! the same whether -0 is kept or made +0, so the magnitude is fabs (one instruction, no select).
bool withinTolerance(const Standard_Real theA, const Standard_Real theB, const Standard_Real theTolerance)
{
  return !(std::fabs(theA - theB) > theTolerance);
}
} // namespace

Standard_Boolean gp_XYZ::IsEqual(const gp_XYZ& theOther, const Standard_Real theTolerance) const
{
  return withinTolerance(x, theOther.x, theTolerance) && withinTolerance(y, theOther.y, theTolerance) &&
         withinTolerance(z, theOther.z, theTolerance);
}

void gp_XYZ::DumpJson(Standard_OStream& theOStream, Standard_Integer /*theDepth*/) const
{
  TKMathLite_Json::DumpRealValues(theOStream, kRecordName, GetData(), kCoordCount);
}

Standard_Boolean gp_XYZ::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  return TKMathLite_Json::InitVector(theSStream, kRecordName, theStreamPos, kCoordCount, ChangeData());
}

TKMATHLITE_NS_END
