// TKMath-lite unit tests: gp_Ax2, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
void expectXYZ(const gp_XYZ& theV, double theX, double theY, double theZ)
{
  EXPECT_EQ(theX, theV.X());
  EXPECT_EQ(theY, theV.Y());
  EXPECT_EQ(theZ, theV.Z());
}

//! The frame is orthonormal and right-handed up to the rounding of a few products.
void expectRightHanded(const gp_Ax2& theF)
{
  // Each direction is a rounded unit vector; their dot and cross products carry a few roundings. A bound, not bits:
  // this checks a property of whatever frame it is given, and the roundings differ from frame to frame.
  const double kFewRoundings = 8.0 * std::numeric_limits<double>::epsilon();
  const gp_XYZ& aN = theF.Direction().XYZ();
  const gp_XYZ& aX = theF.XDirection().XYZ();
  const gp_XYZ& aY = theF.YDirection().XYZ();
  EXPECT_NEAR(0., aN.Dot(aX), kFewRoundings);
  EXPECT_NEAR(0., aN.Dot(aY), kFewRoundings);
  EXPECT_NEAR(0., aX.Dot(aY), kFewRoundings);
  EXPECT_NEAR(1., aX.Crossed(aY).Dot(aN), kFewRoundings);
}
} // namespace

TEST(gp_Ax2, DefaultIsTheStandardFrame)
{
  const gp_Ax2 aF;
  expectXYZ(aF.Location().XYZ(), 0., 0., 0.);
  expectXYZ(aF.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aF.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(aF.YDirection().XYZ(), 0., 1., 0.);
}

TEST(gp_Ax2, ThreeArgumentConstructorProjectsX)
{
  const gp_Ax2 aF(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 1.));
  expectXYZ(aF.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(aF.YDirection().XYZ(), 0., 1., 0.);
  EXPECT_THROW(gp_Ax2(gp_Pnt(), gp_Dir(0., 0., 1.), gp_Dir(0., 0., -1.)), Standard_ConstructionError);
}

TEST(gp_Ax2, OneDirectionConstructorZeroesTheSmallestComponent)
{
  // Y smallest, |X| > |Z|: X direction chosen from (-Z, 0, X).
  const gp_Ax2 aYSmallXBig(gp_Pnt(), gp_Dir(1., 0., 0.));
  expectXYZ(aYSmallXBig.XDirection().XYZ(), 0., 0., 1.);
  expectXYZ(aYSmallXBig.YDirection().XYZ(), 0., -1., 0.);
  // Y smallest, |X| <= |Z|: from (Z, 0, -X).
  const gp_Ax2 aYSmallZBig(gp_Pnt(), gp_Dir(0., 0., 1.));
  expectXYZ(aYSmallZBig.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(aYSmallZBig.YDirection().XYZ(), 0., 1., 0.);
  // X smallest, |Y| > |Z|: from (0, -Z, Y).
  const gp_Ax2 anXSmallYBig(gp_Pnt(), gp_Dir(0., 1., 0.));
  expectXYZ(anXSmallYBig.XDirection().XYZ(), 0., 0., 1.);
  expectXYZ(anXSmallYBig.YDirection().XYZ(), 1., 0., 0.);
  // X smallest, |Y| <= |Z|: from (0, Z, -Y).
  const gp_Ax2 anXSmallZBig(gp_Pnt(), gp_Dir(0., 1., 2.));
  expectRightHanded(anXSmallZBig);
  EXPECT_EQ(0., anXSmallZBig.XDirection().X());
  EXPECT_GT(anXSmallZBig.XDirection().Y(), 0.);
  // Z smallest, |X| > |Y|: from (-Y, X, 0).
  const gp_Ax2 aZSmallXBig(gp_Pnt(), gp_Dir(2., 1., 0.));
  expectRightHanded(aZSmallXBig);
  EXPECT_LT(aZSmallXBig.XDirection().X(), 0.);
  // Z smallest, |X| <= |Y|: from (Y, -X, 0).
  const gp_Ax2 aZSmallYBig(gp_Pnt(), gp_Dir(1., 2., 0.));
  expectRightHanded(aZSmallYBig);
  EXPECT_GT(aZSmallYBig.XDirection().X(), 0.);
}

TEST(gp_Ax2, OneDirectionConstructorRefusesANullDirection)
{
  // An infinite modulus divides every component down to zero: the direction is null.
  const gp_Dir aNull(1e300, 1., 0.);
  ASSERT_EQ(0., aNull.X());
  EXPECT_THROW(gp_Ax2(gp_Pnt(), aNull), Standard_ConstructionError);
}

TEST(gp_Ax2, SetDirectionAlongTheOldXRotatesTheRoles)
{
  gp_Ax2 aF;
  aF.SetDirection(gp_Dir(1., 0., 0.));
  expectXYZ(aF.Direction().XYZ(), 1., 0., 0.);
  expectXYZ(aF.XDirection().XYZ(), 0., 1., 0.);
  expectXYZ(aF.YDirection().XYZ(), 0., 0., 1.);

  gp_Ax2 aG;
  aG.SetDirection(gp_Dir(-1., 0., 0.));
  expectXYZ(aG.XDirection().XYZ(), 0., 0., 1.);
  expectXYZ(aG.YDirection().XYZ(), 0., 1., 0.);

  gp_Ax2 aH;
  aH.SetAxis(gp_Ax1(gp_Pnt(1., 1., 1.), gp_Dir(0., -1., 0.)));
  expectXYZ(aH.Location().XYZ(), 1., 1., 1.);
  expectRightHanded(aH);
  EXPECT_EQ(1., aH.XDirection().X());
}

TEST(gp_Ax2, SetXAndYDirections)
{
  gp_Ax2 aF;
  aF.SetXDirection(gp_Dir(0., 1., 0.));
  expectXYZ(aF.XDirection().XYZ(), 0., 1., 0.);
  expectXYZ(aF.YDirection().XYZ(), -1., 0., 0.);
  aF.SetYDirection(gp_Dir(0., 1., 0.));
  expectXYZ(aF.YDirection().XYZ(), 0., 1., 0.);
  expectXYZ(aF.XDirection().XYZ(), 1., 0., 0.);
  EXPECT_THROW(aF.SetXDirection(gp_Dir(0., 0., 1.)), Standard_ConstructionError);
}

TEST(gp_Ax2, IsCoplanar)
{
  const gp_Ax2 aF;
  const gp_Ax2 anInPlane(gp_Pnt(4., -3., 0.), gp_Dir(0., 0., -1.));
  const gp_Ax2 anAbove(gp_Pnt(4., -3., 1e-3), gp_Dir(0., 0., 1.));
  EXPECT_TRUE(aF.IsCoplanar(anInPlane, 0., 1e-12));
  EXPECT_FALSE(aF.IsCoplanar(anAbove, 1e-7, 1e-12));
  EXPECT_TRUE(aF.IsCoplanar(anAbove, 1e-3, 1e-12));
  EXPECT_TRUE(aF.IsCoplanar(gp_Ax1(gp_Pnt(5., 5., 0.), gp_Dir(1., 1., 0.)), 0., 1e-12));
  EXPECT_FALSE(aF.IsCoplanar(gp_Ax1(gp_Pnt(5., 5., 0.), gp_Dir(0., 0., 1.)), 0., 1e-12));
}

TEST(gp_Ax2, MirrorThroughAPointKeepsTheMainDirection)
{
  const gp_Ax2 aF(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  const gp_Ax2 aM = aF.Mirrored(gp_Pnt(0., 0., 0.));
  expectXYZ(aM.Location().XYZ(), -1., -2., -3.);
  expectXYZ(aM.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aM.XDirection().XYZ(), -1., -0., 0.);
  expectXYZ(aM.YDirection().XYZ(), 0., -1., -0.);
}

TEST(gp_Ax2, MirrorsStayRightHanded)
{
  const gp_Ax2 aF(gp_Pnt(0., 0., 2.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  const gp_Ax2 anAboutOX = aF.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  expectXYZ(anAboutOX.Location().XYZ(), 0., 0., -2.);
  expectXYZ(anAboutOX.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(anAboutOX.YDirection().XYZ(), 0., -1., 0.);
  expectXYZ(anAboutOX.Direction().XYZ(), 0., 0., -1.);

  const gp_Ax2 anInXOY = aF.Mirrored(gp_Ax2());
  expectXYZ(anInXOY.Location().XYZ(), 0., 0., -2.);
  expectXYZ(anInXOY.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(anInXOY.YDirection().XYZ(), 0., 1., 0.);
  expectXYZ(anInXOY.Direction().XYZ(), 0., 0., 1.);
}

TEST(gp_Ax2, TransformsRebuildTheMainDirection)
{
  const gp_Ax2 aF;
  const gp_Ax2 aTurned = aF.Rotated(gp_Ax1(gp_Pnt(), gp_Dir(0., 0., 1.)), M_PI);
  expectRightHanded(aTurned);
  const gp_Ax2 aFlipped = aF.Scaled(gp_Pnt(1., 0., 0.), -1.);
  expectXYZ(aFlipped.Location().XYZ(), 2., 0., 0.);
  expectXYZ(aFlipped.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aFlipped.XDirection().XYZ(), -1., -0., -0.);
  expectXYZ(aF.Translated(gp_Vec(1., 2., 3.)).Location().XYZ(), 1., 2., 3.);
  expectXYZ(aF.Translated(gp_Pnt(1., 0., 0.), gp_Pnt(0., 1., 0.)).Location().XYZ(), -1., 1., 0.);
}

TEST(gp_Ax2, JsonRoundTrip)
{
  const gp_Ax2 aF(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  std::stringstream aStream;
  aF.DumpJson(aStream);
  EXPECT_EQ("\"Location\": [1, 2, 3], \"Direction\": [0, 0, 1], \"XDirection\": [1, 0, -0], "
            "\"YDirection\": [-0, 1, 0]",
            aStream.str());
  gp_Ax2 aRead(gp_Pnt(), gp_Dir(1., 0., 0.));
  Standard_Integer aPos = 1;
  ASSERT_TRUE(aRead.InitFromJson(aStream, aPos));
  EXPECT_EQ(static_cast<Standard_Integer>(aStream.str().size()) + 1, aPos);
  expectXYZ(aRead.Location().XYZ(), 1., 2., 3.);
  expectXYZ(aRead.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aRead.XDirection().XYZ(), 1., 0., 0.);
}

TEST(gp_Ax2, InitFromJsonStoresDirectionsAsReadAndRejectsNaN)
{
  // No orthogonalization: X = Y is accepted, and a later mirror cannot rebuild the main direction.
  std::stringstream aSame("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 1], \"XDirection\": [1, 0, 0], "
                          "\"YDirection\": [1, 0, 0]");
  gp_Ax2 aF;
  Standard_Integer aPos = 1;
  ASSERT_TRUE(aF.InitFromJson(aSame, aPos));
  expectXYZ(aF.YDirection().XYZ(), 1., 0., 0.);
  EXPECT_THROW(aF.Mirror(gp_Ax1(gp_Pnt(), gp_Dir(0., 1., 0.))), Standard_ConstructionError);

  std::stringstream aNaN("\"Location\": [5, 0, 0], \"Direction\": [nan, 0, 1], \"XDirection\": [1, 0, 0], "
                         "\"YDirection\": [0, 1, 0]");
  gp_Ax2 aG;
  aPos = 1;
  EXPECT_FALSE(aG.InitFromJson(aNaN, aPos));
  EXPECT_EQ(1, aPos);
  EXPECT_EQ(5., aG.Location().X());
  EXPECT_TRUE(std::isnan(aG.Direction().X()));
}
