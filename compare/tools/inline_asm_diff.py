#!/usr/bin/env python3
"""Compare the floating-point instructions that the header-inline members compile to, OCCT's headers against ours.

For every member id of the given headers (compare/tools/members.py), a wrapper function calls the member; the
wrappers are compiled once against OCCT's headers and once against inc/ (no namespace, so that calls to
out-of-line members have the same names), with the compiler and flags given, and the sequence of
floating-point instructions of each wrapper (with those of the local functions it calls spliced in) is
compared. DIFF: other instructions (often a fused multiply-add where the other side has none: the inline
expression is not OCCT's); ORDER: the same instructions in another order. A quick guide for FMA targets, run
from the repository's top directory; it is no proof either way: GCC's choice of what to fuse also depends on
the code around the call (vectorisation, dead stores), so the comparison suite built for the target stays
the judge.

  compare/tools/inline_asm_diff.py [--cxx g++] [--flags "-O3 -march=x86-64-v3"] [--show ID] HEADER...
  (SAVE_DIR=dir keeps the two generated sources)
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.getcwd()
HERE = os.path.join(ROOT, "compare", "tools")

FP_OP = re.compile(r"^\s*(v?(?:add|sub|mul|div|sqrt|min|max|xor|and|andn|or)(?:s|p)d|"
                   r"vf(?:n?m(?:add|sub))(?:132|213|231)?(?:s|p)d|v?cvt\w+|v?u?comisd|v?cmp\w*(?:s|p)d|"
                   r"v?round(?:s|p)d)\b")


def parse_id(line):
    cls, rest = line.split("::", 1)
    m = re.match(r"^(operator\(\)|.*?)\((.*)\)( const)?$", rest)
    name, params, const = m.group(1), m.group(2), bool(m.group(3))
    types = [t.strip() for t in params.split(",")] if params.strip() else []
    return cls, name, types, const


def wrapper(index, member_id, class_names):
    cls, name, types, const = parse_id(member_id)
    args = ", ".join("a%d" % i for i in range(len(types)))
    params = "".join(", %s& a%d" % (t, i) for i, t in enumerate(types))
    fname = "w%04d" % index
    if cls not in class_names or (name.startswith("operator") and name != "operator()" and len(types) == 2):
        sig = params[2:]
        return "auto %s(%s) -> decltype(%s(%s)) { return %s(%s); }" % (fname, sig, name, args, name, args)
    if name == cls:
        return "void %s(void* p%s) { ::new (p) %s(%s); }" % (fname, params, cls, args)
    self_type = ("const %s&" if const else "%s&") % cls
    call = "s.%s(%s)" % (name, args)
    return "auto %s(%s s%s) -> decltype(%s) { return %s; }" % (fname, self_type, params, call, call)


def fp_sequences(asm):
    """Per wrapper, its floating-point instructions, with those of the local functions it calls spliced in."""
    bodies, current = {}, None
    for line in asm.split("\n"):
        line = line.split("#", 1)[0]
        label = re.match(r"^([A-Za-z_.$][\w.$]*):", line)
        if label and not label.group(1).startswith(".L"):
            current = label.group(1)
            bodies[current] = []
            continue
        if current is None:
            continue
        call = re.match(r"^\s*(?:call|jmp)q?\s+([A-Za-z_][\w.$]*)\s*$", line)
        if call:
            bodies[current].append(("call", call.group(1)))
            continue
        m = FP_OP.match(line)
        if m:
            ops = re.findall(r"%[xy]mm\d+", line)
            op = re.sub(r"(132|213|231)", "", m.group(1))
            if op.startswith("vxor") and len(ops) == 3 and len(set(ops)) == 1:
                continue  # zeroing idiom
            bodies[current].append(("op", op))

    def expand(name, depth):
        seq = []
        for kind, value in bodies.get(name, []):
            if kind == "op":
                seq.append(value)
            elif value in bodies and depth < 8:
                seq.extend(expand(value, depth + 1))
        return seq

    result = {}
    for name in bodies:
        w = re.search(r"w\d{4}", name)
        if w and re.match(r"^(_Z\d+)?w\d{4}", name) and "." not in name:
            result[w.group(0)] = expand(name, 0)
    return result


def compile_side(cxx, flags, include, headers, body, extra):
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "w.cxx")
        with open(src, "w") as f:
            f.write("#include <new>\n")
            for h in headers:
                f.write("#include <%s>\n" % os.path.basename(h))
            f.write(body)
        if os.environ.get("SAVE_DIR"):
            import shutil
            shutil.copy(src, os.path.join(os.environ["SAVE_DIR"], os.path.basename(os.path.dirname(include)) + ".cxx"))
        cmd = [cxx] + flags.split() + extra + ["-I" + include, "-S", "-o", "-", src]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode != 0:
            sys.stderr.write(out.stderr[:4000])
            sys.exit(2)
        return out.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--flags", default="-O3 -march=x86-64-v3")
    ap.add_argument("--show", action="append", default=[])
    ap.add_argument("headers", nargs="+")
    opt = ap.parse_args()
    ids = []
    for h in opt.headers:
        ids.extend(subprocess.run([sys.executable, os.path.join(HERE, "members.py"), h], capture_output=True,
                                  text=True).stdout.split("\n"))
    ids = [i for i in ids if i.strip()]
    class_names = {os.path.splitext(os.path.basename(h))[0] for h in opt.headers}
    class_names -= {"Standard_Real", "Standard_Integer"}
    body = "\n".join(wrapper(i, m, class_names) for i, m in enumerate(ids)) + "\n"
    all_headers = ["gp_Quaternion.hxx", "gp_QuaternionSLerp.hxx", "gp_QuaternionNLerp.hxx", "gp_Ax3.hxx",
                   "gp_Trsf.hxx", "Precision.hxx"] + opt.headers
    occt = fp_sequences(compile_side(opt.cxx, opt.flags, "/usr/include/opencascade", all_headers, body,
                                     ["-Wno-deprecated-declarations", "-w"]))
    ours = fp_sequences(compile_side(opt.cxx, opt.flags, os.path.join(ROOT, "inc"), all_headers, body, ["-w"]))
    differ = 0
    for i, m in enumerate(ids):
        key = "w%04d" % i
        a, b = occt.get(key), ours.get(key)
        if a != b or m in opt.show:
            if a != b:
                differ += 1
            same_set = sorted(a or []) == sorted(b or [])
            print("%s %s" % ("ORDER" if same_set and a != b else ("DIFF " if a != b else "SAME "), m))
            if m in opt.show or not same_set:
                print("   occt: %s" % " ".join(a or ["(none)"]))
                print("   ours: %s" % " ".join(b or ["(none)"]))
    print("%d of %d members differ" % (differ, len(ids)))


if __name__ == "__main__":
    main()
