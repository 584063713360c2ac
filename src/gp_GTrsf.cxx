// TKMath-lite: out-of-line members of gp_GTrsf (translation part, form, inverse, products, powers, JSON).
#include "gp_GTrsf.hxx"

#include <cmath>
#include <sstream>
#include <string>

#include "Standard_ConstructionError.hxx"
#include "TKMathLite_Json.hxx"
#include "TKMathLite_SimilarityProducts.hxx"

TKMATHLITE_NS_BEGIN

using namespace TKMathLite_SimilarityProducts;

namespace
{
//! How far A^T A may be from the identity, entry by entry, for A = M / cbrt(det M) to count as orthogonal.
const Standard_Real kOrthogonalityTolerance = 1.e-12;

//! -x for x < 0, x otherwise (only compared with a threshold, so -0 and NaN need no care).
inline Standard_Real magnitudeOf(const Standard_Real theX) { return theX < 0.0 ? -theX : theX; }
} // namespace

void gp_GTrsf::SetTranslationPart(const gp_XYZ& theCoord)
{
  myLoc = theCoord;
  // No test for a null vector: the identity becomes a translation even for t = 0.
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

void gp_GTrsf::SetForm()
{
  // Normalise M by the cube root of its determinant; M is a similarity exactly when the result A is
  // orthogonal, i.e. A^T A is the identity.
  gp_Mat aNormalised = myMatrix;
  const Standard_Real aDet = aNormalised.Determinant();
  if (magnitudeOf(aDet) < gp::Resolution())
  {
    throw Standard_ConstructionError("gp_GTrsf::SetForm() - null determinant");
  }
  // A NaN determinant takes the negative branch.
  const Standard_Real aCubeRoot = aDet > 0.0 ? std::pow(aDet, 1. / 3.) : -std::pow(-aDet, 1. / 3.);
  aNormalised.Divide(aCubeRoot);

  gp_Mat aGram = aNormalised;
  aGram.Transpose();
  aGram.Multiply(aNormalised);
  gp_Mat anIdentity;
  anIdentity.SetIdentity();
  aGram.Subtract(anIdentity);

  if (myForm == gp_Other)
  {
    myForm = gp_CompoundTrsf;
  }
  // NaN entries pass the test (the comparison is false), as do entries within the tolerance.
  for (Standard_Integer aRow = 1; aRow <= 3; ++aRow)
  {
    for (Standard_Integer aCol = 1; aCol <= 3; ++aCol)
    {
      if (magnitudeOf(aGram.Value(aRow, aCol)) > kOrthogonalityTolerance)
      {
        myForm = gp_Other;
        return;
      }
    }
  }
}

void gp_GTrsf::Invert()
{
  if (myForm == gp_Other)
  {
    // x -> M^-1 (x - t): M inverted without a singularity test, then t -> -(M^-1 t).
    myMatrix.Invert();
    myLoc.Multiply(myMatrix);
    myLoc.Reverse();
    return;
  }
  gp_Trsf aSimilarity = Trsf();
  aSimilarity.Invert();
  SetTrsf(aSimilarity);
}

void gp_GTrsf::Multiply(const gp_GTrsf& theT)
{
  if (myForm == gp_Other || theT.myForm == gp_Other)
  {
    // (M, t) o (M', t') = (M M', t + M t'); the scales are not used, this one is kept.
    myForm = gp_Other;
    const gp_XYZ anImage = theT.myLoc.Multiplied(myMatrix);
    myLoc.Add(anImage);
    myMatrix.Multiply(theT.myMatrix);
    return;
  }
  // Both are similarities: gp_Trsf's product on the fields themselves (theT may be this object: each of its
  // fields is read before the same field of this is written).
  multiplySimilarity(Similarity{myForm, myScale, myMatrix, myMatrix.myMat, myLoc},
                     ConstSimilarity{theT.myForm, theT.myScale, theT.myMatrix, theT.myMatrix.myMat, theT.myLoc});
}

void gp_GTrsf::PreMultiply(const gp_GTrsf& theT)
{
  if (myForm == gp_Other || theT.myForm == gp_Other)
  {
    // (M', t') o (M, t) = (M' M, M' t + t'); t' is read after t changed (they are one when theT is this).
    myForm = gp_Other;
    myLoc.Multiply(theT.myMatrix);
    myLoc.Add(theT.myLoc);
    myMatrix.PreMultiply(theT.myMatrix);
    return;
  }
  // Both are similarities: gp_Trsf's product on the fields themselves, with theT taken as a separate object
  // even when it is this one (its value before the product, as for two gp_Trsf copies).
  if (&theT == this)
  {
    const gp_GTrsf aCopy = theT;
    PreMultiply(aCopy);
    return;
  }
  preMultiplySimilarity(Similarity{myForm, myScale, myMatrix, myMatrix.myMat, myLoc},
                        ConstSimilarity{theT.myForm, theT.myScale, theT.myMatrix, theT.myMatrix.myMat, theT.myLoc},
                        false);
}

void gp_GTrsf::Power(const Standard_Integer theN)
{
  if (theN == 0)
  {
    myScale = 1.0;
    myForm = gp_Identity;
    myMatrix.SetIdentity();
    myLoc = gp_XYZ(0.0, 0.0, 0.0);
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
  if (myForm != gp_Other)
  {
    gp_Trsf aSimilarity = Trsf();
    aSimilarity.Power(theN);
    SetTrsf(aSimilarity);
    return;
  }
  // gp_Other: binary powering of (M, t) to the power |theN|, without inverting for a negative theN.
  // The count of remaining factors is |theN| - 1 in 32-bit wrap-around arithmetic (INT_MIN gives INT_MAX).
  const unsigned int aMagnitude = theN < 0 ? 0u - static_cast<unsigned int>(theN) : static_cast<unsigned int>(theN);
  Standard_Integer aRemaining = static_cast<Standard_Integer>(aMagnitude - 1u);
  // (aPowerMatrix, aPowerLoc) is this map to the powers 1, 2, 4, ...; the result accumulates in myMatrix, myLoc.
  gp_XYZ aPowerLoc = myLoc;
  gp_Mat aPowerMatrix = myMatrix;
  for (;;)
  {
    if (aRemaining % 2 == 1)
    {
      const gp_XYZ anImage = aPowerLoc.Multiplied(myMatrix);
      myLoc.Add(anImage);
      myMatrix.Multiply(aPowerMatrix);
      if (aRemaining == 1)
      {
        return;
      }
    }
    const gp_XYZ aStep = aPowerLoc.Multiplied(aPowerMatrix);
    aPowerLoc.Add(aStep);
    aPowerMatrix.Multiply(aPowerMatrix);
    aRemaining /= 2;
  }
}

void gp_GTrsf::DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth) const
{
  TKMathLite_Json::AddValuesSeparator(theOStream);
  theOStream << "\"";
  theOStream << "className";
  theOStream << "\": \"";
  theOStream << "gp_GTrsf";
  theOStream << "\"";
  if (theDepth != 0)
  {
    // Each nested record goes through a stream of its own (default formatting). The nested depth wraps
    // around at INT_MIN as the reference's int arithmetic does on this target.
    const Standard_Integer aNestedDepth = static_cast<Standard_Integer>(static_cast<unsigned int>(theDepth) - 1u);
    {
      std::stringstream aNested;
      myMatrix.DumpJson(aNested, aNestedDepth);
      const std::string aNestedText = TKMathLite_Json::Text(aNested);
      TKMathLite_Json::AddValuesSeparator(theOStream);
      theOStream << "\"";
      theOStream << "matrix";
      theOStream << "\": {";
      theOStream << aNestedText.c_str();
      theOStream << "}";
    }
    {
      std::stringstream aNested;
      myLoc.DumpJson(aNested, aNestedDepth);
      const std::string aNestedText = TKMathLite_Json::Text(aNested);
      TKMathLite_Json::AddValuesSeparator(theOStream);
      theOStream << "\"";
      theOStream << "loc";
      theOStream << "\": {";
      theOStream << aNestedText.c_str();
      theOStream << "}";
    }
  }
  TKMathLite_Json::DumpIntegerField(theOStream, "shape", static_cast<Standard_Integer>(myForm));
  TKMathLite_Json::DumpRealField(theOStream, "scale", myScale);
}

TKMATHLITE_NS_END
