// TKMath-lite comparison cases: gp_Ax1 against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

CMP_SIDE_BEGIN

//! A tolerance: zero, the library's usual ones, a draw of the family, a NaN or an infinity.
static double tolerance(cmp::In& in)
{
  switch (in.pick(9))
  {
    case 0: return 0.0;
    case 1: return 1e-12;
    case 2: return 1e-7;
    case 3: return 1e-3;
    case 4: return in.real();
    case 5: return std::fabs(in.ordinary());
    case 6: return in.pick(2) == 0 ? std::nan("") : HUGE_VAL;
    default: return 0.5 * std::fabs(in.ordinary());
  }
}

//! A second axis built to be coaxial with theA, or nearly: its location slides along theA's line
//! (sometimes off it by a hair), its direction is theA's, reversed, or tilted by a hair.
static gp_Ax1 nearlyCoaxial(cmp::In& in, const gp_Ax1& theA)
{
  const gp_Pnt& aP = theA.Location();
  const gp_Dir& aN = theA.Direction();
  const double aT = in.pick(3) == 0 ? 0.0 : in.ordinary();
  double aX = aP.X() + aT * aN.X();
  double aY = aP.Y() + aT * aN.Y();
  double aZ = aP.Z() + aT * aN.Z();
  switch (in.pick(4))
  {
    case 0: aX += 1e-9; break;
    case 1: aY -= 1e-5; break;
    default: break;
  }
  double aDX = aN.X(), aDY = aN.Y(), aDZ = aN.Z();
  switch (in.pick(5))
  {
    case 0: aDX = -aDX; aDY = -aDY; aDZ = -aDZ; break;
    case 1: aDX += 1e-13; break;
    case 2: aDZ += 1e-6; break;
    default: break;
  }
  return gp_Ax1(gp_Pnt(aX, aY, aZ), gp_Dir(aDX, aDY, aDZ));
}

static void emitChecked(cmp::Out& out, const gp_Ax1& theA) { emit(out, theA); }

CMP_CASE(gp_Ax1, "gp_Ax1()", random)
{
  (void)in;
  const gp_Ax1 anA;
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "gp_Ax1(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aD = dir(in);
  emit(out, gp_Ax1(aP, aD));
}

CMP_CASE(gp_Ax1, "SetDirection(gp_Dir)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.SetDirection(dir(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "SetLocation(gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.SetLocation(pnt(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Direction() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Direction());
}

CMP_CASE(gp_Ax1, "Location() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Location());
}

CMP_CASE(gp_Ax1, "IsCoaxial(gp_Ax1, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = ax1(in);
  const double anAng = tolerance(in);
  const double aLin  = tolerance(in);
  out.put(anA.IsCoaxial(aB, anAng, aLin));
}

CMP_CASE(gp_Ax1, "IsCoaxial(gp_Ax1, Standard_Real, Standard_Real) const", coaxial)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = nearlyCoaxial(in, anA);
  const double anAng = tolerance(in);
  const double aLin  = tolerance(in);
  out.put(anA.IsCoaxial(aB, anAng, aLin));
  out.put(aB.IsCoaxial(anA, anAng, aLin));
}

CMP_CASE(gp_Ax1, "IsNormal(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = ax1(in);
  out.put(anA.IsNormal(aB, tolerance(in)));
}

CMP_CASE(gp_Ax1, "IsOpposite(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = in.pick(2) == 0 ? anA.Reversed() : ax1(in);
  out.put(anA.IsOpposite(aB, tolerance(in)));
}

CMP_CASE(gp_Ax1, "IsParallel(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = in.pick(2) == 0 ? nearlyCoaxial(in, anA) : ax1(in);
  out.put(anA.IsParallel(aB, tolerance(in)));
}

CMP_CASE(gp_Ax1, "Angle(gp_Ax1) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 aB  = in.pick(3) == 0 ? nearlyCoaxial(in, anA) : ax1(in);
  out.put(anA.Angle(aB));
}

CMP_CASE(gp_Ax1, "Reverse()", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Reverse();
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Reversed() const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Reversed());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(pnt(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Pnt)", self)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(anA.Location());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Pnt) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(pnt(in)));
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax1)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(ax1(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax1)", self)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(anA);
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Ax1) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(ax1(in)));
}

CMP_CASE(gp_Ax1, "Mirror(gp_Ax2)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Mirror(ax2(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Mirrored(gp_Ax2) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Mirrored(ax2(in)));
}

CMP_CASE(gp_Ax1, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Ax1 anAxis = ax1(in);
  anA.Rotate(anAxis, in.angle());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, anA.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Ax1, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Pnt aP = pnt(in);
  anA.Scale(aP, in.real());
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Pnt aP = pnt(in);
  emit(out, anA.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax1, "Transform(gp_Trsf)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Transform(trsf(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Transformed(gp_Trsf) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Transformed(trsf(in)));
}

CMP_CASE(gp_Ax1, "Translate(gp_Vec)", random)
{
  gp_Ax1 anA = ax1(in);
  anA.Translate(vec(in));
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Translated(gp_Vec) const", random)
{
  const gp_Ax1 anA = ax1(in);
  emit(out, anA.Translated(vec(in)));
}

CMP_CASE(gp_Ax1, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Ax1 anA = ax1(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  anA.Translate(aP1, aP2);
  emit(out, anA);
}

CMP_CASE(gp_Ax1, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Ax1 anA = ax1(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, anA.Translated(aP1, aP2));
}

// JSON helpers of the axis cases (the same text in gp_Ax1/2/3_compare.cxx): texts built from the draws
// with plain std::string code, so that both sides read exactly the same characters.

//! A number as some writer might have spelled it, or something that is no number at all.
static std::string jsonNumber(cmp::In& in, double theValue)
{
  char aBuf[64];
  switch (in.pick(16))
  {
    case 0: std::snprintf(aBuf, sizeof(aBuf), "%.6g", theValue); return aBuf;
    case 1: std::snprintf(aBuf, sizeof(aBuf), "%a", theValue); return aBuf;
    case 2: std::snprintf(aBuf, sizeof(aBuf), " %.17g", theValue); return aBuf;
    case 3: std::snprintf(aBuf, sizeof(aBuf), "%.17gxyz", theValue); return aBuf;
    case 4: {
      static const char* const kOdd[] = {"inf", "-Infinity", "nan", "NaN(0x12)", "-nan", "", "abc",
                                         "+1", "1e", "0x", "1e400", "-1e-400", ".5", "5.", " ", "0X1P-2",
                                         "  -0", "INF", "1,5", "--1"};
      return kOdd[in.pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
    }
    default: std::snprintf(aBuf, sizeof(aBuf), "%.17g", theValue); return aBuf;
  }
}

//! One `"Name": [a, b, c]` field, sometimes damaged (name, brackets, separators).
static std::string jsonField(cmp::In& in, const char* theName, const double theValues[3], bool theDamage)
{
  std::string aName = theName;
  std::string aOpen = "\": [", aSep1 = ", ", aSep2 = ", ", aClose = "]";
  if (theDamage)
  {
    switch (in.pick(9))
    {
      case 0: aName[0] = static_cast<char>(aName[0] + 32); break; // "location"
      case 1: aOpen = "\":["; break;
      case 2: aOpen = "\": "; break;
      case 3: aSep1 = ","; break;
      case 4: aSep2 = " "; break;
      case 5: aClose = ""; break;
      case 6: aClose = "}"; break;
      case 7: aOpen = "\": ]"; break;
      default: aName += "X"; break;
    }
  }
  return "\"" + aName + aOpen + jsonNumber(in, theValues[0]) + aSep1 + jsonNumber(in, theValues[1]) + aSep2
         + jsonNumber(in, theValues[2]) + aClose;
}

//! Three values for a field: a location from the family, or direction-like triples (unit, null,
//! huge, NaN) so that the normalization after reading is reached in every way.
static void jsonTriple(cmp::In& in, bool theIsDirection, double theValues[3])
{
  if (!theIsDirection || in.pick(6) == 0)
  {
    theValues[0] = in.real();
    theValues[1] = in.real();
    theValues[2] = in.real();
    return;
  }
  switch (in.pick(8))
  {
    case 0: theValues[0] = theValues[1] = theValues[2] = 0.0; break;
    case 1: theValues[0] = 1e300; theValues[1] = 0.0; theValues[2] = 1.0; break;
    case 2: theValues[0] = std::nan(""); theValues[1] = 0.0; theValues[2] = 1.0; break;
    case 3: theValues[0] = HUGE_VAL; theValues[1] = 0.0; theValues[2] = 1.0; break;
    default: in.unit(theValues[0], theValues[1], theValues[2]); break;
  }
}

//! Reads a text made of theCount fields (named theNames) into theA, from a position that is mostly
//! the start of the first field; emits the result, the position and the frame, also after a throw.
template <class Axis>
static void readFromText(cmp::In& in, cmp::Out& out, Axis theA, const char* const* theNames, int theCount,
                         void (*theEmit)(cmp::Out&, const Axis&))
{
  static const char* const kPrefixes[] = {"", "", "", "{", "abc", ", ", "{\"gp_Ax\": {", "[", "\"Location\": [1, 2, 3], "};
  const std::string aPrefix = kPrefixes[in.pick(static_cast<int>(sizeof(kPrefixes) / sizeof(kPrefixes[0])))];
  const int aDamaged = in.pick(3) == 0 ? in.pick(theCount) : -1;
  std::string aText = aPrefix;
  for (int i = 0; i < theCount; ++i)
  {
    if (i > 0)
    {
      const int aSepKind = in.pick(12);
      aText += aSepKind == 0 ? "" : (aSepKind == 1 ? "; " : ", ");
    }
    double aValues[3];
    jsonTriple(in, i > 0, aValues);
    // Sometimes a field repeats the previous one or takes another's name.
    const char* aName = theNames[i];
    if (in.pick(20) == 0)
    {
      aName = theNames[in.pick(theCount)];
    }
    aText += jsonField(in, aName, aValues, i == aDamaged);
  }
  static const char* const kSuffixes[] = {"", "", "}", ", \"next\": [1, 2, 3]", "]"};
  aText += kSuffixes[in.pick(static_cast<int>(sizeof(kSuffixes) / sizeof(kSuffixes[0])))];
  switch (in.pick(10))
  {
    case 0: aText.resize(static_cast<std::size_t>(in.pick(static_cast<int>(aText.size()) + 1))); break;
    case 1:
      if (!aText.empty())
      {
        aText[static_cast<std::size_t>(in.pick(static_cast<int>(aText.size())))] = '\0';
      }
      break;
    case 2:
      if (!aText.empty())
      {
        aText.erase(static_cast<std::size_t>(in.pick(static_cast<int>(aText.size()))), 1);
      }
      break;
    default: break;
  }
  int aPos = static_cast<int>(aPrefix.size()) + 1;
  switch (in.pick(12))
  {
    case 0: aPos = 0; break;
    case 1: aPos = -1; break;
    case 2: aPos = static_cast<int>(aText.size()); break;
    case 3: aPos = static_cast<int>(aText.size()) + 1; break;
    case 4: aPos = 1 + in.pick(static_cast<int>(aText.size()) + 2); break;
    case 5: aPos = 1; break;
    default: break;
  }
  std::stringstream aStream;
  aStream.write(aText.data(), static_cast<std::streamsize>(aText.size()));
  if (in.pick(4) == 0)
  {
    // Text already read off the stream does not matter to the reader.
    char aSkip[4];
    aStream.read(aSkip, 3);
  }
  bool isRead = false;
  try
  {
    isRead = theA.InitFromJson(aStream, aPos);
  }
  catch (...)
  {
    theEmit(out, theA);
    out.put(aPos);
    throw;
  }
  out.put(isRead);
  out.put(aPos);
  theEmit(out, theA);
}

//! Sets up theStream's formatting from the draws: precision, float field, width, sign.
static void jsonFormat(cmp::In& in, std::ostream& theStream)
{
  switch (in.pick(6))
  {
    case 0: theStream << std::setprecision(17); break;
    case 1: theStream << std::setprecision(3); break;
    case 2: theStream << std::scientific; break;
    case 3: theStream << std::hexfloat; break;
    default: break;
  }
  if (in.pick(5) == 0)
  {
    theStream << std::showpos;
  }
  if (in.pick(5) == 0)
  {
    theStream << std::setw(12);
  }
}

//! Dumps theA into streams of every kind: output-only, string streams holding text already (some of
//! it read, some behind a NUL), a failed one; twice sometimes. Emits the text and the read position.
template <class Axis>
static void dumpIntoStreams(cmp::In& in, cmp::Out& out, const Axis& theA)
{
  const int aKind = in.pick(11);
  const int aDepth = in.pick(3) == 0 ? in.integer() : -1;
  if (aKind == 0)
  {
    std::ostringstream aStream;
    jsonFormat(in, aStream);
    theA.DumpJson(aStream, aDepth);
    if (in.flag())
    {
      theA.DumpJson(aStream);
    }
    out.text(aStream.str());
    return;
  }
  std::stringstream aStream;
  switch (aKind)
  {
    case 2: aStream << "{"; break;
    case 3: aStream << "abc"; break;
    case 4: aStream << "x, "; break;
    case 5: {
      aStream << "abcdef";
      char aSkip[8];
      aStream.read(aSkip, static_cast<std::streamsize>(1 + in.pick(6)));
      break;
    }
    case 6: aStream.write("ab\0cd", 5); break;
    case 7: aStream << "{\"a\": 1"; break;
    case 8: aStream << "abc"; aStream.setstate(std::ios::failbit); break;
    case 9: aStream << "}"; break;
    default: break;
  }
  jsonFormat(in, aStream);
  theA.DumpJson(aStream, aDepth);
  if (in.flag())
  {
    theA.DumpJson(aStream);
  }
  aStream.clear();
  const std::string aText = aStream.str();
  out.text(aText);
  // The read position counts characters, and "-nan" / "nan" depend on the compiler, not the code.
  const bool hasNaN = aText.find("nan") != std::string::npos;
  out.put(hasNaN ? -2 : static_cast<int>(aStream.tellg()));
}

//! DumpJson into a string stream, then InitFromJson of the same text into a default frame.
template <class Axis>
static void roundTrip(cmp::In& in, cmp::Out& out, const Axis& theA, void (*theEmit)(cmp::Out&, const Axis&))
{
  std::stringstream aStream;
  const bool hasBrace = in.flag();
  if (hasBrace)
  {
    aStream << "{";
  }
  switch (in.pick(4))
  {
    case 0: aStream << std::setprecision(17); break;
    case 1: aStream << std::hexfloat; break;
    default: break;
  }
  theA.DumpJson(aStream);
  const std::string aText = aStream.str();
  out.text(aText);
  // Positions count characters, and "-nan" / "nan" depend on the compiler, not the code.
  const bool hasNaN = aText.find("nan") != std::string::npos;
  Axis aRead;
  int aPos = hasBrace ? 2 : 1;
  bool isRead = false;
  try
  {
    isRead = aRead.InitFromJson(aStream, aPos);
  }
  catch (...)
  {
    theEmit(out, aRead);
    out.put(hasNaN ? -2 : aPos);
    throw;
  }
  out.put(isRead);
  out.put(hasNaN ? -2 : aPos);
  theEmit(out, aRead);
}

CMP_CASE(gp_Ax1, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  const gp_Ax1 anA = ax1(in);
  dumpIntoStreams(in, out, anA);
}

CMP_CASE(gp_Ax1, "InitFromJson(Standard_SStream, Standard_Integer)", texts)
{
  static const char* const kFields[] = {"Location", "Direction"};
  readFromText(in, out, ax1(in), kFields, 2, &emitChecked);
}

CMP_CASE(gp_Ax1, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip)
{
  roundTrip(in, out, ax1(in), &emitChecked);
}

CMP_SIDE_END
