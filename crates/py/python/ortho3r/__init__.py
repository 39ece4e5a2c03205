"""ortho3r: 3R orthogonal positioning manipulators from Python.

Classification, inverse kinematics, performance indices, singular curves,
maps of the (d3, d4) plane, the design search and path tracking of the
manipulators (d3, d4, r2) with d2 = 1 (Baili, Chablat and Wenger), computed
by the Rust core ``ortho3r-core``. Angles are radians, lengths are in units
of d2.

Array arguments broadcast like numpy ufuncs: ``classify(d3, d4, r2)`` with
arrays returns a dict of arrays of the broadcast shape, with scalars a dict
of scalars. Long array calls release the GIL and use every core. Invalid
lengths raise ``ValueError`` with the core's message (and the index of the
first bad element).
"""

from __future__ import annotations

import numpy as np

from . import _ortho3r

__all__ = [
    "classify",
    "indices",
    "kinv",
    "ik",
    "analysis",
    "solution_count",
    "map",
    "track_path",
    "circle",
    "line",
    "design",
    "wt_label",
]

__version__ = "0.1.0"


def _broadcast(*args):
    """Broadcast the arguments to one shape; return the flat float64 copies,
    the shape and whether every argument was a scalar."""
    arrays = [np.asarray(a, dtype=np.float64) for a in args]
    scalar = all(a.ndim == 0 for a in arrays)
    b = np.broadcast_arrays(*arrays)
    shape = b[0].shape
    flat = [np.ascontiguousarray(x).ravel() for x in b]
    return flat, shape, scalar


def _shape_out(d, shape, scalar):
    out = {}
    for k, v in d.items():
        if isinstance(v, list):
            v = np.array(v, dtype=object)
        v = v.reshape(shape)
        out[k] = v.item() if scalar else v
    return out


def wt_label(wt) -> str:
    """The label ``"WT3"`` of a topology number (1 to 9)."""
    return f"WT{int(wt)}"


def classify(d3, d4, r2):
    """Analytic class of the manipulators (broadcast).

    Returns a dict: ``wt`` (topology number 1–9, see :func:`wt_label`),
    ``domain`` (1–5), ``cusps``, ``nodes``, ``cuspidal`` (bool),
    ``nearest_surface`` (``"C1"`` … ``"E3"``), ``surface_distance`` (relative
    distance to it) and ``surface_offset`` (signed: > 0 above it).
    """
    (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
    return _shape_out(_ortho3r.classify(a, b, c), shape, scalar)


def indices(d3, d4, r2):
    """Performance indices (broadcast): ``kinv_mean``, ``kinv_max`` (the
    inverse condition number of the Jacobian, mean and max over joint space,
    to 1e-4; higher is better), ``kinv_max_theta2``/``kinv_max_theta3``
    (where the max is, radians), the paper's area ratios ``prop4``,
    ``prop2``, ``prop_reachable`` and the volume ratios ``vol4``, ``vol2``,
    ``vol_reachable`` (to 1e-3)."""
    (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
    return _shape_out(_ortho3r.indices(a, b, c), shape, scalar)


def kinv(d3, d4, r2):
    """K⁻¹ alone (broadcast): ``kinv_mean`` and ``kinv_max`` over joint space
    to 1e-4, faster than :func:`indices` (no geometry, no proportions)."""
    (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
    return _shape_out(_ortho3r.kinv(a, b, c), shape, scalar)


def ik(d3, d4, r2, x, y, z):
    """Every inverse-kinematic solution of the point (x, y, z).

    Returns ``(solutions, degenerate)``: an ``(n, 3)`` array of
    ``(θ1, θ2, θ3)`` in radians, ordered as ``ortho3r ik`` orders them, and
    a list of ``(kind, free_joint, representative_indices)`` for points with
    a continuum of solutions (on axis 1 or axis 2).
    """
    return _ortho3r.ik(float(d3), float(d4), float(r2), float(x), float(y), float(z))


def analysis(d3, d4, r2):
    """The geometry of one manipulator, as arrays for matplotlib.

    Keys: ``ws1``, ``ws2`` (``(n, 2)`` arrays of (ρ, z): the section's
    singular curves), ``cusps``, ``nodes`` (``(k, 2)``), ``s1``, ``s2``
    (lists of ``(m, 2)`` polylines of (θ2, θ3) in radians: the joint-space
    singular curves), ``axis2_lines`` (θ3 of the m = 0 lines), ``wt``,
    ``aspects``, ``cavity``, ``axial_void``, ``generic``,
    ``four_solution_region``, ``regions`` ((cavities, 2-solution,
    4-solution)), ``rho_max``.
    """
    return _ortho3r.analysis(float(d3), float(d4), float(r2))


def solution_count(d3, d4, r2, rho, z):
    """The number of inverse solutions at each (ρ, z) (broadcast over ρ
    and z; -1 where ρ < 0 or not finite): shade the section's regions with
    ``contourf`` or ``pcolormesh``."""
    (a, b), shape, scalar = _broadcast(rho, z)
    n = _ortho3r.solution_count(float(d3), float(d4), float(r2), a, b).reshape(shape)
    return n.item() if scalar else n


def map(index, r2, d3=(0.0, 5.0), d4=(0.0, 5.0), shape=(100, 100)):
    """A map of the (d3, d4) plane for one r2: ``index`` is ``"wt"``
    (topology number, 0 where invalid), ``"kinv_mean"``, ``"kinv_max"`` or
    ``"prop4"`` (NaN where invalid).

    Returns ``(d3_centres, d4_centres, values)`` with ``values[j, i]`` at
    ``(d3_centres[i], d4_centres[j])`` — rows by increasing d4, ready for
    ``plt.pcolormesh(d3c, d4c, values)`` or ``imshow(origin="lower")``.
    ``shape`` is ``(rows, columns)``.
    """
    h, w = int(shape[0]), int(shape[1])
    v = _ortho3r.map(str(index).replace("-", "_"), float(r2), float(d3[0]), float(d3[1]),
                     float(d4[0]), float(d4[1]), w, h)
    d3c = d3[0] + (np.arange(w) + 0.5) * (d3[1] - d3[0]) / w
    d4c = d4[0] + (np.arange(h) + 0.5) * (d4[1] - d4[0]) / h
    return d3c, d4c, v


def circle(rho, z, radius, samples=200):
    """The waypoints ``(samples, 3)`` of the closed circle of ``ortho3r path
    --circle``: centre (ρ, z), counter-clockwise from its largest ρ, in the
    half-plane y = 0, the last repeating the first."""
    n = int(samples) - 1
    if n < 3:
        raise ValueError(f"a circle needs at least 4 waypoints (got {samples})")
    a = 2 * np.pi * np.arange(n) / n
    pts = np.stack([rho + radius * np.cos(a), np.zeros(n), z + radius * np.sin(a)], axis=1)
    return np.vstack([pts, pts[:1]])


def line(rho0, z0, rho1, z1, samples=200):
    """The waypoints ``(samples, 3)`` of the open segment of ``ortho3r path
    --line`` in the half-plane y = 0."""
    t = np.linspace(0.0, 1.0, int(samples))
    return np.stack([rho0 + t * (rho1 - rho0), np.zeros_like(t), z0 + t * (z1 - z0)], axis=1)


def track_path(d3, d4, r2, points):
    """Follow every inverse branch along a path of waypoints (an ``(n, 3)``
    array of x, y, z; closed when the last repeats the first).

    Returns the summary of ``ortho3r path --json`` (``closed``,
    ``waypoints``, ``branches``, ``permutation``, ``verdict``); each branch
    also has ``i`` (its waypoints), ``joints`` (``(k, 3)`` postures there),
    ``events`` and ``trace`` (its dense joint curve, for plotting).
    """
    p = np.ascontiguousarray(np.asarray(points, dtype=np.float64))
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError("points must be an (n, 3) array of x, y, z")
    return _ortho3r.track_path(float(d3), float(d4), float(r2), p)


def design(maximize="", minimize="", wt="", cuspidal="", no_cavity=False, no_axial_void=False,
           min=(), max=(), task="", d3="", d4="", r2="", tolerance=""):
    """The Pareto front of a design study, with ``ortho3r design``'s syntax:
    ``design(maximize="kinv_mean,prop4", wt="WT3", r2="1:1",
    min=["prop4=0.3"], task="2,0.2,0.1,four")``. Returns ``{"front": [dict,
    …], "evaluated": n, "tolerance": t}``, each design with the CLI's JSON
    keys. Raises ``ValueError`` for a bad query or an empty feasible set."""
    return _ortho3r.design(maximize, minimize, wt, cuspidal, bool(no_cavity), bool(no_axial_void),
                           [str(m) for m in min], [str(m) for m in max], task, d3, d4, r2,
                           str(tolerance))
