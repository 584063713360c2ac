// TKMath-lite benchmarks: gp_Lin, gp_Circ, gp_Elips, gp_Hypr and gp_Parab, the members OCCT compiles out
// of line. Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data3d.hxx's.

#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Hypr.hxx>
#include <gp_Lin.hxx>
#include <gp_Parab.hxx>

#include "Bench_Data3d.hxx"

BENCH_NAMESPACE_BEGIN

// ---------------------------------------------------------------- gp_Lin
BENCH_WITH(Data3d, "3d", Lin_DistanceLin, "gp_Lin::Distance(gp_Lin)")
{
  double aDistance = in.lin[i].Distance(in.lin2[i]);
  keep(aDistance);
}
BENCH_WITH(Data3d, "3d", Lin_MirrorPnt, "gp_Lin::Mirror(gp_Pnt)")
{
  gp_Lin anObj = in.lin[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Lin_MirrorAx1, "gp_Lin::Mirror(gp_Ax1)")
{
  gp_Lin anObj = in.lin[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Lin_MirrorAx2, "gp_Lin::Mirror(gp_Ax2)")
{
  gp_Lin anObj = in.lin[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Lin_MirroredPnt, "gp_Lin::Mirrored(gp_Pnt)")
{
  gp_Lin anObj = in.lin[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Lin_MirroredAx1, "gp_Lin::Mirrored(gp_Ax1)")
{
  gp_Lin anObj = in.lin[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Lin_MirroredAx2, "gp_Lin::Mirrored(gp_Ax2)")
{
  gp_Lin anObj = in.lin[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Circ
BENCH_WITH(Data3d, "3d", Circ_MirrorPnt, "gp_Circ::Mirror(gp_Pnt)")
{
  gp_Circ anObj = in.circ[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Circ_MirrorAx1, "gp_Circ::Mirror(gp_Ax1)")
{
  gp_Circ anObj = in.circ[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Circ_MirrorAx2, "gp_Circ::Mirror(gp_Ax2)")
{
  gp_Circ anObj = in.circ[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Circ_MirroredPnt, "gp_Circ::Mirrored(gp_Pnt)")
{
  gp_Circ anObj = in.circ[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Circ_MirroredAx1, "gp_Circ::Mirrored(gp_Ax1)")
{
  gp_Circ anObj = in.circ[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Circ_MirroredAx2, "gp_Circ::Mirrored(gp_Ax2)")
{
  gp_Circ anObj = in.circ[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Elips
BENCH_WITH(Data3d, "3d", Elips_MirrorPnt, "gp_Elips::Mirror(gp_Pnt)")
{
  gp_Elips anObj = in.elips[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Elips_MirrorAx1, "gp_Elips::Mirror(gp_Ax1)")
{
  gp_Elips anObj = in.elips[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Elips_MirrorAx2, "gp_Elips::Mirror(gp_Ax2)")
{
  gp_Elips anObj = in.elips[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Elips_MirroredPnt, "gp_Elips::Mirrored(gp_Pnt)")
{
  gp_Elips anObj = in.elips[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Elips_MirroredAx1, "gp_Elips::Mirrored(gp_Ax1)")
{
  gp_Elips anObj = in.elips[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Elips_MirroredAx2, "gp_Elips::Mirrored(gp_Ax2)")
{
  gp_Elips anObj = in.elips[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Hypr
BENCH_WITH(Data3d, "3d", Hypr_MirrorPnt, "gp_Hypr::Mirror(gp_Pnt)")
{
  gp_Hypr anObj = in.hypr[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Hypr_MirrorAx1, "gp_Hypr::Mirror(gp_Ax1)")
{
  gp_Hypr anObj = in.hypr[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Hypr_MirrorAx2, "gp_Hypr::Mirror(gp_Ax2)")
{
  gp_Hypr anObj = in.hypr[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Hypr_MirroredPnt, "gp_Hypr::Mirrored(gp_Pnt)")
{
  gp_Hypr anObj = in.hypr[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Hypr_MirroredAx1, "gp_Hypr::Mirrored(gp_Ax1)")
{
  gp_Hypr anObj = in.hypr[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Hypr_MirroredAx2, "gp_Hypr::Mirrored(gp_Ax2)")
{
  gp_Hypr anObj = in.hypr[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Parab
BENCH_WITH(Data3d, "3d", Parab_MirrorPnt, "gp_Parab::Mirror(gp_Pnt)")
{
  gp_Parab anObj = in.parab[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Parab_MirrorAx1, "gp_Parab::Mirror(gp_Ax1)")
{
  gp_Parab anObj = in.parab[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Parab_MirrorAx2, "gp_Parab::Mirror(gp_Ax2)")
{
  gp_Parab anObj = in.parab[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Parab_MirroredPnt, "gp_Parab::Mirrored(gp_Pnt)")
{
  gp_Parab anObj = in.parab[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Parab_MirroredAx1, "gp_Parab::Mirrored(gp_Ax1)")
{
  gp_Parab anObj = in.parab[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Parab_MirroredAx2, "gp_Parab::Mirrored(gp_Ax2)")
{
  gp_Parab anObj = in.parab[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}

BENCH_NAMESPACE_END
