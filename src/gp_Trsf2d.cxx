// TKMath-lite: the out-of-line members of gp_Trsf2d.
//
// The reference compiles this file with its index checks switched off. Invert and SetValues throw
// Standard_ConstructionError whatever the user defines, as does Orthogonalize through gp_XY::Normalize;
// RotationPart throws Standard_NullValue through the checked ATan2.

#include "gp_Trsf2d.hxx"

#include "gp_Ax2d.hxx"
#include "gp_Pnt2d.hxx"
#include "gp_Vec2d.hxx"
#include "Standard_ConstructionError.hxx"

#include <cmath>

TKMATHLITE_NS_BEGIN

namespace
{
//! Throws when the scale factor theS cannot be inverted: the map would collapse the plane.
void checkScaleNotNull(const Standard_Real theS)
{
  if (std::fabs(theS) <= gp::Resolution())
  {
    throw Standard_ConstructionError("gp_Trsf2d::Invert: null scale factor");
  }
}

//! True when both coordinates of theXY are at most gp::Resolution() in magnitude (false for NaN).
bool isNullTranslation(const gp_XY& theXY)
{
  return std::fabs(theXY.X()) <= gp::Resolution() && std::fabs(theXY.Y()) <= gp::Resolution();
}

//! The forms whose matrix is a general rotation or line mirror: compound, rotation, line mirror.
bool isRotationLike(const gp_TrsfForm theForm)
{
  return theForm == gp_CompoundTrsf || theForm == gp_Rotation || theForm == gp_Ax1Mirror;
}

//! The forms whose matrix is the identity with a non-unit scale: scale and point mirror.
bool isHomothety(const gp_TrsfForm theForm) { return theForm == gp_Scale || theForm == gp_PntMirror; }

//! The bodies of Multiply and PreMultiply, one per rule on the pair of forms (this one's, the other's). Several
//! rules can match one pair: productBranch tries them in this order.
enum ProductBranch
{
  kKeepThis,  //!< the other is the identity
  kCopyOther, //!< this is the identity
  kRotationRotation,
  kTranslationTranslation,
  kScaleScale,
  kPntMirrorPntMirror,
  kAx1MirrorAx1Mirror,
  kRotationLikeTranslation,
  kHomothetyTranslation,
  kTranslationRotationLike,
  kTranslationHomothety,
  kHomothetyHomothety,
  kRotationLikeHomothety,
  kHomothetyRotationLike,
  kGeneral //!< every other pair: gp_Ax2Mirror, gp_Other and values outside the enumeration included
};

//! The first rule, in the order of ProductBranch, that holds for the pair. Written as a switch on this object's
//! form, each case testing only the rules its form can meet (the same answer as the ordered chain, for every
//! pair, values outside the enumeration included); forced inline, so that each returned rule leads straight to
//! its body. A chain of tests, a call and a table jump cost a fifth of the small products.
TKMATHLITE_ALWAYS_INLINE ProductBranch productBranch(const gp_TrsfForm theMine, const gp_TrsfForm theTheirs)
{
  if (theTheirs == gp_Identity)
  {
    return kKeepThis;
  }
  switch (theMine)
  {
  case gp_Identity:
    return kCopyOther;
  case gp_Rotation:
  case gp_Ax1Mirror:
  case gp_CompoundTrsf:
    if (theTheirs == theMine && theMine != gp_CompoundTrsf)
    {
      return theMine == gp_Rotation ? kRotationRotation : kAx1MirrorAx1Mirror;
    }
    if (theTheirs == gp_Translation)
    {
      return kRotationLikeTranslation;
    }
    return isHomothety(theTheirs) ? kRotationLikeHomothety : kGeneral;
  case gp_Translation:
    if (theTheirs == gp_Translation)
    {
      return kTranslationTranslation;
    }
    if (isRotationLike(theTheirs))
    {
      return kTranslationRotationLike;
    }
    return isHomothety(theTheirs) ? kTranslationHomothety : kGeneral;
  case gp_Scale:
  case gp_PntMirror:
    if (theTheirs == theMine)
    {
      return theMine == gp_Scale ? kScaleScale : kPntMirrorPntMirror;
    }
    if (theTheirs == gp_Translation)
    {
      return kHomothetyTranslation;
    }
    if (isHomothety(theTheirs))
    {
      return kHomothetyHomothety;
    }
    return isRotationLike(theTheirs) ? kHomothetyRotationLike : kGeneral;
  default:
    // gp_Ax2Mirror, gp_Other and values outside the enumeration: no rule but the general one names them.
    return kGeneral;
  }
}

//! Gram-Schmidt on two plane vectors in place: theA normalised, theB made normal to it and normalised (both
//! throw Standard_ConstructionError for a null vector).
void orthonormalise(gp_XY& theA, gp_XY& theB)
{
  theA.Normalize();
  theB.Subtract(theA.Multiplied(theB.Dot(theA)));
  theB.Normalize();
}
} // namespace

void gp_Trsf2d::SetMirror(const gp_Ax2d& theA)
{
  const Standard_Real aVx = theA.Direction().X();
  const Standard_Real aVy = theA.Direction().Y();
  const Standard_Real aX0 = theA.Location().X();
  const Standard_Real aY0 = theA.Location().Y();
  myForm = gp_Ax1Mirror;
  myScale = -1.0;
  // I - 2 d d^T, which with the scale -1 is the reflection in the line (written in place: the entries are
  // plain copies, a call to SetCol per column would only cost time).
  const Standard_Real aMixed = ((-2.0) * aVx) * aVy;
  myMatrix.myMat[0][0] = 1.0 - (2.0 * aVx) * aVx;
  myMatrix.myMat[1][0] = aMixed;
  myMatrix.myMat[0][1] = aMixed;
  myMatrix.myMat[1][1] = 1.0 - (2.0 * aVy) * aVy;
  myLoc.SetCoord((-2.0) * ((aVx * aVx - 1.0) * aX0 + (aVx * aVy) * aY0),
                 (-2.0) * ((aVx * aVy) * aX0 + (aVy * aVy - 1.0) * aY0));
}

void gp_Trsf2d::SetTransformation(const gp_Ax2d& theFromSystem1, const gp_Ax2d& theToSystem2)
{
  // First the change to theToSystem2's coordinates: its axes as rows, its origin moved to the origin.
  SetTransformation(theToSystem2);
  // Then the frame theFromSystem1 (its axes as columns) applied first.
  const Standard_Real aE = theFromSystem1.Direction().X();
  const Standard_Real aF = theFromSystem1.Direction().Y();
  // Its columns (aE, aF) and (-aF, aE), set in place rather than through the out-of-line constructor.
  gp_Mat2d aFromAxes;
  aFromAxes.myMat[0][0] = aE;
  aFromAxes.myMat[1][0] = aF;
  aFromAxes.myMat[0][1] = -aF;
  aFromAxes.myMat[1][1] = aE;
  gp_XY aFromOrigin = theFromSystem1.Location().XY();
  aFromOrigin.Multiply(myMatrix);
  myLoc.Add(aFromOrigin);
  myMatrix.Multiply(aFromAxes);
}

void gp_Trsf2d::SetTransformation(const gp_Ax2d& theToSystem)
{
  const Standard_Real aA = theToSystem.Direction().X();
  const Standard_Real aB = theToSystem.Direction().Y();
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  // The matrix of columns (aA, aB) and (-aB, aA), transposed: its rows are these, set in place.
  myMatrix.myMat[0][0] = aA;
  myMatrix.myMat[0][1] = aB;
  myMatrix.myMat[1][0] = -aB;
  myMatrix.myMat[1][1] = aA;
  myLoc = theToSystem.Location().XY();
  myLoc.Multiply(myMatrix);
  myLoc.Reverse();
}

void gp_Trsf2d::SetTranslationPart(const gp_Vec2d& theV)
{
  myLoc = theV.XY();
  const bool isNull = isNullTranslation(myLoc);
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
  case gp_PntMirror:
  case gp_Scale:
    break;
  case gp_Rotation:
  case gp_Ax1Mirror:
    if (!isNull)
    {
      myForm = gp_CompoundTrsf;
    }
    break;
  default:
    // gp_Ax2Mirror, gp_CompoundTrsf, gp_Other and values outside the enumeration, null translation or not.
    myForm = gp_CompoundTrsf;
    break;
  }
}

void gp_Trsf2d::SetScaleFactor(const Standard_Real theS)
{
  if (theS == 1.0)
  {
    const bool isNull = isNullTranslation(myLoc);
    switch (myForm)
    {
    case gp_Identity:
    case gp_Rotation:
      break;
    case gp_Scale:
      if (isNull)
      {
        myForm = gp_Identity;
      }
      break;
    case gp_PntMirror:
      myForm = gp_Translation;
      break;
    default:
      myForm = gp_CompoundTrsf;
      break;
    }
  }
  else if (theS == -1.0)
  {
    switch (myForm)
    {
    case gp_PntMirror:
    case gp_Ax1Mirror:
      break;
    case gp_Identity:
    case gp_Scale:
      myForm = gp_PntMirror;
      break;
    default:
      myForm = gp_CompoundTrsf;
      break;
    }
  }
  else
  {
    // Any other factor, NaN and 0 included (no check here: Invert throws later).
    switch (myForm)
    {
    case gp_Scale:
      break;
    case gp_Identity:
    case gp_Translation:
    case gp_PntMirror:
      myForm = gp_Scale;
      break;
    default:
      myForm = gp_CompoundTrsf;
      break;
    }
  }
  myScale = theS;
}

gp_Mat2d gp_Trsf2d::VectorialPart() const
{
  if (myScale == 1.0)
  {
    return myMatrix;
  }
  gp_Mat2d aLinear = myMatrix;
  if (myForm == gp_Scale || myForm == gp_PntMirror)
  {
    // The matrix is the identity for these forms: only the diagonal takes the factor.
    aLinear.SetDiagonal(myMatrix.myMat[0][0] * myScale, myMatrix.myMat[1][1] * myScale);
  }
  else
  {
    aLinear.Multiply(myScale);
  }
  return aLinear;
}

Standard_Real gp_Trsf2d::RotationPart() const { return ATan2(myMatrix.myMat[1][0], myMatrix.myMat[0][0]); }

void gp_Trsf2d::Invert()
{
  // The identity, then the forms that only negate the translation; the scale and every other form share the
  // check of the factor, which is all they do alike.
  const gp_TrsfForm aForm = myForm;
  if (aForm == gp_Identity)
  {
    return;
  }
  if (aForm == gp_Translation || aForm == gp_PntMirror)
  {
    myLoc.Reverse();
    return;
  }
  checkScaleNotNull(myScale);
  myScale = 1.0 / myScale;
  if (aForm != gp_Scale)
  {
    myMatrix.Transpose();
    myLoc.Multiply(myMatrix);
  }
  myLoc.Multiply(-myScale);
}

void gp_Trsf2d::Multiply(const gp_Trsf2d& theT)
{
  // theT may be this object: every step reads theT's fields as they are when it runs.
  switch (productBranch(myForm, theT.myForm))
  {
  case kKeepThis:
    break;
  case kCopyOther:
    myForm = theT.myForm;
    myScale = theT.myScale;
    myLoc = theT.myLoc;
    myMatrix = theT.myMatrix;
    break;
  case kRotationRotation:
    // The test is on this object's own translation, not theT's.
    if (myLoc.X() != 0.0 || myLoc.Y() != 0.0)
    {
      myLoc.Add(theT.myLoc.Multiplied(myMatrix));
    }
    myMatrix.Multiply(theT.myMatrix);
    break;
  case kTranslationTranslation:
    myLoc.Add(theT.myLoc);
    break;
  case kScaleScale:
    myLoc.Add(theT.myLoc.Multiplied(myScale));
    myScale = myScale * theT.myScale;
    break;
  case kPntMirrorPntMirror:
    myScale = 1.0;
    myForm = gp_Translation;
    myLoc.Add(theT.myLoc.Reversed());
    break;
  case kAx1MirrorAx1Mirror:
  {
    myForm = gp_Rotation;
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myMatrix);
    aMoved.Multiply(myScale);
    myScale = myScale * theT.myScale;
    myLoc.Add(aMoved);
    myMatrix.Multiply(theT.myMatrix);
    break;
  }
  case kRotationLikeTranslation:
  {
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myMatrix);
    if (myScale != 1.0)
    {
      aMoved.Multiply(myScale);
    }
    myLoc.Add(aMoved);
    break;
  }
  case kHomothetyTranslation:
  {
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myScale);
    myLoc.Add(aMoved);
    break;
  }
  case kTranslationRotationLike:
    myForm = gp_CompoundTrsf;
    myScale = theT.myScale;
    myLoc.Add(theT.myLoc);
    myMatrix = theT.myMatrix;
    break;
  case kTranslationHomothety:
    myForm = theT.myForm;
    myLoc.Add(theT.myLoc);
    myScale = theT.myScale;
    break;
  case kHomothetyHomothety:
  {
    myForm = gp_CompoundTrsf;
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myScale);
    myLoc.Add(aMoved);
    myScale = myScale * theT.myScale;
    break;
  }
  case kRotationLikeHomothety:
  {
    myForm = gp_CompoundTrsf;
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myMatrix);
    if (myScale == 1.0)
    {
      myScale = theT.myScale;
    }
    else
    {
      aMoved.Multiply(myScale);
      myScale = myScale * theT.myScale;
    }
    myLoc.Add(aMoved);
    break;
  }
  case kHomothetyRotationLike:
  {
    myForm = gp_CompoundTrsf;
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myScale);
    myScale = myScale * theT.myScale;
    myLoc.Add(aMoved);
    myMatrix = theT.myMatrix;
    break;
  }
  case kGeneral:
  {
    myForm = gp_CompoundTrsf;
    gp_XY aMoved = theT.myLoc;
    aMoved.Multiply(myMatrix);
    if (myScale != 1.0)
    {
      aMoved.Multiply(myScale);
      myScale = myScale * theT.myScale;
    }
    else
    {
      myScale = theT.myScale;
    }
    myLoc.Add(aMoved);
    myMatrix.Multiply(theT.myMatrix);
    break;
  }
  }
}

void gp_Trsf2d::PreMultiply(const gp_Trsf2d& theT)
{
  // theT may be this object: every step reads theT's fields as they are when it runs, so the final
  // translation step then adds the already-updated translation to itself.
  switch (productBranch(myForm, theT.myForm))
  {
  case kKeepThis:
    break;
  case kCopyOther:
    myForm = theT.myForm;
    myScale = theT.myScale;
    myLoc = theT.myLoc;
    myMatrix = theT.myMatrix;
    break;
  case kRotationRotation:
    myLoc.Multiply(theT.myMatrix);
    myLoc.Add(theT.myLoc);
    myMatrix.PreMultiply(theT.myMatrix);
    break;
  case kTranslationTranslation:
    myLoc.Add(theT.myLoc);
    break;
  case kScaleScale:
    myLoc.Multiply(theT.myScale);
    myLoc.Add(theT.myLoc);
    myScale = myScale * theT.myScale;
    break;
  case kPntMirrorPntMirror:
    myScale = 1.0;
    myForm = gp_Translation;
    myLoc.Reverse();
    myLoc.Add(theT.myLoc);
    break;
  case kAx1MirrorAx1Mirror:
    myForm = gp_Rotation;
    myLoc.Multiply(theT.myMatrix);
    myLoc.Multiply(theT.myScale);
    myScale = myScale * theT.myScale;
    myLoc.Add(theT.myLoc);
    myMatrix.PreMultiply(theT.myMatrix);
    break;
  case kRotationLikeTranslation:
  case kHomothetyTranslation:
    myLoc.Add(theT.myLoc);
    break;
  case kTranslationRotationLike:
    myForm = gp_CompoundTrsf;
    myMatrix = theT.myMatrix;
    if (theT.myScale == 1.0)
    {
      myLoc.Multiply(theT.myMatrix);
    }
    else
    {
      myScale = theT.myScale;
      myLoc.Multiply(myMatrix);
      myLoc.Multiply(myScale);
    }
    myLoc.Add(theT.myLoc);
    break;
  case kTranslationHomothety:
    myLoc.Multiply(theT.myScale);
    myLoc.Add(theT.myLoc);
    myScale = theT.myScale;
    myForm = theT.myForm;
    break;
  case kHomothetyHomothety:
  case kRotationLikeHomothety:
    myForm = gp_CompoundTrsf;
    myLoc.Multiply(theT.myScale);
    myLoc.Add(theT.myLoc);
    myScale = myScale * theT.myScale;
    break;
  case kHomothetyRotationLike:
    myForm = gp_CompoundTrsf;
    myMatrix = theT.myMatrix;
    if (theT.myScale == 1.0)
    {
      myLoc.Multiply(theT.myMatrix);
    }
    else
    {
      myLoc.Multiply(myMatrix);
      myLoc.Multiply(theT.myScale);
      myScale = theT.myScale * myScale;
    }
    myLoc.Add(theT.myLoc);
    break;
  case kGeneral:
    myForm = gp_CompoundTrsf;
    myLoc.Multiply(theT.myMatrix);
    if (theT.myScale != 1.0)
    {
      myLoc.Multiply(theT.myScale);
      myScale = myScale * theT.myScale;
    }
    myLoc.Add(theT.myLoc);
    myMatrix.PreMultiply(theT.myMatrix);
    break;
  }
}

void gp_Trsf2d::Power(const Standard_Integer theN)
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
  // |theN| - 1 in unsigned arithmetic, so that INT_MIN gives 2^31 - 1 as a wrapping int would.
  const unsigned int aMagnitude = theN < 0 ? 0u - static_cast<unsigned int>(theN) : static_cast<unsigned int>(theN);
  unsigned int aRemaining = aMagnitude - 1u;
  switch (myForm)
  {
  case gp_Translation:
  {
    gp_XY aStep = myLoc;
    for (;;)
    {
      if ((aRemaining & 1u) != 0u)
      {
        myLoc.Add(aStep);
      }
      if (aRemaining == 1u)
      {
        break;
      }
      aStep.Add(aStep);
      aRemaining >>= 1;
    }
    break;
  }
  case gp_Scale:
  {
    gp_XY aStep = myLoc;
    Standard_Real aFactor = myScale;
    for (;;)
    {
      if ((aRemaining & 1u) != 0u)
      {
        myLoc.Add(aStep.Multiplied(myScale));
        myScale = myScale * aFactor;
      }
      if (aRemaining == 1u)
      {
        break;
      }
      aStep.Add(aStep.Multiplied(aFactor));
      aFactor = aFactor * aFactor;
      aRemaining >>= 1;
    }
    break;
  }
  case gp_Rotation:
  {
    // The squares P * P are gp_Mat2d self-products, not exact squares.
    gp_Mat2d aSquare = myMatrix;
    if (myLoc.X() == 0.0 && myLoc.Y() == 0.0)
    {
      for (;;)
      {
        if ((aRemaining & 1u) != 0u)
        {
          myMatrix.Multiply(aSquare);
        }
        if (aRemaining == 1u)
        {
          break;
        }
        aSquare.Multiply(aSquare);
        aRemaining >>= 1;
      }
    }
    else
    {
      gp_XY aStep = myLoc;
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
        aSquare.Multiply(aSquare);
        aRemaining >>= 1;
      }
    }
    break;
  }
  case gp_PntMirror:
  case gp_Ax1Mirror:
    // An involution: even powers are the identity, odd ones this (already inverted for a negative power).
    if (theN % 2 == 0)
    {
      myForm = gp_Identity;
      myScale = 1.0;
      myMatrix.SetIdentity();
      myLoc.SetCoord(0.0, 0.0);
    }
    break;
  default:
  {
    // Compound and every other form: the scale is first folded into the diagonal only.
    myForm = gp_CompoundTrsf;
    myMatrix.SetDiagonal(myScale * myMatrix.myMat[0][0], myScale * myMatrix.myMat[1][1]);
    gp_XY aStep = myLoc;
    Standard_Real aFactor = myScale;
    gp_Mat2d aSquare = myMatrix;
    for (;;)
    {
      if ((aRemaining & 1u) != 0u)
      {
        myLoc.Add((aStep.Multiplied(myMatrix)).Multiplied(myScale));
        myScale = myScale * aFactor;
        myMatrix.Multiply(aSquare);
      }
      if (aRemaining == 1u)
      {
        break;
      }
      aFactor = aFactor * aFactor;
      aStep.Add((aStep.Multiplied(aSquare)).Multiplied(aFactor));
      aSquare.Multiply(aSquare);
      aRemaining >>= 1;
    }
    break;
  }
  }
}

void gp_Trsf2d::SetValues(const Standard_Real a11, const Standard_Real a12, const Standard_Real a13,
                          const Standard_Real a21, const Standard_Real a22, const Standard_Real a23)
{
  gp_Mat2d aLinear(gp_XY(a11, a21), gp_XY(a12, a22));
  const Standard_Real aDet = aLinear.Determinant();
  if (std::fabs(aDet) < gp::Resolution())
  {
    throw Standard_ConstructionError("gp_Trsf2d::SetValues: null determinant");
  }
  // The square root of |det|; a NaN determinant takes the second branch.
  const Standard_Real aRoot = aDet > 0.0 ? std::sqrt(aDet) : std::sqrt(-aDet);
  aLinear.Divide(aRoot);
  myScale = aRoot;
  myForm = gp_CompoundTrsf;
  myMatrix = aLinear;
  Orthogonalize();
  myLoc.SetCoord(a13, a23);
}

void gp_Trsf2d::Orthogonalize()
{
  // The columns, then the rows of the result, read and written in place (plain copies: calls to Column,
  // SetCols, Row and SetRows would only cost time). myMatrix changes only once both passes succeeded.
  gp_XY aFirst(myMatrix.myMat[0][0], myMatrix.myMat[1][0]);
  gp_XY aSecond(myMatrix.myMat[0][1], myMatrix.myMat[1][1]);
  orthonormalise(aFirst, aSecond);
  gp_XY aRow1(aFirst.X(), aSecond.X());
  gp_XY aRow2(aFirst.Y(), aSecond.Y());
  orthonormalise(aRow1, aRow2);
  myMatrix.myMat[0][0] = aRow1.X();
  myMatrix.myMat[0][1] = aRow1.Y();
  myMatrix.myMat[1][0] = aRow2.X();
  myMatrix.myMat[1][1] = aRow2.Y();
}

TKMATHLITE_NS_END
