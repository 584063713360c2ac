#!/usr/bin/env python3
"""TKMath-lite benchmarks: merge timed passes and callgrind counts into one table and a chart.

analyse.py --list LIST --json PASS1.json [--json PASS2.json ...] [--callgrind ANNOTATED --calls N]
           [--markdown OUT.md] [--plot-data OUT.dat]
Per member and side the time is the smallest CPU time over the passes (the least disturbed run on a
shared machine); instructions per call are callgrind's inclusive count of the case's driver over N.
"""
import argparse
import json
import math
import re
import sys


def read_list(path):
    members = []
    for line in open(path):
        line = line.rstrip("\n")
        if line:
            case_id, member = line.split("\t", 1)
            members.append((case_id, member))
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


def read_counts(path, calls):
    counts = {}
    pattern = re.compile(r"^\s*([\d,]+)\s.*?(occt|clone)_side::bench_drive_(\w+)\(")
    for line in open(path):
        match = pattern.match(line)
        if match:
            counts[(match.group(3), match.group(2))] = int(match.group(1).replace(",", "")) / calls
    return counts


def geomean(values):
    values = [v for v in values if v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--list", required=True)
    parser.add_argument("--json", action="append", default=[])
    parser.add_argument("--callgrind")
    parser.add_argument("--calls", type=int, default=1)
    parser.add_argument("--markdown")
    parser.add_argument("--plot-data")
    parser.add_argument("--floor", type=float, default=0.95)
    args = parser.parse_args()

    members = read_list(args.list)
    times = read_times(args.json) if args.json else {}
    counts = read_counts(args.callgrind, args.calls) if args.callgrind else {}

    rows = []
    for case_id, member in members:
        t_occt, t_clone = times.get((member, "occt")), times.get((member, "clone"))
        i_occt, i_clone = counts.get((case_id, "occt")), counts.get((case_id, "clone"))
        rows.append((member, t_occt, t_clone, t_occt / t_clone if t_occt and t_clone else None,
                     i_occt, i_clone, i_occt / i_clone if i_occt and i_clone else None))

    def num(value, digits):
        return "-" if value is None else f"{value:.{digits}f}"

    header = ("| member | OCCT ns | clone ns | time OCCT/clone | OCCT instr/call | clone instr/call | instr OCCT/clone |\n"
              "| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    lines = [header]
    for member, t_o, t_c, t_r, i_o, i_c, i_r in rows:
        lines.append(f"| `{member}` | {num(t_o, 2)} | {num(t_c, 2)} | {num(t_r, 2)} | {num(i_o, 1)} | {num(i_c, 1)} | {num(i_r, 2)} |")
    time_ratios = [r[3] for r in rows if r[3]]
    instr_ratios = [r[6] for r in rows if r[6]]
    gm_time, gm_instr = geomean(time_ratios), geomean(instr_ratios)
    lines.append(f"| **geometric mean** | | | **{num(gm_time, 2)}** | | | **{num(gm_instr, 2)}** |")
    table = "\n".join(lines)
    print(table)
    print()

    slow_time = [(r[0], r[3]) for r in rows if r[3] is not None and r[3] < args.floor]
    slow_instr = [(r[0], r[6]) for r in rows if r[6] is not None and r[6] < args.floor]
    print(f"members: {len(rows)}")
    if time_ratios:
        print(f"time  OCCT/clone: geometric mean {gm_time:.3f}, min {min(time_ratios):.3f}, max {max(time_ratios):.3f}; "
              f"below {args.floor}: {len(slow_time)} " + ", ".join(f"{m} ({r:.2f})" for m, r in slow_time))
    if instr_ratios:
        print(f"instr OCCT/clone: geometric mean {gm_instr:.3f}, min {min(instr_ratios):.3f}, max {max(instr_ratios):.3f}; "
              f"below {args.floor}: {len(slow_instr)} " + ", ".join(f"{m} ({r:.2f})" for m, r in slow_instr))

    if args.markdown:
        with open(args.markdown, "w") as out:
            out.write(table + "\n")
    if args.plot_data:
        with open(args.plot_data, "w") as out:
            out.write("# member time_ratio instr_ratio\n")
            for member, _, _, t_r, _, _, i_r in rows:
                label = member.replace("gp_Quaternion", "Quat").replace("Angles", "").replace('"', "")
                out.write(f"\"{label}\" {t_r if t_r else 'NaN'} {i_r if i_r else 'NaN'}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
