#!/usr/bin/env python3
"""gprot against OCCT: for every input form (and degrees), run gprot --to all --hex and the oracle
gprot_golden_occt (built against the real OCCT 7.6.3) on the same lines and require the same bits.

usage: run_golden.py GPROT ORACLE WORKDIR [SEED]"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gprot_test_inputs  # noqa: E402

COUNT = 400  # random rotations per form, besides the branch cases


def column_names():
    names = ["quat.x", "quat.y", "quat.z", "quat.w"]
    names += ["m%d%d" % (r, c) for r in range(1, 4) for c in range(1, 4)]
    names += ["axis.x", "axis.y", "axis.z", "angle"]
    for seq in gprot_test_inputs.SEQUENCES:
        names += [seq + ".alpha", seq + ".beta", seq + ".gamma"]
    return names


def main():
    gprot, oracle, workdir = sys.argv[1:4]
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else int(os.environ.get("GPROT_TEST_SEED", "20240607"))
    print("seed %d (GPROT_TEST_SEED overrides)" % seed)
    os.makedirs(workdir, exist_ok=True)
    names = column_names()
    total_lines = 0
    total_values = 0
    failures = 0
    for name, form, oracle_form, degrees, lines in gprot_test_inputs.cases(seed, COUNT):
        text = "\n".join(lines) + "\n"
        with open(os.path.join(workdir, name + ".in"), "w") as handle:
            handle.write(text)
        unit = ["--deg"] if degrees else []
        ours = subprocess.run([gprot, "--from", form, "--to", "all", "--hex"] + unit,
                              input=text, capture_output=True, text=True)
        theirs = subprocess.run([oracle, oracle_form] + (["deg"] if degrees else []),
                                input=text, capture_output=True, text=True)
        if ours.returncode != 0 or theirs.returncode != 0:
            print("FAIL %s: exit codes gprot %d, oracle %d\n%s%s" % (name, ours.returncode, theirs.returncode,
                                                                  ours.stderr, theirs.stderr))
            failures += 1
            continue
        our_lines = ours.stdout.splitlines()
        their_lines = theirs.stdout.splitlines()
        if len(our_lines) != len(lines) or len(their_lines) != len(lines):
            print("FAIL %s: %d input lines, gprot wrote %d, oracle %d" % (name, len(lines), len(our_lines),
                                                                      len(their_lines)))
            failures += 1
            continue
        shown = 0
        for number, (mine, ref, source) in enumerate(zip(our_lines, their_lines, lines), start=1):
            a, b = mine.split(), ref.split()
            if len(a) != len(names) or len(b) != len(names):
                print("FAIL %s line %d: %d values from gprot, %d from the oracle, %d expected"
                      % (name, number, len(a), len(b), len(names)))
                failures += 1
                break
            for column, (x, y) in enumerate(zip(a, b)):
                total_values += 1
                if x != y:
                    failures += 1
                    if shown < 5:
                        print("FAIL %s line %d (%s), %s: gprot %s, OCCT %s" % (name, number, source,
                                                                              names[column], x, y))
                        shown += 1
        total_lines += len(lines)
        print("%-28s %5d rotations, %s" % (name, len(lines), "degrees" if degrees else "radians"))
    print("%d rotations, %d values compared with OCCT, %d differences" % (total_lines, total_values, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
