// TKMath-lite benchmarks: the driver. Pairs each member's OCCT and clone cases and runs them side by
// side, either timed (Google Benchmark, the default) or counted (--icount=N under callgrind).
//
//   tkml_bench [Google Benchmark flags]   timed; names are "occt/<member>" and "clone/<member>"
//   tkml_bench --icount=N                 N calls of every case, for valgrind --tool=callgrind
//                                         --collect-atstart=no (collection is switched on around
//                                         each case's driver only, after a warm-up)
//   tkml_bench --list                     one line per member: case id, member name and group,
//                                         separated by tabs

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#endif
#endif
#if !defined(CALLGRIND_TOGGLE_COLLECT)
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include "Bench_Registry.hxx"

namespace
{

//! The members in registration order, each with its two sides (OCCT first).
struct Pair
{
  std::string member;
  const bench::CaseEntry* side[2] = {nullptr, nullptr};
};

std::vector<Pair> pairs()
{
  std::vector<Pair> aPairs;
  std::map<std::string, std::size_t> anIndex;
  for (const bench::CaseEntry& anEntry : bench::registry())
  {
    auto aFound = anIndex.find(anEntry.member);
    if (aFound == anIndex.end())
    {
      aFound = anIndex.emplace(anEntry.member, aPairs.size()).first;
      aPairs.push_back(Pair{anEntry.member, {nullptr, nullptr}});
    }
    aPairs[aFound->second].side[anEntry.side] = &anEntry;
  }
  return aPairs;
}

const char* const kSideName[2] = {"occt", "clone"};

} // namespace

int main(int theArgc, char** theArgv)
{
  const std::vector<Pair> aPairs = pairs();
  for (const Pair& aPair : aPairs)
  {
    if (aPair.side[0] == nullptr || aPair.side[1] == nullptr)
    {
      std::fprintf(stderr, "member %s is benchmarked on one side only\n", aPair.member.c_str());
      return 2;
    }
    if (aPair.side[0]->group != aPair.side[1]->group)
    {
      std::fprintf(stderr, "member %s is in group %s on one side, %s on the other\n", aPair.member.c_str(),
                   aPair.side[0]->group.c_str(), aPair.side[1]->group.c_str());
      return 2;
    }
  }

  for (int anArg = 1; anArg < theArgc; ++anArg)
  {
    if (std::strcmp(theArgv[anArg], "--list") == 0)
    {
      for (const Pair& aPair : aPairs)
      {
        std::printf("%s\t%s\t%s\n", aPair.side[0]->id.c_str(), aPair.member.c_str(), aPair.side[0]->group.c_str());
      }
      return 0;
    }
    if (std::strncmp(theArgv[anArg], "--icount=", 9) == 0)
    {
      const std::size_t aCalls = std::strtoull(theArgv[anArg] + 9, nullptr, 10);
      // Warm-up outside collection: builds the inputs, resolves the lazy PLT entries of OCCT's calls.
      for (const Pair& aPair : aPairs)
      {
        aPair.side[0]->drive(64);
        aPair.side[1]->drive(64);
      }
      for (const Pair& aPair : aPairs)
      {
        for (int aSide = 0; aSide < 2; ++aSide)
        {
          CALLGRIND_TOGGLE_COLLECT;
          aPair.side[aSide]->drive(aCalls);
          CALLGRIND_TOGGLE_COLLECT;
        }
      }
      std::printf("%zu members, %zu calls per side each\n", aPairs.size(), aCalls);
      return 0;
    }
  }

  // Interleaved, so that the two sides of one member run next to each other in time.
  for (const Pair& aPair : aPairs)
  {
    for (int aSide = 0; aSide < 2; ++aSide)
    {
      const std::string aName = std::string(kSideName[aSide]) + "/" + aPair.member;
      benchmark::RegisterBenchmark(aName.c_str(), aPair.side[aSide]->timed);
    }
  }
  benchmark::Initialize(&theArgc, theArgv);
  if (benchmark::ReportUnrecognizedArguments(theArgc, theArgv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
