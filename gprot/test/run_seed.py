#!/usr/bin/env python3
"""The seed example through gprot (a quarter turn about X, to a matrix and to yaw-pitch-roll), on the
command line, in batch mode and as JSON, against the numbers OCCT 7.6.3 gives (seed_example.expected).
Runs without OCCT.

usage: run_seed.py GPROT seed_example.expected"""

import json
import subprocess
import sys

TO = ["--to", "matrix,euler:gp_YawPitchRoll"]


def run(gprot, args, stdin=None):
    result = subprocess.run([gprot] + args, input=stdin, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit("FAIL gprot %s: exit %d\n%s" % (" ".join(args), result.returncode, result.stderr))
    return result.stdout


def numbers_of_block(text):
    """The numbers of a labelled block: every token that reads as a float, labels skipped."""
    values = []
    for line in text.splitlines():
        for token in line.split():
            try:
                values.append(float.fromhex(token) if "0x" in token else float(token))
            except ValueError:
                pass
    return values


def same_bits(a, b):
    return a.hex() == b.hex()


def main():
    gprot, expected_path = sys.argv[1:3]
    expected = {}
    for line in open(expected_path):
        if line.strip() and not line.startswith("#"):
            key, *tokens = line.split()
            expected[key] = [float.fromhex(t) for t in tokens]
    checks = {
        "command line, radians": ("rad", numbers_of_block(
            run(gprot, ["--from", "axis-angle", "1", "0", "0", "0x1.921fb54442d18p+0", "--hex"] + TO))),
        "command line, degrees": ("deg", numbers_of_block(
            run(gprot, ["--from", "axis-angle", "1", "0", "0", "90", "--deg", "--hex"] + TO))),
        "batch, degrees": ("deg", numbers_of_block(
            run(gprot, ["--from", "axis-angle", "--deg", "--hex"] + TO, "1 0 0 90\n"))),
        "batch, --exact": ("deg", numbers_of_block(
            run(gprot, ["--from", "axis-angle", "--deg", "--exact"] + TO, "1,0,0,90\n"))),
    }
    # parse_int=float: JSON's "-0" must stay a negative zero.
    record = json.loads(run(gprot, ["--from", "axis-angle", "--deg", "--json"] + TO, "1 0 0 90\n"), parse_int=float)
    checks["batch, JSON"] = ("deg", [v for row in record["matrix"] for v in row]
                             + record["euler"]["gp_YawPitchRoll"])
    failures = 0
    for name, (key, values) in checks.items():
        want = expected[key]
        if len(values) != len(want) or not all(same_bits(a, b) for a, b in zip(values, want)):
            print("FAIL %s:\n  gprot %s\n  OCCT  %s" % (name, [v.hex() for v in values], [v.hex() for v in want]))
            failures += 1
        else:
            print("ok   %s: matrix and yaw-pitch-roll as OCCT gives them" % name)
    # What people see by default: the 12-digit aligned text.
    print(run(gprot, ["--from", "axis-angle", "1", "0", "0", "90", "--deg"] + TO), end="")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
