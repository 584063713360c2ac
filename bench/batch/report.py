#!/usr/bin/env python3
"""The batch benchmark's table, from tkml_bench_batch's --benchmark_out JSON (bench/batch/run.sh).

  report.py RESULTS.json [--markdown FILE] [--update-docs FILE...]

For each operation (trsf_points, quat_vectors) and length (10^3, 10^6 points): time per point of every
implementation (the median of the repetitions), the speed-up over OCCT's loop, and at 10^6 points the memory
traffic in GB/s (three doubles read and three written per point) beside a plain copy of the same bytes.
Then the issue's targets, each met or not: the batch function at the instruction set the CPU's dispatch picks
>= 3x OCCT's loop, and at least as fast as each of Eigen's ways (per point, and as one 3 x n expression).
--update-docs replaces the text between <!-- bench:batch:begin --> and <!-- bench:batch:end --> in each FILE.
Exit status 0 whatever the figures (a timing is reported, not tested); 2 when the JSON lacks a case.
"""
import argparse
import json
import re
import sys

OPERATIONS = [("trsf_points", "gp_Trsf applied to points (gp_Pnt::Transformed)"),
              ("quat_vectors", "gp_Quaternion applied to vectors (gp_Quaternion::Multiply(gp_Vec))")]
IMPLEMENTATIONS = [("occt_loop", "OCCT 7.6.3, member in a loop"),
                   ("clone_loop", "TKMath-lite, member in a loop"),
                   ("batch_scalar", "TKMathLite batch, scalar"),
                   ("batch_sse2", "TKMathLite batch, SSE2"),
                   ("batch_avx2", "TKMathLite batch, AVX2"),
                   ("batch_avx512", "TKMathLite batch, AVX-512F"),
                   ("eigen_loop", "Eigen 3.4, operator* per point"),
                   ("eigen_matrix3x", "Eigen 3.4, one Matrix3Xd expression"),
                   ("copy", "memcpy of the same bytes")]
LENGTHS = [1000, 1000000]


def load(path):
    with open(path) as aFile:
        aData = json.load(aFile)
    aResults = {}
    aRepetitions = {}
    for aRun in aData["benchmarks"]:
        if aRun.get("error_occurred"):
            continue
        aName = aRun.get("run_name", aRun["name"])
        if aRun.get("run_type") == "aggregate" and aRun.get("aggregate_name") != "median":
            continue
        if aRun.get("run_type") == "aggregate" or aName not in aResults:
            aResults[aName] = aRun
        aRepetitions[aName] = aRepetitions.get(aName, 0) + (aRun.get("run_type") != "aggregate")
    return aResults, aData.get("context", {})


def nsPerPoint(theRun):
    return 1e9 / theRun["items_per_second"]


def table(theResults, theOperation, theTitle):
    aLines = ["**%s**" % theTitle, "",
              "| implementation | ns/point, 10^3 | ns/point, 10^6 | OCCT loop / this, 10^3 | 10^6 | GB/s at 10^6 |",
              "|---|---:|---:|---:|---:|---:|"]
    for aKey, aLabel in IMPLEMENTATIONS:
        aRow = [aLabel]
        aTimes = []
        for aLength in LENGTHS:
            aRun = theResults.get("%s/%s/%d" % (theOperation, aKey, aLength))
            aTimes.append(nsPerPoint(aRun) if aRun else None)
            aRow.append("%.2f" % aTimes[-1] if aRun else "-")
        for anIndex, aLength in enumerate(LENGTHS):
            aBase = theResults.get("%s/occt_loop/%d" % (theOperation, aLength))
            aRow.append("%.2f" % (nsPerPoint(aBase) / aTimes[anIndex]) if aBase and aTimes[anIndex] else "-")
        aLarge = theResults.get("%s/%s/%d" % (theOperation, aKey, LENGTHS[-1]))
        aRow.append("%.1f" % (aLarge["bytes_per_second"] / 1e9) if aLarge else "-")
        aLines.append("| " + " | ".join(aRow) + " |")
    return aLines


def bestBatch(theResults, theOperation, theLength):
    for aKey in ("batch_avx512", "batch_avx2", "batch_sse2", "batch_scalar"):
        aRun = theResults.get("%s/%s/%d" % (theOperation, aKey, theLength))
        if aRun:
            return aKey, aRun
    return None, None


def targets(theResults):
    aLines = []
    for anOperation, _ in OPERATIONS:
        for aLength in LENGTHS:
            aKey, aBatch = bestBatch(theResults, anOperation, aLength)
            if aBatch is None:
                continue
            aTime = nsPerPoint(aBatch)
            for aRival, aFactor in (("occt_loop", 3.0), ("eigen_loop", 1.0), ("eigen_matrix3x", 1.0)):
                aRun = theResults.get("%s/%s/%d" % (anOperation, aRival, aLength))
                if aRun is None:
                    continue
                aRatio = nsPerPoint(aRun) / aTime
                aLines.append("- %s, %d points: %s is %.2fx %s (target >= %g): %s" %
                              (anOperation, aLength, aKey, aRatio, aRival, aFactor,
                               "met" if aRatio >= aFactor else "NOT met"))
            aCopy = theResults.get("%s/copy/%d" % (anOperation, aLength))
            if aCopy and aLength == LENGTHS[-1]:
                aLines.append("- %s, %d points: %s moves %.1f GB/s, a copy of the same bytes %.1f GB/s (%.0f %%)" %
                              (anOperation, aLength, aKey, aBatch["bytes_per_second"] / 1e9,
                               aCopy["bytes_per_second"] / 1e9,
                               100.0 * aBatch["bytes_per_second"] / aCopy["bytes_per_second"]))
    return aLines


def main():
    aParser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    aParser.add_argument("results")
    aParser.add_argument("--markdown")
    aParser.add_argument("--update-docs", nargs="*", default=[])
    anArgs = aParser.parse_args()
    aResults, aContext = load(anArgs.results)
    aMissing = ["%s/%s/%d" % (o, i, n) for o, _ in OPERATIONS for i, _ in IMPLEMENTATIONS for n in LENGTHS
                if "%s/%s/%d" % (o, i, n) not in aResults and i not in ("batch_avx2", "batch_avx512")
                and not i.startswith("eigen")]
    aLines = []
    for anOperation, aTitle in OPERATIONS:
        aLines += table(aResults, anOperation, aTitle) + [""]
    aLines += targets(aResults)
    aText = "\n".join(aLines) + "\n"
    sys.stdout.write(aText)
    if anArgs.markdown:
        with open(anArgs.markdown, "w") as aFile:
            aFile.write(aText)
    for aPath in anArgs.update_docs:
        with open(aPath) as aFile:
            aDoc = aFile.read()
        aNew, aCount = re.subn(r"(<!-- bench:batch:begin -->\n).*?(<!-- bench:batch:end -->)",
                               lambda m: m.group(1) + aText + m.group(2), aDoc, flags=re.S)
        if aCount != 1:
            sys.exit("report.py: %s has no bench:batch markers" % aPath)
        with open(aPath, "w") as aFile:
            aFile.write(aNew)
    if aMissing:
        sys.exit(print("report.py: no result for " + ", ".join(aMissing), file=sys.stderr) or 2)


if __name__ == "__main__":
    main()
