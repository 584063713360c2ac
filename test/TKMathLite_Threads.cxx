// TKMath-lite: members called from several threads at once, on shared const inputs, give the results they give on
// one thread. Built as a plain program (no GoogleTest) so that a ThreadSanitizer build of it (.ci/steps) sees only
// instrumented code: there it must also run with 0 reports.
//
// Every thread runs the same calls: the gp:: constants (function-local statics, first used here from all the
// threads at once), products and conversions of a shared rotation, frame and transformation, JSON out and in,
// Euler angles, and members that throw (a null direction, a zero vector, ATan2(0, 0)). Each thread folds its
// results into a checksum of their bits; every checksum must equal the one computed before the threads start.
#include <gp.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Quaternion.hxx>
#include <gp_QuaternionSLerp.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <Standard_ConstructionError.hxx>
#include <Standard_NullValue.hxx>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{

const int THE_THREADS = 8;
const int THE_ROUNDS = 200;

//! Mixes the 64 bits of a double into a running checksum (FNV-1a over the bytes).
void mix(std::uint64_t& theSum, const double theValue)
{
  unsigned char aBytes[sizeof(double)];
  std::memcpy(aBytes, &theValue, sizeof(double));
  for (unsigned char aByte : aBytes)
  {
    theSum = (theSum ^ aByte) * 1099511628211ULL;
  }
}

void mix(std::uint64_t& theSum, const gp_XYZ& theXYZ)
{
  mix(theSum, theXYZ.X());
  mix(theSum, theXYZ.Y());
  mix(theSum, theXYZ.Z());
}

void mix(std::uint64_t& theSum, const std::string& theText)
{
  for (unsigned char aChar : theText)
  {
    theSum = (theSum ^ aChar) * 1099511628211ULL;
  }
}

//! The shared inputs, built once before any thread starts and only read afterwards.
struct Inputs
{
  gp_Quaternion rotation;
  gp_Ax3 frame;
  gp_Trsf trsf;
  gp_Vec vector;
};

//! One round of calls; returns the checksum of their results.
std::uint64_t oneRound(const Inputs& theInputs, const int theRound)
{
  std::uint64_t aSum = 14695981039346656037ULL;
  // The package constants, function-local statics initialised on first use.
  mix(aSum, gp::Origin().XYZ());
  mix(aSum, gp::DZ().XYZ());
  mix(aSum, gp::XOY().XDirection().XYZ());
  mix(aSum, gp::OZ().Direction().XYZ());
  mix(aSum, gp::Resolution());

  const double aShift = theRound * 0.001;
  const gp_Vec aMoved = theInputs.rotation.Multiply(theInputs.vector + gp_Vec(aShift, 0.0, 0.0));
  mix(aSum, aMoved.XYZ());
  const gp_Mat aMatrix = theInputs.rotation.GetMatrix();
  mix(aSum, aMatrix.Row(1));
  mix(aSum, aMatrix.Column(3));
  double anAlpha = 0.0, aBeta = 0.0, aGamma = 0.0;
  theInputs.rotation.GetEulerAngles(static_cast<gp_EulerSequence>(theRound % 26), anAlpha, aBeta, aGamma);
  mix(aSum, anAlpha);
  mix(aSum, aBeta);
  mix(aSum, aGamma);
  gp_QuaternionSLerp aLerp(theInputs.rotation, gp_Quaternion());
  gp_Quaternion aHalf;
  aLerp.Interpolate(0.25 + aShift, aHalf);
  mix(aSum, aHalf.W());

  const gp_Pnt aPoint = gp_Pnt(1.0, 2.0, 3.0 + aShift).Transformed(theInputs.trsf);
  mix(aSum, aPoint.XYZ());
  gp_Trsf aComposed = theInputs.trsf.Multiplied(theInputs.trsf);
  aComposed.Invert();
  mix(aSum, aComposed.TranslationPart());
  gp_Ax3 aFrame = theInputs.frame.Rotated(gp::OZ(), aShift);
  mix(aSum, aFrame.YDirection().XYZ());

  std::stringstream aJson;
  theInputs.trsf.DumpJson(aJson);
  mix(aSum, aJson.str());
  gp_Trsf aRead;
  Standard_Integer aPos = 1;
  mix(aSum, static_cast<double>(aRead.InitFromJson(aJson, aPos)));
  mix(aSum, aRead.ScaleFactor());

  // Members that throw, on every thread.
  try
  {
    const gp_Dir aNull(0.0, 0.0, aShift * 0.0);
    mix(aSum, aNull.X());
  }
  catch (const Standard_ConstructionError& anError)
  {
    mix(aSum, std::string(anError.GetMessageString()));
  }
  try
  {
    mix(aSum, gp_Vec(0.0, 0.0, 0.0).Normalized().XYZ());
  }
  catch (const Standard_Failure& anError)
  {
    mix(aSum, std::string(anError.GetMessageString()));
  }
  try
  {
    mix(aSum, ATan2(0.0, aShift * 0.0));
  }
  catch (const Standard_NullValue& anError)
  {
    mix(aSum, std::string(anError.GetMessageString()));
  }
  return aSum;
}

std::uint64_t allRounds(const Inputs& theInputs)
{
  std::uint64_t aSum = 0;
  for (int aRound = 0; aRound < THE_ROUNDS; ++aRound)
  {
    aSum = aSum * 31 + oneRound(theInputs, aRound);
  }
  return aSum;
}

} // namespace

int main()
{
  Inputs anInputs;
  anInputs.rotation.SetEulerAngles(gp_YawPitchRoll, 0.3, -0.2, 1.1);
  anInputs.frame = gp_Ax3(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.0, 0.6, 0.8), gp_Dir(1.0, 0.0, 0.0));
  anInputs.trsf.SetTransformation(anInputs.rotation, gp_Vec(4.0, 5.0, 6.0));
  anInputs.trsf.SetScaleFactor(2.5);
  anInputs.vector = gp_Vec(0.25, -1.5, 3.0);

  std::vector<std::uint64_t> aSums(THE_THREADS, 0);
  std::vector<std::thread> aThreads;
  for (int i = 0; i < THE_THREADS; ++i)
  {
    aThreads.emplace_back([&anInputs, &aSums, i]() { aSums[i] = allRounds(anInputs); });
  }
  for (std::thread& aThread : aThreads)
  {
    aThread.join();
  }
  // The reference, on this thread, after the others (the statics are initialised by then either way).
  const std::uint64_t aReference = allRounds(anInputs);
  int aFailures = 0;
  for (int i = 0; i < THE_THREADS; ++i)
  {
    if (aSums[i] != aReference)
    {
      std::printf("thread %d: checksum %016llx, expected %016llx\n", i, static_cast<unsigned long long>(aSums[i]),
                  static_cast<unsigned long long>(aReference));
      ++aFailures;
    }
  }
  std::printf("%d threads x %d rounds: %s\n", THE_THREADS, THE_ROUNDS,
              aFailures == 0 ? "every thread gave the single-thread results" : "results differ");
  return aFailures == 0 ? 0 : 1;
}
