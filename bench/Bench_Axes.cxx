// TKMath-lite benchmarks: the gp:: constants and gp_Ax1, gp_Ax2, gp_Ax3, the members OCCT compiles out of line.
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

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

BENCH_NAMESPACE_END
