// TKMath-lite comparison cases of gp_Pnt against OCCT 7.6.3: every public member, on the harness families.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Pnt.hxx>

CMP_SIDE_BEGIN

CMP_CASE(gp_Pnt, "gp_Pnt()", random)
{
  (void)in;
  emit(out, gp_Pnt());
}

CMP_CASE(gp_Pnt, "gp_Pnt(gp_XYZ)", random) { emit(out, gp_Pnt(xyz(in))); }

CMP_CASE(gp_Pnt, "gp_Pnt(Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  emit(out, gp_Pnt(aX, aY, aZ));
}

CMP_CASE(gp_Pnt, "SetCoord(Standard_Integer, Standard_Real)", indices)
{
  gp_Pnt aP = pnt(in);
  const int anIndex = validIndexWhenUnchecked(in.index());
  aP.SetCoord(anIndex, in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "SetCoord(Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  aP.SetCoord(aX, aY, aZ);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "SetX(Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  aP.SetX(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "SetY(Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  aP.SetY(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "SetZ(Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  aP.SetZ(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "SetXYZ(gp_XYZ)", random)
{
  gp_Pnt aP = pnt(in);
  aP.SetXYZ(xyz(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Coord(Standard_Integer) const", indices)
{
  const gp_Pnt aP = pnt(in);
  out.put(aP.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE(gp_Pnt, "Coord(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Pnt aP = pnt(in);
  double aX = 1.0, aY = 2.0, aZ = 3.0;
  aP.Coord(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_Pnt, "X() const", random) { out.put(pnt(in).X()); }

CMP_CASE(gp_Pnt, "Y() const", random) { out.put(pnt(in).Y()); }

CMP_CASE(gp_Pnt, "Z() const", random) { out.put(pnt(in).Z()); }

CMP_CASE(gp_Pnt, "XYZ() const", random) { emit(out, pnt(in).XYZ()); }

CMP_CASE(gp_Pnt, "Coord() const", random) { emit(out, pnt(in).Coord()); }

CMP_CASE(gp_Pnt, "ChangeCoord()", random)
{
  gp_Pnt aP = pnt(in);
  aP.ChangeCoord().SetY(in.real());
  aP.ChangeCoord().Multiply(in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "BaryCenter(Standard_Real, gp_Pnt, Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  const double anAlpha = in.real();
  const gp_Pnt anOther = pnt(in);
  const double aBeta = in.pick(5) == 0 ? -anAlpha : in.real();
  aP.BaryCenter(anAlpha, anOther, aBeta);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "IsEqual(gp_Pnt, Standard_Real) const", random)
{
  const gp_Pnt aP = pnt(in);
  gp_Pnt anOther = in.flag() ? aP : pnt(in);
  if (in.flag())
  {
    anOther.SetX(anOther.X() + in.ordinary() * 1e-7);
  }
  const double aTol = in.pick(3) == 0 ? 1e-7 : (in.flag() ? aP.Distance(anOther) : in.real());
  out.put(aP.IsEqual(anOther, aTol));
}

CMP_CASE(gp_Pnt, "Distance(gp_Pnt) const", random)
{
  const gp_Pnt aP = pnt(in);
  out.put(aP.Distance(pnt(in)));
}

CMP_CASE(gp_Pnt, "SquareDistance(gp_Pnt) const", random)
{
  const gp_Pnt aP = pnt(in);
  out.put(aP.SquareDistance(in.pick(5) == 0 ? aP : pnt(in)));
}

CMP_CASE(gp_Pnt, "Mirror(gp_Pnt)", random)
{
  gp_Pnt aP = pnt(in);
  aP.Mirror(pnt(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Mirror(gp_Pnt)", self)
{
  // The centre is the point itself (aliasing): the reference negates before it reads the centre.
  gp_Pnt aP = pnt(in);
  aP.Mirror(aP);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Mirrored(gp_Pnt) const", self)
{
  const gp_Pnt aP = pnt(in);
  emit(out, aP.Mirrored(aP));
}

CMP_CASE(gp_Pnt, "BaryCenter(Standard_Real, gp_Pnt, Standard_Real)", self)
{
  gp_Pnt aP = pnt(in);
  const double anAlpha = in.real();
  const double aBeta = in.real();
  aP.BaryCenter(anAlpha, aP, aBeta);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Translate(gp_Pnt, gp_Pnt)", self)
{
  gp_Pnt aP = pnt(in);
  const gp_Pnt anOther = pnt(in);
  if (in.flag())
  {
    aP.Translate(aP, anOther);
  }
  else
  {
    aP.Translate(anOther, aP);
  }
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Mirrored(gp_Pnt) const", random)
{
  const gp_Pnt aP = pnt(in);
  emit(out, aP.Mirrored(pnt(in)));
}

CMP_CASE(gp_Pnt, "Mirror(gp_Ax1)", random)
{
  gp_Pnt aP = pnt(in);
  aP.Mirror(ax1(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Mirrored(gp_Ax1) const", random)
{
  const gp_Pnt aP = pnt(in);
  emit(out, aP.Mirrored(ax1(in)));
}

CMP_CASE(gp_Pnt, "Mirror(gp_Ax2)", random)
{
  gp_Pnt aP = pnt(in);
  aP.Mirror(ax2(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Mirrored(gp_Ax2) const", random)
{
  const gp_Pnt aP = pnt(in);
  emit(out, aP.Mirrored(ax2(in)));
}

CMP_CASE(gp_Pnt, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  const gp_Ax1 anAxis = ax1(in);
  aP.Rotate(anAxis, in.angle());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aP.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Pnt, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Pnt aP = pnt(in);
  const gp_Pnt aCentre = pnt(in);
  aP.Scale(aCentre, in.real());
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Pnt aCentre = pnt(in);
  emit(out, aP.Scaled(aCentre, in.real()));
}

CMP_CASE(gp_Pnt, "Transform(gp_Trsf)", random)
{
  gp_Pnt aP = pnt(in);
  const gp_Trsf aT = trsf(in);
  out.put(static_cast<int>(aT.Form()));
  aP.Transform(aT);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Transformed(gp_Trsf) const", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Trsf aT = trsf(in);
  emit(out, aP.Transformed(aT));
}

CMP_CASE(gp_Pnt, "Translate(gp_Vec)", random)
{
  gp_Pnt aP = pnt(in);
  aP.Translate(vec(in));
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Translated(gp_Vec) const", random)
{
  const gp_Pnt aP = pnt(in);
  emit(out, aP.Translated(vec(in)));
}

CMP_CASE(gp_Pnt, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Pnt aP = pnt(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  aP.Translate(aP1, aP2);
  emit(out, aP);
}

CMP_CASE(gp_Pnt, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, aP.Translated(aP1, aP2));
}

CMP_CASE(gp_Pnt, "DumpJson(Standard_OStream, Standard_Integer) const", random) { dumpEverywhere(in, out, pnt(in), 1); }

CMP_CASE(gp_Pnt, "InitFromJson(Standard_SStream, Standard_Integer)", json)
{
  readRecord(in, out, "gp_Pnt", gp_Pnt(7.0, 8.0, 9.0));
}

CMP_CASE(gp_Pnt, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip)
{
  const gp_Pnt aP = pnt(in);
  std::stringstream aStream;
  aStream.precision(in.pick(3) == 0 ? 6 : 17);
  aStream << (in.flag() ? "" : "{");
  aP.DumpJson(aStream);
  aP.DumpJson(aStream);
  gp_Pnt aBack;
  int aPos = in.flag() ? 1 : 2;
  out.put(aBack.InitFromJson(aStream, aPos));
  out.put(aBack.InitFromJson(aStream, aPos));
  emit(out, aBack);
  out.put(aPos);
}

CMP_SIDE_END
