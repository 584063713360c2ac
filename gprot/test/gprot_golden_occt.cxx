// The oracle for gprot's golden test, built against the real OCCT 7.6.3 (TKMath): reads rotations one per
// line, as gprot does, and prints every form gprot's "--to all" prints, in %a, computed by OCCT's
// gp_Quaternion. Kept independent of gprot's sources: it shares no code with the program it checks.
//
// usage: gprot_golden_occt quat|quat-wxyz|matrix|axis-angle|euler:<enum value 0..25> [deg] < input
#include <gp_EulerSequence.hxx>
#include <gp_Mat.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Vec.hxx>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{

//! The number of gp_EulerSequence values, gp_EulerAngles to gp_Intrinsic_ZYZ.
constexpr int kSequences = 26;

void printValue(std::string& theLine, double theValue)
{
  char aText[64];
  std::snprintf(aText, sizeof(aText), "%a", theValue);
  if (!theLine.empty())
  {
    theLine += ' ';
  }
  theLine += aText;
}

} // namespace

int main(int theArgc, char** theArgv)
{
  if (theArgc < 2)
  {
    std::fprintf(stderr, "usage: %s FORM [deg] < input\n", theArgv[0]);
    return 2;
  }
  const std::string aForm = theArgv[1];
  const bool isDegree = theArgc > 2 && std::strcmp(theArgv[2], "deg") == 0;
  const double aToRad = M_PI / 180.0;
  const double aToDeg = 180.0 / M_PI;
  const auto anIn = [&](double theAngle) { return isDegree ? theAngle * aToRad : theAngle; };
  const auto anOut = [&](double theAngle) { return isDegree ? theAngle * aToDeg : theAngle; };

  char aBuffer[70000];
  while (std::fgets(aBuffer, sizeof(aBuffer), stdin) != nullptr)
  {
    if (char* aHash = std::strchr(aBuffer, '#'))
    {
      *aHash = '\0';
    }
    for (char* aChar = aBuffer; *aChar != '\0'; ++aChar)
    {
      if (*aChar == ',')
      {
        *aChar = ' ';
      }
    }
    std::vector<double> aValues;
    char* aCursor = aBuffer;
    for (;;)
    {
      char* anEnd = nullptr;
      const double aValue = std::strtod(aCursor, &anEnd);
      if (anEnd == aCursor)
      {
        break;
      }
      aValues.push_back(aValue);
      aCursor = anEnd;
    }
    if (aValues.empty())
    {
      continue;
    }

    gp_Quaternion aQ;
    if (aForm == "quat" && aValues.size() == 4)
    {
      aQ = gp_Quaternion(aValues[0], aValues[1], aValues[2], aValues[3]);
    }
    else if (aForm == "quat-wxyz" && aValues.size() == 4)
    {
      aQ = gp_Quaternion(aValues[1], aValues[2], aValues[3], aValues[0]);
    }
    else if (aForm == "matrix" && aValues.size() == 9)
    {
      aQ.SetMatrix(gp_Mat(aValues[0], aValues[1], aValues[2], aValues[3], aValues[4], aValues[5], aValues[6],
                          aValues[7], aValues[8]));
    }
    else if (aForm == "axis-angle" && aValues.size() == 4)
    {
      aQ.SetVectorAndAngle(gp_Vec(aValues[0], aValues[1], aValues[2]), anIn(aValues[3]));
    }
    else if (aForm.compare(0, 6, "euler:") == 0 && aValues.size() == 3)
    {
      const gp_EulerSequence aSeq = static_cast<gp_EulerSequence>(std::atoi(aForm.c_str() + 6));
      aQ.SetEulerAngles(aSeq, anIn(aValues[0]), anIn(aValues[1]), anIn(aValues[2]));
    }
    else
    {
      std::fprintf(stderr, "gprot_golden_occt: cannot read a %s from: %s\n", aForm.c_str(), aBuffer);
      return 1;
    }

    std::string aLine;
    printValue(aLine, aQ.X());
    printValue(aLine, aQ.Y());
    printValue(aLine, aQ.Z());
    printValue(aLine, aQ.W());
    const gp_Mat aM = aQ.GetMatrix();
    for (int aRow = 1; aRow <= 3; ++aRow)
    {
      for (int aCol = 1; aCol <= 3; ++aCol)
      {
        printValue(aLine, aM(aRow, aCol));
      }
    }
    gp_Vec anAxis;
    double anAngle = 0.0;
    aQ.GetVectorAndAngle(anAxis, anAngle);
    printValue(aLine, anAxis.X());
    printValue(aLine, anAxis.Y());
    printValue(aLine, anAxis.Z());
    printValue(aLine, anOut(anAngle));
    for (int aSeq = 0; aSeq < kSequences; ++aSeq)
    {
      double anA = 0.0, aB = 0.0, aG = 0.0;
      aQ.GetEulerAngles(static_cast<gp_EulerSequence>(aSeq), anA, aB, aG);
      printValue(aLine, anOut(anA));
      printValue(aLine, anOut(aB));
      printValue(aLine, anOut(aG));
    }
    aLine += '\n';
    std::fputs(aLine.c_str(), stdout);
  }
  return 0;
}
