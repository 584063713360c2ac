#!/usr/bin/env python3
"""Writes the seed corpus of tkml_fuzz: FILES files, file k holding one record for each case selector of
its share of [0, CASES), with a fixed-seed payload, so that every case index range has a seed.

A record is: case selector (2 bytes LE), call index (2 bytes LE), payload length (1 byte), payload.
Usage: make_corpus.py CASES OUTDIR [FILES]   (CASES: the count tkml_fuzz prints at start-up)
"""
import os
import random
import struct
import sys


def main():
    cases = int(sys.argv[1])
    outdir = sys.argv[2]
    files = int(sys.argv[3]) if len(sys.argv) > 3 else 40
    rng = random.Random(20261213)
    os.makedirs(outdir, exist_ok=True)
    for k in range(files):
        first = k * cases // files
        last = (k + 1) * cases // files
        data = b""
        for selector in range(first, last):
            payload = bytes(rng.randrange(256) for _ in range(rng.choice((16, 48, 96, 200))))
            call_index = rng.randrange(65536)
            data += struct.pack("<HHB", selector, call_index, len(payload)) + payload
        with open(os.path.join(outdir, "seed-%03d-cases-%03d-%03d" % (k, first, last - 1)), "wb") as out:
            out.write(data)


if __name__ == "__main__":
    main()
