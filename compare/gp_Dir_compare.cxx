// TKMath-lite comparison cases of gp_Dir against OCCT 7.6.3: every public member, on the harness families.
#include "harness/Compare_Build.hxx"
#include "harness/Compare_JsonText.hxx"

#include <gp_Dir.hxx>

CMP_SIDE_BEGIN

namespace
{

//! The cosine at which gp_Dir::Angle switches between acos and asin (about cos(pi/4)).
const double kSwitchCos = 0.70710678118655;

//! A second direction related to theD: equal, opposite, a hair away, at the acos/asin switch,
//! orthogonal, or independent, so that every branch of the angle computation is taken.
CMP_BUILDER gp_Dir relatedDir(cmp::In& in, const gp_Dir& theD)
{
  switch (in.pick(8))
  {
  case 0:
    return theD;
  case 1:
    return theD.Reversed();
  case 2:
    return gp_Dir(theD.X() + in.ordinary() * 1e-9, theD.Y(), theD.Z() - in.ordinary() * 1e-17);
  case 3:
  {
    // a unit vector at cosine ~ +-kSwitchCos to (1, 0, 0), a few ulps either side
    double aCos = kSwitchCos;
    for (int aStep = in.pick(5) - 2; aStep != 0; aStep += (aStep > 0 ? -1 : 1))
    {
      aCos = std::nextafter(aCos, aStep > 0 ? 2.0 : 0.0);
    }
    if (in.flag())
    {
      aCos = -aCos;
    }
    return gp_Dir(aCos, std::sqrt(1.0 - aCos * aCos), 0.0);
  }
  case 4:
  {
    gp_Dir anOther = dir(in);
    if (!theD.IsParallel(anOther, 1e-6))
    {
      return theD.Crossed(anOther);
    }
    return anOther;
  }
  default:
    return dir(in);
  }
}

//! The direction to compare against: (1, 0, 0) when the related one was built near the switch.
CMP_BUILDER gp_Dir baseDir(cmp::In& in)
{
  if (in.pick(4) == 0)
  {
    return gp_Dir(1.0, 0.0, 0.0);
  }
  return dir(in);
}

//! A direction holding the raw triple read from a record, not normalised (may be null or special).
CMP_BUILDER gp_Dir rawDir(cmp::In& in)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  std::stringstream aText;
  aText.precision(17);
  aText << "\"gp_Dir\": [" << cmp::jsonExact(aX) << ", " << cmp::jsonExact(aY) << ", " << cmp::jsonExact(aZ) << "]";
  gp_Dir aD;
  int aPos = 1;
  aD.InitFromJson(aText, aPos);
  return aD;
}

} // namespace

CMP_CASE(gp_Dir, "gp_Dir()", random)
{
  (void)in;
  emit(out, gp_Dir());
}

CMP_CASE(gp_Dir, "gp_Dir(gp_Vec)", random) { emit(out, gp_Dir(vec(in))); }

CMP_CASE(gp_Dir, "gp_Dir(gp_XYZ)", random) { emit(out, gp_Dir(xyz(in))); }

CMP_CASE(gp_Dir, "gp_Dir(Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  emit(out, gp_Dir(aX, aY, aZ));
}

CMP_CASE(gp_Dir, "gp_Dir(Standard_Real, Standard_Real, Standard_Real)", zero)
{
  // Lengths around Resolution(): sqrt of the sum of squares underflows for tiny components.
  static const double kParts[] = {0.0, -0.0, 1e-160, 1.5e-154, 1e-300, 2.2250738585072014e-308, 1.0};
  const double aX = kParts[in.pick(7)], aY = kParts[in.pick(7)], aZ = kParts[in.pick(7)];
  emit(out, gp_Dir(aX, aY, aZ));
}

CMP_CASE(gp_Dir, "SetCoord(Standard_Integer, Standard_Real)", indices)
{
  gp_Dir aD = dir(in);
  const int anIndex = in.index();
  const double aValue = in.pick(4) == 0 ? 0.0 : in.real();
  if (in.pick(4) == 0)
  {
    aD = gp_Dir(0.0, 0.0, 1.0);
  }
  aD.SetCoord(anIndex, aValue);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "SetCoord(Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_Dir aD = dir(in);
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  aD.SetCoord(aX, aY, aZ);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "SetX(Standard_Real)", random)
{
  gp_Dir aD = in.pick(4) == 0 ? gp_Dir(1.0, 0.0, 0.0) : dir(in);
  aD.SetX(in.pick(4) == 0 ? 0.0 : in.real());
  emit(out, aD);
}

CMP_CASE(gp_Dir, "SetY(Standard_Real)", random)
{
  gp_Dir aD = in.pick(4) == 0 ? gp_Dir(0.0, 1.0, 0.0) : dir(in);
  aD.SetY(in.pick(4) == 0 ? 0.0 : in.real());
  emit(out, aD);
}

CMP_CASE(gp_Dir, "SetZ(Standard_Real)", random)
{
  gp_Dir aD = in.pick(4) == 0 ? gp_Dir(0.0, 0.0, 1.0) : dir(in);
  aD.SetZ(in.pick(4) == 0 ? 0.0 : in.real());
  emit(out, aD);
}

CMP_CASE(gp_Dir, "SetXYZ(gp_XYZ)", random)
{
  gp_Dir aD = dir(in);
  aD.SetXYZ(xyz(in));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Coord(Standard_Integer) const", indices)
{
  const gp_Dir aD = dir(in);
  out.put(aD.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE(gp_Dir, "Coord(Standard_Integer) const", local)
{
  // Built in the case, as a user's local: see gp_XYZ's case of the same family.
  double aX = 0.0, aY = 0.0, aZ = 0.0;
  in.unit(aX, aY, aZ);
  const gp_Dir aD(aX, aY, aZ);
  out.put(aD.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE(gp_Dir, "Coord(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_Dir aD = dir(in);
  double aX = 1.0, aY = 2.0, aZ = 3.0;
  aD.Coord(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_Dir, "X() const", random) { out.put(dir(in).X()); }

CMP_CASE(gp_Dir, "Y() const", random) { out.put(dir(in).Y()); }

CMP_CASE(gp_Dir, "Z() const", random) { out.put(dir(in).Z()); }

CMP_CASE(gp_Dir, "XYZ() const", random) { emit(out, dir(in).XYZ()); }

CMP_CASE(gp_Dir, "IsEqual(gp_Dir, Standard_Real) const", random)
{
  const gp_Dir aD = baseDir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  out.put(aD.IsEqual(anOther, in.pick(2) == 0 ? 1e-9 : in.angle()));
}

CMP_CASE(gp_Dir, "IsNormal(gp_Dir, Standard_Real) const", random)
{
  const gp_Dir aD = baseDir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  out.put(aD.IsNormal(anOther, in.pick(2) == 0 ? 1e-9 : in.angle()));
}

CMP_CASE(gp_Dir, "IsOpposite(gp_Dir, Standard_Real) const", random)
{
  const gp_Dir aD = baseDir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  out.put(aD.IsOpposite(anOther, in.pick(2) == 0 ? 1e-9 : in.angle()));
}

CMP_CASE(gp_Dir, "IsParallel(gp_Dir, Standard_Real) const", random)
{
  const gp_Dir aD = baseDir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  out.put(aD.IsParallel(anOther, in.pick(2) == 0 ? 1e-9 : in.angle()));
}

CMP_CASE(gp_Dir, "Angle(gp_Dir) const", random)
{
  const gp_Dir aD = baseDir(in);
  out.put(aD.Angle(relatedDir(in, aD)));
}

CMP_CASE(gp_Dir, "Angle(gp_Dir) const", raw)
{
  const gp_Dir aD = rawDir(in);
  const gp_Dir anOther = in.flag() ? rawDir(in) : dir(in);
  out.put(aD.Angle(anOther));
}

CMP_CASE(gp_Dir, "AngleWithRef(gp_Dir, gp_Dir) const", random)
{
  const gp_Dir aD = baseDir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  gp_Dir aRef = dir(in);
  if (in.flag() && !aD.IsParallel(anOther, 1e-6))
  {
    aRef = aD.Crossed(anOther);
    if (in.flag())
    {
      aRef.Reverse();
    }
  }
  out.put(aD.AngleWithRef(anOther, aRef));
}

CMP_CASE(gp_Dir, "AngleWithRef(gp_Dir, gp_Dir) const", raw)
{
  const gp_Dir aD = rawDir(in);
  const gp_Dir anOther = in.flag() ? rawDir(in) : dir(in);
  const gp_Dir aRef = in.flag() ? rawDir(in) : dir(in);
  out.put(aD.AngleWithRef(anOther, aRef));
}

CMP_CASE(gp_Dir, "Cross(gp_Dir)", random)
{
  gp_Dir aD = dir(in);
  aD.Cross(relatedDir(in, aD));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "operator^=(gp_Dir)", random)
{
  gp_Dir aD = dir(in);
  aD ^= relatedDir(in, aD);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Crossed(gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  emit(out, aD.Crossed(relatedDir(in, aD)));
}

CMP_CASE(gp_Dir, "operator^(gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  emit(out, aD ^ relatedDir(in, aD));
}

CMP_CASE(gp_Dir, "CrossCross(gp_Dir, gp_Dir)", random)
{
  gp_Dir aD = dir(in);
  const gp_Dir aD1 = in.flag() ? aD : dir(in);
  const gp_Dir aD2 = relatedDir(in, aD1);
  aD.CrossCross(aD1, aD2);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "CrossCrossed(gp_Dir, gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  const gp_Dir aD1 = in.flag() ? aD : dir(in);
  const gp_Dir aD2 = relatedDir(in, aD1);
  emit(out, aD.CrossCrossed(aD1, aD2));
}

CMP_CASE(gp_Dir, "Dot(gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  out.put(aD.Dot(relatedDir(in, aD)));
}

CMP_CASE(gp_Dir, "operator*(gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  out.put(aD * relatedDir(in, aD));
}

CMP_CASE(gp_Dir, "DotCross(gp_Dir, gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  const gp_Dir aD1 = dir(in);
  const gp_Dir aD2 = relatedDir(in, aD1);
  out.put(aD.DotCross(aD1, aD2));
}

CMP_CASE(gp_Dir, "Reverse()", random)
{
  gp_Dir aD = dir(in);
  aD.Reverse();
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Reversed() const", random) { emit(out, dir(in).Reversed()); }

CMP_CASE(gp_Dir, "operator-() const", random) { emit(out, -dir(in)); }

CMP_CASE(gp_Dir, "Mirror(gp_Dir)", random)
{
  gp_Dir aD = dir(in);
  aD.Mirror(relatedDir(in, aD));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Mirror(gp_Dir)", raw)
{
  gp_Dir aD = dir(in);
  aD.Mirror(rawDir(in));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Mirror(gp_Dir)", self)
{
  // The line is the direction itself (aliasing).
  gp_Dir aD = in.flag() ? rawDir(in) : dir(in);
  aD.Mirror(aD);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "CrossCross(gp_Dir, gp_Dir)", self)
{
  gp_Dir aD = dir(in);
  const gp_Dir anOther = relatedDir(in, aD);
  if (in.flag())
  {
    aD.CrossCross(aD, anOther);
  }
  else
  {
    aD.CrossCross(anOther, aD);
  }
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Mirrored(gp_Dir) const", random)
{
  const gp_Dir aD = dir(in);
  emit(out, aD.Mirrored(relatedDir(in, aD)));
}

CMP_CASE(gp_Dir, "Mirror(gp_Ax1)", random)
{
  // OCCT 7.6.3 uses the axis' Y in place of its Z here: axes with Y != Z show it.
  gp_Dir aD = dir(in);
  aD.Mirror(ax1(in));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Mirrored(gp_Ax1) const", random)
{
  const gp_Dir aD = dir(in);
  emit(out, aD.Mirrored(ax1(in)));
}

CMP_CASE(gp_Dir, "Mirror(gp_Ax2)", random)
{
  gp_Dir aD = dir(in);
  aD.Mirror(ax2(in));
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Mirrored(gp_Ax2) const", random)
{
  const gp_Dir aD = dir(in);
  emit(out, aD.Mirrored(ax2(in)));
}

CMP_CASE(gp_Dir, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Dir aD = dir(in);
  const gp_Ax1 anAxis = ax1(in);
  aD.Rotate(anAxis, in.angle());
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Dir aD = dir(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aD.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Dir, "Transform(gp_Trsf)", random)
{
  gp_Dir aD = dir(in);
  const gp_Trsf aT = trsf(in);
  out.put(static_cast<int>(aT.Form()));
  aD.Transform(aT);
  emit(out, aD);
}

CMP_CASE(gp_Dir, "Transformed(gp_Trsf) const", random)
{
  const gp_Dir aD = dir(in);
  const gp_Trsf aT = trsf(in);
  emit(out, aD.Transformed(aT));
}

CMP_CASE(gp_Dir, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, in.pick(3) == 0 ? rawDir(in) : dir(in), 1);
}

CMP_CASE(gp_Dir, "InitFromJson(Standard_SStream, Standard_Integer)", json)
{
  readRecord(in, out, "gp_Dir", gp_Dir(0.0, 0.0, 1.0));
}

CMP_CASE(gp_Dir, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip)
{
  const gp_Dir aD = in.flag() ? rawDir(in) : dir(in);
  std::stringstream aStream;
  aStream.precision(in.pick(3) == 0 ? 6 : 17);
  aD.DumpJson(aStream);
  aD.DumpJson(aStream);
  gp_Dir aBack;
  int aPos = 1;
  out.put(aBack.InitFromJson(aStream, aPos));
  out.put(aBack.InitFromJson(aStream, aPos));
  emit(out, aBack);
  out.put(aPos);
}

CMP_SIDE_END
