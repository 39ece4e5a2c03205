#!/usr/bin/env python3
"""Iso-value maps end to end: `ortho3r figure fig6` / `fig7` (the 200 x 200
mean / max K^-1 map over (0.05, 5)^2 at r2 = 1, adaptive, drawn and written
as SVG) against plain vectorised numpy computing the same 200 x 200 map
with K^-1 on a 64 x 64 torus grid per pixel (coarser, hence cheaper and
less accurate, than the 1e-3 the maps are held to). numpy is timed on a
seeded sample of the pixels and scaled to the 40,000 (running it whole
takes minutes); its sampled values are compared with `ortho3r indices`
(1e-4) at the same pixels.

Usage (not part of CI; needs `pip install numpy`):
    python3 tests/peers/map_peer.py [path/to/ortho3r] [sampled pixels]
"""
import csv
import io
import os
import random
import subprocess
import sys
import tempfile
import time

from batch_peer import numpy_kinv  # the same plain-numpy K^-1 (a 64^2 grid here)

CLI = sys.argv[1] if len(sys.argv) > 1 else "target/release/ortho3r"
SAMPLE = int(sys.argv[2]) if len(sys.argv) > 2 else 300
SIDE, LO, HI, R2 = 200, 0.05, 5.0, 1.0


def cell(i):
    """Centre of pixel i of the map's side (the CLI's grid)."""
    return LO + (i + 0.5) * (HI - LO) / SIDE


def main():
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for fig in ("fig6", "fig7"):
            t0 = time.perf_counter()
            subprocess.run([CLI, "figure", fig, "--out", os.path.join(tmp, f"{fig}.svg")],
                           check=True, capture_output=True)
            out[fig] = time.perf_counter() - t0
    rng = random.Random(43)
    pixels = [(rng.randrange(SIDE), rng.randrange(SIDE)) for _ in range(SAMPLE)]
    pts = [(round(cell(i), 6), round(cell(j), 6)) for i, j in pixels]
    t0 = time.perf_counter()
    ref = [numpy_kinv(a, b, R2, n=64) for a, b in pts]
    t_np = (time.perf_counter() - t0) * SIDE * SIDE / SAMPLE
    text = "d3,d4,r2\n" + "".join(f"{a},{b},{R2}\n" for a, b in pts)
    rows = list(csv.DictReader(io.StringIO(subprocess.run(
        [CLI, "indices", "--csv", "-"], input=text, capture_output=True, text=True, check=True).stdout)))
    err_mean = max(abs(float(r["kinv_mean"]) - n[0]) for r, n in zip(rows, ref))
    err_max = max(float(r["kinv_max"]) - n[1] for r, n in zip(rows, ref))
    print(f"200x200 maps, r2 = {R2}, 2 cores: ortho3r fig6 (mean K^-1) {out['fig6']:.2f} s, "
          f"fig7 (max K^-1) {out['fig7']:.2f} s, drawing and SVG included")
    print(f"numpy, K^-1 mean and max together at 64^2 per pixel: {t_np:.0f} s "
          f"(scaled from {SAMPLE} pixels)")
    print(f"ratio: {t_np / out['fig6']:.0f}x (mean map), {t_np / out['fig7']:.0f}x (max map)")
    print(f"numpy 64^2 against ortho3r's 1e-4 values at the sampled pixels: mean off by up to "
          f"{err_mean:.1e}, max short by up to {err_max:.1e}")


if __name__ == "__main__":
    main()
