// TKMath-lite: gp_Quaternion, the members compiled into the library.

#include "gp_Quaternion.hxx"
#include "TKMathLite_Checked.hxx"
#include "TKMathLite_SinCos.hxx"
#include "TKMathLite_Forwarding.hxx"

#include <float.h>
#include <math.h>

// Normalize(), SetMatrix(), GetMatrix() and GetVectorAndAngle() read the components one by one and write them in
// pairs (TKMathLite_Forwarding.hxx): their callers write and then read them, in the same loop.

TKMATHLITE_NS_BEGIN

namespace
{

//! Below this cos(beta) (in GetEulerAngles) the first and third rotation axes are taken as
//! coincident (gimbal lock): one angle is then undetermined and set to zero.
const double kGimbalEps = 16.0 * DBL_EPSILON;

//! How one Euler convention maps onto the generic three-rotation scheme: the first axis (1..3),
//! whether the axis cycle is odd (i, k, j instead of i, j, k), whether the first axis comes back
//! as the third, and whether the rotations are about the fixed frame. aJ and aK are the other two
//! axes, derived from aI and the parity.
struct EulerScheme
{
  int aI;
  int aJ;
  int aK;
  bool isOdd;
  bool isTwoAxes;
  bool isExtrinsic;

  EulerScheme(const int theFirst, const bool theOdd, const bool theTwoAxes, const bool theExtrinsic)
      : aI(theFirst), aJ(1 + (theFirst + (theOdd ? 1 : 0)) % 3), aK(1 + (theFirst + (theOdd ? 0 : 1)) % 3),
        isOdd(theOdd), isTwoAxes(theTwoAxes), isExtrinsic(theExtrinsic)
  {
  }
};

//! The scheme of theOrder; anything outside the enumeration is read as gp_EulerAngles.
EulerScheme schemeOf(const gp_EulerSequence theOrder)
{
  switch (theOrder)
  {
  case gp_Extrinsic_XYZ:
    return EulerScheme(1, false, false, true);
  case gp_Extrinsic_XZY:
    return EulerScheme(1, true, false, true);
  case gp_Extrinsic_YZX:
    return EulerScheme(2, false, false, true);
  case gp_Extrinsic_YXZ:
    return EulerScheme(2, true, false, true);
  case gp_Extrinsic_ZXY:
    return EulerScheme(3, false, false, true);
  case gp_Extrinsic_ZYX:
    return EulerScheme(3, true, false, true);

  case gp_Intrinsic_XYZ:
    return EulerScheme(3, true, false, false);
  case gp_Intrinsic_XZY:
    return EulerScheme(2, false, false, false);
  case gp_Intrinsic_YZX:
    return EulerScheme(1, true, false, false);
  case gp_Intrinsic_YXZ:
    return EulerScheme(3, false, false, false);
  case gp_Intrinsic_ZXY:
    return EulerScheme(2, true, false, false);
  case gp_YawPitchRoll:
  case gp_Intrinsic_ZYX:
    return EulerScheme(1, false, false, false);

  case gp_Extrinsic_XYX:
    return EulerScheme(1, false, true, true);
  case gp_Extrinsic_XZX:
    return EulerScheme(1, true, true, true);
  case gp_Extrinsic_YZY:
    return EulerScheme(2, false, true, true);
  case gp_Extrinsic_YXY:
    return EulerScheme(2, true, true, true);
  case gp_Extrinsic_ZXZ:
    return EulerScheme(3, false, true, true);
  case gp_Extrinsic_ZYZ:
    return EulerScheme(3, true, true, true);

  case gp_Intrinsic_XYX:
    return EulerScheme(1, false, true, false);
  case gp_Intrinsic_XZX:
    return EulerScheme(1, true, true, false);
  case gp_Intrinsic_YZY:
    return EulerScheme(2, false, true, false);
  case gp_Intrinsic_YXY:
    return EulerScheme(2, true, true, false);
  case gp_Intrinsic_ZYZ:
    return EulerScheme(3, true, true, false);

  case gp_EulerAngles:
  case gp_Intrinsic_ZXZ:
  default:
    return EulerScheme(3, false, true, false);
  }
}

//! The rotation matrix of the quaternion (theX, theY, theZ, theW), row by row, into theM. Dividing by
//! the square norm makes it a rotation for any non-zero quaternion. GetMatrix and GetEulerAngles
//! share it, so they see the same bits.
inline void rotationEntries(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ,
                            const Standard_Real theW, Standard_Real theM[3][3])
{
  const Standard_Real aTwoOverSq = 2.0 / (theX * theX + theY * theY + theZ * theZ + theW * theW);
  const Standard_Real aX2 = theX * aTwoOverSq;
  const Standard_Real aY2 = theY * aTwoOverSq;
  const Standard_Real aZ2 = theZ * aTwoOverSq;

  const Standard_Real aXX = theX * aX2;
  const Standard_Real aXY = theX * aY2;
  const Standard_Real aXZ = theX * aZ2;
  const Standard_Real aYY = theY * aY2;
  const Standard_Real aYZ = theY * aZ2;
  const Standard_Real aZZ = theZ * aZ2;
  const Standard_Real aWX = theW * aX2;
  const Standard_Real aWY = theW * aY2;
  const Standard_Real aWZ = theW * aZ2;

  theM[0][0] = 1.0 - (aYY + aZZ);
  theM[0][1] = aXY - aWZ;
  theM[0][2] = aXZ + aWY;
  theM[1][0] = aXY + aWZ;
  theM[1][1] = 1.0 - (aXX + aZZ);
  theM[1][2] = aYZ - aWX;
  theM[2][0] = aXZ - aWY;
  theM[2][1] = aYZ + aWX;
  theM[2][2] = 1.0 - (aXX + aYY);
}

//! Normalize() on four components held in locals, with the same steps: the norm through the checked
//! Sqrt; below gp::Resolution() first StabilizeLength() (the zero quaternion becomes the identity) and
//! the new norm; then every component times 1 / norm. The callers write their object once at the end.
inline void normalizeComponents(Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ, Standard_Real& theW)
{
  Standard_Real aNorm = TKMathLite_Checked::Sqrt(theX * theX + theY * theY + theZ * theZ + theW * theW);
  if (aNorm < gp::Resolution())
  {
    gp_Quaternion aStable(theX, theY, theZ, theW);
    aStable.StabilizeLength();
    theX = aStable.X();
    theY = aStable.Y();
    theZ = aStable.Z();
    theW = aStable.W();
    aNorm = TKMathLite_Checked::Sqrt(aStable.SquareNorm());
  }
  const Standard_Real anInvNorm = 1.0 / aNorm;
  theX *= anInvNorm;
  theY *= anInvNorm;
  theZ *= anInvNorm;
  theW *= anInvNorm;
}

//! The signed angle of a rotation whose vector part has length theSinPart and scalar part theW:
//! twice the half angle, taken on the side of w >= 0 so that the result lies in [-pi, pi].
Standard_Real angleFromHalves(const Standard_Real theSinPart, const Standard_Real theW)
{
  if (theW < 0.0)
  {
    return 2.0 * TKMathLite_Checked::ATan2(-theSinPart, -theW);
  }
  return 2.0 * TKMathLite_Checked::ATan2(theSinPart, theW);
}

//! Both SetRotation overloads, the half-way quaternion trick: (from x to, from . to) is the double rotation
//! scaled by |from||to|; adding 1 to w after normalizing halves the angle. The cross product, dot product
//! and normalization are those of gp_Vec and Normalize(). When w is then at most gp::Resolution() (opposite
//! vectors), theOppositeAxis(fx, fy, fz, x, y, z) replaces the vector part by an axis orthogonal to from;
//! the result is normalized once more. The components stay in locals until the one write at the end.
template <typename TheOppositeAxis>
TKMATHLITE_ALWAYS_INLINE void setRotationBetween(gp_Quaternion& theQ, const gp_Vec& theVecFrom, const gp_Vec& theVecTo,
                                                 const TheOppositeAxis& theOppositeAxis)
{
  const Standard_Real aFx = theVecFrom.X();
  const Standard_Real aFy = theVecFrom.Y();
  const Standard_Real aFz = theVecFrom.Z();
  const Standard_Real aTx = theVecTo.X();
  const Standard_Real aTy = theVecTo.Y();
  const Standard_Real aTz = theVecTo.Z();
  Standard_Real aX = aFy * aTz - aFz * aTy;
  Standard_Real aY = aFz * aTx - aFx * aTz;
  Standard_Real aZ = aFx * aTy - aFy * aTx;
  Standard_Real aW = aFx * aTx + aFy * aTy + aFz * aTz;
  normalizeComponents(aX, aY, aZ, aW);
  aW += 1.0;
  if (aW <= gp::Resolution())
  {
    theOppositeAxis(aFx, aFy, aFz, aX, aY, aZ);
  }
  normalizeComponents(aX, aY, aZ, aW);
  theQ.Set(aX, aY, aZ, aW);
}
} // namespace

Standard_Boolean gp_Quaternion::IsEqual(const gp_Quaternion& theOther) const
{
  if (this == &theOther)
  {
    return Standard_True;
  }
  const Standard_Real aTol = gp::Resolution();
  return Abs(myX - theOther.myX) <= aTol && Abs(myY - theOther.myY) <= aTol && Abs(myZ - theOther.myZ) <= aTol &&
         Abs(myW - theOther.myW) <= aTol;
}

void gp_Quaternion::SetRotation(const gp_Vec& theVecFrom, const gp_Vec& theVecTo)
{
  setRotationBetween(*this, theVecFrom, theVecTo,
                     [](const Standard_Real theFx, const Standard_Real theFy, const Standard_Real theFz,
                        Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ)
                     {
                       // Any axis orthogonal to theVecFrom will do; pick the better conditioned one.
                       if (theFz * theFz > theFx * theFx)
                       {
                         theX = 0.0;
                         theY = theFz;
                         theZ = -theFy;
                       }
                       else
                       {
                         theX = theFy;
                         theY = -theFx;
                         theZ = 0.0;
                       }
                     });
}

void gp_Quaternion::SetRotation(const gp_Vec& theVecFrom, const gp_Vec& theVecTo, const gp_Vec& theHelpCrossVec)
{
  setRotationBetween(*this, theVecFrom, theVecTo,
                     [&theHelpCrossVec](const Standard_Real theFx, const Standard_Real theFy, const Standard_Real theFz,
                                        Standard_Real& theX, Standard_Real& theY, Standard_Real& theZ)
                     {
                       // The caller's helper fixes the plane of the half turn (from x help).
                       const Standard_Real aHx = theHelpCrossVec.X();
                       const Standard_Real aHy = theHelpCrossVec.Y();
                       const Standard_Real aHz = theHelpCrossVec.Z();
                       theX = theFy * aHz - theFz * aHy;
                       theY = theFz * aHx - theFx * aHz;
                       theZ = theFx * aHy - theFy * aHx;
                     });
}

void gp_Quaternion::SetVectorAndAngle(const gp_Vec& theAxis, const Standard_Real theAngle)
{
  const gp_Vec aUnit = theAxis.Normalized();
  const Standard_Real aHalf = 0.5 * theAngle;
  Standard_Real aSinHalf = 0.0;
  Standard_Real aCosHalf = 0.0;
  TKMathLite_SinCos::SinCos(aHalf, aSinHalf, aCosHalf);
  Set(aUnit.X() * aSinHalf, aUnit.Y() * aSinHalf, aUnit.Z() * aSinHalf, aCosHalf);
}

void gp_Quaternion::GetVectorAndAngle(gp_Vec& theAxis, Standard_Real& theAngle) const
{
  const Standard_Real aX = TKMathLite_Forwarding::Load(myX);
  const Standard_Real aY = TKMathLite_Forwarding::Load(myY);
  const Standard_Real aZ = TKMathLite_Forwarding::Load(myZ);
  const Standard_Real aVecLen = TKMathLite_Checked::Sqrt(aX * aX + aY * aY + aZ * aZ);
  if (aVecLen > gp::Resolution())
  {
    const Standard_Real anInvLen = 1.0 / aVecLen;
    theAxis.SetCoord(aX * anInvLen, aY * anInvLen, aZ * anInvLen);
    theAngle = angleFromHalves(aVecLen, myW);
  }
  else
  {
    theAxis.SetCoord(0.0, 0.0, 1.0);
    theAngle = 0.0;
  }
}

void gp_Quaternion::SetMatrix(const gp_Mat& theMat)
{
  const Standard_Real aM11 = theMat.Value(1, 1);
  const Standard_Real aM12 = theMat.Value(1, 2);
  const Standard_Real aM13 = theMat.Value(1, 3);
  const Standard_Real aM21 = theMat.Value(2, 1);
  const Standard_Real aM22 = theMat.Value(2, 2);
  const Standard_Real aM23 = theMat.Value(2, 3);
  const Standard_Real aM31 = theMat.Value(3, 1);
  const Standard_Real aM32 = theMat.Value(3, 2);
  const Standard_Real aM33 = theMat.Value(3, 3);

  // Each branch first gets four times the square of the largest component, then the others from
  // it, so the division is by the best conditioned value.
  const Standard_Real aTrace = aM11 + aM22 + aM33;
  Standard_Real aX, aY, aZ, aW, aPivot;
  if (aTrace > 0.0)
  {
    aX = aM32 - aM23;
    aY = aM13 - aM31;
    aZ = aM21 - aM12;
    aW = aPivot = aTrace + 1.0;
  }
  else if (aM11 > aM22 && aM11 > aM33)
  {
    aX = aPivot = 1.0 + aM11 - aM22 - aM33;
    aY = aM12 + aM21;
    aZ = aM13 + aM31;
    aW = aM32 - aM23;
  }
  else if (aM22 > aM33)
  {
    aX = aM12 + aM21;
    aY = aPivot = 1.0 + aM22 - aM11 - aM33;
    aZ = aM23 + aM32;
    aW = aM13 - aM31;
  }
  else
  {
    aX = aM13 + aM31;
    aY = aM23 + aM32;
    aZ = aPivot = 1.0 + aM33 - aM11 - aM22;
    aW = aM21 - aM12;
  }
  if (aPivot < 0.0)
  {
    // The square root throws; the object holds the unscaled components then.
    Set(aX, aY, aZ, aW);
  }
  const Standard_Real aFactor = 0.5 / TKMathLite_Checked::Sqrt(aPivot);
  TKMathLite_Forwarding::StorePair(&myX, aX * aFactor, aY * aFactor);
  TKMathLite_Forwarding::StorePair(&myZ, aZ * aFactor, aW * aFactor);
}

gp_Mat gp_Quaternion::GetMatrix() const
{
  Standard_Real aM[3][3];
  rotationEntries(TKMathLite_Forwarding::Load(myX), TKMathLite_Forwarding::Load(myY), TKMathLite_Forwarding::Load(myZ),
                  TKMathLite_Forwarding::Load(myW), aM);
  gp_Mat aResult;
  TKMathLite_Forwarding::StoreMatrix(aResult, aM);
  return aResult;
}

TKMATHLITE_SCALAR_LOADS void gp_Quaternion::SetEulerAngles(const gp_EulerSequence theOrder,
                                                           const Standard_Real theAlpha, const Standard_Real theBeta,
                                                           const Standard_Real theGamma)
{
  const EulerScheme aScheme = schemeOf(theOrder);

  // Intrinsic rotations are the extrinsic ones in reverse order; an odd cycle flips the middle angle.
  Standard_Real aFirst = theAlpha;
  Standard_Real aMiddle = theBeta;
  Standard_Real aLast = theGamma;
  if (!aScheme.isExtrinsic)
  {
    const Standard_Real aKeep = aFirst;
    aFirst = aLast;
    aLast = aKeep;
  }
  if (aScheme.isOdd)
  {
    aMiddle = -aMiddle;
  }

  const Standard_Real aHalfI = 0.5 * aFirst;
  const Standard_Real aHalfJ = 0.5 * aMiddle;
  const Standard_Real aHalfH = 0.5 * aLast;
  Standard_Real aCosI = 0.0, aCosJ = 0.0, aCosH = 0.0;
  Standard_Real aSinI = 0.0, aSinJ = 0.0, aSinH = 0.0;
  TKMathLite_SinCos::SinCos(aHalfI, aSinI, aCosI);
  TKMathLite_SinCos::SinCos(aHalfJ, aSinJ, aCosJ);
  TKMathLite_SinCos::SinCos(aHalfH, aSinH, aCosH);

  const Standard_Real aCC = aCosI * aCosH;
  const Standard_Real aCS = aCosI * aSinH;
  const Standard_Real aSC = aSinI * aCosH;
  const Standard_Real aSS = aSinI * aSinH;

  // Slot 0 is w, slots 1..3 are x, y, z, so the axis numbers index the array directly.
  Standard_Real aComp[4];
  if (aScheme.isTwoAxes)
  {
    aComp[aScheme.aI] = aCosJ * (aCS + aSC);
    aComp[aScheme.aJ] = aSinJ * (aCC + aSS);
    aComp[aScheme.aK] = aSinJ * (aCS - aSC);
    aComp[0] = aCosJ * (aCC - aSS);
  }
  else
  {
    aComp[aScheme.aI] = aCosJ * aSC - aSinJ * aCS;
    aComp[aScheme.aJ] = aCosJ * aSS + aSinJ * aCC;
    aComp[aScheme.aK] = aCosJ * aCS - aSinJ * aSC;
    aComp[0] = aCosJ * aCC + aSinJ * aSS;
  }
  if (aScheme.isOdd)
  {
    aComp[aScheme.aJ] = -aComp[aScheme.aJ];
  }
  Set(aComp[1], aComp[2], aComp[3], aComp[0]);
}

void gp_Quaternion::GetEulerAngles(const gp_EulerSequence theOrder, Standard_Real& theAlpha, Standard_Real& theBeta,
                                   Standard_Real& theGamma) const
{
  // The entries go into a plain array: the axis numbers below are always 1..3, no index check needed.
  Standard_Real aM[3][3];
  rotationEntries(myX, myY, myZ, myW, aM);
  const auto aMat = [&aM](const int theRow, const int theCol) { return aM[theRow - 1][theCol - 1]; };
  const EulerScheme aScheme = schemeOf(theOrder);
  const int anI = aScheme.aI;
  const int aJ = aScheme.aJ;
  const int aK = aScheme.aK;

  // The outputs are written in this order, so a throw from ATan2 leaves the earlier ones set.
  if (aScheme.isTwoAxes)
  {
    const Standard_Real aSinBeta = std::sqrt(aMat(anI, aJ) * aMat(anI, aJ) + aMat(anI, aK) * aMat(anI, aK));
    if (aSinBeta > kGimbalEps)
    {
      theAlpha = TKMathLite_Checked::ATan2(aMat(anI, aJ), aMat(anI, aK));
      theGamma = TKMathLite_Checked::ATan2(aMat(aJ, anI), -aMat(aK, anI));
    }
    else
    {
      theAlpha = TKMathLite_Checked::ATan2(-aMat(aJ, aK), aMat(aJ, aJ));
      theGamma = 0.0;
    }
    theBeta = TKMathLite_Checked::ATan2(aSinBeta, aMat(anI, anI));
  }
  else
  {
    const Standard_Real aCosBeta = std::sqrt(aMat(anI, anI) * aMat(anI, anI) + aMat(aJ, anI) * aMat(aJ, anI));
    if (aCosBeta > kGimbalEps)
    {
      theAlpha = TKMathLite_Checked::ATan2(aMat(aK, aJ), aMat(aK, aK));
      theGamma = TKMathLite_Checked::ATan2(aMat(aJ, anI), aMat(anI, anI));
    }
    else
    {
      theAlpha = TKMathLite_Checked::ATan2(-aMat(aJ, aK), aMat(aJ, aJ));
      theGamma = 0.0;
    }
    theBeta = TKMathLite_Checked::ATan2(-aMat(aK, anI), aCosBeta);
  }

  if (aScheme.isOdd)
  {
    theAlpha = -theAlpha;
    theBeta = -theBeta;
    theGamma = -theGamma;
  }
  if (!aScheme.isExtrinsic)
  {
    const Standard_Real aKeep = theAlpha;
    theAlpha = theGamma;
    theGamma = aKeep;
  }
}

void gp_Quaternion::StabilizeLength()
{
  const Standard_Real aSum = Abs(myX) + Abs(myY) + Abs(myZ) + Abs(myW);
  if (aSum > 0.0)
  {
    myX /= aSum;
    myY /= aSum;
    myZ /= aSum;
    myW /= aSum;
  }
  else
  {
    SetIdent();
  }
}

TKMATHLITE_SCALAR_LOADS void gp_Quaternion::Normalize()
{
  // Too small a norm to divide by safely is first brought near 1 (the zero quaternion becomes the
  // identity); the components are read once and written once.
  Standard_Real aX = myX;
  Standard_Real aY = myY;
  Standard_Real aZ = myZ;
  Standard_Real aW = myW;
  normalizeComponents(aX, aY, aZ, aW);
  TKMathLite_Forwarding::StorePair(&myX, aX, aY);
  TKMathLite_Forwarding::StorePair(&myZ, aZ, aW);
}

Standard_Real gp_Quaternion::GetRotationAngle() const
{
  const Standard_Real aVecLen = TKMathLite_Checked::Sqrt(myX * myX + myY * myY + myZ * myZ);
  return angleFromHalves(aVecLen, myW);
}

gp_Vec gp_Quaternion::Multiply(const gp_Vec& theVec) const
{
  const Standard_Real aVx = theVec.X();
  const Standard_Real aVy = theVec.Y();
  const Standard_Real aVz = theVec.Z();

  // First product: the pure quaternion v against this one.
  const Standard_Real aPx = aVx * myW + aVz * myY - aVy * myZ;
  const Standard_Real aPy = aVy * myW + aVx * myZ - aVz * myX;
  const Standard_Real aPz = aVz * myW + aVy * myX - aVx * myY;
  const Standard_Real aPw = aVx * myX + aVy * myY + aVz * myZ;

  // Second product: this one against the first, vector part only.
  const Standard_Real aRx = myW * aPx + myX * aPw + myY * aPz - myZ * aPy;
  const Standard_Real aRy = myW * aPy + myY * aPw + myZ * aPx - myX * aPz;
  const Standard_Real aRz = myW * aPz + myZ * aPw + myX * aPy - myY * aPx;

  return gp_Vec(aRx, aRy, aRz) * (1.0 / SquareNorm());
}

TKMATHLITE_NS_END
