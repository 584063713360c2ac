#!/usr/bin/env python3
"""gprot --help and the man page describe the same options, --list-sequences gives OCCT's 26 names,
and the man page's seed example is what gprot prints.

usage: run_docs.py GPROT gprot.1"""

import re
import shutil
import subprocess
import sys


def main():
    gprot, man_path = sys.argv[1:3]
    failures = []
    result = subprocess.run([gprot, "--help"], capture_output=True, text=True)
    if result.returncode != 0 or "usage: gprot" not in result.stdout:
        failures.append("--help: exit %d" % result.returncode)
    help_options = set(re.findall(r"--[a-z][a-z-]*", result.stdout))
    man = open(man_path).read()
    man_plain = man.replace("\\-", "-").replace("\\fB", "").replace("\\fR", "")
    man_options = set(re.findall(r"--[a-z][a-z-]*", man_plain))
    for option in sorted(help_options - man_options):
        failures.append("%s is in --help but not in the man page" % option)
    for option in sorted(man_options - help_options):
        failures.append("%s is in the man page but not in --help" % option)

    names = subprocess.run([gprot, "--list-sequences"], capture_output=True, text=True).stdout.split()
    if len(names) != 26 or names[0] != "gp_EulerAngles" or names[-1] != "gp_Intrinsic_ZYZ":
        failures.append("--list-sequences: %r" % names)
    for name in names:
        if name not in man_plain:
            failures.append("%s missing from the man page" % name)

    # The man page's first example, as gprot prints it today.
    example = re.search(r"\$ (gprot --from axis-angle 1 0 0 90 --deg[^\n]*)\n(.*?)\n\.fi", man_plain, re.S)
    if not example:
        failures.append("the seed example is missing from the man page")
    else:
        printed = subprocess.run([gprot] + example.group(1).split()[1:], capture_output=True, text=True).stdout
        if printed.split() != example.group(2).split():
            failures.append("the man page's seed example differs from gprot's output:\n%s" % printed)

    if shutil.which("groff"):
        render = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", man_path], capture_output=True, text=True)
        if render.returncode != 0 or render.stderr.strip():
            failures.append("groff: %s" % render.stderr.strip())

    for failure in failures:
        print("FAIL " + failure)
    print("%d options in --help and in gprot.1; %d sequence names; %d problems"
          % (len(help_options), len(names), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
