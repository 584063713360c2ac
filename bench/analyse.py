#!/usr/bin/env python3
"""TKMath-lite benchmarks: the results of one bench/run.sh run, every user build side by side.

analyse.py --results DIR [--markdown OUT.md] [--plot-dir DIR] [--update-docs FILE ...] [--check-instructions]
           [--check-builds NAME,...]

DIR is what bench/run.sh wrote: builds.tsv (one line per user build: name, description, the target of the
geometric mean over the core group or "-"), and per build a directory DIR/<name> with members.tsv
(tkml_bench --list), pass<k>.json (Google Benchmark, one per timed pass), callgrind.txt
(callgrind_annotate --inclusive=yes) and calls (the calls per case the counts were made with).

Per member, build and side the time is the smallest CPU time over the passes (the least disturbed run on a
shared machine); instructions per call are callgrind's inclusive count of the case's driver over the calls.
Ratios are OCCT / clone: above 1 the clone is faster. The targets: every member at >= 0.95 in time and in
instructions in every build; the geometric mean of the time ratios over the core group at least the build's
target. The exit status is 0 whatever the numbers, unless --check-instructions is given: then 1 when a
member's instruction ratio is below 0.95 in some build (instruction counts do not depend on the machine's
load, so CI can hold them); --check-builds limits that to the builds named.

--update-docs replaces, in each FILE, the text between "<!-- bench:NAME:begin -->" and
"<!-- bench:NAME:end -->" by the generated block NAME: "summary" (the targets per build), "eigen" (time
per call of OCCT, the clone and Eigen where Eigen has the same operation), "members" (the ratios of every
member in every build), "tables" (the full table of each build). A file holds only the blocks it marks.
"""
import argparse
import json
import math
import os
import re
import sys

FLOOR = 0.95
SIDES = ("occt", "clone", "eigen")


def read_builds(results):
    builds = []
    for line in open(os.path.join(results, "builds.tsv")):
        fields = line.rstrip("\n").split("\t")
        if len(fields) >= 2 and fields[0]:
            target = fields[2] if len(fields) > 2 and fields[2] not in ("", "-") else None
            builds.append({"name": fields[0], "what": fields[1], "target": float(target) if target else None})
    return builds


def read_list(path):
    """(case id, member, group, sides) per line, in the executable's order."""
    members = []
    for line in open(path):
        fields = line.rstrip("\n").split("\t")
        if len(fields) >= 3:
            sides = tuple(fields[3].split(",")) if len(fields) > 3 else ("occt", "clone")
            members.append((fields[0], fields[1], fields[2], sides))
    for column, what in ((0, "case id"), (1, "member")):
        seen = set()
        for entry in members:
            if entry[column] in seen:
                sys.exit(f"{path}: {what} {entry[column]} listed twice")
            seen.add(entry[column])
    return members


def read_times(paths):
    """Smallest CPU time in ns by (member, side) over the passes."""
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
    """Instructions per call by (case id, side), from a callgrind_annotate --inclusive=yes output. A part
    the compiler split off a driver ("[clone .cold]") is counted in the driver's inclusive count already."""
    counts = {}
    pattern = re.compile(r"^\s*([\d,]+)\s.*?(occt|clone|eigen)_side::bench_drive_(\w+)\(unsigned long\)(?! \[clone )")
    for line in open(path):
        match = pattern.match(line)
        if match:
            key = (match.group(3), match.group(2))
            if key in counts:
                sys.exit(f"{path}: {key[1]} case {key[0]} counted twice")
            counts[key] = int(match.group(1).replace(",", "")) / calls
    return counts


def geomean(values):
    values = [v for v in values if v and v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else None


def num(value, digits):
    return "-" if value is None else f"{value:.{digits}f}"


def ratio(a, b):
    return a / b if a and b else None


class Build:
    """One user build's rows: per member the times and counts of each side and the two ratios."""

    def __init__(self, results, spec):
        self.name, self.what, self.target = spec["name"], spec["what"], spec["target"]
        here = os.path.join(results, self.name)
        self.members = read_list(os.path.join(here, "members.tsv"))
        passes = sorted(f for f in os.listdir(here) if re.match(r"pass\d+\.json$", f))
        self.passes = len(passes)
        times = read_times([os.path.join(here, f) for f in passes])
        counts = {}
        self.calls = None
        if os.path.exists(os.path.join(here, "callgrind.txt")):
            self.calls = int(open(os.path.join(here, "calls")).read().strip())
            counts = read_counts(os.path.join(here, "callgrind.txt"), self.calls)
        self.rows = {}
        for case_id, member, group, sides in self.members:
            row = {"id": case_id, "member": member, "group": group, "sides": sides}
            for side in SIDES:
                row["t_" + side] = times.get((member, side))
                row["i_" + side] = counts.get((case_id, side))
            row["t_ratio"] = ratio(row["t_occt"], row["t_clone"])
            row["i_ratio"] = ratio(row["i_occt"], row["i_clone"])
            self.rows[member] = row
        # Core first, then coverage, then any other group in the order of its first member.
        groups = list(dict.fromkeys(m[2] for m in self.members))
        self.groups = [g for g in ("core", "coverage") if g in groups] + [g for g in groups if g not in ("core", "coverage")]
        self.order = [m[1] for g in self.groups for m in self.members if m[2] == g]

    def scope(self, group=None):
        return [self.rows[m] for m in self.order if group is None or self.rows[m]["group"] == group]

    def stats(self, key, group=None):
        values = [r[key] for r in self.scope(group) if r[key]]
        if not values:
            return None
        low = min(self.scope(group), key=lambda r: r[key] if r[key] else float("inf"))
        return {"n": len(values), "geomean": geomean(values), "min": low[key], "min_member": low["member"],
                "below": [(r["member"], r[key]) for r in self.scope(group) if r[key] is not None and r[key] < FLOOR]}


def short(member):
    return member.replace("gp_Quaternion", "Quat").replace("Angles", "").replace("gp_", "")


def summary_block(builds):
    lines = ["| user build | core: time (instr) | all: time (instr) | lowest member, time | lowest member, instr "
             "| below 0.95 (time / instr) | core target | met |",
             "| --- | ---: | ---: | --- | --- | ---: | ---: | --- |"]
    for b in builds:
        tc, ic, ta, ia = b.stats("t_ratio", "core"), b.stats("i_ratio", "core"), b.stats("t_ratio"), b.stats("i_ratio")

        def g(s):
            return num(s["geomean"], 2) if s else "-"

        def low(s):
            return f"{s['min']:.2f} `{short(s['min_member'])}`" if s else "-"

        below = f"{len(ta['below']) if ta else '-'} / {len(ia['below']) if ia else '-'}"
        met = verdict(b)
        lines.append(f"| {b.what} | **{g(tc)}** ({g(ic)}) | {g(ta)} ({g(ia)}) | {low(ta)} | {low(ia)} | {below} | "
                     f"{'≥ ' + num(b.target, 1) if b.target else '-'} | {met} |")
    return "\n".join(lines)


def verdict(b):
    """'yes' when the build meets its targets, else what is missing."""
    missing = []
    ta, ia, tc = b.stats("t_ratio"), b.stats("i_ratio"), b.stats("t_ratio", "core")
    if ta and ta["below"]:
        missing.append(f"{len(ta['below'])} below 0.95 in time")
    if ia and ia["below"]:
        missing.append(f"{len(ia['below'])} below 0.95 in instructions")
    if b.target and tc and tc["geomean"] < b.target:
        missing.append(f"core {tc['geomean']:.2f} < {b.target:.1f}")
    if not ta:
        missing.append("not timed")
    if not ia:
        missing.append("not counted")
    return "yes" if not missing else "no: " + ", ".join(missing)


def eigen_members(builds):
    return [m for m in builds[0].order if "eigen" in builds[0].rows[m]["sides"]]


def build_cells(builds, member, cell):
    """One table cell per build for a member: cell(row), or "-" where the build has no row for it."""
    return [cell(b.rows[member]) if b.rows.get(member) else "-" for b in builds]


def eigen_block(builds):
    head = "| operation (OCCT member) | " + " | ".join(f"{b.what.split(',')[0]}: OCCT / clone / Eigen" for b in builds) + " |"
    lines = [head, "| --- |" + " ---: |" * len(builds)]
    for m in eigen_members(builds):
        cells = build_cells(builds, m, lambda r: f"{num(r['t_occt'], 1)} / {num(r['t_clone'], 1)} / {num(r['t_eigen'], 1)}")
        lines.append(f"| `{m}` | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Nanoseconds per call (smallest CPU time of the passes). Instructions per call of the three are in "
                 "each build's full table.")
    return "\n".join(lines)


def members_block(builds):
    lines = ["| member | group | " + " | ".join(b.what.split(",")[0] for b in builds) + " |",
             "| --- | --- |" + " ---: |" * len(builds)]
    for m in builds[0].order:
        cells = build_cells(builds, m, lambda r: f"{num(r['t_ratio'], 2)} ({num(r['i_ratio'], 2)})")
        lines.append(f"| `{m}` | {builds[0].rows[m]['group']} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("OCCT / clone per member: time (instructions).")
    return "\n".join(lines)


def build_table(b):
    lines = ["| member | group | OCCT ns | clone ns | Eigen ns | time OCCT/clone | OCCT instr | clone instr | "
             "Eigen instr | instr OCCT/clone |",
             "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in b.scope():
        lines.append(f"| `{r['member']}` | {r['group']} | {num(r['t_occt'], 2)} | {num(r['t_clone'], 2)} | "
                     f"{num(r['t_eigen'], 2)} | {num(r['t_ratio'], 2)} | {num(r['i_occt'], 1)} | "
                     f"{num(r['i_clone'], 1)} | {num(r['i_eigen'], 1)} | {num(r['i_ratio'], 2)} |")
    for scope in [None] + b.groups:
        t, i = b.stats("t_ratio", scope), b.stats("i_ratio", scope)
        n = len(b.scope(scope))
        lines.append(f"| **geometric mean, {scope or 'all'} ({n})** | | | | | **{num(t and t['geomean'], 2)}** | | | | "
                     f"**{num(i and i['geomean'], 2)}** |")
    return "\n".join(lines)


def tables_block(builds):
    parts = []
    for b in builds:
        parts.append(f"<details><summary>{b.what}: every member</summary>\n\n{build_table(b)}\n\n</details>")
    return "\n\n".join(parts)


def summary_lines(builds):
    out = []
    for b in builds:
        out.append(f"== {b.name}: {b.what} ({len(b.order)} members, {b.passes} timed passes"
                   f"{', ' + str(b.calls) + ' counted calls' if b.calls else ''})")
        for label, key in (("time ", "t_ratio"), ("instr", "i_ratio")):
            for scope in [None] + b.groups:
                s = b.stats(key, scope)
                if not s:
                    continue
                names = ", ".join(f"{m} ({v:.2f})" for m, v in s["below"]) if scope is None else ""
                out.append(f"   {label} OCCT/clone, {scope or 'all'} ({s['n']}): geometric mean {s['geomean']:.3f}, "
                           f"min {s['min']:.3f}; below {FLOOR}: {len(s['below'])} {names}".rstrip())
        out.append(f"   targets met: {verdict(b)}")
    return "\n".join(out)


def write_plot_data(builds, plot_dir):
    """ratio.dat: one block per group (gnuplot's index), a row per member, per build the time and the
    instruction ratio. eigen.dat: a block per build, a row per Eigen operation, the three times."""
    os.makedirs(plot_dir, exist_ok=True)
    with open(os.path.join(plot_dir, "ratio.dat"), "w") as out:
        out.write("# member group " + " ".join(f"{b.name}_time {b.name}_instr" for b in builds) + "\n")
        for block, group in enumerate(builds[0].groups):
            out.write("\n\n" if block else "")
            for m in builds[0].order:
                if builds[0].rows[m]["group"] != group:
                    continue
                values = []
                for b in builds:
                    r = b.rows.get(m, {})
                    values += [r.get("t_ratio") or "NaN", r.get("i_ratio") or "NaN"]
                out.write(f"\"{short(m)}\" \"{group}\" " + " ".join(str(v) for v in values) + "\n")
    with open(os.path.join(plot_dir, "builds.dat"), "w") as out:
        for b in builds:
            t, i = b.stats("t_ratio", "core"), b.stats("t_ratio")
            out.write(f"\"{b.name}\" \"{b.what}\" {num(t and t['geomean'], 3)} {num(i and i['geomean'], 3)}\n")
    chart = [m for m in eigen_members(builds) if "Euler" not in m or "YawPitchRoll" in m or "(EulerAngles)" in m]
    with open(os.path.join(plot_dir, "eigen.dat"), "w") as out:
        out.write("# operation occt_ns clone_ns eigen_ns\n")
        for block, b in enumerate(builds):
            out.write("\n\n" if block else "")
            for m in chart:
                r = b.rows.get(m, {})
                out.write(f"\"{short(m)}\" " + " ".join(str(r.get('t_' + s) or "NaN") for s in SIDES) +
                          f" \"{b.what}\"\n")


def update_docs(paths, blocks):
    for path in paths:
        text = open(path, encoding="utf-8").read()
        found = 0
        for name, block in blocks.items():
            pattern = re.compile(r"(<!-- bench:%s:begin -->\n).*?(<!-- bench:%s:end -->)" % (name, name), re.S)
            text, n = pattern.subn(lambda m: m.group(1) + block + "\n" + m.group(2), text)
            found += n
        if not found:
            sys.exit(f"{path}: no <!-- bench:NAME:begin --> marker")
        open(path, "w", encoding="utf-8").write(text)
        print(f"updated {path} ({found} blocks)")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--results", required=True)
    parser.add_argument("--markdown")
    parser.add_argument("--plot-dir")
    parser.add_argument("--update-docs", nargs="*", default=[])
    parser.add_argument("--check-instructions", action="store_true")
    parser.add_argument("--check-builds", help="comma-separated builds --check-instructions holds (default: all)")
    args = parser.parse_args()

    builds = [Build(args.results, spec) for spec in read_builds(args.results)]
    if not builds:
        sys.exit(f"{args.results}/builds.tsv lists no build")
    for b in builds[1:]:
        if sorted(b.order) != sorted(builds[0].order):
            sys.exit(f"build {b.name} lists other members than {builds[0].name}")

    print(summary_lines(builds))
    blocks = {"summary": summary_block(builds), "eigen": eigen_block(builds), "members": members_block(builds),
              "tables": tables_block(builds)}
    if args.markdown:
        with open(args.markdown, "w") as out:
            out.write("## Targets\n\n" + blocks["summary"] + "\n\n## Eigen\n\n" + blocks["eigen"] +
                      "\n\n## Every member\n\n" + blocks["members"] + "\n\n" + blocks["tables"] + "\n")
    if args.plot_dir:
        write_plot_data(builds, args.plot_dir)
    if args.update_docs:
        update_docs(args.update_docs, blocks)
    if args.check_instructions:
        held = set(args.check_builds.split(",")) if args.check_builds else {b.name for b in builds}
        failed = [(b.name, m, v) for b in builds if b.name in held
                  for m, v in (b.stats("i_ratio") or {"below": []})["below"]]
        if failed:
            for name, m, v in failed:
                print(f"{name}: {m} runs {1 / v:.2f} times OCCT's instructions (ratio {v:.2f} < {FLOOR})",
                      file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
