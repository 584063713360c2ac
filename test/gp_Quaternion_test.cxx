// TKMath-lite unit tests: gp_Quaternion from first principles (no OCCT involved).

#include <gp_Quaternion.hxx>
#include <Standard_ConstructionError.hxx>
#include <Standard_NullValue.hxx>

#include <gtest/gtest.h>

#include "TestUlp.hxx"

#include <cfloat>
#include <cmath>
#include <string>

namespace
{

// Tolerances only where the bits are not known from first principles: an identity that holds in exact arithmetic
// but not in floating point (q q^-1 = 1, sin^2 + cos^2 = 1), a round trip (matrix, Euler angles) or a bound that
// says what a value means. The half-angle sine and cosine of a rotation are each rounded once; every derived
// quantity is a short chain of roundings of values of magnitude <= 1, so a few DBL_EPSILON bound it. Chains that
// end in atan2 of well-separated arguments get a little more room. Elsewhere the bits are asserted: worked out
// step by step as the member computes them, or exact.
const double kChainTol = 4.0 * DBL_EPSILON;
const double kEulerTol = 16.0 * DBL_EPSILON;

//! |actual - expected| <= theTol, with hex values and the ULP distance in the failure message.
::testing::AssertionResult near(const double theExpected, const double theActual, const double theTol)
{
  if (std::fabs(theActual - theExpected) <= theTol)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << tkml_test::describe(theExpected, theActual) << " (tolerance "
                                       << tkml_test::hex(theTol) << ")";
}

using tkml_test::nearQuat;
using tkml_test::sameQuat;

//! The same rotation: equal up to the overall sign (q and -q rotate alike).
::testing::AssertionResult sameRotation(const gp_Quaternion& theExpected, const gp_Quaternion& theActual,
                                        const double theTol)
{
  if (nearQuat(theExpected, theActual, theTol))
  {
    return ::testing::AssertionSuccess();
  }
  return nearQuat(theExpected.Negated(), theActual, theTol);
}

//! gp_Quaternion::GetMatrix as documented: s = 2 / |q|^2, then the products and the nine sums.
gp_Mat documentedMatrix(const gp_Quaternion& theQ)
{
  const double x = theQ.X(), y = theQ.Y(), z = theQ.Z(), w = theQ.W();
  const double s = 2.0 / (x * x + y * y + z * z + w * w);
  const double x2 = x * s, y2 = y * s, z2 = z * s;
  const double xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
  const double wx = w * x2, wy = w * y2, wz = w * z2;
  return gp_Mat(1.0 - (yy + zz), xy - wz, xz + wy, xy + wz, 1.0 - (xx + zz), yz - wx, xz - wy, yz + wx,
                1.0 - (xx + yy));
}

//! gp_Quaternion::Multiply(gp_Vec) as documented: p = v q* in two Hamilton products, then over |q|^2.
gp_Vec documentedTurn(const gp_Quaternion& theQ, const gp_Vec& theV)
{
  const double x = theQ.X(), y = theQ.Y(), z = theQ.Z(), w = theQ.W();
  const double aPx = theV.X() * w + theV.Z() * y - theV.Y() * z;
  const double aPy = theV.Y() * w + theV.X() * z - theV.Z() * x;
  const double aPz = theV.Z() * w + theV.Y() * x - theV.X() * y;
  const double aPw = theV.X() * x + theV.Y() * y + theV.Z() * z;
  const double aRx = w * aPx + x * aPw + y * aPz - z * aPy;
  const double aRy = w * aPy + y * aPw + z * aPx - x * aPz;
  const double aRz = w * aPz + z * aPw + x * aPy - y * aPx;
  const double anInverse = 1.0 / (x * x + y * y + z * z + w * w);
  return gp_Vec(aRx * anInverse, aRy * anInverse, aRz * anInverse);
}

//! The same three components, bit for bit.
::testing::AssertionResult sameVec(const gp_Vec& theExpected, const gp_Vec& theActual)
{
  return tkml_test::sameCoords(theActual, theExpected.X(), theExpected.Y(), theExpected.Z());
}

gp_Quaternion aboutAxis(const int theAxis, const double theAngle)
{
  return gp_Quaternion(gp_Vec(theAxis == 1 ? 1.0 : 0.0, theAxis == 2 ? 1.0 : 0.0, theAxis == 3 ? 1.0 : 0.0), theAngle);
}

} // namespace

TEST(gp_QuaternionTest, DefaultIsIdentityAndComponentsAreKept)
{
  const gp_Quaternion anIdent;
  EXPECT_EQ(0.0, anIdent.X());
  EXPECT_EQ(0.0, anIdent.Y());
  EXPECT_EQ(0.0, anIdent.Z());
  EXPECT_EQ(1.0, anIdent.W());

  gp_Quaternion aQ(1.5, -2.0, 3.25, -0.5);
  EXPECT_EQ(1.5, aQ.X());
  EXPECT_EQ(-2.0, aQ.Y());
  EXPECT_EQ(3.25, aQ.Z());
  EXPECT_EQ(-0.5, aQ.W());

  aQ.Set(4.0, 5.0, 6.0, 7.0);
  EXPECT_EQ(6.0, aQ.Z());
  gp_Quaternion aCopy;
  aCopy.Set(aQ);
  EXPECT_EQ(7.0, aCopy.W());
  aCopy.SetIdent();
  EXPECT_TRUE(aCopy.IsEqual(anIdent));
}

// The seed document's example: a quarter turn about X as a matrix and as yaw, pitch, roll.
TEST(gp_QuaternionTest, QuarterTurnAboutXMatrixAndYawPitchRoll)
{
  gp_Quaternion aQ;
  aQ.SetVectorAndAngle(gp_Vec(1.0, 0.0, 0.0), M_PI_2);
  // (1 sin(pi/4), 0 sin(pi/4), 0 sin(pi/4), cos(pi/4)): both about sqrt(0.5)
  EXPECT_SAME_BITS(1.0 * std::sin(0.5 * M_PI_2), aQ.X());
  EXPECT_SAME_BITS(0.0, aQ.Y());
  EXPECT_SAME_BITS(0.0, aQ.Z());
  EXPECT_SAME_BITS(std::cos(0.5 * M_PI_2), aQ.W());

  const gp_Mat aM = aQ.GetMatrix();
  const gp_Mat aDocumented = documentedMatrix(aQ);
  const double anExpected[3][3] = {{1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, {0.0, 1.0, 0.0}};
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 3; ++aCol)
    {
      EXPECT_SAME_BITS(aDocumented(aRow, aCol), aM(aRow, aCol)) << "entry (" << aRow << ", " << aCol << ")";
      // and that is the quarter turn
      EXPECT_TRUE(near(anExpected[aRow - 1][aCol - 1], aM(aRow, aCol), kChainTol))
          << "entry (" << aRow << ", " << aCol << ")";
    }
  }

  // a round trip through atan2: a bound
  double aYaw = 1.0, aPitch = 1.0, aRoll = 1.0;
  aQ.GetEulerAngles(gp_YawPitchRoll, aYaw, aPitch, aRoll);
  EXPECT_TRUE(near(0.0, aYaw, kEulerTol));
  EXPECT_TRUE(near(0.0, aPitch, kEulerTol));
  EXPECT_TRUE(near(M_PI_2, aRoll, kEulerTol));
}

TEST(gp_QuaternionTest, ProductWithInverseIsIdentity)
{
  const gp_Quaternion aQ(0.3, -1.7, 2.2, 0.9);
  // bounds: q q^-1 = 1 holds in exact arithmetic only
  EXPECT_TRUE(nearQuat(gp_Quaternion(), aQ.Multiplied(aQ.Inverted()), kChainTol));
  EXPECT_TRUE(nearQuat(gp_Quaternion(), aQ.Inverted() * aQ, kChainTol));

  gp_Quaternion anInv = aQ;
  anInv.Invert();
  EXPECT_TRUE(sameQuat(aQ.Inverted(), anInv));

  // For a unit quaternion the inverse is the conjugate (up to the rounding of the norm: a bound).
  const gp_Quaternion aUnit = aQ.Normalized();
  EXPECT_TRUE(nearQuat(aUnit.Reversed(), aUnit.Inverted(), kChainTol));
}

TEST(gp_QuaternionTest, HamiltonProductOfBasisUnits)
{
  const gp_Quaternion anI(1, 0, 0, 0), aJ(0, 1, 0, 0), aK(0, 0, 1, 0);
  EXPECT_TRUE(sameQuat(aK, anI * aJ));
  EXPECT_TRUE(sameQuat(anI, aJ * aK));
  EXPECT_TRUE(sameQuat(aJ, aK * anI));
  // -k with +0 zeros: each zero component of the product is a sum of +0 products, not the negation of one
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 0, -1, 0), aJ * anI));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 0, 0, -1), anI * anI));

  gp_Quaternion aProd = anI;
  aProd.Multiply(aJ);
  EXPECT_TRUE(sameQuat(aK, aProd));
  aProd = anI;
  aProd *= aJ;
  EXPECT_TRUE(sameQuat(aK, aProd));
}

TEST(gp_QuaternionTest, ComponentWiseArithmetic)
{
  const gp_Quaternion aP(1, 2, 3, 4), aQ(0.5, -1, 2, -3);
  EXPECT_TRUE(sameQuat(gp_Quaternion(1.5, 1, 5, 1), aP.Added(aQ)));
  EXPECT_TRUE(sameQuat(gp_Quaternion(1.5, 1, 5, 1), aP + aQ));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0.5, 3, 1, 7), aP.Subtracted(aQ)));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0.5, 3, 1, 7), aP - aQ));
  EXPECT_TRUE(sameQuat(gp_Quaternion(-1, -2, -3, -4), aP.Negated()));
  EXPECT_TRUE(sameQuat(gp_Quaternion(-1, -2, -3, -4), -aP));
  EXPECT_TRUE(sameQuat(gp_Quaternion(-1, -2, -3, 4), aP.Reversed()));
  EXPECT_TRUE(sameQuat(gp_Quaternion(2, 4, 6, 8), aP.Scaled(2.0)));
  EXPECT_TRUE(sameQuat(gp_Quaternion(2, 4, 6, 8), aP * 2.0));
  EXPECT_EQ(0.5 - 2.0 + 6.0 - 12.0, aP.Dot(aQ));
  EXPECT_EQ(30.0, aP.SquareNorm());
  EXPECT_EQ(std::sqrt(30.0), aP.Norm());

  gp_Quaternion aR = aP;
  aR.Add(aQ);
  EXPECT_TRUE(sameQuat(aP + aQ, aR));
  aR = aP;
  aR += aQ;
  EXPECT_TRUE(sameQuat(aP + aQ, aR));
  aR = aP;
  aR.Subtract(aQ);
  EXPECT_TRUE(sameQuat(aP - aQ, aR));
  aR = aP;
  aR -= aQ;
  EXPECT_TRUE(sameQuat(aP - aQ, aR));
  aR = aP;
  aR.Scale(-0.5);
  EXPECT_TRUE(sameQuat(gp_Quaternion(-0.5, -1, -1.5, -2), aR));
  aR = aP;
  aR *= 3.0;
  EXPECT_TRUE(sameQuat(gp_Quaternion(3, 6, 9, 12), aR));
  aR = aP;
  aR.Reverse();
  EXPECT_TRUE(sameQuat(aP.Reversed(), aR));
}

TEST(gp_QuaternionTest, IsEqualIsExactUpToResolution)
{
  const gp_Quaternion aQ(0.1, 0.2, 0.3, 0.4);
  EXPECT_TRUE(aQ.IsEqual(gp_Quaternion(0.1, 0.2, 0.3, 0.4)));
  // A difference of exactly gp::Resolution() still counts as equal; one ulp of 0.4 does not.
  EXPECT_TRUE(gp_Quaternion(0, 0, 0, 0).IsEqual(gp_Quaternion(0, 0, 0, DBL_MIN)));
  EXPECT_FALSE(aQ.IsEqual(gp_Quaternion(0.1, 0.2, 0.3, std::nextafter(0.4, 1.0))));
  // The same object is equal to itself even when its components are NaN; a copy is not.
  const gp_Quaternion aNaN(NAN, 0, 0, 1);
  EXPECT_TRUE(aNaN.IsEqual(aNaN));
  EXPECT_FALSE(aNaN.IsEqual(gp_Quaternion(NAN, 0, 0, 1)));
}

TEST(gp_QuaternionTest, SetVectorAndAngleIsHalfAngleForm)
{
  const double anAngle = 0.8;
  const gp_Quaternion aQ(gp_Vec(0.0, 3.0, 4.0), anAngle);
  // the axis over its length 5 is (0, 0.6, 0.8) as rounded from 3/5 and 4/5, times sin(0.4)
  EXPECT_SAME_BITS(0.0, aQ.X());
  EXPECT_SAME_BITS(0.6 * std::sin(0.4), aQ.Y());
  EXPECT_SAME_BITS(0.8 * std::sin(0.4), aQ.Z());
  EXPECT_SAME_BITS(std::cos(0.4), aQ.W());
  EXPECT_TRUE(near(1.0, aQ.Norm(), kChainTol)); // sin^2 + cos^2 = 1 up to rounding: a bound
}

TEST(gp_QuaternionTest, GetVectorAndAngleRecoversAxisAndSign)
{
  gp_Vec anAxis;
  double anAngle = 0.0;
  gp_Quaternion(gp_Vec(0, 0, 2), 1.25).GetVectorAndAngle(anAxis, anAngle);
  // documented: v = sqrt(z z) with z = sin(0.625), axis z k with k = 1 / v, angle 2 atan2(v, cos(0.625))
  const double aZ = 1.0 * std::sin(0.5 * 1.25);
  const double aV = std::sqrt(0.0 * 0.0 + 0.0 * 0.0 + aZ * aZ);
  EXPECT_SAME_BITS(0.0, anAxis.X());
  EXPECT_SAME_BITS(aZ * (1.0 / aV), anAxis.Z());
  EXPECT_SAME_BITS(2.0 * std::atan2(aV, std::cos(0.5 * 1.25)), anAngle);
  EXPECT_TRUE(near(1.25, anAngle, kEulerTol)); // and that is 1.25, up to the round trip

  // With w < 0 the angle is taken on the other side: same rotation, axis and angle both flipped.
  const gp_Quaternion aNeg = gp_Quaternion(gp_Vec(0, 0, 1), 1.25).Negated();
  aNeg.GetVectorAndAngle(anAxis, anAngle);
  // documented: w < 0, so the angle is 2 atan2(-v, -w) with the negated components
  EXPECT_SAME_BITS(-aZ * (1.0 / aV), anAxis.Z());
  EXPECT_SAME_BITS(2.0 * std::atan2(-aV, std::cos(0.5 * 1.25)), anAngle);
  EXPECT_SAME_BITS(anAngle, aNeg.GetRotationAngle());
  EXPECT_TRUE(near(-1.25, anAngle, kEulerTol)); // and that is -1.25, up to the round trip

  // No vector part: the axis defaults to Z and the angle to 0, without throwing.
  gp_Quaternion(0, 0, 0, 0).GetVectorAndAngle(anAxis, anAngle);
  EXPECT_EQ(0.0, anAxis.X());
  EXPECT_EQ(0.0, anAxis.Y());
  EXPECT_EQ(1.0, anAxis.Z());
  EXPECT_EQ(0.0, anAngle);
}

TEST(gp_QuaternionTest, GetRotationAngleRange)
{
  EXPECT_EQ(0.0, gp_Quaternion().GetRotationAngle());
  EXPECT_SAME_BITS(M_PI, gp_Quaternion(1, 0, 0, 0).GetRotationAngle()); // 2 atan2(1, 0) = 2 (pi/2 rounded), exact
  // round trips through the rounded axis, sin, cos and atan2: bounds
  EXPECT_TRUE(near(2.0, gp_Quaternion(gp_Vec(1, 1, 1), 2.0).GetRotationAngle(), kEulerTol));
  // Non-unit quaternions give the same angle as their normalized form.
  EXPECT_TRUE(near(2.0, gp_Quaternion(gp_Vec(1, 1, 1), 2.0).Scaled(7.0).GetRotationAngle(), kEulerTol));
}

TEST(gp_QuaternionTest, SetRotationShortestArc)
{
  const gp_Quaternion aQ(gp_Vec(2, 0, 0), gp_Vec(0, 5, 0));
  // documented: (0, 0, 10, 0) normalized is (0, 0, 1, 0) exactly (10 times 0.1 rounds to 1); w + 1 gives
  // (0, 0, 1, 1), normalized by 1 / sqrt(2), one ulp below sqrt(0.5)
  const double aK = 1.0 / std::sqrt(2.0);
  EXPECT_TRUE(sameQuat(gp_Quaternion(0.0 * aK, 0.0 * aK, 1.0 * aK, 1.0 * aK), aQ));
  const gp_Vec aTurned = aQ.Multiply(gp_Vec(1, 0, 0));
  EXPECT_TRUE(sameVec(documentedTurn(aQ, gp_Vec(1, 0, 0)), aTurned));
  EXPECT_TRUE(near(0.0, aTurned.X(), kChainTol)); // and that is (0, 1, 0)
  EXPECT_TRUE(near(1.0, aTurned.Y(), kChainTol));
  EXPECT_TRUE(near(0.0, aTurned.Z(), kChainTol));

  // Equal vectors: no rotation; the cross product is exactly 0, (0, 0, 0, 14) normalizes to the identity.
  EXPECT_TRUE(sameQuat(gp_Quaternion(), gp_Quaternion(gp_Vec(1, 2, 3), gp_Vec(1, 2, 3))));
}

TEST(gp_QuaternionTest, SetRotationOppositeVectorsPicksAnOrthogonalAxis)
{
  // |x| >= |z|: the axis is from ^ Z, here -Y.
  const gp_Quaternion aAboutY(gp_Vec(1, 0, 0), gp_Vec(-1, 0, 0));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, -1, 0, 0), aAboutY));
  // |z| > |x|: the axis is from ^ X, here +Y.
  const gp_Quaternion aAboutY2(gp_Vec(0, 0, 1), gp_Vec(0, 0, -1));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 1, -0.0, 0), aAboutY2)); // (0, from.z, -from.y, w): -(+0) is -0
  const gp_Vec aTurned = aAboutY2 * gp_Vec(0, 0, 1);
  EXPECT_TRUE(sameVec(documentedTurn(aAboutY2, gp_Vec(0, 0, 1)), aTurned));
  EXPECT_SAME_BITS(-1.0, aTurned.Z());

  // With a helper vector the axis is from ^ helper.
  const gp_Quaternion aHelpZ(gp_Vec(1, 0, 0), gp_Vec(-1, 0, 0), gp_Vec(0, 0, 1));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, -1, 0, 0), aHelpZ));
  const gp_Quaternion aHelpY(gp_Vec(1, 0, 0), gp_Vec(-1, 0, 0), gp_Vec(0, 1, 0));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 0, 1, 0), aHelpY));
  // Not opposite: the helper is ignored.
  gp_Quaternion aIgnored;
  aIgnored.SetRotation(gp_Vec(2, 0, 0), gp_Vec(0, 5, 0), gp_Vec(1, 1, 1));
  EXPECT_TRUE(sameQuat(gp_Quaternion(gp_Vec(2, 0, 0), gp_Vec(0, 5, 0)), aIgnored));
}

// Each input is checked to take the intended branch of the matrix conversion before the result is.
TEST(gp_QuaternionTest, SetMatrixOfGetMatrixEveryBranch)
{
  const gp_Quaternion aCases[4] = {
      gp_Quaternion(0.1, -0.2, 0.3, 0.9).Normalized(), gp_Quaternion(0.9, 0.2, -0.3, 0.1).Normalized(),
      gp_Quaternion(-0.2, 0.9, 0.1, 0.3).Normalized(), gp_Quaternion(0.3, -0.1, -0.9, 0.2).Normalized()};
  for (int aCase = 0; aCase < 4; ++aCase)
  {
    const gp_Mat aM = aCases[aCase].GetMatrix();
    const double aTrace = aM(1, 1) + aM(2, 2) + aM(3, 3);
    switch (aCase)
    {
    case 0:
      ASSERT_GT(aTrace, 0.0);
      break;
    case 1:
      ASSERT_LE(aTrace, 0.0);
      ASSERT_TRUE(aM(1, 1) > aM(2, 2) && aM(1, 1) > aM(3, 3));
      break;
    case 2:
      ASSERT_LE(aTrace, 0.0);
      ASSERT_TRUE(aM(2, 2) >= aM(1, 1) && aM(2, 2) > aM(3, 3));
      break;
    default:
      ASSERT_LE(aTrace, 0.0);
      ASSERT_TRUE(aM(3, 3) >= aM(1, 1) && aM(3, 3) >= aM(2, 2));
      break;
    }
    // a round trip through the matrix: a bound
    EXPECT_TRUE(sameRotation(aCases[aCase], gp_Quaternion(aM), kChainTol)) << "case " << aCase;
  }
}

TEST(gp_QuaternionTest, SetMatrixHalfTurnsAndTiesAreExact)
{
  // Identity: trace 3, w = 0.5 * 4 / sqrt(4).
  EXPECT_TRUE(sameQuat(gp_Quaternion(), gp_Quaternion(gp_Mat(1, 0, 0, 0, 1, 0, 0, 0, 1))));
  // Half turns about the axes: trace -1, one diagonal entry +1.
  EXPECT_TRUE(sameQuat(gp_Quaternion(1, 0, 0, 0), gp_Quaternion(gp_Mat(1, 0, 0, 0, -1, 0, 0, 0, -1))));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 1, 0, 0), gp_Quaternion(gp_Mat(-1, 0, 0, 0, 1, 0, 0, 0, -1))));
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 0, 1, 0), gp_Quaternion(gp_Mat(-1, 0, 0, 0, -1, 0, 0, 0, 1))));
  // A tie M11 = M22 > M33 (half turn about (1, 1, 0)) goes to the second-entry branch.
  const gp_Quaternion aTie(gp_Mat(0, 1, 0, 1, 0, 0, 0, 0, -1));
  // documented: (M12 + M21, 1 + M22 - M11 - M33, M23 + M32, M13 - M31) = (2, 2, 0, 0), times 0.5 / sqrt(2)
  const double aTieScale = 0.5 / std::sqrt(2.0);
  EXPECT_TRUE(sameQuat(gp_Quaternion(2.0 * aTieScale, 2.0 * aTieScale, 0.0 * aTieScale, 0.0 * aTieScale), aTie));
  // A three-way tie (-I, no rotation) falls to the last branch; only z is non-zero.
  const gp_Quaternion aMinusI(gp_Mat(-1, 0, 0, 0, -1, 0, 0, 0, -1));
  EXPECT_EQ(0.0, aMinusI.X());
  EXPECT_EQ(0.0, aMinusI.Y());
  EXPECT_EQ(0.5 * 2.0 / std::sqrt(2.0), aMinusI.Z());
}

TEST(gp_QuaternionTest, GetMatrixDividesBySquareNorm)
{
  const gp_Quaternion aUnit = gp_Quaternion(0.3, -0.4, 0.5, 0.6).Normalized();
  const gp_Mat aM = aUnit.GetMatrix();
  const gp_Mat aScaled = aUnit.Scaled(5.0).GetMatrix();
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 3; ++aCol)
    {
      // q and 5 q round differently on the way to the matrix: a bound
      EXPECT_TRUE(near(aM(aRow, aCol), aScaled(aRow, aCol), kChainTol));
    }
  }
  // Orthonormal: row 1 . row 2 = 0, |row 3| = 1.
  // orthonormality holds up to rounding: bounds
  EXPECT_TRUE(near(0.0, aM(1, 1) * aM(2, 1) + aM(1, 2) * aM(2, 2) + aM(1, 3) * aM(2, 3), kChainTol));
  EXPECT_TRUE(near(1.0, aM(3, 1) * aM(3, 1) + aM(3, 2) * aM(3, 2) + aM(3, 3) * aM(3, 3), kChainTol));

  // The zero quaternion has no rotation: 2 / 0 = inf and inf * 0 give NaN entries.
  const gp_Mat aNull = gp_Quaternion(0, 0, 0, 0).GetMatrix();
  EXPECT_TRUE(std::isnan(aNull(1, 1)));
  EXPECT_TRUE(std::isnan(aNull(2, 3)));
}

TEST(gp_QuaternionTest, MultiplyVectorRotates)
{
  const gp_Quaternion aQ(gp_Vec(0, 0, 1), M_PI_2);
  const gp_Vec aV = aQ.Multiply(gp_Vec(2, 0, 7));
  EXPECT_TRUE(sameVec(documentedTurn(aQ, gp_Vec(2, 0, 7)), aV));
  EXPECT_TRUE(sameVec(documentedTurn(aQ.Scaled(3.0), gp_Vec(2, 0, 7)), aQ.Scaled(3.0) * gp_Vec(2, 0, 7)));
  // and that is (0, 2, 7): bounds
  EXPECT_TRUE(near(0.0, aV.X(), 2 * kChainTol));
  EXPECT_TRUE(near(2.0, aV.Y(), 2 * kChainTol));
  EXPECT_TRUE(near(7.0, aV.Z(), 8 * kChainTol));
  // A non-unit quaternion rotates the same: the result is divided by the square norm (up to rounding: bounds).
  const gp_Vec aW = aQ.Scaled(3.0) * gp_Vec(2, 0, 7);
  EXPECT_TRUE(near(aV.Y(), aW.Y(), 2 * kChainTol));
  EXPECT_TRUE(near(aV.Z(), aW.Z(), 8 * kChainTol));
}

TEST(gp_QuaternionTest, StabilizeLengthAndNormalize)
{
  gp_Quaternion aQ(2, -2, 0, 4);
  aQ.StabilizeLength();
  EXPECT_TRUE(sameQuat(gp_Quaternion(0.25, -0.25, 0, 0.5), aQ));

  gp_Quaternion aZero(0, 0, 0, 0);
  aZero.StabilizeLength();
  EXPECT_TRUE(sameQuat(gp_Quaternion(), aZero));

  // Squares that overflow give an infinite norm, and scaling by 1 / inf zeroes every component.
  gp_Quaternion aBig(3e200, 0, 4e200, 0);
  aBig.Normalize();
  EXPECT_TRUE(sameQuat(gp_Quaternion(0, 0, 0, 0), aBig));
  gp_Quaternion aLarge(3e100, 0, 4e100, 0);
  aLarge.Normalize();
  // documented: every component times 1 / sqrt(x x + y y + z z + w w)
  const double aLargeScale = 1.0 / std::sqrt(3e100 * 3e100 + 0.0 * 0.0 + 4e100 * 4e100 + 0.0 * 0.0);
  EXPECT_TRUE(
      sameQuat(gp_Quaternion(3e100 * aLargeScale, 0.0 * aLargeScale, 4e100 * aLargeScale, 0.0 * aLargeScale), aLarge));

  // Below gp::Resolution() the length is stabilized first, so tiny and zero inputs survive.
  gp_Quaternion aTiny(0, 3e-310, 0, 4e-310);
  aTiny.Normalize();
  // documented: divided by |y| + |w| = 7e-310 first (denormals: 3e-310 / 7e-310 is not 3 / 7), then normalized
  const double aSum = 0.0 + 3e-310 + 0.0 + 4e-310;
  const double aY = 3e-310 / aSum, aW = 4e-310 / aSum;
  const double aTinyScale = 1.0 / std::sqrt(0.0 * 0.0 + aY * aY + 0.0 * 0.0 + aW * aW);
  EXPECT_TRUE(sameQuat(
      gp_Quaternion((0.0 / aSum) * aTinyScale, aY * aTinyScale, (0.0 / aSum) * aTinyScale, aW * aTinyScale), aTiny));
  EXPECT_TRUE(sameQuat(gp_Quaternion(), gp_Quaternion(0, 0, 0, 0).Normalized()));
  EXPECT_TRUE(near(1.0, gp_Quaternion(1, 2, 3, 4).Normalized().Norm(), kChainTol)); // |q / |q|| = 1 up to rounding
}

TEST(gp_QuaternionTest, ExceptionPaths)
{
  gp_Quaternion aQ;
  EXPECT_THROW(aQ.SetVectorAndAngle(gp_Vec(0, 0, 0), 1.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Quaternion(gp_Vec(0, 0, 0), 1.0), Standard_ConstructionError);
  EXPECT_THROW(gp_Quaternion(0, 0, 0, 0).GetRotationAngle(), Standard_NullValue);
  // Degenerate inputs that do not throw.
  EXPECT_NO_THROW(gp_Quaternion(0, 0, 0, 0).GetMatrix());
  double anA = 0.0, aB = 0.0, aC = 0.0;
  EXPECT_NO_THROW(gp_Quaternion(0, 0, 0, 0).GetEulerAngles(gp_YawPitchRoll, anA, aB, aC));
  EXPECT_TRUE(std::isnan(aB));
  EXPECT_NO_THROW(gp_Quaternion(gp_Vec(0, 0, 0), gp_Vec(1, 0, 0)));
}

namespace
{

//! One Euler convention as its name reads: the three axes in the order the angles apply, and
//! whether they are the fixed axes (extrinsic) or the moving ones (intrinsic).
struct EulerCase
{
  gp_EulerSequence seq;
  const char* name;
  int axes[3];
  bool isExtrinsic;
};

const EulerCase kEulerCases[] = {
    {gp_EulerAngles, "EulerAngles", {3, 1, 3}, false},     {gp_YawPitchRoll, "YawPitchRoll", {3, 2, 1}, false},
    {gp_Extrinsic_XYZ, "Extrinsic_XYZ", {1, 2, 3}, true},  {gp_Extrinsic_XZY, "Extrinsic_XZY", {1, 3, 2}, true},
    {gp_Extrinsic_YZX, "Extrinsic_YZX", {2, 3, 1}, true},  {gp_Extrinsic_YXZ, "Extrinsic_YXZ", {2, 1, 3}, true},
    {gp_Extrinsic_ZXY, "Extrinsic_ZXY", {3, 1, 2}, true},  {gp_Extrinsic_ZYX, "Extrinsic_ZYX", {3, 2, 1}, true},
    {gp_Intrinsic_XYZ, "Intrinsic_XYZ", {1, 2, 3}, false}, {gp_Intrinsic_XZY, "Intrinsic_XZY", {1, 3, 2}, false},
    {gp_Intrinsic_YZX, "Intrinsic_YZX", {2, 3, 1}, false}, {gp_Intrinsic_YXZ, "Intrinsic_YXZ", {2, 1, 3}, false},
    {gp_Intrinsic_ZXY, "Intrinsic_ZXY", {3, 1, 2}, false}, {gp_Intrinsic_ZYX, "Intrinsic_ZYX", {3, 2, 1}, false},
    {gp_Extrinsic_XYX, "Extrinsic_XYX", {1, 2, 1}, true},  {gp_Extrinsic_XZX, "Extrinsic_XZX", {1, 3, 1}, true},
    {gp_Extrinsic_YZY, "Extrinsic_YZY", {2, 3, 2}, true},  {gp_Extrinsic_YXY, "Extrinsic_YXY", {2, 1, 2}, true},
    {gp_Extrinsic_ZYZ, "Extrinsic_ZYZ", {3, 2, 3}, true},  {gp_Extrinsic_ZXZ, "Extrinsic_ZXZ", {3, 1, 3}, true},
    {gp_Intrinsic_XYX, "Intrinsic_XYX", {1, 2, 1}, false}, {gp_Intrinsic_XZX, "Intrinsic_XZX", {1, 3, 1}, false},
    {gp_Intrinsic_YZY, "Intrinsic_YZY", {2, 3, 2}, false}, {gp_Intrinsic_YXY, "Intrinsic_YXY", {2, 1, 2}, false},
    {gp_Intrinsic_ZXZ, "Intrinsic_ZXZ", {3, 1, 3}, false}, {gp_Intrinsic_ZYZ, "Intrinsic_ZYZ", {3, 2, 3}, false},
};

bool isProperEuler(const EulerCase& theCase) { return theCase.axes[0] == theCase.axes[2]; }

//! A proper order whose second axis is not the cyclic successor of the first (X-Z-X, Y-X-Y,
//! Z-Y-Z): its middle angle comes back in (-pi, 0) rather than (0, pi).
bool isOddProper(const EulerCase& theCase)
{
  return isProperEuler(theCase) && (theCase.axes[1] - theCase.axes[0] + 3) % 3 == 2;
}

//! The rotation the convention describes, built from elementary rotations: fixed axes compose
//! right to left (the first rotation applies first), moving axes left to right.
gp_Quaternion composeElementary(const EulerCase& theCase, const double theA, const double theB, const double theC)
{
  const gp_Quaternion aFirst = aboutAxis(theCase.axes[0], theA);
  const gp_Quaternion aSecond = aboutAxis(theCase.axes[1], theB);
  const gp_Quaternion aThird = aboutAxis(theCase.axes[2], theC);
  return theCase.isExtrinsic ? aThird * aSecond * aFirst : aFirst * aSecond * aThird;
}

class gp_QuaternionEulerTest : public ::testing::TestWithParam<EulerCase>
{
};

} // namespace

TEST_P(gp_QuaternionEulerTest, SetEulerAnglesComposesElementaryRotations)
{
  const EulerCase& aCase = GetParam();
  gp_Quaternion aQ;
  aQ.SetEulerAngles(aCase.seq, 0.3, 0.4, -0.7);
  // a product of three rounded rotations against the sequence's own formula: a bound
  EXPECT_TRUE(sameRotation(composeElementary(aCase, 0.3, 0.4, -0.7), aQ, kChainTol));
  EXPECT_TRUE(near(1.0, aQ.Norm(), kChainTol));
}

TEST_P(gp_QuaternionEulerTest, RoundTripThroughEulerAngles)
{
  const EulerCase& aCase = GetParam();
  // The middle angle comes back in (-pi/2, pi/2) for three-axis orders and in (0, pi) or (-pi, 0)
  // for proper ones (see isOddProper); inside those ranges the angles themselves round-trip.
  const double aTriples[3][3] = {{0.3, 0.4, -0.7}, {-2.5, 1.2, 2.9}, {3.0, 0.05, -3.0}};
  const double aMiddleSign = isOddProper(aCase) ? -1.0 : 1.0;
  for (int aT = 0; aT < 3; ++aT)
  {
    const double anIn[3] = {aTriples[aT][0], aMiddleSign * aTriples[aT][1], aTriples[aT][2]};
    gp_Quaternion aQ;
    aQ.SetEulerAngles(aCase.seq, anIn[0], anIn[1], anIn[2]);
    double anA = 0.0, aB = 0.0, aC = 0.0;
    aQ.GetEulerAngles(aCase.seq, anA, aB, aC);
    // a round trip through atan2: bounds
    EXPECT_TRUE(near(anIn[0], anA, kEulerTol)) << "triple " << aT << ", alpha";
    EXPECT_TRUE(near(anIn[1], aB, kEulerTol)) << "triple " << aT << ", beta";
    EXPECT_TRUE(near(anIn[2], aC, kEulerTol)) << "triple " << aT << ", gamma";
  }
}

TEST_P(gp_QuaternionEulerTest, GimbalLockZeroesOneAngleAndKeepsTheRotation)
{
  const EulerCase& aCase = GetParam();
  // At the lock the first and third axes coincide: beta = +-pi/2 for three-axis orders, 0 or pi
  // for proper ones.
  const double aLocks[2] = {isProperEuler(aCase) ? 0.0 : M_PI_2, isProperEuler(aCase) ? M_PI : -M_PI_2};
  for (int aL = 0; aL < 2; ++aL)
  {
    gp_Quaternion aQ;
    aQ.SetEulerAngles(aCase.seq, 0.3, aLocks[aL], -0.7);
    double anA = 1.0, aB = 1.0, aC = 1.0;
    aQ.GetEulerAngles(aCase.seq, anA, aB, aC);
    // The branch: exactly one angle is a hard zero, the last for extrinsic orders, the first for
    // intrinsic ones, although neither input angle was zero.
    if (aCase.isExtrinsic)
    {
      EXPECT_EQ(0.0, aC) << "lock " << aL;
    }
    else
    {
      EXPECT_EQ(0.0, anA) << "lock " << aL;
    }
    // a round trip through atan2 at the lock: bounds
    EXPECT_TRUE(near(std::fabs(aLocks[aL]), std::fabs(aB), kEulerTol)) << "lock " << aL;
    gp_Quaternion aBack;
    aBack.SetEulerAngles(aCase.seq, anA, aB, aC);
    EXPECT_TRUE(sameRotation(aQ, aBack, kEulerTol)) << "lock " << aL;
  }
}

TEST_P(gp_QuaternionEulerTest, MatrixRoundTrip)
{
  const EulerCase& aCase = GetParam();
  gp_Quaternion aQ;
  aQ.SetEulerAngles(aCase.seq, -1.1, 0.7, 2.0);
  // a round trip through the matrix: a bound
  EXPECT_TRUE(sameRotation(aQ, gp_Quaternion(aQ.GetMatrix()), kChainTol));
}

INSTANTIATE_TEST_SUITE_P(AllSequences, gp_QuaternionEulerTest, ::testing::ValuesIn(kEulerCases),
                         [](const ::testing::TestParamInfo<EulerCase>& theInfo)
                         { return std::string(theInfo.param.name); });

TEST(gp_QuaternionTest, AliasesAndValuesOutsideTheEnumeration)
{
  const gp_EulerSequence anAliases[2][2] = {{gp_EulerAngles, gp_Intrinsic_ZXZ}, {gp_YawPitchRoll, gp_Intrinsic_ZYX}};
  for (int anAlias = 0; anAlias < 2; ++anAlias)
  {
    gp_Quaternion aP, aQ;
    aP.SetEulerAngles(anAliases[anAlias][0], 0.3, 0.4, -0.7);
    aQ.SetEulerAngles(anAliases[anAlias][1], 0.3, 0.4, -0.7);
    EXPECT_TRUE(sameQuat(aP, aQ));
  }
  EXPECT_EQ(0, static_cast<int>(gp_EulerAngles));
  EXPECT_EQ(25, static_cast<int>(gp_Intrinsic_ZYZ));
  EXPECT_EQ(18, static_cast<int>(gp_Extrinsic_ZYZ));

  gp_Quaternion aRef;
  aRef.SetEulerAngles(gp_EulerAngles, 0.3, 0.4, -0.7);
  double aRefA = 0.0, aRefB = 0.0, aRefC = 0.0;
  aRef.GetEulerAngles(gp_EulerAngles, aRefA, aRefB, aRefC);
  const int anOutside[4] = {-1, 26, 27, 1000};
  for (int anO = 0; anO < 4; ++anO)
  {
    const gp_EulerSequence aSeq = static_cast<gp_EulerSequence>(anOutside[anO]);
    gp_Quaternion aQ;
    aQ.SetEulerAngles(aSeq, 0.3, 0.4, -0.7);
    EXPECT_TRUE(sameQuat(aRef, aQ)) << "value " << anOutside[anO];
    double anA = 0.0, aB = 0.0, aC = 0.0;
    aRef.GetEulerAngles(aSeq, anA, aB, aC);
    EXPECT_SAME_BITS(aRefA, anA);
    EXPECT_SAME_BITS(aRefB, aB);
    EXPECT_SAME_BITS(aRefC, aC);
  }
}
