// gprot: the forms a rotation can be written in, their names and fields, and the conversions between them
// through gp_Quaternion (TKMath-lite). Every number gprot prints comes from the library's own
// SetMatrix / GetMatrix / SetEulerAngles / GetEulerAngles / SetVectorAndAngle / GetVectorAndAngle.
#ifndef Gprot_Rotation_hxx
#define Gprot_Rotation_hxx

#include <gp_EulerSequence.hxx>
#include <gp_Quaternion.hxx>

#include <string>
#include <vector>

namespace gprot
{

//! The ways gprot reads and writes a rotation.
enum class Kind
{
  Quat,      //!< x y z w, the order of gp_Quaternion's constructor
  QuatWxyz,  //!< w x y z, scalar first
  Matrix,    //!< the nine entries of the 3x3 matrix, row by row
  AxisAngle, //!< axis x y z, then the angle
  Euler      //!< three angles (alpha, beta, gamma) in one of the 26 gp_EulerSequence orders
};

//! A rotation form: a kind, and for Kind::Euler the sequence.
struct Form
{
  Kind kind = Kind::Quat;
  gp_EulerSequence sequence = gp_EulerAngles;
};

//! Number of gp_EulerSequence values (gp_EulerAngles .. gp_Intrinsic_ZYZ, in enum order).
constexpr int kSequenceCount = 26;

//! The largest number of fields of any form (the matrix).
constexpr int kMaxFields = 9;

//! OCCT's name of a sequence, e.g. "gp_YawPitchRoll".
const char* sequenceName(gp_EulerSequence theSequence);

//! Reads a sequence name, with or without the "gp_" prefix, in any letter case. False when unknown.
bool parseSequence(const std::string& theName, gp_EulerSequence& theSequence);

//! Reads a form: "quat", "quat-wxyz", "matrix", "axis-angle", "euler:<sequence>" or a bare sequence
//! name. False when unknown (theError says why).
bool parseForm(const std::string& theText, Form& theForm, std::string& theError);

//! Adds the forms of a --to list to theForms, each once, in order: comma-separated form names, "all"
//! (quat, matrix, axis-angle and the 26 sequences) and "euler:all" or "euler" (the 26 sequences). False,
//! with theError, at an empty or unknown item.
bool parseFormList(const std::string& theList, std::vector<Form>& theForms, std::string& theError);

//! The form's name as gprot prints it ("quat", "euler:gp_YawPitchRoll", ...).
std::string formName(const Form& theForm);

//! Number of numbers in the form: 4, 4, 9, 4 or 3.
int fieldCount(Kind theKind);

//! Name of field theIndex (0-based) of the form, e.g. "z", "m23", "angle", "beta".
const char* fieldName(Kind theKind, int theIndex);

//! Whether field theIndex (0-based) of the form is an angle (converted by --deg).
bool isAngleField(Kind theKind, int theIndex);

//! Largest entry of |M^T M - I| accepted from a matrix (gprot(1), MATRIX INPUT). Entries rounded to 6
//! decimals (a common export precision, error e <= 0.5e-6 each) move an entry of M^T M by at most
//! 2 * sqrt(3) * e = 1.73e-6; beyond that the matrix is wrong, not rounded.
constexpr double kDefaultOrthoTolerance = 2.0e-6;

//! How input values are read.
struct InputSettings
{
  bool degrees = false;                           //!< angles in degrees (else radians)
  double orthoTolerance = kDefaultOrthoTolerance; //!< for matrix input
};

//! Why an input was refused: the 1-based fields concerned (0 = the record as a whole) and a message.
struct InputError
{
  int firstField = 0;
  int lastField = 0;
  std::string message;
};

//! Builds the rotation from theValues (fieldCount(theForm.kind) finite numbers). False, with
//! theError filled in, when they do not describe a rotation (zero axis or quaternion, a matrix that
//! is not orthonormal within the tolerance, or one with a negative determinant).
bool toQuaternion(const Form& theForm, const double* theValues, const InputSettings& theSettings,
                  gp_Quaternion& theRotation, InputError& theError);

//! Writes the rotation in theForm into theValues (fieldCount(theForm.kind) numbers); angles in degrees
//! when theDegrees.
void fromQuaternion(const gp_Quaternion& theRotation, const Form& theForm, bool theDegrees, double* theValues);

//! Degrees to radians and back, as Python's math.radians / math.degrees compute them.
inline double toRadians(double theDegrees) { return theDegrees * (M_PI / 180.0); }
inline double toDegrees(double theRadians) { return theRadians * (180.0 / M_PI); }

} // namespace gprot

#endif
