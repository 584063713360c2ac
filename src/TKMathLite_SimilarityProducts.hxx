// TKMath-lite: the products of two similarities (gp_Trsf::Multiply and PreMultiply), written once on the
// fields by reference, so that gp_GTrsf applies them to its own fields where it holds a similarity, with no
// gp_Trsf copied on the stack and read straight back (not installed, not public API).
#ifndef TKMathLite_TKMathLite_SimilarityProducts_hxx
#define TKMathLite_TKMathLite_SimilarityProducts_hxx

#include "Standard_Macro.hxx"
#include "Standard_TypeDef.hxx"
#include "gp_Mat.hxx"
#include "gp_TrsfForm.hxx"
#include "gp_XYZ.hxx"

TKMATHLITE_NS_BEGIN

namespace TKMathLite_SimilarityProducts
{
namespace
{
//! True for the forms whose matrix is a general rotation: compound, rotation, axis and plane mirrors
//! (tested in this order).
constexpr bool isRotationLike(const gp_TrsfForm theForm)
{
  return theForm == gp_CompoundTrsf || theForm == gp_Rotation || theForm == gp_Ax1Mirror || theForm == gp_Ax2Mirror;
}

//! True for the forms whose matrix is the identity with a non-unit scale: scale, then point mirror.
constexpr bool isHomothety(const gp_TrsfForm theForm) { return theForm == gp_Scale || theForm == gp_PntMirror; }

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
  return theTheirs == gp_Identity                                                 ? kKeepThis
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
      aTable.at[aMine][aTheirs] = productBranch(static_cast<gp_TrsfForm>(aMine), static_cast<gp_TrsfForm>(aTheirs));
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

//! theLeft * theRight into theProd, entry (i, j) = l(i,0) r(0,j) + l(i,1) r(1,j) + l(i,2) r(2,j) as
//! gp_Mat::Multiply sums it. All nine products are formed before theProd is written, so theProd may
//! be either operand. Forced inline: the callers keep their matrices in registers, and a
//! link-time-optimised program can run out of inlining budget before it reaches this (the
//! benchmark binary does), which leaves a call with both matrices passed through memory.
//! Callers pass a local copy of a matrix they have just copied (store forwarding: docs/performance.md).
TKMATHLITE_ALWAYS_INLINE void multiplyEntries(const Standard_Real theLeft[3][3], const Standard_Real theRight[3][3],
                                              Standard_Real theProd[3][3])
{
  Standard_Real aProd[3][3];
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      aProd[aRow][aCol] = theLeft[aRow][0] * theRight[0][aCol] + theLeft[aRow][1] * theRight[1][aCol] +
                          theLeft[aRow][2] * theRight[2][aCol];
    }
  }
  for (int aRow = 0; aRow < 3; ++aRow)
  {
    for (int aCol = 0; aCol < 3; ++aCol)
    {
      theProd[aRow][aCol] = aProd[aRow][aCol];
    }
  }
}

//! theMatrix * theXYZ, row i = m(i,0) x + m(i,1) y + m(i,2) z as gp_XYZ::Multiplied(gp_Mat); forced
//! inline for the same reason as multiplyEntries.
TKMATHLITE_ALWAYS_INLINE gp_XYZ matrixTimes(const Standard_Real theMatrix[3][3], const gp_XYZ& theXYZ)
{
  const Standard_Real aX = theXYZ.X();
  const Standard_Real aY = theXYZ.Y();
  const Standard_Real aZ = theXYZ.Z();
  return gp_XYZ(theMatrix[0][0] * aX + theMatrix[0][1] * aY + theMatrix[0][2] * aZ,
                theMatrix[1][0] * aX + theMatrix[1][1] * aY + theMatrix[1][2] * aZ,
                theMatrix[2][0] * aX + theMatrix[2][1] * aY + theMatrix[2][2] * aZ);
}

//! The entries of theMatrix (gp_Mat is standard-layout, its one member the 3 x 3 array).
TKMATHLITE_ALWAYS_INLINE const Standard_Real (&entriesOf(const gp_Mat& theMatrix))[3][3]
{
  return *reinterpret_cast<const Standard_Real(*)[3][3]>(&theMatrix);
}

//! The fields of a similarity that a product writes: its form, scale factor, matrix (as the gp_Mat and as its
//! entries, the same storage) and translation. The owner (gp_Trsf, or gp_GTrsf outside the form gp_Other)
//! fills it in with its own members.
struct Similarity
{
  gp_TrsfForm& Form;
  Standard_Real& Scale;
  gp_Mat& Matrix;
  Standard_Real (&Entries)[3][3];
  gp_XYZ& Loc;
};

//! The same fields, read only.
struct ConstSimilarity
{
  const gp_TrsfForm& Form;
  const Standard_Real& Scale;
  const gp_Mat& Matrix;
  const Standard_Real (&Entries)[3][3];
  const gp_XYZ& Loc;
};

//! theMine becomes theMine * theTheirs (theTheirs applied first), as gp_Trsf::Multiply defines it; the two may
//! be one object.
TKMATHLITE_ALWAYS_INLINE void multiplySimilarity(const Similarity& theMine, const ConstSimilarity& theTheirs)
{
  // Every branch reads a field of theTheirs only before it writes the same field of theMine, so the two may be
  // one object. The form is written last (store forwarding: docs/performance.md).
  const gp_TrsfForm aMine = theMine.Form;
  const gp_TrsfForm aTheirs = theTheirs.Form;
  switch (productBranchOf(aMine, aTheirs))
  {
  case kKeepThis:
    break;
  case kCopyOther:
  {
    theMine.Scale = theTheirs.Scale;
    theMine.Loc = theTheirs.Loc;
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = theTheirs.Form;
    break;
  }
  case kRotationRotation:
  {
    if (theTheirs.Loc.X() != 0.0 || theTheirs.Loc.Y() != 0.0 || theTheirs.Loc.Z() != 0.0)
    {
      theMine.Loc.Add(matrixTimes(theMine.Entries, theTheirs.Loc));
    }
    multiplyEntries(theMine.Entries, theTheirs.Entries, theMine.Entries);
    break;
  }
  case kTranslationTranslation:
  {
    theMine.Loc.Add(theTheirs.Loc);
    break;
  }
  case kScaleScale:
  {
    theMine.Loc.Add(theTheirs.Loc.Multiplied(theMine.Scale));
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    break;
  }
  case kPntMirrorPntMirror:
  {
    theMine.Scale = 1.0;
    theMine.Loc.Add(theTheirs.Loc.Reversed());
    theMine.Form = gp_Translation;
    break;
  }
  case kAx1MirrorAx1Mirror:
  {
    theMine.Loc.Add(matrixTimes(theMine.Entries, theTheirs.Loc));
    multiplyEntries(theMine.Entries, theTheirs.Entries, theMine.Entries);
    theMine.Form = gp_Rotation;
    break;
  }
  case kRotationLikeTranslation:
  {
    gp_XYZ aShift = matrixTimes(theMine.Entries, theTheirs.Loc);
    if (theMine.Scale != 1.0)
    {
      aShift.Multiply(theMine.Scale);
    }
    theMine.Loc.Add(aShift);
    break;
  }
  case kHomothetyTranslation:
  {
    gp_XYZ aShift = theTheirs.Loc;
    aShift.Multiply(theMine.Scale);
    theMine.Loc.Add(aShift);
    break;
  }
  case kTranslationRotationLike:
  {
    theMine.Scale = theTheirs.Scale;
    theMine.Loc.Add(theTheirs.Loc);
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kTranslationHomothety:
  {
    theMine.Loc.Add(theTheirs.Loc);
    theMine.Scale = theTheirs.Scale;
    theMine.Form = theTheirs.Form;
    break;
  }
  case kHomothetyHomothety:
  {
    gp_XYZ aShift = theTheirs.Loc;
    aShift.Multiply(theMine.Scale);
    theMine.Loc.Add(aShift);
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kRotationLikeHomothety:
  {
    gp_XYZ aShift = matrixTimes(theMine.Entries, theTheirs.Loc);
    if (theMine.Scale == 1.0)
    {
      theMine.Scale = theTheirs.Scale;
    }
    else
    {
      aShift.Multiply(theMine.Scale);
      theMine.Scale = theMine.Scale * theTheirs.Scale;
    }
    theMine.Loc.Add(aShift);
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kHomothetyRotationLike:
  {
    gp_XYZ aShift = theTheirs.Loc;
    aShift.Multiply(theMine.Scale);
    theMine.Loc.Add(aShift);
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kGeneral:
  {
    gp_XYZ aShift = matrixTimes(theMine.Entries, theTheirs.Loc);
    if (theMine.Scale != 1.0)
    {
      aShift.Multiply(theMine.Scale);
      theMine.Scale = theMine.Scale * theTheirs.Scale;
    }
    else
    {
      theMine.Scale = theTheirs.Scale;
    }
    theMine.Loc.Add(aShift);
    multiplyEntries(theMine.Entries, theTheirs.Entries, theMine.Entries);
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  }
}

//! theMine becomes theTheirs * theMine (theMine applied first), as gp_Trsf::PreMultiply defines it;
//! theTheirsIsMine tells that the two are one object.
TKMATHLITE_ALWAYS_INLINE void preMultiplySimilarity(const Similarity& theMine, const ConstSimilarity& theTheirs,
                                                    const bool theTheirsIsMine)
{
  // theTheirs's fields are read where they are used: when it is theMine (theTheirsIsMine), later steps see the
  // updated values. The new translation is built in a local and stored once; aTheirLocAfter is theTheirs's
  // translation as read once theMine's has become theNewLoc. The form is written last, as in
  // multiplySimilarity. theMine's matrix, the right factor, is read through a copy (aMyMatrix): see
  // multiplyEntries.
  const auto aTheirLocAfter = [&theTheirs, theTheirsIsMine](const gp_XYZ& theNewLoc) -> gp_XYZ
  { return theTheirsIsMine ? theNewLoc : theTheirs.Loc; };
  const gp_TrsfForm aMine = theMine.Form;
  const gp_TrsfForm aTheirs = theTheirs.Form;
  switch (productBranchOf(aMine, aTheirs))
  {
  case kKeepThis:
    break;
  case kCopyOther:
  {
    theMine.Scale = theTheirs.Scale;
    theMine.Loc = theTheirs.Loc;
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = theTheirs.Form;
    break;
  }
  case kRotationRotation:
  {
    const gp_Mat aMyMatrix = theMine.Matrix;
    gp_XYZ aLoc = matrixTimes(theTheirs.Entries, theMine.Loc);
    aLoc.Add(aTheirLocAfter(aLoc));
    theMine.Loc = aLoc;
    multiplyEntries(theTheirs.Entries, entriesOf(aMyMatrix), theMine.Entries);
    break;
  }
  case kTranslationTranslation:
  {
    theMine.Loc.Add(theTheirs.Loc);
    break;
  }
  case kScaleScale:
  {
    gp_XYZ aLoc = theMine.Loc;
    aLoc.Multiply(theTheirs.Scale);
    aLoc.Add(aTheirLocAfter(aLoc));
    theMine.Loc = aLoc;
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    break;
  }
  case kPntMirrorPntMirror:
  {
    theMine.Scale = 1.0;
    gp_XYZ aLoc = theMine.Loc.Reversed();
    aLoc.Add(aTheirLocAfter(aLoc));
    theMine.Loc = aLoc;
    theMine.Form = gp_Translation;
    break;
  }
  case kAx1MirrorAx1Mirror:
  {
    const gp_Mat aMyMatrix = theMine.Matrix;
    gp_XYZ aLoc = matrixTimes(theTheirs.Entries, theMine.Loc);
    aLoc.Add(aTheirLocAfter(aLoc));
    theMine.Loc = aLoc;
    multiplyEntries(theTheirs.Entries, entriesOf(aMyMatrix), theMine.Entries);
    theMine.Form = gp_Rotation;
    break;
  }
  case kRotationLikeTranslation:
  {
    theMine.Loc.Add(theTheirs.Loc);
    break;
  }
  case kHomothetyTranslation:
  {
    theMine.Loc.Add(theTheirs.Loc);
    break;
  }
  case kTranslationRotationLike:
  {
    // The forms differ, so theTheirs is not theMine: its fields are read in any order.
    gp_XYZ aLoc = matrixTimes(theTheirs.Entries, theMine.Loc);
    if (theTheirs.Scale != 1.0)
    {
      theMine.Scale = theTheirs.Scale;
      aLoc.Multiply(theTheirs.Scale);
    }
    aLoc.Add(theTheirs.Loc);
    theMine.Loc = aLoc;
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kTranslationHomothety:
  {
    gp_XYZ aLoc = theMine.Loc;
    aLoc.Multiply(theTheirs.Scale);
    aLoc.Add(theTheirs.Loc);
    theMine.Loc = aLoc;
    theMine.Scale = theTheirs.Scale;
    theMine.Form = theTheirs.Form;
    break;
  }
  case kHomothetyHomothety:
  {
    gp_XYZ aLoc = theMine.Loc;
    aLoc.Multiply(theTheirs.Scale);
    aLoc.Add(theTheirs.Loc);
    theMine.Loc = aLoc;
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kRotationLikeHomothety:
  {
    gp_XYZ aLoc = theMine.Loc;
    aLoc.Multiply(theTheirs.Scale);
    aLoc.Add(theTheirs.Loc);
    theMine.Loc = aLoc;
    theMine.Scale = theMine.Scale * theTheirs.Scale;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kHomothetyRotationLike:
  {
    // The forms differ, so theTheirs is not theMine.
    gp_XYZ aLoc = matrixTimes(theTheirs.Entries, theMine.Loc);
    if (theTheirs.Scale != 1.0)
    {
      aLoc.Multiply(theTheirs.Scale);
      theMine.Scale = theTheirs.Scale * theMine.Scale;
    }
    aLoc.Add(theTheirs.Loc);
    theMine.Loc = aLoc;
    theMine.Matrix = theTheirs.Matrix;
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  case kGeneral:
  {
    const gp_Mat aMyMatrix = theMine.Matrix;
    gp_XYZ aLoc = matrixTimes(theTheirs.Entries, theMine.Loc);
    if (theTheirs.Scale != 1.0)
    {
      aLoc.Multiply(theTheirs.Scale);
      theMine.Scale = theMine.Scale * theTheirs.Scale;
    }
    aLoc.Add(aTheirLocAfter(aLoc));
    theMine.Loc = aLoc;
    multiplyEntries(theTheirs.Entries, entriesOf(aMyMatrix), theMine.Entries);
    theMine.Form = gp_CompoundTrsf;
    break;
  }
  }
}
} // namespace
} // namespace TKMathLite_SimilarityProducts

TKMATHLITE_NS_END

#endif
