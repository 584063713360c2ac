// TKMath-lite benchmarks: gp_GTrsf, the members OCCT compiles out of line.
// Compiled once per side (Bench_Side.hxx); the inputs are Bench_Data3d.hxx's, of every form (rotation,
// compound, scale and a general affinity, gp_Other), so that each branch is timed.

#include <gp_GTrsf.hxx>

#include "Bench_Data3d.hxx"

BENCH_NAMESPACE_BEGIN

// ---------------------------------------------------------------- gp_GTrsf
BENCH_WITH(Data3d, "3d", GTrsf_SetTranslationPart, "gp_GTrsf::SetTranslationPart")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.SetTranslationPart(in.xyz[NEXT(i)]);
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_SetForm, "gp_GTrsf::SetForm")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.SetForm();
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_Invert, "gp_GTrsf::Invert")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.Invert();
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_Multiply, "gp_GTrsf::Multiply")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.Multiply(in.gtrsf2[i]);
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_PreMultiply, "gp_GTrsf::PreMultiply")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.PreMultiply(in.gtrsf2[i]);
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_Power, "gp_GTrsf::Power")
{
  gp_GTrsf aT = in.gtrsf[i];
  aT.Power(in.power[NEXT(i)]);
  keep(aT);
}
BENCH_WITH(Data3d, "3d", GTrsf_DumpJson, "gp_GTrsf::DumpJson")
{
  Standard_SStream& aStream = dumpStream();
  in.gtrsf[i].DumpJson(aStream);
  keep(aStream);
}

BENCH_NAMESPACE_END
