// TKMath-lite: the out-of-line members of gp_Mat2d.
//
// The reference compiles this file with its index and construction checks switched off, so
// nothing here throws: indices other than 1 select the second row or column, and a singular
// matrix inverts to inf and NaN entries.

#include "gp_Mat2d.hxx"

#include "gp_XY.hxx"

TKMATHLITE_NS_BEGIN

namespace
{
//! Row or column 1..2 to a 0-based index, the reference's way: 1 is the first, anything else the second.
int clampedIndex(const Standard_Integer theIndex) { return theIndex == 1 ? 0 : 1; }
} // namespace

gp_Mat2d::gp_Mat2d(const gp_XY& theCol1, const gp_XY& theCol2)
{
  myMat[0][0] = theCol1.X();
  myMat[1][0] = theCol1.Y();
  myMat[0][1] = theCol2.X();
  myMat[1][1] = theCol2.Y();
}

void gp_Mat2d::SetCol(const Standard_Integer theCol, const gp_XY& theValue)
{
  const int aCol = clampedIndex(theCol);
  myMat[0][aCol] = theValue.X();
  myMat[1][aCol] = theValue.Y();
}

void gp_Mat2d::SetCols(const gp_XY& theCol1, const gp_XY& theCol2)
{
  myMat[0][0] = theCol1.X();
  myMat[1][0] = theCol1.Y();
  myMat[0][1] = theCol2.X();
  myMat[1][1] = theCol2.Y();
}

void gp_Mat2d::SetRow(const Standard_Integer theRow, const gp_XY& theValue)
{
  // A branch per row rather than a computed index: the row is one 16-byte store either way, and the branch
  // saves the index arithmetic.
  if (theRow == 1)
  {
    myMat[0][0] = theValue.X();
    myMat[0][1] = theValue.Y();
  }
  else
  {
    myMat[1][0] = theValue.X();
    myMat[1][1] = theValue.Y();
  }
}

void gp_Mat2d::SetRows(const gp_XY& theRow1, const gp_XY& theRow2)
{
  myMat[0][0] = theRow1.X();
  myMat[0][1] = theRow1.Y();
  myMat[1][0] = theRow2.X();
  myMat[1][1] = theRow2.Y();
}

gp_XY gp_Mat2d::Column(const Standard_Integer theCol) const
{
  const int aCol = clampedIndex(theCol);
  return gp_XY(myMat[0][aCol], myMat[1][aCol]);
}

gp_XY gp_Mat2d::Diagonal() const { return gp_XY(myMat[0][0], myMat[1][1]); }

gp_XY gp_Mat2d::Row(const Standard_Integer theRow) const
{
  // A branch per row, as in SetRow.
  if (theRow == 1)
  {
    return gp_XY(myMat[0][0], myMat[0][1]);
  }
  return gp_XY(myMat[1][0], myMat[1][1]);
}

void gp_Mat2d::Invert()
{
  // The adjugate (negations of the off-diagonal entries give -0 for +0), over the determinant of
  // the adjugate itself; no test, so a null determinant gives inf and NaN.
  const Standard_Real anAdj11 = myMat[1][1];
  const Standard_Real anAdj12 = -myMat[0][1];
  const Standard_Real anAdj21 = -myMat[1][0];
  const Standard_Real anAdj22 = myMat[0][0];
  const Standard_Real aDet = anAdj11 * anAdj22 - anAdj12 * anAdj21;
  const Standard_Real aRecip = 1.0 / aDet;
  myMat[0][0] = anAdj11 * aRecip;
  myMat[1][0] = anAdj21 * aRecip;
  myMat[0][1] = anAdj12 * aRecip;
  myMat[1][1] = anAdj22 * aRecip;
}

void gp_Mat2d::Power(const Standard_Integer theN)
{
  if (theN == 1)
  {
    return;
  }
  if (theN == 0)
  {
    SetIdentity();
    return;
  }
  if (theN == -1)
  {
    Invert();
    return;
  }
  if (theN < 0)
  {
    Invert();
  }
  // |theN| - 1 in unsigned arithmetic, so that INT_MIN gives 2^31 - 1 as a wrapping int would.
  const unsigned int aMagnitude = theN < 0 ? 0u - static_cast<unsigned int>(theN) : static_cast<unsigned int>(theN);
  unsigned int aRemaining = aMagnitude - 1u;
  gp_Mat2d aSquared(*this);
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
    // The self-product of gp_Mat2d::Multiply, not the exact square (see its comment).
    aSquared.Multiply(aSquared);
    aRemaining >>= 1;
  }
}

TKMATHLITE_NS_END
