#!/usr/bin/env python3
"""End-to-end batch comparison: `ortho3r indices --csv` (geometry, K^-1 mean
and max to 1e-4, proportions) against plain vectorised numpy computing only
the K^-1 grid mean and max on a 128 x 128 torus grid, on the same list of
manipulators (43 by default: the reference manipulators and a seeded random sample
of the page's default box).

Usage (not part of CI; needs `pip install numpy`):
    python3 tests/peers/batch_peer.py [path/to/ortho3r] [count]

Prints the wall time of each side (the median of 3 runs), the ratio, and the largest difference of
the K^-1 means (numpy's 128^2 grid is itself only good to ~1e-4).
"""
import csv
import io
import math
import random
import subprocess
import sys
import time

import numpy as np

CLI = sys.argv[1] if len(sys.argv) > 1 else "target/release/ortho3r"
COUNT = int(sys.argv[2]) if len(sys.argv) > 2 else 43


def cases(n):
    fixed = [(3.0, 1.7, 1.0), (2.0, 1.5, 1.0), (4.5, 2.9, 1.0), (0.5, 2.0, 0.3), (2.5, 4.7, 2.0)]
    rng = random.Random(43)
    out = list(fixed)
    while len(out) < n:
        out.append((round(rng.uniform(0.05, 5.0), 4), round(rng.uniform(0.05, 5.0), 4), round(rng.uniform(0.0, 4.0), 4)))
    return out[:n]


def numpy_kinv(d3, d4, r2, n=128):
    t = -math.pi + 2 * math.pi * np.arange(n) / n
    t2, t3 = np.meshgrid(t, t, indexing="ij")
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    m = d3 + d4 * c3
    X = 1 + c2 * m
    Y = r2 + d4 * s3
    z0 = np.zeros_like(X)
    j1 = np.stack([-Y, X, z0], -1)
    j2 = np.stack([-s2 * m, z0, -c2 * m], -1)
    j3 = np.stack([-c2 * d4 * s3, d4 * c3, s2 * d4 * s3], -1)
    J = np.stack([j1, j2, j3], -1)
    ev = np.linalg.eigvalsh(np.einsum("...ki,...kj->...ij", J, J))
    k = np.sqrt(np.clip(ev[..., 0], 0, None) / ev[..., 2])
    return float(k.mean()), float(k.max())


RUNS = 3


def main():
    rows = cases(COUNT)
    text = "d3,d4,r2\n" + "".join(f"{a},{b},{c}\n" for a, b, c in rows)
    # each side run RUNS times, the median reported (one run of 43 rows is
    # ~25 ms: the VM's noise would decide a single comparison)
    times, out = [], None
    for _ in range(RUNS):
        t0 = time.perf_counter()
        out = subprocess.run([CLI, "indices", "--csv", "-"], input=text, capture_output=True, text=True, check=True).stdout
        times.append(time.perf_counter() - t0)
    t_cli = sorted(times)[RUNS // 2]
    ours = list(csv.DictReader(io.StringIO(out)))
    times, peer = [], None
    for _ in range(RUNS):
        t0 = time.perf_counter()
        peer = [numpy_kinv(*r) for r in rows]
        times.append(time.perf_counter() - t0)
    t_np = sorted(times)[RUNS // 2]
    worst = max(abs(float(o["kinv_mean"]) - p[0]) for o, p in zip(ours, peer))
    print(f"{len(rows)} manipulators (median of {RUNS} runs each): ortho3r indices (everything, to 1e-4) "
          f"{t_cli * 1e3:.0f} ms = {t_cli / len(rows) * 1e3:.2f} ms each; numpy K^-1 only at 128^2 "
          f"{t_np * 1e3:.0f} ms = {t_np / len(rows) * 1e3:.2f} ms each; ratio {t_np / t_cli:.1f}x; "
          f"largest mean difference {worst:.1e}")


if __name__ == "__main__":
    main()
