// TKMath-lite comparison cases: gp_XY against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <cfloat>
#include <cmath>

#include <gp_Mat2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! A tolerance for IsEqual: zero, small, a draw of the family (may be negative, inf or NaN).
CMP_BUILDER static double xyTolerance(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
    return 0.0;
  case 1:
    return 1e-7;
  case 2:
    return std::fabs(in.ordinary());
  case 3:
    return in.pick(2) == 0 ? std::nan("") : HUGE_VAL;
  default:
    return in.real();
  }
}

//! A second pair: a draw, or the first one moved by exactly the tolerance or a hair more along one axis.
CMP_BUILDER static gp_XY nearXY(cmp::In& in, const gp_XY& theV, const double theTol)
{
  if (in.pick(3) != 0)
  {
    return xy(in);
  }
  gp_XY aW = theV;
  const int anIndex = 1 + in.pick(2);
  const double aShift = in.pick(2) == 0 ? theTol : std::nextafter(theTol, HUGE_VAL);
  aW.SetCoord(anIndex, theV.Coord(anIndex) + (in.flag() ? aShift : -aShift));
  return aW;
}

//! A second pair for the products: a draw, the first one, a multiple of it (parallel or antiparallel), its
//! normal, or a null pair.
CMP_BUILDER static gp_XY relatedXY(cmp::In& in, const gp_XY& theV)
{
  switch (in.pick(6))
  {
  case 0:
    return theV;
  case 1:
    return theV.Multiplied(in.flag() ? -2.0 : 3.0);
  case 2:
    return gp_XY(-theV.Y(), theV.X());
  case 3:
    return gp_XY(in.flag() ? -0.0 : 0.0, 0.0);
  default:
    return xy(in);
  }
}

CMP_CASE(gp_XY, "gp_XY()", random)
{
  (void)in;
  emit(out, gp_XY());
}

CMP_CASE(gp_XY, "gp_XY(Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real();
  emit(out, gp_XY(aX, aY));
}

CMP_CASE_N(gp_XY, "SetCoord(Standard_Integer, Standard_Real)", indices, 400)
{
  gp_XY aV = xy(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  note(out, aV);
  out.inputs.push_back(anIndex);
  aV.SetCoord(anIndex, aValue);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetCoord(Standard_Real, Standard_Real)", random)
{
  gp_XY aV = xy(in);
  const double aX = in.real(), aY = in.real();
  aV.SetCoord(aX, aY);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetX(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  aV.SetX(in.real());
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetY(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  aV.SetY(in.real());
  emit(out, aV);
}

CMP_CASE_N(gp_XY, "Coord(Standard_Integer) const", indices, 400)
{
  const gp_XY aV = xy(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  note(out, aV);
  out.inputs.push_back(anIndex);
  out.put(aV.Coord(anIndex));
}

CMP_CASE_N(gp_XY, "ChangeCoord(Standard_Integer)", indices, 400)
{
  gp_XY aV = xy(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  note(out, aV);
  out.inputs.push_back(anIndex);
  aV.ChangeCoord(anIndex) = aValue;
  emit(out, aV);
}

CMP_CASE(gp_XY, "Coord(Standard_Real, Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  double aX = 1.0, aY = 2.0;
  aV.Coord(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_XY, "X() const", random) { out.put(xy(in).X()); }

CMP_CASE(gp_XY, "Y() const", random) { out.put(xy(in).Y()); }

CMP_CASE(gp_XY, "Modulus() const", random)
{
  const gp_XY aV = xy(in);
  note(out, aV);
  out.put(aV.Modulus());
}

CMP_CASE(gp_XY, "SquareModulus() const", random)
{
  const gp_XY aV = xy(in);
  note(out, aV);
  out.put(aV.SquareModulus());
}

CMP_CASE(gp_XY, "IsEqual(gp_XY, Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  const double aTol = xyTolerance(in);
  const gp_XY aW = nearXY(in, aV, aTol);
  note(out, aV);
  note(out, aW);
  out.inputs.push_back(aTol);
  out.put(aV.IsEqual(aW, aTol));
}

CMP_CASE(gp_XY, "Add(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  aV.Add(aW);
  emit(out, aV);
}

CMP_CASE(gp_XY, "Add(gp_XY)", self)
{
  gp_XY aV = xy(in);
  note(out, aV);
  aV.Add(aV);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator+=(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  aV += aW;
  emit(out, aV);
}

CMP_CASE(gp_XY, "Added(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  emit(out, aV.Added(aW));
}

CMP_CASE(gp_XY, "operator+(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  emit(out, aV + aW);
}

CMP_CASE(gp_XY, "Crossed(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.Crossed(aW));
}

CMP_CASE(gp_XY, "operator^(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  out.put(aV ^ aW);
}

CMP_CASE(gp_XY, "CrossMagnitude(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.CrossMagnitude(aW));
}

CMP_CASE(gp_XY, "CrossSquareMagnitude(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.CrossSquareMagnitude(aW));
}

CMP_CASE(gp_XY, "Divide(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  const double aS = in.real();
  note(out, aV);
  out.inputs.push_back(aS);
  aV.Divide(aS);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator/=(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  aV /= in.real();
  emit(out, aV);
}

CMP_CASE(gp_XY, "Divided(Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  const double aS = in.real();
  note(out, aV);
  out.inputs.push_back(aS);
  emit(out, aV.Divided(aS));
}

CMP_CASE(gp_XY, "operator/(Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  emit(out, aV / in.real());
}

CMP_CASE(gp_XY, "Dot(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.Dot(aW));
}

CMP_CASE(gp_XY, "operator*(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  out.put(aV * aW);
}

CMP_CASE(gp_XY, "Multiply(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  const double aS = in.real();
  note(out, aV);
  out.inputs.push_back(aS);
  aV.Multiply(aS);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator*=(Standard_Real)", random)
{
  gp_XY aV = xy(in);
  aV *= in.real();
  emit(out, aV);
}

CMP_CASE(gp_XY, "Multiply(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  aV.Multiply(aW);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator*=(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  aV *= aW;
  emit(out, aV);
}

CMP_CASE(gp_XY, "Multiply(gp_Mat2d)", random)
{
  gp_XY aV = xy(in);
  const gp_Mat2d aM = mat2d(in);
  note(out, aV);
  note(out, aM);
  aV.Multiply(aM);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator*=(gp_Mat2d)", random)
{
  gp_XY aV = xy(in);
  aV *= mat2d(in);
  emit(out, aV);
}

CMP_CASE(gp_XY, "Multiplied(Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  const double aS = in.real();
  note(out, aV);
  out.inputs.push_back(aS);
  emit(out, aV.Multiplied(aS));
}

CMP_CASE(gp_XY, "operator*(Standard_Real) const", random)
{
  const gp_XY aV = xy(in);
  emit(out, aV * in.real());
}

CMP_CASE(gp_XY, "Multiplied(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  emit(out, aV.Multiplied(aW));
}

CMP_CASE(gp_XY, "Multiplied(gp_Mat2d) const", random)
{
  const gp_XY aV = xy(in);
  const gp_Mat2d aM = mat2d(in);
  note(out, aV);
  note(out, aM);
  emit(out, aV.Multiplied(aM));
}

CMP_CASE(gp_XY, "operator*(gp_Mat2d) const", random)
{
  const gp_XY aV = xy(in);
  emit(out, aV * mat2d(in));
}

CMP_CASE(gp_XY, "Normalize()", random)
{
  gp_XY aV = in.pick(5) == 0 ? gp_XY(in.flag() ? 1e-170 : 0.0, in.flag() ? -0.0 : 0.0) : xy(in);
  note(out, aV);
  aV.Normalize();
  emit(out, aV);
}

CMP_CASE(gp_XY, "Normalized() const", random)
{
  const gp_XY aV = in.pick(5) == 0 ? gp_XY(in.flag() ? 1e-170 : DBL_MIN, 0.0) : xy(in);
  note(out, aV);
  emit(out, aV.Normalized());
}

CMP_CASE(gp_XY, "Reverse()", random)
{
  gp_XY aV = xy(in);
  aV.Reverse();
  emit(out, aV);
}

CMP_CASE(gp_XY, "Reversed() const", random) { emit(out, xy(in).Reversed()); }

CMP_CASE(gp_XY, "operator-() const", random) { emit(out, -xy(in)); }

CMP_CASE(gp_XY, "SetLinearForm(Standard_Real, gp_XY, Standard_Real, gp_XY)", random)
{
  gp_XY aV = xy(in);
  const double aA1 = in.real();
  const gp_XY aV1 = xy(in);
  const double aA2 = in.real();
  const gp_XY aV2 = xy(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetLinearForm(Standard_Real, gp_XY, Standard_Real, gp_XY, gp_XY)", random)
{
  gp_XY aV = xy(in);
  const double aA1 = in.real();
  const gp_XY aV1 = xy(in);
  const double aA2 = in.real();
  const gp_XY aV2 = xy(in);
  const gp_XY aV3 = xy(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2, aV3);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetLinearForm(Standard_Real, gp_XY, Standard_Real, gp_XY, gp_XY)", self)
{
  // the object as its own terms: each coordinate reads the terms before it is written
  gp_XY aV = xy(in);
  const double aA1 = in.real();
  const double aA2 = in.real();
  aV.SetLinearForm(aA1, aV, aA2, aV, aV);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetLinearForm(Standard_Real, gp_XY, gp_XY)", random)
{
  gp_XY aV = xy(in);
  const double aA1 = in.real();
  const gp_XY aV1 = xy(in);
  const gp_XY aV2 = xy(in);
  aV.SetLinearForm(aA1, aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_XY, "SetLinearForm(gp_XY, gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aV1 = xy(in);
  const gp_XY aV2 = xy(in);
  aV.SetLinearForm(aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_XY, "Subtract(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  aV.Subtract(aW);
  emit(out, aV);
}

CMP_CASE(gp_XY, "operator-=(gp_XY)", random)
{
  gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  aV -= aW;
  emit(out, aV);
}

CMP_CASE(gp_XY, "Subtracted(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  note(out, aV);
  note(out, aW);
  emit(out, aV.Subtracted(aW));
}

CMP_CASE(gp_XY, "operator-(gp_XY) const", random)
{
  const gp_XY aV = xy(in);
  const gp_XY aW = relatedXY(in, aV);
  emit(out, aV - aW);
}

CMP_CASE(gp_XY, "operator*(gp_Mat2d, gp_XY)", random)
{
  const gp_Mat2d aM = mat2d(in);
  const gp_XY aV = xy(in);
  note(out, aM);
  note(out, aV);
  emit(out, aM * aV);
}

CMP_CASE(gp_XY, "operator*(Standard_Real, gp_XY)", random)
{
  const double aS = in.real();
  const gp_XY aV = xy(in);
  emit(out, aS * aV);
}

CMP_SIDE_END
