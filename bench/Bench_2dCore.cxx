// TKMath-lite benchmarks, group "2d": the members OCCT compiles out of line of gp_XY, gp_Mat2d, gp_Vec2d,
// gp_Dir2d, gp_Pnt2d, gp_Ax2d, gp_Ax22d, gp_Trsf2d and gp_GTrsf2d, the 2D constants of gp and gp_Trsf's
// constructor from a gp_Trsf2d. Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data2d.hxx's.

#include <gp.hxx>
#include <gp_Ax22d.hxx>
#include <gp_Ax2d.hxx>
#include <gp_Dir2d.hxx>
#include <gp_GTrsf2d.hxx>
#include <gp_Mat2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf.hxx>
#include <gp_Trsf2d.hxx>
#include <gp_Vec2d.hxx>
#include <gp_XY.hxx>

#include "Bench_Data2d.hxx"

#define BENCH_2D(Id, Member) BENCH_WITH(Inputs2d, "2d", Id, Member)

BENCH_NAMESPACE_BEGIN

//! Orthogonalize is protected in gp_Trsf2d; this opens it, and nothing else, to the benchmark.
class Trsf2dOrthogonalizer : public gp_Trsf2d
{
public:
  explicit Trsf2dOrthogonalizer(const gp_Trsf2d& theTrsf) : gp_Trsf2d(theTrsf) {}
  using gp_Trsf2d::Orthogonalize;
};

// ---------------------------------------------------------------- gp, the 2D constants
// The address is kept: a caller uses the constant by reference, copying it is the caller's cost.
// No input is needed.
#define BENCH_CONSTANT_2D(Name, Type)                                                                                  \
  BENCH_2D(Gp_##Name, "gp::" #Name)                                                                                    \
  {                                                                                                                    \
    (void)in;                                                                                                          \
    (void)i;                                                                                                           \
    const Type* aConstant = &gp::Name();                                                                               \
    keep(aConstant);                                                                                                   \
  }
BENCH_CONSTANT_2D(Origin2d, gp_Pnt2d)
BENCH_CONSTANT_2D(DX2d, gp_Dir2d)
BENCH_CONSTANT_2D(DY2d, gp_Dir2d)
BENCH_CONSTANT_2D(OX2d, gp_Ax2d)
BENCH_CONSTANT_2D(OY2d, gp_Ax2d)

// ---------------------------------------------------------------- gp_XY, gp_Mat2d
BENCH_2D(XY_IsEqual, "gp_XY::IsEqual")
{
  bool anEqual = in.xy2[i].IsEqual(in.xyNear[i], 1e-7);
  keep(anEqual);
}
BENCH_2D(Mat2d_CtorXYXY, "gp_Mat2d::gp_Mat2d(gp_XY,gp_XY)")
{
  gp_Mat2d aM(in.xy[i], in.xy2[i]);
  keep(aM);
}
BENCH_2D(Mat2d_SetCol, "gp_Mat2d::SetCol")
{
  gp_Mat2d aM = in.mat[i];
  aM.SetCol(in.index[i], in.xy[i]);
  keep(aM);
}
BENCH_2D(Mat2d_SetCols, "gp_Mat2d::SetCols")
{
  gp_Mat2d aM = in.mat[i];
  aM.SetCols(in.xy[i], in.xy2[i]);
  keep(aM);
}
BENCH_2D(Mat2d_SetRow, "gp_Mat2d::SetRow")
{
  gp_Mat2d aM = in.mat[i];
  aM.SetRow(in.index[i], in.xy[i]);
  keep(aM);
}
BENCH_2D(Mat2d_SetRows, "gp_Mat2d::SetRows")
{
  gp_Mat2d aM = in.mat[i];
  aM.SetRows(in.xy[i], in.xy2[i]);
  keep(aM);
}
BENCH_2D(Mat2d_Column, "gp_Mat2d::Column")
{
  gp_XY aC = in.mat[i].Column(in.index[i]);
  keep(aC);
}
BENCH_2D(Mat2d_Row, "gp_Mat2d::Row")
{
  gp_XY aR = in.mat[i].Row(in.index[i]);
  keep(aR);
}
BENCH_2D(Mat2d_Diagonal, "gp_Mat2d::Diagonal")
{
  gp_XY aD = in.mat[i].Diagonal();
  keep(aD);
}
BENCH_2D(Mat2d_Invert, "gp_Mat2d::Invert")
{
  gp_Mat2d aM = in.mat[i];
  aM.Invert();
  keep(aM);
}
BENCH_2D(Mat2d_Power, "gp_Mat2d::Power")
{
  gp_Mat2d aM = in.mat[i];
  aM.Power(in.power[i]);
  keep(aM);
}

// ---------------------------------------------------------------- gp_Vec2d, gp_Dir2d, gp_Pnt2d
BENCH_2D(Vec2d_Angle, "gp_Vec2d::Angle")
{
  double anAngle = in.vec[i].Angle(in.vec2[i]);
  keep(anAngle);
}
BENCH_2D(Vec2d_IsEqual, "gp_Vec2d::IsEqual")
{
  bool anEqual = in.vec2[i].IsEqual(in.vecNear[i], 1e-7, 1e-12);
  keep(anEqual);
}
BENCH_2D(Vec2d_MirrorVec2d, "gp_Vec2d::Mirror(gp_Vec2d)")
{
  gp_Vec2d aV = in.vec[i];
  aV.Mirror(in.vec2[i]);
  keep(aV);
}
BENCH_2D(Vec2d_MirrorAx2d, "gp_Vec2d::Mirror(gp_Ax2d)")
{
  gp_Vec2d aV = in.vec[i];
  aV.Mirror(in.ax[i]);
  keep(aV);
}
BENCH_2D(Vec2d_MirroredVec2d, "gp_Vec2d::Mirrored(gp_Vec2d)")
{
  gp_Vec2d aV = in.vec[i].Mirrored(in.vec2[i]);
  keep(aV);
}
BENCH_2D(Vec2d_MirroredAx2d, "gp_Vec2d::Mirrored(gp_Ax2d)")
{
  gp_Vec2d aV = in.vec[i].Mirrored(in.ax[i]);
  keep(aV);
}
BENCH_2D(Vec2d_Transform, "gp_Vec2d::Transform")
{
  gp_Vec2d aV = in.vec[i];
  aV.Transform(in.trsf[i]);
  keep(aV);
}
BENCH_2D(Dir2d_Angle, "gp_Dir2d::Angle")
{
  double anAngle = in.dir[i].Angle(in.dir2[i]);
  keep(anAngle);
}
BENCH_2D(Dir2d_MirrorDir2d, "gp_Dir2d::Mirror(gp_Dir2d)")
{
  gp_Dir2d aD = in.dir[i];
  aD.Mirror(in.dir2[i]);
  keep(aD);
}
BENCH_2D(Dir2d_MirrorAx2d, "gp_Dir2d::Mirror(gp_Ax2d)")
{
  gp_Dir2d aD = in.dir[i];
  aD.Mirror(in.ax2[i]);
  keep(aD);
}
BENCH_2D(Dir2d_MirroredDir2d, "gp_Dir2d::Mirrored(gp_Dir2d)")
{
  gp_Dir2d aD = in.dir[i].Mirrored(in.dir2[i]);
  keep(aD);
}
BENCH_2D(Dir2d_MirroredAx2d, "gp_Dir2d::Mirrored(gp_Ax2d)")
{
  gp_Dir2d aD = in.dir[i].Mirrored(in.ax2[i]);
  keep(aD);
}
BENCH_2D(Dir2d_Transform, "gp_Dir2d::Transform")
{
  gp_Dir2d aD = in.dir[i];
  aD.Transform(in.trsf[i]);
  keep(aD);
}
BENCH_2D(Dir2d_DumpJson, "gp_Dir2d::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.dir[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_2D(Pnt2d_MirrorPnt2d, "gp_Pnt2d::Mirror(gp_Pnt2d)")
{
  gp_Pnt2d aP = in.pnt[i];
  aP.Mirror(in.pnt2[i]);
  keep(aP);
}
BENCH_2D(Pnt2d_MirrorAx2d, "gp_Pnt2d::Mirror(gp_Ax2d)")
{
  gp_Pnt2d aP = in.pnt[i];
  aP.Mirror(in.ax[i]);
  keep(aP);
}
BENCH_2D(Pnt2d_MirroredPnt2d, "gp_Pnt2d::Mirrored(gp_Pnt2d)")
{
  gp_Pnt2d aP = in.pnt[i].Mirrored(in.pnt2[i]);
  keep(aP);
}
BENCH_2D(Pnt2d_MirroredAx2d, "gp_Pnt2d::Mirrored(gp_Ax2d)")
{
  gp_Pnt2d aP = in.pnt[i].Mirrored(in.ax[i]);
  keep(aP);
}
BENCH_2D(Pnt2d_Transform, "gp_Pnt2d::Transform")
{
  gp_Pnt2d aP = in.pnt[i];
  aP.Transform(in.trsf[i]);
  keep(aP);
}
BENCH_2D(Pnt2d_DumpJson, "gp_Pnt2d::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.pnt[i].DumpJson(aStream);
  keep(aStream);
}

// ---------------------------------------------------------------- gp_Ax2d, gp_Ax22d
BENCH_2D(Ax2d_IsCoaxial, "gp_Ax2d::IsCoaxial")
{
  bool aCoaxial = in.ax[i].IsCoaxial(in.axNear[i], 1e-12, 1e-7);
  keep(aCoaxial);
}
BENCH_2D(Ax2d_MirrorPnt2d, "gp_Ax2d::Mirror(gp_Pnt2d)")
{
  gp_Ax2d anAx = in.ax[i];
  anAx.Mirror(in.pnt[i]);
  keep(anAx);
}
BENCH_2D(Ax2d_MirrorAx2d, "gp_Ax2d::Mirror(gp_Ax2d)")
{
  gp_Ax2d anAx = in.ax[i];
  anAx.Mirror(in.ax2[i]);
  keep(anAx);
}
BENCH_2D(Ax2d_MirroredPnt2d, "gp_Ax2d::Mirrored(gp_Pnt2d)")
{
  gp_Ax2d anAx = in.ax[i].Mirrored(in.pnt[i]);
  keep(anAx);
}
BENCH_2D(Ax2d_MirroredAx2d, "gp_Ax2d::Mirrored(gp_Ax2d)")
{
  gp_Ax2d anAx = in.ax[i].Mirrored(in.ax2[i]);
  keep(anAx);
}
BENCH_2D(Ax2d_Scale, "gp_Ax2d::Scale")
{
  gp_Ax2d anAx = in.ax[i];
  anAx.Scale(in.pnt[i], in.scaleFactor[i]);
  keep(anAx);
}
BENCH_2D(Ax2d_DumpJson, "gp_Ax2d::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.ax[i].DumpJson(aStream);
  keep(aStream);
}
BENCH_2D(Ax22d_MirrorPnt2d, "gp_Ax22d::Mirror(gp_Pnt2d)")
{
  gp_Ax22d anAx = in.ax22[i];
  anAx.Mirror(in.pnt2[i]);
  keep(anAx);
}
BENCH_2D(Ax22d_MirrorAx2d, "gp_Ax22d::Mirror(gp_Ax2d)")
{
  gp_Ax22d anAx = in.ax22[i];
  anAx.Mirror(in.ax[i]);
  keep(anAx);
}
BENCH_2D(Ax22d_MirroredPnt2d, "gp_Ax22d::Mirrored(gp_Pnt2d)")
{
  gp_Ax22d anAx = in.ax22[i].Mirrored(in.pnt2[i]);
  keep(anAx);
}
BENCH_2D(Ax22d_MirroredAx2d, "gp_Ax22d::Mirrored(gp_Ax2d)")
{
  gp_Ax22d anAx = in.ax22[i].Mirrored(in.ax[i]);
  keep(anAx);
}
BENCH_2D(Ax22d_DumpJson, "gp_Ax22d::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.ax22[i].DumpJson(aStream);
  keep(aStream);
}

// ---------------------------------------------------------------- gp_Trsf2d
BENCH_2D(Trsf2d_SetMirrorAx2d, "gp_Trsf2d::SetMirror(gp_Ax2d)")
{
  gp_Trsf2d aT;
  aT.SetMirror(in.ax[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_SetTransformation2, "gp_Trsf2d::SetTransformation(gp_Ax2d,gp_Ax2d)")
{
  gp_Trsf2d aT;
  aT.SetTransformation(in.ax[i], in.ax2[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_SetTransformation1, "gp_Trsf2d::SetTransformation(gp_Ax2d)")
{
  gp_Trsf2d aT;
  aT.SetTransformation(in.ax[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_SetTranslationPart, "gp_Trsf2d::SetTranslationPart")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.SetTranslationPart(in.vec2[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_SetScaleFactor, "gp_Trsf2d::SetScaleFactor")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.SetScaleFactor(in.scaleFactor[NEXT(i)]);
  keep(aT);
}
BENCH_2D(Trsf2d_VectorialPart, "gp_Trsf2d::VectorialPart")
{
  gp_Mat2d aM = in.trsf[i].VectorialPart();
  keep(aM);
}
BENCH_2D(Trsf2d_RotationPart, "gp_Trsf2d::RotationPart")
{
  double anAngle = in.trsf[i].RotationPart();
  keep(anAngle);
}
BENCH_2D(Trsf2d_Invert, "gp_Trsf2d::Invert")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.Invert();
  keep(aT);
}
BENCH_2D(Trsf2d_Multiply, "gp_Trsf2d::Multiply")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.Multiply(in.trsf2[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_PreMultiply, "gp_Trsf2d::PreMultiply")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.PreMultiply(in.trsf2[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_Power, "gp_Trsf2d::Power")
{
  gp_Trsf2d aT = in.trsf[i];
  aT.Power(in.power[i]);
  keep(aT);
}
BENCH_2D(Trsf2d_SetValues, "gp_Trsf2d::SetValues")
{
  const double* aV = in.trsfValues[i];
  gp_Trsf2d aT;
  aT.SetValues(aV[0], aV[1], aV[2], aV[3], aV[4], aV[5]);
  keep(aT);
}
BENCH_2D(Trsf2d_Orthogonalize, "gp_Trsf2d::Orthogonalize")
{
  Trsf2dOrthogonalizer aT(in.driftTrsf[i]);
  aT.Orthogonalize();
  keep(aT);
}
BENCH_2D(Trsf_CtorTrsf2d, "gp_Trsf::gp_Trsf(gp_Trsf2d)")
{
  gp_Trsf aT(in.trsf[i]);
  keep(aT);
}

// ---------------------------------------------------------------- gp_GTrsf2d
BENCH_2D(GTrsf2d_SetAffinity, "gp_GTrsf2d::SetAffinity")
{
  gp_GTrsf2d aT;
  aT.SetAffinity(in.ax[i], in.scale[i]);
  keep(aT);
}
BENCH_2D(GTrsf2d_SetTranslationPart, "gp_GTrsf2d::SetTranslationPart")
{
  gp_GTrsf2d aT = in.gtrsf[i];
  aT.SetTranslationPart(in.xy[i]);
  keep(aT);
}
BENCH_2D(GTrsf2d_Trsf2d, "gp_GTrsf2d::Trsf2d")
{
  gp_Trsf2d aT = in.gtrsfOrtho[i].Trsf2d();
  keep(aT);
}
BENCH_2D(GTrsf2d_Invert, "gp_GTrsf2d::Invert")
{
  gp_GTrsf2d aT = in.gtrsf[i];
  aT.Invert();
  keep(aT);
}
BENCH_2D(GTrsf2d_Multiply, "gp_GTrsf2d::Multiply")
{
  gp_GTrsf2d aT = in.gtrsf[i];
  aT.Multiply(in.gtrsf2[i]);
  keep(aT);
}
BENCH_2D(GTrsf2d_PreMultiply, "gp_GTrsf2d::PreMultiply")
{
  gp_GTrsf2d aT = in.gtrsf[i];
  aT.PreMultiply(in.gtrsf2[i]);
  keep(aT);
}
BENCH_2D(GTrsf2d_Power, "gp_GTrsf2d::Power")
{
  gp_GTrsf2d aT = in.gtrsf[i];
  aT.Power(in.power[i]);
  keep(aT);
}

BENCH_NAMESPACE_END
