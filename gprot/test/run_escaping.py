#!/usr/bin/env python3
"""Messages that quote input never hand a terminal raw bytes: a bad field with control bytes, invalid UTF-8
or a great length is quoted with every byte outside printable ASCII (and '\\' and '"') written \\xNN, cut
after 40 bytes with "... (N bytes)" after the closing quote. Each case checks the exit status, that stdout
holds only the good lines before it, that stderr holds nothing but printable ASCII and newlines, that no
message line is longer than a bound, and the exact quoted text.

usage: run_escaping.py GPROT"""

import re
import subprocess
import sys

QUOTE_LIMIT = 40          # input bytes a message quotes (gprot/GprotQuote.hxx, kQuoteLimit)
MAX_MESSAGE_LINE = 400    # bytes: a message line with one quoted field of 40 bytes, each escaped to 4


def escaped(data):
    """The quoting gprot must produce for the bytes of a field."""
    kept = data[:QUOTE_LIMIT]
    text = "".join(chr(b) if 0x20 <= b <= 0x7e and b not in b'\\"' else "\\x%02x" % b for b in kept)
    text = '"' + text + '"'
    if len(data) > QUOTE_LIMIT:
        text += "... (%d bytes)" % len(data)
    return text


LONG_FIELD = b"\x1b[2J" + b"9" * 30 + b"\\\"" + bytes(range(0x80, 0x100)) * 200 + b"\x07"
GOOD = b"1 0 0 90\n"

# (name, arguments, stdin or None, exit status, good lines on stdout, texts stderr must hold)
CASES = [
    ("terminal escape sequence", ["--from", "axis-angle", "--deg"], GOOD + b"1 0 \x1b[31m0 90\n", 1, 1,
     ["line 2, field 3 (z): " + escaped(b"\x1b[31m0") + " is not a number"]),
    ("title-setting OSC sequence ending in BEL", ["--from", "quat"], b"0 0 0 1\n\x1b]0;pwned\x07 0 0 1\n", 1, 1,
     ["line 2, field 1 (x): " + escaped(b"\x1b]0;pwned\x07")]),
    ("NUL, DEL, backspace, form feed", ["--from", "matrix"], b"1 0 0 0 1 0 0 \x00\x7f\x08\x0c 1\n", 1, 0,
     ["field 8 (m32): " + escaped(b"\x00\x7f\x08\x0c")]),
    ("invalid UTF-8", ["--from", "euler:gp_YawPitchRoll"], b"0 \xff\xfe\xc3\x28\x80\xc0\xaf 0\n", 1, 0,
     ["field 2 (beta): " + escaped(b"\xff\xfe\xc3\x28\x80\xc0\xaf") + " is not a number"]),
    ("valid UTF-8 outside ASCII (degree sign)", ["--from", "axis-angle", "--deg"], "1 0 0 90°\n".encode(), 1, 0,
     ["field 4 (angle): " + escaped("90°".encode())]),
    ("backslash and quote", ["--from", "quat"], b'0 0 "1\\ 1\n', 1, 0, ["field 3 (z): " + escaped(b'"1\\')]),
    ("a very long field with every high byte", ["--from", "axis-angle"], GOOD + b"1 0 " + LONG_FIELD + b" 1\n", 1, 1,
     ["line 2, field 3 (z): " + escaped(LONG_FIELD) + " is not a number", "... (%d bytes)" % len(LONG_FIELD)]),
    ("a long number that is out of range", ["--from", "quat"], b"1" * 500 + b"e999 0 0 1\n", 1, 0,
     [escaped(b"1" * 500 + b"e999") + " is out of the range of a double"]),
    ("--keep-going: every bad line quoted", ["--from", "quat", "--keep-going"],
     b"\x1b 0 0 1\n0 0 0 1\n0 \x9b2J 0 1\n", 1, 1,
     ["line 1, field 1 (x): " + escaped(b"\x1b"), "line 3, field 2 (y): " + escaped(b"\x9b2J"),
      "2 of 3 lines refused"]),
    ("bad value on the command line", ["--from", "axis-angle", "1", "0", "\x1b[5m\x1b[31mz", "90"], None, 1, 0,
     ["command line, field 3 (z): " + escaped(b"\x1b[5m\x1b[31mz")]),
    ("unknown --from form", ["--from", "quat\x1b[2J\x07"], b"", 2, 0,
     ["--from: unknown rotation form " + escaped(b"quat\x1b[2J\x07")]),
    ("unknown --to form, long", ["--from", "quat", "--to", "matrix,euler:" + "\x1b" * 100], b"", 2, 0,
     ["--to: unknown rotation form " + escaped(b"euler:" + b"\x1b" * 100), "... (106 bytes)"]),
    ("empty item in a long --to list", ["--from", "quat", "--to", "quat,,\x9b" + "m" * 50], b"", 2, 0,
     ["--to: empty item in " + escaped(b"quat,,\x9b" + b"m" * 50)]),
    ("bad --digits", ["--from", "quat", "--digits", "1\x1b"], b"", 2, 0, ["--digits: " + escaped(b"1\x1b")]),
    ("bad --tol", ["--from", "quat", "--tol", "\xff"], b"", 2, 0, ["--tol: " + escaped(b"\xff")]),
    ("unknown option", ["--from", "quat", "--\x1b[31mred"], b"", 2, 0, ["unknown option --\\x1b[31mred"]),
]


def run(gprot, args, stdin):
    # Arguments are passed as bytes: a str argument with a lone surrogate or U+00FF would be re-encoded.
    argv = [gprot.encode()] + [a.encode("utf-8", "surrogateescape") for a in args]
    return subprocess.run(argv, input=stdin, capture_output=True)


def problems_of(result, status, good_lines, texts):
    problems = []
    if result.returncode != status:
        problems.append("exit %d, expected %d" % (result.returncode, status))
    outside = sorted(set(b for b in result.stderr if not (0x20 <= b <= 0x7e or b == 0x0a)))
    if outside:
        problems.append("stderr holds bytes outside printable ASCII: %s" % " ".join("%02x" % b for b in outside))
    for line in result.stderr.split(b"\n"):
        if len(line) > MAX_MESSAGE_LINE:
            problems.append("a message line of %d bytes (at most %d)" % (len(line), MAX_MESSAGE_LINE))
    if result.stdout and not result.stdout.endswith(b"\n"):
        problems.append("stdout ends with a partial line")
    if len(result.stdout.splitlines()) != good_lines:
        problems.append("stdout has %d lines, expected %d" % (len(result.stdout.splitlines()), good_lines))
    stderr = result.stderr.decode("ascii", "replace")
    problems += ["stderr lacks %r" % t for t in texts if t not in stderr]
    return problems


def main():
    gprot = sys.argv[1]
    failures = 0
    for name, args, stdin, status, good_lines, texts in CASES:
        # The texts are built from bytes; "\xff" in a str argument stands for that byte (latin-1 below).
        args = [a.encode("latin-1").decode("utf-8", "surrogateescape") if isinstance(a, str) else a for a in args]
        result = run(gprot, args, stdin)
        problems = problems_of(result, status, good_lines, texts)
        if problems:
            failures += 1
            print("FAIL %s: %s\n     stderr: %r" % (name, "; ".join(problems), result.stderr[:600]))
        else:
            first = result.stderr.decode("ascii").splitlines()[0]
            print("ok   %-42s %s" % (name, first if len(first) < 110 else first[:107] + "..."))
    print("%d of %d cases failed" % (failures, len(CASES)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
