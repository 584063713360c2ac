// TKMath-lite benchmarks, group "2d": the members OCCT compiles out of line of gp_Lin2d, gp_Circ2d, gp_Elips2d,
// gp_Hypr2d and gp_Parab2d. Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data2d.hxx's.

#include <gp_Ax2d.hxx>
#include <gp_Circ2d.hxx>
#include <gp_Elips2d.hxx>
#include <gp_Hypr2d.hxx>
#include <gp_Lin2d.hxx>
#include <gp_Parab2d.hxx>
#include <gp_Pnt2d.hxx>

#include "Bench_Data2d.hxx"

#define BENCH_2D(Id, Member) BENCH_WITH(Inputs2d, "2d", Id, Member)

BENCH_NAMESPACE_BEGIN

// ---------------------------------------------------------------- the Mirror family
// A point and an axis of their own (pnt2, ax2), so that neither is the curve's location or axis.
#define BENCH_MIRRORS_2D(Class, Field)                                                                                 \
  BENCH_2D(Class##_MirrorPnt2d, #Class "::Mirror(gp_Pnt2d)")                                                           \
  {                                                                                                                    \
    Class aC = in.Field[i];                                                                                            \
    aC.Mirror(in.pnt2[i]);                                                                                             \
    keep(aC);                                                                                                          \
  }                                                                                                                    \
  BENCH_2D(Class##_MirrorAx2d, #Class "::Mirror(gp_Ax2d)")                                                             \
  {                                                                                                                    \
    Class aC = in.Field[i];                                                                                            \
    aC.Mirror(in.ax2[i]);                                                                                              \
    keep(aC);                                                                                                          \
  }                                                                                                                    \
  BENCH_2D(Class##_MirroredPnt2d, #Class "::Mirrored(gp_Pnt2d)")                                                       \
  {                                                                                                                    \
    Class aC = in.Field[i].Mirrored(in.pnt2[i]);                                                                       \
    keep(aC);                                                                                                          \
  }                                                                                                                    \
  BENCH_2D(Class##_MirroredAx2d, #Class "::Mirrored(gp_Ax2d)")                                                         \
  {                                                                                                                    \
    Class aC = in.Field[i].Mirrored(in.ax2[i]);                                                                        \
    keep(aC);                                                                                                          \
  }
BENCH_MIRRORS_2D(gp_Lin2d, lin)
BENCH_MIRRORS_2D(gp_Circ2d, circ)
BENCH_MIRRORS_2D(gp_Elips2d, elips)
BENCH_MIRRORS_2D(gp_Hypr2d, hypr)
BENCH_MIRRORS_2D(gp_Parab2d, parab)

// ---------------------------------------------------------------- constructors and Coefficients
BENCH_2D(Lin2d_CtorABC, "gp_Lin2d::gp_Lin2d(double,double,double)")
{
  const double* aC = in.lineCoef[i];
  gp_Lin2d aL(aC[0], aC[1], aC[2]);
  keep(aL);
}
BENCH_2D(Parab2d_CtorDirectrixFocus, "gp_Parab2d::gp_Parab2d(gp_Ax2d,gp_Pnt2d,bool)")
{
  gp_Parab2d aP(in.ax[i], in.pnt[i], in.sense[i]);
  keep(aP);
}
#define BENCH_COEFFICIENTS_2D(Class, Field)                                                                            \
  BENCH_2D(Class##_Coefficients, #Class "::Coefficients")                                                              \
  {                                                                                                                    \
    double aA = 0.0, aB = 0.0, aC = 0.0, aD = 0.0, aE = 0.0, aF = 0.0;                                                 \
    in.Field[i].Coefficients(aA, aB, aC, aD, aE, aF);                                                                  \
    keep(aA);                                                                                                          \
    keep(aB);                                                                                                          \
    keep(aC);                                                                                                          \
    keep(aD);                                                                                                          \
    keep(aE);                                                                                                          \
    keep(aF);                                                                                                          \
  }
BENCH_COEFFICIENTS_2D(gp_Elips2d, elips)
BENCH_COEFFICIENTS_2D(gp_Hypr2d, hypr)
BENCH_COEFFICIENTS_2D(gp_Parab2d, parab)

BENCH_NAMESPACE_END
