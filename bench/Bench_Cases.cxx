// TKMath-lite benchmarks: every benchmarked member, written once.
//
// This file is compiled twice, like the comparison cases: with BENCH_SIDE_OCCT against OCCT's headers
// (the calls go to the real TKMath) and with BENCH_SIDE_CLONE against inc/, the clone living in
// namespace TKMATHLITE_NAMESPACE. Each compilation defines its symbols in a namespace of its own
// (occt_side, clone_side), so the two never collide. Both build their inputs from the same doubles
// (Bench_Inputs.hxx) and time the same loop around the same call.
//
// Each side is compiled once more per group of cases (see BENCH below): with BENCH_GROUP_CORE into
// tkml_bench, with BENCH_GROUP_COVERAGE into tkml_bench_coverage. The clone is linked with link-time
// optimisation, and GCC's inliner weighs every call site of a member in the whole binary: with the
// coverage cases next to them, the core cases' loops lost inlined calls (gp_Pnt::Transform,
// gp_Dir::Angle), so their counts depended on what else the binary held. Apart, the core executable
// holds what it held before the coverage cases existed, and the coverage cases cannot move its numbers.

#include <benchmark/benchmark.h>

#include <Standard_SStream.hxx>
#include <gp.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_EulerSequence.hxx>
#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_QuaternionNLerp.hxx>
#include <gp_QuaternionSLerp.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

#include <string>

#include "Bench_Inputs.hxx"
#include "Bench_Registry.hxx"

#if defined(BENCH_SIDE_OCCT) == defined(BENCH_SIDE_CLONE)
#error "compile Bench_Cases.cxx with exactly one of BENCH_SIDE_OCCT and BENCH_SIDE_CLONE"
#endif
#if defined(BENCH_GROUP_CORE) == defined(BENCH_GROUP_COVERAGE)
#error "compile Bench_Cases.cxx with exactly one of BENCH_GROUP_CORE and BENCH_GROUP_COVERAGE"
#endif

#if defined(BENCH_SIDE_OCCT)
#define BENCH_SIDE bench::SideOcct
namespace occt_side
{
#else
#define BENCH_SIDE bench::SideClone
namespace clone_side
{
using namespace ::TKMATHLITE_NAMESPACE;
#endif

using bench::kInputCount;
using bench::kInputMask;

//! This side's objects, built once from the shared raw numbers.
struct Data
{
  gp_Quaternion quat[kInputCount];
  gp_Quaternion quat2[kInputCount];
  gp_Quaternion rawQuat[kInputCount]; //!< not unit length (scaled by 0.5 .. 2)
  gp_Mat rot[kInputCount];
  gp_Mat mat[kInputCount];
  gp_XYZ xyz[kInputCount];
  gp_Vec vec[kInputCount];
  gp_Vec vec2[kInputCount];
  gp_Vec vec3[kInputCount];
  gp_Dir dir[kInputCount];
  gp_Dir dir2[kInputCount];
  gp_Pnt pnt[kInputCount];
  gp_Pnt pnt2[kInputCount];
  gp_Ax1 ax1[kInputCount];
  gp_Ax2 ax2[kInputCount];
  gp_Ax3 ax3[kInputCount];
  gp_Ax3 ax3b[kInputCount];
  gp_Trsf trsf[kInputCount]; //!< every fourth one of each form: rotation, compound, scale, compound with scale
  gp_Trsf trsf2[kInputCount];
  double angle[kInputCount];
  double angle2[kInputCount];
  double angle3[kInputCount];
  double param[kInputCount];
  double scale[kInputCount];
  int power[kInputCount];
#if defined(BENCH_GROUP_COVERAGE)
  // The coverage cases' own inputs, in their executable only: the core one builds what it always built.
  int index[kInputCount];                //!< 1, 2, 3, 1, ...
  gp_XYZ xyzNear[kInputCount];           //!< xyz moved by 0, 1e-13, 3e-8, 3e-7: IsEqual at 1e-7 true for three of four
  gp_Vec vecNear[kInputCount];           //!< the same against vec3: IsEqual at 1e-7, 1e-12 rad true for two of four
  gp_Ax1 ax1Near[kInputCount];           //!< coaxial with ax1 (at 1e-12 rad, 1e-7) for two of four
  gp_Trsf driftTrsf[kInputCount];        //!< composed rotations: their matrix is orthogonal up to rounding only
  double trsfValues[kInputCount][12];    //!< trsf's Value(1..3, 1..4), row by row
  Standard_SStream ax1Json[kInputCount]; //!< what DumpJson writes of ax1, and so on
  Standard_SStream ax2Json[kInputCount];
  Standard_SStream ax3Json[kInputCount];
  Standard_SStream dirJson[kInputCount];
  Standard_SStream pntJson[kInputCount];
  Standard_SStream trsfJson[kInputCount];
  Standard_SStream xyzJson[kInputCount];
#endif
};

static gp_Trsf mixedTrsf(const bench::RawInputs& theRaw, const std::size_t theI, const std::size_t theJ)
{
  const double* aQ = theRaw.quat[theJ];
  const double* aV = theRaw.vec[theJ];
  const double* aU = theRaw.unit[theJ];
  const double* aU2 = theRaw.unit2[theJ];
  const gp_Pnt aP(theRaw.vec2[theJ][0], theRaw.vec2[theJ][1], theRaw.vec2[theJ][2]);
  gp_Trsf aT;
  switch (theI % 4)
  {
  case 0:
    aT.SetRotation(gp_Ax1(aP, gp_Dir(aU[0], aU[1], aU[2])), theRaw.angle[theJ]);
    break;
  case 1:
    aT.SetTransformation(gp_Quaternion(aQ[0], aQ[1], aQ[2], aQ[3]), gp_Vec(aV[0], aV[1], aV[2]));
    break;
  case 2:
    aT.SetScale(aP, theRaw.scale[theJ]);
    break;
  default:
    aT.SetTransformation(gp_Ax3(aP, gp_Dir(aU[0], aU[1], aU[2]), gp_Dir(aU2[0], aU2[1], aU2[2])));
    aT.SetScaleFactor(theRaw.scale[theJ]);
    break;
  }
  return aT;
}

static const Data& data()
{
  static const Data* const aData = []()
  {
    const bench::RawInputs& aRaw = bench::rawInputs();
    Data* aD = new Data();
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      const std::size_t k = (i + 2) & kInputMask;
      const double* aQ = aRaw.quat[i];
      const double* aQ2 = aRaw.quat2[i];
      aD->quat[i] = gp_Quaternion(aQ[0], aQ[1], aQ[2], aQ[3]);
      aD->quat2[i] = gp_Quaternion(aQ2[0], aQ2[1], aQ2[2], aQ2[3]);
      const double aS = aRaw.scale[i];
      aD->rawQuat[i] = gp_Quaternion(aQ[0] * aS, aQ[1] * aS, aQ[2] * aS, aQ[3] * aS);
      const double* aR = aRaw.rot[i];
      aD->rot[i] = gp_Mat(aR[0], aR[1], aR[2], aR[3], aR[4], aR[5], aR[6], aR[7], aR[8]);
      const double* aM = aRaw.mat[i];
      aD->mat[i] = gp_Mat(aM[0], aM[1], aM[2], aM[3], aM[4], aM[5], aM[6], aM[7], aM[8]);
      aD->xyz[i] = gp_XYZ(aRaw.vec3[i][0], aRaw.vec3[i][1], aRaw.vec3[i][2]);
      aD->vec[i] = gp_Vec(aRaw.vec[i][0], aRaw.vec[i][1], aRaw.vec[i][2]);
      aD->vec2[i] = gp_Vec(aRaw.vec2[i][0], aRaw.vec2[i][1], aRaw.vec2[i][2]);
      aD->vec3[i] = gp_Vec(aRaw.vec3[i][0], aRaw.vec3[i][1], aRaw.vec3[i][2]);
      aD->dir[i] = gp_Dir(aRaw.unit[i][0], aRaw.unit[i][1], aRaw.unit[i][2]);
      aD->dir2[i] = gp_Dir(aRaw.unit2[i][0], aRaw.unit2[i][1], aRaw.unit2[i][2]);
      aD->pnt[i] = gp_Pnt(aRaw.vec[i][0], aRaw.vec[i][1], aRaw.vec[i][2]);
      aD->pnt2[i] = gp_Pnt(aRaw.vec2[i][0], aRaw.vec2[i][1], aRaw.vec2[i][2]);
      aD->ax1[i] = gp_Ax1(aD->pnt2[i], aD->dir[i]);
      aD->ax2[i] = gp_Ax2(aD->pnt2[i], aD->dir[i], aD->dir2[i]);
      aD->ax3[i] = gp_Ax3(aD->pnt[i], aD->dir2[i], aD->dir[i]);
      aD->ax3b[i] = gp_Ax3(aD->pnt2[i], aD->dir[i], aD->dir2[i]);
      aD->trsf[i] = mixedTrsf(aRaw, i, i);
      aD->trsf2[i] = mixedTrsf(aRaw, i + 1, j);
      aD->angle[i] = aRaw.angle[i];
      aD->angle2[i] = 0.5 * aRaw.angle[j];
      aD->angle3[i] = aRaw.angle[k];
      aD->param[i] = aRaw.param[i];
      aD->scale[i] = aRaw.scale[i];
      aD->power[i] = aRaw.power[i];
#if defined(BENCH_GROUP_COVERAGE)
      aD->index[i] = aRaw.index[i];
      aD->xyzNear[i] = gp_XYZ(aRaw.near[i][0], aRaw.near[i][1], aRaw.near[i][2]);
      aD->vecNear[i] = gp_Vec(aRaw.near[i][0], aRaw.near[i][1], aRaw.near[i][2]);
      aD->ax1Near[i] = gp_Ax1(gp_Pnt(aRaw.coaxLoc[i][0], aRaw.coaxLoc[i][1], aRaw.coaxLoc[i][2]),
                              gp_Dir(aRaw.coaxDir[i][0], aRaw.coaxDir[i][1], aRaw.coaxDir[i][2]));
      // SetValues orthogonalizes the matrix it is given, so a slightly non-orthogonal one can only come
      // from rounding, as in a caller accumulating rotations.
      gp_Trsf aDrift;
      aDrift.SetRotation(aD->quat[i]);
      for (std::size_t aStep = 1; aStep <= 8; ++aStep)
      {
        const double* aTurnQ = aRaw.quat2[(i + aStep) & kInputMask];
        gp_Trsf aTurn;
        aTurn.SetRotation(gp_Quaternion(aTurnQ[0], aTurnQ[1], aTurnQ[2], aTurnQ[3]));
        aDrift.Multiply(aTurn);
      }
      aD->driftTrsf[i] = aDrift;
      for (int aRow = 1; aRow <= 3; ++aRow)
      {
        for (int aCol = 1; aCol <= 4; ++aCol)
          aD->trsfValues[i][(aRow - 1) * 4 + aCol - 1] = aD->trsf[i].Value(aRow, aCol);
      }
      aD->ax1[i].DumpJson(aD->ax1Json[i]);
      aD->ax2[i].DumpJson(aD->ax2Json[i]);
      aD->ax3[i].DumpJson(aD->ax3Json[i]);
      aD->dir[i].DumpJson(aD->dirJson[i]);
      aD->pnt[i].DumpJson(aD->pntJson[i]);
      aD->trsf[i].DumpJson(aD->trsfJson[i]);
      aD->xyz[i].DumpJson(aD->xyzJson[i]);
#endif
    }
    return aD;
  }();
  return *aData;
}

//! Keeps a result alive, so that the call cannot be optimised away.
template <class T> inline void keep(T& theValue) { benchmark::DoNotOptimize(theValue); }

//! The stream the DumpJson cases write into, one per side, emptied before each call with its buffer
//! kept: a case times the member, not the construction of a stream.
static Standard_SStream& dumpStream()
{
  static Standard_SStream aStream;
  aStream.str(std::string());
  return aStream;
}

//! Orthogonalize is protected in gp_Trsf; this opens it, and nothing else, to the benchmark.
class TrsfOrthogonalizer : public gp_Trsf
{
public:
  explicit TrsfOrthogonalizer(const gp_Trsf& theTrsf) : gp_Trsf(theTrsf) {}
  using gp_Trsf::Orthogonalize;
};

// BENCH(Id, "member") { body using `in` (this side's Data) and `i` (the input index) }
// defines the timed loop (Google Benchmark) and a driver making N calls (instruction counts).
// Each case belongs to a group, which analyse.py reports a geometric mean for:
// - BENCH, group "core": the members the benchmark issue named, and the hot inline products;
// - BENCH_COVER, group "coverage": every other member OCCT compiles out of line, so that the
//   benchmark covers all of them; kept apart so that neither group's mean can hide the other's.
// A compilation builds one group (BENCH_GROUP_CORE or BENCH_GROUP_COVERAGE); a case of the other
// group becomes BENCH_SKIPPED, a function template that is never instantiated: its body stays in place
// and is parsed, but generates no code, and may use inputs that only the other group's Data holds.
#if defined(BENCH_GROUP_CORE)
#define BENCH(Id, Member) BENCH_IN_GROUP(Id, Member, "core")
#define BENCH_COVER(Id, Member) BENCH_SKIPPED(Id)
#else
#define BENCH(Id, Member) BENCH_SKIPPED(Id)
#define BENCH_COVER(Id, Member) BENCH_IN_GROUP(Id, Member, "coverage")
#endif
#define BENCH_SKIPPED(Id)                                                                                              \
  template <class SkippedData> static inline void body_##Id(const SkippedData& in, const std::size_t i)
#define BENCH_IN_GROUP(Id, Member, Group)                                                                              \
  static inline __attribute__((always_inline)) void body_##Id(const Data& in, const std::size_t i);                    \
  static void timed_##Id(benchmark::State& theState)                                                                   \
  {                                                                                                                    \
    const Data& aData = data();                                                                                        \
    std::size_t anIndex = 0;                                                                                           \
    for (auto _ : theState)                                                                                            \
    {                                                                                                                  \
      body_##Id(aData, anIndex);                                                                                       \
      anIndex = (anIndex + 1) & kInputMask;                                                                            \
    }                                                                                                                  \
  }                                                                                                                    \
  __attribute__((noinline)) void bench_drive_##Id(const std::size_t theCalls)                                          \
  {                                                                                                                    \
    const Data& aData = data();                                                                                        \
    std::size_t anIndex = 0;                                                                                           \
    for (std::size_t aCall = 0; aCall < theCalls; ++aCall)                                                             \
    {                                                                                                                  \
      body_##Id(aData, anIndex);                                                                                       \
      anIndex = (anIndex + 1) & kInputMask;                                                                            \
    }                                                                                                                  \
  }                                                                                                                    \
  static const bench::Registrar reg_##Id(#Id, Member, Group, BENCH_SIDE, &timed_##Id, &bench_drive_##Id);              \
  static inline __attribute__((always_inline)) void body_##Id(const Data& in, const std::size_t i)

#define NEXT(i) (((i) + 1) & kInputMask)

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

// ---------------------------------------------------------------- hot inline products
BENCH(Quat_Multiplied, "gp_Quaternion::operator*(gp_Quaternion)")
{
  gp_Quaternion aQ = in.quat[i] * in.quat2[i];
  keep(aQ);
}
BENCH(Quat_MultiplyInPlace, "gp_Quaternion::Multiply(gp_Quaternion)")
{
  gp_Quaternion aQ = in.quat[i];
  aQ.Multiply(in.quat2[i]);
  keep(aQ);
}
BENCH(Mat_Multiplied, "gp_Mat::operator*(gp_Mat)")
{
  gp_Mat aM = in.mat[i] * in.rot[i];
  keep(aM);
}
BENCH(Mat_PreMultiply, "gp_Mat::PreMultiply")
{
  gp_Mat aM = in.mat[i];
  aM.PreMultiply(in.rot[i]);
  keep(aM);
}
BENCH(XYZ_MultiplyMat, "gp_XYZ::Multiply(gp_Mat)")
{
  gp_XYZ aP = in.xyz[i];
  aP.Multiply(in.rot[i]);
  keep(aP);
}
BENCH(Mat_Determinant, "gp_Mat::Determinant")
{
  double aDet = in.mat[i].Determinant();
  keep(aDet);
}
BENCH(Trsf_TransformsXYZ, "gp_Trsf::Transforms(gp_XYZ)")
{
  gp_XYZ aP = in.xyz[i];
  in.trsf[i].Transforms(aP);
  keep(aP);
}
BENCH(Pnt_Transformed, "gp_Pnt::Transformed")
{
  gp_Pnt aP = in.pnt[i].Transformed(in.trsf[i]);
  keep(aP);
}

// ---------------------------------------------------------------- gp_Mat
BENCH(Mat_Invert, "gp_Mat::Invert")
{
  gp_Mat aM = in.mat[i];
  aM.Invert();
  keep(aM);
}
BENCH(Mat_Inverted, "gp_Mat::Inverted")
{
  gp_Mat aM = in.mat[i].Inverted();
  keep(aM);
}
BENCH(Mat_Power, "gp_Mat::Power")
{
  gp_Mat aM = in.rot[i];
  aM.Power(in.power[i]);
  keep(aM);
}
BENCH(Mat_SetRotation, "gp_Mat::SetRotation")
{
  gp_Mat aM;
  aM.SetRotation(in.dir[i].XYZ(), in.angle[i]);
  keep(aM);
}
BENCH_COVER(Mat_CtorCols, "gp_Mat::gp_Mat(gp_XYZ,gp_XYZ,gp_XYZ)")
{
  gp_Mat aM(in.vec[i].XYZ(), in.vec2[i].XYZ(), in.vec3[i].XYZ());
  keep(aM);
}
BENCH_COVER(Mat_SetCol, "gp_Mat::SetCol")
{
  gp_Mat aM = in.mat[i];
  aM.SetCol(in.index[i], in.xyz[i]);
  keep(aM);
}
BENCH_COVER(Mat_SetCols, "gp_Mat::SetCols")
{
  gp_Mat aM;
  aM.SetCols(in.vec[i].XYZ(), in.vec2[i].XYZ(), in.vec3[i].XYZ());
  keep(aM);
}
BENCH_COVER(Mat_SetRow, "gp_Mat::SetRow")
{
  gp_Mat aM = in.mat[i];
  aM.SetRow(in.index[i], in.xyz[i]);
  keep(aM);
}
BENCH_COVER(Mat_SetRows, "gp_Mat::SetRows")
{
  gp_Mat aM;
  aM.SetRows(in.vec[i].XYZ(), in.vec2[i].XYZ(), in.vec3[i].XYZ());
  keep(aM);
}
BENCH_COVER(Mat_SetCross, "gp_Mat::SetCross")
{
  gp_Mat aM;
  aM.SetCross(in.xyz[i]);
  keep(aM);
}
BENCH_COVER(Mat_SetDot, "gp_Mat::SetDot")
{
  gp_Mat aM;
  aM.SetDot(in.xyz[i]);
  keep(aM);
}
BENCH_COVER(Mat_Column, "gp_Mat::Column")
{
  gp_XYZ aC = in.mat[i].Column(in.index[i]);
  keep(aC);
}
BENCH_COVER(Mat_Row, "gp_Mat::Row")
{
  gp_XYZ aR = in.mat[i].Row(in.index[i]);
  keep(aR);
}
BENCH_COVER(Mat_Diagonal, "gp_Mat::Diagonal")
{
  gp_XYZ aD = in.mat[i].Diagonal();
  keep(aD);
}
BENCH_COVER(Mat_DumpJson, "gp_Mat::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.mat[i].DumpJson(aStream);
  keep(aStream);
}

// ---------------------------------------------------------------- gp_Vec, gp_Dir, gp_Pnt
BENCH(Vec_MirrorVec, "gp_Vec::Mirror(gp_Vec)")
{
  gp_Vec aV = in.vec[i];
  aV.Mirror(in.vec2[i]);
  keep(aV);
}
BENCH(Vec_MirrorAx1, "gp_Vec::Mirror(gp_Ax1)")
{
  gp_Vec aV = in.vec[i];
  aV.Mirror(in.ax1[i]);
  keep(aV);
}
BENCH(Vec_MirrorAx2, "gp_Vec::Mirror(gp_Ax2)")
{
  gp_Vec aV = in.vec[i];
  aV.Mirror(in.ax2[i]);
  keep(aV);
}
BENCH_COVER(Vec_MirroredVec, "gp_Vec::Mirrored(gp_Vec)")
{
  gp_Vec aV = in.vec[i].Mirrored(in.vec2[i]);
  keep(aV);
}
BENCH_COVER(Vec_MirroredAx1, "gp_Vec::Mirrored(gp_Ax1)")
{
  gp_Vec aV = in.vec[i].Mirrored(in.ax1[i]);
  keep(aV);
}
BENCH_COVER(Vec_MirroredAx2, "gp_Vec::Mirrored(gp_Ax2)")
{
  gp_Vec aV = in.vec[i].Mirrored(in.ax2[i]);
  keep(aV);
}
BENCH(Vec_Rotate, "gp_Vec::Rotate")
{
  gp_Vec aV = in.vec[i];
  aV.Rotate(in.ax1[i], in.angle[i]);
  keep(aV);
}
BENCH(Vec_Transform, "gp_Vec::Transform")
{
  gp_Vec aV = in.vec[i];
  aV.Transform(in.trsf[i]);
  keep(aV);
}
BENCH(Vec_Angle, "gp_Vec::Angle")
{
  double anAngle = in.vec[i].Angle(in.vec2[i]);
  keep(anAngle);
}
BENCH(Vec_AngleWithRef, "gp_Vec::AngleWithRef")
{
  double anAngle = in.vec[i].AngleWithRef(in.vec2[i], in.vec3[i]);
  keep(anAngle);
}
BENCH_COVER(Vec_IsEqual, "gp_Vec::IsEqual")
{
  bool anEqual = in.vec3[i].IsEqual(in.vecNear[i], 1e-7, 1e-12);
  keep(anEqual);
}
BENCH_COVER(Vec_DumpJson, "gp_Vec::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.vec[i].DumpJson(aStream);
  keep(aStream);
}
BENCH(Dir_MirrorDir, "gp_Dir::Mirror(gp_Dir)")
{
  gp_Dir aD = in.dir[i];
  aD.Mirror(in.dir2[i]);
  keep(aD);
}
BENCH(Dir_MirrorAx1, "gp_Dir::Mirror(gp_Ax1)")
{
  gp_Dir aD = in.dir[i];
  aD.Mirror(in.ax1[NEXT(i)]);
  keep(aD);
}
BENCH(Dir_MirrorAx2, "gp_Dir::Mirror(gp_Ax2)")
{
  gp_Dir aD = in.dir[i];
  aD.Mirror(in.ax2[NEXT(i)]);
  keep(aD);
}
BENCH_COVER(Dir_MirroredDir, "gp_Dir::Mirrored(gp_Dir)")
{
  gp_Dir aD = in.dir[i].Mirrored(in.dir2[i]);
  keep(aD);
}
BENCH_COVER(Dir_MirroredAx1, "gp_Dir::Mirrored(gp_Ax1)")
{
  gp_Dir aD = in.dir[i].Mirrored(in.ax1[NEXT(i)]);
  keep(aD);
}
BENCH_COVER(Dir_MirroredAx2, "gp_Dir::Mirrored(gp_Ax2)")
{
  gp_Dir aD = in.dir[i].Mirrored(in.ax2[NEXT(i)]);
  keep(aD);
}
BENCH(Dir_Rotate, "gp_Dir::Rotate")
{
  gp_Dir aD = in.dir[i];
  aD.Rotate(in.ax1[NEXT(i)], in.angle[i]);
  keep(aD);
}
BENCH(Dir_Transform, "gp_Dir::Transform")
{
  gp_Dir aD = in.dir[i];
  aD.Transform(in.trsf[i]);
  keep(aD);
}
BENCH(Dir_Angle, "gp_Dir::Angle")
{
  double anAngle = in.dir[i].Angle(in.dir2[i]);
  keep(anAngle);
}
BENCH(Dir_AngleWithRef, "gp_Dir::AngleWithRef")
{
  double anAngle = in.dir[i].AngleWithRef(in.dir2[i], in.dir[NEXT(i)]);
  keep(anAngle);
}
BENCH_COVER(Dir_DumpJson, "gp_Dir::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.dir[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Dir_InitFromJson, "gp_Dir::InitFromJson")
{
  gp_Dir aD;
  Standard_Integer aPos = 1;
  bool aRead = aD.InitFromJson(in.dirJson[i], aPos);
  keep(aD);
  keep(aRead);
}
BENCH(Pnt_MirrorPnt, "gp_Pnt::Mirror(gp_Pnt)")
{
  gp_Pnt aP = in.pnt[i];
  aP.Mirror(in.pnt2[i]);
  keep(aP);
}
BENCH(Pnt_MirrorAx1, "gp_Pnt::Mirror(gp_Ax1)")
{
  gp_Pnt aP = in.pnt[i];
  aP.Mirror(in.ax1[i]);
  keep(aP);
}
BENCH(Pnt_MirrorAx2, "gp_Pnt::Mirror(gp_Ax2)")
{
  gp_Pnt aP = in.pnt[i];
  aP.Mirror(in.ax2[i]);
  keep(aP);
}
BENCH_COVER(Pnt_MirroredPnt, "gp_Pnt::Mirrored(gp_Pnt)")
{
  gp_Pnt aP = in.pnt[i].Mirrored(in.pnt2[i]);
  keep(aP);
}
BENCH_COVER(Pnt_MirroredAx1, "gp_Pnt::Mirrored(gp_Ax1)")
{
  gp_Pnt aP = in.pnt[i].Mirrored(in.ax1[i]);
  keep(aP);
}
BENCH_COVER(Pnt_MirroredAx2, "gp_Pnt::Mirrored(gp_Ax2)")
{
  gp_Pnt aP = in.pnt[i].Mirrored(in.ax2[i]);
  keep(aP);
}
BENCH(Pnt_Rotate, "gp_Pnt::Rotate")
{
  gp_Pnt aP = in.pnt[i];
  aP.Rotate(in.ax1[i], in.angle[i]);
  keep(aP);
}
BENCH(Pnt_Transform, "gp_Pnt::Transform")
{
  gp_Pnt aP = in.pnt[i];
  aP.Transform(in.trsf[i]);
  keep(aP);
}
BENCH_COVER(Pnt_DumpJson, "gp_Pnt::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.pnt[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Pnt_InitFromJson, "gp_Pnt::InitFromJson")
{
  gp_Pnt aP;
  Standard_Integer aPos = 1;
  bool aRead = aP.InitFromJson(in.pntJson[i], aPos);
  keep(aP);
  keep(aRead);
}

// ---------------------------------------------------------------- gp_XYZ
BENCH_COVER(XYZ_IsEqual, "gp_XYZ::IsEqual")
{
  bool anEqual = in.xyz[i].IsEqual(in.xyzNear[i], 1e-7);
  keep(anEqual);
}
BENCH_COVER(XYZ_DumpJson, "gp_XYZ::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.xyz[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(XYZ_InitFromJson, "gp_XYZ::InitFromJson")
{
  gp_XYZ aP;
  Standard_Integer aPos = 1;
  bool aRead = aP.InitFromJson(in.xyzJson[i], aPos);
  keep(aP);
  keep(aRead);
}

// ---------------------------------------------------------------- gp_Trsf
BENCH(Trsf_SetRotationAx1, "gp_Trsf::SetRotation(gp_Ax1,double)")
{
  gp_Trsf aT;
  aT.SetRotation(in.ax1[i], in.angle[i]);
  keep(aT);
}
BENCH(Trsf_SetRotationQuat, "gp_Trsf::SetRotation(gp_Quaternion)")
{
  gp_Trsf aT;
  aT.SetRotation(in.quat[i]);
  keep(aT);
}
BENCH(Trsf_SetTransformation2, "gp_Trsf::SetTransformation(gp_Ax3,gp_Ax3)")
{
  gp_Trsf aT;
  aT.SetTransformation(in.ax3[i], in.ax3b[i]);
  keep(aT);
}
BENCH(Trsf_SetTransformation1, "gp_Trsf::SetTransformation(gp_Ax3)")
{
  gp_Trsf aT;
  aT.SetTransformation(in.ax3[i]);
  keep(aT);
}
BENCH(Trsf_SetTransformationQV, "gp_Trsf::SetTransformation(gp_Quaternion,gp_Vec)")
{
  gp_Trsf aT;
  aT.SetTransformation(in.quat[i], in.vec[i]);
  keep(aT);
}
BENCH(Trsf_SetDisplacement, "gp_Trsf::SetDisplacement")
{
  gp_Trsf aT;
  aT.SetDisplacement(in.ax3[i], in.ax3b[i]);
  keep(aT);
}
BENCH(Trsf_SetMirrorAx1, "gp_Trsf::SetMirror(gp_Ax1)")
{
  gp_Trsf aT;
  aT.SetMirror(in.ax1[i]);
  keep(aT);
}
BENCH(Trsf_SetMirrorAx2, "gp_Trsf::SetMirror(gp_Ax2)")
{
  gp_Trsf aT;
  aT.SetMirror(in.ax2[i]);
  keep(aT);
}
BENCH(Trsf_SetScale, "gp_Trsf::SetScale")
{
  gp_Trsf aT;
  aT.SetScale(in.pnt[i], in.scale[i]);
  keep(aT);
}
BENCH(Trsf_Multiply, "gp_Trsf::Multiply")
{
  gp_Trsf aT = in.trsf[i];
  aT.Multiply(in.trsf2[i]);
  keep(aT);
}
BENCH(Trsf_PreMultiply, "gp_Trsf::PreMultiply")
{
  gp_Trsf aT = in.trsf[i];
  aT.PreMultiply(in.trsf2[i]);
  keep(aT);
}
BENCH(Trsf_Invert, "gp_Trsf::Invert")
{
  gp_Trsf aT = in.trsf[i];
  aT.Invert();
  keep(aT);
}
BENCH(Trsf_Power, "gp_Trsf::Power")
{
  gp_Trsf aT = in.trsf[i];
  aT.Power(in.power[NEXT(i)]);
  keep(aT);
}
BENCH(Trsf_GetRotationQuat, "gp_Trsf::GetRotation()")
{
  gp_Quaternion aQ = in.trsf[i].GetRotation();
  keep(aQ);
}
BENCH(Trsf_GetRotationAxis, "gp_Trsf::GetRotation(gp_XYZ,double)")
{
  gp_XYZ anAxis;
  double anAngle = 0.0;
  bool aDone = in.trsf[i].GetRotation(anAxis, anAngle);
  keep(anAxis);
  keep(anAngle);
  keep(aDone);
}
BENCH(Trsf_VectorialPart, "gp_Trsf::VectorialPart")
{
  gp_Mat aM = in.trsf[i].VectorialPart();
  keep(aM);
}
BENCH_COVER(Trsf_SetRotationPart, "gp_Trsf::SetRotationPart")
{
  gp_Trsf aT = in.trsf[i];
  aT.SetRotationPart(in.quat2[i]);
  keep(aT);
}
BENCH_COVER(Trsf_SetScaleFactor, "gp_Trsf::SetScaleFactor")
{
  gp_Trsf aT = in.trsf[i];
  aT.SetScaleFactor(in.scale[NEXT(i)]);
  keep(aT);
}
BENCH_COVER(Trsf_SetTranslationPart, "gp_Trsf::SetTranslationPart")
{
  gp_Trsf aT = in.trsf[i];
  aT.SetTranslationPart(in.vec2[i]);
  keep(aT);
}
BENCH_COVER(Trsf_SetValues, "gp_Trsf::SetValues")
{
  const double* aV = in.trsfValues[i];
  gp_Trsf aT;
  aT.SetValues(aV[0], aV[1], aV[2], aV[3], aV[4], aV[5], aV[6], aV[7], aV[8], aV[9], aV[10], aV[11]);
  keep(aT);
}
BENCH_COVER(Trsf_Orthogonalize, "gp_Trsf::Orthogonalize")
{
  TrsfOrthogonalizer aT(in.driftTrsf[i]);
  aT.Orthogonalize();
  keep(aT);
}
BENCH_COVER(Trsf_DumpJson, "gp_Trsf::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.trsf[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Trsf_InitFromJson, "gp_Trsf::InitFromJson")
{
  gp_Trsf aT;
  Standard_Integer aPos = 1;
  bool aRead = aT.InitFromJson(in.trsfJson[i], aPos);
  keep(aT);
  keep(aRead);
}

// ---------------------------------------------------------------- gp, the constants
// The address is kept: a caller uses the constant by reference, copying it is the caller's cost.
// No input is needed.
#define BENCH_CONSTANT(Name, Type)                                                                                     \
  BENCH_COVER(Gp_##Name, "gp::" #Name)                                                                                 \
  {                                                                                                                    \
    (void)in;                                                                                                          \
    (void)i;                                                                                                           \
    const Type* aConstant = &gp::Name();                                                                               \
    keep(aConstant);                                                                                                   \
  }
BENCH_CONSTANT(Origin, gp_Pnt)
BENCH_CONSTANT(DX, gp_Dir)
BENCH_CONSTANT(DY, gp_Dir)
BENCH_CONSTANT(DZ, gp_Dir)
BENCH_CONSTANT(OX, gp_Ax1)
BENCH_CONSTANT(OY, gp_Ax1)
BENCH_CONSTANT(OZ, gp_Ax1)
BENCH_CONSTANT(XOY, gp_Ax2)
BENCH_CONSTANT(ZOX, gp_Ax2)
BENCH_CONSTANT(YOZ, gp_Ax2)

// ---------------------------------------------------------------- gp_Ax1, gp_Ax2, gp_Ax3
BENCH_COVER(Ax1_IsCoaxial, "gp_Ax1::IsCoaxial")
{
  bool aCoaxial = in.ax1[i].IsCoaxial(in.ax1Near[i], 1e-12, 1e-7);
  keep(aCoaxial);
}
BENCH_COVER(Ax1_MirrorPnt, "gp_Ax1::Mirror(gp_Pnt)")
{
  gp_Ax1 anAx = in.ax1[i];
  anAx.Mirror(in.pnt[i]);
  keep(anAx);
}
BENCH_COVER(Ax1_MirrorAx1, "gp_Ax1::Mirror(gp_Ax1)")
{
  gp_Ax1 anAx = in.ax1[i];
  anAx.Mirror(in.ax1[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax1_MirrorAx2, "gp_Ax1::Mirror(gp_Ax2)")
{
  gp_Ax1 anAx = in.ax1[i];
  anAx.Mirror(in.ax2[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax1_MirroredPnt, "gp_Ax1::Mirrored(gp_Pnt)")
{
  gp_Ax1 anAx = in.ax1[i].Mirrored(in.pnt[i]);
  keep(anAx);
}
BENCH_COVER(Ax1_MirroredAx1, "gp_Ax1::Mirrored(gp_Ax1)")
{
  gp_Ax1 anAx = in.ax1[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax1_MirroredAx2, "gp_Ax1::Mirrored(gp_Ax2)")
{
  gp_Ax1 anAx = in.ax1[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax1_DumpJson, "gp_Ax1::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.ax1[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Ax1_InitFromJson, "gp_Ax1::InitFromJson")
{
  gp_Ax1 anAx;
  Standard_Integer aPos = 1;
  bool aRead = anAx.InitFromJson(in.ax1Json[i], aPos);
  keep(anAx);
  keep(aRead);
}
BENCH_COVER(Ax2_CtorPntDir, "gp_Ax2::gp_Ax2(gp_Pnt,gp_Dir)")
{
  gp_Ax2 anAx(in.pnt[i], in.dir[i]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirrorPnt, "gp_Ax2::Mirror(gp_Pnt)")
{
  gp_Ax2 anAx = in.ax2[i];
  anAx.Mirror(in.pnt[i]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirrorAx1, "gp_Ax2::Mirror(gp_Ax1)")
{
  gp_Ax2 anAx = in.ax2[i];
  anAx.Mirror(in.ax1[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirrorAx2, "gp_Ax2::Mirror(gp_Ax2)")
{
  gp_Ax2 anAx = in.ax2[i];
  anAx.Mirror(in.ax2[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirroredPnt, "gp_Ax2::Mirrored(gp_Pnt)")
{
  gp_Ax2 anAx = in.ax2[i].Mirrored(in.pnt[i]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirroredAx1, "gp_Ax2::Mirrored(gp_Ax1)")
{
  gp_Ax2 anAx = in.ax2[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax2_MirroredAx2, "gp_Ax2::Mirrored(gp_Ax2)")
{
  gp_Ax2 anAx = in.ax2[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anAx);
}
BENCH_COVER(Ax2_DumpJson, "gp_Ax2::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.ax2[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Ax2_InitFromJson, "gp_Ax2::InitFromJson")
{
  gp_Ax2 anAx;
  Standard_Integer aPos = 1;
  bool aRead = anAx.InitFromJson(in.ax2Json[i], aPos);
  keep(anAx);
  keep(aRead);
}
BENCH_COVER(Ax3_CtorPntDir, "gp_Ax3::gp_Ax3(gp_Pnt,gp_Dir)")
{
  gp_Ax3 anAx(in.pnt[i], in.dir[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirrorPnt, "gp_Ax3::Mirror(gp_Pnt)")
{
  gp_Ax3 anAx = in.ax3[i];
  anAx.Mirror(in.pnt2[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirrorAx1, "gp_Ax3::Mirror(gp_Ax1)")
{
  gp_Ax3 anAx = in.ax3[i];
  anAx.Mirror(in.ax1[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirrorAx2, "gp_Ax3::Mirror(gp_Ax2)")
{
  gp_Ax3 anAx = in.ax3[i];
  anAx.Mirror(in.ax2[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirroredPnt, "gp_Ax3::Mirrored(gp_Pnt)")
{
  gp_Ax3 anAx = in.ax3[i].Mirrored(in.pnt2[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirroredAx1, "gp_Ax3::Mirrored(gp_Ax1)")
{
  gp_Ax3 anAx = in.ax3[i].Mirrored(in.ax1[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_MirroredAx2, "gp_Ax3::Mirrored(gp_Ax2)")
{
  gp_Ax3 anAx = in.ax3[i].Mirrored(in.ax2[i]);
  keep(anAx);
}
BENCH_COVER(Ax3_DumpJson, "gp_Ax3::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.ax3[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_COVER(Ax3_InitFromJson, "gp_Ax3::InitFromJson")
{
  gp_Ax3 anAx;
  Standard_Integer aPos = 1;
  bool aRead = anAx.InitFromJson(in.ax3Json[i], aPos);
  keep(anAx);
  keep(aRead);
}

} // namespace occt_side / clone_side
