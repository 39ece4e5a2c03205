#!/usr/bin/env python3
"""Peer comparison of mean / max K^-1 (docs/model.md §6) for the same manipulators.

Three implementations side by side:
  * ortho3r (Rust): `ortho3r indices --json` (mean to 1e-4 by grid doubling,
    max by grid + compass search); time per manipulator from a CSV batch.
  * plain vectorised numpy: the closed-form Jacobian on an N x N torus grid,
    `np.linalg.eigvalsh` on the stack of J^T J, grid mean and grid max.
  * Robotics Toolbox for Python: a modified-DH model of the family
    (RevoluteMDH links + tool offset d4), `jacob0` at every grid point.

Usage (not part of CI; needs `pip install roboticstoolbox-python numpy`):
    python3 tests/peers/kinv_peers.py [path/to/ortho3r]
"""
import json
import math
import subprocess
import sys
import time

import numpy as np

CASES = [(3.0, 1.7, 1.0), (2.0, 1.5, 1.0), (4.5, 2.9, 1.0), (0.5, 2.0, 0.3), (2.5, 4.7, 2.0)]
CLI = sys.argv[1] if len(sys.argv) > 1 else "target/release/ortho3r"


def numpy_kinv(d3, d4, r2, n):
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
    J = np.stack([j1, j2, j3], -1)  # (..., 3, 3), columns
    ev = np.linalg.eigvalsh(np.einsum("...ki,...kj->...ij", J, J))
    k = np.sqrt(np.clip(ev[..., 0], 0, None) / ev[..., 2])
    return float(k.mean()), float(k.max())


def rtb_kinv(d3, d4, r2, n):
    import roboticstoolbox as rtb
    from spatialmath import SE3

    robot = rtb.DHRobot(
        [
            rtb.RevoluteMDH(alpha=0.0, a=0.0, d=0.0),
            rtb.RevoluteMDH(alpha=-math.pi / 2, a=1.0, d=r2),
            rtb.RevoluteMDH(alpha=math.pi / 2, a=d3, d=0.0),
        ],
        tool=SE3(d4, 0, 0),
    )
    t = -math.pi + 2 * math.pi * np.arange(n) / n
    vals = []
    for a in t:
        for b in t:
            J = robot.jacob0([0.0, a, b])[:3, :]
            s = np.linalg.svd(J, compute_uv=False)
            vals.append(s[-1] / s[0])
    vals = np.array(vals)
    return float(vals.mean()), float(vals.max())


def ours():
    rows = "d3,d4,r2\n" + "\n".join(f"{a},{b},{c}" for a, b, c in CASES) + "\n"
    t0 = time.perf_counter()
    out = subprocess.run([CLI, "indices", "--csv", "-"], input=rows, capture_output=True, text=True, check=True)
    dt = (time.perf_counter() - t0) / len(CASES)
    res = {}
    for line in out.stdout.splitlines()[1:]:
        c = line.split(",")
        res[(float(c[0]), float(c[1]), float(c[2]))] = (float(c[3]), float(c[4]))
    return res, dt


def main():
    res, dt_ours = ours()
    print("| manipulator | ortho3r mean / max | numpy 64² mean / max (ms) | numpy 512² mean / max (ms) | RTB 64² mean / max (ms) |")
    print("|---|---|---|---|---|")
    for case in CASES:
        mean, mx = res[case]
        cells = [f"({case[0]}, {case[1]}, {case[2]})", f"{mean:.4f} / {mx:.4f}"]
        for n in (64, 512):
            t0 = time.perf_counter()
            a, b = numpy_kinv(*case, n)
            cells.append(f"{a:.4f} / {b:.4f} ({1e3 * (time.perf_counter() - t0):.1f})")
        try:
            t0 = time.perf_counter()
            a, b = rtb_kinv(*case, 64)
            cells.append(f"{a:.4f} / {b:.4f} ({1e3 * (time.perf_counter() - t0):.0f})")
        except ImportError:
            cells.append("not installed")
        print("| " + " | ".join(cells) + " |")
    print(f"\northo3r: {1e3 * dt_ours:.2f} ms per manipulator through `indices --csv` "
          "(includes proportions and process start; K^-1 alone: see cargo bench)")


if __name__ == "__main__":
    main()
