// TKMath-lite benchmarks: Eigen 3.4, a third column where Eigen has the same operation as an OCCT member
// (quaternion products, quaternion and matrix, axis and angle, slerp, Euler angles, 3x3 products and
// inverses, affine transformations of points), so that a user choosing between OCCT's bits and Eigen sees
// what each costs. Compiled once, with BENCH_SIDE_EIGEN and the user build's flags, like the other sides.
//
// Each case carries the name of the OCCT member it stands beside and is built from the same raw numbers
// (Bench_Inputs.hxx). Eigen's functions are all header-inline, so each case is compiled into its loop;
// where Eigen assumes what OCCT checks or handles (unit quaternions, an invertible matrix, a rotation
// without scale), the case feeds it inputs for which the assumption holds, and gives Eigen nothing more.

#include <Eigen/Geometry>

#include "Bench_Side.hxx"

BENCH_NAMESPACE_BEGIN

using Eigen::Affine3d;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Translation3d;
using Eigen::Vector3d;

//! Eigen's objects, built once from the shared raw numbers (the ones Bench_Data.hxx builds gp's from).
struct Data
{
  Quaterniond quat[kInputCount];
  Quaterniond quat2[kInputCount];
  Quaterniond rawQuat[kInputCount]; //!< not unit length (scaled by 0.5 .. 2)
  Matrix3d rot[kInputCount];
  Matrix3d mat[kInputCount];
  Vector3d xyz[kInputCount];
  Vector3d vec[kInputCount];
  Vector3d vec2[kInputCount];
  Vector3d dir[kInputCount];
  Vector3d pnt[kInputCount];
  Vector3d pnt2[kInputCount];
  Affine3d trsf[kInputCount]; //!< every fourth one of each kind: rotation, compound, scale, compound with scale
  Affine3d trsf2[kInputCount];
  double angle[kInputCount];
  double angle2[kInputCount];
  double angle3[kInputCount];
  double param[kInputCount];

  static const Data& get();
};

inline Quaterniond quaternionOf(const double theQ[4]) { return Quaterniond(theQ[3], theQ[0], theQ[1], theQ[2]); }
inline Vector3d vectorOf(const double theV[3]) { return Vector3d(theV[0], theV[1], theV[2]); }

//! The same four kinds of transformation as Bench_Data.hxx's mixedTrsf: a rotation about an axis through
//! a point, a rotation with a translation, a scaling about a point, a rotation and translation with a scale.
inline Affine3d mixedAffine(const bench::RawInputs& theRaw, const std::size_t theI, const std::size_t theJ)
{
  const Vector3d aP = vectorOf(theRaw.vec2[theJ]);
  switch (theI % 4)
  {
  case 0:
    return Translation3d(aP) * AngleAxisd(theRaw.angle[theJ], vectorOf(theRaw.unit[theJ])) * Translation3d(-aP);
  case 1:
    return Translation3d(vectorOf(theRaw.vec[theJ])) * quaternionOf(theRaw.quat[theJ]);
  case 2:
    return Translation3d(aP) * Eigen::Scaling(theRaw.scale[theJ]) * Translation3d(-aP);
  default:
    return Translation3d(aP) * quaternionOf(theRaw.quat2[theJ]) * Eigen::Scaling(theRaw.scale[theJ]);
  }
}

inline const Data& Data::get()
{
  static const Data* const aData = []()
  {
    const bench::RawInputs& aRaw = bench::rawInputs();
    Data* aD = new Data();
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      const std::size_t j = (i + 1) & kInputMask;
      const std::size_t k = (i + 2) & kInputMask;
      aD->quat[i] = quaternionOf(aRaw.quat[i]);
      aD->quat2[i] = quaternionOf(aRaw.quat2[i]);
      aD->rawQuat[i] = Quaterniond(aD->quat[i].coeffs() * aRaw.scale[i]);
      aD->rot[i] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(aRaw.rot[i]);
      aD->mat[i] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(aRaw.mat[i]);
      aD->xyz[i] = vectorOf(aRaw.vec3[i]);
      aD->vec[i] = vectorOf(aRaw.vec[i]);
      aD->vec2[i] = vectorOf(aRaw.vec2[i]);
      aD->dir[i] = vectorOf(aRaw.unit[i]);
      aD->pnt[i] = vectorOf(aRaw.vec[i]);
      aD->pnt2[i] = vectorOf(aRaw.vec2[i]);
      aD->trsf[i] = mixedAffine(aRaw, i, i);
      aD->trsf2[i] = mixedAffine(aRaw, i + 1, j);
      aD->angle[i] = aRaw.angle[i];
      aD->angle2[i] = 0.5 * aRaw.angle[j];
      aD->angle3[i] = aRaw.angle[k];
      aD->param[i] = aRaw.param[i];
    }
    return aD;
  }();
  return *aData;
}

//! The rotation turning by theA about axis A, then by theB about the new axis B, then by theC about the
//! newer axis C (axes 0, 1, 2 for X, Y, Z), as Eigen composes it: one AngleAxis per turn.
template <int A, int B, int C>
inline Quaterniond intrinsicRotation(const double theA, const double theB, const double theC)
{
  return AngleAxisd(theA, Vector3d::Unit(A)) * AngleAxisd(theB, Vector3d::Unit(B)) *
         AngleAxisd(theC, Vector3d::Unit(C));
}

// ---------------------------------------------------------------- quaternions
BENCH(Quat_SetMatrix, "gp_Quaternion::SetMatrix")
{
  Quaterniond aQ(in.rot[i]);
  keep(aQ);
}
BENCH(Quat_GetMatrix, "gp_Quaternion::GetMatrix")
{
  Matrix3d aM = in.quat[i].toRotationMatrix();
  keep(aM);
}
BENCH(Quat_SetVectorAndAngle, "gp_Quaternion::SetVectorAndAngle")
{
  // gp_Quaternion normalizes the axis it is given; Eigen's AngleAxis needs a unit one.
  Quaterniond aQ(AngleAxisd(in.angle[i], in.vec[i].normalized()));
  keep(aQ);
}
BENCH(Quat_GetVectorAndAngle, "gp_Quaternion::GetVectorAndAngle")
{
  AngleAxisd anAxisAngle(in.quat[i]);
  keep(anAxisAngle);
}
BENCH(Quat_MultiplyVec, "gp_Quaternion::Multiply(gp_Vec)")
{
  Vector3d aV = in.quat[i] * in.vec[i];
  keep(aV);
}
BENCH(Quat_Normalize, "gp_Quaternion::Normalize")
{
  Quaterniond aQ = in.rawQuat[i];
  aQ.normalize();
  keep(aQ);
}

// Euler angles, all 26 sequences both ways. Eigen's eulerAngles(a0, a1, a2) gives the angles of the
// intrinsic sequence a0, a1, a2; an extrinsic sequence is the intrinsic one of its axes in reverse order,
// with its angles reversed too (Extrinsic = 1).
#define BENCH_EULER(Seq, A, B, C, Extrinsic)                                                                           \
  BENCH(Quat_SetEuler_##Seq, "gp_Quaternion::SetEulerAngles(" #Seq ")")                                                \
  {                                                                                                                    \
    Quaterniond aQ = (Extrinsic) ? intrinsicRotation<A, B, C>(in.angle3[i], in.angle2[i], in.angle[i])                 \
                                 : intrinsicRotation<A, B, C>(in.angle[i], in.angle2[i], in.angle3[i]);                \
    keep(aQ);                                                                                                          \
  }                                                                                                                    \
  BENCH(Quat_GetEuler_##Seq, "gp_Quaternion::GetEulerAngles(" #Seq ")")                                                \
  {                                                                                                                    \
    Vector3d anAngles = in.quat[i].toRotationMatrix().eulerAngles(A, B, C);                                            \
    keep(anAngles);                                                                                                    \
  }
BENCH_EULER(EulerAngles, 2, 0, 2, 0)
BENCH_EULER(YawPitchRoll, 2, 1, 0, 0)
BENCH_EULER(Extrinsic_XYZ, 2, 1, 0, 1)
BENCH_EULER(Extrinsic_XZY, 1, 2, 0, 1)
BENCH_EULER(Extrinsic_YZX, 0, 2, 1, 1)
BENCH_EULER(Extrinsic_YXZ, 2, 0, 1, 1)
BENCH_EULER(Extrinsic_ZXY, 1, 0, 2, 1)
BENCH_EULER(Extrinsic_ZYX, 0, 1, 2, 1)
BENCH_EULER(Intrinsic_XYZ, 0, 1, 2, 0)
BENCH_EULER(Intrinsic_XZY, 0, 2, 1, 0)
BENCH_EULER(Intrinsic_YZX, 1, 2, 0, 0)
BENCH_EULER(Intrinsic_YXZ, 1, 0, 2, 0)
BENCH_EULER(Intrinsic_ZXY, 2, 0, 1, 0)
BENCH_EULER(Intrinsic_ZYX, 2, 1, 0, 0)
BENCH_EULER(Extrinsic_XYX, 0, 1, 0, 1)
BENCH_EULER(Extrinsic_XZX, 0, 2, 0, 1)
BENCH_EULER(Extrinsic_YZY, 1, 2, 1, 1)
BENCH_EULER(Extrinsic_YXY, 1, 0, 1, 1)
BENCH_EULER(Extrinsic_ZYZ, 2, 1, 2, 1)
BENCH_EULER(Extrinsic_ZXZ, 2, 0, 2, 1)
BENCH_EULER(Intrinsic_XYX, 0, 1, 0, 0)
BENCH_EULER(Intrinsic_XZX, 0, 2, 0, 0)
BENCH_EULER(Intrinsic_YZY, 1, 2, 1, 0)
BENCH_EULER(Intrinsic_YXY, 1, 0, 1, 0)
BENCH_EULER(Intrinsic_ZXZ, 2, 0, 2, 0)
BENCH_EULER(Intrinsic_ZYZ, 2, 1, 2, 0)

BENCH(SLerp_Interpolate, "gp_QuaternionSLerp::Interpolate(static)")
{
  Quaterniond aQ = in.quat[i].slerp(in.param[i], in.quat2[i]);
  keep(aQ);
}
BENCH(Quat_Multiplied, "gp_Quaternion::operator*(gp_Quaternion)")
{
  Quaterniond aQ = in.quat[i] * in.quat2[i];
  keep(aQ);
}
BENCH(Quat_MultiplyInPlace, "gp_Quaternion::Multiply(gp_Quaternion)")
{
  Quaterniond aQ = in.quat[i];
  aQ *= in.quat2[i];
  keep(aQ);
}

// ---------------------------------------------------------------- 3x3 matrices
BENCH(Mat_Multiplied, "gp_Mat::operator*(gp_Mat)")
{
  Matrix3d aM = in.mat[i] * in.rot[i];
  keep(aM);
}
BENCH(Mat_PreMultiply, "gp_Mat::PreMultiply")
{
  Matrix3d aM = in.mat[i];
  aM = in.rot[i] * aM;
  keep(aM);
}
BENCH(XYZ_MultiplyMat, "gp_XYZ::Multiply(gp_Mat)")
{
  Vector3d aP = in.rot[i] * in.xyz[i];
  keep(aP);
}
BENCH(Mat_Determinant, "gp_Mat::Determinant")
{
  double aDet = in.mat[i].determinant();
  keep(aDet);
}
BENCH(Mat_Invert, "gp_Mat::Invert")
{
  Matrix3d aM = in.mat[i];
  aM = aM.inverse().eval();
  keep(aM);
}
BENCH(Mat_Inverted, "gp_Mat::Inverted")
{
  Matrix3d aM = in.mat[i].inverse();
  keep(aM);
}
BENCH(Mat_SetRotation, "gp_Mat::SetRotation")
{
  Matrix3d aM = AngleAxisd(in.angle[i], in.dir[i]).toRotationMatrix();
  keep(aM);
}

// ---------------------------------------------------------------- affine transformations
BENCH(Trsf_TransformsXYZ, "gp_Trsf::Transforms(gp_XYZ)")
{
  Vector3d aP = in.trsf[i] * in.xyz[i];
  keep(aP);
}
BENCH(Pnt_Transformed, "gp_Pnt::Transformed")
{
  Vector3d aP = in.trsf[i] * in.pnt[i];
  keep(aP);
}
BENCH(Vec_Rotate, "gp_Vec::Rotate")
{
  Vector3d aV = AngleAxisd(in.angle[i], in.dir[i]) * in.vec[i];
  keep(aV);
}
BENCH(Pnt_Rotate, "gp_Pnt::Rotate")
{
  // About the axis through pnt2 along dir, as gp_Pnt::Rotate(gp_Ax1, angle) turns a point.
  Vector3d aP = in.pnt2[i] + AngleAxisd(in.angle[i], in.dir[i]) * (in.pnt[i] - in.pnt2[i]);
  keep(aP);
}
BENCH(Trsf_SetRotationAx1, "gp_Trsf::SetRotation(gp_Ax1,double)")
{
  Affine3d aT = Translation3d(in.pnt2[i]) * AngleAxisd(in.angle[i], in.dir[i]) * Translation3d(-in.pnt2[i]);
  keep(aT);
}
BENCH(Trsf_SetRotationQuat, "gp_Trsf::SetRotation(gp_Quaternion)")
{
  Affine3d aT(in.quat[i]);
  keep(aT);
}
BENCH(Trsf_SetTransformationQV, "gp_Trsf::SetTransformation(gp_Quaternion,gp_Vec)")
{
  Affine3d aT = Translation3d(in.vec[i]) * in.quat[i];
  keep(aT);
}
BENCH(Trsf_Multiply, "gp_Trsf::Multiply")
{
  Affine3d aT = in.trsf[i];
  aT = aT * in.trsf2[i];
  keep(aT);
}
BENCH(Trsf_Invert, "gp_Trsf::Invert")
{
  // Eigen's general affine inverse, what a user writes for an Affine3d (gp_Trsf knows its form).
  Affine3d aT = in.trsf[i].inverse();
  keep(aT);
}

BENCH_NAMESPACE_END
