// TKMath-lite batch benchmark: Eigen 3.4 on the same arrays, the way an Eigen user writes each operation:
// "eigen_loop", operator* per point (Isometry3d * Vector3d, Quaterniond * Vector3d), and "eigen_matrix3x",
// one expression on the coordinates as a 3 x n matrix (Isometry3d * Matrix3Xd, rotation matrix * Matrix3Xd).
// Eigen is given the unit quaternion it assumes; its results are not OCCT's bits, only its cost is compared.
#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

#include "BenchBatch_Arrays.hxx"

namespace
{
using bench_batch::countPoints;
using bench_batch::kLarge;
using bench_batch::kSmall;
using Eigen::Isometry3d;
using Eigen::Matrix3Xd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

//! The coordinates as points one by one and as the columns of a matrix, each with an output.
struct Arrays
{
  std::vector<Vector3d> in;
  std::vector<Vector3d> out;
  Matrix3Xd inColumns;
  Matrix3Xd outColumns;

  explicit Arrays(const std::size_t theCount)
      : inColumns(3, static_cast<Eigen::Index>(theCount)), outColumns(3, static_cast<Eigen::Index>(theCount))
  {
    const std::vector<double> aRaw = bench_batch::rawCoordinates(theCount);
    in.reserve(theCount);
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      in.emplace_back(aRaw[3 * anIndex], aRaw[3 * anIndex + 1], aRaw[3 * anIndex + 2]);
      inColumns.col(static_cast<Eigen::Index>(anIndex)) = in.back();
    }
    out = in;
    outColumns = inColumns;
  }
};

Arrays& arrays(const std::size_t theCount)
{
  static Arrays aSmall(kSmall);
  static Arrays aLarge(kLarge);
  return theCount == kSmall ? aSmall : aLarge;
}

Isometry3d placement()
{
  const Vector3d aPoint(bench_batch::kAxisPoint[0], bench_batch::kAxisPoint[1], bench_batch::kAxisPoint[2]);
  const Vector3d anAxis =
      Vector3d(bench_batch::kAxisDir[0], bench_batch::kAxisDir[1], bench_batch::kAxisDir[2]).normalized();
  Isometry3d aPlacement = Isometry3d::Identity();
  aPlacement.translate(aPoint).rotate(Eigen::AngleAxisd(bench_batch::kAngle, anAxis)).translate(-aPoint);
  return aPlacement;
}

Quaterniond rotation()
{
  return Quaterniond(bench_batch::kQuat[3], bench_batch::kQuat[0], bench_batch::kQuat[1], bench_batch::kQuat[2])
      .normalized();
}

void pointsLoop(benchmark::State& theState, const std::size_t theCount)
{
  Arrays& anArrays = arrays(theCount);
  const Isometry3d aPlacement = placement();
  for (auto _ : theState)
  {
    const Vector3d* anIn = anArrays.in.data();
    Vector3d* anOut = anArrays.out.data();
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      anOut[anIndex] = aPlacement * anIn[anIndex];
    }
    benchmark::DoNotOptimize(anOut);
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

void pointsMatrix(benchmark::State& theState, const std::size_t theCount)
{
  Arrays& anArrays = arrays(theCount);
  const Isometry3d aPlacement = placement();
  for (auto _ : theState)
  {
    anArrays.outColumns.noalias() = aPlacement * anArrays.inColumns;
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

void vectorsLoop(benchmark::State& theState, const std::size_t theCount)
{
  Arrays& anArrays = arrays(theCount);
  const Quaterniond aRotation = rotation();
  for (auto _ : theState)
  {
    const Vector3d* anIn = anArrays.in.data();
    Vector3d* anOut = anArrays.out.data();
    for (std::size_t anIndex = 0; anIndex < theCount; ++anIndex)
    {
      anOut[anIndex] = aRotation * anIn[anIndex];
    }
    benchmark::DoNotOptimize(anOut);
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

void vectorsMatrix(benchmark::State& theState, const std::size_t theCount)
{
  Arrays& anArrays = arrays(theCount);
  const Quaterniond aRotation = rotation();
  for (auto _ : theState)
  {
    anArrays.outColumns.noalias() = aRotation.toRotationMatrix() * anArrays.inColumns;
    benchmark::ClobberMemory();
  }
  countPoints(theState, theCount);
}

int registerCases()
{
  for (const std::size_t aCount : {kSmall, kLarge})
  {
    const std::string aSuffix = "/" + std::to_string(aCount);
    benchmark::RegisterBenchmark(("trsf_points/eigen_loop" + aSuffix).c_str(), pointsLoop, aCount);
    benchmark::RegisterBenchmark(("trsf_points/eigen_matrix3x" + aSuffix).c_str(), pointsMatrix, aCount);
    benchmark::RegisterBenchmark(("quat_vectors/eigen_loop" + aSuffix).c_str(), vectorsLoop, aCount);
    benchmark::RegisterBenchmark(("quat_vectors/eigen_matrix3x" + aSuffix).c_str(), vectorsMatrix, aCount);
  }
  return 0;
}

__attribute__((unused)) const int kRegistered = registerCases();
} // namespace
