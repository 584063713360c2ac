// TKMath-lite: out-of-line members of gp_Trsf.
#include "gp_Trsf.hxx"

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Ax3.hxx"
#include "gp_Pnt.hxx"
#include "gp_Quaternion.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"
#include "TKMathLite_Json.hxx"

#include <cmath>
#include <climits>

TKMATHLITE_NS_BEGIN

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

  //! True for the forms whose matrix is a general rotation: compound, rotation, axis and plane mirrors
  //! (tested in this order).
  constexpr bool isRotationLike(const gp_TrsfForm theForm)
  {
    return theForm == gp_CompoundTrsf || theForm == gp_Rotation || theForm == gp_Ax1Mirror
        || theForm == gp_Ax2Mirror;
  }

  //! True for the forms whose matrix is the identity with a non-unit scale: scale, then point mirror.
  constexpr bool isHomothety(const gp_TrsfForm theForm)
  {
    return theForm == gp_Scale || theForm == gp_PntMirror;
  }

  //! The same set as isHomothety, tested point mirror first.
  constexpr bool isHomothetyMirrorFirst(const gp_TrsfForm theForm)
  {
    return theForm == gp_PntMirror || theForm == gp_Scale;
  }

  //! The branches of Multiply and PreMultiply, one per rule on the pair of forms. Several rules can
  //! match one pair, so the order in which productBranch tries them is part of the definition; both
  //! members follow this one order.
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
    kGeneral
  };

  //! The branch for this form theMine and the other's form theTheirs, the rules tried in order.
  constexpr ProductBranch productBranch(const gp_TrsfForm theMine, const gp_TrsfForm theTheirs)
  {
    return theTheirs == gp_Identity                                               ? kKeepThis
         : theMine == gp_Identity                                                 ? kCopyOther
         : (theMine == gp_Rotation && theTheirs == gp_Rotation)                   ? kRotationRotation
         : (theMine == gp_Translation && theTheirs == gp_Translation)             ? kTranslationTranslation
         : (theMine == gp_Scale && theTheirs == gp_Scale)                         ? kScaleScale
         : (theMine == gp_PntMirror && theTheirs == gp_PntMirror)                 ? kPntMirrorPntMirror
         : (theMine == gp_Ax1Mirror && theTheirs == gp_Ax1Mirror)                 ? kAx1MirrorAx1Mirror
         : (isRotationLike(theMine) && theTheirs == gp_Translation)               ? kRotationLikeTranslation
         : (isHomothety(theMine) && theTheirs == gp_Translation)                  ? kHomothetyTranslation
         : (theMine == gp_Translation && isRotationLike(theTheirs))               ? kTranslationRotationLike
         : (theMine == gp_Translation && isHomothety(theTheirs))                  ? kTranslationHomothety
         : (isHomothetyMirrorFirst(theMine) && isHomothetyMirrorFirst(theTheirs)) ? kHomothetyHomothety
         : (isRotationLike(theMine) && isHomothety(theTheirs))                    ? kRotationLikeHomothety
         : (isRotationLike(theTheirs) && isHomothety(theMine))                    ? kHomothetyRotationLike
                                                                                  : kGeneral;
  }

  //! Number of named forms, gp_Identity .. gp_Other.
  constexpr int kFormCount = 9;

  //! productBranch of every pair of named forms, worked out at compile time: one load instead of up
  //! to twenty comparisons on the hot path.
  struct ProductBranchTable
  {
    ProductBranch at[kFormCount][kFormCount];
  };

  constexpr ProductBranchTable makeProductBranchTable()
  {
    ProductBranchTable aTable{};
    for (int aMine = 0; aMine < kFormCount; ++aMine)
    {
      for (int aTheirs = 0; aTheirs < kFormCount; ++aTheirs)
      {
        aTable.at[aMine][aTheirs] =
          productBranch(static_cast<gp_TrsfForm>(aMine), static_cast<gp_TrsfForm>(aTheirs));
      }
    }
    return aTable;
  }

  constexpr ProductBranchTable kProductBranches = makeProductBranchTable();

  //! The branch of any pair of forms: from the table, or by the rules for a value outside the enumeration.
  inline ProductBranch productBranchOf(const gp_TrsfForm theMine, const gp_TrsfForm theTheirs)
  {
    const int aMine = static_cast<int>(theMine);
    const int aTheirs = static_cast<int>(theTheirs);
    if (aMine >= 0 && aMine < kFormCount && aTheirs >= 0 && aTheirs < kFormCount)
    {
      return kProductBranches.at[aMine][aTheirs];
    }
    return productBranch(theMine, theTheirs);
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
}

void gp_Trsf::SetMirror(const gp_Ax1& theA1)
{
  const gp_XYZ& anOrigin = theA1.Location().XYZ();
  const gp_XYZ& aDir = theA1.Direction().XYZ();
  myForm = gp_Ax1Mirror;
  myScale = 1.0;
  myLoc = anOrigin;
  myMatrix.SetDot(aDir);
  myMatrix.Multiply(-2.0);
  myMatrix.SetDiagonal(myMatrix.myMat[0][0] + 1.0, myMatrix.myMat[1][1] + 1.0, myMatrix.myMat[2][2] + 1.0);
  myLoc.Multiply(myMatrix);
  myLoc.Add(anOrigin);
  myMatrix.Multiply(-1.0);
}

void gp_Trsf::SetMirror(const gp_Ax2& theA2)
{
  const gp_XYZ& anOrigin = theA2.Location().XYZ();
  const gp_XYZ& aNormal = theA2.Direction().XYZ();
  myForm = gp_Ax2Mirror;
  myScale = -1.0;
  myLoc = anOrigin;
  myMatrix.SetDot(aNormal);
  myMatrix.Multiply(2.0);
  myMatrix.SetDiagonal(myMatrix.myMat[0][0] - 1.0, myMatrix.myMat[1][1] - 1.0, myMatrix.myMat[2][2] - 1.0);
  myLoc.Multiply(myMatrix);
  myLoc.Add(anOrigin);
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
  myForm = gp_Scale;
  myScale = theS;
  myLoc = theP.XYZ();
  checkScaleNotNull(myScale, "gp_Trsf::SetScale: null scale factor");
  myMatrix.SetIdentity();
  myLoc.Multiply(1.0 - theS);
}

void gp_Trsf::SetTransformation(const gp_Ax3& theFromSystem1, const gp_Ax3& theToSystem2)
{
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myMatrix.SetRows(theToSystem2.XDirection().XYZ(), theToSystem2.YDirection().XYZ(),
                   theToSystem2.Direction().XYZ());
  myLoc = theToSystem2.Location().XYZ();
  myLoc.Multiply(myMatrix);
  myLoc.Reverse();

  const gp_Mat aFromAxes(theFromSystem1.XDirection().XYZ(), theFromSystem1.YDirection().XYZ(),
                         theFromSystem1.Direction().XYZ());
  gp_XYZ aFromOrigin = theFromSystem1.Location().XYZ();
  aFromOrigin.Multiply(myMatrix);
  myLoc.Add(aFromOrigin);
  myMatrix.Multiply(aFromAxes);
}

void gp_Trsf::SetTransformation(const gp_Ax3& theToSystem)
{
  myForm = gp_CompoundTrsf;
  myScale = 1.0;
  myMatrix.SetRows(theToSystem.XDirection().XYZ(), theToSystem.YDirection().XYZ(),
                   theToSystem.Direction().XYZ());
  myLoc = theToSystem.Location().XYZ();
  myLoc.Multiply(myMatrix);
  myLoc.Reverse();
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
  myLoc = theV.XYZ();
  const bool isNull = myLoc.SquareModulus() < gp::Resolution();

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
  gp_Mat aLinear(gp_XYZ(a11, a21, a31), gp_XYZ(a12, a22, a32), gp_XYZ(a13, a23, a33));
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
  gp_Mat aWork = myMatrix;

  gp_XYZ aFirst = aWork.Column(1);
  gp_XYZ aSecond = aWork.Column(2);
  gp_XYZ aThird = aWork.Column(3);
  orthonormalise(aFirst, aSecond, aThird);
  aWork.SetCols(aFirst, aSecond, aThird);

  aFirst = aWork.Row(1);
  aSecond = aWork.Row(2);
  aThird = aWork.Row(3);
  orthonormalise(aFirst, aSecond, aThird);
  aWork.SetRows(aFirst, aSecond, aThird);

  myMatrix = aWork;
}

gp_Quaternion gp_Trsf::GetRotation() const
{
  return gp_Quaternion(myMatrix);
}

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
  gp_Mat aScaled = myMatrix;
  if (myForm == gp_Scale || myForm == gp_PntMirror)
  {
    aScaled.SetDiagonal(myScale * aScaled.myMat[0][0], myScale * aScaled.myMat[1][1],
                        myScale * aScaled.myMat[2][2]);
  }
  else
  {
    aScaled.Multiply(myScale);
  }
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
    myScale = 1.0 / myScale;
    myLoc.Multiply(-myScale);
  }
  else
  {
    checkScaleNotNull(myScale, "gp_Trsf::Invert: null scale factor");
    myScale = 1.0 / myScale;
    myMatrix.Transpose();
    myLoc.Multiply(myMatrix);
    myLoc.Multiply(-myScale);
  }
}

void gp_Trsf::Multiply(const gp_Trsf& theT)
{
  // Every branch reads theT's fields only before it writes the same field of this, so theT may be *this.
  const gp_TrsfForm aMine = myForm;
  const gp_TrsfForm aTheirs = theT.myForm;
  switch (productBranchOf(aMine, aTheirs))
  {
    case kKeepThis:
      break;
    case kCopyOther:
    {
      myForm = theT.myForm;
      myScale = theT.myScale;
      myLoc = theT.myLoc;
      myMatrix = theT.myMatrix;
      break;
    }
    case kRotationRotation:
    {
      if (theT.myLoc.X() != 0.0 || theT.myLoc.Y() != 0.0 || theT.myLoc.Z() != 0.0)
      {
        myLoc.Add(theT.myLoc.Multiplied(myMatrix));
      }
      myMatrix.Multiply(theT.myMatrix);
      break;
    }
    case kTranslationTranslation:
    {
      myLoc.Add(theT.myLoc);
      break;
    }
    case kScaleScale:
    {
      myLoc.Add(theT.myLoc.Multiplied(myScale));
      myScale = myScale * theT.myScale;
      break;
    }
    case kPntMirrorPntMirror:
    {
      myScale = 1.0;
      myForm = gp_Translation;
      myLoc.Add(theT.myLoc.Reversed());
      break;
    }
    case kAx1MirrorAx1Mirror:
    {
      myForm = gp_Rotation;
      myLoc.Add(theT.myLoc.Multiplied(myMatrix));
      myMatrix.Multiply(theT.myMatrix);
      break;
    }
    case kRotationLikeTranslation:
    {
      gp_XYZ aShift = theT.myLoc;
      aShift.Multiply(myMatrix);
      if (myScale != 1.0)
      {
        aShift.Multiply(myScale);
      }
      myLoc.Add(aShift);
      break;
    }
    case kHomothetyTranslation:
    {
      gp_XYZ aShift = theT.myLoc;
      aShift.Multiply(myScale);
      myLoc.Add(aShift);
      break;
    }
    case kTranslationRotationLike:
    {
      myForm = gp_CompoundTrsf;
      myScale = theT.myScale;
      myLoc.Add(theT.myLoc);
      myMatrix = theT.myMatrix;
      break;
    }
    case kTranslationHomothety:
    {
      myForm = theT.myForm;
      myLoc.Add(theT.myLoc);
      myScale = theT.myScale;
      break;
    }
    case kHomothetyHomothety:
    {
      myForm = gp_CompoundTrsf;
      gp_XYZ aShift = theT.myLoc;
      aShift.Multiply(myScale);
      myLoc.Add(aShift);
      myScale = myScale * theT.myScale;
      break;
    }
    case kRotationLikeHomothety:
    {
      myForm = gp_CompoundTrsf;
      gp_XYZ aShift = theT.myLoc;
      if (myScale == 1.0)
      {
        myScale = theT.myScale;
        aShift.Multiply(myMatrix);
      }
      else
      {
        aShift.Multiply(myMatrix);
        aShift.Multiply(myScale);
        myScale = myScale * theT.myScale;
      }
      myLoc.Add(aShift);
      break;
    }
    case kHomothetyRotationLike:
    {
      myForm = gp_CompoundTrsf;
      gp_XYZ aShift = theT.myLoc;
      aShift.Multiply(myScale);
      myLoc.Add(aShift);
      myScale = myScale * theT.myScale;
      myMatrix = theT.myMatrix;
      break;
    }
    case kGeneral:
    {
      myForm = gp_CompoundTrsf;
      gp_XYZ aShift = theT.myLoc;
      aShift.Multiply(myMatrix);
      if (myScale != 1.0)
      {
        aShift.Multiply(myScale);
        myScale = myScale * theT.myScale;
      }
      else
      {
        myScale = theT.myScale;
      }
      myLoc.Add(aShift);
      myMatrix.Multiply(theT.myMatrix);
      break;
    }
  }
}

void gp_Trsf::PreMultiply(const gp_Trsf& theT)
{
  // theT's fields are read where they are used: when theT is *this, later steps see the updated values.
  const gp_TrsfForm aMine = myForm;
  const gp_TrsfForm aTheirs = theT.myForm;
  switch (productBranchOf(aMine, aTheirs))
  {
    case kKeepThis:
      break;
    case kCopyOther:
    {
      myForm = theT.myForm;
      myScale = theT.myScale;
      myLoc = theT.myLoc;
      myMatrix = theT.myMatrix;
      break;
    }
    case kRotationRotation:
    {
      myLoc.Multiply(theT.myMatrix);
      myLoc.Add(theT.myLoc);
      myMatrix.PreMultiply(theT.myMatrix);
      break;
    }
    case kTranslationTranslation:
    {
      myLoc.Add(theT.myLoc);
      break;
    }
    case kScaleScale:
    {
      myLoc.Multiply(theT.myScale);
      myLoc.Add(theT.myLoc);
      myScale = myScale * theT.myScale;
      break;
    }
    case kPntMirrorPntMirror:
    {
      myScale = 1.0;
      myForm = gp_Translation;
      myLoc.Reverse();
      myLoc.Add(theT.myLoc);
      break;
    }
    case kAx1MirrorAx1Mirror:
    {
      myForm = gp_Rotation;
      myLoc.Multiply(theT.myMatrix);
      myLoc.Add(theT.myLoc);
      myMatrix.PreMultiply(theT.myMatrix);
      break;
    }
    case kRotationLikeTranslation:
    {
      myLoc.Add(theT.myLoc);
      break;
    }
    case kHomothetyTranslation:
    {
      myLoc.Add(theT.myLoc);
      break;
    }
    case kTranslationRotationLike:
    {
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
    }
    case kTranslationHomothety:
    {
      myLoc.Multiply(theT.myScale);
      myLoc.Add(theT.myLoc);
      myScale = theT.myScale;
      myForm = theT.myForm;
      break;
    }
    case kHomothetyHomothety:
    {
      myForm = gp_CompoundTrsf;
      myLoc.Multiply(theT.myScale);
      myLoc.Add(theT.myLoc);
      myScale = myScale * theT.myScale;
      break;
    }
    case kRotationLikeHomothety:
    {
      myForm = gp_CompoundTrsf;
      myLoc.Multiply(theT.myScale);
      myLoc.Add(theT.myLoc);
      myScale = myScale * theT.myScale;
      break;
    }
    case kHomothetyRotationLike:
    {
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
    }
    case kGeneral:
    {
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
}

void gp_Trsf::Power(const Standard_Integer theN)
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
    for (;;)
    {
      if (aRemaining % 2 == 1)
      {
        myLoc.Add(aStep);
      }
      if (aRemaining == 1)
      {
        break;
      }
      aStep.Add(aStep);
      aRemaining /= 2;
    }
  }
  else if (myForm == gp_Scale)
  {
    gp_XYZ aStep = myLoc;
    Standard_Real aFactor = myScale;
    for (;;)
    {
      if (aRemaining % 2 == 1)
      {
        myLoc.Add(aStep.Multiplied(myScale));
        myScale = myScale * aFactor;
      }
      if (aRemaining == 1)
      {
        break;
      }
      aStep.Add(aStep.Multiplied(aFactor));
      aFactor = aFactor * aFactor;
      aRemaining /= 2;
    }
  }
  else if (myForm == gp_Rotation)
  {
    gp_Mat aPower = myMatrix;
    if (myLoc.X() == 0.0 && myLoc.Y() == 0.0 && myLoc.Z() == 0.0)
    {
      for (;;)
      {
        if (aRemaining % 2 == 1)
        {
          myMatrix.Multiply(aPower);
        }
        if (aRemaining == 1)
        {
          break;
        }
        aPower.Multiply(aPower);
        aRemaining /= 2;
      }
    }
    else
    {
      gp_XYZ aStep = myLoc;
      for (;;)
      {
        if (aRemaining % 2 == 1)
        {
          myLoc.Add(aStep.Multiplied(myMatrix));
          myMatrix.Multiply(aPower);
        }
        if (aRemaining == 1)
        {
          break;
        }
        aStep.Add(aStep.Multiplied(aPower));
        aPower.Multiply(aPower);
        aRemaining /= 2;
      }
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
    myForm = gp_CompoundTrsf;
    gp_XYZ aStep = myLoc;
    Standard_Real aFactor = myScale;
    gp_Mat aPower = myMatrix;
    for (;;)
    {
      if (aRemaining % 2 == 1)
      {
        myLoc.Add((aStep.Multiplied(myMatrix)).Multiplied(myScale));
        myScale = myScale * aFactor;
        myMatrix.Multiply(aPower);
      }
      if (aRemaining == 1)
      {
        break;
      }
      aFactor = aFactor * aFactor;
      aStep.Add((aStep.Multiplied(aPower)).Multiplied(aFactor));
      aPower.Multiply(aPower);
      aRemaining /= 2;
    }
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
  if (!TKMathLite_Json::ProcessStreamName(aText, "Location", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 3, aLocation.ChangeData()))
  {
    return Standard_False;
  }
  SetTranslation(gp_Vec(aLocation));

  Standard_Real aRows[9];
  if (!TKMathLite_Json::ProcessStreamName(aText, "Matrix", aPos)
      || !TKMathLite_Json::InitRealValues(aText, aPos, 9, aRows))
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
