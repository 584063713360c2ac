// TKMath-lite: out-of-line members of gp_Trsf.
#include "gp_Trsf.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Ax3.hxx"
#include "gp_Pnt.hxx"
#include "gp_Quaternion.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"
#include "TKMathLite_Forwarding.hxx"
#include "TKMathLite_Json.hxx"
#include "TKMathLite_SimilarityProducts.hxx"

#include <cmath>
#include <climits>

TKMATHLITE_NS_BEGIN

using namespace TKMathLite_SimilarityProducts;

namespace
{
//! Throws when the scale factor theS cannot be inverted (or is a null scale): the map would collapse.
void checkScaleNotNull(const Standard_Real theS, const char* theWhere)
{
  if (std::fabs(theS) <= gp::Resolution())
  {
    throw Standard_ConstructionError(theWhere);
  }
}

//! The matrix with rows (theRow1, theRow2, theRow3), as gp_Mat::SetRows fills it; made here in
//! registers, where a call would store it for the caller to read straight back.
TKMATHLITE_ALWAYS_INLINE gp_Mat matrixOfRows(const gp_XYZ& theRow1, const gp_XYZ& theRow2, const gp_XYZ& theRow3)
{
  return gp_Mat(theRow1.X(), theRow1.Y(), theRow1.Z(), theRow2.X(), theRow2.Y(), theRow2.Z(), theRow3.X(), theRow3.Y(),
                theRow3.Z());
}

//! Gram-Schmidt on three vectors in place: theA, then theB against theA, then theC against both.
void orthonormalise(gp_XYZ& theA, gp_XYZ& theB, gp_XYZ& theC)
{
  theA.Normalize();
  theB.Subtract(theA.Multiplied(theB.Dot(theA)));
  theB.Normalize();
  const gp_XYZ aAlongA = theA.Multiplied(theC.Dot(theA));
  const gp_XYZ aAlongB = theB.Multiplied(theC.Dot(theB));
  theC.Subtract(aAlongA.Added(aAlongB));
  theC.Normalize();
}
//! The translation part written with its last two coordinates as one 16-byte store: in a gp_Trsf they share
//! a 16-byte slot of the object (the first shares one with the last matrix entry), which a copy of the
//! object reads at once (TKMathLite_Forwarding.hxx).
void storeTranslation(gp_XYZ& theLoc, const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ)
{
  Standard_Real* aTarget = theLoc.ChangeData();
  aTarget[0] = theX;
  TKMathLite_Forwarding::StorePair(aTarget + 1, theY, theZ);
}

//! The matrix of a plane transformation in space: the null matrix with the plane block and 1 for Z. For the
//! plane reflection (its scale -1 becomes 1) the half turn -M in space, Z flipped too: every entry times -1, as
//! gp_Mat::Multiply does it, so the zeros become -0. Made in place of the member it initialises.
gp_Mat spatialMatrixOf(const gp_Trsf2d& theT)
{
  const gp_Mat2d& aPlane = theT.HVectorialPart();
  const Standard_Real aA11 = aPlane.Value(1, 1);
  const Standard_Real aA12 = aPlane.Value(1, 2);
  const Standard_Real aA21 = aPlane.Value(2, 1);
  const Standard_Real aA22 = aPlane.Value(2, 2);
  if (theT.Form() == gp_Ax1Mirror)
  {
    return gp_Mat(aA11 * -1.0, aA12 * -1.0, -0.0, aA21 * -1.0, aA22 * -1.0, -0.0, -0.0, -0.0, -1.0);
  }
  return gp_Mat(aA11, aA12, 0.0, aA21, aA22, 0.0, 0.0, 0.0, 1.0);
}

} // namespace

gp_Trsf::gp_Trsf(const gp_Trsf2d& theT)
    : myScale(theT.Form() == gp_Ax1Mirror ? 1.0 : theT.ScaleFactor()), myForm(theT.Form()),
      myMatrix(spatialMatrixOf(theT)), myLoc(theT.TranslationPart().X(), theT.TranslationPart().Y(), 0.0)
{
}

void gp_Trsf::SetMirror(const gp_Ax1& theA1)
{
  // The steps of SetDot, Multiply(-2), SetDiagonal(+1), myLoc.Multiply, Add and Multiply(-1), on locals,
  // the fields written once at the end (docs/performance.md).
  const gp_XYZ& anOrigin = theA1.Location().XYZ();
  const gp_XYZ& aDir = theA1.Direction().XYZ();
  const Standard_Real aDx = aDir.X();
  const Standard_Real aDy = aDir.Y();
  const Standard_Real aDz = aDir.Z();
  const Standard_Real aPx = anOrigin.X();
  const Standard_Real aPy = anOrigin.Y();
  const Standard_Real aPz = anOrigin.Z();

  // I - 2 d d^T, the diagonal as (-2 d_i d_i) + 1.
  const Standard_Real aM00 = aDx * aDx * -2.0 + 1.0;
  const Standard_Real aM11 = aDy * aDy * -2.0 + 1.0;
  const Standard_Real aM22 = aDz * aDz * -2.0 + 1.0;
  const Standard_Real aM01 = aDx * aDy * -2.0;
  const Standard_Real aM02 = aDx * aDz * -2.0;
  const Standard_Real aM12 = aDy * aDz * -2.0;

  // The translation (I - 2 d d^T) p + p; the matrix stored is the negated one.
  myForm = gp_Ax1Mirror;
  myScale = 1.0;
  storeTranslation(myLoc, aM00 * aPx + aM01 * aPy + aM02 * aPz + aPx, aM01 * aPx + aM11 * aPy + aM12 * aPz + aPy,
                   aM02 * aPx + aM12 * aPy + aM22 * aPz + aPz);
  const Standard_Real aM[3][3] = {{-aM00, -aM01, -aM02}, {-aM01, -aM11, -aM12}, {-aM02, -aM12, -aM22}};
  TKMathLite_Forwarding::StoreMatrix(myMatrix, aM);
}

void gp_Trsf::SetMirror(const gp_Ax2& theA2)
{
  // SetDot, Multiply(2), SetDiagonal(-1), myLoc.Multiply and Add on locals, each field written once.
  const gp_XYZ& anOrigin = theA2.Location().XYZ();
  const gp_XYZ& aNormal = theA2.Direction().XYZ();
  const Standard_Real aNx = aNormal.X();
  const Standard_Real aNy = aNormal.Y();
  const Standard_Real aNz = aNormal.Z();
  const Standard_Real aPx = anOrigin.X();
  const Standard_Real aPy = anOrigin.Y();
  const Standard_Real aPz = anOrigin.Z();

  // 2 n n^T - I, the diagonal as (2 n_i n_i) - 1; with the scale -1 it maps x to x - 2 (n.x) n.
  const Standard_Real aM00 = aNx * aNx * 2.0 - 1.0;
  const Standard_Real aM11 = aNy * aNy * 2.0 - 1.0;
  const Standard_Real aM22 = aNz * aNz * 2.0 - 1.0;
  const Standard_Real aM01 = aNx * aNy * 2.0;
  const Standard_Real aM02 = aNx * aNz * 2.0;
  const Standard_Real aM12 = aNy * aNz * 2.0;

  myForm = gp_Ax2Mirror;
  myScale = -1.0;
  storeTranslation(myLoc, aM00 * aPx + aM01 * aPy + aM02 * aPz + aPx, aM01 * aPx + aM11 * aPy + aM12 * aPz + aPy,
                   aM02 * aPx + aM12 * aPy + aM22 * aPz + aPz);
  const Standard_Real aM[3][3] = {{aM00, aM01, aM02}, {aM01, aM11, aM12}, {aM02, aM12, aM22}};
  TKMathLite_Forwarding::StoreMatrix(myMatrix, aM);
}

void gp_Trsf::SetRotation(const gp_Ax1& theA1, const Standard_Real theAng)
{
  const gp_XYZ& anOrigin = theA1.Location().XYZ();
  myForm = gp_Rotation;
  myScale = 1.0;
  myLoc = anOrigin;
  myMatrix.SetRotation(theA1.Direction().XYZ(), theAng);
  myLoc.Reverse();
  myLoc.Multiply(myMatrix);
  myLoc.Add(anOrigin);
}

void gp_Trsf::SetRotation(const gp_Quaternion& theR)
{
  myForm = gp_Rotation;
  myScale = 1.0;
  myLoc.SetCoord(0.0, 0.0, 0.0);
  myMatrix = theR.GetMatrix();
}

void gp_Trsf::SetRotationPart(const gp_Quaternion& theR)
{
  const bool hasRotation = !theR.IsEqual(gp_Quaternion());
  if (hasRotation)
  {
    myMatrix = theR.GetMatrix();
  }
  else
  {
    myMatrix.SetIdentity();
  }

  switch (myForm)
  {
  case gp_Identity:
    if (hasRotation)
    {
      myForm = gp_Rotation;
    }
    break;
  case gp_Rotation:
    if (!hasRotation)
    {
      myForm = gp_Identity;
    }
    break;
  case gp_Translation:
  case gp_PntMirror:
  case gp_Ax1Mirror:
  case gp_Ax2Mirror:
  case gp_Scale:
  case gp_CompoundTrsf:
  case gp_Other:
    if (hasRotation)
    {
      myForm = gp_CompoundTrsf;
    }
    break;
  default:
    break;
  }
}

void gp_Trsf::SetScale(const gp_Pnt& theP, const Standard_Real theS)
{
  const gp_XYZ aCentre = theP.XYZ();
  myForm = gp_Scale;
  myScale = theS;
  if (std::fabs(theS) <= gp::Resolution())
  {
    // Thrown with the centre as the translation, the matrix as it was.
    myLoc = aCentre;
    checkScaleNotNull(theS, "gp_Trsf::SetScale: null scale factor");
  }
  static const Standard_Real THE_IDENTITY[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  TKMathLite_Forwarding::StoreMatrix(myMatrix, THE_IDENTITY);
  const Standard_Real aFactor = 1.0 - theS;
  storeTranslation(myLoc, aCentre.X() * aFactor, aCentre.Y() * aFactor, aCentre.Z() * aFactor);
}

void gp_Trsf::SetTransformation(const gp_Ax3& theFromSystem1, const gp_Ax3& theToSystem2)
{
  // The steps of SetRows, Multiply, Reverse, Add and Multiply(gp_Mat) on locals; each field is
  // written once, none is stored and read straight back.
  const gp_Mat aToRows =
      matrixOfRows(theToSystem2.XDirection().XYZ(), theToSystem2.YDirection().XYZ(), theToSystem2.Direction().XYZ());
  gp_XYZ aLoc = matrixTimes(aToRows.myMat, theToSystem2.Location().XYZ()).Reversed();
  aLoc.Add(matrixTimes(aToRows.myMat, theFromSystem1.Location().XYZ()));
  // The axes of theFromSystem1 as columns, as the column constructor places them.
  const gp_XYZ& aFromX = theFromSystem1.XDirection().XYZ();
  const gp_XYZ& aFromY = theFromSystem1.YDirection().XYZ();
  const gp_XYZ& aFromZ = theFromSystem1.Direction().XYZ();
  const gp_Mat aFromAxes(aFromX.X(), aFromY.X(), aFromZ.X(), aFromX.Y(), aFromY.Y(), aFromZ.Y(), aFromX.Z(), aFromY.Z(),
                         aFromZ.Z());

  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myLoc = aLoc;
  multiplyEntries(aToRows.myMat, aFromAxes.myMat, myMatrix.myMat);
}

void gp_Trsf::SetTransformation(const gp_Ax3& theToSystem)
{
  // SetRows, then the location times the matrix and negated: the translation is computed from the
  // axes themselves, not read back from the matrix just stored.
  const gp_XYZ& aRow1 = theToSystem.XDirection().XYZ();
  const gp_XYZ& aRow2 = theToSystem.YDirection().XYZ();
  const gp_XYZ& aRow3 = theToSystem.Direction().XYZ();
  const gp_XYZ& anOrigin = theToSystem.Location().XYZ();
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myLoc = gp_XYZ(aRow1.Dot(anOrigin), aRow2.Dot(anOrigin), aRow3.Dot(anOrigin)).Reversed();
  myMatrix = matrixOfRows(aRow1, aRow2, aRow3);
}

void gp_Trsf::SetTransformation(const gp_Quaternion& R, const gp_Vec& theT)
{
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myLoc = theT.XYZ();
  myMatrix = R.GetMatrix();
}

void gp_Trsf::SetDisplacement(const gp_Ax3& theFromSystem1, const gp_Ax3& theToSystem2)
{
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myMatrix.SetCol(1, theToSystem2.XDirection().XYZ());
  myMatrix.SetCol(2, theToSystem2.YDirection().XYZ());
  myMatrix.SetCol(3, theToSystem2.Direction().XYZ());
  myLoc = theToSystem2.Location().XYZ();

  gp_Mat aFromRows(theFromSystem1.XDirection().XYZ(), theFromSystem1.YDirection().XYZ(),
                   theFromSystem1.Direction().XYZ());
  aFromRows.Transpose();
  gp_XYZ aFromOrigin = theFromSystem1.Location().XYZ();
  aFromOrigin.Multiply(aFromRows);
  aFromOrigin.Reverse();
  aFromOrigin.Multiply(myMatrix);
  myLoc.Add(aFromOrigin);
  myMatrix.Multiply(aFromRows);
}

void gp_Trsf::SetTranslationPart(const gp_Vec& theV)
{
  // Tested on the copy held in registers: read back from the object, the coordinates would wait for
  // their own stores (TKMathLite_Forwarding.hxx).
  const gp_XYZ aLoc = theV.XYZ();
  myLoc = aLoc;
  const bool isNull = aLoc.SquareModulus() < gp::Resolution();

  switch (myForm)
  {
  case gp_Identity:
    if (!isNull)
    {
      myForm = gp_Translation;
    }
    break;
  case gp_Translation:
    if (isNull)
    {
      myForm = gp_Identity;
    }
    break;
  case gp_Rotation:
  case gp_PntMirror:
  case gp_Ax1Mirror:
  case gp_Ax2Mirror:
  case gp_Scale:
  case gp_CompoundTrsf:
  case gp_Other:
    if (!isNull)
    {
      myForm = gp_CompoundTrsf;
    }
    break;
  default:
    break;
  }
}

void gp_Trsf::SetScaleFactor(const Standard_Real theS)
{
  checkScaleNotNull(theS, "gp_Trsf::SetScaleFactor: null scale factor");
  myScale = theS;
  const bool isUnit = std::fabs(myScale - 1.0) <= gp::Resolution();
  const bool isMinusUnit = std::fabs(myScale + 1.0) <= gp::Resolution();

  switch (myForm)
  {
  case gp_Identity:
  case gp_Translation:
    if (!isUnit)
    {
      myForm = gp_Scale;
    }
    if (isMinusUnit)
    {
      myForm = gp_PntMirror;
    }
    break;
  case gp_Rotation:
    if (!isUnit)
    {
      myForm = gp_CompoundTrsf;
    }
    break;
  case gp_PntMirror:
  case gp_Ax1Mirror:
  case gp_Ax2Mirror:
    if (!isMinusUnit)
    {
      myForm = gp_Scale;
    }
    if (isUnit)
    {
      myForm = gp_Identity;
    }
    break;
  case gp_Scale:
    if (isUnit)
    {
      myForm = gp_Identity;
    }
    if (isMinusUnit)
    {
      myForm = gp_PntMirror;
    }
    break;
  default:
    break;
  }
}

void gp_Trsf::SetValues(const Standard_Real a11, const Standard_Real a12, const Standard_Real a13,
                        const Standard_Real a14, const Standard_Real a21, const Standard_Real a22,
                        const Standard_Real a23, const Standard_Real a24, const Standard_Real a31,
                        const Standard_Real a32, const Standard_Real a33, const Standard_Real a34)
{
  gp_Mat aLinear(a11, a12, a13, a21, a22, a23, a31, a32, a33);
  const Standard_Real aDet = aLinear.Determinant();
  if (std::fabs(aDet) < gp::Resolution())
  {
    throw Standard_ConstructionError("gp_Trsf::SetValues: null determinant");
  }

  // The real cube root of the determinant; a NaN determinant goes to the second branch.
  const Standard_Real aThird = 1.0 / 3.0;
  Standard_Real aCubeRoot;
  if (aDet > 0.0)
  {
    aCubeRoot = std::pow(aDet, aThird);
  }
  else
  {
    aCubeRoot = -std::pow(-aDet, aThird);
  }
  aLinear.Divide(aCubeRoot);

  myScale = aCubeRoot;
  myForm = gp_CompoundTrsf;
  myMatrix = aLinear;
  Orthogonalize();
  myLoc.SetCoord(a14, a24, a34);
}

void gp_Trsf::Orthogonalize()
{
  // The columns, orthonormalised; then the rows of the matrix they make, orthonormalised. Read and
  // written straight from the entries (gp_Mat's Column, SetCols, Row and SetRows would be calls into
  // another object file), the matrix written once at the end.
  const Standard_Real(*aM)[3] = myMatrix.myMat;
  gp_XYZ aFirst(aM[0][0], aM[1][0], aM[2][0]);
  gp_XYZ aSecond(aM[0][1], aM[1][1], aM[2][1]);
  gp_XYZ aThird(aM[0][2], aM[1][2], aM[2][2]);
  orthonormalise(aFirst, aSecond, aThird);

  gp_XYZ aRow1(aFirst.X(), aSecond.X(), aThird.X());
  gp_XYZ aRow2(aFirst.Y(), aSecond.Y(), aThird.Y());
  gp_XYZ aRow3(aFirst.Z(), aSecond.Z(), aThird.Z());
  orthonormalise(aRow1, aRow2, aRow3);
  myMatrix = matrixOfRows(aRow1, aRow2, aRow3);
}

gp_Quaternion gp_Trsf::GetRotation() const { return gp_Quaternion(myMatrix); }

Standard_Boolean gp_Trsf::GetRotation(gp_XYZ& theAxis, Standard_Real& theAngle) const
{
  const gp_Quaternion aRotation = GetRotation();
  gp_Vec anAxis;
  aRotation.GetVectorAndAngle(anAxis, theAngle);
  theAxis = anAxis.XYZ();
  return Standard_True;
}

gp_Mat gp_Trsf::VectorialPart() const
{
  if (myScale == 1.0)
  {
    return myMatrix;
  }
  if (myForm == gp_Scale || myForm == gp_PntMirror)
  {
    // Only the diagonal is scaled (s * m(i,i)), the other entries are kept; built straight into the result.
    const Standard_Real(*aM)[3] = myMatrix.myMat;
    return gp_Mat(myScale * aM[0][0], aM[0][1], aM[0][2], aM[1][0], myScale * aM[1][1], aM[1][2], aM[2][0], aM[2][1],
                  myScale * aM[2][2]);
  }
  gp_Mat aScaled = myMatrix;
  aScaled.Multiply(myScale);
  return aScaled;
}

void gp_Trsf::Invert()
{
  if (myForm == gp_Identity)
  {
    return;
  }
  if (myForm == gp_Translation || myForm == gp_PntMirror)
  {
    myLoc.Reverse();
  }
  else if (myForm == gp_Scale)
  {
    checkScaleNotNull(myScale, "gp_Trsf::Invert: null scale factor");
    const Standard_Real anInvScale = 1.0 / myScale;
    myScale = anInvScale;
    myLoc.Multiply(-anInvScale);
  }
  else
  {
    checkScaleNotNull(myScale, "gp_Trsf::Invert: null scale factor");
    const Standard_Real anInvScale = 1.0 / myScale;
    // Transpose, then the translation times the transposed matrix and times -1/s: read once into
    // locals, each field written once.
    const Standard_Real(*aM)[3] = myMatrix.myMat;
    const Standard_Real aM00 = aM[0][0], aM01 = aM[0][1], aM02 = aM[0][2];
    const Standard_Real aM10 = aM[1][0], aM11 = aM[1][1], aM12 = aM[1][2];
    const Standard_Real aM20 = aM[2][0], aM21 = aM[2][1], aM22 = aM[2][2];
    const Standard_Real aX = myLoc.X();
    const Standard_Real aY = myLoc.Y();
    const Standard_Real aZ = myLoc.Z();
    const Standard_Real aMinusInvScale = -anInvScale;
    myScale = anInvScale;
    myLoc.SetCoord((aM00 * aX + aM10 * aY + aM20 * aZ) * aMinusInvScale,
                   (aM01 * aX + aM11 * aY + aM21 * aZ) * aMinusInvScale,
                   (aM02 * aX + aM12 * aY + aM22 * aZ) * aMinusInvScale);
    myMatrix = gp_Mat(aM00, aM10, aM20, aM01, aM11, aM21, aM02, aM12, aM22);
  }
}

void gp_Trsf::Multiply(const gp_Trsf& theT)
{
  multiplySimilarity(Similarity{myForm, myScale, myMatrix, myMatrix.myMat, myLoc},
                     ConstSimilarity{theT.myForm, theT.myScale, theT.myMatrix, theT.myMatrix.myMat, theT.myLoc});
}

void gp_Trsf::PreMultiply(const gp_Trsf& theT)
{
  preMultiplySimilarity(Similarity{myForm, myScale, myMatrix, myMatrix.myMat, myLoc},
                        ConstSimilarity{theT.myForm, theT.myScale, theT.myMatrix, theT.myMatrix.myMat, theT.myLoc},
                        &theT == this);
}

namespace
{
//! Power's binary powering over theRemaining = |n| - 1 >= 1: theMultiply folds the current power into the
//! result where the low bit is set, theSquare squares the power, until the last bit.
template <class TheMultiply, class TheSquare>
inline void powerLoop(int theRemaining, const TheMultiply& theMultiply, const TheSquare& theSquare)
{
  for (;;)
  {
    if (theRemaining % 2 == 1)
    {
      theMultiply();
    }
    if (theRemaining == 1)
    {
      break;
    }
    theSquare();
    theRemaining /= 2;
  }
}
} // namespace

// Kept out of line, for the reason given at gp_Mat::Power (measured otherwise: its first tests
// inlined into the caller and the rest called, 5% more instructions than the reference, 10% slower).
Standard_NOINLINE void gp_Trsf::Power(const Standard_Integer theN)
{
  if (myForm == gp_Identity)
  {
    return;
  }
  if (theN == 0)
  {
    myScale = 1.0;
    myForm = gp_Identity;
    myMatrix.SetIdentity();
    myLoc.SetCoord(0.0, 0.0, 0.0);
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
  // |theN| - 1 in 32-bit two's complement: INT_MIN gives INT_MAX, as a wrapping negation would.
  const unsigned int aMagnitude = theN < 0 ? 0u - static_cast<unsigned int>(theN) : static_cast<unsigned int>(theN);
  int aRemaining = static_cast<int>(aMagnitude - 1u);

  if (myForm == gp_Translation)
  {
    gp_XYZ aStep = myLoc;
    powerLoop(
        aRemaining, [&] { myLoc.Add(aStep); }, [&] { aStep.Add(aStep); });
  }
  else if (myForm == gp_Scale)
  {
    gp_XYZ aStep = myLoc;
    Standard_Real aFactor = myScale;
    powerLoop(
        aRemaining,
        [&]
        {
          myLoc.Add(aStep.Multiplied(myScale));
          myScale = myScale * aFactor;
        },
        [&]
        {
          aStep.Add(aStep.Multiplied(aFactor));
          aFactor = aFactor * aFactor;
        });
  }
  else if (myForm == gp_Rotation)
  {
    gp_Mat aPower = myMatrix;
    if (myLoc.X() == 0.0 && myLoc.Y() == 0.0 && myLoc.Z() == 0.0)
    {
      powerLoop(
          aRemaining, [&] { multiplyEntries(myMatrix.myMat, aPower.myMat, myMatrix.myMat); },
          [&] { multiplyEntries(aPower.myMat, aPower.myMat, aPower.myMat); });
    }
    else
    {
      gp_XYZ aStep = myLoc;
      powerLoop(
          aRemaining,
          [&]
          {
            myLoc.Add(matrixTimes(myMatrix.myMat, aStep));
            multiplyEntries(myMatrix.myMat, aPower.myMat, myMatrix.myMat);
          },
          [&]
          {
            aStep.Add(matrixTimes(aPower.myMat, aStep));
            multiplyEntries(aPower.myMat, aPower.myMat, aPower.myMat);
          });
    }
  }
  else if (myForm == gp_PntMirror || myForm == gp_Ax1Mirror || myForm == gp_Ax2Mirror)
  {
    if (theN % 2 == 0)
    {
      myForm = gp_Identity;
      myScale = 1.0;
      myMatrix.SetIdentity();
      myLoc.SetCoord(0.0, 0.0, 0.0);
    }
  }
  else
  {
    gp_XYZ aStep = myLoc;
    Standard_Real aFactor = myScale;
    gp_Mat aPower = myMatrix;
    powerLoop(
        aRemaining,
        [&]
        {
          myLoc.Add(matrixTimes(myMatrix.myMat, aStep).Multiplied(myScale));
          myScale = myScale * aFactor;
          multiplyEntries(myMatrix.myMat, aPower.myMat, myMatrix.myMat);
        },
        [&]
        {
          aFactor = aFactor * aFactor;
          aStep.Add(matrixTimes(aPower.myMat, aStep).Multiplied(aFactor));
          multiplyEntries(aPower.myMat, aPower.myMat, aPower.myMat);
        });
    // Set once the loop is done, as in Multiply.
    myForm = gp_CompoundTrsf;
  }
}

void gp_Trsf::DumpJson(Standard_OStream& theOStream, Standard_Integer) const
{
  TKMathLite_Json::DumpRealValues(theOStream, "Location", myLoc.GetData(), 3);
  Standard_Real aRows[9];
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aRows[3 * aRow + aCol] = myMatrix.myMat[aRow][aCol];
    }
  }
  TKMathLite_Json::DumpRealValues(theOStream, "Matrix", aRows, 9);
  TKMathLite_Json::DumpIntegerField(theOStream, "shape", static_cast<Standard_Integer>(myForm));
  TKMathLite_Json::DumpRealField(theOStream, "scale", myScale);
}

Standard_Boolean gp_Trsf::InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos)
{
  const std::string aText = TKMathLite_Json::Text(theSStream);
  Standard_Integer aPos = theStreamPos;

  gp_XYZ aLocation;
  if (!TKMathLite_Json::ProcessStreamName(aText, "Location", aPos) ||
      !TKMathLite_Json::InitRealValues(aText, aPos, 3, aLocation.ChangeData()))
  {
    return Standard_False;
  }
  SetTranslation(gp_Vec(aLocation));

  Standard_Real aRows[9];
  if (!TKMathLite_Json::ProcessStreamName(aText, "Matrix", aPos) ||
      !TKMathLite_Json::InitRealValues(aText, aPos, 9, aRows))
  {
    return Standard_False;
  }
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      myMatrix.myMat[aRow][aCol] = aRows[3 * aRow + aCol];
    }
  }

  Standard_Integer aForm = 0;
  if (!TKMathLite_Json::InitIntegerField(aText, "shape", aPos, aForm))
  {
    return Standard_False;
  }
  myForm = static_cast<gp_TrsfForm>(aForm);

  if (!TKMathLite_Json::InitRealField(aText, "scale", aPos, myScale))
  {
    return Standard_False;
  }

  theStreamPos = aPos;
  return Standard_True;
}

TKMATHLITE_NS_END
