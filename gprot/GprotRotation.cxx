// gprot: rotation forms and the conversions through gp_Quaternion.
#include "GprotRotation.hxx"

#include "GprotQuote.hxx"

#include <Standard_Failure.hxx>
#include <gp_Mat.hxx>
#include <gp_Vec.hxx>

#include <cctype>
#include <cmath>
#include <cstdio>

namespace gprot
{

namespace
{

//! OCCT's enumerator names, in enum order (the index is the enum value).
const char* const kSequenceNames[kSequenceCount] = {
    "gp_EulerAngles",   "gp_YawPitchRoll",  "gp_Extrinsic_XYZ", "gp_Extrinsic_XZY", "gp_Extrinsic_YZX",
    "gp_Extrinsic_YXZ", "gp_Extrinsic_ZXY", "gp_Extrinsic_ZYX", "gp_Intrinsic_XYZ", "gp_Intrinsic_XZY",
    "gp_Intrinsic_YZX", "gp_Intrinsic_YXZ", "gp_Intrinsic_ZXY", "gp_Intrinsic_ZYX", "gp_Extrinsic_XYX",
    "gp_Extrinsic_XZX", "gp_Extrinsic_YZY", "gp_Extrinsic_YXY", "gp_Extrinsic_ZYZ", "gp_Extrinsic_ZXZ",
    "gp_Intrinsic_XYX", "gp_Intrinsic_XZX", "gp_Intrinsic_YZY", "gp_Intrinsic_YXY", "gp_Intrinsic_ZXZ",
    "gp_Intrinsic_ZYZ"};

const char* const kQuatFields[] = {"x", "y", "z", "w"};
const char* const kQuatWxyzFields[] = {"w", "x", "y", "z"};
const char* const kMatrixFields[] = {"m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33"};
const char* const kAxisAngleFields[] = {"x", "y", "z", "angle"};
const char* const kEulerFields[] = {"alpha", "beta", "gamma"};

std::string lowered(const std::string& theText)
{
  std::string aResult(theText);
  for (char& aChar : aResult)
  {
    aChar = static_cast<char>(std::tolower(static_cast<unsigned char>(aChar)));
  }
  return aResult;
}

//! Refuses a matrix that is not a rotation: M^T M must be I and det M must be +1, within theTolerance.
bool checkRotationMatrix(const double* theM, double theTolerance, InputError& theError)
{
  double aWorst = 0.0;
  for (int aI = 0; aI < 3; ++aI)
  {
    for (int aJ = 0; aJ < 3; ++aJ)
    {
      // Entry (i, j) of M^T M: the dot product of columns i and j.
      const double aDot = theM[aI] * theM[aJ] + theM[3 + aI] * theM[3 + aJ] + theM[6 + aI] * theM[6 + aJ];
      const double aDeviation = std::fabs(aDot - (aI == aJ ? 1.0 : 0.0));
      if (!(aDeviation <= aWorst))
      {
        aWorst = aDeviation; // also catches a NaN (overflowing entries)
      }
    }
  }
  const double aDet = theM[0] * (theM[4] * theM[8] - theM[5] * theM[7]) -
                      theM[1] * (theM[3] * theM[8] - theM[5] * theM[6]) +
                      theM[2] * (theM[3] * theM[7] - theM[4] * theM[6]);
  char aText[200];
  theError.firstField = 1;
  theError.lastField = 9;
  if (!(aWorst <= theTolerance))
  {
    std::snprintf(aText, sizeof(aText),
                  "not a rotation matrix: largest entry of |M^T M - I| is %.3g, above the tolerance %.3g (--tol)",
                  aWorst, theTolerance);
    theError.message = aText;
    return false;
  }
  if (!(aDet > 0.0))
  {
    std::snprintf(aText, sizeof(aText),
                  "not a rotation matrix: determinant %.6g, a reflection (orthonormal but left-handed)", aDet);
    theError.message = aText;
    return false;
  }
  return true;
}

void addForm(std::vector<Form>& theForms, const Form& theForm)
{
  for (const Form& anExisting : theForms)
  {
    if (anExisting.kind == theForm.kind && (theForm.kind != Kind::Euler || anExisting.sequence == theForm.sequence))
    {
      return; // asked twice: printed once
    }
  }
  theForms.push_back(theForm);
}

void addAllEuler(std::vector<Form>& theForms)
{
  for (int anIndex = 0; anIndex < kSequenceCount; ++anIndex)
  {
    Form aForm;
    aForm.kind = Kind::Euler;
    aForm.sequence = static_cast<gp_EulerSequence>(anIndex);
    addForm(theForms, aForm);
  }
}

} // namespace

const char* sequenceName(gp_EulerSequence theSequence)
{
  const int anIndex = static_cast<int>(theSequence);
  return anIndex >= 0 && anIndex < kSequenceCount ? kSequenceNames[anIndex] : "?";
}

bool parseSequence(const std::string& theName, gp_EulerSequence& theSequence)
{
  std::string aName = lowered(theName);
  if (aName.compare(0, 3, "gp_") != 0)
  {
    aName = "gp_" + aName;
  }
  for (int anIndex = 0; anIndex < kSequenceCount; ++anIndex)
  {
    if (aName == lowered(kSequenceNames[anIndex]))
    {
      theSequence = static_cast<gp_EulerSequence>(anIndex);
      return true;
    }
  }
  return false;
}

bool parseForm(const std::string& theText, Form& theForm, std::string& theError)
{
  const std::string aText = lowered(theText);
  if (aText == "quat" || aText == "quaternion")
  {
    theForm.kind = Kind::Quat;
    return true;
  }
  if (aText == "quat-wxyz")
  {
    theForm.kind = Kind::QuatWxyz;
    return true;
  }
  if (aText == "matrix")
  {
    theForm.kind = Kind::Matrix;
    return true;
  }
  if (aText == "axis-angle")
  {
    theForm.kind = Kind::AxisAngle;
    return true;
  }
  std::string aSequenceText = theText;
  if (aText.compare(0, 6, "euler:") == 0)
  {
    aSequenceText = theText.substr(6);
  }
  if (parseSequence(aSequenceText, theForm.sequence))
  {
    theForm.kind = Kind::Euler;
    return true;
  }
  theError = "unknown rotation form " + quoteField(theText) +
             " (expected quat, quat-wxyz, matrix, axis-angle or euler:<sequence>; gprot --list-sequences)";
  return false;
}

bool parseFormList(const std::string& theList, std::vector<Form>& theForms, std::string& theError)
{
  std::size_t aStart = 0;
  while (aStart <= theList.size())
  {
    std::size_t anEnd = theList.find(',', aStart);
    if (anEnd == std::string::npos)
    {
      anEnd = theList.size();
    }
    const std::string anItem = theList.substr(aStart, anEnd - aStart);
    const std::string aLower = lowered(anItem);
    if (aLower == "all")
    {
      Form aForm;
      aForm.kind = Kind::Quat;
      addForm(theForms, aForm);
      aForm.kind = Kind::Matrix;
      addForm(theForms, aForm);
      aForm.kind = Kind::AxisAngle;
      addForm(theForms, aForm);
      addAllEuler(theForms);
    }
    else if (aLower == "euler:all" || aLower == "euler")
    {
      addAllEuler(theForms);
    }
    else if (anItem.empty())
    {
      theError = "empty item in " + quoteField(theList);
      return false;
    }
    else
    {
      Form aForm;
      if (!parseForm(anItem, aForm, theError))
      {
        return false;
      }
      addForm(theForms, aForm);
    }
    aStart = anEnd + 1;
  }
  return true;
}

std::string formName(const Form& theForm)
{
  switch (theForm.kind)
  {
  case Kind::Quat:
    return "quat";
  case Kind::QuatWxyz:
    return "quat-wxyz";
  case Kind::Matrix:
    return "matrix";
  case Kind::AxisAngle:
    return "axis-angle";
  case Kind::Euler:
    return std::string("euler:") + sequenceName(theForm.sequence);
  }
  return "?";
}

int fieldCount(Kind theKind)
{
  switch (theKind)
  {
  case Kind::Matrix:
    return 9;
  case Kind::Euler:
    return 3;
  default:
    return 4;
  }
}

const char* fieldName(Kind theKind, int theIndex)
{
  switch (theKind)
  {
  case Kind::Quat:
    return kQuatFields[theIndex];
  case Kind::QuatWxyz:
    return kQuatWxyzFields[theIndex];
  case Kind::Matrix:
    return kMatrixFields[theIndex];
  case Kind::AxisAngle:
    return kAxisAngleFields[theIndex];
  case Kind::Euler:
    return kEulerFields[theIndex];
  }
  return "?";
}

bool isAngleField(Kind theKind, int theIndex)
{
  return theKind == Kind::Euler || (theKind == Kind::AxisAngle && theIndex == 3);
}

bool toQuaternion(const Form& theForm, const double* theValues, const InputSettings& theSettings,
                  gp_Quaternion& theRotation, InputError& theError)
{
  const auto anAngle = [&](double theValue) { return theSettings.degrees ? toRadians(theValue) : theValue; };
  switch (theForm.kind)
  {
  case Kind::Quat:
  case Kind::QuatWxyz:
  {
    const bool isWxyz = theForm.kind == Kind::QuatWxyz;
    const double aX = theValues[isWxyz ? 1 : 0];
    const double aY = theValues[isWxyz ? 2 : 1];
    const double aZ = theValues[isWxyz ? 3 : 2];
    const double aW = theValues[isWxyz ? 0 : 3];
    theRotation.Set(aX, aY, aZ, aW);
    const double aSquareNorm = theRotation.SquareNorm();
    if (!(aSquareNorm > 0.0) || !std::isfinite(2.0 / aSquareNorm) || !std::isfinite(aSquareNorm))
    {
      theError.firstField = 1;
      theError.lastField = 4;
      const bool isZero = aX == 0.0 && aY == 0.0 && aZ == 0.0 && aW == 0.0;
      theError.message = isZero ? "a quaternion of zero length is not a rotation"
                                : "quaternion length out of range (its square must be a normal double)";
      return false;
    }
    return true;
  }
  case Kind::Matrix:
  {
    if (!checkRotationMatrix(theValues, theSettings.orthoTolerance, theError))
    {
      return false;
    }
    theRotation.SetMatrix(gp_Mat(theValues[0], theValues[1], theValues[2], theValues[3], theValues[4], theValues[5],
                                 theValues[6], theValues[7], theValues[8]));
    return true;
  }
  case Kind::AxisAngle:
  {
    try
    {
      theRotation.SetVectorAndAngle(gp_Vec(theValues[0], theValues[1], theValues[2]), anAngle(theValues[3]));
    }
    catch (const Standard_Failure&)
    {
      theError.firstField = 1;
      theError.lastField = 3;
      theError.message = "the axis has zero length (gp_Vec::Normalized raised Standard_ConstructionError)";
      return false;
    }
    return true;
  }
  case Kind::Euler:
    theRotation.SetEulerAngles(theForm.sequence, anAngle(theValues[0]), anAngle(theValues[1]), anAngle(theValues[2]));
    return true;
  }
  return false;
}

void fromQuaternion(const gp_Quaternion& theRotation, const Form& theForm, bool theDegrees, double* theValues)
{
  const auto anAngle = [&](double theValue) { return theDegrees ? toDegrees(theValue) : theValue; };
  switch (theForm.kind)
  {
  case Kind::Quat:
    theValues[0] = theRotation.X();
    theValues[1] = theRotation.Y();
    theValues[2] = theRotation.Z();
    theValues[3] = theRotation.W();
    return;
  case Kind::QuatWxyz:
    theValues[0] = theRotation.W();
    theValues[1] = theRotation.X();
    theValues[2] = theRotation.Y();
    theValues[3] = theRotation.Z();
    return;
  case Kind::Matrix:
  {
    const gp_Mat aMatrix = theRotation.GetMatrix();
    for (int aRow = 1; aRow <= 3; ++aRow)
    {
      for (int aCol = 1; aCol <= 3; ++aCol)
      {
        theValues[(aRow - 1) * 3 + (aCol - 1)] = aMatrix(aRow, aCol);
      }
    }
    return;
  }
  case Kind::AxisAngle:
  {
    gp_Vec anAxis;
    double aRadians = 0.0;
    theRotation.GetVectorAndAngle(anAxis, aRadians);
    theValues[0] = anAxis.X();
    theValues[1] = anAxis.Y();
    theValues[2] = anAxis.Z();
    theValues[3] = anAngle(aRadians);
    return;
  }
  case Kind::Euler:
  {
    double anAlpha = 0.0, aBeta = 0.0, aGamma = 0.0;
    theRotation.GetEulerAngles(theForm.sequence, anAlpha, aBeta, aGamma);
    theValues[0] = anAngle(anAlpha);
    theValues[1] = anAngle(aBeta);
    theValues[2] = anAngle(aGamma);
    return;
  }
  }
}

} // namespace gprot
