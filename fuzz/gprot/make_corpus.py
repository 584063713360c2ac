#!/usr/bin/env python3
"""Writes the seed corpus of tkml_fuzz_gprot (fuzz/gprot/corpus/): good lines of every input form under
several option sets, and each bad-input case of gprot's tests (gprot/test/run_bad_input.py and
run_escaping.py) that the target can express (a batch file or command-line values; not the command-line
usage errors, which main() handles before any line is read).

An input is 8 option bytes, then the batch file (Fuzz_Target.cxx, decodeOptions):
  0 --from: 0 quat, 1 quat-wxyz, 2 matrix, 3 axis-angle, 4 + k euler:<sequence k> (mod 30)
  1 flags: 1 --deg, 2 --json, 4 --keep-going, 8 --header, 0x30 notation (0 default, 1 --digits, 2 --exact,
    3 --hex), 0x40 line limit 1 + byte 6, 0x80 the --to list is the first input line
  2 --to items: 1 quat, 2 quat-wxyz, 4 matrix, 8 axis-angle, 16 euler:<seq byte 3>, 32 <seq byte 4, bare,
    lower case>, 64 euler:all, 128 all (none: all)
  3, 4 the two sequences; 5 --digits 1 + (b % 17), --tol choice b >> 5; 6 line limit; 7 rotation of the --to order
usage: make_corpus.py [OUTDIR]   (default: the corpus/ directory beside this script)"""

import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "gprot", "test"))
import gprot_test_inputs  # noqa: E402
import run_bad_input  # noqa: E402
import run_escaping  # noqa: E402

SEQUENCES = gprot_test_inputs.SEQUENCES
TOLERANCES = [2e-6, 0.0, 1e-12, 1e-7, 0.01, 1.0, 1e6, 1e300]  # Fuzz_Target.cxx, kTolerances
MAX_INPUT = 256  # run.sh's -max_len


def from_index(name):
    name = name.lower()
    simple = {"quat": 0, "quaternion": 0, "quat-wxyz": 1, "matrix": 2, "axis-angle": 3}
    if name in simple:
        return simple[name]
    if name.startswith("euler:"):
        name = name[6:]
    if not name.startswith("gp_"):
        name = "gp_" + name
    return 4 + [s.lower() for s in SEQUENCES].index(name)


def header(frm=0, deg=False, json=False, keep_going=False, head=False, notation=0, to_mask=0, seq_a=0, seq_b=0,
           digits=12, tol=0, line_limit=None, to_from_input=False, rotate=0):
    flags = ((1 if deg else 0) | (2 if json else 0) | (4 if keep_going else 0) | (8 if head else 0)
             | (notation << 4) | (0x40 if line_limit else 0) | (0x80 if to_from_input else 0))
    return bytes([frm, flags, to_mask, seq_a, seq_b, ((digits - 1) % 17) | (tol << 5),
                  (line_limit - 1) if line_limit else 0, rotate])


def from_arguments(args):
    """The option bytes and the command-line values of a test case's gprot arguments; None when the target
    cannot express them."""
    opts = {}
    values = []
    i = 0
    while i < len(args):
        a = args[i]
        if a == "--from":
            try:
                opts["frm"] = from_index(args[i + 1])
            except ValueError:
                return None
            i += 2
        elif a == "--deg":
            opts["deg"] = True
            i += 1
        elif a == "--json":
            opts["json"] = True
            i += 1
        elif a == "--keep-going":
            opts["keep_going"] = True
            i += 1
        elif a == "--tol":
            try:
                opts["tol"] = TOLERANCES.index(float(args[i + 1]))
            except ValueError:
                return None  # a bad --tol: a usage error
            i += 2
        elif a.startswith("--"):
            return None
        else:
            values.append(a)
            i += 1
    return opts, values


def shortened(text):
    """text with every field longer than 100 bytes cut to its first and last 50 (a long bad field stays long
    and bad, and the input fits MAX_INPUT)."""
    lines = []
    for line in text.split(b"\n"):
        lines.append(b" ".join(f if len(f) <= 100 else f[:50] + f[-50:] for f in line.split(b" ")))
    return b"\n".join(lines)


def write(outdir, name, data):
    assert len(data) <= MAX_INPUT, (name, len(data))
    with open(os.path.join(outdir, name), "wb") as out:
        out.write(data)


def main():
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "corpus")
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    os.makedirs(outdir)
    count = 0

    # Good lines of every input form, each form under a few option sets (notation, JSON, degrees, --to).
    variants = [
        dict(),                                                     # text, 12 digits, --to all
        dict(json=True, notation=3, to_mask=0x01 | 0x10),           # JSON, --hex, quat and one sequence
        dict(notation=2, to_mask=0x02 | 0x04 | 0x08, head=True),    # --exact, --header
        dict(json=True, to_mask=0x01 | 0x40, rotate=1),             # JSON shortest, euler:all then quat
        dict(notation=1, digits=3, to_mask=0x20 | 0x08, keep_going=True),
    ]
    for k, (name, form, _golden, deg, lines) in enumerate(gprot_test_inputs.cases(20261217, 6)):
        text = b""
        for line in lines:
            piece = (line + "\n").encode()
            if len(text) + len(piece) + 8 > MAX_INPUT:
                break
            text += piece
        for v, variant in enumerate(variants):
            options = dict(variant, frm=from_index(form), deg=deg, seq_a=(k * 7) % 26, seq_b=(k * 11 + 3) % 26)
            write(outdir, "good-%s-%d" % (name, v), header(**options) + text)
            count += 1

    # Blank lines, comments, CR LF, commas, tabs, a last line without a newline.
    write(outdir, "good-layout", header(frm=3, deg=True, json=True)
          + b"# axis angle\n\n1 0 0 90\r\n  0,1,0,\t45  # a comment\n\t\n0 0 1 -30")
    count += 1

    # The bad-input cases of the tests.
    for suite, cases in (("bad", run_bad_input.CASES), ("escape", run_escaping.CASES)):
        for case in cases:
            name, args, stdin = case[0], case[1], case[2]
            slug = "".join(c if c.isalnum() else "-" for c in name.lower()).strip("-")[:48]
            if name == "unknown sequence":
                # the form of --from/--to, through the --to list read from the input
                data = header(frm=0, to_from_input=True) + b"euler:gp_Intrinsic_XXZ\n0 0 0 1\n"
            elif name == "line too long":
                # 80 000 bytes do not fit an input: the same through a line limit of 64
                data = header(frm=0, line_limit=64) + b"0 0 0 1\n" + b"0 " * 40 + b"\n"
            else:
                parsed = from_arguments(args)
                if parsed is None:
                    continue  # a command-line usage error (exit 2): main(), not the line parser
                opts, values = parsed
                if values:
                    stdin = " ".join(values).encode("latin-1")
                if isinstance(stdin, str):
                    stdin = stdin.encode()
                data = header(**opts) + shortened(stdin)
            write(outdir, "%s-%s" % (suite, slug), data)
            count += 1
    # --keep-going with good and bad lines (run_bad_input.py's last case).
    write(outdir, "bad-keep-going", header(frm=3, deg=True, keep_going=True, json=True)
          + b"1 0 0 90\nx 0 0 90\n0 1 0 90\n0 0 0 90\n0 0 1 90\n")
    count += 1
    print("%d seed inputs in %s" % (count, outdir))


if __name__ == "__main__":
    main()
