// TKMath-lite benchmarks: gp_Pln, gp_Cylinder, gp_Cone, gp_Sphere and gp_Torus, the members OCCT compiles
// out of line. Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data3d.hxx's.

#include <TColStd_Array1OfReal.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include "Bench_Data3d.hxx"

BENCH_NAMESPACE_BEGIN

// ---------------------------------------------------------------- gp_Pln
BENCH_WITH(Data3d, "3d", Pln_CtorPntDir, "gp_Pln::gp_Pln(gp_Pnt,gp_Dir)")
{
  gp_Pln aPln(in.pnt[i], in.dir[i]);
  keep(aPln);
}
BENCH_WITH(Data3d, "3d", Pln_CtorCoefficients, "gp_Pln::gp_Pln(double,double,double,double)")
{
  const double* aP = in.plane[i];
  gp_Pln aPln(aP[0], aP[1], aP[2], aP[3]);
  keep(aPln);
}
BENCH_WITH(Data3d, "3d", Pln_MirrorPnt, "gp_Pln::Mirror(gp_Pnt)")
{
  gp_Pln anObj = in.pln[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_MirrorAx1, "gp_Pln::Mirror(gp_Ax1)")
{
  gp_Pln anObj = in.pln[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_MirrorAx2, "gp_Pln::Mirror(gp_Ax2)")
{
  gp_Pln anObj = in.pln[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_MirroredPnt, "gp_Pln::Mirrored(gp_Pnt)")
{
  gp_Pln anObj = in.pln[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_MirroredAx1, "gp_Pln::Mirrored(gp_Ax1)")
{
  gp_Pln anObj = in.pln[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_MirroredAx2, "gp_Pln::Mirrored(gp_Ax2)")
{
  gp_Pln anObj = in.pln[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Pln_DumpJson, "gp_Pln::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.pln[i].DumpJson(aStream);
  keep(aStream);
}
// ---------------------------------------------------------------- gp_Cylinder
BENCH_WITH(Data3d, "3d", Cylinder_Coefficients, "gp_Cylinder::Coefficients")
{
  double aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD;
  in.cylinder[i].Coefficients(aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD);
  keep(aA1);
  keep(aA2);
  keep(aA3);
  keep(aB1);
  keep(aB2);
  keep(aB3);
  keep(aC1);
  keep(aC2);
  keep(aC3);
  keep(aD);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirrorPnt, "gp_Cylinder::Mirror(gp_Pnt)")
{
  gp_Cylinder anObj = in.cylinder[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirrorAx1, "gp_Cylinder::Mirror(gp_Ax1)")
{
  gp_Cylinder anObj = in.cylinder[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirrorAx2, "gp_Cylinder::Mirror(gp_Ax2)")
{
  gp_Cylinder anObj = in.cylinder[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirroredPnt, "gp_Cylinder::Mirrored(gp_Pnt)")
{
  gp_Cylinder anObj = in.cylinder[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirroredAx1, "gp_Cylinder::Mirrored(gp_Ax1)")
{
  gp_Cylinder anObj = in.cylinder[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cylinder_MirroredAx2, "gp_Cylinder::Mirrored(gp_Ax2)")
{
  gp_Cylinder anObj = in.cylinder[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Cone
BENCH_WITH(Data3d, "3d", Cone_Coefficients, "gp_Cone::Coefficients")
{
  double aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD;
  in.cone[i].Coefficients(aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD);
  keep(aA1);
  keep(aA2);
  keep(aA3);
  keep(aB1);
  keep(aB2);
  keep(aB3);
  keep(aC1);
  keep(aC2);
  keep(aC3);
  keep(aD);
}
BENCH_WITH(Data3d, "3d", Cone_MirrorPnt, "gp_Cone::Mirror(gp_Pnt)")
{
  gp_Cone anObj = in.cone[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cone_MirrorAx1, "gp_Cone::Mirror(gp_Ax1)")
{
  gp_Cone anObj = in.cone[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cone_MirrorAx2, "gp_Cone::Mirror(gp_Ax2)")
{
  gp_Cone anObj = in.cone[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cone_MirroredPnt, "gp_Cone::Mirrored(gp_Pnt)")
{
  gp_Cone anObj = in.cone[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cone_MirroredAx1, "gp_Cone::Mirrored(gp_Ax1)")
{
  gp_Cone anObj = in.cone[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Cone_MirroredAx2, "gp_Cone::Mirrored(gp_Ax2)")
{
  gp_Cone anObj = in.cone[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Sphere
BENCH_WITH(Data3d, "3d", Sphere_Coefficients, "gp_Sphere::Coefficients")
{
  double aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD;
  in.sphere[i].Coefficients(aA1, aA2, aA3, aB1, aB2, aB3, aC1, aC2, aC3, aD);
  keep(aA1);
  keep(aA2);
  keep(aA3);
  keep(aB1);
  keep(aB2);
  keep(aB3);
  keep(aC1);
  keep(aC2);
  keep(aC3);
  keep(aD);
}
BENCH_WITH(Data3d, "3d", Sphere_MirrorPnt, "gp_Sphere::Mirror(gp_Pnt)")
{
  gp_Sphere anObj = in.sphere[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Sphere_MirrorAx1, "gp_Sphere::Mirror(gp_Ax1)")
{
  gp_Sphere anObj = in.sphere[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Sphere_MirrorAx2, "gp_Sphere::Mirror(gp_Ax2)")
{
  gp_Sphere anObj = in.sphere[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Sphere_MirroredPnt, "gp_Sphere::Mirrored(gp_Pnt)")
{
  gp_Sphere anObj = in.sphere[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Sphere_MirroredAx1, "gp_Sphere::Mirrored(gp_Ax1)")
{
  gp_Sphere anObj = in.sphere[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Sphere_MirroredAx2, "gp_Sphere::Mirrored(gp_Ax2)")
{
  gp_Sphere anObj = in.sphere[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}
// ---------------------------------------------------------------- gp_Torus
BENCH_WITH(Data3d, "3d", Torus_Coefficients, "gp_Torus::Coefficients")
{
  TColStd_Array1OfReal& aCoefficients = torusCoefficients();
  in.torus[i].Coefficients(aCoefficients);
  keep(aCoefficients);
}
BENCH_WITH(Data3d, "3d", Torus_MirrorPnt, "gp_Torus::Mirror(gp_Pnt)")
{
  gp_Torus anObj = in.torus[i];
  anObj.Mirror(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Torus_MirrorAx1, "gp_Torus::Mirror(gp_Ax1)")
{
  gp_Torus anObj = in.torus[i];
  anObj.Mirror(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Torus_MirrorAx2, "gp_Torus::Mirror(gp_Ax2)")
{
  gp_Torus anObj = in.torus[i];
  anObj.Mirror(in.ax2[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Torus_MirroredPnt, "gp_Torus::Mirrored(gp_Pnt)")
{
  gp_Torus anObj = in.torus[i].Mirrored(in.pnt[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Torus_MirroredAx1, "gp_Torus::Mirrored(gp_Ax1)")
{
  gp_Torus anObj = in.torus[i].Mirrored(in.ax1[NEXT(i)]);
  keep(anObj);
}
BENCH_WITH(Data3d, "3d", Torus_MirroredAx2, "gp_Torus::Mirrored(gp_Ax2)")
{
  gp_Torus anObj = in.torus[i].Mirrored(in.ax2[NEXT(i)]);
  keep(anObj);
}

BENCH_NAMESPACE_END
