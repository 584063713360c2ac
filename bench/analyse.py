#!/usr/bin/env python3
"""TKMath-lite benchmarks: merge timed passes and callgrind counts into one table and a chart.

analyse.py --list LIST --json PASS1.json [--json PASS2.json ...]
           [--callgrind ANNOTATED [--callgrind ANNOTATED2 ...] --calls N] [--markdown OUT.md] [--plot-data OUT.dat]
Per member and side the time is the smallest CPU time over the passes (the least disturbed run on a
shared machine); instructions per call are callgrind's inclusive count of the case's driver over N.
The members come from several executables (one per group): LIST holds the --list lines of all of them,
each pass gives one json file per executable, each executable one annotated callgrind output.
The geometric means are given over all members and over each group of the list's third column
("core": the members the benchmark issue named and the hot inline products; "coverage": the other
out-of-line members), so that neither group's mean hides the other's.
"""
import argparse
import json
import math
import re
import sys


def read_list(path):
    """(case id, member, group) per line; a list without the group column puts every member in ""."""
    members = []
    for line in open(path):
        line = line.rstrip("\n")
        if line:
            fields = line.split("\t")
            members.append((fields[0], fields[1], fields[2] if len(fields) > 2 else ""))
    for column, what in ((0, "case id"), (1, "member")):
        seen = set()
        for entry in members:
            if entry[column] in seen:
                sys.exit(f"{path}: {what} {entry[column]} listed twice (in two executables?)")
            seen.add(entry[column])
    return members


def read_times(paths):
    best = {}
    for path in paths:
        for run in json.load(open(path))["benchmarks"]:
            if run.get("run_type", "iteration") != "iteration":
                continue
            side, member = run["name"].split("/", 1)
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[run.get("time_unit", "ns")]
            value = run["cpu_time"] * scale
            key = (member, side)
            best[key] = min(best.get(key, value), value)
    return best


def read_counts(paths, calls):
    """Instructions per call by (case id, side), from callgrind_annotate --inclusive=yes outputs. A part
    GCC split off a driver ("[clone .cold]") is counted in the driver's inclusive count already."""
    counts = {}
    pattern = re.compile(r"^\s*([\d,]+)\s.*?(occt|clone)_side::bench_drive_(\w+)\(unsigned long\)(?! \[clone )")
    for path in paths:
        for line in open(path):
            match = pattern.match(line)
            if match:
                key = (match.group(3), match.group(2))
                if key in counts:
                    sys.exit(f"{path}: {key[1]} case {key[0]} counted twice")
                counts[key] = int(match.group(1).replace(",", "")) / calls
    return counts


def geomean(values):
    values = [v for v in values if v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--list", required=True)
    parser.add_argument("--json", action="append", default=[])
    parser.add_argument("--callgrind", action="append", default=[])
    parser.add_argument("--calls", type=int, default=1)
    parser.add_argument("--markdown")
    parser.add_argument("--plot-data")
    parser.add_argument("--floor", type=float, default=0.95)
    args = parser.parse_args()

    members = read_list(args.list)
    times = read_times(args.json) if args.json else {}
    counts = read_counts(args.callgrind, args.calls) if args.callgrind else {}

    rows = []
    for case_id, member, group in members:
        t_occt, t_clone = times.get((member, "occt")), times.get((member, "clone"))
        i_occt, i_clone = counts.get((case_id, "occt")), counts.get((case_id, "clone"))
        rows.append((member, t_occt, t_clone, t_occt / t_clone if t_occt and t_clone else None,
                     i_occt, i_clone, i_occt / i_clone if i_occt and i_clone else None, group))

    # The scopes of the geometric means: everything, then each group in order of first appearance.
    groups = list(dict.fromkeys(r[7] for r in rows if r[7]))
    scopes = [("all", rows)] + [(g, [r for r in rows if r[7] == g]) for g in groups]

    def num(value, digits):
        return "-" if value is None else f"{value:.{digits}f}"

    def ratios_of(scope_rows, column):
        return [r[column] for r in scope_rows if r[column]]

    def scope_mean(scope_rows, column):
        ratios = ratios_of(scope_rows, column)
        return geomean(ratios) if ratios else None

    header = ("| member | group | OCCT ns | clone ns | time OCCT/clone | OCCT instr/call | clone instr/call | instr OCCT/clone |\n"
              "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    lines = [header]
    for member, t_o, t_c, t_r, i_o, i_c, i_r, group in rows:
        lines.append(f"| `{member}` | {group} | {num(t_o, 2)} | {num(t_c, 2)} | {num(t_r, 2)} | "
                     f"{num(i_o, 1)} | {num(i_c, 1)} | {num(i_r, 2)} |")
    for scope, scope_rows in scopes:
        lines.append(f"| **geometric mean, {scope} ({len(scope_rows)})** | | | | **{num(scope_mean(scope_rows, 3), 2)}** "
                     f"| | | **{num(scope_mean(scope_rows, 6), 2)}** |")
    table = "\n".join(lines)
    print(table)
    print()

    print(f"members: {len(rows)}" + "".join(f", {g}: {len(r)}" for g, r in scopes[1:]))
    # One line per scope; the members below the floor are named on the line of all of them.
    for label, column in (("time ", 3), ("instr", 6)):
        for scope, scope_rows in scopes:
            ratios = ratios_of(scope_rows, column)
            if not ratios:
                continue
            slow = [(r[0], r[column]) for r in scope_rows if r[column] is not None and r[column] < args.floor]
            names = ", ".join(f"{m} ({r:.2f})" for m, r in slow) if scope == "all" else ""
            print(f"{label} OCCT/clone, {scope} ({len(ratios)}): geometric mean {geomean(ratios):.3f}, "
                  f"min {min(ratios):.3f}, max {max(ratios):.3f}; below {args.floor}: {len(slow)} {names}".rstrip())

    if args.markdown:
        with open(args.markdown, "w") as out:
            out.write(table + "\n")
    if args.plot_data:
        # One block per group (gnuplot's "index"), in the order of the table; ratio.gp draws a panel each.
        with open(args.plot_data, "w") as out:
            out.write("# member time_ratio instr_ratio group\n")
            for block, (scope, scope_rows) in enumerate(scopes[1:] if groups else scopes):
                out.write("\n\n" if block else "")
                for member, _, _, t_r, _, _, i_r, group in scope_rows:
                    label = member.replace("gp_Quaternion", "Quat").replace("Angles", "").replace('"', "")
                    out.write(f"\"{label}\" {t_r if t_r else 'NaN'} {i_r if i_r else 'NaN'} \"{group or scope}\"\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
