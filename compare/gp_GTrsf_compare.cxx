// TKMath-lite comparison cases: gp_GTrsf against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_BuildGTrsf.hxx"

#include <cfloat>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_GTrsf.hxx>
#include <gp_Mat.hxx>
#include <gp_Trsf.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_XYZ.hxx>
#include <NCollection_Mat4.hxx>

CMP_SIDE_BEGIN

//! Cases that walk through every ordered pair of kinds, each pair six times with fresh draws.
static const int kPairCases = 6 * kGTrsfKinds * kGTrsfKinds;

//! Emits theT, then rethrows the exception being handled (so the state a failed member leaves is compared).
static void emitAndRethrow(cmp::Out& out, const gp_GTrsf& theT)
{
  emit(out, theT);
  throw;
}

//! A power exponent: the harness draws, and every value Power distinguishes (0, 1, -1, the other negatives,
//! which gp_Other does not invert, and the wrap-around of |INT_MIN|).
CMP_BUILDER static int exponent(cmp::In& in)
{
  static const int kSpecial[] = {0, 1, -1, 2, -2, 3, -3, 4, -4, 7, -8, 1000, -1000, INT_MIN, INT_MAX, INT_MIN + 1};
  if (in.pick(2) == 0)
  {
    return kSpecial[in.pick(static_cast<int>(sizeof(kSpecial) / sizeof(kSpecial[0])))];
  }
  return in.integer();
}

//! A map whose similarity scale underflowed to 0 (or a denormal) through gp_Trsf::Multiply: Trsf()-based
//! members then meet gp_Trsf's null-scale throws.
CMP_BUILDER static gp_GTrsf nullScaleGTrsf(cmp::In& in)
{
  gp_Trsf aT = similarityOfKind(in, in.pick(10));
  gp_Trsf aTiny;
  aTiny.SetScale(pnt(in), in.flag() ? 1e-200 : -1e-160);
  aT.Multiply(aTiny);
  aT.Multiply(aTiny);
  return gp_GTrsf(aT);
}

//! A 4x4 matrix of draws (the last row too, which SetMat4 ignores).
template <typename T> CMP_BUILDER static NCollection_Mat4<T> mat4(cmp::In& in)
{
  NCollection_Mat4<T> aMat;
  for (int i = 0; i < 16; ++i)
  {
    aMat.ChangeData()[i] = static_cast<T>(in.pick(3) == 0 ? in.real() : in.ordinary());
  }
  return aMat;
}

CMP_CASE(gp_GTrsf, "gp_GTrsf()", zero)
{
  (void)in;
  emit(out, gp_GTrsf());
}

CMP_CASE(gp_GTrsf, "gp_GTrsf(gp_Trsf)", forms)
{
  const gp_Trsf aT = similarityOfKind(in, in.caseIndex() % 10);
  emit(out, gp_GTrsf(aT));
}

CMP_CASE(gp_GTrsf, "gp_GTrsf(gp_Mat, gp_XYZ)", matrices)
{
  const gp_Mat aM = gtrsfMatrix(in);
  emit(out, gp_GTrsf(aM, xyz(in)));
}

CMP_CASE(gp_GTrsf, "SetAffinity(gp_Ax1, Standard_Real)", random)
{
  gp_GTrsf aG = anyGTrsf(in);
  const gp_Ax1 anAxis = ax1(in);
  static const double kRatios[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5};
  aG.SetAffinity(anAxis, in.pick(3) == 0 ? kRatios[in.pick(6)] : in.real());
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetAffinity(gp_Ax2, Standard_Real)", random)
{
  gp_GTrsf aG = anyGTrsf(in);
  const gp_Ax2 aPlane = ax2(in);
  static const double kRatios[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5};
  aG.SetAffinity(aPlane, in.pick(3) == 0 ? kRatios[in.pick(6)] : in.real());
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf, "SetValue(Standard_Integer, Standard_Integer, Standard_Real)", indices, 3000)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const int aRow = validIndexWhenUnchecked(in.index());
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 4 : in.index(), 4);
  try
  {
    aG.SetValue(aRow, aCol, in.real());
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetVectorialPart(gp_Mat)", random)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.SetVectorialPart(gtrsfMatrix(in));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetVectorialPart(gp_Mat)", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.SetVectorialPart(aG.VectorialPart());
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetTranslationPart(gp_XYZ)", forms)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const gp_XYZ aT = in.pick(4) == 0 ? gp_XYZ(in.flag() ? -0.0 : 0.0, 0.0, 0.0) : xyz(in);
  aG.SetTranslationPart(aT);
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetTranslationPart(gp_XYZ)", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.SetTranslationPart(aG.TranslationPart());
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetTrsf(gp_Trsf)", forms)
{
  gp_GTrsf aG = anyGTrsf(in);
  aG.SetTrsf(similarityOfKind(in, in.caseIndex() % 10));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "IsNegative() const", matrices)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  out.put(static_cast<bool>(aG.IsNegative()));
}

CMP_CASE(gp_GTrsf, "IsSingular() const", matrices)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  out.put(static_cast<bool>(aG.IsSingular()));
}

CMP_CASE(gp_GTrsf, "Form() const", forms)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  out.put(static_cast<int>(aG.Form()));
}

CMP_CASE_N(gp_GTrsf, "SetForm()", forms, 4000)
{
  // every kind, and (one case in two) the general map of a matrix from the whole matrix table
  gp_GTrsf aG;
  if (in.flag())
  {
    aG = gtrsfOfCase(in);
  }
  else
  {
    const gp_Mat aM = gtrsfMatrix(in);
    aG = gp_GTrsf(aM, xyz(in));
  }
  try
  {
    aG.SetForm();
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetForm()", then_invert)
{
  // an orthogonal map re-tagged CompoundTrsf keeps its scale 0: Invert then goes through gp_Trsf and throws
  const gp_Mat aM = gtrsfMatrix(in);
  gp_GTrsf aG(aM, xyz(in));
  try
  {
    aG.SetForm();
    emit(out, aG);
    aG.Invert();
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "TranslationPart() const", random) { emit(out, anyGTrsf(in).TranslationPart()); }

CMP_CASE(gp_GTrsf, "VectorialPart() const", random) { emit(out, anyGTrsf(in).VectorialPart()); }

CMP_CASE_N(gp_GTrsf, "Value(Standard_Integer, Standard_Integer) const", indices, 3000)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  const int aRow = validIndexWhenUnchecked(in.index());
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 4 : in.index(), 4);
  out.put(aG.Value(aRow, aCol));
}

CMP_CASE_N(gp_GTrsf, "operator()(Standard_Integer, Standard_Integer) const", indices, 3000)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  const int aRow = validIndexWhenUnchecked(in.index());
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 4 : in.index(), 4);
  out.put(aG(aRow, aCol));
}

CMP_CASE_N(gp_GTrsf, "Invert()", forms, 3600)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  try
  {
    aG.Invert();
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Invert()", nullscale)
{
  gp_GTrsf aG = nullScaleGTrsf(in);
  try
  {
    aG.Invert();
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Inverted() const", forms)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  emit(out, aG.Inverted());
}

// Composition: the case index walks through all 324 ordered pairs of kinds.
CMP_CASE_N(gp_GTrsf, "Multiply(gp_GTrsf)", pairs, kPairCases)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const gp_GTrsf aH = pairedGTrsfOfCase(in);
  try
  {
    aG.Multiply(aH);
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Multiply(gp_GTrsf)", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.Multiply(aG);
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf, "Multiplied(gp_GTrsf) const", pairs, kPairCases)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  const gp_GTrsf aH = pairedGTrsfOfCase(in);
  emit(out, aG.Multiplied(aH));
}

CMP_CASE_N(gp_GTrsf, "operator*(gp_GTrsf) const", pairs, kPairCases)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  const gp_GTrsf aH = pairedGTrsfOfCase(in);
  emit(out, aG * aH);
}

CMP_CASE(gp_GTrsf, "operator*(gp_GTrsf) const", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG = aG * aG;
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf, "operator*=(gp_GTrsf)", pairs, kPairCases)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const gp_GTrsf aH = pairedGTrsfOfCase(in);
  aG *= aH;
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "operator*=(gp_GTrsf)", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG *= aG;
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf, "PreMultiply(gp_GTrsf)", pairs, kPairCases)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const gp_GTrsf aH = pairedGTrsfOfCase(in);
  try
  {
    aG.PreMultiply(aH);
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "PreMultiply(gp_GTrsf)", aliased)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.PreMultiply(aG);
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf, "Power(Standard_Integer)", forms, 3600)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  const int aN = exponent(in);
  try
  {
    aG.Power(aN);
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Power(Standard_Integer)", nullscale)
{
  gp_GTrsf aG = nullScaleGTrsf(in);
  const int aN = exponent(in);
  try
  {
    aG.Power(aN);
  }
  catch (...)
  {
    emitAndRethrow(out, aG);
  }
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Power(Standard_Integer)", contraction)
{
  // general maps of modest size, so that high powers stay finite or decay rather than overflow at once
  gp_Mat aM = rotmat(in);
  aM.Multiply(in.flag() ? 0.5 + 0.5 * std::fabs(in.ordinary()) / 10.0 : 1.0);
  const int aRow = 1 + in.pick(3), aCol = 1 + in.pick(3);
  aM.SetValue(aRow, aCol, 0.1 * in.ordinary());
  const double aX = in.ordinary(), aY = in.ordinary(), aZ = in.ordinary();
  gp_GTrsf aG(aM, gp_XYZ(aX, aY, aZ));
  aG.Power(exponent(in));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "Powered(Standard_Integer) const", forms)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  emit(out, aG.Powered(exponent(in)));
}

CMP_CASE(gp_GTrsf, "Transforms(gp_XYZ) const", random)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  gp_XYZ aP = xyz(in);
  aG.Transforms(aP);
  emit(out, aP);
}

CMP_CASE(gp_GTrsf, "Transforms(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  double aX = in.real(), aY = in.real(), aZ = in.real();
  aG.Transforms(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_GTrsf, "Transforms(Standard_Real, Standard_Real, Standard_Real) const", aliased)
{
  // one variable for all three coordinates: read once, then written X, Y, Z in turn
  const gp_GTrsf aG = gtrsfOfCase(in);
  double aV = in.real();
  aG.Transforms(aV, aV, aV);
  out.put(aV);
}

CMP_CASE(gp_GTrsf, "Trsf() const", forms)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  emit(out, aG.Trsf());
}

template <typename T> static void getMat4(cmp::In& in, cmp::Out& out)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  NCollection_Mat4<T> aMat = mat4<T>(in);
  aG.GetMat4(aMat);
  for (int i = 0; i < 16; ++i)
  {
    out.put(static_cast<double>(aMat.GetData()[i]));
  }
}

CMP_CASE(gp_GTrsf, "GetMat4(NCollection_Mat4<T>) const", double) { getMat4<double>(in, out); }

CMP_CASE(gp_GTrsf, "GetMat4(NCollection_Mat4<T>) const", float) { getMat4<float>(in, out); }

template <typename T> static void setMat4(cmp::In& in, cmp::Out& out)
{
  gp_GTrsf aG = gtrsfOfCase(in);
  aG.SetMat4(mat4<T>(in));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf, "SetMat4(NCollection_Mat4<T>)", double) { setMat4<double>(in, out); }

CMP_CASE(gp_GTrsf, "SetMat4(NCollection_Mat4<T>)", float) { setMat4<float>(in, out); }

CMP_CASE_N(gp_GTrsf, "DumpJson(Standard_OStream, Standard_Integer) const", streams, 1000)
{
  const gp_GTrsf aG = gtrsfOfCase(in);
  static const int kDepths[] = {-1, 0, 1, 2, INT_MIN, INT_MAX};
  const int aDepth = kDepths[in.pick(6)];
  std::stringstream aStream;
  std::ostringstream anOStream;
  switch (in.pick(5))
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
  case 3:
    aStream << std::setw(12) << std::scientific;
    anOStream << std::setw(12) << std::hexfloat;
    break;
  default:
    break;
  }
  aG.DumpJson(aStream, aDepth);
  aG.DumpJson(anOStream, aDepth);
  out.text(aStream.str());
  out.text(anOStream.str());
}

CMP_SIDE_END
