// TKMath-lite benchmarks: gp_Vec, gp_Dir and gp_Pnt, the members OCCT compiles out of line.
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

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

BENCH_NAMESPACE_END
