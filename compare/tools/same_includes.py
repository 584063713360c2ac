#!/usr/bin/env python3
"""TKMath-lite: after the same #include, the same headers are visible as with OCCT 7.6.3.

For every public header of inc/ that OCCT also has, one file including only that header is run through the
compiler's dependency scan (-M) twice: against OCCT's include directory and against inc/ (default mode, no
define). The test fails when, for some header H:
  - OCCT's H reaches a header of OCCT that inc/ also provides, and our H does not reach ours; or
  - OCCT's H reaches a standard or system header that our H does not reach.
So user code that relies on what OCCT's headers bring along (std::cout, std::string, sqrt, M_PI, gp_Mat after
gp_XYZ.hxx, ...) finds it after the same #include. Headers of OCCT that this library does not provide (handles,
run-time types, TCollection, ...) are listed at the end, for information.

    same_includes.py <c++ compiler> <our inc dir> <OCCT include dir> <work dir>
"""
import os
import subprocess
import sys


def reached(theCompiler, theIncludeDir, theHeader, theWork):
    """The files one #include of theHeader reaches (absolute, real paths), the source itself left out."""
    aSource = os.path.join(theWork, "include_one.cxx")
    with open(aSource, "w") as aFile:
        aFile.write(f"#include <{theHeader}>\n")
    aText = subprocess.run([theCompiler, "-std=c++17", "-M", f"-I{theIncludeDir}", aSource], check=True,
                           capture_output=True, text=True).stdout
    aFiles = aText.replace("\\\n", " ").split(":", 1)[1].split()
    return {os.path.realpath(aPath) for aPath in aFiles if os.path.realpath(aPath) != os.path.realpath(aSource)}


def main():
    aCompiler, anOurs, anOcct, aWork = sys.argv[1:5]
    anOurs = os.path.realpath(anOurs)
    anOcct = os.path.realpath(anOcct)
    os.makedirs(aWork, exist_ok=True)
    aProvided = set(os.listdir(anOurs))
    aFailures = []
    aNotProvided = set()
    aChecked = 0
    for aHeader in sorted(aProvided):
        if not os.path.exists(os.path.join(anOcct, aHeader)):
            continue
        aChecked += 1
        anOcctFiles = reached(aCompiler, anOcct, aHeader, aWork)
        anOurFiles = reached(aCompiler, anOurs, aHeader, aWork)
        anOcctProject = {os.path.basename(aPath) for aPath in anOcctFiles if aPath.startswith(anOcct + os.sep)}
        anOurProject = {os.path.basename(aPath) for aPath in anOurFiles if aPath.startswith(anOurs + os.sep)}
        anOcctSystem = {aPath for aPath in anOcctFiles if not aPath.startswith(anOcct + os.sep)}
        anOurSystem = {aPath for aPath in anOurFiles if not aPath.startswith(anOurs + os.sep)}
        aMissingProject = sorted((anOcctProject & aProvided) - anOurProject)
        aMissingSystem = sorted(anOcctSystem - anOurSystem)
        aNotProvided |= anOcctProject - aProvided
        if aMissingProject or aMissingSystem:
            aFailures.append(aHeader)
            print(f"FAIL {aHeader}:")
            if aMissingProject:
                print("  OCCT's reaches, ours does not: " + " ".join(aMissingProject))
            if aMissingSystem:
                print(f"  {len(aMissingSystem)} standard/system headers OCCT's reaches, ours does not, e.g. "
                      + " ".join(aMissingSystem[:8]))
    print(f"{aChecked} headers checked against OCCT, {len(aFailures)} differ")
    print("reached from OCCT's headers, not provided by TKMath-lite: " + " ".join(sorted(aNotProvided)))
    return 1 if aFailures or aChecked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
