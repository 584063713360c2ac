// TKMath-lite comparison cases: gp_GTrsf2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <climits>
#include <cmath>

#include <gp_Ax2d.hxx>
#include <gp_GTrsf2d.hxx>
#include <gp_Mat2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! Emits theG, then rethrows the exception being handled (so the state a failed member leaves is compared).
static void emitAndRethrow(cmp::Out& out, const gp_GTrsf2d& theG)
{
  emit(out, theG);
  throw;
}

//! A power exponent: the harness draws, and every special value Power distinguishes.
CMP_BUILDER static int exponent(cmp::In& in)
{
  static const int kSpecial[] = {0, 1, -1, 2, -2, 3, -3, 4, 5, 7, -8, INT_MIN, INT_MAX, INT_MIN + 1, 1000};
  if (in.pick(2) == 0)
  {
    return kSpecial[in.pick(static_cast<int>(sizeof(kSpecial) / sizeof(kSpecial[0])))];
  }
  return in.integer();
}

//! Number of kinds gtrsf2dOfKind() can build.
static const int kGTrsf2dKinds = 11;

//! A general transformation of the given kind: 0..9 a gp_Trsf2d of trsf2dOfKind's kinds (so every form, with
//! a matrix that passes Trsf2d()'s checks where the setters made it), 10 a gp_Other one.
CMP_BUILDER static gp_GTrsf2d gtrsf2dOfKind(cmp::In& in, const int theKind)
{
  if (theKind < kTrsf2dKinds)
  {
    return gp_GTrsf2d(trsf2dOfKind(in, theKind));
  }
  return gp_GTrsf2d(mat2d(in), xy(in));
}

CMP_BUILDER static gp_GTrsf2d gtrsf2dOfCase(cmp::In& in) { return gtrsf2dOfKind(in, in.caseIndex() % kGTrsf2dKinds); }

CMP_BUILDER static gp_GTrsf2d pairedGTrsf2dOfCase(cmp::In& in)
{
  return gtrsf2dOfKind(in, (in.caseIndex() / kGTrsf2dKinds) % kGTrsf2dKinds);
}

//! A general transformation of any kind: the harness builder, or one of gtrsf2dOfKind's.
CMP_BUILDER static gp_GTrsf2d anyGTrsf2d(cmp::In& in)
{
  if (in.pick(2) == 0)
  {
    return gtrsf2d(in);
  }
  return gtrsf2dOfKind(in, in.pick(kGTrsf2dKinds));
}

CMP_CASE(gp_GTrsf2d, "gp_GTrsf2d()", zero)
{
  (void)in;
  emit(out, gp_GTrsf2d());
}

CMP_CASE(gp_GTrsf2d, "gp_GTrsf2d(gp_Trsf2d)", forms)
{
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  emit(out, gp_GTrsf2d(aT));
}

CMP_CASE(gp_GTrsf2d, "gp_GTrsf2d(gp_Mat2d, gp_XY)", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_XY aV = xy(in);
  emit(out, gp_GTrsf2d(aM, aV));
}

CMP_CASE(gp_GTrsf2d, "SetAffinity(gp_Ax2d, Standard_Real)", random)
{
  gp_GTrsf2d aG = anyGTrsf2d(in);
  const gp_Ax2d anA = ax2d(in);
  static const double kRatios[] = {0.0, 1.0, -1.0, 2.0, 0.5};
  const double aRatio = in.pick(3) == 0 ? kRatios[in.pick(5)] : in.real();
  note(out, anA);
  out.inputs.push_back(aRatio);
  aG.SetAffinity(anA, aRatio);
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf2d, "SetValue(Standard_Integer, Standard_Integer, Standard_Real)", indices, 1000)
{
  gp_GTrsf2d aG = anyGTrsf2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 3 : in.index(), 3);
  const double aValue = in.real();
  out.inputs.push_back(aRow);
  out.inputs.push_back(aCol);
  aG.SetValue(aRow, aCol, aValue);
  emit(out, aG);
}

CMP_CASE(gp_GTrsf2d, "SetTranslationPart(gp_XY)", forms)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_XY aV = in.pick(3) == 0 ? gp_XY(in.flag() ? -0.0 : 0.0, 0.0) : xy(in);
  note(out, aG);
  note(out, aV);
  aG.SetTranslationPart(aV);
  emit(out, aG);
}

CMP_CASE(gp_GTrsf2d, "SetTrsf2d(gp_Trsf2d)", forms)
{
  gp_GTrsf2d aG = anyGTrsf2d(in);
  aG.SetTrsf2d(trsf2dOfCase(in));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf2d, "SetVectorialPart(gp_Mat2d)", random)
{
  gp_GTrsf2d aG = anyGTrsf2d(in);
  aG.SetVectorialPart(mat2d(in));
  emit(out, aG);
}

CMP_CASE(gp_GTrsf2d, "IsNegative() const", random)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  out.put(aG.IsNegative());
}

CMP_CASE(gp_GTrsf2d, "IsSingular() const", random)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  out.put(aG.IsSingular());
}

CMP_CASE(gp_GTrsf2d, "Form() const", random) { out.put(static_cast<int>(anyGTrsf2d(in).Form())); }

CMP_CASE(gp_GTrsf2d, "TranslationPart() const", random) { emit(out, anyGTrsf2d(in).TranslationPart()); }

CMP_CASE(gp_GTrsf2d, "VectorialPart() const", random) { emit(out, anyGTrsf2d(in).VectorialPart()); }

CMP_CASE_N(gp_GTrsf2d, "Value(Standard_Integer, Standard_Integer) const", indices, 1000)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 3 : in.index(), 3);
  out.inputs.push_back(aRow);
  out.inputs.push_back(aCol);
  out.put(aG.Value(aRow, aCol));
}

CMP_CASE_N(gp_GTrsf2d, "operator()(Standard_Integer, Standard_Integer) const", indices, 1000)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 3 : in.index(), 3);
  out.put(aG(aRow, aCol));
}

CMP_CASE(gp_GTrsf2d, "Invert()", forms)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  if (in.pick(4) == 0)
  {
    gp_Trsf2d aT = trsf2dOfCase(in);
    aT.SetScaleFactor(in.flag() ? 0.0 : in.real());
    aG.SetTrsf2d(aT);
  }
  note(out, aG);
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

CMP_CASE(gp_GTrsf2d, "Inverted() const", forms)
{
  const gp_GTrsf2d aG = gtrsf2dOfCase(in);
  note(out, aG);
  emit(out, aG.Inverted());
}

// Composition: the case index walks through all 121 pairs of kinds.
CMP_CASE_N(gp_GTrsf2d, "Multiply(gp_GTrsf2d)", pairs, 2420)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_GTrsf2d aH = pairedGTrsf2dOfCase(in);
  note(out, aG);
  note(out, aH);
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

CMP_CASE(gp_GTrsf2d, "Multiply(gp_GTrsf2d)", self)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  note(out, aG);
  aG.Multiply(aG);
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf2d, "Multiplied(gp_GTrsf2d) const", pairs, 2420)
{
  const gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_GTrsf2d aH = pairedGTrsf2dOfCase(in);
  emit(out, aG.Multiplied(aH));
}

CMP_CASE_N(gp_GTrsf2d, "operator*(gp_GTrsf2d) const", pairs, 2420)
{
  const gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_GTrsf2d aH = pairedGTrsf2dOfCase(in);
  emit(out, aG * aH);
}

CMP_CASE_N(gp_GTrsf2d, "operator*=(gp_GTrsf2d)", pairs, 2420)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_GTrsf2d aH = pairedGTrsf2dOfCase(in);
  aG *= aH;
  emit(out, aG);
}

CMP_CASE_N(gp_GTrsf2d, "PreMultiply(gp_GTrsf2d)", pairs, 2420)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const gp_GTrsf2d aH = pairedGTrsf2dOfCase(in);
  note(out, aG);
  note(out, aH);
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

CMP_CASE(gp_GTrsf2d, "PreMultiply(gp_GTrsf2d)", self)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  note(out, aG);
  aG.PreMultiply(aG);
  emit(out, aG);
}

CMP_CASE(gp_GTrsf2d, "Power(Standard_Integer)", forms)
{
  gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const int aN = exponent(in);
  note(out, aG);
  out.inputs.push_back(aN);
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

CMP_CASE(gp_GTrsf2d, "Powered(Standard_Integer) const", forms)
{
  const gp_GTrsf2d aG = gtrsf2dOfCase(in);
  const int aN = exponent(in);
  note(out, aG);
  out.inputs.push_back(aN);
  emit(out, aG.Powered(aN));
}

CMP_CASE(gp_GTrsf2d, "Transforms(gp_XY) const", random)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  gp_XY aP = xy(in);
  note(out, aG);
  note(out, aP);
  aG.Transforms(aP);
  emit(out, aP);
}

CMP_CASE(gp_GTrsf2d, "Transformed(gp_XY) const", random)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  emit(out, aG.Transformed(xy(in)));
}

CMP_CASE(gp_GTrsf2d, "Transforms(Standard_Real, Standard_Real) const", random)
{
  const gp_GTrsf2d aG = anyGTrsf2d(in);
  double aX = in.real(), aY = in.real();
  aG.Transforms(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_GTrsf2d, "Trsf2d() const", forms)
{
  const gp_GTrsf2d aG = gtrsf2dOfCase(in);
  note(out, aG);
  emit(out, aG.Trsf2d());
}

CMP_CASE(gp_GTrsf2d, "Trsf2d() const", tolerances)
{
  // The upper-left block of a 3D rotation about an axis tilted from Z by a small angle: its columns miss unit
  // length by about the square of the tilt, so the tilts below put them on either side of the checks' 2e-12.
  static const double kTilts[] = {0.0, 1e-7, 1e-6, 1.3e-6, 1.5e-6, 2e-6, 1e-5};
  const double aTilt = kTilts[in.pick(7)];
  const double aSin = std::sin(aTilt);
  const double aCos = std::cos(aTilt);
  const double aTurn = in.flag() ? 2.0 * M_PI * in.unitInterval() : 0.0;
  gp_Trsf aT3d;
  aT3d.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(aSin * std::cos(aTurn), aSin * std::sin(aTurn), aCos)),
                   in.angle());
  gp_Trsf2d aT(aT3d);
  if (in.pick(3) == 0)
  {
    aT = withForm(aT, trsfForm(in.form()));
  }
  const gp_GTrsf2d aG(aT);
  note(out, aG);
  emit(out, aG.Trsf2d());
}

CMP_SIDE_END
