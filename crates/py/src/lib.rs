//! `ortho3r._ortho3r`: the compiled half of the Python package. Every
//! function takes flat float64 arrays (the Python layer broadcasts and
//! reshapes), releases the GIL and spreads the work over all cores with
//! rayon; errors are `ValueError` with the core's message and the index of
//! the first bad element. No kinematics here: everything is
//! `ortho3r-core`.

use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use ortho3r_core::classify::{classify as analytic, nearest_surface};
use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::indices::indices as compute_indices;
use ortho3r_core::kinematics::ik::solve;
use ortho3r_core::maps::{plane_cells, plane_size, PlaneIndex};
use ortho3r_core::path::{track_within, Path};
use ortho3r_core::singular::{joint_polylines, Branch};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

mod limits;
mod robot;

pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The manipulators of three equal-length arrays (the first error, with
/// its index, as `ValueError`).
fn manipulators(d3: &[f64], d4: &[f64], r2: &[f64]) -> PyResult<Vec<Manipulator>> {
    if d3.len() != d4.len() || d3.len() != r2.len() {
        return Err(value_error("d3, d4 and r2 must have the same length"));
    }
    d3.iter()
        .zip(d4)
        .zip(r2)
        .enumerate()
        .map(|(k, ((&a, &b), &c))| {
            Manipulator::new(a, b, c).map_err(|e| {
                if d3.len() == 1 {
                    value_error(e)
                } else {
                    value_error(format!("{e} (at index {k})"))
                }
            })
        })
        .collect()
}

pub(crate) fn arr1<'py, T: numpy::Element>(py: Python<'py>, v: Vec<T>) -> Bound<'py, PyArray1<T>> {
    Array1::from(v).into_pyarray(py)
}

fn arr2<'py>(py: Python<'py>, rows: &[[f64; 2]]) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::<f64>::zeros((rows.len(), 2));
    for (k, r) in rows.iter().enumerate() {
        a[[k, 0]] = r[0];
        a[[k, 1]] = r[1];
    }
    a.into_pyarray(py)
}

pub(crate) fn arr3<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::<f64>::zeros((rows.len(), 3));
    for (k, r) in rows.iter().enumerate() {
        for c in 0..3 {
            a[[k, c]] = r[c];
        }
    }
    a.into_pyarray(py)
}

/// Analytic class and nearest surface of every manipulator.
#[pyfunction]
fn classify<'py>(
    py: Python<'py>,
    d3: PyReadonlyArray1<'py, f64>,
    d4: PyReadonlyArray1<'py, f64>,
    r2: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mans = manipulators(d3.as_slice()?, d4.as_slice()?, r2.as_slice()?)?;
    type Row = (i64, i64, i64, i64, bool, String, f64, f64);
    let rows: Vec<Row> = py.detach(|| {
        mans.par_iter()
            .map(|m| {
                let c = analytic(m);
                let (cu, no) = c.wt.cusps_nodes();
                let s = nearest_surface(m);
                (
                    c.wt.index() as i64,
                    c.domain.number() as i64,
                    cu as i64,
                    no as i64,
                    cu > 0,
                    s.surface.label().to_string(),
                    s.distance(),
                    s.offset,
                )
            })
            .collect()
    });
    let d = PyDict::new(py);
    d.set_item("wt", arr1(py, rows.iter().map(|r| r.0).collect()))?;
    d.set_item("domain", arr1(py, rows.iter().map(|r| r.1).collect()))?;
    d.set_item("cusps", arr1(py, rows.iter().map(|r| r.2).collect()))?;
    d.set_item("nodes", arr1(py, rows.iter().map(|r| r.3).collect()))?;
    d.set_item("cuspidal", arr1(py, rows.iter().map(|r| r.4).collect()))?;
    d.set_item(
        "nearest_surface",
        rows.iter().map(|r| r.5.clone()).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "surface_distance",
        arr1(py, rows.iter().map(|r| r.6).collect()),
    )?;
    d.set_item(
        "surface_offset",
        arr1(py, rows.iter().map(|r| r.7).collect()),
    )?;
    Ok(d)
}

/// K⁻¹ mean/max (to 1e-4) and the area and volume ratios (to 1e-3).
#[pyfunction]
fn indices<'py>(
    py: Python<'py>,
    d3: PyReadonlyArray1<'py, f64>,
    d4: PyReadonlyArray1<'py, f64>,
    r2: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mans = manipulators(d3.as_slice()?, d4.as_slice()?, r2.as_slice()?)?;
    let rows: Vec<[f64; 10]> = py.detach(|| {
        mans.par_iter()
            .map(|m| {
                let i = compute_indices(m);
                let (k, p) = (i.kinv, i.proportions);
                [
                    k.mean,
                    k.max,
                    p.prop4,
                    p.prop2,
                    p.prop_reachable,
                    p.vol4,
                    p.vol2,
                    p.vol_reachable,
                    k.max_at[0],
                    k.max_at[1],
                ]
            })
            .collect()
    });
    let d = PyDict::new(py);
    let names = [
        "kinv_mean",
        "kinv_max",
        "prop4",
        "prop2",
        "prop_reachable",
        "vol4",
        "vol2",
        "vol_reachable",
        "kinv_max_theta2",
        "kinv_max_theta3",
    ];
    for (c, name) in names.iter().enumerate() {
        d.set_item(*name, arr1(py, rows.iter().map(|r| r[c]).collect()))?;
    }
    Ok(d)
}

/// K⁻¹ only: mean and max over joint space (to 1e-4).
#[pyfunction]
fn kinv<'py>(
    py: Python<'py>,
    d3: PyReadonlyArray1<'py, f64>,
    d4: PyReadonlyArray1<'py, f64>,
    r2: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mans = manipulators(d3.as_slice()?, d4.as_slice()?, r2.as_slice()?)?;
    let rows: Vec<(f64, f64)> = py.detach(|| {
        mans.par_iter()
            .map(|m| {
                let k = ortho3r_core::indices::kinv_stats(m);
                (k.mean, k.max)
            })
            .collect()
    });
    let d = PyDict::new(py);
    d.set_item("kinv_mean", arr1(py, rows.iter().map(|r| r.0).collect()))?;
    d.set_item("kinv_max", arr1(py, rows.iter().map(|r| r.1).collect()))?;
    Ok(d)
}

/// A continuum of an IK answer: kind, free joint, representative indices.
pub(crate) type Continuum = (String, String, Vec<usize>);

/// Every inverse solution of one point: an `(n, 3)` array of
/// `(θ1, θ2, θ3)` in radians (`ortho3r ik` order) and the continua.
#[pyfunction]
fn ik<'py>(
    py: Python<'py>,
    d3: f64,
    d4: f64,
    r2: f64,
    x: f64,
    y: f64,
    z: f64,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Vec<Continuum>)> {
    let m = Manipulator::new(d3, d4, r2).map_err(value_error)?;
    let s = solve(&m, [x, y, z]).map_err(value_error)?;
    Ok((arr3(py, &s.solutions), continua(&s)))
}

/// The continua of an IK answer as Python tuples `(kind, free_joint,
/// representative_indices)`.
pub(crate) fn continua(s: &ortho3r_core::kinematics::ik::IkSolutions) -> Vec<Continuum> {
    s.degenerate
        .iter()
        .map(|d| {
            (
                serde_json_name(&d.kind),
                serde_json_name(&d.free),
                d.representatives.clone(),
            )
        })
        .collect()
}

/// The snake_case name serde gives a unit enum variant.
pub(crate) fn serde_json_name<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// The geometry of one manipulator, ready for matplotlib: the section's
/// singular curves `(ρ, z)`, cusps and nodes, the joint-space curves
/// `(θ2, θ3)` in radians, and the summary.
#[pyfunction]
fn analysis<'py>(py: Python<'py>, d3: f64, d4: f64, r2: f64) -> PyResult<Bound<'py, PyDict>> {
    let m = Manipulator::new(d3, d4, r2).map_err(value_error)?;
    let a = py.detach(|| Analysis::new(&m));
    let g = a.geometry();
    let d = PyDict::new(py);
    for b in Branch::ALL {
        let key = match b {
            Branch::S1 => "ws1",
            Branch::S2 => "ws2",
        };
        d.set_item(key, arr2(py, &a.curves[b.index()].points))?;
        let joint: Vec<Bound<'py, PyArray2<f64>>> = joint_polylines(&m, b, 720)
            .iter()
            .map(|l| arr2(py, l))
            .collect();
        d.set_item(
            match b {
                Branch::S1 => "s1",
                Branch::S2 => "s2",
            },
            joint,
        )?;
    }
    d.set_item("axis2_lines", ortho3r_core::kinematics::axis2_lines(&m))?;
    d.set_item("cusps", arr2(py, &g.cusp_points))?;
    d.set_item("nodes", arr2(py, &g.node_points))?;
    d.set_item("wt", analytic(&m).wt.label())?;
    d.set_item("aspects", g.aspects)?;
    d.set_item("cavity", g.cavity)?;
    d.set_item("axial_void", g.axial_void)?;
    d.set_item("generic", g.generic)?;
    d.set_item("four_solution_region", g.four_solution_region)?;
    d.set_item(
        "regions",
        (g.regions.cavities, g.regions.two, g.regions.four),
    )?;
    d.set_item("rho_max", m.rho_max())?;
    Ok(d)
}

/// The number of inverse solutions at each `(ρ, z)` (for shading the
/// section's regions).
#[pyfunction]
fn solution_count<'py>(
    py: Python<'py>,
    d3: f64,
    d4: f64,
    r2: f64,
    rho: PyReadonlyArray1<'py, f64>,
    z: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<i64>>> {
    let m = Manipulator::new(d3, d4, r2).map_err(value_error)?;
    let (rho, z) = (rho.as_slice()?, z.as_slice()?);
    if rho.len() != z.len() {
        return Err(value_error("rho and z must have the same length"));
    }
    let n: Vec<i64> = py.detach(|| {
        rho.par_iter()
            .zip(z)
            .map(|(&r, &zz)| {
                if r.is_finite() && zz.is_finite() && r >= 0.0 {
                    ortho3r_core::kinematics::ik::solution_count(&m, r, zz) as i64
                } else {
                    -1
                }
            })
            .collect()
    });
    Ok(arr1(py, n))
}

/// A map over the cell centres of a `(h, w)` grid of the (d3, d4) plane:
/// `values[j, i]` at `d3 = d3_min + (i + ½)·Δ3`, `d4 = d4_min + (j + ½)·Δ4`
/// (rows by increasing d4, for `pcolormesh`/`imshow(origin="lower")`).
/// `index`: `wt` (topology number 1–9, 0 where invalid), `kinv_mean`,
/// `kinv_max`, `prop4`; NaN where the parameters are invalid.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn map<'py>(
    py: Python<'py>,
    index: &str,
    r2: f64,
    d3_min: f64,
    d3_max: f64,
    d4_min: f64,
    d4_max: f64,
    w: f64,
    h: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    // the lengths' domain for r2 (a map at r2 = -1 is an error, not NaNs)
    let r2 = ortho3r_core::params::valid_r2(r2).map_err(value_error)?;
    let idx = PlaneIndex::from_name(index).map_err(value_error)?;
    let w = plane_size("the number of columns", w).map_err(value_error)?;
    let h = plane_size("the number of rows", h).map_err(value_error)?;
    let (d3, d4) = plane_cells((d3_min, d3_max), (d4_min, d4_max), w, h).map_err(value_error)?;
    let cells: Vec<(f64, f64)> = d4
        .iter()
        .flat_map(|&b| d3.iter().map(move |&a| (a, b)))
        .collect();
    let v: Vec<f64> = py.detach(|| {
        cells
            .par_iter()
            .map(|&(a, b)| idx.value(a, b, r2))
            .collect()
    });
    let a = Array2::from_shape_vec((h, w), v).map_err(value_error)?;
    Ok(a.into_pyarray(py))
}

/// The waypoints `(samples, 3)` of the closed circle of `ortho3r path
/// --circle` (the core's `Path::circle`: the same checks).
#[pyfunction]
fn circle<'py>(
    py: Python<'py>,
    rho: f64,
    z: f64,
    radius: f64,
    samples: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = Path::samples(samples).map_err(value_error)?;
    let p = Path::circle(rho, z, radius, n).map_err(value_error)?;
    Ok(arr3(py, p.points()))
}

/// The waypoints `(samples, 3)` of the open segment of `ortho3r path
/// --line` (the core's `Path::line`).
#[pyfunction]
fn line<'py>(
    py: Python<'py>,
    rho0: f64,
    z0: f64,
    rho1: f64,
    z1: f64,
    samples: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = Path::samples(samples).map_err(value_error)?;
    let p = Path::line(rho0, z0, rho1, z1, n).map_err(value_error)?;
    Ok(arr3(py, p.points()))
}

/// Every inverse branch along a path of waypoints (an `(n, 3)` array):
/// the summary of `ortho3r path --json` plus, per branch, its postures at
/// the waypoints (`i`, `joints`) and its dense joint curve (`trace`).
#[pyfunction]
#[pyo3(signature = (d3, d4, r2, points, stops=None))]
fn track_path<'py>(
    py: Python<'py>,
    d3: f64,
    d4: f64,
    r2: f64,
    points: PyReadonlyArray2<'py, f64>,
    stops: Option<[Option<(f64, f64)>; 3]>,
) -> PyResult<Bound<'py, PyDict>> {
    let m = Manipulator::new(d3, d4, r2).map_err(value_error)?;
    let lim = match stops {
        Some(p) => limits::box_of(p)?,
        None => ortho3r_core::limits::Limits::NONE,
    };
    let p = points.as_array();
    if p.ncols() != 3 {
        return Err(value_error("points must be an (n, 3) array of x, y, z"));
    }
    let pts: Vec<[f64; 3]> = p.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect();
    let path = Path::polyline(pts).map_err(value_error)?;
    let t = py.detach(|| {
        let a = Analysis::new(&m);
        let label = |t2, t3| a.aspect_map.label(t2, t3);
        track_within(&m, label, &path, &lim)
    });
    let d = PyDict::new(py);
    d.set_item("closed", t.closed)?;
    d.set_item("waypoints", t.waypoints)?;
    d.set_item("permutation", t.permutation.clone())?;
    d.set_item("verdict", t.verdict())?;
    let mut branches = Vec::new();
    for b in &t.branches {
        let bd = PyDict::new(py);
        bd.set_item("branch", b.branch)?;
        bd.set_item("start_i", b.start_i)?;
        bd.set_item("end_i", b.end_i)?;
        bd.set_item("completes", b.completes)?;
        bd.set_item("start", b.start.to_vec())?;
        bd.set_item("end", b.end.to_vec())?;
        bd.set_item("singular_at", b.singular_at.map(|v| v.to_vec()))?;
        bd.set_item("born_at", b.born_at.map(|v| v.to_vec()))?;
        if !lim.is_none() {
            bd.set_item("limit_at", b.limit_at.map(|v| v.to_vec()))?;
        }
        bd.set_item(
            "i",
            arr1(py, b.samples.iter().map(|s| s.i as i64).collect()),
        )?;
        let joints: Vec<[f64; 3]> = b.samples.iter().map(|s| s.joints).collect();
        bd.set_item("joints", arr3(py, &joints))?;
        bd.set_item(
            "events",
            b.samples.iter().map(|s| s.event.name()).collect::<Vec<_>>(),
        )?;
        bd.set_item("trace", arr3(py, &b.trace))?;
        branches.push(bd);
    }
    d.set_item("branches", branches)?;
    Ok(d)
}

/// The design search (issue #11) with the CLI's text syntax for each part;
/// returns the reported front (dicts of the CLI's JSON keys), the number of
/// designs evaluated and the tolerance.
#[pyfunction]
#[pyo3(signature = (maximize="", minimize="", wt="", cuspidal="", no_cavity=false, no_axial_void=false, min=Vec::new(), max=Vec::new(), task="", d3="", d4="", r2="", tolerance="", stops=None, twists=None))]
#[allow(clippy::too_many_arguments)]
fn design<'py>(
    py: Python<'py>,
    maximize: &str,
    minimize: &str,
    wt: &str,
    cuspidal: &str,
    no_cavity: bool,
    no_axial_void: bool,
    min: Vec<String>,
    max: Vec<String>,
    task: &str,
    d3: &str,
    d4: &str,
    r2: &str,
    tolerance: &str,
    stops: Option<[Option<(f64, f64)>; 3]>,
    twists: Option<(f64, f64, f64)>,
) -> PyResult<Bound<'py, PyDict>> {
    let text = QueryText {
        maximize: if maximize.is_empty() && minimize.is_empty() {
            "kinv_mean,prop4".into()
        } else {
            maximize.into()
        },
        minimize: minimize.into(),
        wt: wt.into(),
        cuspidal: cuspidal.into(),
        no_cavity,
        no_axial_void,
        min,
        max,
        task: task.into(),
        d3: d3.into(),
        d4: d4.into(),
        r2: r2.into(),
        tolerance: tolerance.into(),
    };
    let mut q = text.query().map_err(value_error)?;
    if let Some(p) = stops {
        q.limits = limits::box_of(p)?;
    }
    // every design's α2, α3 (degrees) and r3, as `ortho3r design --alpha2 …`
    if let Some((a2, a3, r3)) = twists {
        let deg = ortho3r_core::robot::degrees;
        q.twists = Some(ortho3r_core::design::Twists {
            alpha2: deg(a2),
            alpha3: deg(a3),
            r3,
        });
        q.validate().map_err(value_error)?;
    }
    let (report, evaluated, tol) = py
        .detach(|| -> Result<_, String> {
            let mut s = ortho3r_core::design::Search::new(q.clone()).map_err(|e| e.to_string())?;
            let report = s.run_parallel(|_| {}).map_err(|e| e.to_string())?;
            Ok((report, s.evals.len(), q.tolerance))
        })
        .map_err(value_error)?;
    let rows = Vec::with_capacity(report.len());
    let mut rows = rows;
    for r in &report {
        let e = &r.eval;
        let d = PyDict::new(py);
        d.set_item("d3", e.d3)?;
        d.set_item("d4", e.d4)?;
        d.set_item("r2", e.r2)?;
        d.set_item("wt", e.wt.map(|t| t.label()))?;
        d.set_item("cuspidal", e.cuspidal)?;
        for o in ortho3r_core::design::Objective::ALL {
            d.set_item(o.name(), e.value(o))?;
        }
        if let Some(w) = e.cuspidal_within_limits {
            d.set_item("cuspidal_within_limits", w)?;
        }
        d.set_item("on_bound", r.on_bound.clone())?;
        rows.push(d);
    }
    let out = PyDict::new(py);
    out.set_item("front", rows)?;
    out.set_item("evaluated", evaluated)?;
    out.set_item("tolerance", tol)?;
    Ok(out)
}

/// The compiled module.
#[pymodule]
fn _ortho3r(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(classify, m)?)?;
    m.add_function(wrap_pyfunction!(indices, m)?)?;
    m.add_function(wrap_pyfunction!(kinv, m)?)?;
    m.add_function(wrap_pyfunction!(ik, m)?)?;
    m.add_function(wrap_pyfunction!(analysis, m)?)?;
    m.add_function(wrap_pyfunction!(solution_count, m)?)?;
    m.add_function(wrap_pyfunction!(map, m)?)?;
    m.add_function(wrap_pyfunction!(track_path, m)?)?;
    m.add_function(wrap_pyfunction!(design, m)?)?;
    m.add_function(wrap_pyfunction!(circle, m)?)?;
    m.add_function(wrap_pyfunction!(line, m)?)?;
    m.add_function(wrap_pyfunction!(robot::classify_robot, m)?)?;
    m.add_function(wrap_pyfunction!(robot::indices_robot, m)?)?;
    m.add_function(wrap_pyfunction!(robot::ik_robot, m)?)?;
    m.add_function(wrap_pyfunction!(limits::ik_limited, m)?)?;
    m.add_function(wrap_pyfunction!(limits::within, m)?)?;
    m.add_function(wrap_pyfunction!(limits::indices_limited, m)?)?;
    Ok(())
}
