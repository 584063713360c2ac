#!/usr/bin/env python3
"""TKMath-lite: a member is compiled out of line exactly where OCCT 7.6.3 compiles it out of line.

OCCT's out-of-line members are the functions its libraries export (strong symbols, nm -D); ours are the strong
symbols our archive defines. Header-inline functions leave no strong symbol in either. The test fails when:
  - our archive defines a function OCCT's libraries do not export (we compile out of line what OCCT has
    inline: user builds then contract it differently on FMA targets, and No_Exception reaches it differently);
  - OCCT exports a member of a class this library provides, or a free function declared in an OCCT header
    this library provides, and our archive does not define it (we have it inline, or not at all);
but for the "symbol" lines of not_provided.txt ("symbol+" lines: what we define and OCCT does not). A line
there that no longer differs fails too. Helpers of our own (TKMathLite_*, anonymous namespaces) and the batch functions (TKMathLite::) are left out.

    same_split.py <nm> <our archive> <OCCT inc dir> <our inc dir> <not_provided.txt> <OCCT library>...
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import members  # noqa: E402

# How members.py spells a parameter type, against how the demangler spells it, for the free functions.
TYPEDEFS = {
    "Standard_Real": "double", "Standard_Integer": "int", "Standard_Boolean": "bool", "Standard_CString": "char*",
    "Standard_Size": "unsignedlong", "Standard_Address": "void*", "Standard_ShortReal": "float",
    "Standard_Character": "char", "Standard_ExtString": "char16_t*", "Standard_Utf32Char": "char32_t",
}


def normalised(theSignature):
    """A signature with const, references and spaces removed, typedefs resolved: 'Sqrt(double)'."""
    aName, _, aParams = theSignature.partition("(")
    aParams = aParams.rsplit(")", 1)[0]
    aTypes = []
    for aType in [aPart.strip() for aPart in aParams.split(",") if aPart.strip()]:
        aType = re.sub(r"\bconst\b|&", "", aType)
        for aTypedef, aBuiltin in TYPEDEFS.items():
            aType = re.sub(r"\b%s\b" % aTypedef, aBuiltin, aType)
        aTypes.append(aType.replace(" ", ""))
    return "%s(%s)" % (aName.strip(), ",".join(aTypes))


def strong_symbols(theNm, thePath, theDynamic):
    aCommand = [theNm, "--defined-only"] + (["-D"] if theDynamic else []) + [thePath]
    aText = subprocess.run(aCommand, check=True, capture_output=True, text=True).stdout
    aMangled = [aFields[2] for aFields in (aLine.split() for aLine in aText.splitlines())
                if len(aFields) == 3 and aFields[1] == "T"]
    aDemangled = subprocess.run(["c++filt"], input="\n".join(aMangled), check=True, capture_output=True,
                                text=True).stdout.splitlines()
    return {re.sub(r" \[clone [^]]*\]$", "", aName) for aName in aDemangled}


def read_not_provided(thePath):
    aMissing, anExtra = set(), set()
    for aLine in open(thePath, encoding="utf-8"):
        aLine = aLine.strip()
        if aLine.startswith("symbol "):
            aMissing.add(aLine[len("symbol "):].strip())
        elif aLine.startswith("symbol+ "):
            anExtra.add(aLine[len("symbol+ "):].strip())
    return aMissing, anExtra


def main():
    aNm, anArchive, anOcctInc, anOurInc, aListPath = sys.argv[1:6]
    anOcctLibraries = sys.argv[6:]
    aKnownMissing, aKnownExtra = read_not_provided(aListPath)

    # What is in scope: the classes our headers define, and the free functions OCCT declares in the headers
    # this library provides (with a normalised signature, as the demangler would give it).
    aClasses = set()
    aFreeFunctions = set()
    for aName in os.listdir(anOurInc):
        aText = open(os.path.join(anOurInc, aName), encoding="utf-8").read()
        aClasses |= set(re.findall(r"^\s*class\s+(\w+)\s*(?::[^;{]*)?\{", aText, flags=re.M))
        anOcctHeader = os.path.join(anOcctInc, aName)
        if os.path.exists(anOcctHeader):
            anOwner = aName.rsplit(".", 1)[0]
            for anId in members.members_of(anOcctHeader):
                aClass, _, aMember = anId.strip().partition("::")
                if aClass == anOwner and anOwner not in aClasses:
                    aFreeFunctions.add(normalised(aMember))

    ours = {aName for aName in strong_symbols(aNm, anArchive, False)
            if not aName.startswith(("TKMathLite_", "TKMathLite::", "(anonymous namespace)"))}
    occt = set()
    for aLibrary in anOcctLibraries:
        occt |= strong_symbols(aNm, aLibrary, True)

    def in_scope(theSymbol):
        aHead = theSymbol.split("(")[0]
        if "::" in aHead:
            return aHead.split("::")[0] in aClasses
        # an extern "C" function has no parameter list in its symbol
        return normalised(theSymbol if "(" in theSymbol else theSymbol + "(...)") in aFreeFunctions or \
            any(aFree.startswith(theSymbol + "(") for aFree in aFreeFunctions if "(" not in theSymbol)

    aFailures = 0
    aSeen = set()
    for aSymbol in sorted(ours - occt):
        if aSymbol in aKnownExtra:
            aSeen.add(aSymbol)
            continue
        print(f"FAIL out of line here, not in OCCT's libraries: {aSymbol}")
        aFailures += 1
    anOcctInScope = {aSymbol for aSymbol in occt if in_scope(aSymbol)}
    for aSymbol in sorted(anOcctInScope - ours):
        if aSymbol in aKnownMissing:
            aSeen.add(aSymbol)
            continue
        print(f"FAIL out of line in OCCT, not defined by our archive: {aSymbol}")
        aFailures += 1
    for aSymbol in sorted((aKnownMissing | aKnownExtra) - aSeen):
        print(f"FAIL not_provided.txt: symbol '{aSymbol}' no longer differs; remove the line")
        aFailures += 1
    print(f"{len(ours)} out-of-line functions here, {len(anOcctInScope)} in OCCT for the same classes and headers, "
          f"{len(aSeen)} known differences, {aFailures} failures")
    return 1 if aFailures or not ours else 0


if __name__ == "__main__":
    sys.exit(main())
