// TKMath-lite benchmarks: the hot header-inline products (quaternions, matrices, transformations of points).
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_XYZ.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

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

BENCH_NAMESPACE_END
