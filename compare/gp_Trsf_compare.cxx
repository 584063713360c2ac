// TKMath-lite comparison cases: gp_Trsf against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>
#include <NCollection_Mat4.hxx>

CMP_SIDE_BEGIN

//! Number of kinds trsfOfKind() can build: the nine forms plus a value outside the enum.
static const int kTrsfKinds = 10;

//! A transformation of the given kind: 0..8 the gp_TrsfForm of the same value, 9 a form outside the
//! enum. Rotations sometimes carry a null translation (+0 or -0), to reach both branches of the
//! rotation cases of Multiply and Power.
CMP_BUILDER static gp_Trsf trsfOfKind(cmp::In& in, const int theKind)
{
  gp_Trsf aT;
  switch (theKind)
  {
  case 0:
    break;
  case 1:
  {
    switch (in.pick(4))
    {
    case 0:
      aT.SetRotation(quat(in));
      break;
    case 1:
    {
      aT.SetRotation(quat(in));
      aT.SetTranslationPart(gp_Vec(in.flag() ? -0.0 : 0.0, 0.0, in.flag() ? -0.0 : 1e-170));
      break;
    }
    default:
    {
      const gp_Ax1 anAxis = ax1(in);
      aT.SetRotation(anAxis, in.angle());
      break;
    }
    }
    break;
  }
  case 2:
    aT.SetTranslation(vec(in));
    break;
  case 3:
    aT.SetMirror(pnt(in));
    break;
  case 4:
    aT.SetMirror(ax1(in));
    break;
  case 5:
    aT.SetMirror(ax2(in));
    break;
  case 6:
  {
    const gp_Pnt aP = pnt(in);
    aT.SetScale(aP, in.pick(3) == 0 ? in.ordinary() : in.real());
    break;
  }
  case 7:
  {
    switch (in.pick(4))
    {
    case 0:
    {
      const gp_Ax3 aFrom = ax3(in);
      const gp_Ax3 aTo = ax3(in);
      aT.SetTransformation(aFrom, aTo);
      break;
    }
    case 1:
    {
      const gp_Quaternion aQ = quat(in);
      aT.SetTransformation(aQ, vec(in));
      break;
    }
    default:
      aT = trsf(in);
      aT.SetForm(gp_CompoundTrsf);
      break;
    }
    if (in.pick(3) == 0)
    {
      aT.SetScaleFactor(in.pick(2) == 0 ? in.ordinary() : in.real());
    }
    break;
  }
  case 8:
    aT = trsf(in);
    aT.SetForm(gp_Other);
    break;
  default:
  {
    static const int kOutside[] = {-1, 9, 12, 100};
    aT = trsf(in);
    aT.SetForm(trsfForm(kOutside[in.pick(4)]));
    break;
  }
  }
  return aT;
}

//! The transformation of the kind the case index selects (the cases walk through every kind in turn).
CMP_BUILDER static gp_Trsf trsfOfCase(cmp::In& in) { return trsfOfKind(in, in.caseIndex() % kTrsfKinds); }

//! The second of a pair: its kind changes every kTrsfKinds cases, so that trsfOfCase() then
//! pairedTrsfOfCase() meet every pair of kinds.
CMP_BUILDER static gp_Trsf pairedTrsfOfCase(cmp::In& in)
{
  return trsfOfKind(in, (in.caseIndex() / kTrsfKinds) % kTrsfKinds);
}

//! A transformation of any kind: the harness builder, or one of trsfOfKind's.
CMP_BUILDER static gp_Trsf anyTrsf(cmp::In& in)
{
  if (in.pick(2) == 0)
  {
    return trsf(in);
  }
  return trsfOfKind(in, in.pick(kTrsfKinds));
}

//! Emits theT, then rethrows the exception being handled (so the state a failed setter leaves is compared).
static void emitAndRethrow(cmp::Out& out, const gp_Trsf& theT)
{
  emit(out, theT);
  throw;
}

//! A scale factor that hits every test of SetScaleFactor: +-1 exactly or a hair off, +-DBL_MIN, 0, draws.
CMP_BUILDER static double scaleFactor(cmp::In& in)
{
  static const double kNear[] = {1.0,
                                 -1.0,
                                 1.0 + DBL_EPSILON,
                                 1.0 - DBL_EPSILON / 2,
                                 -1.0 - DBL_EPSILON,
                                 DBL_MIN,
                                 -DBL_MIN,
                                 2.0 * DBL_MIN,
                                 0.0,
                                 -0.0,
                                 2.0,
                                 -2.0,
                                 0.5};
  if (in.pick(2) == 0)
  {
    return kNear[in.pick(static_cast<int>(sizeof(kNear) / sizeof(kNear[0])))];
  }
  return in.real();
}

//! A power exponent: the harness draws, and every special value Power distinguishes.
CMP_BUILDER static int exponent(cmp::In& in)
{
  static const int kSpecial[] = {0, 1, -1, 2, -2, 3, -3, 4, 7, -8, INT_MIN, INT_MAX, INT_MIN + 1, 1000};
  if (in.pick(2) == 0)
  {
    return kSpecial[in.pick(static_cast<int>(sizeof(kSpecial) / sizeof(kSpecial[0])))];
  }
  return in.integer();
}

//! The twelve coefficients of SetValues: free draws, scaled rotations, near-orthogonal ones, singular ones.
CMP_BUILDER static void coefficients(cmp::In& in, double theA[12])
{
  switch (in.pick(4))
  {
  case 0:
  {
    const gp_Mat aR = rotmat(in);
    const double aS = in.pick(2) == 0 ? in.ordinary() : in.real();
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        theA[4 * i + j] = aS * aR.Value(i + 1, j + 1);
      }
      theA[4 * i + 3] = in.real();
    }
    return;
  }
  case 1:
  {
    for (int i = 0; i < 12; ++i)
    {
      theA[i] = (i % 5 == 0 ? 1.0 : 0.0) + 1e-3 * in.ordinary();
    }
    return;
  }
  case 2:
  {
    for (int i = 0; i < 12; ++i)
    {
      theA[i] = in.real();
    }
    // second row a multiple of the first: a null determinant
    theA[4] = 2.0 * theA[0];
    theA[5] = 2.0 * theA[1];
    theA[6] = 2.0 * theA[2];
    return;
  }
  default:
  {
    for (int i = 0; i < 12; ++i)
    {
      theA[i] = in.pick(3) == 0 ? in.ordinary() : in.real();
    }
    return;
  }
  }
}

CMP_CASE(gp_Trsf, "gp_Trsf()", zero)
{
  (void)in;
  emit(out, gp_Trsf());
}

CMP_CASE(gp_Trsf, "gp_Trsf(gp_Trsf2d)", forms)
{
  // every form of the plane transformation (gp_Ax1Mirror is the one that changes on the way), and the plane
  // part of a 3D one
  const gp_Trsf2d aT = in.pick(3) == 0 ? gp_Trsf2d(anyTrsf(in)) : (in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in));
  note(out, aT);
  emit(out, gp_Trsf(aT));
}

CMP_CASE(gp_Trsf, "SetMirror(gp_Pnt)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetMirror(pnt(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetMirror(gp_Ax1)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetMirror(ax1(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetMirror(gp_Ax2)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetMirror(ax2(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetRotation(gp_Ax1, Standard_Real)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Ax1 anAxis = ax1(in);
  aT.SetRotation(anAxis, in.angle());
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetRotation(gp_Quaternion)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetRotation(quat(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetRotationPart(gp_Quaternion)", forms)
{
  gp_Trsf aT = anyTrsf(in);
  if (in.pick(3) == 0)
  {
    aT.SetForm(trsfForm(in.form()));
  }
  const gp_Quaternion aQ = in.pick(4) == 0 ? gp_Quaternion() : quat(in);
  aT.SetRotationPart(aQ);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetScale(gp_Pnt, Standard_Real)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Pnt aP = pnt(in);
  const double aS = in.pick(3) == 0 ? scaleFactor(in) : in.real();
  try
  {
    aT.SetScale(aP, aS);
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetDisplacement(gp_Ax3, gp_Ax3)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Ax3 aFrom = in.pick(5) == 0 ? gp_Ax3() : ax3(in);
  const gp_Ax3 aTo = ax3(in);
  aT.SetDisplacement(aFrom, aTo);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTransformation(gp_Ax3, gp_Ax3)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Ax3 aFrom = ax3(in);
  const gp_Ax3 aTo = in.pick(5) == 0 ? gp_Ax3() : ax3(in);
  aT.SetTransformation(aFrom, aTo);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTransformation(gp_Ax3)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetTransformation(ax3(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTransformation(gp_Quaternion, gp_Vec)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Quaternion aQ = quat(in);
  aT.SetTransformation(aQ, vec(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTranslation(gp_Vec)", random)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetTranslation(vec(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTranslation(gp_Pnt, gp_Pnt)", random)
{
  gp_Trsf aT = anyTrsf(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  aT.SetTranslation(aP1, aP2);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetTranslationPart(gp_Vec)", forms)
{
  gp_Trsf aT = trsfOfCase(in);
  if (in.pick(4) == 0)
  {
    aT.SetForm(trsfForm(in.form()));
  }
  gp_Vec aV;
  switch (in.pick(4))
  {
  case 0:
    aV = gp_Vec(0.0, in.flag() ? -0.0 : 0.0, 0.0);
    break;
  case 1:
    aV = gp_Vec(1e-155 * in.ordinary(), 0.0, 1e-160);
    break;
  default:
    aV = vec(in);
    break;
  }
  aT.SetTranslationPart(aV);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetScaleFactor(Standard_Real)", forms)
{
  gp_Trsf aT = trsfOfCase(in);
  if (in.pick(4) == 0)
  {
    aT.SetForm(trsfForm(in.form()));
  }
  try
  {
    aT.SetScaleFactor(scaleFactor(in));
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "SetForm(gp_TrsfForm)", forms)
{
  gp_Trsf aT = anyTrsf(in);
  aT.SetForm(trsfForm(in.form()));
  emit(out, aT);
}

CMP_CASE(gp_Trsf,
         "SetValues(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real)",
         random)
{
  gp_Trsf aT = anyTrsf(in);
  double a[12];
  coefficients(in, a);
  try
  {
    aT.SetValues(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11]);
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "IsNegative() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  out.put(aT.IsNegative());
}

CMP_CASE(gp_Trsf, "Form() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  out.put(static_cast<int>(aT.Form()));
}

CMP_CASE(gp_Trsf, "ScaleFactor() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  out.put(aT.ScaleFactor());
}

CMP_CASE(gp_Trsf, "TranslationPart() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  emit(out, aT.TranslationPart());
}

CMP_CASE(gp_Trsf, "GetRotation(gp_XYZ, Standard_Real) const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  gp_XYZ anAxis(in.real(), in.real(), in.real());
  double anAngle = in.real();
  const bool isDone = aT.GetRotation(anAxis, anAngle);
  out.put(isDone);
  emit(out, anAxis);
  out.put(anAngle);
}

CMP_CASE(gp_Trsf, "GetRotation() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  emit(out, aT.GetRotation());
}

CMP_CASE(gp_Trsf, "VectorialPart() const", forms)
{
  gp_Trsf aT = trsfOfCase(in);
  if (in.pick(3) == 0)
  {
    aT.SetScaleFactor(scaleFactor(in));
  }
  emit(out, aT.VectorialPart());
}

CMP_CASE(gp_Trsf, "HVectorialPart() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  emit(out, aT.HVectorialPart());
}

CMP_CASE_N(gp_Trsf, "Value(Standard_Integer, Standard_Integer) const", indices, 1000)
{
  const gp_Trsf aT = anyTrsf(in);
  const int aRow = validIndexWhenUnchecked(in.index());
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 4 : in.index(), 4);
  out.put(aT.Value(aRow, aCol));
}

CMP_CASE(gp_Trsf, "Invert()", forms)
{
  gp_Trsf aT = trsfOfCase(in);
  try
  {
    aT.Invert();
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Invert()", nullscale)
{
  // a scale that underflowed to 0 (or a denormal) through Multiply: the only way past the setters' checks
  gp_Trsf aT = trsfOfCase(in);
  gp_Trsf aTiny;
  aTiny.SetScale(pnt(in), in.flag() ? 1e-200 : -1e-160);
  aT.Multiply(aTiny);
  aT.Multiply(aTiny);
  try
  {
    aT.Invert();
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Inverted() const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  emit(out, aT.Inverted());
}

// Composition: the case index walks through all 100 pairs of kinds (every form pair, Other and a value
// outside the enum included), each pair 20 times with fresh draws.
CMP_CASE(gp_Trsf, "Multiply(gp_Trsf)", pairs)
{
  gp_Trsf aT = trsfOfCase(in);
  const gp_Trsf aU = pairedTrsfOfCase(in);
  aT.Multiply(aU);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Multiply(gp_Trsf)", self)
{
  gp_Trsf aT = trsfOfCase(in);
  aT.Multiply(aT);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Multiplied(gp_Trsf) const", pairs)
{
  const gp_Trsf aT = trsfOfCase(in);
  const gp_Trsf aU = pairedTrsfOfCase(in);
  emit(out, aT.Multiplied(aU));
}

CMP_CASE(gp_Trsf, "operator*(gp_Trsf) const", pairs)
{
  const gp_Trsf aT = trsfOfCase(in);
  const gp_Trsf aU = pairedTrsfOfCase(in);
  emit(out, aT * aU);
}

CMP_CASE(gp_Trsf, "operator*=(gp_Trsf)", pairs)
{
  gp_Trsf aT = trsfOfCase(in);
  const gp_Trsf aU = pairedTrsfOfCase(in);
  aT *= aU;
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "PreMultiply(gp_Trsf)", pairs)
{
  gp_Trsf aT = trsfOfCase(in);
  const gp_Trsf aU = pairedTrsfOfCase(in);
  aT.PreMultiply(aU);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "PreMultiply(gp_Trsf)", self)
{
  gp_Trsf aT = trsfOfCase(in);
  aT.PreMultiply(aT);
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Power(Standard_Integer)", forms)
{
  gp_Trsf aT = trsfOfCase(in);
  const int aN = exponent(in);
  try
  {
    aT.Power(aN);
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Power(Standard_Integer)", nullscale)
{
  gp_Trsf aT = trsfOfCase(in);
  gp_Trsf aTiny;
  aTiny.SetScale(pnt(in), 1e-200);
  aT.Multiply(aTiny);
  aT.Multiply(aTiny);
  const int aN = exponent(in);
  try
  {
    aT.Power(aN);
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_CASE(gp_Trsf, "Powered(Standard_Integer) const", forms)
{
  const gp_Trsf aT = trsfOfCase(in);
  emit(out, aT.Powered(exponent(in)));
}

CMP_CASE(gp_Trsf, "Transforms(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  double aX = in.real(), aY = in.real(), aZ = in.real();
  aT.Transforms(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_Trsf, "Transforms(gp_XYZ) const", random)
{
  const gp_Trsf aT = anyTrsf(in);
  gp_XYZ aP = xyz(in);
  aT.Transforms(aP);
  emit(out, aP);
}

// The 4x4 matrix, in the two instantiations OCCT code uses (float for graphics, double), for every form; the
// output matrix starts as anything (the identity form only resets it).
template <typename T> static void getMat4(cmp::In& in, cmp::Out& out)
{
  const gp_Trsf aT = in.flag() ? trsfOfCase(in) : anyTrsf(in);
  NCollection_Mat4<T> aMat;
  for (int i = 0; i < 16; ++i)
  {
    aMat.ChangeData()[i] = static_cast<T>(in.real());
  }
  aT.GetMat4(aMat);
  for (int i = 0; i < 16; ++i)
  {
    out.put(static_cast<double>(aMat.GetData()[i]));
  }
}

CMP_CASE(gp_Trsf, "GetMat4(NCollection_Mat4<T>) const", double) { getMat4<double>(in, out); }

CMP_CASE(gp_Trsf, "GetMat4(NCollection_Mat4<T>) const", float) { getMat4<float>(in, out); }

CMP_CASE_N(gp_Trsf, "DumpJson(Standard_OStream, Standard_Integer) const", streams, 600)
{
  const gp_Trsf aT = anyTrsf(in);
  const int aDepth = in.pick(3) - 1;
  std::stringstream aStream;
  std::ostringstream anOStream;
  switch (in.pick(4))
  {
  case 0:
    aStream << std::setprecision(17);
    anOStream << std::setprecision(17);
    break;
  case 1:
    aStream << "{";
    break;
  case 2:
    aStream << "\"before\": 1";
    anOStream << "x";
    break;
  default:
    break;
  }
  aT.DumpJson(aStream, aDepth);
  aT.DumpJson(anOStream, aDepth);
  out.text(aStream.str());
  out.text(anOStream.str());
}

//! The text InitFromJson reads: a dump (full precision or not), sometimes damaged.
CMP_BUILDER static std::string jsonText(cmp::In& in, const gp_Trsf& theT)
{
  std::stringstream aStream;
  if (in.flag())
  {
    aStream << std::setprecision(17);
  }
  theT.DumpJson(aStream);
  std::string aText = aStream.str();
  // NaN signs of the source may differ between the sides ("-nan" is one character longer), which would
  // shift every later position: read the same text on both sides.
  for (std::string::size_type aMinus = aText.find("-nan"); aMinus != std::string::npos; aMinus = aText.find("-nan"))
  {
    aText.erase(aMinus, 1);
  }
  switch (in.pick(6))
  {
  case 0:
    aText = aText.substr(0, static_cast<size_t>(in.pick(static_cast<int>(aText.size()) + 1)));
    break;
  case 1:
  {
    // replace one character by a letter, a comma or a bracket
    static const char kRepl[] = {'x', ',', ']', '[', ' ', '"', '-', '9'};
    if (!aText.empty())
    {
      aText[static_cast<size_t>(in.pick(static_cast<int>(aText.size())))] = kRepl[in.pick(8)];
    }
    break;
  }
  case 2:
    aText = "{" + aText + "}";
    break;
  case 3:
    aText = "\"gp_Trsf\": " + aText;
    break;
  default:
    break;
  }
  return aText;
}

CMP_CASE_N(gp_Trsf, "InitFromJson(Standard_SStream, Standard_Integer)", streams, 1500)
{
  const gp_Trsf aSource = anyTrsf(in);
  std::stringstream aStream;
  aStream << jsonText(in, aSource);
  static const int kStarts[] = {1, 1, 1, 1, 2, 0, -1, 13, 1000};
  Standard_Integer aPos = kStarts[in.pick(9)];
  gp_Trsf aT = anyTrsf(in);
  try
  {
    const bool isRead = aT.InitFromJson(aStream, aPos);
    out.put(isRead);
  }
  catch (...)
  {
    out.put(static_cast<int>(aPos));
    emitAndRethrow(out, aT);
  }
  out.put(static_cast<int>(aPos));
  emit(out, aT);
}

// Family `sequence`: a gp_Trsf through up to cmp::kMaxSequenceSteps products, inversions, powers and setters picked by
// the draws, the state emitted after every step, so that a difference that only shows after a chain (a form left stale,
// a scale carried wrongly, a drift a later step amplifies) is caught at the step that made it.
CMP_CASE_N(gp_Trsf, "Multiply(gp_Trsf)", sequence, 1500)
{
  gp_Trsf aT = trsf(in);
  const int aSteps = 1 + in.pick(cmp::kMaxSequenceSteps);
  for (int aStep = 0; aStep < aSteps; ++aStep)
  {
    const int anOp = in.pick(12);
    out.put(anOp);
    switch (anOp)
    {
    case 0:
      aT.Multiply(trsf(in));
      break;
    case 1:
      aT.PreMultiply(trsf(in));
      break;
    case 2:
      aT.Invert();
      break;
    case 3:
      aT.Power(in.integer());
      break;
    case 4:
      aT.SetScaleFactor(in.real());
      break;
    case 5:
      aT.SetTranslationPart(vec(in));
      break;
    case 6:
      aT = aT * trsf(in);
      break;
    case 7:
      aT = aT.Inverted();
      break;
    case 8:
    {
      gp_XYZ aP = xyz(in);
      aT.Transforms(aP);
      emit(out, aP);
      break;
    }
    case 9:
    {
      const gp_Quaternion aQ = aT.GetRotation();
      emit(out, aQ);
      aT.SetRotationPart(aQ);
      break;
    }
    case 10:
      aT.SetRotationPart(quat(in));
      break;
    default:
    {
      const int aRow = validIndexWhenUnchecked(in.index());
      const int aCol = validIndexWhenUnchecked(in.index(), 4);
      out.put(aT.Value(aRow, aCol));
      break;
    }
    }
    emit(out, aT);
    out.put(aT.IsNegative());
  }
}

CMP_SIDE_END
