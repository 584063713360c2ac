// TKMath-lite unit tests: gp_Ax3, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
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
} // namespace

TEST(gp_Ax3, DefaultIsTheStandardDirectFrame)
{
  const gp_Ax3 aF;
  expectXYZ(aF.Location().XYZ(), 0., 0., 0.);
  expectXYZ(aF.Direction().XYZ(), 0., 0., 1.);
  expectXYZ(aF.XDirection().XYZ(), 1., 0., 0.);
  expectXYZ(aF.YDirection().XYZ(), 0., 1., 0.);
  EXPECT_TRUE(aF.Direct());
}

TEST(gp_Ax3, FromAnAx2)
{
  const gp_Ax2 aF(gp_Pnt(1., 2., 3.), gp_Dir(1., 0., 0.), gp_Dir(0., 1., 0.));
  const gp_Ax3 aG(aF);
  expectXYZ(aG.Location().XYZ(), 1., 2., 3.);
  expectXYZ(aG.Direction().XYZ(), 1., 0., 0.);
  expectXYZ(aG.XDirection().XYZ(), 0., 1., 0.);
  expectXYZ(aG.YDirection().XYZ(), 0., 0., 1.);
  EXPECT_TRUE(aG.Direct());
}

TEST(gp_Ax3, OneDirectionConstructorKeepsTheChosenX)
{
  // V = (0, 0, 1): Y is the smallest component and |X| <= |Z|, so X = (Z, 0, -X) = (1, 0, -0).
  const gp_Ax3 aF(gp_Pnt(), gp_Dir(0., 0., 1.));
  expectXYZ(aF.XDirection().XYZ(), 1., 0., 0.);
  EXPECT_TRUE(std::signbit(aF.XDirection().Z()));
  expectXYZ(aF.YDirection().XYZ(), 0., 1., 0.);
  EXPECT_TRUE(aF.Direct());
  EXPECT_THROW(gp_Ax3(gp_Pnt(), gp_Dir(1e300, 1., 0.)), Standard_ConstructionError);
}

TEST(gp_Ax3, ReversingOneAxisChangesHandedness)
{
  gp_Ax3 aF;
  aF.ZReverse();
  EXPECT_FALSE(aF.Direct());
  // The right-handed frame of an indirect one has the opposite main direction.
  const gp_Ax2 aRight = aF.Ax2();
  expectXYZ(aRight.Direction().XYZ(), 0., 0., 1.);
  aF.XReverse();
  EXPECT_TRUE(aF.Direct());
  aF.YReverse();
  EXPECT_FALSE(aF.Direct());
}

TEST(gp_Ax3, SettersKeepHandedness)
{
  gp_Ax3 aF;
  aF.YReverse();
  ASSERT_FALSE(aF.Direct());
  aF.SetDirection(gp_Dir(0., 1., 1.));
  EXPECT_FALSE(aF.Direct());
  aF.SetXDirection(gp_Dir(1., 1., 0.));
  EXPECT_FALSE(aF.Direct());
  aF.SetYDirection(gp_Dir(1., 0., 0.));
  EXPECT_FALSE(aF.Direct());
  aF.SetAxis(gp_Ax1(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.)));
  EXPECT_FALSE(aF.Direct());
  expectXYZ(aF.Location().XYZ(), 1., 2., 3.);
}

TEST(gp_Ax3, SetXDirectionAlongTheMainDirectionSwapsRoles)
{
  gp_Ax3 aF;
  aF.SetXDirection(gp_Dir(0., 0., 1.));
  // The old X becomes the main direction and Y flips.
  expectXYZ(aF.Direction().XYZ(), 1., 0., 0.);
  expectXYZ(aF.XDirection().XYZ(), 0., 0., 1.);
  expectXYZ(aF.YDirection().XYZ(), -0., -1., -0.);
  EXPECT_TRUE(aF.Direct());
}

TEST(gp_Ax3, IsCoplanar)
{
  const gp_Ax3 aF;
  EXPECT_TRUE(aF.IsCoplanar(gp_Ax3(gp_Pnt(3., 4., 0.), gp_Dir(0., 0., -1.)), 0., 1e-12));
  EXPECT_FALSE(aF.IsCoplanar(gp_Ax3(gp_Pnt(3., 4., 1.), gp_Dir(0., 0., 1.)), 0.5, 1e-12));
  // The axis must also pass through this frame's origin: a line at distance 4 from it fails.
  EXPECT_TRUE(aF.IsCoplanar(gp_Ax1(gp_Pnt(3., 0., 0.), gp_Dir(-1., 0., 0.)), 0., 1e-12));
  EXPECT_FALSE(aF.IsCoplanar(gp_Ax1(gp_Pnt(3., 4., 0.), gp_Dir(1., 0., 0.)), 1., 1e-12));
}

TEST(gp_Ax3, MirrorsChangeHandedness)
{
  const gp_Ax3 aF(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  const gp_Ax3 aThroughPoint = aF.Mirrored(gp_Pnt(0., 0., 0.));
  expectXYZ(aThroughPoint.Location().XYZ(), -1., -2., -3.);
  expectXYZ(aThroughPoint.Direction().XYZ(), -0., -0., -1.);
  EXPECT_FALSE(aThroughPoint.Direct());

  const gp_Ax3 anInPlane = aF.Mirrored(gp_Ax2());
  expectXYZ(anInPlane.Location().XYZ(), 1., 2., -3.);
  expectXYZ(anInPlane.Direction().XYZ(), 0., 0., -1.);
  expectXYZ(anInPlane.XDirection().XYZ(), 1., 0., 0.);
  EXPECT_FALSE(anInPlane.Direct());

  // A half-turn about an axis is a rotation: the handedness stays.
  const gp_Ax3 anAboutOX = aF.Mirrored(gp_Ax1(gp_Pnt(), gp_Dir(1., 0., 0.)));
  expectXYZ(anAboutOX.Location().XYZ(), 1., -2., -3.);
  expectXYZ(anAboutOX.Direction().XYZ(), 0., 0., -1.);
  EXPECT_TRUE(anAboutOX.Direct());
}

TEST(gp_Ax3, TranslationsMoveOnlyTheLocation)
{
  const gp_Ax3 aF;
  expectXYZ(aF.Translated(gp_Vec(1., 2., 3.)).Location().XYZ(), 1., 2., 3.);
  expectXYZ(aF.Translated(gp_Pnt(1., 1., 1.), gp_Pnt(2., 2., 2.)).Location().XYZ(), 1., 1., 1.);
  const gp_Ax3 aScaled = aF.Scaled(gp_Pnt(), -2.);
  EXPECT_FALSE(aScaled.Direct());
}

TEST(gp_Ax3, JsonRoundTripKeepsAnIndirectFrame)
{
  gp_Ax3 aF(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.), gp_Dir(1., 0., 0.));
  aF.ZReverse();
  std::stringstream aStream;
  aF.DumpJson(aStream);
  gp_Ax3 aRead;
  Standard_Integer aPos = 1;
  ASSERT_TRUE(aRead.InitFromJson(aStream, aPos));
  EXPECT_FALSE(aRead.Direct());
  expectXYZ(aRead.Direction().XYZ(), 0., 0., -1.);
  EXPECT_EQ(static_cast<Standard_Integer>(aStream.str().size()) + 1, aPos);

  // A text that stops after two fields is refused; a null main direction throws.
  std::stringstream aShort("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 0]");
  aPos = 1;
  EXPECT_FALSE(aRead.InitFromJson(aShort, aPos));
  EXPECT_EQ(1, aPos);
  std::stringstream aNull("\"Location\": [0, 0, 0], \"Direction\": [0, 0, 0], \"XDirection\": [1, 0, 0], "
                          "\"YDirection\": [0, 1, 0]");
  EXPECT_THROW(aRead.InitFromJson(aNull, aPos), Standard_ConstructionError);
}
