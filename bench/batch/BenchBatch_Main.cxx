// TKMath-lite batch benchmark: the driver, and the memory-bandwidth reference "copy" (std::memcpy of the bytes a
// case reads, into an array of the bytes it writes), for both lengths and both operations, so that every
// operation's table has its own reference row.
//
//   tkml_bench_batch [Google Benchmark flags]   bench/batch/report.py reads its --benchmark_out JSON
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "BenchBatch_Arrays.hxx"

namespace
{
void copyRows(benchmark::State& theState, const std::size_t theCount)
{
  const std::vector<double> anIn = bench_batch::rawCoordinates(theCount);
  std::vector<double> anOut(anIn.size());
  for (auto _ : theState)
  {
    std::memcpy(anOut.data(), anIn.data(), anIn.size() * sizeof(double));
    benchmark::ClobberMemory();
  }
  bench_batch::countPoints(theState, theCount);
}

int registerCases()
{
  for (const std::size_t aCount : {bench_batch::kSmall, bench_batch::kLarge})
  {
    const std::string aSuffix = "/" + std::to_string(aCount);
    benchmark::RegisterBenchmark(("trsf_points/copy" + aSuffix).c_str(), copyRows, aCount);
    benchmark::RegisterBenchmark(("quat_vectors/copy" + aSuffix).c_str(), copyRows, aCount);
  }
  return 0;
}

__attribute__((unused)) const int kRegistered = registerCases();
} // namespace

BENCHMARK_MAIN();
