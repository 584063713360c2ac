// TKMath-lite benchmarks: gp_Trsf, the members OCCT compiles out of line.
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data.hxx's.

#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>

#include "Bench_Data.hxx"

BENCH_NAMESPACE_BEGIN

//! Orthogonalize is protected in gp_Trsf; this opens it, and nothing else, to the benchmark.
class TrsfOrthogonalizer : public gp_Trsf
{
public:
  explicit TrsfOrthogonalizer(const gp_Trsf& theTrsf) : gp_Trsf(theTrsf) {}
  using gp_Trsf::Orthogonalize;
};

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

BENCH_NAMESPACE_END
