// TKMath-lite benchmarks: what every case file shares, the side it is compiled for and the BENCH macros.
//
// A case file (bench/Bench_<Group>.cxx) is compiled twice, like the comparison cases: with BENCH_SIDE_OCCT
// against OCCT's headers (the calls go to the real TKMath) and with BENCH_SIDE_CLONE against inc/, the
// clone living in namespace TKMATHLITE_NAMESPACE. Bench_Eigen.cxx is compiled once, with BENCH_SIDE_EIGEN.
// Each side defines its symbols in a namespace of its own (occt_side, clone_side, eigen_side), so the
// sides never collide; every case file of one side shares that side's inputs (Bench_Data.hxx). All of
// them are user code: compiled with the user build's flags (bench/CMakeLists.txt).
//
// A case file includes the headers it uses, then this one, and holds its cases between
// BENCH_NAMESPACE_BEGIN and BENCH_NAMESPACE_END:
//
//   BENCH(Id, "member") { body using `in` (this side's Data) and `i` (the input index) }
//
// defines the timed loop (Google Benchmark) and a driver making N calls (instruction counts, callgrind).
// The member name pairs the sides, so it must be the same string in every file that benchmarks it; the
// id names the driver (bench_drive_<Id>), so it must be unique within a side (the linker says so).
// Each case belongs to a group, which analyse.py reports geometric means for:
// - BENCH, group "core": the members the benchmark issues named, and the hot inline products;
// - BENCH_COVER, group "coverage": every other member OCCT compiles out of line;
// - BENCH_IN(Group, Id, "member"): any other group, e.g. one per family of classes added later.
// Where a case needs inputs that Data does not hold, BENCH_WITH(Inputs, Group, Id, "member") takes
// them from `Inputs::get()` (a type of the case file's own, built once per side like Data).
#ifndef TKMathLite_Bench_Side_hxx
#define TKMathLite_Bench_Side_hxx

#include <benchmark/benchmark.h>

#include <cstddef>

#include "Bench_Inputs.hxx"
#include "Bench_Registry.hxx"

#if defined(BENCH_SIDE_OCCT) + defined(BENCH_SIDE_CLONE) + defined(BENCH_SIDE_EIGEN) != 1
#error "compile a benchmark case file with exactly one of BENCH_SIDE_OCCT, BENCH_SIDE_CLONE and BENCH_SIDE_EIGEN"
#endif

#if defined(BENCH_SIDE_OCCT)
#define BENCH_SIDE bench::SideOcct
#define BENCH_NAMESPACE_BEGIN                                                                                          \
  namespace occt_side                                                                                                  \
  {                                                                                                                    \
  BENCH_SIDE_NAMES
#elif defined(BENCH_SIDE_CLONE)
namespace TKMATHLITE_NAMESPACE
{
}
#define BENCH_SIDE bench::SideClone
#define BENCH_NAMESPACE_BEGIN                                                                                          \
  namespace clone_side                                                                                                 \
  {                                                                                                                    \
  using namespace ::TKMATHLITE_NAMESPACE;                                                                              \
  BENCH_SIDE_NAMES
#else
#define BENCH_SIDE bench::SideEigen
#define BENCH_NAMESPACE_BEGIN                                                                                          \
  namespace eigen_side                                                                                                 \
  {                                                                                                                    \
  BENCH_SIDE_NAMES
#endif
// What every side's cases use unqualified.
#define BENCH_SIDE_NAMES                                                                                               \
  using bench::keep;                                                                                                   \
  using bench::kInputCount;                                                                                            \
  using bench::kInputMask;
#define BENCH_NAMESPACE_END }

namespace bench
{
//! Keeps a result alive, so that the call cannot be optimised away.
template <class T> inline void keep(T& theValue) { benchmark::DoNotOptimize(theValue); }
} // namespace bench

//! The next input index, wrapping around.
#define NEXT(i) (((i) + 1) & bench::kInputMask)

#define BENCH(Id, Member) BENCH_WITH(Data, "core", Id, Member)
#define BENCH_COVER(Id, Member) BENCH_WITH(Data, "coverage", Id, Member)
#define BENCH_IN(Group, Id, Member) BENCH_WITH(Data, Group, Id, Member)
#define BENCH_WITH(Inputs, Group, Id, Member)                                                                          \
  static inline __attribute__((always_inline)) void body_##Id(const Inputs& in, const std::size_t i);                  \
  static void timed_##Id(benchmark::State& theState)                                                                   \
  {                                                                                                                    \
    const Inputs& anInputs = Inputs::get();                                                                            \
    std::size_t anIndex = 0;                                                                                           \
    for (auto _ : theState)                                                                                            \
    {                                                                                                                  \
      body_##Id(anInputs, anIndex);                                                                                    \
      anIndex = (anIndex + 1) & bench::kInputMask;                                                                     \
    }                                                                                                                  \
  }                                                                                                                    \
  __attribute__((noinline)) void bench_drive_##Id(const std::size_t theCalls)                                          \
  {                                                                                                                    \
    const Inputs& anInputs = Inputs::get();                                                                            \
    std::size_t anIndex = 0;                                                                                           \
    for (std::size_t aCall = 0; aCall < theCalls; ++aCall)                                                             \
    {                                                                                                                  \
      body_##Id(anInputs, anIndex);                                                                                    \
      anIndex = (anIndex + 1) & bench::kInputMask;                                                                     \
    }                                                                                                                  \
  }                                                                                                                    \
  static const bench::Registrar reg_##Id(#Id, Member, Group, BENCH_SIDE, &timed_##Id, &bench_drive_##Id);              \
  static inline __attribute__((always_inline)) void body_##Id(const Inputs& in, const std::size_t i)

#endif
