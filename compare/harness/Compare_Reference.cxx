// TKMath-lite comparison suite: what the reference OCCT of this build is (compiled against OCCT only).
//
// Fills cmp::reference() at static-initialisation time: the version of the headers, where they and the TKMath
// library this process loaded are, OCCT's build type as its package states it, and a probe of whether OCCT's
// compiled members raise their exceptions (an OCCT built without them, No_Exception, does not).
#include "harness/Compare_Types.hxx"

#include <Standard_Failure.hxx>
#include <Standard_Version.hxx>
#include <gp.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>

#include <climits>
#include <cstdlib>
#include <dlfcn.h>
#include <string>

#ifndef CMP_OCCT_INCLUDE_DIR
#define CMP_OCCT_INCLUDE_DIR ""
#endif
#ifndef CMP_OCCT_BUILD_TYPE
#define CMP_OCCT_BUILD_TYPE ""
#endif

namespace
{
//! 1 when OCCT's compiled gp_Trsf::SetScale rejects a null factor (Standard_ConstructionError), as it does when
//! OCCT was built with its exceptions; 0 when it accepts it.
int compiledMembersRaise()
{
  try
  {
    gp_Trsf aTrsf;
    aTrsf.SetScale(gp_Pnt(0.0, 0.0, 0.0), 0.0);
  }
  catch (const Standard_Failure&)
  {
    return 1;
  }
  return 0;
}

//! The file that holds TKMath's gp::Origin in this process, links resolved ("" when unknown).
std::string loadedLibrary()
{
  Dl_info anInfo;
  if (dladdr(reinterpret_cast<void*>(&gp::Origin), &anInfo) == 0 || anInfo.dli_fname == nullptr)
  {
    return std::string();
  }
  char aResolved[PATH_MAX];
  return realpath(anInfo.dli_fname, aResolved) != nullptr ? std::string(aResolved) : std::string(anInfo.dli_fname);
}

const bool kDescribed = []
{
  cmp::Reference& aReference = cmp::reference();
#ifdef OCC_VERSION_DEVELOPMENT
  aReference.version = OCC_VERSION_COMPLETE "." OCC_VERSION_DEVELOPMENT;
#else
  aReference.version = OCC_VERSION_COMPLETE;
#endif
  aReference.versionHex = OCC_VERSION_HEX;
  aReference.headers = CMP_OCCT_INCLUDE_DIR;
  aReference.buildType = CMP_OCCT_BUILD_TYPE;
  aReference.library = loadedLibrary();
  aReference.compiledMembersRaise = &compiledMembersRaise;
  return true;
}();
} // namespace
