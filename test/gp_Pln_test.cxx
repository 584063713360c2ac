// TKMath-lite unit tests: gp_Pln, from first principles.
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Lin.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <sstream>
#include <string>

#include "TestUlp.hxx"

namespace
{
//! Normalising a vector and crossing unit vectors round each coordinate once or twice.
const double kFrameRoundOff = 4.0 * DBL_EPSILON;

//! Checks that X, Y and the normal of theP are unit vectors, pairwise orthogonal, and X x Y = +-N.
void expectOrthonormal(const gp_Pln& theP)
{
  const gp_Ax3& aF = theP.Position();
  EXPECT_NEAR(1., aF.XDirection().XYZ().Modulus(), kFrameRoundOff);
  EXPECT_NEAR(1., aF.YDirection().XYZ().Modulus(), kFrameRoundOff);
  EXPECT_NEAR(0., aF.XDirection().Dot(aF.Direction()), kFrameRoundOff);
  EXPECT_NEAR(0., aF.YDirection().Dot(aF.Direction()), kFrameRoundOff);
  EXPECT_NEAR(0., aF.XDirection().Dot(aF.YDirection()), kFrameRoundOff);
}

void coefficientsOf(const gp_Pln& theP, double theABCD[4])
{
  theP.Coefficients(theABCD[0], theABCD[1], theABCD[2], theABCD[3]);
}
} // namespace

TEST(gp_Pln, DefaultIsTheXYPlane)
{
  const gp_Pln aP;
  double aC[4];
  coefficientsOf(aP, aC);
  EXPECT_EQ(0., aC[0]);
  EXPECT_EQ(0., aC[1]);
  EXPECT_EQ(1., aC[2]);
  EXPECT_SAME_BITS(-0., aC[3]); // -(0*0 + 0*0 + 1*0)
  EXPECT_TRUE(aP.Direct());
  EXPECT_TRUE(tkml_test::sameCoords(aP.XAxis().Direction(), 1., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.YAxis().Direction(), 0., 1., 0.));
}

TEST(gp_Pln, FromPointAndNormalPicksXFromTheTwoLargerComponents)
{
  // The smallest component is Y: X lies in the XZ plane.
  const gp_Pln aP(gp_Pnt(1., 2., 3.), gp_Dir(0., 0., 1.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.Location(), 1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.Position().Direction(), 0., 0., 1.));
  EXPECT_EQ(0., aP.Position().XDirection().Y());
  EXPECT_TRUE(aP.Direct());
  expectOrthonormal(aP);

  // Smallest component X: X lies in the YZ plane; smallest Z: X lies in the XY plane.
  const gp_Pln aQ(gp_Pnt(0., 0., 0.), gp_Dir(0.1, 1., 2.));
  // The frame re-projects X on the plane, which may leave a rounding error where a 0 was built.
  EXPECT_NEAR(0., aQ.Position().XDirection().X(), kFrameRoundOff);
  expectOrthonormal(aQ);
  const gp_Pln aR(gp_Pnt(0., 0., 0.), gp_Dir(-3., 1., 0.5));
  EXPECT_NEAR(0., aR.Position().XDirection().Z(), kFrameRoundOff);
  expectOrthonormal(aR);
}

TEST(gp_Pln, FromCoefficientsSitsOnACoordinateAxis)
{
  // 1x + 2y + 3z + 6 = 0: X is the smallest coefficient and |B| <= |C|, so the origin is on the Z axis.
  const gp_Pln aP(1., 2., 3., 6.);
  EXPECT_TRUE(tkml_test::sameCoords(aP.Location(), 0., 0., -2.));
  EXPECT_NEAR(6. / std::sqrt(14.), aP.Distance(gp_Pnt(0., 0., 0.)), kFrameRoundOff);
  expectOrthonormal(aP);
  double aC[4];
  coefficientsOf(aP, aC);
  EXPECT_NEAR(1. / std::sqrt(14.), aC[0], kFrameRoundOff);
  EXPECT_NEAR(6. / std::sqrt(14.), aC[3], kFrameRoundOff);

  // 4x - 2 = 0 (only A): the origin is on the X axis at x = 0.5.
  const gp_Pln aQ(4., 0., 0., -2.);
  EXPECT_TRUE(tkml_test::sameCoords(aQ.Location(), 0.5, 0., 0.));
  // y = 3 written as 0x - 1y + 0z + 3 = 0: on the Y axis, normal (0, -1, 0).
  const gp_Pln aR(0., -1., 0., 3.);
  EXPECT_TRUE(tkml_test::sameCoords(aR.Location(), 0., 3., 0.));
  EXPECT_EQ(-1., aR.Position().Direction().Y());
}

TEST(gp_Pln, FromCoefficientsRefusesANullNormal)
{
  EXPECT_THROW(gp_Pln(0., 0., 0., 1.), Standard_ConstructionError);
  EXPECT_THROW(gp_Pln(1e-170, 0., 0., 1.), Standard_ConstructionError); // the modulus underflows
  // An overflowing modulus stores a null normal; the frame built on it then throws.
  EXPECT_THROW(gp_Pln(1e300, 0., 0., 1.), Standard_ConstructionError);
}

TEST(gp_Pln, IndirectPlaneTurnsItsCoefficientsRound)
{
  gp_Pln aP(gp_Pnt(0., 0., 2.), gp_Dir(0., 0., 1.));
  aP.VReverse();
  EXPECT_FALSE(aP.Direct());
  double aC[4];
  coefficientsOf(aP, aC);
  EXPECT_EQ(-1., aC[2]);
  EXPECT_EQ(2., aC[3]); // -(-1 * 2)
  aP.UReverse();
  EXPECT_TRUE(aP.Direct());
}

TEST(gp_Pln, Distances)
{
  const gp_Pln aP; // z = 0
  EXPECT_EQ(3., aP.Distance(gp_Pnt(1., 2., -3.)));
  EXPECT_EQ(9., aP.SquareDistance(gp_Pnt(1., 2., -3.)));
  // A line parallel to the plane is at the distance of its origin; any other line meets it.
  const gp_Lin aParallel(gp_Pnt(5., 5., 4.), gp_Dir(1., 0., 0.));
  EXPECT_EQ(4., aP.Distance(aParallel));
  EXPECT_EQ(16., aP.SquareDistance(aParallel));
  EXPECT_EQ(0., aP.Distance(gp_Lin(gp_Pnt(5., 5., 4.), gp_Dir(1., 0., 1.))));
  // The same for planes: parallel (either orientation) or meeting.
  EXPECT_EQ(2., aP.Distance(gp_Pln(gp_Ax3(gp_Pnt(1., 1., -2.), gp_Dir(0., 0., -1.)))));
  EXPECT_EQ(4., aP.SquareDistance(gp_Pln(gp_Ax3(gp_Pnt(1., 1., -2.), gp_Dir(0., 0., -1.)))));
  EXPECT_EQ(0., aP.Distance(gp_Pln(gp_Ax3(gp_Pnt(1., 1., -2.), gp_Dir(0., 1., 0.)))));
}

TEST(gp_Pln, Contains)
{
  const gp_Pln aP;
  EXPECT_TRUE(aP.Contains(gp_Pnt(7., 8., 0.5), 0.5));
  EXPECT_FALSE(aP.Contains(gp_Pnt(7., 8., 0.5), std::nextafter(0.5, 0.)));
  const gp_Lin aInPlane(gp_Pnt(1., 1., 0.), gp_Dir(1., 1., 0.));
  EXPECT_TRUE(aP.Contains(aInPlane, 0., 1e-12));
  // Through the plane: the origin is on it but the direction is not normal to the normal.
  EXPECT_FALSE(aP.Contains(gp_Lin(gp_Pnt(1., 1., 0.), gp_Dir(1., 0., 1.)), 0., 1e-12));
}

TEST(gp_Pln, SettersAndAccessors)
{
  gp_Pln aP;
  aP.SetLocation(gp_Pnt(1., 2., 3.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.Location(), 1., 2., 3.));
  aP.SetAxis(gp_Ax1(gp_Pnt(0., 0., 1.), gp_Dir(0., 1., 0.)));
  EXPECT_TRUE(tkml_test::sameCoords(aP.Axis().Direction(), 0., 1., 0.));
  expectOrthonormal(aP);
  // A new normal along the current X direction: the old Y becomes X, the old normal Y.
  const gp_Dir anOldY = aP.Position().YDirection();
  aP.SetAxis(gp_Ax1(gp_Pnt(0., 0., 0.), aP.Position().XDirection()));
  EXPECT_EQ(anOldY.X(), aP.Position().XDirection().X());
  EXPECT_EQ(anOldY.Y(), aP.Position().XDirection().Y());
  EXPECT_EQ(anOldY.Z(), aP.Position().XDirection().Z());
  EXPECT_EQ(1., aP.Position().YDirection().Y());
  const gp_Ax3 aFrame(gp_Pnt(4., 5., 6.), gp_Dir(1., 0., 0.));
  aP.SetPosition(aFrame);
  EXPECT_TRUE(tkml_test::sameCoords(aP.Position().Location(), 4., 5., 6.));
  EXPECT_TRUE(tkml_test::sameCoords(aP.XAxis().Location(), 4., 5., 6.));
}

TEST(gp_Pln, MirrorsAndMotions)
{
  const gp_Pln aP(gp_Ax3(gp_Pnt(0., 0., 2.), gp_Dir(0., 0., 1.)));
  // Through a point: the normal, X and Y all flip, so the frame changes handedness.
  const gp_Pln aThroughPoint = aP.Mirrored(gp_Pnt(0., 0., 0.));
  EXPECT_TRUE(tkml_test::sameCoords(aThroughPoint.Location(), 0., 0., -2.));
  EXPECT_EQ(-1., aThroughPoint.Axis().Direction().Z());
  EXPECT_EQ(-1., aThroughPoint.Position().XDirection().X());
  EXPECT_FALSE(aThroughPoint.Direct());
  // In the plane z = 1: the location comes to z = 0, the frame changes handedness.
  const gp_Pln aInPlane = aP.Mirrored(gp_Ax2(gp_Pnt(0., 0., 1.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(0., aInPlane.Location().Z());
  EXPECT_FALSE(aInPlane.Direct());
  // About the X axis: a half-turn, the frame stays direct.
  const gp_Pln anAboutAxis = aP.Mirrored(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(-2., anAboutAxis.Location().Z());
  EXPECT_TRUE(anAboutAxis.Direct());

  gp_Pln aCopy = aP;
  aCopy.Mirror(gp_Pnt(0., 0., 0.));
  EXPECT_EQ(-2., aCopy.Location().Z());
  aCopy.Mirror(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)));
  EXPECT_EQ(2., aCopy.Location().Z());
  aCopy.Mirror(gp_Ax2(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)));
  EXPECT_EQ(-2., aCopy.Location().Z());

  EXPECT_EQ(5., aP.Translated(gp_Vec(0., 0., 3.)).Location().Z());
  EXPECT_EQ(3., aP.Translated(gp_Pnt(0., 0., 0.), gp_Pnt(0., 0., 1.)).Location().Z());
  EXPECT_EQ(-4., aP.Scaled(gp_Pnt(0., 0., 0.), -2.).Location().Z());
  EXPECT_NEAR(-2., aP.Rotated(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(1., 0., 0.)), M_PI).Location().Z(), kFrameRoundOff);
  gp_Trsf aT;
  aT.SetTranslation(gp_Vec(1., 0., 0.));
  EXPECT_EQ(1., aP.Transformed(aT).Location().X());
  aCopy = aP;
  aCopy.Translate(gp_Vec(0., 0., 1.));
  aCopy.Translate(gp_Pnt(0., 0., 0.), gp_Pnt(0., 0., 1.));
  aCopy.Scale(gp_Pnt(0., 0., 0.), 0.5);
  aCopy.Transform(aT);
  aCopy.Rotate(gp_Ax1(gp_Pnt(0., 0., 0.), gp_Dir(0., 0., 1.)), M_PI_2);
  EXPECT_NEAR(1., aCopy.Location().Y(), kFrameRoundOff);
  EXPECT_EQ(2., aCopy.Location().Z());
}

TEST(gp_Pln, DumpJsonNestsTheFrame)
{
  std::stringstream aStream;
  gp_Pln().DumpJson(aStream);
  EXPECT_EQ("\"pos\": {\"Location\": [0, 0, 0], \"Direction\": [0, 0, 1], \"XDirection\": [1, 0, 0], "
            "\"YDirection\": [0, 1, 0]}",
            aStream.str());
  // Depth 0 writes nothing, not even a separator.
  std::stringstream aZero;
  aZero << "x";
  gp_Pln().DumpJson(aZero, 0);
  EXPECT_EQ("x", aZero.str());
  // The nested record has the default precision whatever the outer stream asks for, and its fields
  // are separated even in an output-only stream.
  std::ostringstream anOut;
  anOut.precision(17);
  gp_Pln aThird;
  aThird.SetLocation(gp_Pnt(1. / 3., 0., 0.));
  aThird.DumpJson(anOut);
  EXPECT_EQ("\"pos\": {\"Location\": [0.333333, 0, 0], \"Direction\": [0, 0, 1], \"XDirection\": [1, 0, 0], "
            "\"YDirection\": [0, 1, 0]}",
            anOut.str());
  // After other text in a string stream, a separator comes first.
  std::stringstream anAfter;
  anAfter << "\"a\": 1";
  gp_Pln().DumpJson(anAfter);
  EXPECT_EQ(0u, anAfter.str().find("\"a\": 1, \"pos\": {"));
}
