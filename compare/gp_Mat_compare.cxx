// TKMath-lite comparison cases: gp_Mat against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"

#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Mat.hxx>
#include <gp_XYZ.hxx>

CMP_SIDE_BEGIN

//! A scalar for Divide: ordinary and special draws, plus values at and around Resolution().
CMP_BUILDER static double divisor(cmp::In& in)
{
  static const double kEdge[] = {
      0.0, -0.0, 2.2250738585072014e-308, -2.2250738585072014e-308, 2.2250738585072019e-308, 1e-310, 4.9e-324};
  return in.pick(4) == 0 ? kEdge[in.pick(7)] : in.real();
}

//! A rotation axis: draws (null, tiny, huge and NaN ones included) or unit vectors.
CMP_BUILDER static gp_XYZ rotationAxis(cmp::In& in)
{
  if (in.flag())
  {
    double aX = 0.0, aY = 0.0, aZ = 0.0;
    in.unit(aX, aY, aZ);
    return gp_XYZ(aX, aY, aZ);
  }
  return xyz(in);
}

//! An exponent for Power: mostly small, sometimes INT_MIN, INT_MAX and other large ones.
CMP_BUILDER static int exponent(cmp::In& in) { return in.integer(); }

CMP_CASE(gp_Mat, "gp_Mat()", random)
{
  (void)in;
  emit(out, gp_Mat());
}

CMP_CASE(gp_Mat,
         "gp_Mat(Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, Standard_Real, "
         "Standard_Real, Standard_Real, Standard_Real)",
         random)
{
  double a[9];
  for (int i = 0; i < 9; ++i)
  {
    a[i] = in.real();
  }
  emit(out, gp_Mat(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]));
}

CMP_CASE(gp_Mat, "gp_Mat(gp_XYZ, gp_XYZ, gp_XYZ)", random)
{
  const gp_XYZ c1 = xyz(in), c2 = xyz(in), c3 = xyz(in);
  emit(out, gp_Mat(c1, c2, c3));
}

CMP_CASE_N(gp_Mat, "SetCol(Standard_Integer, gp_XYZ)", indices, 400)
{
  gp_Mat aM = mat(in);
  const int anIndex = in.index();
  aM.SetCol(anIndex, xyz(in));
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetCols(gp_XYZ, gp_XYZ, gp_XYZ)", random)
{
  gp_Mat aM = mat(in);
  const gp_XYZ c1 = xyz(in), c2 = xyz(in), c3 = xyz(in);
  aM.SetCols(c1, c2, c3);
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetCross(gp_XYZ)", random)
{
  gp_Mat aM = mat(in);
  aM.SetCross(xyz(in));
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetDiagonal(Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  const double a = in.real(), b = in.real(), c = in.real();
  aM.SetDiagonal(a, b, c);
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetDot(gp_XYZ)", random)
{
  gp_Mat aM = mat(in);
  aM.SetDot(xyz(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "SetIdentity()", random)
{
  gp_Mat aM = mat(in);
  aM.SetIdentity();
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetRotation(gp_XYZ, Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  const gp_XYZ anAxis = rotationAxis(in);
  aM.SetRotation(anAxis, in.angle());
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetRotation(gp_XYZ, Standard_Real)", zero)
{
  // Null and tiny axes: no check, NaN (or a finite result for a tiny but non-null axis).
  static const double kTiny[] = {0.0, -0.0, 4.9e-324, 1e-310, 1e-160};
  gp_Mat aM;
  aM.SetRotation(gp_XYZ(kTiny[in.pick(5)], kTiny[in.pick(5)], kTiny[in.pick(5)]), in.angle());
  emit(out, aM);
}

CMP_CASE_N(gp_Mat, "SetRow(Standard_Integer, gp_XYZ)", indices, 400)
{
  gp_Mat aM = mat(in);
  const int anIndex = in.index();
  aM.SetRow(anIndex, xyz(in));
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetRows(gp_XYZ, gp_XYZ, gp_XYZ)", random)
{
  gp_Mat aM = mat(in);
  const gp_XYZ r1 = xyz(in), r2 = xyz(in), r3 = xyz(in);
  aM.SetRows(r1, r2, r3);
  emit(out, aM);
}

CMP_CASE(gp_Mat, "SetScale(Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  aM.SetScale(in.real());
  emit(out, aM);
}

CMP_CASE_N(gp_Mat, "SetValue(Standard_Integer, Standard_Integer, Standard_Real)", indices, 400)
{
  gp_Mat aM = mat(in);
  const int aRow = validIndexWhenUnchecked(in.index()), aCol = validIndexWhenUnchecked(in.index());
  aM.SetValue(aRow, aCol, in.real());
  emit(out, aM);
}

CMP_CASE_N(gp_Mat, "Column(Standard_Integer) const", indices, 400)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Column(in.index()));
}
CMP_CASE(gp_Mat, "Determinant() const", random) { out.put(mat(in).Determinant()); }
CMP_CASE(gp_Mat, "Diagonal() const", random) { emit(out, mat(in).Diagonal()); }
CMP_CASE_N(gp_Mat, "Row(Standard_Integer) const", indices, 400)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Row(in.index()));
}

CMP_CASE_N(gp_Mat, "Value(Standard_Integer, Standard_Integer) const", indices, 400)
{
  const gp_Mat aM = mat(in);
  const int aRow = validIndexWhenUnchecked(in.index()), aCol = validIndexWhenUnchecked(in.index());
  out.put(aM.Value(aRow, aCol));
}

CMP_CASE_N(gp_Mat, "operator()(Standard_Integer, Standard_Integer) const", indices, 400)
{
  const gp_Mat aM = mat(in);
  const int aRow = validIndexWhenUnchecked(in.index()), aCol = validIndexWhenUnchecked(in.index());
  out.put(aM(aRow, aCol));
}

CMP_CASE_N(gp_Mat, "ChangeValue(Standard_Integer, Standard_Integer)", indices, 400)
{
  gp_Mat aM = mat(in);
  const int aRow = validIndexWhenUnchecked(in.index()), aCol = validIndexWhenUnchecked(in.index());
  aM.ChangeValue(aRow, aCol) = in.real();
  emit(out, aM);
}

CMP_CASE_N(gp_Mat, "operator()(Standard_Integer, Standard_Integer)", indices, 400)
{
  gp_Mat aM = mat(in);
  const int aRow = validIndexWhenUnchecked(in.index()), aCol = validIndexWhenUnchecked(in.index());
  aM(aRow, aCol) = in.real();
  emit(out, aM);
}

CMP_CASE(gp_Mat, "IsSingular() const", random) { out.put(mat(in).IsSingular()); }
CMP_CASE(gp_Mat, "IsSingular() const", zero)
{
  // Determinants at and around Resolution(), of both signs.
  static const double kDet[] = {
      0.0,   -0.0, 2.2250738585072014e-308, -2.2250738585072014e-308, 2.2250738585072019e-308, -2.2250738585072019e-308,
      1e-310};
  gp_Mat aM;
  aM.SetDiagonal(kDet[in.pick(7)], 1.0, 1.0);
  out.put(aM.IsSingular());
}

CMP_CASE(gp_Mat, "Add(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM.Add(mat(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "operator+=(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM += mat(in);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Added(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Added(mat(in)));
}
CMP_CASE(gp_Mat, "operator+(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM + mat(in));
}

CMP_CASE(gp_Mat, "Divide(Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  aM.Divide(divisor(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "operator/=(Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  aM /= divisor(in);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Divided(Standard_Real) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Divided(divisor(in)));
}
CMP_CASE(gp_Mat, "operator/(Standard_Real) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM / divisor(in));
}

CMP_CASE(gp_Mat, "Invert()", random)
{
  gp_Mat aM = mat(in);
  aM.Invert();
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Invert()", zero)
{
  // Singular input: no exception on either side, inf and NaN entries.
  gp_Mat aM = mat(in);
  aM.SetRow(3, aM.Row(1));
  aM.Invert();
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Inverted() const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Inverted());
  emit(out, aM);
}

CMP_CASE(gp_Mat, "Multiplied(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Multiplied(mat(in)));
}
CMP_CASE(gp_Mat, "operator*(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM * mat(in));
}
CMP_CASE(gp_Mat, "Multiply(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM.Multiply(mat(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Multiply(gp_Mat)", self)
{
  gp_Mat aM = mat(in);
  aM.Multiply(aM);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "operator*=(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM *= mat(in);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "PreMultiply(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM.PreMultiply(mat(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "PreMultiply(gp_Mat)", self)
{
  gp_Mat aM = mat(in);
  aM.PreMultiply(aM);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Multiplied(Standard_Real) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Multiplied(in.real()));
}
CMP_CASE(gp_Mat, "operator*(Standard_Real) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM * in.real());
}
CMP_CASE(gp_Mat, "Multiply(Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  aM.Multiply(in.real());
  emit(out, aM);
}
CMP_CASE(gp_Mat, "operator*=(Standard_Real)", random)
{
  gp_Mat aM = mat(in);
  aM *= in.real();
  emit(out, aM);
}

CMP_CASE(gp_Mat, "Power(Standard_Integer)", random)
{
  gp_Mat aM = in.flag() ? rotmat(in) : mat(in);
  const int anExp = exponent(in);
  // Keep INT_MIN / INT_MAX (31 squarings) but most cases small, so the report stays fast.
  aM.Power(anExp);
  emit(out, aM);
}

CMP_CASE(gp_Mat, "Power(Standard_Integer)", small)
{
  gp_Mat aM = mat(in);
  aM.Power(in.pick(17) - 8);
  emit(out, aM);
}

CMP_CASE(gp_Mat, "Powered(Standard_Integer) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Powered(in.pick(4) == 0 ? exponent(in) : in.pick(13) - 6));
  emit(out, aM);
}

CMP_CASE(gp_Mat, "Subtract(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM.Subtract(mat(in));
  emit(out, aM);
}
CMP_CASE(gp_Mat, "operator-=(gp_Mat)", random)
{
  gp_Mat aM = mat(in);
  aM -= mat(in);
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Subtracted(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Subtracted(mat(in)));
}
CMP_CASE(gp_Mat, "operator-(gp_Mat) const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM - mat(in));
}
CMP_CASE(gp_Mat, "Transpose()", random)
{
  gp_Mat aM = mat(in);
  aM.Transpose();
  emit(out, aM);
}
CMP_CASE(gp_Mat, "Transposed() const", random)
{
  const gp_Mat aM = mat(in);
  emit(out, aM.Transposed());
}

CMP_CASE(gp_Mat, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  const gp_Mat aM = mat(in);
  std::stringstream aS;
  switch (in.pick(5))
  {
  case 0:
    aS << "{";
    break;
  case 1:
    aS << "\"a\": 1, ";
    break;
  case 2:
    aS << "\"a\": 1";
    break;
  case 3:
  {
    aS << "abc";
    std::string aSink;
    aS >> aSink;
    break;
  }
  default:
    break;
  }
  switch (in.pick(5))
  {
  case 0:
    aS << std::setprecision(17);
    break;
  case 1:
    aS << std::scientific << std::setprecision(in.pick(20));
    break;
  case 2:
    aS << std::setw(in.pick(20)) << std::left;
    break;
  default:
    break;
  }
  aM.DumpJson(aS, in.pick(3) - 1);
  aM.DumpJson(aS);
  out.text(aS.str());
  std::ostringstream anO;
  aM.DumpJson(anO);
  aM.DumpJson(anO);
  out.text(anO.str());
}

CMP_CASE(gp_Mat, "operator*(Standard_Real, gp_Mat)", random)
{
  const double aS = in.real();
  emit(out, aS * mat(in));
}

// Family `sequence`: a gp_Mat through up to cmp::kMaxSequenceSteps products, inversions, powers and sums picked by the
// draws, the matrix emitted after every step, so that a difference that only shows after a chain (a form left stale, a
// scale carried wrongly, a drift a later step amplifies) is caught at the step that made it.
CMP_CASE_N(gp_Mat, "Multiply(gp_Mat)", sequence, 1500)
{
  gp_Mat aM = mat(in);
  const int aSteps = 1 + in.pick(cmp::kMaxSequenceSteps);
  for (int aStep = 0; aStep < aSteps; ++aStep)
  {
    const int anOp = in.pick(10);
    out.put(anOp);
    switch (anOp)
    {
    case 0:
      aM.Multiply(mat(in));
      break;
    case 1:
      aM.PreMultiply(mat(in));
      break;
    case 2:
      aM.Invert();
      break;
    case 3:
      aM.Power(in.integer());
      break;
    case 4:
      aM.Transpose();
      break;
    case 5:
      aM.Add(mat(in));
      break;
    case 6:
      aM.Subtract(mat(in));
      break;
    case 7:
      aM.Multiply(in.real());
      break;
    case 8:
      aM.Divide(in.real());
      break;
    default:
    {
      out.put(aM.Determinant());
      out.put(aM.IsSingular());
      break;
    }
    }
    emit(out, aM);
  }
}

CMP_SIDE_END
