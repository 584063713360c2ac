#!/usr/bin/env python3
"""TKMath-lite: the library's sources never call a header-inline member that can throw.

Such a member has one symbol for everybody, but a user's No_Exception / No_<Class> define removes its check from
the user's copy; a link keeps one body, so a library member calling it out of line may end up unchecked. The
headers mark those members TKMATHLITE_CHECKED_INLINE, forced inline when the library is built. This test finds
them without trusting the marks and checks that no library object still calls one:

1. one file including every public header, compiled at -O0 with -fkeep-inline-functions as user code: every
   header-inline function gets a body; those that throw (a call to __cxa_throw), directly or through another
   header-inline function, are the members that can throw (the exception classes' own members aside);
2. every src/*.cxx compiled at -O0 as the library is (TKMATHLITE_BUILDING_LIBRARY): -O0 inlines nothing but
   always_inline functions, so a call left to one of those members is a member the marks missed.

It also checks that step 2 would see such calls: gp_Quaternion.cxx compiled as user code must call
gp_Vec::Normalized() out of line.

    TKMathLite_CheckedInline_test.py <c++ compiler> <source root> <work dir> [<c++ compiler for step 1>]

Step 1 needs GCC's -fkeep-inline-functions; with clang as the library's compiler, give g++ as the fourth argument
(which members can throw is a property of the headers, not of the compiler).
"""
import concurrent.futures
import glob
import os
import re
import subprocess
import sys

FLAGS = ["-std=c++17", "-O0", "-w", "-ffp-contract=off"]
FUNCTION = re.compile(r"^[0-9a-f]+ <(.*)>:$")
CALL = re.compile(r"R_X86_64_(?:PLT32|PC32)\s+(.*?)(?:[-+]0x[0-9a-f]+)?$")
THROWER = "__cxa_throw"
EXCEPTION_CLASS = re.compile(r"DEFINE_STANDARD_EXCEPTION\((\w+)")


def calls_of(theObject):
    """Function name -> the names its relocations point to (demangled)."""
    aText = subprocess.run(["objdump", "-dr", "-C", "--no-show-raw-insn", theObject],
                           check=True, capture_output=True, text=True).stdout
    aCalls = {}
    aCurrent = None
    for aLine in aText.splitlines():
        aMatch = FUNCTION.match(aLine)
        if aMatch:
            aCurrent = aMatch.group(1)
            aCalls.setdefault(aCurrent, set())
            continue
        aMatch = CALL.search(aLine.strip())
        if aMatch and aCurrent is not None:
            aCalls[aCurrent].add(aMatch.group(1))
    return aCalls


def compile_object(theCompiler, theSource, theObject, theIncludes, theDefines):
    aCommand = [theCompiler, *FLAGS, *theDefines, *[f"-I{aDir}" for aDir in theIncludes], "-c", theSource,
                "-o", theObject]
    subprocess.run(aCommand, check=True)
    return theObject


def throwing_members(theCompiler, theRoot, theWork):
    aHeaders = sorted(os.path.basename(aPath) for aPath in glob.glob(os.path.join(theRoot, "inc", "*.hxx")))
    aSource = os.path.join(theWork, "all_headers.cxx")
    with open(aSource, "w") as aFile:
        aFile.writelines(f"#include <{aHeader}>\n" for aHeader in aHeaders)
    anObject = compile_object(theCompiler, aSource, os.path.join(theWork, "all_headers.o"),
                              [os.path.join(theRoot, "inc")], ["-fkeep-inline-functions"])
    aCalls = calls_of(anObject)
    aThrowing = {aName for aName, aCallees in aCalls.items() if any(THROWER in aCallee for aCallee in aCallees)}
    aGrown = True
    while aGrown:
        aGrown = False
        for aName, aCallees in aCalls.items():
            if aName not in aThrowing and aCallees & aThrowing:
                aThrowing.add(aName)
                aGrown = True
    aClasses = {"Standard_Failure"}
    for aHeader in aHeaders:
        with open(os.path.join(theRoot, "inc", aHeader)) as aFile:
            aClasses.update(EXCEPTION_CLASS.findall(aFile.read()))
    return {aName for aName in aThrowing
            if not any(aName.startswith(aClass + "::") for aClass in aClasses)}


def main():
    aCompiler, aRoot, aWork = sys.argv[1:4]
    aScanCompiler = sys.argv[4] if len(sys.argv) > 4 else aCompiler
    os.makedirs(aWork, exist_ok=True)
    anIncludes = [os.path.join(aRoot, "inc"), os.path.join(aRoot, "src")]
    aThrowing = throwing_members(aScanCompiler, aRoot, aWork)
    # The members the issue of the trap was found with must be among them, or the search itself is broken.
    for anExpected in ("gp_Dir::gp_Dir(gp_XYZ const&)", "gp_Vec::Normalized() const", "gp_Mat::Value(int, int) const"):
        if anExpected not in aThrowing:
            print(f"FAIL: {anExpected} not found among the header-inline members that can throw")
            return 1
    print(f"{len(aThrowing)} header-inline members can throw")

    aSources = sorted(glob.glob(os.path.join(aRoot, "src", "*.cxx")))
    aJobs = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as aPool:
        for aSource in aSources:
            anObject = os.path.join(aWork, os.path.basename(aSource) + ".library.o")
            aJobs.append((aSource, aPool.submit(compile_object, aCompiler, aSource, anObject, anIncludes,
                                               ["-DTKMATHLITE_BUILDING_LIBRARY"])))
        aUserObject = os.path.join(aWork, "gp_Quaternion.cxx.user.o")
        aUserJob = aPool.submit(compile_object, aCompiler, os.path.join(aRoot, "src", "gp_Quaternion.cxx"),
                                aUserObject, anIncludes, [])

    aUserCalls = set().union(*calls_of(aUserJob.result()).values())
    if "gp_Vec::Normalized() const" not in aUserCalls:
        print("FAIL: gp_Quaternion.cxx built as user code does not call gp_Vec::Normalized(): the check is blind")
        return 1

    aMissed = 0
    for aSource, aJob in aJobs:
        for aName, aCallees in sorted(calls_of(aJob.result()).items()):
            for aCallee in sorted(aCallees & aThrowing):
                print(f"FAIL: {os.path.basename(aSource)}: {aName} calls {aCallee} out of line; "
                      f"mark it TKMATHLITE_CHECKED_INLINE")
                aMissed += 1
    print(f"{len(aSources)} library sources: {aMissed} out-of-line calls of members that can throw")
    return 1 if aMissed else 0


if __name__ == "__main__":
    sys.exit(main())
