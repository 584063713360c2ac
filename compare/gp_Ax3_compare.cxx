// TKMath-lite comparison cases: gp_Ax3 against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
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

//! theBase itself, reversed, or moved by a hair (inside or outside the 1e-12 angular threshold).
static gp_Dir nearDir(cmp::In& in, const gp_Dir& theBase)
{
  double aX = theBase.X(), aY = theBase.Y(), aZ = theBase.Z();
  if (in.flag())
  {
    aX = -aX;
    aY = -aY;
    aZ = -aZ;
  }
  static const double kHairs[] = {0.0, 0.0, 1e-7, -1e-7, 1e-5, 2e-6, 1e-16};
  const double aHair = kHairs[in.pick(7)];
  switch (in.pick(3))
  {
    case 0: aX += aHair; break;
    case 1: aY += aHair; break;
    default: aZ += aHair; break;
  }
  return gp_Dir(aX, aY, aZ);
}

//! A direction for the setters: near the frame's X, Y or main direction (every branch), or a draw.
static gp_Dir branchDir(cmp::In& in, const gp_Ax3& theFrame)
{
  switch (in.pick(5))
  {
    case 0: return nearDir(in, theFrame.XDirection());
    case 1: return nearDir(in, theFrame.YDirection());
    case 2: return nearDir(in, theFrame.Direction());
    default: return dir(in);
  }
}

//! A second frame whose location lies on this frame's plane (or by a hair off it), for IsCoplanar.
static gp_Pnt pointNearPlane(cmp::In& in, const gp_Ax3& theFrame)
{
  const gp_Pnt& aP = theFrame.Location();
  const gp_Dir& aX = theFrame.XDirection();
  const gp_Dir& aY = theFrame.YDirection();
  const gp_Dir& aN = theFrame.Direction();
  const double aU = in.ordinary(), aV = in.ordinary();
  static const double kOff[] = {0.0, 0.0, 1e-9, -1e-7, 1e-3};
  const double anOff = kOff[in.pick(5)];
  return gp_Pnt(aP.X() + aU * aX.X() + aV * aY.X() + anOff * aN.X(),
                aP.Y() + aU * aX.Y() + aV * aY.Y() + anOff * aN.Y(),
                aP.Z() + aU * aX.Z() + aV * aY.Z() + anOff * aN.Z());
}

static void emitChecked(cmp::Out& out, const gp_Ax3& theA) { emit(out, theA); }

//! A frame of either handedness, sometimes with only X or Y reversed.
static gp_Ax3 frame(cmp::In& in)
{
  gp_Ax3 aF = ax3(in);
  switch (in.pick(6))
  {
    case 0: aF.XReverse(); break;
    case 1: aF.YReverse(); break;
    default: break;
  }
  return aF;
}

CMP_CASE(gp_Ax3, "gp_Ax3()", random)
{
  (void)in;
  emit(out, gp_Ax3());
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Ax2)", random)
{
  const gp_Ax2 aF = ax2(in);
  emit(out, gp_Ax3(aF));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  const gp_Dir aX = in.pick(4) == 0 ? nearDir(in, aN) : dir(in);
  emit(out, gp_Ax3(aP, aN, aX));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir)", random)
{
  const gp_Pnt aP = pnt(in);
  const gp_Dir aN = dir(in);
  emit(out, gp_Ax3(aP, aN));
}

CMP_CASE(gp_Ax3, "gp_Ax3(gp_Pnt, gp_Dir)", branches)
{
  // Components built so that every comparison of magnitudes goes each way, with ties, zeros,
  // signed zeros and NaN; gp_Dir(1e300, ...) gives a null direction, which the constructor refuses.
  static const double kParts[] = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, 3.0, -3.0, 1e300};
  const int aCount = static_cast<int>(sizeof(kParts) / sizeof(kParts[0]));
  double aC[3];
  for (int i = 0; i < 3; ++i)
  {
    aC[i] = in.pick(12) == 0 ? in.real() : kParts[in.pick(aCount)];
  }
  const gp_Dir aN(aC[0], aC[1], aC[2]);
  emit(out, aN);
  emit(out, gp_Ax3(gp_Pnt(1., 2., 3.), aN));
}

CMP_CASE(gp_Ax3, "XReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.XReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "YReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.YReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "ZReverse()", random)
{
  gp_Ax3 aF = frame(in);
  aF.ZReverse();
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetAxis(gp_Ax1)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  aF.SetAxis(gp_Ax1(aP, branchDir(in, aF)));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetLocation(gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetLocation(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetXDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetXDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "SetYDirection(gp_Dir)", random)
{
  gp_Ax3 aF = frame(in);
  aF.SetYDirection(branchDir(in, aF));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Angle(gp_Ax3) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax3 aG = frame(in);
  out.put(aF.Angle(aG));
}

CMP_CASE(gp_Ax3, "Axis() const", random)
{
  emit(out, frame(in).Axis());
}

CMP_CASE(gp_Ax3, "Ax2() const", random)
{
  emit(out, frame(in).Ax2());
}

CMP_CASE(gp_Ax3, "Direction() const", random)
{
  emit(out, frame(in).Direction());
}

CMP_CASE(gp_Ax3, "Location() const", random)
{
  emit(out, frame(in).Location());
}

CMP_CASE(gp_Ax3, "XDirection() const", random)
{
  emit(out, frame(in).XDirection());
}

CMP_CASE(gp_Ax3, "YDirection() const", random)
{
  emit(out, frame(in).YDirection());
}

CMP_CASE(gp_Ax3, "Direct() const", random)
{
  out.put(frame(in).Direct());
}

CMP_CASE(gp_Ax3, "IsCoplanar(gp_Ax3, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax3 aG = in.pick(2) == 0 ? gp_Ax3(pointNearPlane(in, aF), nearDir(in, aF.Direction())) : frame(in);
  const double aLin = tolerance(in);
  const double anAng = tolerance(in);
  out.put(aF.IsCoplanar(aG, aLin, anAng));
}

CMP_CASE(gp_Ax3, "IsCoplanar(gp_Ax1, Standard_Real, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax1 anA = in.pick(2) == 0 ? gp_Ax1(pointNearPlane(in, aF), nearDir(in, aF.XDirection())) : ax1(in);
  const double aLin = tolerance(in);
  const double anAng = tolerance(in);
  out.put(aF.IsCoplanar(anA, aLin, anAng));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(pnt(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirror(gp_Pnt)", self)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(aF.Location());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Pnt) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(pnt(in)));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax1)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(ax1(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax1)", self)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(aF.Axis());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Ax1) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(ax1(in)));
}

CMP_CASE(gp_Ax3, "Mirror(gp_Ax2)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Mirror(ax2(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Mirrored(gp_Ax2) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Mirrored(ax2(in)));
}

CMP_CASE(gp_Ax3, "Rotate(gp_Ax1, Standard_Real)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Ax1 anAxis = ax1(in);
  aF.Rotate(anAxis, in.angle());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Rotated(gp_Ax1, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Ax1 anAxis = ax1(in);
  emit(out, aF.Rotated(anAxis, in.angle()));
}

CMP_CASE(gp_Ax3, "Scale(gp_Pnt, Standard_Real)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  aF.Scale(aP, in.real());
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Scaled(gp_Pnt, Standard_Real) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Pnt aP = pnt(in);
  emit(out, aF.Scaled(aP, in.real()));
}

CMP_CASE(gp_Ax3, "Transform(gp_Trsf)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Transform(trsf(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Transformed(gp_Trsf) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Transformed(trsf(in)));
}

CMP_CASE(gp_Ax3, "Translate(gp_Vec)", random)
{
  gp_Ax3 aF = frame(in);
  aF.Translate(vec(in));
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Translated(gp_Vec) const", random)
{
  const gp_Ax3 aF = frame(in);
  emit(out, aF.Translated(vec(in)));
}

CMP_CASE(gp_Ax3, "Translate(gp_Pnt, gp_Pnt)", random)
{
  gp_Ax3 aF = frame(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  aF.Translate(aP1, aP2);
  emit(out, aF);
}

CMP_CASE(gp_Ax3, "Translated(gp_Pnt, gp_Pnt) const", random)
{
  const gp_Ax3 aF = frame(in);
  const gp_Pnt aP1 = pnt(in);
  const gp_Pnt aP2 = pnt(in);
  emit(out, aF.Translated(aP1, aP2));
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

CMP_CASE(gp_Ax3, "DumpJson(Standard_OStream, Standard_Integer) const", streams)
{
  const gp_Ax3 aF = frame(in);
  dumpIntoStreams(in, out, aF);
}

CMP_CASE(gp_Ax3, "InitFromJson(Standard_SStream, Standard_Integer)", texts)
{
  static const char* const kFields[] = {"Location", "Direction", "XDirection", "YDirection"};
  readFromText(in, out, frame(in), kFields, 4, &emitChecked);
}

CMP_CASE(gp_Ax3, "InitFromJson(Standard_SStream, Standard_Integer)", roundtrip)
{
  roundTrip(in, out, frame(in), &emitChecked);
}

CMP_SIDE_END
