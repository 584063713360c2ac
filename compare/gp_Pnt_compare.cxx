// TKMath-lite comparison cases of gp_Pnt against OCCT 7.6.3: every public member, on the harness families.
#include "harness/Compare_Build.hxx"

#include <cstdio>

#include <gp_Pnt.hxx>

CMP_SIDE_BEGIN

namespace
{

//! Writes theP's JSON record into several kinds of stream and emits the texts.
void dumpEverywhere(cmp::In& in, cmp::Out& out, const gp_Pnt& theP)
{
  static const char* const kPrefixes[] = {"", "{", "x", ", ", "\"a\": 1"};
  const char* aPrefix = kPrefixes[in.pick(5)];
  const int aPrecision = in.pick(2) == 0 ? 6 : 17;
  std::stringstream aStream;
  aStream.precision(aPrecision);
  aStream << aPrefix;
  theP.DumpJson(aStream, in.pick(3) - 1);
  theP.DumpJson(aStream);
  out.text(aStream.str());
  std::ostringstream anOut;
  anOut.precision(aPrecision);
  anOut << aPrefix;
  theP.DumpJson(anOut);
  out.text(anOut.str());
}

//! A double printed so that it reads back exactly.
std::string exact(double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%.17g", theValue);
  return aBuffer;
}

//! Record texts for the reader: well formed, after ", ", other names, truncated, malformed values.
std::string recordText(cmp::In& in, const std::string& theName)
{
  const std::string aGood = "\"" + theName + "\": [" + exact(in.real()) + ", " + exact(in.real()) + ", "
                          + exact(in.real()) + "]";
  switch (in.pick(12))
  {
    case 0: return ", " + aGood;
    case 1: return "\"gp_XYZ\": [1, 2, 3]";
    case 2: return aGood.substr(0, static_cast<size_t>(in.pick(static_cast<int>(aGood.size()) + 1)));
    case 3: return "\"" + theName + "\": [1, 2]";
    case 4: return "\"" + theName + "\": [1,2,3]";
    case 5: return "\"" + theName + "\": [abc, 2, 3]";
    case 6: return "\"" + theName + "\": [, 2, 3]";
    case 7: return "\"" + theName + "\": [0x1p-3, inf, -nan] tail";
    case 8: return "\"gp_XYZ\": [1, 2, 3], " + aGood;
    case 9: {
      std::string aCut = "\"" + theName + "\": [1, 2";
      aCut.push_back('\0');
      return aCut + ", 3]";
    }
    case 10: return "\"" + theName + "\": [ 1e400,  -1e-400, 2]]";
    default: return aGood;
  }
}

//! A start position: 1 mostly, also before the text, at and past its end, and inside it.
int recordPos(cmp::In& in, const std::string& theText)
{
  const int aLength = static_cast<int>(theText.size());
  switch (in.pick(8))
  {
    case 0: return in.pick(2) == 0 ? 0 : -1;
    case 1: return aLength + in.pick(2);
    case 2: return 1 + in.pick(aLength + 2);
    default: {
      const std::string::size_type aSecond = theText.find(", \"", 1);
      return (aSecond != std::string::npos && in.flag()) ? static_cast<int>(aSecond) + 1 : 1;
    }
  }
}

} // namespace

CMP_CASE(gp_Pnt, "gp_Pnt()", random)
{
  (void)in;
  emit(out, gp_Pnt());
}

CMP_CASE(gp_Pnt, "gp_Pnt(gp_XYZ)", random)
{
  emit(out, gp_Pnt(xyz(in)));
}

CMP_CASE(gp_Pnt, "gp_Pnt(Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  emit(out, gp_Pnt(aX, aY, aZ));
}

CMP_CASE(gp_Pnt, "SetCoord(Standard_Integer, Standard_Real)", indices)
{
  gp_Pnt aP = pnt(in);
  const int anIndex = in.index();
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
  out.put(aP.Coord(in.index()));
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

CMP_CASE(gp_Pnt, "X() const", random)
{
  out.put(pnt(in).X());
}

CMP_CASE(gp_Pnt, "Y() const", random)
{
  out.put(pnt(in).Y());
}

CMP_CASE(gp_Pnt, "Z() const", random)
{
  out.put(pnt(in).Z());
}

CMP_CASE(gp_Pnt, "XYZ() const", random)
{
  emit(out, pnt(in).XYZ());
}

CMP_CASE(gp_Pnt, "Coord() const", random)
{
  emit(out, pnt(in).Coord());
}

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

CMP_CASE(gp_Pnt, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  dumpEverywhere(in, out, pnt(in));
}

CMP_CASE(gp_Pnt, "InitFromJson(Standard_SStream, Standard_Integer)", json)
{
  const std::string aText = recordText(in, "gp_Pnt");
  int aPos = recordPos(in, aText);
  std::stringstream aStream;
  aStream << aText;
  if (in.flag())
  {
    char aChar = 0;
    aStream.get(aChar);
  }
  gp_Pnt aP(7.0, 8.0, 9.0);
  try
  {
    out.put(aP.InitFromJson(aStream, aPos));
  }
  catch (const Standard_Failure&)
  {
    emit(out, aP);
    out.put(aPos);
    throw;
  }
  emit(out, aP);
  out.put(aPos);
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
