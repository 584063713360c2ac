// TKMath-lite batch benchmark: the raw numbers every side builds its arrays and its transformation from
// (no gp or Eigen type here), and the names the cases are registered under.
//
// A case is "<operation>/<implementation>/<points>": operation "trsf_points" (a gp_Trsf applied to points, as
// gp_Pnt::Transformed gives) or "quat_vectors" (a gp_Quaternion applied to vectors, gp_Quaternion::Multiply);
// implementations "occt_loop" (OCCT's member in a loop), "clone_loop" (the clone's member in a loop),
// "batch_scalar" / "batch_sse2" / "batch_avx2" (TKMathLite's batch function, instruction set pinned),
// "eigen_loop" (Eigen's operator* per point), "eigen_matrix3x" (one Eigen expression on a 3 x n matrix) and
// "copy" (std::memcpy of the same bytes, the memory-bandwidth reference).
#ifndef TKMathLite_BenchBatch_Arrays_hxx
#define TKMathLite_BenchBatch_Arrays_hxx

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bench_batch
{

//! The array lengths measured: one that stays in the caches, one that streams from memory.
const std::size_t kSmall = 1000;
const std::size_t kLarge = 1000000;

//! Bytes one point costs the memory system: its three doubles read and three written.
const std::size_t kBytesPerPoint = 2 * 3 * sizeof(double);

//! theCount rows of three coordinates in [-100, 100), the same on every side (a fixed linear congruential
//! sequence).
inline std::vector<double> rawCoordinates(const std::size_t theCount)
{
  std::vector<double> aCoords(3 * theCount);
  std::uint64_t aState = 0x9E3779B97F4A7C15ull;
  for (double& aCoord : aCoords)
  {
    aState = aState * 6364136223846793005ull + 1442695040888963407ull;
    aCoord = static_cast<double>(aState >> 11) * (200.0 / 9007199254740992.0) - 100.0;
  }
  return aCoords;
}

//! The placement applied to points: a rotation by kAngle about the axis through kAxisPoint along kAxisDir
//! (not through the origin, so the map has a translation part and a general matrix, scale factor 1).
const double kAngle = 0.7;
const double kAxisPoint[3] = {0.5, -1.0, 2.0};
const double kAxisDir[3] = {0.3, -0.4, 0.8};

//! The rotation applied to vectors, (x, y, z, w), not of unit length (gp_Quaternion divides by its square norm).
const double kQuat[4] = {0.1, 0.2, 0.3, 0.9};

//! Sets the counters the report reads: points per second and bytes per second.
inline void countPoints(benchmark::State& theState, const std::size_t theCount)
{
  const auto aPoints = static_cast<std::int64_t>(theState.iterations()) * static_cast<std::int64_t>(theCount);
  theState.SetItemsProcessed(aPoints);
  theState.SetBytesProcessed(aPoints * static_cast<std::int64_t>(kBytesPerPoint));
}

} // namespace bench_batch

#endif
