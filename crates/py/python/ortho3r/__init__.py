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
    "cuspidal_within_limits",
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


def _numbers(name, a):
    """``a`` as a float64 array: numbers only (ints and floats, scalars or
    arrays). Booleans, strings, objects and masked arrays are refused with a
    ``TypeError`` (a mask would be ignored, a string or ``True`` taken for a
    length)."""
    if np.ma.isMaskedArray(a):
        raise TypeError(f"{name}: masked arrays are not accepted (fill or drop the masked values)")
    arr = np.asarray(a)
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a number or an array of numbers (got {arr.dtype.name})")
    return arr.astype(np.float64, copy=False)


def _number(name, v):
    """One number (an int or a float, not a bool or a string)."""
    arr = _numbers(name, v)
    if arr.ndim != 0:
        raise TypeError(f"{name} must be one number, not an array")
    return float(arr)


def _broadcast(*args, names=("d3", "d4", "r2")):
    """Broadcast the arguments to one shape; return the flat float64 copies,
    the shape and whether every argument was a scalar."""
    arrays = [_numbers(n, a) for n, a in zip(names, args)]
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
    """The label ``"WT3"`` of a topology number (1 to 9); ``ValueError``
    for any other number (0 is the maps' "not a valid manipulator")."""
    k = _number("wt", wt)
    if k != int(k) or not 1 <= k <= 9:
        raise ValueError(f"a topology number is 1 to 9 (got {wt!r})")
    return f"WT{int(k)}"


_FAMILY = (-90.0, 90.0, 0.0)
_ROBOT = ("d3", "d4", "r2", "alpha2", "alpha3", "r3")


def _is_family(alpha2, alpha3, r3):
    """Whether the twists and r3 (numbers or arrays) are all the family's."""
    vals = [_numbers(n, v) for n, v in zip(("alpha2", "alpha3", "r3"), (alpha2, alpha3, r3))]
    return all(np.all(v == f) for v, f in zip(vals, _FAMILY))


def classify(d3, d4, r2, alpha2=-90.0, alpha3=90.0, r3=0.0):
    """Analytic class of the manipulators (broadcast).

    Returns a dict: ``wt`` (topology number 1–9, see :func:`wt_label`),
    ``domain`` (1–5), ``cusps``, ``nodes``, ``cuspidal`` (bool),
    ``nearest_surface`` (``"C1"`` … ``"E3"``), ``surface_distance`` (relative
    distance to it) and ``surface_offset`` (signed: > 0 above it).

    Any 3R robot: ``alpha2``, ``alpha3`` (degrees) and ``r3`` broadcast like
    the lengths (defaults: the orthogonal family's −90, 90, 0). With other
    values the dict also holds ``aspects``, ``four_solution_region``,
    ``cavity``, ``generic`` and ``family`` (bool), and a robot outside the
    family has ``wt`` and ``domain`` 0, ``nearest_surface`` ``""`` and NaN
    distances (the classification surfaces are the family's).
    """
    if _is_family(alpha2, alpha3, r3):
        (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
        return _shape_out(_ortho3r.classify(a, b, c), shape, scalar)
    flat, shape, scalar = _broadcast(d3, d4, r2, alpha2, alpha3, r3, names=_ROBOT)
    return _shape_out(_ortho3r.classify_robot(*flat), shape, scalar)


def indices(d3, d4, r2, alpha2=-90.0, alpha3=90.0, r3=0.0, limits=None):
    """Performance indices (broadcast): ``kinv_mean``, ``kinv_max`` (the
    inverse condition number of the Jacobian, mean and max over joint space,
    to 1e-4; higher is better), ``kinv_max_theta2``/``kinv_max_theta3``
    (where the max is, radians), the paper's area ratios ``prop4``,
    ``prop2``, ``prop_reachable`` and the volume ratios ``vol4``, ``vol2``,
    ``vol_reachable`` (to 1e-3). ``alpha2``, ``alpha3``, ``r3``: any 3R
    robot, as in :func:`classify` (outside the family the proportions come
    from a grid of the half-section, to about 1e-3).

    ``limits``: the joint stops, three ``(min, max)`` pairs in degrees
    (``None`` for a free joint), the same for every robot. Then K⁻¹ is over
    the (θ2, θ3) box and the ratios count the solutions *inside* the box:
    ``prop4``, ``prop3``, ``prop2``, ``prop1``, ``prop_reachable`` and the
    volumes likewise (``ortho3r indices --limits``), plus ``change`` (the
    largest change from the grid of half the resolution); about 0.7 s a
    robot. Stops of a full turn give the unlimited answer."""
    if limits is not None:
        stops = _limits(limits)
        flat, shape, scalar = _broadcast(d3, d4, r2, alpha2, alpha3, r3, names=_ROBOT)
        # stops of a full turn are none (non-finite ones go on, to be refused)
        if all(p is None or (np.isfinite(p).all() and p[1] - p[0] >= 360) for p in stops):
            if _is_family(alpha2, alpha3, r3):
                return indices(d3, d4, r2)
            return indices(d3, d4, r2, alpha2, alpha3, r3)
        cols = [[float(v) for v in np.ravel(a)] for a in flat]
        return _shape_out(_ortho3r.indices_limited(*cols, stops), shape, scalar)
    if _is_family(alpha2, alpha3, r3):
        (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
        return _shape_out(_ortho3r.indices(a, b, c), shape, scalar)
    flat, shape, scalar = _broadcast(d3, d4, r2, alpha2, alpha3, r3, names=_ROBOT)
    return _shape_out(_ortho3r.indices_robot(*flat), shape, scalar)


def kinv(d3, d4, r2):
    """K⁻¹ alone (broadcast): ``kinv_mean`` and ``kinv_max`` over joint space
    to 1e-4, faster than :func:`indices` (no geometry, no proportions)."""
    (a, b, c), shape, scalar = _broadcast(d3, d4, r2)
    return _shape_out(_ortho3r.kinv(a, b, c), shape, scalar)


def _limits(limits):
    """Three ``(min, max)`` pairs in degrees, ``None`` for a free joint."""
    try:
        pairs = list(limits)
    except TypeError:
        raise ValueError("limits must be three (min, max) pairs in degrees (None: free)") from None
    if len(pairs) != 3:
        raise ValueError("limits must be three (min, max) pairs in degrees (None: free)")
    out = []
    for k, p in enumerate(pairs):
        if p is None:
            out.append(None)
            continue
        try:
            lo, hi = p
        except (TypeError, ValueError):
            raise ValueError(f"limits[{k}] must be a (min, max) pair in degrees or None") from None
        out.append((_number(f"limits[{k}] min", lo), _number(f"limits[{k}] max", hi)))
    return out


def ik(d3, d4, r2, x, y, z, alpha2=-90.0, alpha3=90.0, r3=0.0, limits=None):
    """Every inverse-kinematic solution of the point (x, y, z).

    Returns ``(solutions, degenerate)``: an ``(n, 3)`` array of
    ``(θ1, θ2, θ3)`` in radians, ordered as ``ortho3r ik`` orders them, and
    a list of ``(kind, free_joint, representative_indices)`` for points with
    a continuum of solutions (on axis 1 or axis 2).

    ``limits``: the joint stops, three ``(min, max)`` pairs in degrees
    (``None`` for a free joint; a range of 360° or more is free). Then the
    solutions are those inside the stops and a third item is returned: how
    many the stops removed (``ortho3r ik --limits``'s ``outside_limits``).
    """
    v = [_number(n, a) for n, a in zip(("d3", "d4", "r2", "x", "y", "z"), (d3, d4, r2, x, y, z))]
    if limits is not None:
        t = [_number(n, a) for n, a in zip(("alpha2", "alpha3", "r3"), (alpha2, alpha3, r3))]
        return _ortho3r.ik_limited(*v[:3], *t, *v[3:], _limits(limits))
    if _is_family(alpha2, alpha3, r3):
        return _ortho3r.ik(*v)
    t = [_number(n, a) for n, a in zip(("alpha2", "alpha3", "r3"), (alpha2, alpha3, r3))]
    return _ortho3r.ik_robot(*v[:3], *t, *v[3:])


def cuspidal_within_limits(d3, d4, r2, limits, alpha2=-90.0, alpha3=90.0, r3=0.0):
    """Whether two postures of some point are joined by a joint path inside
    the stops that meets no singularity (θ1's stops included).

    Returns a dict: ``cuspidal``, ``cuspidal_within_limits``, ``limits``
    (degrees, ``None`` for none) and, when such a change exists, ``point``
    (x, y, z) and ``postures`` (two (θ1, θ2, θ3) in radians), as
    ``ortho3r classify --limits`` says. ``limits=None``: no stops.
    """
    v = [_number(n, a) for n, a in zip(("d3", "d4", "r2", "alpha2", "alpha3", "r3"),
                                        (d3, d4, r2, alpha2, alpha3, r3))]
    stops = [None, None, None] if limits is None else _limits(limits)
    return _ortho3r.within(*v, stops)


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
    return _ortho3r.analysis(_number("d3", d3), _number("d4", d4), _number("r2", r2))


def solution_count(d3, d4, r2, rho, z):
    """The number of inverse solutions at each (ρ, z) (broadcast over ρ
    and z; -1 where ρ < 0 or not finite): shade the section's regions with
    ``contourf`` or ``pcolormesh``."""
    (a, b), shape, scalar = _broadcast(rho, z, names=("rho", "z"))
    n = _ortho3r.solution_count(_number("d3", d3), _number("d4", d4), _number("r2", r2), a,
                                b).reshape(shape)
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
    if len(shape) != 2:
        raise ValueError(f"shape must be (rows, columns), not {shape!r}")
    hf, wf = _number("rows", shape[0]), _number("columns", shape[1])
    v = _ortho3r.map(str(index).replace("-", "_"), _number("r2", r2), _number("d3 min", d3[0]),
                     _number("d3 max", d3[1]), _number("d4 min", d4[0]), _number("d4 max", d4[1]),
                     wf, hf)
    h, w = v.shape
    d3c = d3[0] + (np.arange(w) + 0.5) * (d3[1] - d3[0]) / w
    d4c = d4[0] + (np.arange(h) + 0.5) * (d4[1] - d4[0]) / h
    return d3c, d4c, v


def circle(rho, z, radius, samples=200):
    """The waypoints ``(samples, 3)`` of the closed circle of ``ortho3r path
    --circle``: centre (ρ, z), counter-clockwise from its largest ρ, in the
    half-plane y = 0, the last repeating the first. The circle must lie in
    ρ >= 0; 4 to 100,000 waypoints (``ValueError`` otherwise, as the CLI)."""
    return _ortho3r.circle(_number("rho", rho), _number("z", z), _number("radius", radius),
                           _number("samples", samples))


def line(rho0, z0, rho1, z1, samples=200):
    """The waypoints ``(samples, 3)`` of the open segment of ``ortho3r path
    --line`` in the half-plane y = 0 (ρ0, ρ1 >= 0, 2 to 100,000 waypoints)."""
    v = [_number(n, a) for n, a in zip(("rho0", "z0", "rho1", "z1"), (rho0, z0, rho1, z1))]
    return _ortho3r.line(*v, _number("samples", samples))


def track_path(d3, d4, r2, points, limits=None):
    """Follow every inverse branch along a path of waypoints (an ``(n, 3)``
    array of x, y, z; closed when the last repeats the first).

    Returns the summary of ``ortho3r path --json`` (``closed``,
    ``waypoints``, ``branches``, ``permutation``, ``verdict``); each branch
    also has ``i`` (its waypoints), ``joints`` (``(k, 3)`` postures there),
    ``events`` and ``trace`` (its dense joint curve, for plotting).

    ``limits``: the joint stops, three ``(min, max)`` pairs in degrees
    (``None`` for a free joint): only postures inside them start or appear,
    a branch that reaches one ends there with the event ``limit`` and its
    ``limit_at`` (as ``ortho3r path --limits``).
    """
    p = np.ascontiguousarray(np.asarray(points, dtype=np.float64))
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError("points must be an (n, 3) array of x, y, z")
    stops = None if limits is None else _limits(limits)
    return _ortho3r.track_path(_number("d3", d3), _number("d4", d4), _number("r2", r2), p, stops)


def _names(name, v):
    """A list of names: a comma-separated string or a list of strings."""
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)) and all(isinstance(x, str) for x in v):
        return ",".join(v)
    raise TypeError(f"{name} must be a string or a list of strings, not {type(v).__name__}")


def _bounds(name, v):
    """Bounds ``NAME=VALUE``: one string or a list of strings."""
    if isinstance(v, str):
        return [v] if v.strip() else []
    if isinstance(v, (list, tuple)) and all(isinstance(x, str) for x in v):
        return list(v)
    raise TypeError(f"{name} must be 'NAME=VALUE' or a list of them, not {type(v).__name__}")


def _range(name, v):
    """A range: ``"A:B"``, a number (the axis fixed there) or a pair."""
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        if len(v) != 2:
            raise ValueError(f"{name} must be a (min, max) pair, not {v!r}")
        return f"{_number(name, v[0])!r}:{_number(name, v[1])!r}"
    x = _number(name, v)
    return f"{x!r}:{x!r}"


def _flag(name, v):
    if not isinstance(v, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, not {v!r}")
    return bool(v)


def design(maximize="", minimize="", wt="", cuspidal="", no_cavity=False, no_axial_void=False,
           min=(), max=(), task="", d3="", d4="", r2="", tolerance="", limits=None,
           alpha2=-90.0, alpha3=90.0, r3=0.0):
    """The Pareto front of a design study, with ``ortho3r design``'s syntax:
    ``design(maximize="kinv_mean,prop4", wt="WT3", r2="1:1",
    min=["prop4=0.3"], task="2,0.2,0.1,four")``. Lists of names are
    accepted too (``maximize=["kinv_mean", "prop4"]``, ``wt=["WT3"]``), a
    bound as one string (``min="prop4=0.3"``), a range as a number (``r2=1``:
    fixed) or a pair (``d3=(0.5, 3)``). Returns ``{"front": [dict, …],
    "evaluated": n, "tolerance": t}``, each design with the CLI's JSON keys.
    Raises ``ValueError`` for a bad query or an empty feasible set,
    ``TypeError`` for an argument of the wrong kind. ``limits``: joint stops
    for every design (three ``(min, max)`` pairs in degrees, ``None`` free),
    as ``ortho3r design --limits``: the indices over the joint box,
    ``cuspidal`` within the stops, each design's ``cuspidal_within_limits``.
    ``alpha2``, ``alpha3`` (degrees) and ``r3``: every design's twists and
    offset, as ``ortho3r design --alpha2 …`` (outside the family no ``wt``
    and no ``margin``; each design's ``wt`` is ``None``)."""
    tol = tolerance if isinstance(tolerance, str) else repr(_number("tolerance", tolerance))
    return _ortho3r.design(_names("maximize", maximize), _names("minimize", minimize),
                           _names("wt", wt), str(cuspidal), _flag("no_cavity", no_cavity),
                           _flag("no_axial_void", no_axial_void), _bounds("min", min),
                           _bounds("max", max), str(task), _range("d3", d3), _range("d4", d4),
                           _range("r2", r2), tol,
                           None if limits is None else _limits(limits),
                           None if _is_family(alpha2, alpha3, r3) else
                           tuple(float(_number(n, v)) for n, v in
                                 (("alpha2", alpha2), ("alpha3", alpha3), ("r3", r3))))
