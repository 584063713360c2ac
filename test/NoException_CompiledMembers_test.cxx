// TKMath-lite unit tests: a user's No_Exception leaves the library's compiled members checking.
//
// Its own executable, built with -DNo_Exception and, where the toolchain has it, linked with -flto against
// the library's LTO objects. OCCT's compiled members were built with their header-inline checks, so they
// throw whatever the user defines; the user's own calls of those inline members do not check. Both copies
// of such a member carry one symbol: unless the library holds its own copies (TKMATHLITE_CHECKED_INLINE),
// the link keeps one body for everybody, and either the library stops throwing or the user starts.
#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Lin.hxx"
#include "gp_Pln.hxx"
#include "gp_Quaternion.hxx"
#include "gp_Trsf.hxx"
#include "Standard_ConstructionError.hxx"

#include <gtest/gtest.h>

#include <sstream>

#ifndef No_Exception
#error "this test is built with -DNo_Exception"
#endif

namespace
{
// Opaque to the optimiser (GCC's noipa: neither inlined nor analysed across the call), so that the null
// vectors below are run-time values and the user-side calls really run the user's unchecked inline code.
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((noipa))
#else
__attribute__((noinline))
#endif
double
zero(const double theSeed)
{
  return theSeed * 0.0;
}
} // namespace

TEST(NoException_CompiledMembers, LibraryConstructsDirectionsWithTheCheck)
{
  // gp_Ax1::InitFromJson builds its direction with the gp_Dir(gp_XYZ) constructor: a null one throws.
  std::stringstream aNull("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 0]");
  gp_Ax1 anAxis;
  Standard_Integer aPos = 1;
  EXPECT_THROW(anAxis.InitFromJson(aNull, aPos), Standard_ConstructionError);
}

TEST(NoException_CompiledMembers, LibraryNormalizesWithTheCheck)
{
  // gp_Quaternion::SetVectorAndAngle normalizes the axis with gp_Vec::Normalized: a null axis throws.
  gp_Quaternion aQ;
  EXPECT_THROW(aQ.SetVectorAndAngle(gp_Vec(0., 0., 0.), 1.), Standard_ConstructionError);
}

TEST(NoException_CompiledMembers, PlanesAndLinesKeepTheirChecks)
{
  // gp_Pln(A, B, C, D) builds its normal with the gp_Dir(x, y, z) constructor; gp_Lin::Distance(gp_Lin)
  // crosses the directions with gp_Dir::Crossed: null results throw inside the library.
  const double aZero = zero(1.);
  EXPECT_THROW(gp_Pln(aZero, aZero, aZero, 1.), Standard_ConstructionError);
  const gp_Lin aNull(gp_Pnt(0., 0., 0.), gp_Dir(1e300, 1., aZero)); // stored as (0, 0, 0)
  EXPECT_THROW(gp_Lin().Distance(aNull), Standard_ConstructionError);
}

TEST(NoException_CompiledMembers, UserCallsStayUnchecked)
{
  // The user's own calls of the same inline members: no throw, the division by the null length happens.
  const double aZero = zero(1.);
  const gp_Dir aDir(gp_XYZ(aZero, aZero, aZero));
  EXPECT_NE(aDir.X(), aDir.X());
  const gp_Vec aUnit = gp_Vec(aZero, aZero, aZero).Normalized();
  EXPECT_NE(aUnit.X(), aUnit.X());
}
