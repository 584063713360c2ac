// TKMath-lite: the out-of-line members of gp_Mat.
//
// The reference compiles this file with its index and construction checks switched off, so
// nothing here throws: indices other than 1 and 2 select the third row or column, and singular
// matrices or null rotation axes give inf and NaN entries.

#include "gp_Mat.hxx"

#include "gp_XYZ.hxx"
#include "TKMathLite_Json.hxx"

#include <cmath>
#include <math.h>

TKMATHLITE_NS_BEGIN

namespace
{
//! Name of the record written by DumpJson.
const char* const kRecordName = "gp_Mat";
const Standard_Integer kEntryCount = 9;

//! Row or column 1..3 to a 0-based index, the reference's way: 1 and 2 are themselves, anything
//! else is the third.
int clampedIndex(const Standard_Integer theIndex)
{
  if (theIndex == 1)
  {
    return 0;
  }
  if (theIndex == 2)
  {
    return 1;
  }
  return 2;
}

//! Sine and cosine of one angle. glibc's sincos runs the very code of its sin and cos (same values,
//! bit for bit): one call instead of two, one argument reduction for large angles. Elsewhere, two calls.
inline void sinCos(const Standard_Real theAngle, Standard_Real& theSin, Standard_Real& theCos)
{
#if defined(__GLIBC__)
  ::sincos(theAngle, &theSin, &theCos);
#else
  theSin = std::sin(theAngle);
  theCos = std::cos(theAngle);
#endif
}
} // namespace

gp_Mat::gp_Mat(const gp_XYZ& theCol1, const gp_XYZ& theCol2, const gp_XYZ& theCol3)
{
  SetCols(theCol1, theCol2, theCol3);
}

void gp_Mat::SetCol(const Standard_Integer theCol, const gp_XYZ& theValue)
{
  const int aCol = clampedIndex(theCol);
  myMat[0][aCol] = theValue.X();
  myMat[1][aCol] = theValue.Y();
  myMat[2][aCol] = theValue.Z();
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
  // n and K^2 = n n^T - I written out below. The axis is not checked (a null one gives NaN).
  const Standard_Real aLength = theAxis.Modulus();
  const gp_XYZ aUnit(theAxis.X() / aLength, theAxis.Y() / aLength, theAxis.Z() / aLength);
  const Standard_Real aA = aUnit.X();
  const Standard_Real aB = aUnit.Y();
  const Standard_Real aC = aUnit.Z();

  Standard_Real aSin = 0.0;
  Standard_Real aCos = 0.0;
  sinCos(theAng, aSin, aCos);
  SetCross(aUnit);
  Multiply(aSin);
  gp_Mat anIdentity;
  anIdentity.SetIdentity();
  Add(anIdentity);

  gp_Mat aSquare(-aC * aC - aB * aB, aA * aB, aA * aC,
                 aA * aB, -aA * aA - aC * aC, aB * aC,
                 aA * aC, aB * aC, -aA * aA - aB * aB);
  const Standard_Real aVersine = 1.0 - aCos;
  aSquare.Multiply(aVersine);
  Add(aSquare);
}

void gp_Mat::SetRow(const Standard_Integer theRow, const gp_XYZ& theValue)
{
  const int aRow = clampedIndex(theRow);
  myMat[aRow][0] = theValue.X();
  myMat[aRow][1] = theValue.Y();
  myMat[aRow][2] = theValue.Z();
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
  const int aCol = clampedIndex(theCol);
  return gp_XYZ(myMat[0][aCol], myMat[1][aCol], myMat[2][aCol]);
}

gp_XYZ gp_Mat::Diagonal() const
{
  return gp_XYZ(myMat[0][0], myMat[1][1], myMat[2][2]);
}

gp_XYZ gp_Mat::Row(const Standard_Integer theRow) const
{
  const int aRow = clampedIndex(theRow);
  return gp_XYZ(myMat[aRow][0], myMat[aRow][1], myMat[aRow][2]);
}

void gp_Mat::Invert()
{
  const Standard_Real (*m)[3] = myMat;
  // The adjugate (transposed cofactors); the negated ones negate the whole difference, so equal
  // products give -0 there.
  Standard_Real anAdj[3][3];
  anAdj[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  anAdj[1][0] = -(m[1][0] * m[2][2] - m[2][0] * m[1][2]);
  anAdj[2][0] = m[1][0] * m[2][1] - m[2][0] * m[1][1];
  anAdj[0][1] = -(m[0][1] * m[2][2] - m[2][1] * m[0][2]);
  anAdj[1][1] = m[0][0] * m[2][2] - m[2][0] * m[0][2];
  anAdj[2][1] = -(m[0][0] * m[2][1] - m[2][0] * m[0][1]);
  anAdj[0][2] = m[0][1] * m[1][2] - m[1][1] * m[0][2];
  anAdj[1][2] = -(m[0][0] * m[1][2] - m[1][0] * m[0][2]);
  anAdj[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];

  // Expansion along the first row; no test of it at all.
  const Standard_Real aDet = m[0][0] * anAdj[0][0] + m[0][1] * anAdj[1][0] + m[0][2] * anAdj[2][0];
  const Standard_Real aRecip = 1.0 / aDet;
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMat[aRow][aCol] = anAdj[aRow][aCol] * aRecip;
    }
  }
}

gp_Mat gp_Mat::Inverted() const
{
  gp_Mat anInverse(*this);
  anInverse.Invert();
  return anInverse;
}

void gp_Mat::Power(const Standard_Integer N)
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
