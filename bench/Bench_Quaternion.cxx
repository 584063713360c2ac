// TKMath-lite benchmarks: gp_Quaternion and its interpolators: the out-of-line members, the Euler angles of all 26
// sequences both ways, and the interpolators (header-inline, calling out-of-line members).
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp_EulerSequence.hxx>
#include <gp_Quaternion.hxx>
#include <gp_QuaternionNLerp.hxx>
#include <gp_QuaternionSLerp.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

// ---------------------------------------------------------------- gp_Quaternion, out of line
BENCH(Quat_SetMatrix, "gp_Quaternion::SetMatrix")
{
  gp_Quaternion aQ;
  aQ.SetMatrix(in.rot[i]);
  keep(aQ);
}
BENCH(Quat_GetMatrix, "gp_Quaternion::GetMatrix")
{
  gp_Mat aM = in.quat[i].GetMatrix();
  keep(aM);
}
BENCH(Quat_SetRotation2, "gp_Quaternion::SetRotation(gp_Vec,gp_Vec)")
{
  gp_Quaternion aQ;
  aQ.SetRotation(in.vec[i], in.vec2[i]);
  keep(aQ);
}
BENCH(Quat_SetRotation3, "gp_Quaternion::SetRotation(gp_Vec,gp_Vec,gp_Vec)")
{
  gp_Quaternion aQ;
  aQ.SetRotation(in.vec[i], in.vec2[i], in.vec3[i]);
  keep(aQ);
}
BENCH(Quat_SetVectorAndAngle, "gp_Quaternion::SetVectorAndAngle")
{
  gp_Quaternion aQ;
  aQ.SetVectorAndAngle(in.vec[i], in.angle[i]);
  keep(aQ);
}
BENCH(Quat_GetVectorAndAngle, "gp_Quaternion::GetVectorAndAngle")
{
  gp_Vec anAxis;
  double anAngle = 0.0;
  in.quat[i].GetVectorAndAngle(anAxis, anAngle);
  keep(anAxis);
  keep(anAngle);
}
BENCH(Quat_GetRotationAngle, "gp_Quaternion::GetRotationAngle")
{
  double anAngle = in.quat[i].GetRotationAngle();
  keep(anAngle);
}
BENCH(Quat_MultiplyVec, "gp_Quaternion::Multiply(gp_Vec)")
{
  gp_Vec aV = in.quat[i].Multiply(in.vec[i]);
  keep(aV);
}
BENCH(Quat_Normalize, "gp_Quaternion::Normalize")
{
  gp_Quaternion aQ = in.rawQuat[i];
  aQ.Normalize();
  keep(aQ);
}
BENCH(Quat_StabilizeLength, "gp_Quaternion::StabilizeLength")
{
  gp_Quaternion aQ = in.rawQuat[i];
  aQ.StabilizeLength();
  keep(aQ);
}
BENCH(Quat_IsEqual, "gp_Quaternion::IsEqual")
{
  bool anEqual = in.quat[i].IsEqual(in.quat2[i]);
  keep(anEqual);
}

// Euler angles: all 26 sequences, both directions.
#define BENCH_EULER(Seq)                                                                                               \
  BENCH(Quat_SetEuler_##Seq, "gp_Quaternion::SetEulerAngles(" #Seq ")")                                                \
  {                                                                                                                    \
    gp_Quaternion aQ;                                                                                                  \
    aQ.SetEulerAngles(gp_##Seq, in.angle[i], in.angle2[i], in.angle3[i]);                                              \
    keep(aQ);                                                                                                          \
  }                                                                                                                    \
  BENCH(Quat_GetEuler_##Seq, "gp_Quaternion::GetEulerAngles(" #Seq ")")                                                \
  {                                                                                                                    \
    double anA = 0.0, aB = 0.0, aC = 0.0;                                                                              \
    in.quat[i].GetEulerAngles(gp_##Seq, anA, aB, aC);                                                                  \
    keep(anA);                                                                                                         \
    keep(aB);                                                                                                          \
    keep(aC);                                                                                                          \
  }
BENCH_EULER(EulerAngles)
BENCH_EULER(YawPitchRoll)
BENCH_EULER(Extrinsic_XYZ)
BENCH_EULER(Extrinsic_XZY)
BENCH_EULER(Extrinsic_YZX)
BENCH_EULER(Extrinsic_YXZ)
BENCH_EULER(Extrinsic_ZXY)
BENCH_EULER(Extrinsic_ZYX)
BENCH_EULER(Intrinsic_XYZ)
BENCH_EULER(Intrinsic_XZY)
BENCH_EULER(Intrinsic_YZX)
BENCH_EULER(Intrinsic_YXZ)
BENCH_EULER(Intrinsic_ZXY)
BENCH_EULER(Intrinsic_ZYX)
BENCH_EULER(Extrinsic_XYX)
BENCH_EULER(Extrinsic_XZX)
BENCH_EULER(Extrinsic_YZY)
BENCH_EULER(Extrinsic_YXY)
BENCH_EULER(Extrinsic_ZYZ)
BENCH_EULER(Extrinsic_ZXZ)
BENCH_EULER(Intrinsic_XYX)
BENCH_EULER(Intrinsic_XZX)
BENCH_EULER(Intrinsic_YZY)
BENCH_EULER(Intrinsic_YXY)
BENCH_EULER(Intrinsic_ZXZ)
BENCH_EULER(Intrinsic_ZYZ)

// ---------------------------------------------------------------- interpolation (header-inline, calls out of line)
BENCH(SLerp_Interpolate, "gp_QuaternionSLerp::Interpolate(static)")
{
  gp_Quaternion aQ = gp_QuaternionSLerp::Interpolate(in.quat[i], in.quat2[i], in.param[i]);
  keep(aQ);
}
BENCH(SLerp_InitInterpolate, "gp_QuaternionSLerp::Init+Interpolate")
{
  gp_QuaternionSLerp aLerp(in.quat[i], in.quat2[i]);
  gp_Quaternion aQ;
  aLerp.Interpolate(in.param[i], aQ);
  keep(aQ);
}
BENCH(NLerp_Interpolate, "gp_QuaternionNLerp::Interpolate(static)")
{
  gp_Quaternion aQ = gp_QuaternionNLerp::Interpolate(in.quat[i], in.quat2[i], in.param[i]);
  keep(aQ);
}

BENCH_NAMESPACE_END
