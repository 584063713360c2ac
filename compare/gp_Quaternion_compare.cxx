// TKMath-lite comparison: gp_Quaternion against OCCT 7.6.3, bit for bit and exception class.
#include "harness/Compare_Build.hxx"

#include <gp_EulerSequence.hxx>
#include <gp_Mat.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

namespace
{

//! Four raw draws, not normalized: every family of in.real(), including inf and NaN.
CMP_BUILDER gp_Quaternion rawQuat(cmp::In& in)
{
  const double aX = in.real();
  const double aY = in.real();
  const double aZ = in.real();
  const double aW = in.real();
  return gp_Quaternion(aX, aY, aZ, aW);
}

//! Either a builder quaternion (unit, zero, identity, axis-angle) or a raw one.
CMP_BUILDER gp_Quaternion anyQuat(cmp::In& in) { return in.flag() ? quat(in) : rawQuat(in); }

//! A vector and one opposite or parallel to it (scaled, sometimes nudged), to reach the
//! half-turn branches of SetRotation.
CMP_BUILDER void opposedPair(cmp::In& in, gp_Vec& theFrom, gp_Vec& theTo)
{
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  in.unit(aX, aY, aZ);
  theFrom = gp_Vec(aX, aY, aZ) * (in.flag() ? 1.0 : in.real());
  const double aK = (in.pick(4) == 0 ? 1.0 : -1.0) * (in.flag() ? 1.0 : 1.0 + 9.0 * in.unitInterval());
  theTo = theFrom * aK;
  switch (in.pick(4))
  {
  case 0:
    theTo.SetX(theTo.X() + 1e-17);
    break;
  case 1:
    theTo.SetZ(std::nextafter(theTo.Z(), 10.0));
    break;
  default:
    break;
  }
}

//! A middle Euler angle at or beside a gimbal lock: +-pi/2 for three-axis orders, 0 and pi for
//! proper ones, then a hair or a few ulps away.
CMP_BUILDER double lockAngle(cmp::In& in)
{
  static const double kLocks[] = {M_PI_2, -M_PI_2, 0.0, M_PI, -M_PI, -0.0};
  double aBeta = kLocks[in.pick(6)];
  switch (in.pick(6))
  {
  case 0:
    aBeta = std::nextafter(aBeta, 10.0);
    break;
  case 1:
    aBeta = std::nextafter(aBeta, -10.0);
    break;
  case 2:
    aBeta += (in.flag() ? 1.0 : -1.0) * 1e-15;
    break;
  case 3:
    aBeta += (in.flag() ? 1.0 : -1.0) * 1e-8;
    break;
  default:
    break;
  }
  return aBeta;
}

//! Runs GetEulerAngles and emits the three outputs, also when it throws part-way.
void emitEuler(cmp::Out& out, const gp_Quaternion& theQ, const gp_EulerSequence theSeq)
{
  double anA = 111.0, aB = 222.0, aC = 333.0;
  try
  {
    theQ.GetEulerAngles(theSeq, anA, aB, aC);
  }
  catch (const Standard_Failure&)
  {
    out.put(anA);
    out.put(aB);
    out.put(aC);
    throw;
  }
  out.put(anA);
  out.put(aB);
  out.put(aC);
}

} // namespace

CMP_CASE(gp_Quaternion, "gp_Quaternion()", random)
{
  (void)in;
  emit(out, gp_Quaternion());
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(Standard_Real, Standard_Real, Standard_Real, Standard_Real)", random)
{
  emit(out, rawQuat(in));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Vec, gp_Vec)", random)
{
  const gp_Vec aFrom = vec(in);
  const gp_Vec aTo = vec(in);
  emit(out, gp_Quaternion(aFrom, aTo));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Vec, gp_Vec)", opposite)
{
  gp_Vec aFrom, aTo;
  opposedPair(in, aFrom, aTo);
  emit(out, gp_Quaternion(aFrom, aTo));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Vec, gp_Vec, gp_Vec)", random)
{
  const gp_Vec aFrom = vec(in);
  const gp_Vec aTo = vec(in);
  const gp_Vec aHelp = vec(in);
  emit(out, gp_Quaternion(aFrom, aTo, aHelp));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Vec, gp_Vec, gp_Vec)", opposite)
{
  gp_Vec aFrom, aTo;
  opposedPair(in, aFrom, aTo);
  const gp_Vec aHelp = vec(in);
  emit(out, gp_Quaternion(aFrom, aTo, aHelp));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Vec, Standard_Real)", random)
{
  const gp_Vec anAxis = vec(in);
  const double anAngle = in.angle();
  emit(out, gp_Quaternion(anAxis, anAngle));
}

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Mat)", rotmat) { emit(out, gp_Quaternion(rotmat(in))); }

CMP_CASE(gp_Quaternion, "gp_Quaternion(gp_Mat)", general) { emit(out, gp_Quaternion(mat(in))); }

CMP_CASE(gp_Quaternion, "IsEqual(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  out.put(aP.IsEqual(aQ));
  out.put(aP.IsEqual(aP));
}

CMP_CASE(gp_Quaternion, "IsEqual(gp_Quaternion) const", near)
{
  // Components a resolution or a denormal apart: the <= gp::Resolution() boundary.
  const gp_Quaternion aP = anyQuat(in);
  static const double kNudges[] = {
      0.0, DBL_MIN, -DBL_MIN, 2 * DBL_MIN, 4.9e-324, -4.9e-324, DBL_MIN * (1 + DBL_EPSILON)};
  const double aN[4] = {kNudges[in.pick(7)], kNudges[in.pick(7)], kNudges[in.pick(7)], kNudges[in.pick(7)]};
  const gp_Quaternion aQ(aP.X() + aN[0], aP.Y() + aN[1], aP.Z() + aN[2], aP.W() + aN[3]);
  out.put(aP.IsEqual(aQ));
  out.put(aQ.IsEqual(aP));
}

CMP_CASE(gp_Quaternion, "SetRotation(gp_Vec, gp_Vec)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  const gp_Vec aFrom = vec(in);
  const gp_Vec aTo = vec(in);
  aQ.SetRotation(aFrom, aTo);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetRotation(gp_Vec, gp_Vec)", opposite)
{
  gp_Quaternion aQ;
  gp_Vec aFrom, aTo;
  opposedPair(in, aFrom, aTo);
  aQ.SetRotation(aFrom, aTo);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetRotation(gp_Vec, gp_Vec, gp_Vec)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  const gp_Vec aFrom = vec(in);
  const gp_Vec aTo = vec(in);
  const gp_Vec aHelp = vec(in);
  aQ.SetRotation(aFrom, aTo, aHelp);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetRotation(gp_Vec, gp_Vec, gp_Vec)", opposite)
{
  gp_Quaternion aQ;
  gp_Vec aFrom, aTo;
  opposedPair(in, aFrom, aTo);
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  in.unit(aX, aY, aZ);
  aQ.SetRotation(aFrom, aTo, gp_Vec(aX, aY, aZ));
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetVectorAndAngle(gp_Vec, Standard_Real)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  const gp_Vec anAxis = vec(in);
  const double anAngle = in.angle();
  aQ.SetVectorAndAngle(anAxis, anAngle);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetVectorAndAngle(gp_Vec, Standard_Real)", unit)
{
  gp_Quaternion aQ;
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  in.unit(aX, aY, aZ);
  const double anAngle = in.angle();
  aQ.SetVectorAndAngle(gp_Vec(aX, aY, aZ), anAngle);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "GetVectorAndAngle(gp_Vec, Standard_Real) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  gp_Vec anAxis(7.0, 8.0, 9.0);
  double anAngle = 10.0;
  aQ.GetVectorAndAngle(anAxis, anAngle);
  emit(out, anAxis);
  out.put(anAngle);
}

CMP_CASE(gp_Quaternion, "SetMatrix(gp_Mat)", rotmat)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.SetMatrix(rotmat(in));
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetMatrix(gp_Mat)", general)
{
  gp_Quaternion aQ;
  aQ.SetMatrix(mat(in));
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "GetMatrix() const", random) { emit(out, anyQuat(in).GetMatrix()); }

CMP_CASE(gp_Quaternion, "SetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  const gp_EulerSequence aSeq = seq(in);
  const double anA = in.angle();
  const double aB = in.angle();
  const double aC = in.angle();
  aQ.SetEulerAngles(aSeq, anA, aB, aC);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "SetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real)", gimbal)
{
  gp_Quaternion aQ;
  const gp_EulerSequence aSeq = seq(in);
  const double anA = in.angle();
  const double aB = lockAngle(in);
  const double aC = in.angle();
  aQ.SetEulerAngles(aSeq, anA, aB, aC);
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "GetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  emitEuler(out, aQ, seq(in));
}

CMP_CASE(gp_Quaternion, "GetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real) const", rotmat)
{
  const gp_Quaternion aQ(rotmat(in));
  emitEuler(out, aQ, seq(in));
}

CMP_CASE_N(gp_Quaternion, "GetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real) const", gimbal,
           6000)
{
  // Built at (or a hair beside) a lock in one order, read back in the same order or another one.
  const gp_EulerSequence aSeq = seq(in);
  const double anA = in.angle();
  const double aB = lockAngle(in);
  const double aC = in.angle();
  gp_Quaternion aQ;
  aQ.SetEulerAngles(aSeq, anA, aB, aC);
  if (in.pick(3) == 0)
  {
    aQ.Scale(in.real());
  }
  emitEuler(out, aQ, in.pick(4) == 0 ? seq(in) : aSeq);
}

CMP_CASE_N(gp_Quaternion, "GetEulerAngles(gp_EulerSequence, Standard_Real, Standard_Real, Standard_Real) const", zero,
           200)
{
  emitEuler(out, gp_Quaternion(0.0, 0.0, 0.0, 0.0), seq(in));
}

CMP_CASE(gp_Quaternion, "Set(Standard_Real, Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  const gp_Quaternion aSrc = rawQuat(in);
  aQ.Set(aSrc.X(), aSrc.Y(), aSrc.Z(), aSrc.W());
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Set(gp_Quaternion)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.Set(anyQuat(in));
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "X() const", random) { out.put(anyQuat(in).X()); }
CMP_CASE(gp_Quaternion, "Y() const", random) { out.put(anyQuat(in).Y()); }
CMP_CASE(gp_Quaternion, "Z() const", random) { out.put(anyQuat(in).Z()); }
CMP_CASE(gp_Quaternion, "W() const", random) { out.put(anyQuat(in).W()); }

CMP_CASE(gp_Quaternion, "SetIdent()", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.SetIdent();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Reverse()", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.Reverse();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Reversed() const", random) { emit(out, anyQuat(in).Reversed()); }

CMP_CASE(gp_Quaternion, "Invert()", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.Invert();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Inverted() const", random) { emit(out, anyQuat(in).Inverted()); }
CMP_CASE(gp_Quaternion, "SquareNorm() const", random) { out.put(anyQuat(in).SquareNorm()); }
CMP_CASE(gp_Quaternion, "Norm() const", random) { out.put(anyQuat(in).Norm()); }

CMP_CASE(gp_Quaternion, "Scale(Standard_Real)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.Scale(in.real());
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "operator*=(Standard_Real)", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ *= in.real();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Scaled(Standard_Real) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aQ.Scaled(in.real()));
}

CMP_CASE(gp_Quaternion, "operator*(Standard_Real) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aQ * in.real());
}

CMP_CASE(gp_Quaternion, "StabilizeLength()", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.StabilizeLength();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Normalize()", random)
{
  gp_Quaternion aQ = anyQuat(in);
  aQ.Normalize();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Normalize()", tiny)
{
  // Norms around gp::Resolution(), where the length is stabilized first.
  static const double kTiny[] = {0.0, -0.0, DBL_MIN, DBL_MIN / 3, 4.9e-324, 1e-160, 1e-154, 3e-308};
  gp_Quaternion aQ(kTiny[in.pick(8)] * (in.flag() ? 1 : -1), kTiny[in.pick(8)], kTiny[in.pick(8)],
                   kTiny[in.pick(8)] * (in.flag() ? 1 : -1));
  aQ.Normalize();
  emit(out, aQ);
}

CMP_CASE(gp_Quaternion, "Normalized() const", random) { emit(out, anyQuat(in).Normalized()); }
CMP_CASE(gp_Quaternion, "Negated() const", random) { emit(out, anyQuat(in).Negated()); }
CMP_CASE(gp_Quaternion, "operator-() const", random) { emit(out, -anyQuat(in)); }

CMP_CASE(gp_Quaternion, "Added(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP.Added(aQ));
}

CMP_CASE(gp_Quaternion, "operator+(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP + aQ);
}

CMP_CASE(gp_Quaternion, "Subtracted(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP.Subtracted(aQ));
}

CMP_CASE(gp_Quaternion, "operator-(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP - aQ);
}

CMP_CASE(gp_Quaternion, "Multiplied(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP.Multiplied(aQ));
}

CMP_CASE(gp_Quaternion, "operator*(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aP * aQ);
}

CMP_CASE(gp_Quaternion, "Add(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP.Add(anyQuat(in));
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "operator+=(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP += anyQuat(in);
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "Subtract(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP.Subtract(anyQuat(in));
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "operator-=(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP -= anyQuat(in);
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "Multiply(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP.Multiply(anyQuat(in));
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "Multiply(gp_Quaternion)", self)
{
  // The operand aliases the target.
  gp_Quaternion aP = anyQuat(in);
  aP.Multiply(aP);
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "operator*=(gp_Quaternion)", random)
{
  gp_Quaternion aP = anyQuat(in);
  aP *= anyQuat(in);
  emit(out, aP);
}

CMP_CASE(gp_Quaternion, "Dot(gp_Quaternion) const", random)
{
  const gp_Quaternion aP = anyQuat(in);
  const gp_Quaternion aQ = anyQuat(in);
  out.put(aP.Dot(aQ));
}

CMP_CASE(gp_Quaternion, "GetRotationAngle() const", random) { out.put(anyQuat(in).GetRotationAngle()); }

CMP_CASE_N(gp_Quaternion, "GetRotationAngle() const", zero, 50)
{
  // The zero quaternion (either sign of zero): the checked ATan2 throws Standard_NullValue.
  const double aW = in.flag() ? 0.0 : -0.0;
  out.put(gp_Quaternion(in.flag() ? 0.0 : -0.0, 0.0, -0.0, aW).GetRotationAngle());
}

CMP_CASE(gp_Quaternion, "Multiply(gp_Vec) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aQ.Multiply(vec(in)));
}

CMP_CASE(gp_Quaternion, "operator*(gp_Vec) const", random)
{
  const gp_Quaternion aQ = anyQuat(in);
  emit(out, aQ * vec(in));
}

// Family `sequence`: a gp_Quaternion through up to cmp::kMaxSequenceSteps products, normalisations and conversions
// (matrix, Euler angles, axis and angle) picked by the draws, the state emitted after every step, so that a difference
// that only shows after a chain (a form left stale, a scale carried wrongly, a drift a later step amplifies) is caught
// at the step that made it.
CMP_CASE_N(gp_Quaternion, "Multiply(gp_Quaternion)", sequence, 1500)
{
  gp_Quaternion aQ = quat(in);
  const int aSteps = 1 + in.pick(cmp::kMaxSequenceSteps);
  for (int aStep = 0; aStep < aSteps; ++aStep)
  {
    const int anOp = in.pick(14);
    out.put(anOp);
    switch (anOp)
    {
    case 0:
      aQ.Multiply(quat(in));
      break;
    case 1:
      aQ = quat(in) * aQ;
      break;
    case 2:
      aQ.Normalize();
      break;
    case 3:
      aQ.StabilizeLength();
      break;
    case 4:
      aQ.Invert();
      break;
    case 5:
      aQ.Reverse();
      break;
    case 6:
      aQ.Scale(in.real());
      break;
    case 7:
      aQ.Add(quat(in));
      break;
    case 8:
      aQ.Subtract(quat(in));
      break;
    case 9:
    {
      const gp_Mat aM = aQ.GetMatrix();
      emit(out, aM);
      aQ.SetMatrix(aM);
      break;
    }
    case 10:
    {
      const gp_EulerSequence anOrder = seq(in);
      double anA = 0.0, aB = 0.0, aC = 0.0;
      aQ.GetEulerAngles(anOrder, anA, aB, aC);
      out.put(anA);
      out.put(aB);
      out.put(aC);
      aQ.SetEulerAngles(anOrder, anA, aB, aC);
      break;
    }
    case 11:
    {
      gp_Vec anAxis;
      double anAngle = 0.0;
      aQ.GetVectorAndAngle(anAxis, anAngle);
      emit(out, anAxis);
      out.put(anAngle);
      aQ.SetVectorAndAngle(anAxis, anAngle);
      break;
    }
    case 12:
      emit(out, aQ.Multiply(vec(in)));
      break;
    default:
    {
      out.put(aQ.GetRotationAngle());
      out.put(aQ.Dot(quat(in)));
      break;
    }
    }
    emit(out, aQ);
  }
}

CMP_SIDE_END
