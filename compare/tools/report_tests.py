#!/usr/bin/env python3
"""End-to-end tests of tkml_compare_report: options, output formats, --repro, the progress line, the man page,
and the mismatch path on a clone with one member altered on purpose.

usage: report_tests.py GROUP REPORT ALTERED_REPORT MAN_PAGE WORK_DIR
GROUP: options | formats | repro | progress | docs | altered

Each group prints one line per check and a closing 'N passed, N failed' line; it exits 1 when a check failed.
"""

import fnmatch
import json
import os
import pty
import re
import select
import shlex
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

# The member whose result the self-test build alters (compare/CMakeLists.txt, TKMATHLITE_COMPARE_ALTERED_MEMBER),
# and the header-inline member that calls it.
ALTERED = "gp_Dir::AngleWithRef(gp_Dir, gp_Dir) const"
ALTERED_CALLER = "gp_Vec::AngleWithRef(gp_Vec, gp_Vec) const"
HEX = r"-?0x[01](\.[0-9a-f]+)?p[+-][0-9]+"


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, condition, detail=""):
        if condition:
            self.passed += 1
            print("ok   " + name)
        else:
            self.failed += 1
            print("FAIL " + name + ("\n     " + detail.replace("\n", "\n     ") if detail else ""))
        return condition

    def close(self):
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0


def run(program, *args, env=None):
    """Runs the report with stderr not a terminal; returns (exit status, stdout, stderr)."""
    full_env = dict(os.environ)
    full_env.pop("TKML_COMPARE_SEED", None)
    if env:
        full_env.update(env)
    result = subprocess.run([program] + list(args), capture_output=True, text=True, env=full_env)
    return result.returncode, result.stdout, result.stderr


def report_json(program, *args, env=None):
    status, out, err = run(program, "--json", *args, env=env)
    try:
        return status, json.loads(out), err
    except ValueError as error:
        return status, None, "not JSON (%s): %s" % (error, out[:400])


def test_options(c, report):
    status, out, _ = run(report, "--help")
    c.check("--help exits 0 with the usage", status == 0 and out.startswith("usage: tkml_compare_report"))

    bad = [
        (["--bogus"], "unknown option"),
        (["--class"], "needs a value"),
        (["--class", "gp_Nope"], "unknown class 'gp_Nope'"),
        (["--class", "gp_XYZ", "--member", "NoSuchMember*"], "no member of the selected classes matches"),
        (["--rounds", "0"], "--rounds takes a whole number"),
        (["--rounds", "two"], "--rounds takes a whole number"),
        (["--rounds", "2000000"], "--rounds takes a whole number"),
        (["--seed", "x1"], "--seed takes a whole number"),
        (["--seed", "-5"], "--seed takes a whole number"),
        (["--all=yes"], "takes no value"),
        (["--repro", "no id here"], "--repro takes a call id"),
        (["--repro", "gp_XYZ::Nothing() [random] #1"], "no case 'gp_XYZ::Nothing() [random]'"),
        (["--repro", "gp_XYZ::Modulus() const [random] #1", "--class", "gp_XYZ"], "takes no --class"),
        (["--list", "--bad-inputs"], "modes of their own"),
    ]
    for args, message in bad:
        status, out, err = run(report, *args)
        c.check("bad usage %s: exit 2, '%s'" % (" ".join(args), message),
                status == 2 and message in err and out == "", "exit %d, stderr %r" % (status, err))
    status, _, err = run(report, "--class", "gp_Nope")
    c.check("an unknown class lists the known ones", "gp_Trsf" in err and "gp_Quaternion" in err, err)
    status, _, err = run(report, "--repro", "gp_XYZ::Modulus() const [nofamily] #1")
    c.check("a wrong family names the member's cases", "gp_XYZ::Modulus() const [random]" in err, err)

    # --class and --member select; the coverage check follows the selection
    status, data, err = report_json(report, "--class", "gp_XYZ")
    members = data["members"] if data else []
    c.check("--class gp_XYZ: exit 0, gp_XYZ members only",
            status == 0 and members and all(m["class"] == "gp_XYZ" for m in members), err)
    c.check("--class gp_XYZ: every public member of gp_XYZ compared",
            data and data["summary"]["public_members"] == len(members) and data["summary"]["uncovered"] == 0)
    status, data, err = report_json(report, "--class", "gp_XYZ", "--class", "gp_Mat", "--member", "Multipl*")
    names = sorted({(m["class"], m["member"]) for m in data["members"]}) if data else []
    c.check("--class twice and --member: only matching members of both classes",
            status == 0 and {n[0] for n in names} == {"gp_XYZ", "gp_Mat"}
            and all(fnmatch.fnmatchcase(n[1], "Multipl*") for n in names), repr(names))
    status, data, err = report_json(report, "--member", "gp_Vec::Angle*")
    names = [(m["class"], m["member"]) for m in data["members"]] if data else []
    c.check("--member Class::pattern matches against Class::id",
            status == 0 and names and all(n[0] == "gp_Vec" and n[1].startswith("Angle") for n in names), repr(names))

    # --rounds scales the calls, round 1 is the default run
    _, one, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*")
    _, three, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*", "--rounds", "3")
    c.check("--rounds 3 makes three times the calls",
            one and three and three["summary"]["calls"] == 3 * one["summary"]["calls"] > 0
            and three["rounds"] == 3 and three["summary"]["identical"] == three["summary"]["calls"])
    status, listed, _ = run(report, "--list", "--class", "gp_XYZ", "--rounds", "2")
    rows = [line.split("\t") for line in listed.splitlines()]
    c.check("--list: one case a line with its calls, --rounds counted",
            status == 0 and rows and all(len(r) == 2 and r[0].startswith("gp_XYZ::") and r[1] == "4000"
                                         for r in rows if "[random]" in r[0]), listed[:300])

    # --seed, TKML_COMPARE_SEED, and which one wins
    _, data, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*")
    c.check("the default seed is 20261213", data and data["seed"] == 20261213)
    _, data, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*", "--seed", "0x10")
    c.check("--seed 0x10 is seed 16, still identical",
            data and data["seed"] == 16 and data["summary"]["identical"] == data["summary"]["calls"])
    _, data, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*", env={"TKML_COMPARE_SEED": "99"})
    c.check("TKML_COMPARE_SEED sets the seed", data and data["seed"] == 99)
    _, data, _ = report_json(report, "--class", "gp_XYZ", "--member", "Modulus*", "--seed", "7",
                             env={"TKML_COMPARE_SEED": "99"})
    c.check("--seed wins over TKML_COMPARE_SEED", data and data["seed"] == 7)
    status, out, _ = run(report, "--class", "gp_XYZ", "--seed", "12345")
    c.check("the table's header prints the seed and the selection",
            status == 0 and "seed 12345" in out and "classes: gp_XYZ" in out, out[:500])


def test_formats(c, report, work_dir):
    # the table: the summary first, only what differs, --all for every row (the whole run's table is compare.report)
    status, out, _ = run(report, "--class", "gp_Ax1")
    lines = out.splitlines()
    total = next((i for i, line in enumerate(lines) if line.startswith("total: ")), None)
    c.check("table: exit 0, header names OCCT's version, headers and library",
            status == 0 and re.match(r"TKMath-lite against OpenCASCADE 7\.\d+\.\d+", out) is not None
            and "OCCT headers" in out and "OCCT library" in out and "libTKMath" in out, out[:600])
    c.check("table: the summary comes first, then 'no member differs'",
            total is not None and total < 8 and lines[total + 1].startswith("coverage: ") and "no member differs" in out
            and out.rstrip().endswith("RESULT: every selected member covered, every call identical to OCCT"),
            out[:1200])
    status, out_all, _ = run(report, "--all", "--class", "gp_Ax1")
    rows = [line for line in out_all.splitlines() if line.startswith("gp_Ax1 ")]
    status_json, data, _ = report_json(report, "--class", "gp_Ax1")
    c.check("--all: a row per member plus the class row",
            status == 0 and data and len(rows) == len(data["members"]) + 1, "%d rows" % len(rows))
    status, out_summary, _ = run(report, "--summary", "--class", "gp_Ax1", "--class", "gp_Pnt")
    class_rows = [line for line in out_summary.splitlines() if "(all " in line and " members)" in line]
    c.check("--summary: every class row, no member row",
            status == 0 and len(class_rows) == 2 and len([l for l in out_summary.splitlines()
                                                          if l.startswith(("gp_Ax1 ", "gp_Pnt "))]) == 2,
            out_summary)

    # JSON: one record per member, with the fields the issue names
    status, data, err = report_json(report)
    c.check("--json: one document, exit 0", status == 0 and data is not None, err)
    if data:
        fields = {"class", "member", "calls", "identical", "max_ulp", "outcome_mismatches", "first_mismatch"}
        members = data["members"]
        c.check("--json: a record per member with calls, identical, max_ulp, outcome_mismatches, first_mismatch",
                members and all(fields <= set(m) for m in members) and len(members) == data["summary"]["members"])
        c.check("--json: every member identical, no first mismatch",
                all(m["identical"] == m["calls"] and m["max_ulp"] == 0 and m["first_mismatch"] is None
                    for m in members))
        c.check("--json: the reference and the summary",
                data["reference"]["occt_version"].startswith("7.") and data["summary"]["calls"] > 1000000
                and data["summary"]["uncovered"] == 0 and data["exit_status"] == 0)

    # JUnit: a test case per member, one suite per class
    junit = os.path.join(work_dir, "formats.xml")
    status, out, _ = run(report, "--class", "gp_Mat", "--class", "gp_Ax2", "--junit", junit)
    try:
        tree = ElementTree.parse(junit).getroot()
    except (OSError, ElementTree.ParseError) as error:
        tree = None
        c.check("--junit writes XML", False, str(error))
    if tree is not None:
        suites = {s.get("name"): s for s in tree.iter("testsuite")}
        _, data, _ = report_json(report, "--class", "gp_Mat", "--class", "gp_Ax2")
        expected = len(data["members"]) if data else -1
        cases = list(tree.iter("testcase"))
        c.check("--junit: suites gp_Ax2 and gp_Mat, a test case per member, no failure",
                status == 0 and set(suites) == {"gp_Ax2", "gp_Mat"} and len(cases) == expected
                and tree.get("failures") == "0" and not list(tree.iter("failure")),
                "suites %s, %d cases (expected %d)" % (sorted(suites), len(cases), expected))
        c.check("--junit: classname and name are class and member",
                all(tc.get("classname") in ("gp_Mat", "gp_Ax2") and tc.get("name") for tc in cases))
        c.check("--junit still prints the table", "RESULT:" in out)
    status, _, err = run(report, "--class", "gp_Mat", "--junit", os.path.join(work_dir, "no", "such", "dir.xml"))
    c.check("--junit to an unwritable path: exit 2 with a message", status == 2 and "cannot write" in err, err)


def inputs_of(text):
    """The lines of a call block between 'inputs' and the OCCT result."""
    start = text.find("inputs\n")
    return text[start:text.find("OCCT   ", start)] if start >= 0 else ""


def call_ids(report, *selection):
    _, listed, _ = run(report, "--list", *selection)
    return [line.split("\t")[0] for line in listed.splitlines()]


def test_repro(c, report):
    cases = call_ids(report, "--class", "gp_Quaternion", "--member", "GetEulerAngles*")
    c.check("--list gives case ids", len(cases) > 0, repr(cases))
    if not cases:
        return
    call_id = cases[0] + " #17"
    status, out, err = run(report, "--repro", call_id)
    c.check("--repro of an identical call: exit 0, 'identical to OCCT'",
            status == 0 and "RESULT: identical to OCCT" in out, out + err)
    c.check("--repro prints the id, the input draws and both results in %a",
            ("call   " + call_id) in out and re.search(HEX, inputs_of(out)) is not None
            and re.search(r"OCCT   returned .*" + HEX, out) is not None
            and re.search(r"clone  returned .*" + HEX, out) is not None, out)
    again = run(report, "--repro", call_id)[1]
    c.check("--repro twice prints the same", again == out)
    status, out_json, _ = run(report, "--repro", call_id, "--json")
    try:
        record = json.loads(out_json)
    except ValueError:
        record = None
    c.check("--repro --json: the call as JSON, inputs and both sides in %a",
            status == 0 and record and record["id"] == call_id and record["identical"] is True
            and record["inputs"] and all(re.fullmatch(HEX + "|nan|-nan|inf|-inf", v)
                                         for v in record["occt"]["values"]), out_json[:400])
    seed_out = run(report, "--repro", call_id, "--seed", "5")[1]
    c.check("--repro --seed: another seed, other inputs", "seed 5" in seed_out and seed_out != out)
    throwing = call_ids(report, "--class", "gp_Dir", "--member", "gp_Dir(Standard_Real, Standard_Real, Standard_Real)")
    outcomes = [run(report, "--repro", throwing[-1] + " #%d" % i)[1] for i in range(20)] if throwing else []
    c.check("--repro of a call that throws names the exception class on both sides",
            any("OCCT   threw Standard_ConstructionError" in o and "clone  threw Standard_ConstructionError" in o
                for o in outcomes), repr(throwing))


def run_on_terminal(program, *args):
    """Runs the program with stderr on a pseudo-terminal and stdout discarded; returns what stderr showed."""
    master, slave = pty.openpty()
    env = dict(os.environ)
    env.pop("TKML_COMPARE_SEED", None)
    process = subprocess.Popen([program] + list(args), stdout=subprocess.DEVNULL, stderr=slave, env=env)
    os.close(slave)
    shown = b""
    while True:
        ready, _, _ = select.select([master], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                chunk = b""
            if not chunk:
                break
            shown += chunk
        elif process.poll() is not None:
            break
    process.wait()
    os.close(master)
    return process.returncode, shown.decode(errors="replace")


def test_progress(c, report):
    try:
        for descriptor in os.openpty():
            os.close(descriptor)
    except OSError as error:
        c.check("no pseudo-terminal on this machine (%s): the terminal checks are skipped" % error, True)
        status, _, err = run(report)
        c.check("stderr not a terminal: no progress line", status == 0 and err == "", repr(err[:200]))
        return
    start = time.monotonic()
    status, shown = run_on_terminal(report)
    seconds = time.monotonic() - start
    if seconds < 1.2:
        c.check("the whole run lasts more than a second (else no progress line is due)", False, "%.1f s" % seconds)
        return
    c.check("on a terminal: a progress line on stderr (%.1f s run)" % seconds,
            status == 0 and "calls" in shown and "%" in shown and "\r" in shown and "left" in shown, repr(shown[:300]))
    c.check("on a terminal: the line is cleared at the end", shown.endswith("\r\x1b[K"), repr(shown[-80:]))
    status, shown = run_on_terminal(report, "--no-progress")
    c.check("--no-progress: nothing on the terminal", status == 0 and shown == "", repr(shown[:200]))
    status, _, err = run(report)
    c.check("stderr not a terminal: no progress line", status == 0 and err == "", repr(err[:200]))


def test_docs(c, report, man_path):
    _, help_text, _ = run(report, "--help")
    help_options = set(re.findall(r"--[a-z][a-z-]*", help_text))
    man = open(man_path).read()
    man_plain = man.replace("\\-", "-").replace("\\fB", "").replace("\\fR", "").replace("\\fI", "")
    # the options the man page names, but not those of the cmake commands in its OTHER OCCT BUILDS example
    man_options = set(re.findall(r"--[a-z][a-z-]*", "\n".join(line for line in man_plain.splitlines()
                                                               if not line.startswith("cmake "))))
    c.check("every option of --help is in the man page", help_options <= man_options,
            "missing: %s" % sorted(help_options - man_options))
    c.check("every option of the man page is in --help", man_options <= help_options,
            "extra: %s" % sorted(man_options - help_options))
    c.check("--help names a dozen options or more", len(help_options) >= 12, repr(sorted(help_options)))
    cases = set(call_ids(report))
    examples = re.findall(r"--repro '([^']*) #\d+'", man_plain)
    c.check("the man page's --repro examples name real cases",
            examples and all(e in cases for e in examples), repr([e for e in examples if e not in cases]))
    if shutil.which("groff"):
        render = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", man_path], capture_output=True, text=True)
        c.check("groff renders the man page without warnings", render.returncode == 0 and not render.stderr.strip(),
                render.stderr)


def test_altered(c, report, altered, work_dir):
    status, out, err = run(altered, "--no-progress")
    c.check("altered clone: exit 1", status == 1, "exit %d" % status)
    c.check("altered clone: the report names the member", "DIFFERS: " + ALTERED + ":" in out, out[:2000])
    block = out[out.find("DIFFERS: " + ALTERED):]
    block = block[:block.find("\nDIFFERS: ", 1)] if "\nDIFFERS: " in block[1:] else block
    c.check("altered clone: inputs in %a", re.search(HEX, inputs_of(block)) is not None, block)
    occt = re.search(r"OCCT   returned \[(" + HEX + r")\]", block)
    clone = re.search(r"clone  returned \[(" + HEX + r")\]", block)
    c.check("altered clone: both results in %a, one bit apart",
            occt and clone and occt.group(1) != clone.group(1) and "1 ulp" in block, block)
    c.check("altered clone: the summary and the result say it",
            "RESULT: differences found" in out and re.search(r"^gp_Dir +AngleWithRef", out, re.M) is not None)
    repro = re.search(r"repro  (.*)", block)
    c.check("altered clone: a repro command per shown call", repro is not None and block.count("repro  ") == 3,
            block)
    if repro:
        words = shlex.split(repro.group(1))
        c.check("the repro command runs this program", words[0] == altered and words[1] == "--repro", repr(words))
        status, again, err = run(*words)
        c.check("--repro reproduces it: exit 1, the same results",
                status == 1 and occt and clone and ("OCCT   returned [%s]" % occt.group(1)) in again
                and ("clone  returned [%s]" % clone.group(1)) in again and "RESULT: differs from OCCT" in again,
                again + err)
        status, normal, _ = run(report, *words[1:])
        c.check("the same call on the real clone is identical", status == 0 and "identical to OCCT" in normal,
                normal)
    status, data, _ = report_json(altered, "--class", "gp_Dir", "--class", "gp_Vec", "--class", "gp_Ax1")
    differing = sorted(m["class"] + "::" + m["member"] for m in data["members"] if m["status"] != "identical") \
        if data else []
    c.check("JSON: exactly the altered member and its inline caller differ, by 1 ulp",
            status == 1 and differing == sorted([ALTERED, ALTERED_CALLER])
            and all(m["max_ulp"] == 1 and m["outcome_mismatches"] == 0 for m in data["members"]
                    if m["status"] != "identical"), repr(differing))
    record = next((m for m in data["members"] if m["class"] + "::" + m["member"] == ALTERED), None) if data else None
    first = record["first_mismatch"] if record else None
    c.check("JSON: first_mismatch with its id, inputs and both results",
            first and first["id"].startswith(ALTERED + " [") and first["inputs"]
            and first["occt"]["values"] != first["clone"]["values"]
            and all(re.fullmatch(HEX, v) for v in first["occt"]["values"] + first["clone"]["values"]), repr(first))
    junit = os.path.join(work_dir, "altered.xml")
    status, _, _ = run(altered, "--class", "gp_Dir", "--junit", junit, "--expect-differences")
    try:
        failures = [tc.get("name") for tc in ElementTree.parse(junit).getroot().iter("testcase")
                    if tc.find("failure") is not None]
    except (OSError, ElementTree.ParseError):
        failures = None
    c.check("JUnit: the altered member is the one failing test case", failures == ["AngleWithRef(gp_Dir, gp_Dir) const"],
            repr(failures))
    c.check("--expect-differences: exit 0", status == 0, "exit %d" % status)
    status, out, _ = run(altered, "--class", "gp_Dir", "--expect-differences")
    c.check("--expect-differences: the differences are reported as data",
            status == 0 and "DIFFERS: " + ALTERED in out and "reported as data" in out, out[-400:])
    status, out, _ = run(altered, "--class", "gp_XYZ", "--class", "gp_Quaternion")
    c.check("altered clone, other classes: identical, exit 0 (no false alarm)",
            status == 0 and "every selected member covered, every call identical" in out, out[-400:])


def main():
    group, report, altered, man_path, work_dir = sys.argv[1:6]
    os.makedirs(work_dir, exist_ok=True)
    c = Checks()
    if group == "options":
        test_options(c, report)
    elif group == "formats":
        test_formats(c, report, work_dir)
    elif group == "repro":
        test_repro(c, report)
    elif group == "progress":
        test_progress(c, report)
    elif group == "docs":
        test_docs(c, report, man_path)
    elif group == "altered":
        test_altered(c, report, altered, work_dir)
    else:
        print("unknown group " + group)
        return 2
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
