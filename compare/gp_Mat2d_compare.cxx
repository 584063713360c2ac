// TKMath-lite comparison cases: gp_Mat2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <cfloat>
#include <climits>
#include <cmath>

#include <gp_Mat2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! A second matrix for the products: a draw, the first one's transpose, its inverse, or a multiple of it.
CMP_BUILDER static gp_Mat2d relatedMat2d(cmp::In& in, const gp_Mat2d& theM)
{
  switch (in.pick(6))
  {
  case 0:
    return theM.Transposed();
  case 1:
    return theM.Inverted();
  case 2:
    return theM.Multiplied(in.flag() ? -1.0 : 0.5);
  default:
    return mat2d(in);
  }
}

//! A row or column index for the compiled accessors, which never throw: 1 and 2 mostly, and anything else.
CMP_BUILDER static int anyIndex(cmp::In& in) { return in.pick(3) == 0 ? in.index() : 1 + in.pick(2); }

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

CMP_CASE(gp_Mat2d, "gp_Mat2d()", zero)
{
  (void)in;
  emit(out, gp_Mat2d());
}

CMP_CASE(gp_Mat2d, "gp_Mat2d(gp_XY, gp_XY)", random)
{
  const gp_XY aC1 = xy(in);
  const gp_XY aC2 = xy(in);
  emit(out, gp_Mat2d(aC1, aC2));
}

CMP_CASE(gp_Mat2d, "SetCol(Standard_Integer, gp_XY)", indices)
{
  gp_Mat2d aM = mat2d(in);
  const int aCol = anyIndex(in);
  note(out, aM);
  out.inputs.push_back(aCol);
  aM.SetCol(aCol, xy(in));
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetCols(gp_XY, gp_XY)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_XY aC1 = xy(in);
  const gp_XY aC2 = xy(in);
  aM.SetCols(aC1, aC2);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetDiagonal(Standard_Real, Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  const double aX1 = in.real(), aX2 = in.real();
  aM.SetDiagonal(aX1, aX2);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetIdentity()", random)
{
  gp_Mat2d aM = mat2d(in);
  aM.SetIdentity();
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetRotation(Standard_Real)", angles)
{
  gp_Mat2d aM = mat2d(in);
  const double anAngle = in.angle();
  out.inputs.push_back(anAngle);
  aM.SetRotation(anAngle);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetRow(Standard_Integer, gp_XY)", indices)
{
  gp_Mat2d aM = mat2d(in);
  const int aRow = anyIndex(in);
  note(out, aM);
  out.inputs.push_back(aRow);
  aM.SetRow(aRow, xy(in));
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetRows(gp_XY, gp_XY)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_XY aR1 = xy(in);
  const gp_XY aR2 = xy(in);
  aM.SetRows(aR1, aR2);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "SetScale(Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM.SetScale(in.real());
  emit(out, aM);
}

CMP_CASE_N(gp_Mat2d, "SetValue(Standard_Integer, Standard_Integer, Standard_Real)", indices, 600)
{
  gp_Mat2d aM = mat2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  note(out, aM);
  out.inputs.push_back(aRow);
  out.inputs.push_back(aCol);
  aM.SetValue(aRow, aCol, aValue);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Column(Standard_Integer) const", indices)
{
  const gp_Mat2d aM = mat2d(in);
  const int aCol = anyIndex(in);
  note(out, aM);
  out.inputs.push_back(aCol);
  emit(out, aM.Column(aCol));
}

CMP_CASE(gp_Mat2d, "Determinant() const", random)
{
  const gp_Mat2d aM = mat2d(in);
  note(out, aM);
  out.put(aM.Determinant());
}

CMP_CASE(gp_Mat2d, "Diagonal() const", random) { emit(out, mat2d(in).Diagonal()); }

CMP_CASE(gp_Mat2d, "Row(Standard_Integer) const", indices)
{
  const gp_Mat2d aM = mat2d(in);
  const int aRow = anyIndex(in);
  note(out, aM);
  out.inputs.push_back(aRow);
  emit(out, aM.Row(aRow));
}

CMP_CASE_N(gp_Mat2d, "Value(Standard_Integer, Standard_Integer) const", indices, 600)
{
  const gp_Mat2d aM = mat2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.index(), 2);
  out.inputs.push_back(aRow);
  out.inputs.push_back(aCol);
  out.put(aM.Value(aRow, aCol));
}

CMP_CASE_N(gp_Mat2d, "operator()(Standard_Integer, Standard_Integer) const", indices, 600)
{
  const gp_Mat2d aM = mat2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.index(), 2);
  out.put(aM(aRow, aCol));
}

CMP_CASE_N(gp_Mat2d, "ChangeValue(Standard_Integer, Standard_Integer)", indices, 600)
{
  gp_Mat2d aM = mat2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  aM.ChangeValue(aRow, aCol) = aValue;
  emit(out, aM);
}

CMP_CASE_N(gp_Mat2d, "operator()(Standard_Integer, Standard_Integer)", indices, 600)
{
  gp_Mat2d aM = mat2d(in);
  const int aRow = validIndexWhenUnchecked(in.index(), 2);
  const int aCol = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  aM(aRow, aCol) = aValue;
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "IsSingular() const", random)
{
  gp_Mat2d aM = mat2d(in);
  if (in.pick(4) == 0)
  {
    // determinants at the resolution: DBL_MIN, a hair above, a denormal
    static const double kTiny[] = {DBL_MIN, 2.0 * DBL_MIN, 4.9406564584124654e-324, 0.0};
    aM.SetRows(gp_XY(kTiny[in.pick(4)], 0.0), gp_XY(0.0, in.flag() ? 1.0 : -1.0));
  }
  note(out, aM);
  out.put(aM.IsSingular());
}

CMP_CASE(gp_Mat2d, "Add(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  aM.Add(aN);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "operator+=(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM += mat2d(in);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Added(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  emit(out, aM.Added(aN));
}

CMP_CASE(gp_Mat2d, "operator+(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = mat2d(in);
  emit(out, aM + aN);
}

CMP_CASE(gp_Mat2d, "Divide(Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  const double aS = in.real();
  out.inputs.push_back(aS);
  aM.Divide(aS);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "operator/=(Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM /= in.real();
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Divided(Standard_Real) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const double aS = in.real();
  out.inputs.push_back(aS);
  emit(out, aM.Divided(aS));
}

CMP_CASE(gp_Mat2d, "operator/(Standard_Real) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  emit(out, aM / in.real());
}

CMP_CASE(gp_Mat2d, "Invert()", random)
{
  gp_Mat2d aM = mat2d(in);
  note(out, aM);
  aM.Invert();
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Inverted() const", random)
{
  const gp_Mat2d aM = mat2d(in);
  note(out, aM);
  emit(out, aM.Inverted());
}

CMP_CASE(gp_Mat2d, "Multiplied(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  note(out, aM);
  note(out, aN);
  emit(out, aM.Multiplied(aN));
}

CMP_CASE(gp_Mat2d, "Multiplied(gp_Mat2d) const", self)
{
  const gp_Mat2d aM = mat2d(in);
  note(out, aM);
  emit(out, aM.Multiplied(aM));
}

CMP_CASE(gp_Mat2d, "operator*(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  emit(out, aM * aN);
}

CMP_CASE(gp_Mat2d, "Multiply(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  note(out, aM);
  note(out, aN);
  aM.Multiply(aN);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Multiply(gp_Mat2d)", self)
{
  gp_Mat2d aM = mat2d(in);
  note(out, aM);
  aM.Multiply(aM);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "PreMultiply(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  note(out, aM);
  note(out, aN);
  aM.PreMultiply(aN);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "PreMultiply(gp_Mat2d)", self)
{
  gp_Mat2d aM = mat2d(in);
  note(out, aM);
  aM.PreMultiply(aM);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Multiplied(Standard_Real) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  emit(out, aM.Multiplied(in.real()));
}

CMP_CASE(gp_Mat2d, "operator*(Standard_Real) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  emit(out, aM * in.real());
}

CMP_CASE(gp_Mat2d, "Multiply(Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM.Multiply(in.real());
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "operator*=(Standard_Real)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM *= in.real();
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Power(Standard_Integer)", random)
{
  gp_Mat2d aM = mat2d(in);
  const int aN = exponent(in);
  note(out, aM);
  out.inputs.push_back(aN);
  aM.Power(aN);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Powered(Standard_Integer) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const int aN = exponent(in);
  note(out, aM);
  out.inputs.push_back(aN);
  emit(out, aM.Powered(aN));
}

CMP_CASE(gp_Mat2d, "Subtract(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  aM.Subtract(aN);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "operator-=(gp_Mat2d)", random)
{
  gp_Mat2d aM = mat2d(in);
  aM -= mat2d(in);
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Subtracted(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = relatedMat2d(in, aM);
  emit(out, aM.Subtracted(aN));
}

CMP_CASE(gp_Mat2d, "operator-(gp_Mat2d) const", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_Mat2d aN = mat2d(in);
  emit(out, aM - aN);
}

CMP_CASE(gp_Mat2d, "Transpose()", random)
{
  gp_Mat2d aM = mat2d(in);
  aM.Transpose();
  emit(out, aM);
}

CMP_CASE(gp_Mat2d, "Transposed() const", random) { emit(out, mat2d(in).Transposed()); }

CMP_CASE(gp_Mat2d, "operator*(Standard_Real, gp_Mat2d)", random)
{
  const double aS = in.real();
  const gp_Mat2d aM = mat2d(in);
  emit(out, aS * aM);
}

CMP_SIDE_END
