// TKMath-lite: the out-of-line members of gp_Mat.
//
// The reference compiles this file with its index and construction checks switched off, so
// nothing here throws: indices other than 1 and 2 select the third row or column, and singular
// matrices or null rotation axes give inf and NaN entries.

#include "gp_Mat.hxx"

#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"
#include "TKMathLite_SinCos.hxx"

#include <cmath>
#include <math.h>

TKMATHLITE_NS_BEGIN

namespace
{
//! Name of the record written by DumpJson.
const char* const kRecordName = "gp_Mat";
const Standard_Integer kEntryCount = 9;

//! The inverse of theM into theInv: the adjugate (transposed cofactors; the negated ones negate the
//! whole difference, so equal products give -0 there) times 1 / det, det expanded along the first
//! row and not tested at all. All nine entries are read into locals before the first is written, so
//! theInv may be theM, and nothing written is read back.
//! Forced inline: a link-time-optimised program can run out of inlining budget before it reaches this
//! (the benchmark binary does), and the call would pass both matrices through memory.
TKMATHLITE_ALWAYS_INLINE void invertEntries(const Standard_Real theM[3][3], Standard_Real theInv[3][3])
{
  const Standard_Real aM00 = theM[0][0];
  const Standard_Real aM01 = theM[0][1];
  const Standard_Real aM02 = theM[0][2];
  const Standard_Real aM10 = theM[1][0];
  const Standard_Real aM11 = theM[1][1];
  const Standard_Real aM12 = theM[1][2];
  const Standard_Real aM20 = theM[2][0];
  const Standard_Real aM21 = theM[2][1];
  const Standard_Real aM22 = theM[2][2];

  const Standard_Real anAdj00 = aM11 * aM22 - aM12 * aM21;
  const Standard_Real anAdj10 = -(aM10 * aM22 - aM20 * aM12);
  const Standard_Real anAdj20 = aM10 * aM21 - aM20 * aM11;
  const Standard_Real anAdj01 = -(aM01 * aM22 - aM21 * aM02);
  const Standard_Real anAdj11 = aM00 * aM22 - aM20 * aM02;
  const Standard_Real anAdj21 = -(aM00 * aM21 - aM20 * aM01);
  const Standard_Real anAdj02 = aM01 * aM12 - aM11 * aM02;
  const Standard_Real anAdj12 = -(aM00 * aM12 - aM10 * aM02);
  const Standard_Real anAdj22 = aM00 * aM11 - aM01 * aM10;

  const Standard_Real aDet = aM00 * anAdj00 + aM01 * anAdj10 + aM02 * anAdj20;
  const Standard_Real aRecip = 1.0 / aDet;
  theInv[0][0] = anAdj00 * aRecip;
  theInv[0][1] = anAdj01 * aRecip;
  theInv[0][2] = anAdj02 * aRecip;
  theInv[1][0] = anAdj10 * aRecip;
  theInv[1][1] = anAdj11 * aRecip;
  theInv[1][2] = anAdj12 * aRecip;
  theInv[2][0] = anAdj20 * aRecip;
  theInv[2][1] = anAdj21 * aRecip;
  theInv[2][2] = anAdj22 * aRecip;
}
} // namespace

gp_Mat::gp_Mat(const gp_XYZ& theCol1, const gp_XYZ& theCol2, const gp_XYZ& theCol3)
{
  SetCols(theCol1, theCol2, theCol3);
}

void gp_Mat::SetCol(const Standard_Integer theCol, const gp_XYZ& theValue)
{
  // A branch per index (1, 2, anything else: the third, the reference's way) rather than a computed one:
  // each branch stores to fixed offsets.
  if (theCol == 1)
  {
    myMat[0][0] = theValue.X();
    myMat[1][0] = theValue.Y();
    myMat[2][0] = theValue.Z();
  }
  else if (theCol == 2)
  {
    myMat[0][1] = theValue.X();
    myMat[1][1] = theValue.Y();
    myMat[2][1] = theValue.Z();
  }
  else
  {
    myMat[0][2] = theValue.X();
    myMat[1][2] = theValue.Y();
    myMat[2][2] = theValue.Z();
  }
}

void gp_Mat::SetCols(const gp_XYZ& theCol1, const gp_XYZ& theCol2, const gp_XYZ& theCol3)
{
  const gp_XYZ* aCols[3] = {&theCol1, &theCol2, &theCol3};
  for (int aCol = 0; aCol < 3; ++aCol)
  {
    myMat[0][aCol] = aCols[aCol]->X();
    myMat[1][aCol] = aCols[aCol]->Y();
    myMat[2][aCol] = aCols[aCol]->Z();
  }
}

void gp_Mat::SetCross(const gp_XYZ& theRef)
{
  const Standard_Real aX = theRef.X();
  const Standard_Real aY = theRef.Y();
  const Standard_Real aZ = theRef.Z();
  myMat[0][0] = 0.0;
  myMat[0][1] = -aZ;
  myMat[0][2] = aY;
  myMat[1][0] = aZ;
  myMat[1][1] = 0.0;
  myMat[1][2] = -aX;
  myMat[2][0] = -aY;
  myMat[2][1] = aX;
  myMat[2][2] = 0.0;
}

void gp_Mat::SetDot(const gp_XYZ& theRef)
{
  const Standard_Real aX = theRef.X();
  const Standard_Real aY = theRef.Y();
  const Standard_Real aZ = theRef.Z();
  myMat[0][0] = aX * aX;
  myMat[1][1] = aY * aY;
  myMat[2][2] = aZ * aZ;
  myMat[0][1] = aX * aY;
  myMat[1][0] = aX * aY;
  myMat[0][2] = aX * aZ;
  myMat[2][0] = aX * aZ;
  myMat[1][2] = aY * aZ;
  myMat[2][1] = aY * aZ;
}

void gp_Mat::SetRotation(const gp_XYZ& theAxis, const Standard_Real theAng)
{
  // Rodrigues: R = I + sin(a) K + (1 - cos(a)) K^2 for the unit axis n, with K the cross matrix of
  // n and K^2 = n n^T - I written out below. The axis is not checked (a null one gives NaN). Entry by
  // entry, as SetCross, Multiply(sin), Add(identity) and Add((K^2) * versine) would leave it:
  // ((K(i,j) sin) + I(i,j)) + P(i,j) versine, each rounded on its own. Computed in locals, written once.
  const Standard_Real aLength = theAxis.Modulus();
  const Standard_Real aA = theAxis.X() / aLength;
  const Standard_Real aB = theAxis.Y() / aLength;
  const Standard_Real aC = theAxis.Z() / aLength;

  Standard_Real aSin = 0.0;
  Standard_Real aCos = 0.0;
  TKMathLite_SinCos::SinCos(theAng, aSin, aCos);
  const Standard_Real aVersine = 1.0 - aCos;

  // The cross matrix has a +0 diagonal, which times sin(a) can be -0 or NaN; adding the identity's
  // +0 off the diagonal turns a -0 there into +0.
  myMat[0][0] = (0.0 * aSin + 1.0) + (-aC * aC - aB * aB) * aVersine;
  myMat[0][1] = (-aC * aSin + 0.0) + (aA * aB) * aVersine;
  myMat[0][2] = (aB * aSin + 0.0) + (aA * aC) * aVersine;
  myMat[1][0] = (aC * aSin + 0.0) + (aA * aB) * aVersine;
  myMat[1][1] = (0.0 * aSin + 1.0) + (-aA * aA - aC * aC) * aVersine;
  myMat[1][2] = (-aA * aSin + 0.0) + (aB * aC) * aVersine;
  myMat[2][0] = (-aB * aSin + 0.0) + (aA * aC) * aVersine;
  myMat[2][1] = (aA * aSin + 0.0) + (aB * aC) * aVersine;
  myMat[2][2] = (0.0 * aSin + 1.0) + (-aA * aA - aB * aB) * aVersine;
}

void gp_Mat::SetRow(const Standard_Integer theRow, const gp_XYZ& theValue)
{
  // As SetCol: 1, 2, anything else the third.
  if (theRow == 1)
  {
    myMat[0][0] = theValue.X();
    myMat[0][1] = theValue.Y();
    myMat[0][2] = theValue.Z();
  }
  else if (theRow == 2)
  {
    myMat[1][0] = theValue.X();
    myMat[1][1] = theValue.Y();
    myMat[1][2] = theValue.Z();
  }
  else
  {
    myMat[2][0] = theValue.X();
    myMat[2][1] = theValue.Y();
    myMat[2][2] = theValue.Z();
  }
}

void gp_Mat::SetRows(const gp_XYZ& theRow1, const gp_XYZ& theRow2, const gp_XYZ& theRow3)
{
  const gp_XYZ* aRows[3] = {&theRow1, &theRow2, &theRow3};
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    myMat[aRow][0] = aRows[aRow]->X();
    myMat[aRow][1] = aRows[aRow]->Y();
    myMat[aRow][2] = aRows[aRow]->Z();
  }
}

gp_XYZ gp_Mat::Column(const Standard_Integer theCol) const
{
  // As SetCol: 1, 2, anything else the third.
  if (theCol == 1)
  {
    return gp_XYZ(myMat[0][0], myMat[1][0], myMat[2][0]);
  }
  if (theCol == 2)
  {
    return gp_XYZ(myMat[0][1], myMat[1][1], myMat[2][1]);
  }
  return gp_XYZ(myMat[0][2], myMat[1][2], myMat[2][2]);
}

gp_XYZ gp_Mat::Diagonal() const { return gp_XYZ(myMat[0][0], myMat[1][1], myMat[2][2]); }

gp_XYZ gp_Mat::Row(const Standard_Integer theRow) const
{
  // As SetCol: 1, 2, anything else the third.
  if (theRow == 1)
  {
    return gp_XYZ(myMat[0][0], myMat[0][1], myMat[0][2]);
  }
  if (theRow == 2)
  {
    return gp_XYZ(myMat[1][0], myMat[1][1], myMat[1][2]);
  }
  return gp_XYZ(myMat[2][0], myMat[2][1], myMat[2][2]);
}

void gp_Mat::Invert() { invertEntries(myMat, myMat); }

gp_Mat gp_Mat::Inverted() const
{
  // Straight into the result: no copy of this inverted in place, no null matrix written first.
  Standard_Real anInv[3][3];
  invertEntries(myMat, anInv);
  return gp_Mat(anInv[0][0], anInv[0][1], anInv[0][2], anInv[1][0], anInv[1][1], anInv[1][2], anInv[2][0], anInv[2][1],
                anInv[2][2]);
}

// Kept out of line: inlined, the caller's own copy of the matrix joins the running square and the
// product in registers, which do not hold them all; the spills cost more than the call (measured:
// 10% more instructions than the reference, against 1% fewer out of line).
Standard_NOINLINE void gp_Mat::Power(const Standard_Integer N)
{
  if (N == 1)
  {
    return;
  }
  if (N == 0)
  {
    SetIdentity();
    return;
  }
  if (N == -1)
  {
    Invert();
    return;
  }
  if (N < 0)
  {
    Invert();
  }
  // |N| - 1 in unsigned arithmetic, so that INT_MIN gives 2^31 - 1 as a wrapping int would.
  const unsigned int aMagnitude = N < 0 ? 0u - static_cast<unsigned int>(N) : static_cast<unsigned int>(N);
  unsigned int aRemaining = aMagnitude - 1u;
  gp_Mat aSquared(*this);
  for (;;)
  {
    if ((aRemaining & 1u) != 0u)
    {
      Multiply(aSquared);
    }
    if (aRemaining == 1u)
    {
      break;
    }
    aSquared.Multiply(aSquared);
    aRemaining >>= 1;
  }
}

void gp_Mat::DumpJson(Standard_OStream& theOStream, Standard_Integer /*theDepth*/) const
{
  TKMathLite_Json::DumpRealValues(theOStream, kRecordName, &myMat[0][0], kEntryCount);
}

TKMATHLITE_NS_END
