// TKMath-lite comparison: sequences of operations on one object (family `sequence`).
//
// Each case drives a gp_Trsf, gp_Quaternion, gp_Ax3 or gp_Mat through up to kMaxSteps operations picked
// by the draws, emitting the state after every step, so that a difference that only shows after a chain
// (a form left stale, a scale carried wrongly, a drift that a later step amplifies) is caught at the step
// that made it. A step may throw; the state emitted before the throw is compared too. These cases run in
// the normal suite and, with the byte-source draws, in the fuzz target (fuzz/compare/).
#include "harness/Compare_Build.hxx"

CMP_SIDE_BEGIN

//! Steps of one sequence at most (a draw picks 1..kMaxSteps).
static const int kMaxSteps = 12;

CMP_CASE_N(gp_Trsf, "Multiply(gp_Trsf)", sequence, 1500)
{
  gp_Trsf aT = trsf(in);
  const int aSteps = 1 + in.pick(kMaxSteps);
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

CMP_CASE_N(gp_Quaternion, "Multiply(gp_Quaternion)", sequence, 1500)
{
  gp_Quaternion aQ = quat(in);
  const int aSteps = 1 + in.pick(kMaxSteps);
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

CMP_CASE_N(gp_Ax3, "Transform(gp_Trsf)", sequence, 1500)
{
  gp_Ax3 aFrame = ax3(in);
  const int aSteps = 1 + in.pick(kMaxSteps);
  for (int aStep = 0; aStep < aSteps; ++aStep)
  {
    const int anOp = in.pick(12);
    out.put(anOp);
    switch (anOp)
    {
    case 0:
      aFrame.Transform(trsf(in));
      break;
    case 1:
    {
      const gp_Ax1 anAxis = ax1(in);
      aFrame.Rotate(anAxis, in.angle());
      break;
    }
    case 2:
      aFrame.Translate(vec(in));
      break;
    case 3:
    {
      const gp_Pnt aP = pnt(in);
      aFrame.Scale(aP, in.real());
      break;
    }
    case 4:
      aFrame.Mirror(pnt(in));
      break;
    case 5:
      aFrame.Mirror(ax1(in));
      break;
    case 6:
      aFrame.Mirror(ax2(in));
      break;
    case 7:
      aFrame.SetDirection(dir(in));
      break;
    case 8:
      aFrame.SetXDirection(dir(in));
      break;
    case 9:
      aFrame.SetYDirection(dir(in));
      break;
    case 10:
      aFrame.XReverse();
      break;
    default:
      aFrame.ZReverse();
      break;
    }
    emit(out, aFrame);
  }
}

CMP_CASE_N(gp_Mat, "Multiply(gp_Mat)", sequence, 1500)
{
  gp_Mat aM = mat(in);
  const int aSteps = 1 + in.pick(kMaxSteps);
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
