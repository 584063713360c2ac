// TKMath-lite: the out-of-line members of gp_GTrsf2d.
//
// Trsf2d() throws Standard_ConstructionError whatever the user defines; the members that go through it
// throw what it and the gp_Trsf2d members they call throw.

#include "gp_GTrsf2d.hxx"

#include "gp_Trsf2d.hxx"
#include "Precision.hxx"
#include "Standard_ConstructionError.hxx"

#include <cmath>

TKMATHLITE_NS_BEGIN

namespace
{
//! theThis composed with theOther (after it, or before it with theIsPre) as gp_Trsf2d: both must be similarities
//! (Trsf2d() throws otherwise, this one's checked first). Kept out of line: inlined into Multiply, the loads of
//! this one's matrix it shares with the affine branch are hoisted above the test of the form, and that branch then
//! reads the matrix 16 bytes across two of its entries, which stalls when the object was just copied.
Standard_NOINLINE void composeSimilarities(gp_GTrsf2d& theThis, const gp_GTrsf2d& theOther, const bool theIsPre)
{
  gp_Trsf2d aThis = theThis.Trsf2d();
  const gp_Trsf2d anOther = theOther.Trsf2d();
  if (theIsPre)
  {
    aThis.PreMultiply(anOther);
  }
  else
  {
    aThis.Multiply(anOther);
  }
  theThis.SetTrsf2d(aThis);
}
} // namespace

void gp_GTrsf2d::SetAffinity(const gp_Ax2d& theA, const Standard_Real theRatio)
{
  // M = r I + (1 - r) d d^T with d the axis direction; t makes the axis location a fixed point.
  const Standard_Real aA = theA.Direction().X();
  const Standard_Real aB = theA.Direction().Y();
  myForm = gp_Other;
  myScale = 0.0;
  myMatrix.myMat[0][0] = ((1.0 - theRatio) * aA) * aA + theRatio;
  myMatrix.myMat[1][1] = ((1.0 - theRatio) * aB) * aB + theRatio;
  myMatrix.myMat[0][1] = ((1.0 - theRatio) * aA) * aB;
  myMatrix.myMat[1][0] = myMatrix.myMat[0][1];
  myLoc = theA.Location().XY();
  myLoc.Reverse();
  myLoc.Multiply(myMatrix);
  myLoc.Add(theA.Location().XY());
}

void gp_GTrsf2d::SetTranslationPart(const gp_XY& theCoord)
{
  myLoc = theCoord;
  switch (myForm)
  {
  case gp_CompoundTrsf:
  case gp_Other:
  case gp_Translation:
    break;
  case gp_Identity:
    myForm = gp_Translation;
    break;
  default:
    myForm = gp_CompoundTrsf;
    break;
  }
}

gp_Trsf2d gp_GTrsf2d::Trsf2d() const
{
  // The columns of M must be unit (within twice the angular precision) and normal to each other.
  const Standard_Real aTolerance = Precision::Angular();
  const Standard_Real aUnitTolerance = 2.0 * aTolerance;
  if (myForm == gp_Other)
  {
    throw Standard_ConstructionError("gp_GTrsf2d::Trsf2d: the form is gp_Other");
  }
  const Standard_Real(*aM)[2] = myMatrix.myMat;
  Standard_Real aValue = aM[0][0] * aM[0][0] + aM[1][0] * aM[1][0];
  if (std::fabs(aValue - 1.0) > aUnitTolerance)
  {
    throw Standard_ConstructionError("gp_GTrsf2d::Trsf2d: the first column is not unit");
  }
  aValue = aM[0][1] * aM[0][1] + aM[1][1] * aM[1][1];
  if (std::fabs(aValue - 1.0) > aUnitTolerance)
  {
    throw Standard_ConstructionError("gp_GTrsf2d::Trsf2d: the second column is not unit");
  }
  aValue = aM[0][0] * aM[0][1] + aM[1][0] * aM[1][1];
  if (std::fabs(aValue) > aTolerance)
  {
    throw Standard_ConstructionError("gp_GTrsf2d::Trsf2d: the columns are not orthogonal");
  }
  gp_Trsf2d aT;
  aT.myMatrix = myMatrix;
  aT.myForm = myForm;
  aT.myScale = myScale;
  aT.myLoc = myLoc;
  return aT;
}

void gp_GTrsf2d::Invert()
{
  if (myForm == gp_Other)
  {
    myMatrix.Invert();
    myLoc.Multiply(myMatrix);
    myLoc.Reverse();
    return;
  }
  gp_Trsf2d aT = Trsf2d();
  aT.Invert();
  SetTrsf2d(aT);
}

void gp_GTrsf2d::Multiply(const gp_GTrsf2d& theT)
{
  if (myForm == gp_Other || theT.myForm == gp_Other)
  {
    myForm = gp_Other;
    myLoc.Add(theT.myLoc.Multiplied(myMatrix));
    myMatrix.Multiply(theT.myMatrix);
    return;
  }
  composeSimilarities(*this, theT, false);
}

void gp_GTrsf2d::PreMultiply(const gp_GTrsf2d& theT)
{
  if (myForm == gp_Other || theT.myForm == gp_Other)
  {
    // theT may be this object: its translation is then read after the product below.
    myForm = gp_Other;
    myLoc.Multiply(theT.myMatrix);
    myLoc.Add(theT.myLoc);
    myMatrix.PreMultiply(theT.myMatrix);
    return;
  }
  composeSimilarities(*this, theT, true);
}

void gp_GTrsf2d::Power(const Standard_Integer theN)
{
  if (theN == 0)
  {
    myScale = 1.0;
    myForm = gp_Identity;
    myMatrix.SetIdentity();
    myLoc.SetCoord(0.0, 0.0);
    return;
  }
  if (theN == 1)
  {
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
  if (myForm != gp_Other)
  {
    // gp_Trsf2d::Power gets the original exponent: a negative one inverts a second time.
    gp_Trsf2d aT = Trsf2d();
    aT.Power(theN);
    SetTrsf2d(aT);
    return;
  }
  // |theN| - 1 in unsigned arithmetic, so that INT_MIN gives 2^31 - 1 as a wrapping int would.
  const unsigned int aMagnitude = theN < 0 ? 0u - static_cast<unsigned int>(theN) : static_cast<unsigned int>(theN);
  unsigned int aRemaining = aMagnitude - 1u;
  gp_XY aStep = myLoc;
  gp_Mat2d aSquare = myMatrix;
  for (;;)
  {
    if ((aRemaining & 1u) != 0u)
    {
      myLoc.Add(aStep.Multiplied(myMatrix));
      myMatrix.Multiply(aSquare);
    }
    if (aRemaining == 1u)
    {
      break;
    }
    aStep.Add(aStep.Multiplied(aSquare));
    // A gp_Mat2d self-product, not the exact square.
    aSquare.Multiply(aSquare);
    aRemaining >>= 1;
  }
}

TKMATHLITE_NS_END
