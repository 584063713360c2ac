// TKMath-lite comparison cases: gp_Trsf2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <cfloat>
#include <climits>
#include <cmath>

#include <gp_Ax2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_TrsfForm.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! Emits theT, then rethrows the exception being handled (so the state a failed member leaves is compared).
static void emitAndRethrow(cmp::Out& out, const gp_Trsf2d& theT)
{
  emit(out, theT);
  throw;
}

//! A scale factor that hits every test of SetScaleFactor and Invert: +-1 exactly or a hair off, +-DBL_MIN,
//! +-0, NaN, draws.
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
  static const int kSpecial[] = {0, 1, -1, 2, -2, 3, -3, 4, 5, 7, -8, INT_MIN, INT_MAX, INT_MIN + 1, 1000};
  if (in.pick(2) == 0)
  {
    return kSpecial[in.pick(static_cast<int>(sizeof(kSpecial) / sizeof(kSpecial[0])))];
  }
  return in.integer();
}

//! A translation for SetTranslationPart: null (either sign of zero), at the resolution, tiny, or a draw.
CMP_BUILDER static gp_Vec2d translation(cmp::In& in)
{
  switch (in.pick(5))
  {
  case 0:
    return gp_Vec2d(in.flag() ? -0.0 : 0.0, in.flag() ? -0.0 : 0.0);
  case 1:
  {
    static const double kTiny[] = {DBL_MIN, -DBL_MIN, 2.0 * DBL_MIN, 4.9406564584124654e-324, 1e-300};
    return gp_Vec2d(kTiny[in.pick(5)], in.flag() ? 0.0 : kTiny[in.pick(5)]);
  }
  default:
    return vec2d(in);
  }
}

//! The six coefficients of SetValues: free draws, scaled rotations and mirrors, near-orthogonal ones,
//! singular ones, columns whose squares underflow (Orthogonalize then throws).
CMP_BUILDER static void coefficients(cmp::In& in, double theA[6])
{
  switch (in.pick(5))
  {
  case 0:
  {
    gp_Mat2d aR;
    aR.SetRotation(in.angle());
    const double aS = in.pick(2) == 0 ? in.ordinary() : in.real();
    const double aMirror = in.flag() ? 1.0 : -1.0;
    theA[0] = aS * aR.Value(1, 1);
    theA[1] = aS * aR.Value(1, 2);
    theA[2] = in.real();
    theA[3] = aMirror * aS * aR.Value(2, 1);
    theA[4] = aMirror * aS * aR.Value(2, 2);
    theA[5] = in.real();
    return;
  }
  case 1:
  {
    for (int i = 0; i < 6; ++i)
    {
      theA[i] = (i % 4 == 0 ? 1.0 : 0.0) + 1e-3 * in.ordinary();
    }
    return;
  }
  case 2:
  {
    for (int i = 0; i < 6; ++i)
    {
      theA[i] = in.real();
    }
    // second row a multiple of the first: a null determinant
    theA[3] = 2.0 * theA[0];
    theA[4] = 2.0 * theA[1];
    return;
  }
  case 3:
  {
    // determinant just above the resolution, or a column that is null after the division
    static const double kSmall[] = {1e-170, 1e-160, 2e-154, 1e-300};
    theA[0] = kSmall[in.pick(4)];
    theA[1] = in.pick(2) == 0 ? 0.0 : in.ordinary();
    theA[2] = in.real();
    theA[3] = 0.0;
    theA[4] = in.pick(2) == 0 ? 1.0 : kSmall[in.pick(4)];
    theA[5] = in.real();
    return;
  }
  default:
  {
    for (int i = 0; i < 6; ++i)
    {
      theA[i] = in.pick(3) == 0 ? in.ordinary() : in.real();
    }
    return;
  }
  }
}

CMP_CASE(gp_Trsf2d, "gp_Trsf2d()", zero)
{
  (void)in;
  emit(out, gp_Trsf2d());
}

CMP_CASE(gp_Trsf2d, "gp_Trsf2d(gp_Trsf)", random)
{
  gp_Trsf aT = trsf(in);
  if (in.pick(3) == 0)
  {
    aT.SetForm(trsfForm(in.form()));
  }
  note(out, aT);
  emit(out, gp_Trsf2d(aT));
}

CMP_CASE(gp_Trsf2d, "SetMirror(gp_Pnt2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  aT.SetMirror(pnt2d(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetMirror(gp_Ax2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Ax2d anA = ax2d(in);
  note(out, anA);
  aT.SetMirror(anA);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetRotation(gp_Pnt2d, Standard_Real)", angles)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Pnt2d aP = in.pick(4) == 0 ? gp_Pnt2d(0.0, 0.0) : pnt2d(in);
  const double anAngle = in.angle();
  note(out, aP);
  out.inputs.push_back(anAngle);
  aT.SetRotation(aP, anAngle);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetScale(gp_Pnt2d, Standard_Real)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Pnt2d aP = pnt2d(in);
  const double aS = scaleFactor(in);
  note(out, aP);
  out.inputs.push_back(aS);
  aT.SetScale(aP, aS);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetTransformation(gp_Ax2d, gp_Ax2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Ax2d aFrom = in.pick(5) == 0 ? gp_Ax2d() : ax2d(in);
  const gp_Ax2d aTo = in.pick(5) == 0 ? gp_Ax2d() : ax2d(in);
  note(out, aFrom);
  note(out, aTo);
  aT.SetTransformation(aFrom, aTo);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetTransformation(gp_Ax2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Ax2d aTo = ax2d(in);
  note(out, aTo);
  aT.SetTransformation(aTo);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetTranslation(gp_Vec2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  aT.SetTranslation(vec2d(in));
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetTranslation(gp_Pnt2d, gp_Pnt2d)", random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  aT.SetTranslation(aP1, aP2);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetTranslationPart(gp_Vec2d)", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Vec2d aV = translation(in);
  note(out, aT);
  note(out, aV);
  aT.SetTranslationPart(aV);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "SetScaleFactor(Standard_Real)", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  if (in.pick(3) == 0)
  {
    aT.SetTranslationPart(translation(in));
  }
  const double aS = scaleFactor(in);
  note(out, aT);
  out.inputs.push_back(aS);
  aT.SetScaleFactor(aS);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "IsNegative() const", random)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  note(out, aT);
  out.put(aT.IsNegative());
}

CMP_CASE(gp_Trsf2d, "Form() const", random) { out.put(static_cast<int>(anyTrsf2d(in).Form())); }

CMP_CASE(gp_Trsf2d, "ScaleFactor() const", random) { out.put(anyTrsf2d(in).ScaleFactor()); }

CMP_CASE(gp_Trsf2d, "TranslationPart() const", random) { emit(out, anyTrsf2d(in).TranslationPart()); }

CMP_CASE(gp_Trsf2d, "VectorialPart() const", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  if (in.pick(3) == 0)
  {
    aT.SetScaleFactor(scaleFactor(in));
  }
  note(out, aT);
  emit(out, aT.VectorialPart());
}

CMP_CASE(gp_Trsf2d, "HVectorialPart() const", random) { emit(out, anyTrsf2d(in).HVectorialPart()); }

CMP_CASE(gp_Trsf2d, "RotationPart() const", random)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  note(out, aT);
  out.put(aT.RotationPart());
}

CMP_CASE(gp_Trsf2d, "RotationPart() const", zero)
{
  // matrices whose first column is null (atan2 of two zeros throws Standard_NullValue) or nearly so
  gp_Trsf2d aT;
  switch (in.pick(3))
  {
  case 0:
  {
    // a permutation of the 3D axes whose upper-left block is (0, 1), (0, 0)
    gp_Trsf aT3d;
    aT3d.SetValues(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0);
    aT = gp_Trsf2d(aT3d);
    break;
  }
  case 1:
  {
    // a compound power folds a null scale factor into the diagonal
    gp_Trsf2d aRot;
    aRot.SetRotation(gp_Pnt2d(0.0, 0.0), in.flag() ? 0.0 : in.angle());
    aRot.SetScaleFactor(in.flag() ? 0.0 : -0.0);
    aT = aRot.Powered(2 + in.pick(3));
    break;
  }
  default:
    aT = anyTrsf2d(in);
    break;
  }
  note(out, aT);
  out.put(aT.RotationPart());
}

CMP_CASE_N(gp_Trsf2d, "Value(Standard_Integer, Standard_Integer) const", indices, 1000)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.pick(4) == 0 ? 3 : in.index(), 3);
  out.inputs.push_back(aRow);
  out.inputs.push_back(aCol);
  out.put(aT.Value(aRow, aCol));
}

CMP_CASE(gp_Trsf2d, "Invert()", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  if (in.pick(4) == 0)
  {
    aT.SetScaleFactor(scaleFactor(in));
  }
  note(out, aT);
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

CMP_CASE(gp_Trsf2d, "Inverted() const", forms)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  note(out, aT);
  emit(out, aT.Inverted());
}

// Composition: the case index walks through all 100 pairs of kinds (every form pair, gp_Other and a value
// outside the enumeration included), each pair 20 times with fresh draws.
CMP_CASE(gp_Trsf2d, "Multiply(gp_Trsf2d)", pairs)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Trsf2d aU = pairedTrsf2dOfCase(in);
  note(out, aT);
  note(out, aU);
  aT.Multiply(aU);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "Multiply(gp_Trsf2d)", self)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  note(out, aT);
  aT.Multiply(aT);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "Multiplied(gp_Trsf2d) const", pairs)
{
  const gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Trsf2d aU = pairedTrsf2dOfCase(in);
  emit(out, aT.Multiplied(aU));
}

CMP_CASE(gp_Trsf2d, "operator*(gp_Trsf2d) const", pairs)
{
  const gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Trsf2d aU = pairedTrsf2dOfCase(in);
  emit(out, aT * aU);
}

CMP_CASE(gp_Trsf2d, "operator*=(gp_Trsf2d)", pairs)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Trsf2d aU = pairedTrsf2dOfCase(in);
  aT *= aU;
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "PreMultiply(gp_Trsf2d)", pairs)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const gp_Trsf2d aU = pairedTrsf2dOfCase(in);
  note(out, aT);
  note(out, aU);
  aT.PreMultiply(aU);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "PreMultiply(gp_Trsf2d)", self)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  note(out, aT);
  aT.PreMultiply(aT);
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "Power(Standard_Integer)", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const int aN = exponent(in);
  note(out, aT);
  out.inputs.push_back(aN);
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

CMP_CASE(gp_Trsf2d, "Power(Standard_Integer)", nullscale)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  aT.SetScaleFactor(in.flag() ? 0.0 : 1e-310);
  const int aN = exponent(in);
  note(out, aT);
  out.inputs.push_back(aN);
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

CMP_CASE(gp_Trsf2d, "Powered(Standard_Integer)", forms)
{
  gp_Trsf2d aT = trsf2dOfCase(in);
  const int aN = exponent(in);
  note(out, aT);
  out.inputs.push_back(aN);
  emit(out, aT.Powered(aN));
  emit(out, aT);
}

CMP_CASE(gp_Trsf2d, "Transforms(Standard_Real, Standard_Real) const", random)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  double aX = in.real(), aY = in.real();
  aT.Transforms(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_Trsf2d, "Transforms(gp_XY) const", random)
{
  const gp_Trsf2d aT = anyTrsf2d(in);
  gp_XY aP = xy(in);
  note(out, aT);
  note(out, aP);
  aT.Transforms(aP);
  emit(out, aP);
}

CMP_CASE(gp_Trsf2d,
         "SetValues(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real)",
         random)
{
  gp_Trsf2d aT = anyTrsf2d(in);
  double a[6];
  coefficients(in, a);
  out.inputs.insert(out.inputs.end(), a, a + 6);
  try
  {
    aT.SetValues(a[0], a[1], a[2], a[3], a[4], a[5]);
  }
  catch (...)
  {
    emitAndRethrow(out, aT);
  }
  emit(out, aT);
}

CMP_SIDE_END
