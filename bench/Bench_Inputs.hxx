// TKMath-lite benchmarks: the raw input numbers, side-neutral (no gp type), so that both sides
// build their objects from the very same doubles.
#ifndef TKMathLite_Bench_Inputs_hxx
#define TKMathLite_Bench_Inputs_hxx

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace bench
{

//! Inputs cycle through this many entries (a power of two, so the index wraps with a mask); small
//! enough to stay in L1, large enough that no result can be hoisted out of the timing loop.
const std::size_t kInputCount = 256;
const std::size_t kInputMask = kInputCount - 1;

//! Ordinary, well-conditioned inputs: the everyday path of every member, not its corner cases.
struct RawInputs
{
  double quat[kInputCount][4];  // unit quaternions (x, y, z, w)
  double quat2[kInputCount][4]; // a second set, for products and interpolation
  double rot[kInputCount][9];   // rotation matrices, row by row (every branch of SetMatrix)
  double mat[kInputCount][9];   // general matrices, entries in [-10, 10]
  double vec[kInputCount][3];   // vectors with entries in [-10, 10]
  double vec2[kInputCount][3];
  double vec3[kInputCount][3];
  double unit[kInputCount][3]; // unit vectors
  double unit2[kInputCount][3];
  double angle[kInputCount]; // in [-pi, pi]
  double param[kInputCount]; // in [0, 1]
  double scale[kInputCount]; // in [0.5, 2]
  int power[kInputCount];    // in [-3, 4]
  int index[kInputCount];    // a row or column number: 1, 2, 3, 1, 2, ...
  // Near copies, for the tolerance tests (IsEqual, IsCoaxial): by index modulo 4, two or three of each
  // four entries pass the test and the others fail it (see rawInputs()).
  double near[kInputCount][3];    // vec3 moved by 0, 1e-13, 3e-8 or 3e-7 in every coordinate
  double coaxLoc[kInputCount][3]; // with coaxDir: an axis to test against the one through vec2 along unit
  double coaxDir[kInputCount][3];
};

//! A fixed 64-bit LCG: the same numbers on every run and every machine.
class Lcg
{
public:
  explicit Lcg(std::uint64_t theSeed) : myState(theSeed) {}
  double uniform(double theLow, double theHigh)
  {
    myState = myState * 6364136223846793005ULL + 1442695040888963407ULL;
    const double aUnit = static_cast<double>(myState >> 11) * (1.0 / 9007199254740992.0);
    return theLow + (theHigh - theLow) * aUnit;
  }

private:
  std::uint64_t myState;
};

inline void unitVector(Lcg& theGen, double theOut[3])
{
  for (;;)
  {
    const double aX = theGen.uniform(-1.0, 1.0), aY = theGen.uniform(-1.0, 1.0), aZ = theGen.uniform(-1.0, 1.0);
    const double aLen = std::sqrt(aX * aX + aY * aY + aZ * aZ);
    if (aLen > 0.1 && aLen <= 1.0)
    {
      theOut[0] = aX / aLen;
      theOut[1] = aY / aLen;
      theOut[2] = aZ / aLen;
      return;
    }
  }
}

inline void unitQuaternion(Lcg& theGen, double theOut[4])
{
  double anAxis[3];
  unitVector(theGen, anAxis);
  const double aHalf = 0.5 * theGen.uniform(-3.14159, 3.14159);
  const double aSin = std::sin(aHalf);
  theOut[0] = anAxis[0] * aSin;
  theOut[1] = anAxis[1] * aSin;
  theOut[2] = anAxis[2] * aSin;
  theOut[3] = std::cos(aHalf);
}

//! The rotation matrix of a unit quaternion, plain textbook formula.
inline void rotationOf(const double theQ[4], double theOut[9])
{
  const double aX = theQ[0], aY = theQ[1], aZ = theQ[2], aW = theQ[3];
  theOut[0] = 1.0 - 2.0 * (aY * aY + aZ * aZ);
  theOut[1] = 2.0 * (aX * aY - aW * aZ);
  theOut[2] = 2.0 * (aX * aZ + aW * aY);
  theOut[3] = 2.0 * (aX * aY + aW * aZ);
  theOut[4] = 1.0 - 2.0 * (aX * aX + aZ * aZ);
  theOut[5] = 2.0 * (aY * aZ - aW * aX);
  theOut[6] = 2.0 * (aX * aZ - aW * aY);
  theOut[7] = 2.0 * (aY * aZ + aW * aX);
  theOut[8] = 1.0 - 2.0 * (aX * aX + aY * aY);
}

inline const RawInputs& rawInputs()
{
  static const RawInputs* const aRaw = []()
  {
    RawInputs* anIn = new RawInputs();
    Lcg aGen(20261213);
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      unitQuaternion(aGen, anIn->quat[i]);
      unitQuaternion(aGen, anIn->quat2[i]);
      double aQ[4];
      unitQuaternion(aGen, aQ);
      rotationOf(aQ, anIn->rot[i]);
      for (double& aValue : anIn->mat[i])
        aValue = aGen.uniform(-10.0, 10.0);
      for (double& aValue : anIn->vec[i])
        aValue = aGen.uniform(-10.0, 10.0);
      for (double& aValue : anIn->vec2[i])
        aValue = aGen.uniform(-10.0, 10.0);
      for (double& aValue : anIn->vec3[i])
        aValue = aGen.uniform(-10.0, 10.0);
      unitVector(aGen, anIn->unit[i]);
      unitVector(aGen, anIn->unit2[i]);
      anIn->angle[i] = aGen.uniform(-3.14159, 3.14159);
      anIn->param[i] = aGen.uniform(0.0, 1.0);
      anIn->scale[i] = aGen.uniform(0.5, 2.0);
      anIn->power[i] = static_cast<int>(i % 8) - 3;
    }
    // Filled after the others from a generator of their own, so that adding them left the numbers
    // above, and thus the inputs of the older cases, unchanged.
    Lcg aNearGen(20240519);
    const double kOffsets[4] = {0.0, 1e-13, 3e-8, 3e-7};
    for (std::size_t i = 0; i < kInputCount; ++i)
    {
      anIn->index[i] = static_cast<int>(i % 3) + 1;
      for (int c = 0; c < 3; ++c)
      {
        const double aSign = aNearGen.uniform(-1.0, 1.0) < 0.0 ? -1.0 : 1.0;
        anIn->near[i][c] = anIn->vec3[i][c] + aSign * kOffsets[i % 4];
      }
      // 0: the same line, located elsewhere along it (coaxial); 1: the same, direction turned by about
      // 1e-14 rad (coaxial at 1e-12); 2: moved 1e-5 off the line (not at 1e-7); 3: the opposite
      // direction (not coaxial).
      const double* aP = anIn->vec2[i];
      const double* aD = anIn->unit[i];
      const double* aSide = anIn->unit2[i];
      const double aShift = aNearGen.uniform(-5.0, 5.0);
      for (int c = 0; c < 3; ++c)
      {
        anIn->coaxLoc[i][c] = aP[c] + aShift * aD[c];
        anIn->coaxDir[i][c] = aD[c];
      }
      switch (i % 4)
      {
      case 1:
        for (int c = 0; c < 3; ++c)
          anIn->coaxDir[i][c] += 1e-14 * aSide[c];
        break;
      case 2:
        for (int c = 0; c < 3; ++c)
          anIn->coaxLoc[i][c] = aP[c] + 1e-5 * aSide[c];
        break;
      case 3:
        for (int c = 0; c < 3; ++c)
          anIn->coaxDir[i][c] = -aD[c];
        break;
      default:
        break;
      }
    }
    return anIn;
  }();
  return *aRaw;
}

} // namespace bench

#endif
