#!/usr/bin/env python3
"""TKMath-lite build matrix: the verdict on one point from its report.

    matrix_verdict.py POINT REPORT.json KNOWN.txt

REPORT.json is tkml_compare_report --json --expect-differences. KNOWN.txt lists, per point, the members whose
calls may differ (OCCT's undefined behaviour, with the reason in the file). Prints the totals on the first line,
the result for the README table on the second, then one line per member that decides against the point. Exit
status 0 when the point passes: every member covered, no outcome mismatch, every call identical outside the
known members, and each known member of the point really differing there (a stale line fails).
"""
import json
import sys


def known_members(thePath, thePoint):
    aMembers = []
    with open(thePath) as aFile:
        for aLine in aFile:
            aLine = aLine.strip()
            if not aLine or aLine.startswith("#"):
                continue
            aPoint, aMember = aLine.split(" ", 1)
            if aPoint == thePoint:
                aMembers.append(aMember.strip())
    return aMembers


def main():
    aPoint, aReportPath, aKnownPath = sys.argv[1:4]
    with open(aReportPath) as aFile:
        aReport = json.load(aFile)
    aKnown = known_members(aKnownPath, aPoint)
    aSummary = aReport["summary"]
    print(f"total: {aSummary['members']} members, {aSummary['cases']} cases, {aSummary['calls']} calls, "
          f"{aSummary['identical']} bit-identical, {aSummary['outcome_mismatches']} outcome mismatches")
    aProblems = []
    aKnownDiffering = {}
    for aRow in aReport["members"]:
        anId = f"{aRow['class']}::{aRow['member']}"
        aDiffers = aRow["identical"] != aRow["calls"]
        if anId in aKnown:
            if aRow["outcome_mismatches"]:
                aProblems.append(f"{anId}: {aRow['outcome_mismatches']} outcome mismatches (known member)")
            if aDiffers:
                aKnownDiffering[anId] = aRow["calls"] - aRow["identical"]
            continue
        if aDiffers or aRow["outcome_mismatches"]:
            aCall = aRow.get("first_mismatch") or {}
            aProblems.append(f"{anId}: {aRow['calls'] - aRow['identical']} of {aRow['calls']} calls differ, "
                             f"{aRow['outcome_mismatches']} outcome mismatches; first: {aCall.get('detail', '?')}")
    for anId in aKnown:
        if anId not in aKnownDiffering:
            aProblems.append(f"{anId}: listed in {aKnownPath} for {aPoint} but gives OCCT's bits here (stale line)")
    for aList in ("uncovered", "unknown", "problems"):
        for anItem in aReport.get(aList, []):
            aProblems.append(f"{aList}: {anItem}")
    if aProblems:
        print("FAILED")
        for aProblem in aProblems:
            print(aProblem)
        return 1
    if aKnownDiffering:
        aCalls = sum(aKnownDiffering.values())
        aNames = ", ".join(sorted(aKnownDiffering))
        print(f"bit-identical, 0 outcome mismatches, except {aCalls} calls of {aNames} "
              f"(compare/tools/matrix_known.txt says why)")
    else:
        print("100 % bit-identical, 0 outcome mismatches")
    return 0


if __name__ == "__main__":
    sys.exit(main())
