// TKMath-lite comparison suite: the side switch and the case registration macros.
//
// A compare/<Class>_compare.cxx file is compiled once with CMP_SIDE_OCCT (OCCT's headers first on the
// include path) and once with CMP_SIDE_CLONE (inc/ first, clone in namespace TKMATHLITE_NAMESPACE).
// CMP_SIDE_BEGIN opens a namespace of that side, so the two compilations define no common symbol.
#ifndef TKMathLite_Compare_Side_hxx
#define TKMathLite_Compare_Side_hxx

#include <cxxabi.h>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include <Standard_Failure.hxx>

#include "harness/Compare_Input.hxx"
#include "harness/Compare_Types.hxx"

#if defined(CMP_SIDE_OCCT) == defined(CMP_SIDE_CLONE)
#error "compile a comparison file with exactly one of CMP_SIDE_OCCT and CMP_SIDE_CLONE"
#endif

// The version of the reference OCCT (its OCC_VERSION_HEX, 0x070603 for 7.6.3), the same number on both sides, so
// that a case which does not compile against some OCCT can be guarded on both alike:
//   #if CMP_OCCT_VERSION_HEX >= 0x070800
//   CMP_LEFT_OUT(gp_Foo, "Bar() const", "gp_Foo::Bar was removed in OCCT 7.8");
//   #else
//   CMP_CASE(gp_Foo, "Bar() const", random) { ... }
//   #endif
#if !defined(CMP_OCCT_VERSION_HEX)
#error "CMP_OCCT_VERSION_HEX (OCC_VERSION_HEX of the reference OCCT) comes from the build, see compare/CMakeLists.txt"
#endif
#if defined(CMP_SIDE_OCCT)
#include <Standard_Version.hxx>
static_assert(CMP_OCCT_VERSION_HEX == OCC_VERSION_HEX,
              "CMP_OCCT_VERSION_HEX differs from the OCCT headers on the include path: reconfigure");
#endif

#if defined(CMP_SIDE_OCCT)
#define CMP_SIDE_NS occt_side
#define CMP_SIDE_INDEX 0
#define CMP_SIDE_BEGIN                                                                                                 \
  namespace occt_side                                                                                                  \
  {
#else
#if !defined(TKMATHLITE_NAMESPACE)
#error "the clone side needs TKMATHLITE_NAMESPACE"
#endif
#define CMP_SIDE_NS clone_side
#define CMP_SIDE_INDEX 1
#define CMP_SIDE_BEGIN                                                                                                 \
  namespace clone_side                                                                                                 \
  {                                                                                                                    \
  using namespace ::TKMATHLITE_NAMESPACE;
#endif
#define CMP_SIDE_END }

//! 1 when the user-side code of this build has the header-inline index checks compiled out (No_Exception or
//! No_Standard_OutOfRange, see TKMATHLITE_COMPARE_USER_DEFINES), else 0.
#if defined(No_Exception) || defined(No_Standard_OutOfRange)
#define CMP_INDEX_CHECKS_OFF 1
#else
#define CMP_INDEX_CHECKS_OFF 0
#endif

namespace CMP_SIDE_NS
{
#if defined(CMP_SIDE_CLONE)
using namespace ::TKMATHLITE_NAMESPACE;
#endif

//! The index to hand to a header-inline accessor (gp_XYZ::Coord, gp_Mat::Value, gp_Trsf::Value, ...), valid
//! range 1..theLast. Unchanged while the accessor checks its index (out-of-range draws must throw on both
//! sides); with the check compiled out, OCCT's accessor would read or write outside the object, which is
//! undefined behaviour and nothing to compare, so an out-of-range draw becomes 1 + (|index| mod theLast).
//! Takes the draw as an argument, so both builds consume the same draws in the same order.
inline int validIndexWhenUnchecked(int theIndex, int theLast = 3)
{
#if CMP_INDEX_CHECKS_OFF
  if (theIndex < 1 || theIndex > theLast)
  {
    const int aRest = theIndex % theLast; // in (-theLast, theLast), no overflow for INT_MIN
    return 1 + (aRest < 0 ? -aRest : aRest);
  }
#else
  (void)theLast;
#endif
  return theIndex;
}

//! The class name of an exception without any namespace: both libraries' classes compare by name.
inline std::string exceptionName(const std::type_info& theType)
{
  int aStatus = 0;
  char* aPlain = abi::__cxa_demangle(theType.name(), nullptr, nullptr, &aStatus);
  std::string aName = (aStatus == 0 && aPlain != nullptr) ? aPlain : theType.name();
  std::free(aPlain);
  const std::string::size_type aColon = aName.rfind("::");
  return aColon == std::string::npos ? aName : aName.substr(aColon + 2);
}

//! Runs one call of a case on this side; an escaping exception becomes the outcome.
inline void runOnThisSide(cmp::CaseBody theBody, cmp::In& theIn, cmp::Out& theOut)
{
  try
  {
    theBody(theIn, theOut);
    theOut.outcome = "none";
  }
  catch (const Standard_Failure& theFailure)
  {
    theOut.outcome = exceptionName(typeid(theFailure));
  }
  catch (const std::exception& theError)
  {
    theOut.outcome = "std:" + exceptionName(typeid(theError));
  }
  catch (...)
  {
    theOut.outcome = "unknown exception";
  }
}
} // namespace CMP_SIDE_NS

// A case body need not use both of its parameters (a constant takes no input; a case may only check a throw).
#if defined(__GNUC__)
#define CMP_MAYBE_UNUSED __attribute__((unused))
#else
#define CMP_MAYBE_UNUSED
#endif

#define CMP_CAT_(a, b) a##b
#define CMP_CAT(a, b) CMP_CAT_(a, b)

//! A comparison case with a tolerance; only for a case whose comment says why bits cannot match.
#define CMP_CASE_TOL(theClass, theMember, theFamily, theCases, theMaxUlp)                                              \
  static void CMP_CAT(cmpCase_, __LINE__)(::cmp::In & in, ::cmp::Out & out);                                           \
  static const ::cmp::Registrar CMP_CAT(cmpRegistrar_, __LINE__)(CMP_SIDE_INDEX, #theClass, theMember, #theFamily,     \
                                                                 theCases, theMaxUlp, &CMP_CAT(cmpCase_, __LINE__),    \
                                                                 &::CMP_SIDE_NS::runOnThisSide, __FILE__, __LINE__);   \
  static void CMP_CAT(cmpCase_, __LINE__)(::cmp::In & in CMP_MAYBE_UNUSED, ::cmp::Out & out CMP_MAYBE_UNUSED)

//! A comparison case of theCases calls, bit for bit.
#define CMP_CASE_N(theClass, theMember, theFamily, theCases) CMP_CASE_TOL(theClass, theMember, theFamily, theCases, 0)

//! A comparison case of cmp::kDefaultCases calls, bit for bit.
#define CMP_CASE(theClass, theMember, theFamily) CMP_CASE_TOL(theClass, theMember, theFamily, ::cmp::kDefaultCases, 0)

//! A member not compared against the OCCT this file is compiled for, with the reason the report prints: for a case
//! that does not compile against that OCCT (a member it lacks or names otherwise), in place of the case, under a
//! CMP_OCCT_VERSION_HEX guard. The report lists it as left out; it is no coverage failure.
#define CMP_LEFT_OUT(theClass, theMember, theReason)                                                                   \
  static const ::cmp::LeftOutRegistrar CMP_CAT(cmpLeftOut_, __LINE__)(CMP_SIDE_INDEX, #theClass, theMember, theReason, \
                                                                      __FILE__, __LINE__)

#endif
