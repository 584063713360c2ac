// TKMath-lite benchmarks: the side-neutral list of cases. Each side's compilation of a case file
// (Bench_<Group>.cxx, Bench_Eigen.cxx) adds its cases here; main pairs them by member name.
#ifndef TKMathLite_Bench_Registry_hxx
#define TKMathLite_Bench_Registry_hxx

#include <cstddef>
#include <string>
#include <vector>

namespace benchmark
{
class State;
}

namespace bench
{

//! Who computes: the real OCCT, the clone, or Eigen (the same operation, where Eigen has it).
enum Side
{
  SideOcct = 0,
  SideClone = 1,
  SideEigen = 2
};
const int kSideCount = 3;

struct CaseEntry
{
  std::string id;     //!< the case's identifier, e.g. "Quat_SetMatrix"
  std::string member; //!< e.g. "gp_Quaternion::SetMatrix"
  std::string group;  //!< "core", "coverage", ...: see Bench_Side.hxx
  Side side;
  void (*timed)(benchmark::State&); //!< Google Benchmark body
  void (*drive)(std::size_t);       //!< N calls, for instruction counting
};

inline std::vector<CaseEntry>& registry()
{
  static std::vector<CaseEntry> aCases;
  return aCases;
}

struct Registrar
{
  Registrar(const char* theId, const char* theMember, const char* theGroup, Side theSide,
            void (*theTimed)(benchmark::State&), void (*theDrive)(std::size_t))
  {
    registry().push_back(CaseEntry{theId, theMember, theGroup, theSide, theTimed, theDrive});
  }
};

} // namespace bench

#endif
