#!/usr/bin/env python3
"""Timing of the Python package's array calls against the same work in
plain numpy (K⁻¹ mean and max on a 128 x 128 torus grid per manipulator,
vectorised over the grid): `python tests/peers/py_vs_numpy.py [count]`.
Not part of CI (it takes minutes on 2 cores); docs/packages.md quotes its output."""
import math
import sys
import time

import numpy as np

import ortho3r

N = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
rng = np.random.default_rng(43)
d3, d4, r2 = rng.uniform(0.05, 5, N), rng.uniform(0.05, 5, N), rng.uniform(0, 4, N)


def numpy_kinv(d3, d4, r2, n=128):
    t = -math.pi + 2 * math.pi * np.arange(n) / n
    t2, t3 = np.meshgrid(t, t, indexing="ij")
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    m = d3 + d4 * c3
    X, Y = 1 + c2 * m, r2 + d4 * s3
    J = np.stack([np.stack([-Y, -s2 * m, -c2 * d4 * s3], -1),
                  np.stack([X, np.zeros_like(X), d4 * c3], -1),
                  np.stack([np.zeros_like(X), -c2 * m, s2 * d4 * s3], -1)], -2)
    s = np.linalg.svd(J, compute_uv=False)
    k = s[..., 2] / s[..., 0]
    return k.mean(), k.max()


t0 = time.perf_counter(); c = ortho3r.classify(d3, d4, r2); t_cls = time.perf_counter() - t0
t0 = time.perf_counter(); k = ortho3r.kinv(d3, d4, r2); t_kinv = time.perf_counter() - t0
t0 = time.perf_counter(); ortho3r.indices(d3, d4, r2); t_all = time.perf_counter() - t0
m = min(N, 300)
t0 = time.perf_counter()
ref = [numpy_kinv(d3[i], d4[i], r2[i]) for i in range(m)]
t_np = (time.perf_counter() - t0) * N / m
err = max(abs(ref[i][0] - k["kinv_mean"][i]) for i in range(m))
print(f"{N} manipulators: ortho3r.classify {t_cls:.3f} s, ortho3r.kinv {t_kinv:.2f} s, "
      f"ortho3r.indices (everything) {t_all:.2f} s; numpy K^-1 128^2 grid {t_np:.1f} s "
      f"(timed on {m}, scaled); kinv {t_np / t_kinv:.0f}x faster; |mean diff| <= {err:.1e}")
