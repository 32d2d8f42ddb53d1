#!/usr/bin/env python3
"""Plain-Python baseline: split each show line into tokens and floats (no
libraries). Usage: python3 python_baseline.py FILE.rcg  (decompressed)."""
import sys
import time


def parse(path):
    shows = 0
    t0 = time.perf_counter()
    size = 0
    with open(path, "rb") as f:
        for line in f:
            size += len(line)
            if line.startswith(b"(show "):
                toks = line.replace(b"(", b" ").replace(b")", b" ").split()
                vals = []
                for t in toks:
                    try:
                        vals.append(float(t))
                    except ValueError:
                        pass
                shows += 1
    dt = time.perf_counter() - t0
    print(f"{shows} shows, {size / 1e6:.1f} MB in {dt:.2f} s = {size / 1e6 / dt:.1f} MB/s")


if __name__ == "__main__":
    parse(sys.argv[1])
