#!/usr/bin/env python3
"""TKMath-lite: every header declares the members OCCT 7.6.3's header of the same name declares.

For each header of inc/ that OCCT also has, the member ids of both (members.py, the ids the comparison suite
uses) must be the same set, but for the "api" lines of not_provided.txt. A line there that no longer differs
fails too, so the list shrinks as the library grows.

    same_api.py <our inc dir> <OCCT include dir> <not_provided.txt>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import members  # noqa: E402


def read_not_provided(thePath, theKind):
    aLines = set()
    for aLine in open(thePath, encoding="utf-8"):
        aLine = aLine.strip()
        if aLine.startswith(theKind + " "):
            aLines.add(aLine[len(theKind) + 1:].strip())
    return aLines


def main():
    anOurs, anOcct, aListPath = sys.argv[1:4]
    anAllowed = read_not_provided(aListPath, "api")
    aSeenAllowed = set()
    aFailures = 0
    aHeaders = 0
    for aName in sorted(os.listdir(anOurs)):
        anOcctHeader = os.path.join(anOcct, aName)
        if not os.path.exists(anOcctHeader):
            continue
        aHeaders += 1
        anOcctIds = {anId.strip() for anId in members.members_of(anOcctHeader)}
        anOurIds = {anId.strip() for anId in members.members_of(os.path.join(anOurs, aName))}
        for anId in sorted(anOcctIds - anOurIds):
            if anId in anAllowed:
                aSeenAllowed.add(anId)
                continue
            print(f"FAIL {aName}: OCCT declares {anId}, this library does not")
            aFailures += 1
        for anId in sorted(anOurIds - anOcctIds):
            print(f"FAIL {aName}: this library declares {anId}, OCCT does not")
            aFailures += 1
    for anId in sorted(anAllowed - aSeenAllowed):
        print(f"FAIL not_provided.txt: 'api {anId}' is no longer missing; remove the line")
        aFailures += 1
    print(f"{aHeaders} headers compared with OCCT's, {len(aSeenAllowed)} known omissions, {aFailures} differences")
    return 1 if aFailures or aHeaders == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
