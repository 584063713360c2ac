// TKMath-lite batch benchmark: the gp side of the cases, compiled twice (bench/batch/CMakeLists.txt).
// - Against OCCT's headers (BATCH_SIDE_OCCT): "occt_loop", OCCT's members in a loop over the array, each call
//   going to the real libTKMath, the way an OCCT user transforms a mesh today.
// - Against inc/ (BATCH_SIDE_CLONE), the clone in namespace TKMATHLITE_NAMESPACE: "clone_loop", the same loop on
//   the clone's members, and "batch_<isa>", TKMathLite's batch function with the instruction set pinned.
// Both build their arrays and transformations from BenchBatch_Arrays.hxx's numbers; the cases are user code,
// compiled with the user build's flags.
#include <gp_Ax1.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#if defined(BATCH_SIDE_CLONE)
#include <TKMathLite_Batch.hxx>
#endif

#include <cstddef>
#include <string>
#include <vector>

#include "BenchBatch_Arrays.hxx"

#if defined(BATCH_SIDE_CLONE)
namespace TKMATHLITE_NAMESPACE
{
}
#endif

namespace
{
#if defined(BATCH_SIDE_CLONE)
using namespace ::TKMATHLITE_NAMESPACE;
const char* const kSide = "clone";
#else
const char* const kSide = "occt";
#endif
using bench_batch::countPoints;
using bench_batch::kLarge;
using bench_batch::kSmall;

//! An input array of theCount elements made by theMake from three raw coordinates, and an output of the same size.
template <class T> struct Arrays
{
  std::vector<T> in;
  std::vector<T> out;

  template <class Make> Arrays(const std::size_t theCount, const Make& theMake)
  {
    const std::vector<double> aRaw = bench_batch::rawCoordinates(theCount);
    in.reserve(theCount);
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      in.push_back(theMake(aRaw[3 * anIndex], aRaw[3 * anIndex + 1], aRaw[3 * anIndex + 2]));
    }
    out = in;
  }
};

//! The point arrays of each length, built on first use.
Arrays<gp_Pnt>& points(const std::size_t theCount)
{
  const auto aMake = [](double theX, double theY, double theZ) { return gp_Pnt(theX, theY, theZ); };
  static Arrays<gp_Pnt> aSmall(kSmall, aMake);
  static Arrays<gp_Pnt> aLarge(kLarge, aMake);
  return theCount == kSmall ? aSmall : aLarge;
}

//! The vector arrays of each length, built on first use.
Arrays<gp_Vec>& vectors(const std::size_t theCount)
{
  const auto aMake = [](double theX, double theY, double theZ) { return gp_Vec(theX, theY, theZ); };
  static Arrays<gp_Vec> aSmall(kSmall, aMake);
  static Arrays<gp_Vec> aLarge(kLarge, aMake);
  return theCount == kSmall ? aSmall : aLarge;
}

gp_Trsf placement()
{
  gp_Trsf aTrsf;
  aTrsf.SetRotation(gp_Ax1(gp_Pnt(bench_batch::kAxisPoint[0], bench_batch::kAxisPoint[1], bench_batch::kAxisPoint[2]),
                           gp_Dir(bench_batch::kAxisDir[0], bench_batch::kAxisDir[1], bench_batch::kAxisDir[2])),
                    bench_batch::kAngle);
  return aTrsf;
}

gp_Quaternion rotation()
{
  return gp_Quaternion(bench_batch::kQuat[0], bench_batch::kQuat[1], bench_batch::kQuat[2], bench_batch::kQuat[3]);
}

void pointsLoop(benchmark::State& theState, const std::size_t theCount)
{
  Arrays<gp_Pnt>& anArrays = points(theCount);
  const gp_Trsf aTrsf = placement();
  for (auto _ : theState)
  {
    const gp_Pnt* anIn = anArrays.in.data();
    gp_Pnt* anOut = anArrays.out.data();
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      anOut[anIndex] = anIn[anIndex].Transformed(aTrsf);
    }
    benchmark::DoNotOptimize(anOut);
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

void vectorsLoop(benchmark::State& theState, const std::size_t theCount)
{
  Arrays<gp_Vec>& anArrays = vectors(theCount);
  const gp_Quaternion aQuat = rotation();
  for (auto _ : theState)
  {
    const gp_Vec* anIn = anArrays.in.data();
    gp_Vec* anOut = anArrays.out.data();
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      anOut[anIndex] = aQuat.Multiply(anIn[anIndex]);
    }
    benchmark::DoNotOptimize(anOut);
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

#if defined(BATCH_SIDE_CLONE)
//! Runs theBody with theIsa pinned, or skips the case on a CPU without it; the choice is restored after.
template <class Body> void withIsa(benchmark::State& theState, const TKMathLite::BatchIsa theIsa, const Body& theBody)
{
  const TKMathLite::BatchIsa aWas = TKMathLite::BatchIsaInUse();
  if (TKMathLite::SetBatchIsa(theIsa) != theIsa)
  {
    theState.SkipWithError("this CPU lacks the instruction set");
  }
  else
  {
    theBody();
  }
  TKMathLite::SetBatchIsa(aWas);
}

void pointsBatch(benchmark::State& theState, const std::size_t theCount, const TKMathLite::BatchIsa theIsa)
{
  Arrays<gp_Pnt>& anArrays = points(theCount);
  const gp_Trsf aTrsf = placement();
  withIsa(theState, theIsa,
          [&]
          {
            for (auto _ : theState)
            {
              TKMathLite::Transform(aTrsf, anArrays.in.data(), anArrays.out.data(), theCount);
              benchmark::ClobberMemory();
            }
            countPoints(theState, theCount);
          });
}

void vectorsBatch(benchmark::State& theState, const std::size_t theCount, const TKMathLite::BatchIsa theIsa)
{
  Arrays<gp_Vec>& anArrays = vectors(theCount);
  const gp_Quaternion aQuat = rotation();
  withIsa(theState, theIsa,
          [&]
          {
            for (auto _ : theState)
            {
              TKMathLite::Rotate(aQuat, anArrays.in.data(), anArrays.out.data(), theCount);
              benchmark::ClobberMemory();
            }
            countPoints(theState, theCount);
          });
}
#endif

//! Registers every case of this side for both lengths.
int registerCases()
{
  for (const std::size_t aCount : {kSmall, kLarge})
  {
    const std::string aSuffix = "/" + std::to_string(aCount);
    const std::string aLoop = std::string(kSide) + "_loop";
    benchmark::RegisterBenchmark(("trsf_points/" + aLoop + aSuffix).c_str(), pointsLoop, aCount);
    benchmark::RegisterBenchmark(("quat_vectors/" + aLoop + aSuffix).c_str(), vectorsLoop, aCount);
#if defined(BATCH_SIDE_CLONE)
    const struct
    {
      const char* name;
      TKMathLite::BatchIsa isa;
    } anIsas[] = {{"batch_scalar", TKMathLite::BatchIsa::Scalar},
                  {"batch_sse2", TKMathLite::BatchIsa::Sse2},
                  {"batch_avx2", TKMathLite::BatchIsa::Avx2},
                  {"batch_avx512", TKMathLite::BatchIsa::Avx512}};
    for (const auto& anIsa : anIsas)
    {
      benchmark::RegisterBenchmark(("trsf_points/" + std::string(anIsa.name) + aSuffix).c_str(), pointsBatch, aCount,
                                   anIsa.isa);
      benchmark::RegisterBenchmark(("quat_vectors/" + std::string(anIsa.name) + aSuffix).c_str(), vectorsBatch, aCount,
                                   anIsa.isa);
    }
#endif
  }
  return 0;
}

__attribute__((unused)) const int kRegistered = registerCases();
} // namespace
