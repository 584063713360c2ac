// TKMath-lite comparison cases: gp_XYZ against OCCT 7.6.3, every public member.
#include "harness/Compare_Build.hxx"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include <gp_Mat.hxx>
#include <gp_XYZ.hxx>

CMP_SIDE_BEGIN

//! A tolerance for IsEqual: zero, small, a draw of the family (may be negative, inf or NaN).
CMP_BUILDER static double xyzTolerance(cmp::In& in)
{
  switch (in.pick(6))
  {
  case 0:
    return 0.0;
  case 1:
    return 1e-7;
  case 2:
    return std::fabs(in.ordinary());
  case 3:
    return in.pick(2) == 0 ? std::nan("") : HUGE_VAL;
  default:
    return in.real();
  }
}

//! A second triple: a draw, or the first one nudged so that the tolerance test is tight.
CMP_BUILDER static gp_XYZ nearXYZ(cmp::In& in, const gp_XYZ& theV, const double theTol)
{
  if (in.pick(3) != 0)
  {
    return xyz(in);
  }
  gp_XYZ aW = theV;
  const int anIndex = 1 + in.pick(3);
  const double aShift = in.pick(2) == 0 ? theTol : std::nextafter(theTol, HUGE_VAL);
  aW.SetCoord(anIndex, theV.Coord(anIndex) + (in.flag() ? aShift : -aShift));
  return aW;
}

CMP_CASE(gp_XYZ, "gp_XYZ()", random)
{
  (void)in;
  emit(out, gp_XYZ());
}

CMP_CASE(gp_XYZ, "gp_XYZ(Standard_Real, Standard_Real, Standard_Real)", random)
{
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  emit(out, gp_XYZ(aX, aY, aZ));
}

CMP_CASE(gp_XYZ, "SetCoord(Standard_Real, Standard_Real, Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  const double aX = in.real(), aY = in.real(), aZ = in.real();
  aV.SetCoord(aX, aY, aZ);
  emit(out, aV);
}

CMP_CASE_N(gp_XYZ, "SetCoord(Standard_Integer, Standard_Real)", indices, 400)
{
  gp_XYZ aV = xyz(in);
  const int anIndex = validIndexWhenUnchecked(in.index());
  const double aValue = in.real();
  aV.SetCoord(anIndex, aValue);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetX(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV.SetX(in.real());
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "SetY(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV.SetY(in.real());
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "SetZ(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV.SetZ(in.real());
  emit(out, aV);
}

CMP_CASE_N(gp_XYZ, "Coord(Standard_Integer) const", indices, 400)
{
  const gp_XYZ aV = xyz(in);
  out.put(aV.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE_N(gp_XYZ, "Coord(Standard_Integer) const", local, 400)
{
  // The object built in the case from its draws, so that it can live in registers as a user's local does: there
  // OCCT's read past x for indices 2 and 3 is undefined behaviour (compare/tools/matrix_known.txt).
  const double aX = in.real();
  const double aY = in.real();
  const double aZ = in.real();
  const gp_XYZ aV(aX, aY, aZ);
  out.put(aV.Coord(validIndexWhenUnchecked(in.index())));
}

CMP_CASE_N(gp_XYZ, "ChangeCoord(Standard_Integer)", indices, 400)
{
  gp_XYZ aV = xyz(in);
  const int anIndex = validIndexWhenUnchecked(in.index());
  const double aValue = in.real();
  aV.ChangeCoord(anIndex) = aValue;
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "Coord(Standard_Real, Standard_Real, Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  double aX = 1.0, aY = 2.0, aZ = 3.0;
  aV.Coord(aX, aY, aZ);
  out.put(aX);
  out.put(aY);
  out.put(aZ);
}

CMP_CASE(gp_XYZ, "GetData() const", random)
{
  const gp_XYZ aV = xyz(in);
  const double* aData = aV.GetData();
  out.put(aData[0]);
  out.put(aData[1]);
  out.put(aData[2]);
}

CMP_CASE(gp_XYZ, "ChangeData()", random)
{
  gp_XYZ aV = xyz(in);
  double* aData = aV.ChangeData();
  aData[in.pick(3)] = in.real();
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "X() const", random) { out.put(xyz(in).X()); }
CMP_CASE(gp_XYZ, "Y() const", random) { out.put(xyz(in).Y()); }
CMP_CASE(gp_XYZ, "Z() const", random) { out.put(xyz(in).Z()); }
CMP_CASE(gp_XYZ, "Modulus() const", random) { out.put(xyz(in).Modulus()); }
CMP_CASE(gp_XYZ, "SquareModulus() const", random) { out.put(xyz(in).SquareModulus()); }

CMP_CASE(gp_XYZ, "IsEqual(gp_XYZ, Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  const double aTol = xyzTolerance(in);
  const gp_XYZ aW = nearXYZ(in, aV, aTol);
  out.put(aV.IsEqual(aW, aTol));
}

CMP_CASE(gp_XYZ, "IsEqual(gp_XYZ, Standard_Real) const", ties)
{
  // Identical and exactly-at-tolerance inputs, where the inclusive bound matters.
  const gp_XYZ aV = xyz(in);
  const double aTol = in.pick(2) == 0 ? 0.0 : 0.5;
  gp_XYZ aW = aV;
  if (in.flag())
  {
    aW.SetCoord(1 + in.pick(3), aV.Coord(1 + in.pick(3)) + aTol);
  }
  out.put(aV.IsEqual(aW, aTol));
  out.put(aW.IsEqual(aV, aTol));
}

CMP_CASE(gp_XYZ, "Add(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Add(xyz(in));
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator+=(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV += xyz(in);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Added(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Added(xyz(in)));
}
CMP_CASE(gp_XYZ, "operator+(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV + xyz(in));
}

CMP_CASE(gp_XYZ, "Cross(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Cross(xyz(in));
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Cross(gp_XYZ)", self)
{
  gp_XYZ aV = xyz(in);
  aV.Cross(aV);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator^=(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV ^= xyz(in);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Crossed(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Crossed(xyz(in)));
}
CMP_CASE(gp_XYZ, "operator^(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV ^ xyz(in));
}
CMP_CASE(gp_XYZ, "CrossMagnitude(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  out.put(aV.CrossMagnitude(xyz(in)));
}
CMP_CASE(gp_XYZ, "CrossSquareMagnitude(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  out.put(aV.CrossSquareMagnitude(xyz(in)));
}

CMP_CASE(gp_XYZ, "CrossCross(gp_XYZ, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const gp_XYZ aA = xyz(in), aB = xyz(in);
  aV.CrossCross(aA, aB);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "CrossCross(gp_XYZ, gp_XYZ)", self)
{
  gp_XYZ aV = xyz(in);
  const gp_XYZ aB = xyz(in);
  if (in.flag())
  {
    aV.CrossCross(aV, aB);
  }
  else
  {
    aV.CrossCross(aB, aV);
  }
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "CrossCrossed(gp_XYZ, gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  const gp_XYZ aA = xyz(in), aB = xyz(in);
  emit(out, aV.CrossCrossed(aA, aB));
}

CMP_CASE(gp_XYZ, "Divide(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Divide(in.real());
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator/=(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV /= in.real();
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Divided(Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Divided(in.real()));
}
CMP_CASE(gp_XYZ, "operator/(Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV / in.real());
}

CMP_CASE(gp_XYZ, "Dot(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  out.put(aV.Dot(xyz(in)));
}
CMP_CASE(gp_XYZ, "operator*(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  out.put(aV * xyz(in));
}
CMP_CASE(gp_XYZ, "DotCross(gp_XYZ, gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  const gp_XYZ aA = xyz(in), aB = xyz(in);
  out.put(aV.DotCross(aA, aB));
}

CMP_CASE(gp_XYZ, "Multiply(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Multiply(in.real());
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator*=(Standard_Real)", random)
{
  gp_XYZ aV = xyz(in);
  aV *= in.real();
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Multiply(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Multiply(xyz(in));
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator*=(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV *= xyz(in);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Multiply(gp_Mat)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Multiply(mat(in));
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator*=(gp_Mat)", random)
{
  gp_XYZ aV = xyz(in);
  aV *= mat(in);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Multiplied(Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Multiplied(in.real()));
}
CMP_CASE(gp_XYZ, "operator*(Standard_Real) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV * in.real());
}
CMP_CASE(gp_XYZ, "Multiplied(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Multiplied(xyz(in)));
}
CMP_CASE(gp_XYZ, "Multiplied(gp_Mat) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Multiplied(mat(in)));
}
CMP_CASE(gp_XYZ, "operator*(gp_Mat) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV * mat(in));
}

CMP_CASE(gp_XYZ, "Normalize()", random)
{
  gp_XYZ aV = xyz(in);
  aV.Normalize();
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Normalize()", zero)
{
  // Null, denormal and DBL_MIN-sized vectors straddle the Resolution() bound.
  const double kTiny[] = {0.0, -0.0, 4.9e-324, 1e-310, 2.2250738585072014e-308, 1e-154, 1e-160};
  gp_XYZ aV(kTiny[in.pick(7)], kTiny[in.pick(7)], kTiny[in.pick(7)]);
  aV.Normalize();
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Normalized() const", random) { emit(out, xyz(in).Normalized()); }
CMP_CASE(gp_XYZ, "Normalized() const", zero)
{
  const double kTiny[] = {0.0, -0.0, 4.9e-324, 1e-310, 2.2250738585072014e-308, 1e-154, 1e-160};
  const gp_XYZ aV(kTiny[in.pick(7)], kTiny[in.pick(7)], kTiny[in.pick(7)]);
  emit(out, aV.Normalized());
}

CMP_CASE(gp_XYZ, "Reverse()", random)
{
  gp_XYZ aV = xyz(in);
  aV.Reverse();
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Reversed() const", random) { emit(out, xyz(in).Reversed()); }
CMP_CASE(gp_XYZ, "Subtract(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV.Subtract(xyz(in));
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "operator-=(gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  aV -= xyz(in);
  emit(out, aV);
}
CMP_CASE(gp_XYZ, "Subtracted(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV.Subtracted(xyz(in)));
}
CMP_CASE(gp_XYZ, "operator-(gp_XYZ) const", random)
{
  const gp_XYZ aV = xyz(in);
  emit(out, aV - xyz(in));
}

CMP_CASE(gp_XYZ, "SetLinearForm(Standard_Real, gp_XYZ, Standard_Real, gp_XYZ, Standard_Real, gp_XYZ, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const double a1 = in.real(), a2 = in.real(), a3 = in.real();
  const gp_XYZ v1 = xyz(in), v2 = xyz(in), v3 = xyz(in), v4 = xyz(in);
  aV.SetLinearForm(a1, v1, a2, v2, a3, v3, v4);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetLinearForm(Standard_Real, gp_XYZ, Standard_Real, gp_XYZ, Standard_Real, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const double a1 = in.real(), a2 = in.real(), a3 = in.real();
  const gp_XYZ v1 = xyz(in), v2 = xyz(in), v3 = xyz(in);
  aV.SetLinearForm(a1, v1, a2, v2, a3, v3);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetLinearForm(Standard_Real, gp_XYZ, Standard_Real, gp_XYZ, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const double a1 = in.real(), a2 = in.real();
  const gp_XYZ v1 = xyz(in), v2 = xyz(in), v3 = xyz(in);
  aV.SetLinearForm(a1, v1, a2, v2, v3);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetLinearForm(Standard_Real, gp_XYZ, Standard_Real, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const double a1 = in.real(), a2 = in.real();
  const gp_XYZ v1 = xyz(in), v2 = xyz(in);
  aV.SetLinearForm(a1, v1, a2, v2);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetLinearForm(Standard_Real, gp_XYZ, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const double a1 = in.real();
  const gp_XYZ v1 = xyz(in), v2 = xyz(in);
  aV.SetLinearForm(a1, v1, v2);
  emit(out, aV);
}

CMP_CASE(gp_XYZ, "SetLinearForm(gp_XYZ, gp_XYZ)", random)
{
  gp_XYZ aV = xyz(in);
  const gp_XYZ v1 = xyz(in), v2 = xyz(in);
  aV.SetLinearForm(v1, v2);
  emit(out, aV);
}

//! Text already in a stream before a record is dumped: nothing, an opening brace, a separator,
//! another record, text with an embedded NUL, text already read off the stream.
CMP_BUILDER static void prefill(cmp::In& in, std::stringstream& theS)
{
  switch (in.pick(7))
  {
  case 0:
    break;
  case 1:
    theS << "{";
    break;
  case 2:
    theS << "\"a\": 1, ";
    break;
  case 3:
    theS << "\"a\": 1";
    break;
  case 4:
    theS << std::string("x\0y", 3);
    break;
  case 5:
  {
    theS << "abc";
    std::string aSink;
    theS >> aSink;
    break;
  }
  default:
    theS << "{\"k\": [1, 2]";
    break;
  }
}

//! Stream formatting applied before a dump: default, a precision, fixed / scientific / hex, showpos, a width.
CMP_BUILDER static void format(cmp::In& in, std::ostream& theS)
{
  switch (in.pick(7))
  {
  case 0:
    break;
  case 1:
    theS << std::setprecision(17);
    break;
  case 2:
    theS << std::setprecision(in.pick(25));
    break;
  case 3:
    theS << std::fixed << std::setprecision(in.pick(8));
    break;
  case 4:
    theS << std::scientific;
    break;
  case 5:
    theS << std::showpos << std::hexfloat;
    break;
  default:
    theS << std::setw(in.pick(30)) << std::setfill('*');
    break;
  }
}

CMP_CASE(gp_XYZ, "DumpJson(Standard_OStream, Standard_Integer) const", random)
{
  const gp_XYZ aV = xyz(in);
  std::stringstream aS;
  prefill(in, aS);
  format(in, aS);
  aV.DumpJson(aS, in.pick(3) - 1);
  if (in.flag())
  {
    aV.DumpJson(aS);
  }
  out.text(aS.str());
  std::ostringstream anO;
  if (in.flag())
  {
    anO << "{";
  }
  format(in, anO);
  aV.DumpJson(anO);
  aV.DumpJson(anO);
  out.text(anO.str());
}

//! A text to read: a dump (sometimes two, sometimes after other text) or a damaged dump.
CMP_BUILDER static std::string jsonText(cmp::In& in, const gp_XYZ& theV, const char* theName)
{
  std::stringstream aS;
  if (in.flag())
  {
    aS << std::setprecision(17);
  }
  switch (in.pick(4))
  {
  case 0:
    aS << "\"x\": 0, ";
    break;
  case 1:
    aS << "{";
    break;
  default:
    break;
  }
  theV.DumpJson(aS);
  if (in.pick(3) == 0)
  {
    theV.DumpJson(aS);
  }
  std::string aText = aS.str();
  switch (in.pick(10))
  {
  case 0:
    aText = aText.substr(0, static_cast<size_t>(in.pick(static_cast<int>(aText.size()) + 1)));
    break;
  case 1:
    aText[static_cast<size_t>(in.pick(static_cast<int>(aText.size())))] = "x] ,[\"0"[in.pick(7)];
    break;
  case 2:
    aText.insert(static_cast<size_t>(in.pick(static_cast<int>(aText.size()) + 1)), in.flag() ? ", " : " ");
    break;
  case 3:
  {
    static const char* const kTexts[] = {"",
                                         "\"gp_XYZ\": [1, 2, 3]",
                                         "\"gp_XYZ\": [1, 2]",
                                         "\"gp_XYZ\": [1, 2, 3",
                                         "\"gp_XYZ\": [, 2, 3]",
                                         "\"gp_XYZ\": [1,2,3]",
                                         "\"gp_XYZ\": [a, 2, 3]",
                                         "\"gp_XYZ\": [1, b, 3]",
                                         "\"gp_XYZ\": [1, 2, c]",
                                         ", ",
                                         ", \"gp_XYZ\": [1, 2, 3]",
                                         "\"gp_XYZ\": ",
                                         "\"gp_XYZ\": [",
                                         "\"gp_XYZ\": ]1, 2, 3]",
                                         "\"gp_Pnt\": [1, 2, 3]",
                                         "\"gp_XYZ\": [0x1p-3, -inf, nan]",
                                         "\"gp_XYZ\": [ 1e400,  -0, 1e-400]",
                                         "\"gp_XYZ\": [1, 2, 3]]",
                                         "\"gp_XYZ\":[1, 2, 3]",
                                         "\"gp_XYZ\": [1, 2, 3, 4]"};
    aText = kTexts[in.pick(20)];
    break;
  }
  default:
    break;
  }
  (void)theName;
  return aText;
}

CMP_CASE(gp_XYZ, "InitFromJson(Standard_SStream, Standard_Integer)", random)
{
  const gp_XYZ aSource = xyz(in);
  const std::string aText = jsonText(in, aSource, "gp_XYZ");
  std::stringstream aS(aText);
  int aPos = in.pick(4) == 0 ? in.pick(static_cast<int>(aText.size()) + 3) - 1 : 1;
  if (in.pick(3) == 0)
  {
    const size_t aRec = aText.find("\"gp_XYZ\"");
    if (aRec != std::string::npos)
    {
      aPos = static_cast<int>(aRec) + 1 - (in.flag() ? 2 : 0);
    }
  }
  gp_XYZ aTarget(-7.0, -8.0, -9.0);
  out.put(aPos);
  try
  {
    const bool anOk = aTarget.InitFromJson(aS, aPos);
    out.put(anOk);
  }
  catch (...)
  {
    emit(out, aTarget);
    out.put(aPos);
    throw;
  }
  out.put(aPos);
  emit(out, aTarget);
  if (in.flag())
  {
    // A second record in a row, from where the first one stopped.
    const bool anOk = aTarget.InitFromJson(aS, aPos);
    out.put(anOk);
    out.put(aPos);
    emit(out, aTarget);
  }
}

CMP_CASE(gp_XYZ, "operator*(gp_Mat, gp_XYZ)", random)
{
  const gp_Mat aM = mat(in);
  const gp_XYZ aV = xyz(in);
  emit(out, aM * aV);
}

CMP_CASE(gp_XYZ, "operator*(Standard_Real, gp_XYZ)", random)
{
  const double aS = in.real();
  emit(out, aS * xyz(in));
}

CMP_SIDE_END
