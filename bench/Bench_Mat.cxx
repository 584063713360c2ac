// TKMath-lite benchmarks: gp_Mat and gp_XYZ, the members OCCT compiles out of line.
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp_Mat.hxx>
#include <gp_XYZ.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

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

BENCH_NAMESPACE_END
