// TKMath-lite benchmarks: the driver. Pairs each member's OCCT and clone cases (and Eigen's, where Eigen
// has the same operation) and runs them side by side, either timed (Google Benchmark, the default) or
// counted (--icount=N under callgrind).
//
//   tkml_bench [Google Benchmark flags]   timed; names are "occt/<member>", "clone/<member>" and
//                                         "eigen/<member>"
//   tkml_bench --icount=N                 N calls of every case, for valgrind --tool=callgrind
//                                         --collect-atstart=no (collection is switched on around
//                                         each case's driver only, after a warm-up)
//   tkml_bench --list                     one line per member: case id, member name, group and the
//                                         sides that run it ("occt,clone" or "occt,clone,eigen"),
//                                         separated by tabs

#include <benchmark/benchmark.h>

#include <algorithm>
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

//! The members sorted by name (the order of static initialisation across the case files is the linker's,
//! and differs between builds), each with its sides (OCCT, clone, Eigen or null).
struct Pair
{
  std::string member;
  const bench::CaseEntry* side[bench::kSideCount] = {nullptr, nullptr, nullptr};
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
      aPairs.push_back(Pair{anEntry.member, {nullptr, nullptr, nullptr}});
    }
    if (aPairs[aFound->second].side[anEntry.side] != nullptr)
    {
      std::fprintf(stderr, "member %s is benchmarked twice on one side (ids %s and %s)\n", anEntry.member.c_str(),
                   aPairs[aFound->second].side[anEntry.side]->id.c_str(), anEntry.id.c_str());
      std::exit(2);
    }
    aPairs[aFound->second].side[anEntry.side] = &anEntry;
  }
  std::sort(aPairs.begin(), aPairs.end(), [](const Pair& theA, const Pair& theB) { return theA.member < theB.member; });
  return aPairs;
}

const char* const kSideName[bench::kSideCount] = {"occt", "clone", "eigen"};

} // namespace

int main(int theArgc, char** theArgv)
{
  const std::vector<Pair> aPairs = pairs();
  for (const Pair& aPair : aPairs)
  {
    if (aPair.side[0] == nullptr || aPair.side[1] == nullptr)
    {
      std::fprintf(stderr, "member %s lacks its OCCT or its clone case (a name spelt differently?)\n",
                   aPair.member.c_str());
      return 2;
    }
    for (int aSide = 1; aSide < bench::kSideCount; ++aSide)
    {
      if (aPair.side[aSide] != nullptr && aPair.side[aSide]->group != aPair.side[0]->group)
      {
        std::fprintf(stderr, "member %s is in group %s on one side, %s on another\n", aPair.member.c_str(),
                     aPair.side[0]->group.c_str(), aPair.side[aSide]->group.c_str());
        return 2;
      }
    }
  }

  for (int anArg = 1; anArg < theArgc; ++anArg)
  {
    if (std::strcmp(theArgv[anArg], "--list") == 0)
    {
      for (const Pair& aPair : aPairs)
      {
        std::printf("%s\t%s\t%s\t%s\n", aPair.side[0]->id.c_str(), aPair.member.c_str(), aPair.side[0]->group.c_str(),
                    aPair.side[bench::SideEigen] != nullptr ? "occt,clone,eigen" : "occt,clone");
      }
      return 0;
    }
    if (std::strncmp(theArgv[anArg], "--icount=", 9) == 0)
    {
      const std::size_t aCalls = std::strtoull(theArgv[anArg] + 9, nullptr, 10);
      // Warm-up outside collection: builds the inputs, resolves the lazy PLT entries of OCCT's calls.
      for (const Pair& aPair : aPairs)
      {
        for (const bench::CaseEntry* anEntry : aPair.side)
        {
          if (anEntry != nullptr)
            anEntry->drive(64);
        }
      }
      for (const Pair& aPair : aPairs)
      {
        for (int aSide = 0; aSide < bench::kSideCount; ++aSide)
        {
          if (aPair.side[aSide] == nullptr)
            continue;
          CALLGRIND_TOGGLE_COLLECT;
          aPair.side[aSide]->drive(aCalls);
          CALLGRIND_TOGGLE_COLLECT;
        }
      }
      std::printf("%zu members, %zu calls per side each\n", aPairs.size(), aCalls);
      return 0;
    }
  }

  // Interleaved, so that the sides of one member run next to each other in time.
  for (const Pair& aPair : aPairs)
  {
    for (int aSide = 0; aSide < bench::kSideCount; ++aSide)
    {
      if (aPair.side[aSide] == nullptr)
        continue;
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
