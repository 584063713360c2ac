// TKMath-lite comparison cases of gp_Vec against OCCT 7.6.3: every public member, on the harness families.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

namespace
{

//! A second vector related to theV: independent, parallel, opposite, scaled, slightly turned or null,
//! so that tolerance tests and the null-magnitude checks see every branch.
CMP_BUILDER gp_Vec relatedVec(cmp::In& in, const gp_Vec& theV)
{
  switch (in.pick(7))
  {
  case 0:
    return theV.Multiplied(1.0 + in.ordinary() * 1e-12);
  case 1:
    return theV.Multiplied(-in.ordinary());
  case 2:
    return gp_Vec(0.0, 0.0, 0.0);
  case 3:
  {
    gp_Vec aBent = theV;
    aBent.SetX(theV.X() + in.ordinary() * 1e-9);
    return aBent;
  }
  default:
    return vec(in);
  }
}

//! A length tolerance: zero, ordinary, tiny, huge or special.
CMP_BUILDER double linearTol(cmp::In& in)
{
  switch (in.pick(5))
  {
  case 0:
    return 0.0;
  case 1:
    return 1e-7;
  case 2:
    return std::fabs(in.ordinary());
  default:
    return in.real();
  }
}

} // namespace

CMP_CASE(gp_Vec, "gp_Vec()", random)
{
  (void)in;
  emit(out, gp_Vec());
}

CMP_CASE(gp_Vec, "gp_Vec(gp_Dir)", random) { emit(out, gp_Vec(dir(in))); }

CMP_CASE(gp_Vec, "gp_Vec(gp_XYZ)", random) { emit(out, gp_Vec(xyz(in))); }

CMP_CASE(gp_Vec, "gp_Vec(Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  emit(out, gp_Vec(aX, aY, aZ));
}

CMP_CASE(gp_Vec, "gp_Vec(gp_Pnt, gp_Pnt)", random)
{
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, gp_Vec(aP1, aP2));
}

CMP_CASE(gp_Vec, "SetCoord(Standard_Integer, Standard_Real)", indices)
{
  gp_Vec aV = vec(in);
  const int anIndex = validIndexWhenUnchecked(in.index());
  const double aValue = in.real();
  aV.SetCoord(anIndex, aValue);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetCoord(Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  aV.SetCoord(aX, aY, aZ);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetX(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.SetX(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetY(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.SetY(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetZ(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.SetZ(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetXYZ(gp_XYZ)", random)
{
  gp_Vec aV = vec(in);
  aV.SetXYZ(xyz(in));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Coord(Standard_Integer) const", indices)
{
  const gp_Vec aV = vec(in);
  out.put(aV.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE(gp_Vec, "Coord(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  double aX = 1.0, aY = 2.0, aZ = 3.0;
  aV.Coord(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_Vec, "X() const", random) { out.put(vec(in).X()); }

CMP_CASE(gp_Vec, "Y() const", random) { out.put(vec(in).Y()); }

CMP_CASE(gp_Vec, "Z() const", random) { out.put(vec(in).Z()); }

CMP_CASE(gp_Vec, "XYZ() const", random) { emit(out, vec(in).XYZ()); }

CMP_CASE(gp_Vec, "IsEqual(gp_Vec, Standard_Real, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec anOther = relatedVec(in, aV);
  const double aLin = linearTol(in);
  const double anAng = in.angle();
  out.put(aV.IsEqual(anOther, aLin, anAng));
}

CMP_CASE(gp_Vec, "IsEqual(gp_Vec, Standard_Real, Standard_Real) const", near)
{
  gp_Vec aV(in.ordinary(), in.ordinary(), in.ordinary());
  if (in.pick(4) == 0)
  {
    aV.Multiply(1e-9);
  }
  const gp_Vec anOther = relatedVec(in, aV);
  // tolerances exactly at the length gap or at one of the lengths hit the inclusive bounds
  double aLin = 1e-7;
  switch (in.pick(4))
  {
  case 0:
    aLin = std::fabs(aV.Magnitude() - anOther.Magnitude());
    break;
  case 1:
    aLin = aV.Magnitude();
    break;
  case 2:
    aLin = anOther.Magnitude();
    break;
  default:
    break;
  }
  const double anAng = in.pick(2) == 0 ? 1e-9 : std::fabs(in.ordinary());
  out.put(aV.IsEqual(anOther, aLin, anAng));
}

CMP_CASE(gp_Vec, "IsNormal(gp_Vec, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  gp_Vec anOther = relatedVec(in, aV);
  if (in.pick(3) == 0)
  {
    anOther = aV.Crossed(vec(in));
  }
  const double aTol = in.pick(2) == 0 ? 1e-9 : in.angle();
  out.put(aV.IsNormal(anOther, aTol));
}

CMP_CASE(gp_Vec, "IsOpposite(gp_Vec, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec anOther = relatedVec(in, aV);
  const double aTol = in.pick(2) == 0 ? 1e-9 : in.angle();
  out.put(aV.IsOpposite(anOther, aTol));
}

CMP_CASE(gp_Vec, "IsParallel(gp_Vec, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec anOther = relatedVec(in, aV);
  const double aTol = in.pick(2) == 0 ? 1e-9 : in.angle();
  out.put(aV.IsParallel(anOther, aTol));
}

CMP_CASE(gp_Vec, "Angle(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  out.put(aV.Angle(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "Angle(gp_Vec) const", zero)
{
  const gp_Vec aV = in.pick(2) == 0 ? gp_Vec(0.0, 0.0, 0.0) : gp_Vec(1e-310, 0.0, -0.0);
  const gp_Vec anOther = vec(in);
  out.put(in.flag() ? aV.Angle(anOther) : anOther.Angle(aV));
}

CMP_CASE(gp_Vec, "AngleWithRef(gp_Vec, gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec anOther = relatedVec(in, aV);
  gp_Vec aRef = aV.Crossed(anOther);
  switch (in.pick(4))
  {
  case 0:
    aRef.Reverse();
    break;
  case 1:
    aRef = vec(in);
    break;
  case 2:
    aRef = relatedVec(in, aV);
    break;
  default:
    break;
  }
  out.put(aV.AngleWithRef(anOther, aRef));
}

CMP_CASE(gp_Vec, "Magnitude() const", random) { out.put(vec(in).Magnitude()); }

CMP_CASE(gp_Vec, "SquareMagnitude() const", random) { out.put(vec(in).SquareMagnitude()); }

CMP_CASE(gp_Vec, "Add(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV.Add(vec(in));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator+=(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV += vec(in);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Added(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Added(vec(in)));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator+(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV + vec(in));
}

CMP_CASE(gp_Vec, "Subtract(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV.Subtract(vec(in));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator-=(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV -= vec(in);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Subtracted(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Subtracted(vec(in)));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator-(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV - vec(in));
}

CMP_CASE(gp_Vec, "Multiply(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.Multiply(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator*=(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV *= in.real();
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Multiplied(Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Multiplied(in.real()));
}

CMP_CASE(gp_Vec, "operator*(Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV * in.real());
}

CMP_CASE(gp_Vec, "operator*(Standard_Real, gp_Vec)", random)
{
  const double aScalar = in.real();
  emit(out, aScalar * vec(in));
}

CMP_CASE(gp_Vec, "Divide(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.Divide(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator/=(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV /= in.real();
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Divided(Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Divided(in.real()));
}

CMP_CASE(gp_Vec, "operator/(Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV / in.real());
}

CMP_CASE(gp_Vec, "Cross(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV.Cross(relatedVec(in, aV));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "operator^=(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  aV ^= vec(in);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Crossed(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Crossed(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "operator^(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV ^ vec(in));
}

CMP_CASE(gp_Vec, "CrossMagnitude(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  out.put(aV.CrossMagnitude(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "CrossSquareMagnitude(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  out.put(aV.CrossSquareMagnitude(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "CrossCross(gp_Vec, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const gp_Vec aV1 = vec(in);
  const gp_Vec aV2 = relatedVec(in, aV1);
  aV.CrossCross(aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "CrossCrossed(gp_Vec, gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec aV1 = vec(in);
  const gp_Vec aV2 = relatedVec(in, aV1);
  emit(out, aV.CrossCrossed(aV1, aV2));
}

CMP_CASE(gp_Vec, "Dot(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  out.put(aV.Dot(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "operator*(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  out.put(aV * vec(in));
}

CMP_CASE(gp_Vec, "DotCross(gp_Vec, gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Vec aV1 = vec(in);
  const gp_Vec aV2 = relatedVec(in, aV1);
  out.put(aV.DotCross(aV1, aV2));
}

CMP_CASE(gp_Vec, "Normalize()", random)
{
  gp_Vec aV = in.pick(5) == 0 ? gp_Vec(0.0, -0.0, in.pick(2) == 0 ? 0.0 : 1e-300) : vec(in);
  emit(out, aV);
  aV.Normalize();
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Normalized() const", random)
{
  const gp_Vec aV = in.pick(5) == 0 ? gp_Vec(0.0, -0.0, in.pick(2) == 0 ? 0.0 : 1e-300) : vec(in);
  emit(out, aV.Normalized());
}

CMP_CASE(gp_Vec, "Reverse()", random)
{
  gp_Vec aV = vec(in);
  aV.Reverse();
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Reversed() const", random) { emit(out, vec(in).Reversed()); }

CMP_CASE(gp_Vec, "operator-() const", random) { emit(out, -vec(in)); }

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, Standard_Real, gp_Vec, Standard_Real, gp_Vec, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real();
  const gp_Vec aV1 = vec(in);
  const double aA2 = in.real();
  const gp_Vec aV2 = vec(in);
  const double aA3 = in.real();
  const gp_Vec aV3 = vec(in);
  const gp_Vec aV4 = vec(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2, aA3, aV3, aV4);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, Standard_Real, gp_Vec, Standard_Real, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real();
  const gp_Vec aV1 = vec(in);
  const double aA2 = in.real();
  const gp_Vec aV2 = vec(in);
  const double aA3 = in.real();
  const gp_Vec aV3 = vec(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2, aA3, aV3);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, Standard_Real, gp_Vec, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real();
  const gp_Vec aV1 = vec(in);
  const double aA2 = in.real();
  const gp_Vec aV2 = vec(in);
  const gp_Vec aV3 = vec(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2, aV3);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, Standard_Real, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real();
  const gp_Vec aV1 = vec(in);
  const double aA2 = in.real();
  const gp_Vec aV2 = vec(in);
  aV.SetLinearForm(aA1, aV1, aA2, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real();
  const gp_Vec aV1 = vec(in);
  const gp_Vec aV2 = vec(in);
  aV.SetLinearForm(aA1, aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "SetLinearForm(gp_Vec, gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const gp_Vec aV1 = vec(in);
  const gp_Vec aV2 = vec(in);
  aV.SetLinearForm(aV1, aV2);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirror(gp_Vec)", random)
{
  gp_Vec aV = vec(in);
  const gp_Vec aLine = relatedVec(in, aV);
  aV.Mirror(aLine);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirror(gp_Vec)", tiny)
{
  // Lines of length around Resolution(): the mirror is skipped at and below it.
  gp_Vec aV = vec(in);
  static const double kLengths[] = {0.0, 2.2250738585072014e-308, 2.2250738585072019e-308, 1e-310, 1e-300, 1.0};
  const double aLength = kLengths[in.pick(6)];
  gp_Vec aLine(aLength, 0.0, 0.0);
  if (in.flag())
  {
    aLine = gp_Vec(0.0, -aLength, aLength);
  }
  aV.Mirror(aLine);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirror(gp_Vec)", self)
{
  // The line is the vector itself (aliasing).
  gp_Vec aV = vec(in);
  aV.Mirror(aV);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Cross(gp_Vec)", self)
{
  gp_Vec aV = vec(in);
  aV.Cross(aV);
  emit(out, aV);
  gp_Vec aW = vec(in);
  aW.CrossCross(aW, in.flag() ? aW : vec(in));
  emit(out, aW);
}

CMP_CASE(gp_Vec, "SetLinearForm(Standard_Real, gp_Vec, Standard_Real, gp_Vec, Standard_Real, gp_Vec, gp_Vec)", self)
{
  gp_Vec aV = vec(in);
  const double aA1 = in.real(), aA2 = in.real(), aA3 = in.real();
  const gp_Vec anOther = vec(in);
  aV.SetLinearForm(aA1, anOther, aA2, aV, aA3, anOther, aV);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirrored(gp_Vec) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Mirrored(relatedVec(in, aV)));
}

CMP_CASE(gp_Vec, "Mirror(gp_Ax1)", random)
{
  gp_Vec aV = vec(in);
  aV.Mirror(ax1(in));
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirrored(gp_Ax1) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Mirrored(ax1(in)));
}

CMP_CASE(gp_Vec, "Mirror(gp_Ax2)", random)
{
  gp_Vec aV = vec(in);
  const gp_Ax2 aPlane = ax2(in);
  if (in.pick(4) == 0)
  {
    // Along the normal: the cross product vanishes and the vector is reversed.
    aV = gp_Vec(aPlane.Direction()).Multiplied(in.real());
  }
  aV.Mirror(aPlane);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Mirrored(gp_Ax2) const", random)
{
  gp_Vec aV = vec(in);
  const gp_Ax2 aPlane = ax2(in);
  if (in.pick(4) == 0)
  {
    aV = gp_Vec(aPlane.Direction()).Multiplied(in.real());
  }
  emit(out, aV.Mirrored(aPlane));
}

CMP_CASE(gp_Vec, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  const gp_Ax1 anAxis = ax1(in);
  aV.Rotate(anAxis, in.angle());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aV.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Vec, "Scale(Standard_Real)", random)
{
  gp_Vec aV = vec(in);
  aV.Scale(in.real());
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Scaled(Standard_Real) const", random)
{
  const gp_Vec aV = vec(in);
  emit(out, aV.Scaled(in.real()));
}

CMP_CASE(gp_Vec, "Transform(gp_Trsf)", random)
{
  gp_Vec aV = vec(in);
  const gp_Trsf aT = trsf(in);
  out.put(static_cast<int>(aT.Form()));
  aV.Transform(aT);
  emit(out, aV);
}

CMP_CASE(gp_Vec, "Transformed(gp_Trsf) const", random)
{
  const gp_Vec aV = vec(in);
  const gp_Trsf aT = trsf(in);
  emit(out, aV.Transformed(aT));
}

CMP_CASE(gp_Vec, "DumpJson(Standard_OStream, Standard_Integer) const", random) { dumpEverywhere(in, out, vec(in), 2); }

CMP_SIDE_END
