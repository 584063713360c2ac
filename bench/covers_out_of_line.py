#!/usr/bin/env python3
"""TKMath-lite benchmarks: every member OCCT compiles out of line has a case.

The members to cover are the gp functions OCCT's library exports (strong symbols, nm -D: `gp::` and `gp_*::`).
A case covers them by its member name (`tkml_bench --list`, second column):
  - `Class::Member(T1, T2)`: the overload whose parameter types are T1, T2 (const, references and spaces left
    out, Standard_ typedefs read as the types they name); `Class::Member()` the overload without parameters;
  - `Class::Member` or `Class::Member(label)` where the label is not a list of types (`Extrinsic_XYZ`,
    `static`): every overload, allowed only where OCCT exports a single one (else the name is ambiguous).
Names of members OCCT does not export (header-inline products, interpolations) cover nothing and are fine.

    covers_out_of_line.py <tkml_bench> <OCCT library>...

Prints what is not covered and ambiguous names, and exits 1 on any; else the counts, exit 0.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "compare", "tools"))
import members  # noqa: E402  (the comparison suite's reader of member ids: its parameter splitting)

# The spelling of a type in a case name, against the demangler's spelling in a symbol.
TYPEDEFS = {
    "Standard_Real": "double", "Standard_Integer": "int", "Standard_Boolean": "bool",
    "Standard_ShortReal": "float", "Standard_OStream": "std::ostream", "Standard_SStream": "std::stringstream",
}
BUILTINS = {"double", "int", "bool", "float", "unsigned", "char", "long"}


def types_of(theParams):
    """The normalised parameter types of 'T1 const&, T2' (an empty list for an empty string)."""
    aTypes = []
    for aType in [aPart.strip() for aPart in members.split_params(theParams) if aPart.strip()]:
        aType = re.sub(r"\bconst\b|&", "", aType)
        aType = re.sub(r"std::__cxx11::basic_stringstream<.*>", "std::stringstream", aType)
        for aTypedef, aType2 in TYPEDEFS.items():
            aType = re.sub(r"\b%s\b" % aTypedef, aType2, aType)
        aTypes.append(aType.replace(" ", ""))
    return aTypes


def is_type_list(theTypes):
    return all(aType.startswith(("gp_", "std::", "TColStd_", "NCollection_")) or aType.rstrip("*") in BUILTINS
               for aType in theTypes)


def exported(theLibraries):
    """{'Class::Member': [normalised parameter types, one list per overload]} of the gp functions exported."""
    aSymbols = {}
    for aLibrary in theLibraries:
        aText = subprocess.run(["nm", "-DC", "--defined-only", aLibrary], check=True, capture_output=True,
                               text=True).stdout
        for aLine in aText.splitlines():
            aFields = aLine.split(" ", 2)
            if len(aFields) != 3 or aFields[1] != "T" or not re.match(r"gp(_\w+)?::", aFields[2]):
                continue
            aName = re.sub(r" \[clone [^]]*\]$", "", aFields[2])
            aHead, _, aRest = aName.partition("(")
            aParams = aRest.rsplit(")", 1)[0]
            aSymbols.setdefault(aHead, [])
            if types_of(aParams) not in aSymbols[aHead]:
                aSymbols[aHead].append(types_of(aParams))
    return aSymbols


def main():
    aBench, aLibraries = sys.argv[1], sys.argv[2:]
    aList = subprocess.run([aBench, "--list"], check=True, capture_output=True, text=True).stdout
    aNames = sorted({aLine.split("\t")[1] for aLine in aList.splitlines() if aLine.count("\t") >= 3})
    aSymbols = exported(aLibraries)
    aCovered = set()
    aFailures = 0
    for aName in aNames:
        aHead, anOpen, aRest = aName.partition("(")
        if aHead not in aSymbols:
            continue
        aTypes = types_of(aRest.rsplit(")", 1)[0]) if anOpen else None
        if aTypes is not None and is_type_list(aTypes):
            if aTypes in aSymbols[aHead]:
                aCovered.add((aHead, tuple(aTypes)))
            continue
        if len(aSymbols[aHead]) > 1:
            print(f"FAIL case '{aName}': OCCT exports {len(aSymbols[aHead])} overloads of {aHead}; name the "
                  "parameter types")
            aFailures += 1
            continue
        aCovered.add((aHead, tuple(aSymbols[aHead][0])))
    aTotal = 0
    for aHead in sorted(aSymbols):
        for aTypes in aSymbols[aHead]:
            aTotal += 1
            if (aHead, tuple(aTypes)) not in aCovered:
                print(f"FAIL no case for {aHead}({', '.join(aTypes)})")
                aFailures += 1
    print(f"{aTotal} gp functions exported by OCCT, {len(aCovered)} covered by the {len(aNames)} benchmarked "
          f"members, {aFailures} failures")
    return 1 if aFailures or not aCovered else 0


if __name__ == "__main__":
    sys.exit(main())
