// TKMath-lite unit tests: gp_Ax1, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>
#include <Standard_OutOfRange.hxx>

#include <gtest/gtest.h>

#include "TestRotationBits.hxx"
#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace
{

void expectXYZ(const gp_XYZ& theV, double theX, double theY, double theZ)
{
  EXPECT_EQ(theX, theV.X());
  EXPECT_EQ(theY, theV.Y());
  EXPECT_EQ(theZ, theV.Z());
}

//! The same bits, the sign of zero included.
void expectBits(const gp_XYZ& theV, const tkml_test::Triple& theExpected)
{
  EXPECT_TRUE(tkml_test::sameBits(theExpected.x, theV.X()));
  EXPECT_TRUE(tkml_test::sameBits(theExpected.y, theV.Y()));
  EXPECT_TRUE(tkml_test::sameBits(theExpected.z, theV.Z()));
}
} // namespace

TEST(gp_Ax1, DefaultIsTheZAxis)
{
  const gp_Ax1 anA;
  expectXYZ(anA.Location().XYZ(), 0., 0., 0.);
  expectXYZ(anA.Direction().XYZ(), 0., 0., 1.);
}

TEST(gp_Ax1, SettersAndAccessors)
{
  gp_Ax1 anA(gp_Pnt(1., 2., 3.), gp_Dir(0., 1., 0.));
  expectXYZ(anA.Location().XYZ(), 1., 2., 3.);
  expectXYZ(anA.Direction().XYZ(), 0., 1., 0.);
  anA.SetLocation(gp_Pnt(-1., 0., 4.));
  anA.SetDirection(gp_Dir(1., 0., 0.));
  expectXYZ(anA.Location().XYZ(), -1., 0., 4.);
  expectXYZ(anA.Direction().XYZ(), 1., 0., 0.);
}

TEST(gp_Ax1, IsCoaxialWantsSameSenseAndBothDistancesWithinTolerance)
{
  const gp_Ax1 anA(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.));
  EXPECT_TRUE(anA.IsCoaxial(gp_Ax1(gp_Pnt(0., 0., 7.), gp_Dir(0., 0., 1.)), 0., 0.));
  // The opposite direction is not "equal".
  EXPECT_FALSE(anA.IsCoaxial(gp_Ax1(gp_Pnt(0., 0., 7.), gp_Dir(0., 0., -1.)), 1e-12, 1.));
  // The distance 0.5 passes at exactly the tolerance (<=), not below it.
  const gp_Ax1 aShifted(gp_Pnt(0.5, 0., 3.), gp_Dir(0., 0., 1.));
  EXPECT_TRUE(anA.IsCoaxial(aShifted, 0., 0.5));
  EXPECT_FALSE(anA.IsCoaxial(aShifted, 0., std::nextafter(0.5, 0.)));
  const double aNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(anA.IsCoaxial(anA, aNaN, 1.));
  EXPECT_FALSE(anA.IsCoaxial(anA, 1., aNaN));
}

TEST(gp_Ax1, DirectionPredicatesIgnoreLocations)
{
  const gp_Ax1 anA(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.));
  const gp_Ax1 aNormal(gp_Pnt(5., 5., 5.), gp_Dir(0., 1., 0.));
  const gp_Ax1 anOpposite(gp_Pnt(5., 5., 5.), gp_Dir(-1., 0., 0.));
  EXPECT_TRUE(anA.IsNormal(aNormal, 1e-12));
  EXPECT_FALSE(anA.IsNormal(anOpposite, 1e-12));
  EXPECT_TRUE(anA.IsOpposite(anOpposite, 1e-12));
  EXPECT_TRUE(anA.IsParallel(anOpposite, 1e-12));
  EXPECT_FALSE(anA.IsParallel(aNormal, 1e-12));
  EXPECT_EQ(M_PI, anA.Angle(anOpposite));
  EXPECT_EQ(M_PI_2, anA.Angle(aNormal));
}

TEST(gp_Ax1, ReverseFlipsOnlyTheDirection)
{
  gp_Ax1 anA(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.));
  const gp_Ax1 aCopy = anA.Reversed();
  expectXYZ(aCopy.Direction().XYZ(), -0., -0., -1.);
  expectXYZ(anA.Direction().XYZ(), 0., 0., 1.);
  anA.Reverse();
  expectXYZ(anA.Direction().XYZ(), -0., -0., -1.);
  expectXYZ(anA.Location().XYZ(), 1., 2., 3.);
}

TEST(gp_Ax1, MirrorThroughAPointReversesTheDirection)
{
  gp_Ax1 anA(gp_Pnt(1., 2., 3.), gp_Dir(0., 1., 0.));
  const gp_Ax1 aCopy = anA.Mirrored(gp_Pnt(1., 1., 1.));
  expectXYZ(aCopy.Location().XYZ(), 1., 0., -1.);
  expectXYZ(aCopy.Direction().XYZ(), -0., -1., -0.);
  anA.Mirror(gp_Pnt(0., 0., 0.));
  expectXYZ(anA.Location().XYZ(), -1., -2., -3.);
}

TEST(gp_Ax1, MirrorAboutAnAxisIsAHalfTurn)
{
  const gp_Ax1 anA(gp_Pnt(0., 2., 5.), gp_Dir(0., 0., 1.));
  const gp_Ax1 aMirror(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.));
  const gp_Ax1 aResult = anA.Mirrored(aMirror);
  expectXYZ(aResult.Location().XYZ(), 0., -2., -5.);
  expectXYZ(aResult.Direction().XYZ(), 0., 0., -1.);
  // A direction along the mirror axis stays.
  gp_Ax1 anAlong(gp_Pnt(3., 0., 0.), gp_Dir(1., 0., 0.));
  anAlong.Mirror(aMirror);
  expectXYZ(anAlong.Direction().XYZ(), 1., 0., 0.);
  expectXYZ(anAlong.Location().XYZ(), 3., 0., 0.);
}

TEST(gp_Ax1, MirrorInAPlane)
{
  const gp_Ax2 aPlane(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  gp_Ax1 anA(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.));
  const gp_Ax1 aCopy = anA.Mirrored(aPlane);
  expectXYZ(aCopy.Location().XYZ(), 1., 2., -1.);
  expectXYZ(aCopy.Direction().XYZ(), 0., 0., -1.);
  anA.Mirror(aPlane);
  expectXYZ(anA.Location().XYZ(), 1., 2., -1.);
}

TEST(gp_Ax1, RotateScaleTranslateTransform)
{
  const gp_Ax1 anOZ(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.));
  const gp_Ax1 anA(gp_Pnt(1., 0., 0.), gp_Dir(1., 0., 0.));
  const gp_Ax1 aTurned = anA.Rotated(anOZ, M_PI_2);
  // 1 - cos(pi/2) rounds to 1 - 2^-53, which leaves 2^-53 on the matrix diagonal: (1, 0, 0) goes to (2^-53, 1, 0)
  const tkml_test::Rotation aQuarter = tkml_test::rotationAbout({0., 0., 0.}, {0., 0., 1.}, M_PI_2);
  EXPECT_EQ(std::ldexp(1.0, -53), aTurned.Location().X());
  expectBits(aTurned.Location().XYZ(), tkml_test::rotatedPoint(aQuarter, {1., 0., 0.}));
  expectBits(aTurned.Direction().XYZ(), tkml_test::rotatedDirection(aQuarter, {1., 0., 0.}));

  const gp_Ax1 aScaled = anA.Scaled(gp_Pnt(0., 0., 0.), -2.);
  expectXYZ(aScaled.Location().XYZ(), -2., 0., 0.);
  expectXYZ(aScaled.Direction().XYZ(), -1., -0., -0.);
  const gp_Ax1 aGrown = anA.Scaled(gp_Pnt(0., 0., 0.), 3.);
  expectXYZ(aGrown.Direction().XYZ(), 1., 0., 0.);

  expectXYZ(anA.Translated(gp_Vec(1., 2., 3.)).Location().XYZ(), 2., 2., 3.);
  expectXYZ(anA.Translated(gp_Pnt(1., 1., 1.), gp_Pnt(2., 3., 4.)).Location().XYZ(), 2., 2., 3.);

  gp_Trsf aShift;
  aShift.SetTranslation(gp_Vec(0., 0., 5.));
  const gp_Ax1 aMoved = anA.Transformed(aShift);
  expectXYZ(aMoved.Location().XYZ(), 1., 0., 5.);
  expectXYZ(aMoved.Direction().XYZ(), 1., 0., 0.);
}

TEST(gp_Ax1, DumpJsonSeparatesFieldsOnlyInReadableStreams)
{
  const gp_Ax1 anA(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.));
  std::stringstream aReadable;
  anA.DumpJson(aReadable);
  EXPECT_EQ("\"Location\": [1, 2, 3], \"Direction\": [0, 0, 1]", aReadable.str());
  std::ostringstream aWriteOnly;
  anA.DumpJson(aWriteOnly);
  EXPECT_EQ("\"Location\": [1, 2, 3]\"Direction\": [0, 0, 1]", aWriteOnly.str());
}

TEST(gp_Ax1, InitFromJsonReadsWhatDumpJsonWrote)
{
  const gp_Ax1 anA(gp_Pnt(0.5, -2., 3.25), gp_Dir(0., 1., 0.));
  std::stringstream aStream;
  anA.DumpJson(aStream);
  gp_Ax1 aRead;
  Standard_Integer aPos = 1;
  ASSERT_TRUE(aRead.InitFromJson(aStream, aPos));
  EXPECT_EQ(static_cast<Standard_Integer>(aStream.str().size()) + 1, aPos);
  expectXYZ(aRead.Location().XYZ(), 0.5, -2., 3.25);
  expectXYZ(aRead.Direction().XYZ(), 0., 1., 0.);
}

TEST(gp_Ax1, InitFromJsonNormalizesTheDirection)
{
  std::stringstream aStream("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 4]");
  gp_Ax1 aRead(gp_Pnt(9., 9., 9.), gp_Dir(1., 0., 0.));
  Standard_Integer aPos = 1;
  ASSERT_TRUE(aRead.InitFromJson(aStream, aPos));
  expectXYZ(aRead.Direction().XYZ(), 0., 0., 1.);
}

TEST(gp_Ax1, InitFromJsonFailuresAndThrows)
{
  gp_Ax1 aRead;
  Standard_Integer aPos = 1;
  std::stringstream aWrongName("\"Place\": [0, 0, 0], \"Direction\": [0, 0, 1]");
  EXPECT_FALSE(aRead.InitFromJson(aWrongName, aPos));
  EXPECT_EQ(1, aPos);

  std::stringstream aGood("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 1]");
  aPos = 0;
  EXPECT_THROW(aRead.InitFromJson(aGood, aPos), Standard_OutOfRange);

  // The location is stored before the null direction is refused.
  std::stringstream aNull("\"Location\": [7, 8, 9], \"Direction\": [0, 0, 0]");
  aPos = 1;
  EXPECT_THROW(aRead.InitFromJson(aNull, aPos), Standard_ConstructionError);
  expectXYZ(aRead.Location().XYZ(), 7., 8., 9.);
  EXPECT_EQ(1, aPos);
}
