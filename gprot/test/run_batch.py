#!/usr/bin/env python3
"""A batch of a million lines: gprot must write one complete line per input line, the same line for the
same input wherever it comes, and stay in constant memory (its peak RSS after 10^6 lines within a small
margin of its peak after 10^4, and below a fixed bound). The input is generated here and streamed through
a pipe: nothing is written to disk. The peak RSS is gprot's own VmHWM from /proc (getrusage would count
the Python image the child was forked from).

usage: run_batch.py GPROT [LINES [RSS_BOUND_KIB [RSS_GROWTH_KIB]]]
(the build passes larger bounds for a sanitizer build, whose shadow memory and quarantine count too)"""

import collections
import math
import random
import subprocess
import sys
import threading
import time

BLOCK = 1000               # distinct input lines, repeated to make the batch
RSS_BOUND_KIB = 8 * 1024   # gprot streams through fixed buffers: a few MiB at most (libstdc++ included)
RSS_GROWTH_KIB = 1024      # allowed peak-RSS growth from 10^4 to 10^6 lines (allocator noise)
ARGS = ["--from", "axis-angle", "--deg", "--to", "matrix,euler:gp_YawPitchRoll", "--exact"]


def block_text(seed):
    rng = random.Random(seed)
    lines = []
    for _ in range(BLOCK):
        axis = [rng.uniform(-1, 1) for _ in range(3)]
        if math.sqrt(sum(a * a for a in axis)) < 1e-3:
            axis = [0.0, 0.0, 1.0]
        lines.append("%.9f %.9f %.9f %.6f\n" % (axis[0], axis[1], axis[2], rng.uniform(-360, 360)))
    return "".join(lines).encode()


def peak_rss_kib(pid):
    """gprot's peak resident set so far (VmHWM), or None once it has exited."""
    try:
        with open("/proc/%d/status" % pid) as handle:
            for line in handle:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def run(gprot, block, lines):
    """Streams lines (a whole number of blocks) through gprot; returns (output lines, first block of
    output, last block of output, seconds, exit status, stderr, partial last line, peak RSS in KiB)."""
    process = subprocess.Popen([gprot] + ARGS, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE)

    def feed():
        for _ in range(lines // BLOCK):
            process.stdin.write(block)
        process.stdin.close()

    start = time.monotonic()
    feeder = threading.Thread(target=feed)
    feeder.start()
    count = 0
    head = []
    tail = collections.deque(maxlen=BLOCK)
    pending = b""
    partial = False
    peak = 0
    while True:
        rss = peak_rss_kib(process.pid)
        if rss is not None:
            peak = max(peak, rss)
        chunk = process.stdout.read(1 << 20)
        if not chunk:
            break
        pieces = (pending + chunk).split(b"\n")
        pending = pieces.pop()
        count += len(pieces)
        if len(head) < BLOCK:
            head.extend(pieces[:BLOCK - len(head)])
        tail.extend(pieces[-BLOCK:])
    if pending:
        partial = True
    feeder.join()
    stderr = process.stderr.read().decode()
    status = process.wait()
    return count, head, list(tail), time.monotonic() - start, status, stderr, partial, peak


def main():
    gprot = sys.argv[1]
    lines = int(sys.argv[2]) if len(sys.argv) > 2 else 1000000
    rss_bound = int(sys.argv[3]) if len(sys.argv) > 3 else RSS_BOUND_KIB
    rss_growth = int(sys.argv[4]) if len(sys.argv) > 4 else RSS_GROWTH_KIB
    block = block_text(20240607)
    failures = 0

    small = run(gprot, block, 10 * BLOCK)
    big = run(gprot, block, lines)
    rss_small, rss_big = small[7], big[7]

    for name, (count, head, tail, seconds, status, stderr, partial, _), expected in (
            ("10^4", small, 10 * BLOCK), ("batch", big, lines)):
        print("%s: %d lines in, %d lines out, %.2f s (%.0f lines/s), exit %d"
              % (name, expected, count, seconds, expected / seconds, status))
        if status != 0 or stderr:
            print("FAIL %s: exit %d, stderr %r" % (name, status, stderr[:300]))
            failures += 1
        if count != expected or partial:
            print("FAIL %s: %d lines out for %d in%s" % (name, count, expected, ", a partial last line" if partial else ""))
            failures += 1
        if head != tail:
            print("FAIL %s: the last block of output differs from the first (same input)" % name)
            failures += 1
        if head and len(head[0].split()) != 12:
            print("FAIL %s: %d values on a line, expected 12: %r" % (name, len(head[0].split()), head[0]))
            failures += 1
    print("peak RSS: %d KiB after 10^4 lines, %d KiB after %d lines (bound %d KiB, growth allowed %d KiB)"
          % (rss_small, rss_big, lines, rss_bound, rss_growth))
    if rss_big > rss_bound:
        print("FAIL peak RSS %d KiB above the bound %d KiB" % (rss_big, rss_bound))
        failures += 1
    if rss_big - rss_small > rss_growth:
        print("FAIL memory grows with the input: %d KiB -> %d KiB" % (rss_small, rss_big))
        failures += 1
    if rss_small == 0:
        print("FAIL could not read gprot's VmHWM from /proc")
        failures += 1
    print("first output line: %s" % (small[1][0].decode() if small[1] else ""))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
