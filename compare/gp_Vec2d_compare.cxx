// TKMath-lite comparison cases: gp_Vec2d against OCCT 7.6.3, every public member.
#include "harness/Compare_Build2d.hxx"

#include <cfloat>
#include <cmath>

#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

CMP_SIDE_BEGIN

//! A length tolerance: zero, ordinary, tiny, negative, special.
CMP_BUILDER static double linearTol(cmp::In& in)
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
    return -1.0;
  default:
    return in.real();
  }
}

//! An angular tolerance: zero, small, pi/2 and around it, pi, negative, special draws.
CMP_BUILDER static double angularTol(cmp::In& in)
{
  static const double kTable[] = {0.0, 1e-12, 1e-9, M_PI_2, M_PI, -1e-9};
  if (in.pick(2) == 0)
  {
    return kTable[in.pick(6)];
  }
  return in.pick(2) == 0 ? std::fabs(in.angle()) : in.angle();
}

//! A vector, sometimes null (either sign of zero), tiny or at the resolution, for the checks of Angle and
//! Normalize.
CMP_BUILDER static gp_Vec2d vec2dOrNull(cmp::In& in)
{
  switch (in.pick(8))
  {
  case 0:
    return gp_Vec2d(in.flag() ? -0.0 : 0.0, 0.0);
  case 1:
  {
    static const double kTiny[] = {DBL_MIN, 1e-170, 4.9406564584124654e-324, 1e-154};
    return gp_Vec2d(kTiny[in.pick(4)], in.flag() ? 0.0 : -kTiny[in.pick(4)]);
  }
  default:
    return vec2d(in);
  }
}

CMP_CASE(gp_Vec2d, "gp_Vec2d()", zero)
{
  (void)in;
  emit(out, gp_Vec2d());
}

CMP_CASE(gp_Vec2d, "gp_Vec2d(gp_Dir2d)", random) { emit(out, gp_Vec2d(dir2d(in))); }

CMP_CASE(gp_Vec2d, "gp_Vec2d(gp_XY)", random) { emit(out, gp_Vec2d(xy(in))); }

CMP_CASE(gp_Vec2d, "gp_Vec2d(Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real();
  emit(out, gp_Vec2d(aX, aY));
}

CMP_CASE(gp_Vec2d, "gp_Vec2d(gp_Pnt2d, gp_Pnt2d)", random)
{
  const gp_Pnt2d aP1 = pnt2d(in);
  const gp_Pnt2d aP2 = pnt2d(in);
  note(out, aP1);
  note(out, aP2);
  emit(out, gp_Vec2d(aP1, aP2));
}

CMP_CASE_N(gp_Vec2d, "SetCoord(Standard_Integer, Standard_Real)", indices, 400)
{
  gp_Vec2d aV = vec2d(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  const double aValue = in.real();
  out.inputs.push_back(anIndex);
  aV.SetCoord(anIndex, aValue);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetCoord(Standard_Real, Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  const double aX = in.real(), aY = in.real();
  aV.SetCoord(aX, aY);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetX(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.SetX(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetY(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.SetY(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetXY(gp_XY)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.SetXY(xy(in));
  emit(out, aV);
}

CMP_CASE_N(gp_Vec2d, "Coord(Standard_Integer) const", indices, 400)
{
  const gp_Vec2d aV = vec2d(in);
  const int anIndex = validIndexWhenUnchecked(in.index(), 2);
  out.inputs.push_back(anIndex);
  out.put(aV.Coord(anIndex));
}

CMP_CASE(gp_Vec2d, "Coord(Standard_Real, Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  double aX = 1.0, aY = 2.0;
  aV.Coord(aX, aY);
  out.put(aX);
  out.put(aY);
}

CMP_CASE(gp_Vec2d, "X() const", random) { out.put(vec2d(in).X()); }

CMP_CASE(gp_Vec2d, "Y() const", random) { out.put(vec2d(in).Y()); }

CMP_CASE(gp_Vec2d, "XY() const", random) { emit(out, vec2d(in).XY()); }

CMP_CASE(gp_Vec2d, "IsEqual(gp_Vec2d, Standard_Real, Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  const double aLin = linearTol(in);
  const double anAng = angularTol(in);
  note(out, aV);
  note(out, aW);
  out.inputs.push_back(aLin);
  out.inputs.push_back(anAng);
  out.put(aV.IsEqual(aW, aLin, anAng));
}

CMP_CASE(gp_Vec2d, "IsNormal(gp_Vec2d, Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  const double anAng = angularTol(in);
  note(out, aV);
  note(out, aW);
  out.inputs.push_back(anAng);
  out.put(aV.IsNormal(aW, anAng));
}

CMP_CASE(gp_Vec2d, "IsOpposite(gp_Vec2d, Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  const double anAng = angularTol(in);
  note(out, aV);
  note(out, aW);
  out.inputs.push_back(anAng);
  out.put(aV.IsOpposite(aW, anAng));
}

CMP_CASE(gp_Vec2d, "IsParallel(gp_Vec2d, Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  const double anAng = angularTol(in);
  note(out, aV);
  note(out, aW);
  out.inputs.push_back(anAng);
  out.put(aV.IsParallel(aW, anAng));
}

CMP_CASE(gp_Vec2d, "Angle(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.Angle(aW));
}

CMP_CASE(gp_Vec2d, "Angle(gp_Vec2d) const", directions)
{
  // unit vectors at every angle to each other: parallel, antiparallel, normal, a hair off, the limits of the
  // acos range (cosines near +-0.70710678118655)
  const gp_Dir2d aD = dir2d(in);
  gp_Dir2d anE = relatedDir2d(in, aD);
  if (in.pick(4) == 0)
  {
    const double anAngle = (in.flag() ? 1.0 : -1.0) * (in.flag() ? M_PI_4 : 3.0 * M_PI_4) + 1e-15 * in.ordinary();
    anE = aD.Rotated(anAngle);
  }
  const double aScale = in.pick(3) == 0 ? in.real() : 1.0;
  const gp_Vec2d aV(aD);
  const gp_Vec2d aW = gp_Vec2d(anE).Multiplied(aScale);
  note(out, aV);
  note(out, aW);
  out.put(aV.Angle(aW));
}

CMP_CASE(gp_Vec2d, "Magnitude() const", random) { out.put(vec2dOrNull(in).Magnitude()); }

CMP_CASE(gp_Vec2d, "SquareMagnitude() const", random) { out.put(vec2dOrNull(in).SquareMagnitude()); }

CMP_CASE(gp_Vec2d, "Add(gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  aV.Add(aW);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "operator+=(gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV += vec2d(in);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Added(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  emit(out, aV.Added(aW));
}

CMP_CASE(gp_Vec2d, "operator+(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = vec2d(in);
  emit(out, aV + aW);
}

CMP_CASE(gp_Vec2d, "Crossed(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.Crossed(aW));
}

CMP_CASE(gp_Vec2d, "operator^(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  out.put(aV ^ aW);
}

CMP_CASE(gp_Vec2d, "CrossMagnitude(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  out.put(aV.CrossMagnitude(aW));
}

CMP_CASE(gp_Vec2d, "CrossSquareMagnitude(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  out.put(aV.CrossSquareMagnitude(aW));
}

CMP_CASE(gp_Vec2d, "Divide(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.Divide(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "operator/=(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV /= in.real();
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Divided(Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  emit(out, aV.Divided(in.real()));
}

CMP_CASE(gp_Vec2d, "operator/(Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  emit(out, aV / in.real());
}

CMP_CASE(gp_Vec2d, "Dot(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  note(out, aV);
  note(out, aW);
  out.put(aV.Dot(aW));
}

CMP_CASE(gp_Vec2d, "operator*(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  out.put(aV * aW);
}

CMP_CASE(gp_Vec2d, "GetNormal() const", random) { emit(out, vec2dOrNull(in).GetNormal()); }

CMP_CASE(gp_Vec2d, "Multiply(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.Multiply(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "operator*=(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV *= in.real();
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Multiplied(Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  emit(out, aV.Multiplied(in.real()));
}

CMP_CASE(gp_Vec2d, "operator*(Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  emit(out, aV * in.real());
}

CMP_CASE(gp_Vec2d, "Normalize()", random)
{
  gp_Vec2d aV = vec2dOrNull(in);
  note(out, aV);
  aV.Normalize();
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Normalized() const", random)
{
  const gp_Vec2d aV = vec2dOrNull(in);
  note(out, aV);
  emit(out, aV.Normalized());
}

CMP_CASE(gp_Vec2d, "Reverse()", random)
{
  gp_Vec2d aV = vec2dOrNull(in);
  aV.Reverse();
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Reversed() const", random) { emit(out, vec2dOrNull(in).Reversed()); }

CMP_CASE(gp_Vec2d, "operator-() const", random) { emit(out, -vec2dOrNull(in)); }

CMP_CASE(gp_Vec2d, "Subtract(gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  aV.Subtract(aW);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "operator-=(gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV -= vec2d(in);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Subtracted(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = relatedVec2d(in, aV);
  emit(out, aV.Subtracted(aW));
}

CMP_CASE(gp_Vec2d, "operator-(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = vec2d(in);
  emit(out, aV - aW);
}

CMP_CASE(gp_Vec2d, "SetLinearForm(Standard_Real, gp_Vec2d, Standard_Real, gp_Vec2d, gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const double aA1 = in.real();
  const gp_Vec2d aV1 = vec2d(in);
  const double aA2 = in.real();
  const gp_Vec2d aV2 = vec2d(in);
  const gp_Vec2d aV3 = vec2d(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2, aV3);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetLinearForm(Standard_Real, gp_Vec2d, Standard_Real, gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const double aA1 = in.real();
  const gp_Vec2d aV1 = vec2d(in);
  const double aA2 = in.real();
  const gp_Vec2d aV2 = vec2d(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetLinearForm(Standard_Real, gp_Vec2d, gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const double aA1 = in.real();
  const gp_Vec2d aV1 = vec2d(in);
  const gp_Vec2d aV2 = vec2d(in);
  aV.SetLinearForm(aA1, aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "SetLinearForm(gp_Vec2d, gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aV1 = vec2d(in);
  const gp_Vec2d aV2 = vec2d(in);
  aV.SetLinearForm(aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Mirror(gp_Vec2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = in.flag() ? relatedVec2d(in, aV) : vec2dOrNull(in);
  note(out, aV);
  note(out, aW);
  aV.Mirror(aW);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Mirror(gp_Vec2d)", self)
{
  gp_Vec2d aV = vec2dOrNull(in);
  note(out, aV);
  aV.Mirror(aV);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Mirrored(gp_Vec2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Vec2d aW = vec2dOrNull(in);
  note(out, aV);
  note(out, aW);
  emit(out, aV.Mirrored(aW));
}

CMP_CASE(gp_Vec2d, "Mirror(gp_Ax2d)", random)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Ax2d anA = ax2d(in);
  note(out, aV);
  note(out, anA);
  aV.Mirror(anA);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Mirrored(gp_Ax2d) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Ax2d anA = ax2d(in);
  note(out, aV);
  note(out, anA);
  emit(out, aV.Mirrored(anA));
}

CMP_CASE(gp_Vec2d, "Rotate(Standard_Real)", angles)
{
  gp_Vec2d aV = vec2d(in);
  const double anAngle = in.angle();
  note(out, aV);
  out.inputs.push_back(anAngle);
  aV.Rotate(anAngle);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Rotated(Standard_Real) const", angles)
{
  const gp_Vec2d aV = vec2d(in);
  const double anAngle = in.angle();
  note(out, aV);
  out.inputs.push_back(anAngle);
  emit(out, aV.Rotated(anAngle));
}

CMP_CASE(gp_Vec2d, "Scale(Standard_Real)", random)
{
  gp_Vec2d aV = vec2d(in);
  aV.Scale(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Scaled(Standard_Real) const", random)
{
  const gp_Vec2d aV = vec2d(in);
  emit(out, aV.Scaled(in.real()));
}

CMP_CASE(gp_Vec2d, "Transform(gp_Trsf2d)", forms)
{
  gp_Vec2d aV = vec2d(in);
  const gp_Trsf2d aT = in.flag() ? trsf2dOfCase(in) : anyTrsf2d(in);
  note(out, aV);
  note(out, aT);
  aV.Transform(aT);
  emit(out, aV);
}

CMP_CASE(gp_Vec2d, "Transformed(gp_Trsf2d) const", forms)
{
  const gp_Vec2d aV = vec2d(in);
  const gp_Trsf2d aT = trsf2dOfCase(in);
  note(out, aV);
  note(out, aT);
  emit(out, aV.Transformed(aT));
}

CMP_CASE(gp_Vec2d, "operator*(Standard_Real, gp_Vec2d)", random)
{
  const double aS = in.real();
  const gp_Vec2d aV = vec2d(in);
  emit(out, aS * aV);
}

CMP_SIDE_END
