#!/usr/bin/env python3
"""Bad input: each case must exit with the documented status, name the line and the field on stderr,
and leave on stdout exactly the complete lines of the good rotations before it (never a partial one).

usage: run_bad_input.py GPROT"""

import subprocess
import sys

GOOD = "1 0 0 90\n0 1 0 45\n"  # two good axis-angle lines before the bad one (batch cases)

# (name, arguments, stdin or None, exit status, texts the message must contain, good lines before)
CASES = [
    ("not a number", ["--from", "axis-angle", "--deg"], GOOD + "1 0 0.5x 90\n", 1,
     ["line 3", "field 3 (z)", '"0.5x" is not a number'], 2),
    ("too few numbers", ["--from", "axis-angle"], GOOD + "1 0 0\n", 1,
     ["line 3", "needs 4 numbers (x y z angle)", "found 3"], 2),
    ("too many numbers", ["--from", "quat"], "0 0 0 1\n0 0 0 1 5\n", 1,
     ["line 2", "more than 4 numbers"], 1),
    ("infinite value", ["--from", "euler:gp_YawPitchRoll"], "0 0 0\n0 inf 0\n", 1,
     ["line 2", "field 2 (beta)", "not a finite number"], 1),
    ("NaN", ["--from", "YawPitchRoll"], "nan 0 0\n", 1, ["line 1", "field 1 (alpha)", "not a finite"], 0),
    ("out of range", ["--from", "matrix"], "1 0 0 0 1 0 0 0 1e400\n", 1,
     ["line 1", "field 9 (m33)", "out of the range"], 0),
    # found by fuzz/gprot (regressions/hex-exponent-with-two-signs): libstdc++'s from_chars read 0x1p+-1 as 0.5
    ("two signs in a hexadecimal exponent", ["--from", "quat"], "0 0 0 1\n0x1p+-1 0 0 1\n", 1,
     ["line 2", "field 1 (x)", '"0x1p+-1" is not a number'], 1),
    # found by fuzz/gprot (regressions/out-of-range-then-not-a-number): was "out of the range of a double"
    ("out of range, then more characters", ["--from", "quat"], "0 0 0 1\n1e400x 0 0 1\n0x6p6666x 0 0 1\n", 1,
     ["line 2", "field 1 (x)", '"1e400x" is not a number'], 1),
    # found by fuzz/gprot (regressions/hex-prefix-then-inf): from_chars read the "inf" after "0x" as infinity
    ("infinity after a hexadecimal prefix", ["--from", "quat"], "0 0 0 1\n0xinf 0 0 1\n0xnan 0 0 1\n", 1,
     ["line 2", "field 1 (x)", '"0xinf" is not a number'], 1),
    ("not orthonormal", ["--from", "matrix"], "1 0 0 0 1 0 0 0 1\n1 0 0 0 2 0 0 0 1\n", 1,
     ["line 2", "fields 1-9", "not a rotation matrix", "|M^T M - I| is 3", "tolerance 2e-06"], 1),
    ("six-decimal matrix accepted by default, refused by --tol 1e-7",
     ["--from", "matrix", "--tol", "1e-7"], "1 0 0 0 0.707107 -0.707107 0 0.707107 0.707107\n", 1,
     ["line 1", "not a rotation matrix", "tolerance 1e-07"], 0),
    ("slightly scaled matrix (1.00001)", ["--from", "matrix"],
     "1 0 0 0 0.707107 -0.707107 0 0.707107 0.707107\n1.00001 0 0 0 1 0 0 0 1\n", 1,
     ["line 2", "|M^T M - I| is 2e-05"], 1),
    ("reflection", ["--from", "matrix"], "1 0 0 0 1 0 0 0 -1\n", 1,
     ["line 1", "determinant -1", "reflection"], 0),
    ("zero axis", ["--from", "axis-angle"], GOOD + "0 0 0 1\n", 1,
     ["line 3", "fields 1-3 (x y z)", "zero length"], 2),
    ("zero quaternion", ["--from", "quat"], "0 0 0 1\n0 0 0 0\n", 1,
     ["line 2", "fields 1-4", "zero length"], 1),
    ("tiny quaternion", ["--from", "quat"], "1e-200 0 0 0\n", 1, ["line 1", "out of range"], 0),
    ("line too long", ["--from", "quat"], "0 0 0 1\n" + "0 " * 40000 + "\n", 1,
     ["line 2", "longer than 65535"], 1),
    ("bad value on the command line", ["--from", "axis-angle", "1", "0", "zero", "90"], None, 1,
     ["command line", "field 3 (z)", '"zero" is not a number'], 0),
    ("unknown sequence", ["--from", "euler:gp_Intrinsic_XXZ", "0", "0", "0"], None, 2,
     ["unknown rotation form", "gp_Intrinsic_XXZ"], 0),
    ("unknown option", ["--from", "quat", "--frobnicate"], "", 2, ["unknown option --frobnicate"], 0),
    ("no --from", ["--to", "quat"], "", 2, ["--from FORM is required"], 0),
    ("bad --digits", ["--from", "quat", "--digits", "18"], "", 2, ["--digits", "1 to 17"], 0),
]


def check_stdout(name, stdout, good_lines):
    if stdout and not stdout.endswith("\n"):
        return "stdout ends with a partial line: %r" % stdout[-60:]
    lines = stdout.splitlines()
    if len(lines) != good_lines:
        return "stdout has %d lines, expected the %d good ones: %r" % (len(lines), good_lines, stdout[:200])
    return None


def main():
    gprot = sys.argv[1]
    failures = 0
    for name, args, stdin, status, texts, good_lines in CASES:
        result = subprocess.run([gprot] + args, input=stdin, capture_output=True, text=True)
        problems = []
        if result.returncode != status:
            problems.append("exit %d, expected %d" % (result.returncode, status))
        problems += ["message lacks %r" % t for t in texts if t not in result.stderr]
        stdout_problem = check_stdout(name, result.stdout, good_lines)
        if stdout_problem:
            problems.append(stdout_problem)
        if problems:
            failures += 1
            print("FAIL %s: %s\n     stderr: %s" % (name, "; ".join(problems), result.stderr.strip()))
        else:
            print("ok   %-55s %s" % (name, result.stderr.strip().splitlines()[0]))

    # --keep-going: every bad line reported, the good ones all converted, exit 1 at the end.
    text = "1 0 0 90\nx 0 0 90\n0 1 0 90\n0 0 0 90\n0 0 1 90\n"
    result = subprocess.run([gprot, "--from", "axis-angle", "--deg", "--keep-going", "--json"], input=text,
                            capture_output=True, text=True)
    lines = result.stdout.splitlines()
    expected_lines = ['"line":1', '"line":3', '"line":5']
    if (result.returncode != 1 or len(lines) != 3 or not all(l.startswith("{" + e) for l, e in zip(lines, expected_lines))
            or "line 2, field 1" not in result.stderr or "line 4, fields 1-3" not in result.stderr
            or "2 of 5 lines refused" not in result.stderr):
        failures += 1
        print("FAIL --keep-going: exit %d\n%s%s" % (result.returncode, result.stdout, result.stderr))
    else:
        print("ok   --keep-going: lines 1, 3, 5 converted, 2 and 4 reported, exit 1")
    print("%d of %d cases failed" % (failures, len(CASES) + 1))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
