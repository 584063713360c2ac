// TKMath-lite comparison suite: JSON texts and streams for the DumpJson / InitFromJson cases.
//
// The texts are built from the draws with plain std::string code, so that both sides read exactly the
// same characters: numbers spelled in several ways (or not numbers at all), damaged names and brackets,
// truncated texts, embedded NULs, odd start positions. The text generators mention no gp type and live
// in namespace cmp; the drivers that dump into or read from gp objects are templates of the side.
#ifndef TKMathLite_Compare_JsonText_hxx
#define TKMathLite_Compare_JsonText_hxx

#include "harness/Compare_Build.hxx"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace cmp
{

//! A number as some writer might have spelled it, or something that is no number at all.
CMP_BUILDER inline std::string jsonNumber(In& in, double theValue)
{
  char aBuf[64];
  switch (in.pick(16))
  {
  case 0:
    std::snprintf(aBuf, sizeof(aBuf), "%.6g", theValue);
    return aBuf;
  case 1:
    std::snprintf(aBuf, sizeof(aBuf), "%a", theValue);
    return aBuf;
  case 2:
    std::snprintf(aBuf, sizeof(aBuf), " %.17g", theValue);
    return aBuf;
  case 3:
    std::snprintf(aBuf, sizeof(aBuf), "%.17gxyz", theValue);
    return aBuf;
  case 4:
  {
    static const char* const kOdd[] = {"inf", "-Infinity", "nan",  "NaN(0x12)", "-nan",    "",   "abc",
                                       "+1",  "1e",        "0x",   "1e400",     "-1e-400", ".5", "5.",
                                       " ",   "0X1P-2",    "  -0", "INF",       "1,5",     "--1"};
    return kOdd[in.pick(static_cast<int>(sizeof(kOdd) / sizeof(kOdd[0])))];
  }
  default:
    std::snprintf(aBuf, sizeof(aBuf), "%.17g", theValue);
    return aBuf;
  }
}

//! One `"Name": [a, b, c]` field, sometimes damaged (name, brackets, separators).
CMP_BUILDER inline std::string jsonField(In& in, const char* theName, const double theValues[3], bool theDamage)
{
  std::string aName = theName;
  std::string aOpen = "\": [", aSep1 = ", ", aSep2 = ", ", aClose = "]";
  if (theDamage)
  {
    switch (in.pick(9))
    {
    case 0:
      aName[0] = static_cast<char>(aName[0] + 32);
      break; // "location"
    case 1:
      aOpen = "\":[";
      break;
    case 2:
      aOpen = "\": ";
      break;
    case 3:
      aSep1 = ",";
      break;
    case 4:
      aSep2 = " ";
      break;
    case 5:
      aClose = "";
      break;
    case 6:
      aClose = "}";
      break;
    case 7:
      aOpen = "\": ]";
      break;
    default:
      aName += "X";
      break;
    }
  }
  return "\"" + aName + aOpen + jsonNumber(in, theValues[0]) + aSep1 + jsonNumber(in, theValues[1]) + aSep2 +
         jsonNumber(in, theValues[2]) + aClose;
}

//! Three values for a field: a location from the family, or direction-like triples (unit, null,
//! huge, NaN) so that the normalization after reading is reached in every way.
CMP_BUILDER inline void jsonTriple(In& in, bool theIsDirection, double theValues[3])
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
  case 0:
    theValues[0] = theValues[1] = theValues[2] = 0.0;
    break;
  case 1:
    theValues[0] = 1e300;
    theValues[1] = 0.0;
    theValues[2] = 1.0;
    break;
  case 2:
    theValues[0] = std::nan("");
    theValues[1] = 0.0;
    theValues[2] = 1.0;
    break;
  case 3:
    theValues[0] = HUGE_VAL;
    theValues[1] = 0.0;
    theValues[2] = 1.0;
    break;
  default:
    in.unit(theValues[0], theValues[1], theValues[2]);
    break;
  }
}

//! A text of theCount fields named theNames (after a prefix, before a suffix; one field sometimes
//! damaged or renamed, the whole text sometimes cut, holed by a NUL or short of a character), and
//! the 1-based position to read it from: mostly the start of the first field, also 0, -1, the end,
//! past the end and anywhere inside.
CMP_BUILDER inline std::string jsonFieldsText(In& in, const char* const* theNames, int theCount, int& thePos)
{
  static const char* const kPrefixes[] = {
      "", "", "", "{", "abc", ", ", "{\"gp_Ax\": {", "[", "\"Location\": [1, 2, 3], "};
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
  case 0:
    aText.resize(static_cast<std::size_t>(in.pick(static_cast<int>(aText.size()) + 1)));
    break;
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
  default:
    break;
  }
  thePos = static_cast<int>(aPrefix.size()) + 1;
  switch (in.pick(12))
  {
  case 0:
    thePos = 0;
    break;
  case 1:
    thePos = -1;
    break;
  case 2:
    thePos = static_cast<int>(aText.size());
    break;
  case 3:
    thePos = static_cast<int>(aText.size()) + 1;
    break;
  case 4:
    thePos = 1 + in.pick(static_cast<int>(aText.size()) + 2);
    break;
  case 5:
    thePos = 1;
    break;
  default:
    break;
  }
  return aText;
}

//! Sets up theStream's formatting from the draws: precision, float field, width, sign.
CMP_BUILDER inline void jsonFormat(In& in, std::ostream& theStream)
{
  switch (in.pick(6))
  {
  case 0:
    theStream << std::setprecision(17);
    break;
  case 1:
    theStream << std::setprecision(3);
    break;
  case 2:
    theStream << std::scientific;
    break;
  case 3:
    theStream << std::hexfloat;
    break;
  default:
    break;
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

//! A double printed so that it reads back exactly.
inline std::string jsonExact(double theValue)
{
  char aBuffer[64];
  std::snprintf(aBuffer, sizeof(aBuffer), "%.17g", theValue);
  return aBuffer;
}

//! A one-record text `"theName": [x, y, z]` for the reader: well formed, after ", ", other names,
//! truncated, malformed values, a NUL inside.
CMP_BUILDER inline std::string recordText(In& in, const std::string& theName)
{
  const std::string aGood =
      "\"" + theName + "\": [" + jsonExact(in.real()) + ", " + jsonExact(in.real()) + ", " + jsonExact(in.real()) + "]";
  switch (in.pick(12))
  {
  case 0:
    return ", " + aGood;
  case 1:
    return "\"gp_XYZ\": [1, 2, 3]";
  case 2:
    return aGood.substr(0, static_cast<size_t>(in.pick(static_cast<int>(aGood.size()) + 1)));
  case 3:
    return "\"" + theName + "\": [1, 2]";
  case 4:
    return "\"" + theName + "\": [1,2,3]";
  case 5:
    return "\"" + theName + "\": [abc, 2, 3]";
  case 6:
    return "\"" + theName + "\": [, 2, 3]";
  case 7:
    return "\"" + theName + "\": [0x1p-3, inf, -nan] tail";
  case 8:
    return "\"gp_XYZ\": [1, 2, 3], " + aGood;
  case 9:
  {
    std::string aCut = "\"" + theName + "\": [1, 2";
    aCut.push_back('\0');
    return aCut + ", 3]";
  }
  case 10:
    return "\"" + theName + "\": [ 1e400,  -1e-400, 2]]";
  default:
    return aGood;
  }
}

//! A start position in theText: 1 mostly, also before the text, at and past its end, inside it, and
//! at the second record when there is one.
CMP_BUILDER inline int recordPos(In& in, const std::string& theText)
{
  const int aLength = static_cast<int>(theText.size());
  switch (in.pick(8))
  {
  case 0:
    return in.pick(2) == 0 ? 0 : -1;
  case 1:
    return aLength + in.pick(2);
  case 2:
    return 1 + in.pick(aLength + 2);
  default:
  {
    const std::string::size_type aSecond = theText.find(", \"", 1);
    return (aSecond != std::string::npos && in.flag()) ? static_cast<int>(aSecond) + 1 : 1;
  }
  }
}

} // namespace cmp

namespace CMP_SIDE_NS
{

//! Reads a text of theCount fields (named theNames, see cmp::jsonFieldsText) into theA; emits the
//! result, the position and the object, also after a throw.
template <class Object>
void readFromText(cmp::In& in, cmp::Out& out, Object theA, const char* const* theNames, int theCount)
{
  int aPos = 0;
  const std::string aText = cmp::jsonFieldsText(in, theNames, theCount, aPos);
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
    emit(out, theA);
    out.put(aPos);
    throw;
  }
  out.put(isRead);
  out.put(aPos);
  emit(out, theA);
}

//! Dumps theA into streams of every kind: output-only, string streams holding text already (some of
//! it read, some behind a NUL), a failed one; twice sometimes. Emits the text and the read position.
template <class Object> void dumpIntoStreams(cmp::In& in, cmp::Out& out, const Object& theA)
{
  const int aKind = in.pick(11);
  const int aDepth = in.pick(3) == 0 ? in.integer() : -1;
  if (aKind == 0)
  {
    std::ostringstream aStream;
    cmp::jsonFormat(in, aStream);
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
  case 2:
    aStream << "{";
    break;
  case 3:
    aStream << "abc";
    break;
  case 4:
    aStream << "x, ";
    break;
  case 5:
  {
    aStream << "abcdef";
    char aSkip[8];
    aStream.read(aSkip, static_cast<std::streamsize>(1 + in.pick(6)));
    break;
  }
  case 6:
    aStream.write("ab\0cd", 5);
    break;
  case 7:
    aStream << "{\"a\": 1";
    break;
  case 8:
    aStream << "abc";
    aStream.setstate(std::ios::failbit);
    break;
  case 9:
    aStream << "}";
    break;
  default:
    break;
  }
  cmp::jsonFormat(in, aStream);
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

//! DumpJson into a string stream, then InitFromJson of the same text into a default object.
template <class Object> void roundTrip(cmp::In& in, cmp::Out& out, const Object& theA)
{
  std::stringstream aStream;
  const bool hasBrace = in.flag();
  if (hasBrace)
  {
    aStream << "{";
  }
  switch (in.pick(4))
  {
  case 0:
    aStream << std::setprecision(17);
    break;
  case 1:
    aStream << std::hexfloat;
    break;
  default:
    break;
  }
  theA.DumpJson(aStream);
  const std::string aText = aStream.str();
  out.text(aText);
  // Positions count characters, and "-nan" / "nan" depend on the compiler, not the code.
  const bool hasNaN = aText.find("nan") != std::string::npos;
  Object aRead;
  int aPos = hasBrace ? 2 : 1;
  bool isRead = false;
  try
  {
    isRead = aRead.InitFromJson(aStream, aPos);
  }
  catch (...)
  {
    emit(out, aRead);
    out.put(hasNaN ? -2 : aPos);
    throw;
  }
  out.put(isRead);
  out.put(hasNaN ? -2 : aPos);
  emit(out, aRead);
}

//! Writes theV's one-record JSON into a string stream (after a prefix, at a precision, twice) and
//! into an output-only stream theOutDumps times; emits both texts.
template <class Vector> void dumpEverywhere(cmp::In& in, cmp::Out& out, const Vector& theV, int theOutDumps)
{
  static const char* const kPrefixes[] = {"", "{", "x", ", ", "\"a\": 1"};
  const char* aPrefix = kPrefixes[in.pick(5)];
  const int aPrecision = in.pick(2) == 0 ? 6 : 17;
  std::stringstream aStream;
  aStream.precision(aPrecision);
  aStream << aPrefix;
  theV.DumpJson(aStream, in.pick(3) - 1);
  theV.DumpJson(aStream);
  out.text(aStream.str());
  std::ostringstream anOut;
  anOut.precision(aPrecision);
  anOut << aPrefix;
  for (int i = 0; i < theOutDumps; ++i)
  {
    theV.DumpJson(anOut);
  }
  out.text(anOut.str());
}

//! Reads a one-record text (cmp::recordText with theName, from cmp::recordPos) into theTarget, the
//! stream's read position sometimes moved on (it does not matter: the whole buffer is read); emits
//! the result, the object and the position, also after a Standard_Failure.
template <class Vector> void readRecord(cmp::In& in, cmp::Out& out, const std::string& theName, Vector theTarget)
{
  const std::string aText = cmp::recordText(in, theName);
  int aPos = cmp::recordPos(in, aText);
  std::stringstream aStream;
  aStream << aText;
  if (in.flag())
  {
    char aChar = 0;
    aStream.get(aChar);
  }
  try
  {
    out.put(theTarget.InitFromJson(aStream, aPos));
  }
  catch (const Standard_Failure&)
  {
    emit(out, theTarget);
    out.put(aPos);
    throw;
  }
  emit(out, theTarget);
  out.put(aPos);
}

} // namespace CMP_SIDE_NS

#endif
