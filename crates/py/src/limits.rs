//! Joint limits from Python: `ik(…, limits=…)` keeps the solutions inside
//! the stops and counts the others; `cuspidal_within_limits` says whether a
//! posture change without singularity stays inside them; `indices(…,
//! limits=…)` takes the indices over the joint box. Limits are three
//! `(min, max)` pairs in degrees (`None` = a free joint; 360° or more =
//! free), checked by the core.

use crate::{arr3, value_error};
use numpy::PyArray2;
use ortho3r_core::limits::{posture::within_limits, Limits};
use ortho3r_core::Robot;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The box of three optional pairs (degrees), for the other functions.
pub fn box_of(pairs: [Option<(f64, f64)>; 3]) -> PyResult<Limits> {
    limits(pairs)
}

/// The box of three optional pairs (degrees).
fn limits(pairs: [Option<(f64, f64)>; 3]) -> PyResult<Limits> {
    Limits::from_degrees(pairs.map(|p| p.unwrap_or((-180.0, 180.0)))).map_err(value_error)
}

fn robot(d3: f64, d4: f64, r2: f64, a2: f64, a3: f64, r3: f64) -> PyResult<Robot> {
    Robot::from_degrees(a2, a3, d3, d4, r2, r3).map_err(value_error)
}

/// Every solution of `(x, y, z)` inside the stops, its continua, and how
/// many the stops removed.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn ik_limited<'py>(
    py: Python<'py>,
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: f64,
    alpha3: f64,
    r3: f64,
    x: f64,
    y: f64,
    z: f64,
    stops: [Option<(f64, f64)>; 3],
) -> PyResult<(Bound<'py, PyArray2<f64>>, Vec<crate::Continuum>, usize)> {
    let l = limits(stops)?;
    let r = robot(d3, d4, r2, alpha2, alpha3, r3)?;
    let s = ortho3r_core::general::ik::solve_robot(&r, [x, y, z]).map_err(value_error)?;
    let (kept, outside) = l.filter(&s);
    Ok((arr3(py, &kept.solutions), crate::continua(&kept), outside))
}

/// Whether two postures of some point are joined inside the stops without
/// a singularity: `cuspidal`, `cuspidal_within_limits`, `limits` (degrees
/// or None) and, when there is one, `point` and `postures` (radians).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn within<'py>(
    py: Python<'py>,
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: f64,
    alpha3: f64,
    r3: f64,
    stops: [Option<(f64, f64)>; 3],
) -> PyResult<Bound<'py, PyDict>> {
    let l = limits(stops)?;
    let r = robot(d3, d4, r2, alpha2, alpha3, r3)?;
    let cuspidal = ortho3r_core::general::analyse(&r).cuspidal;
    let found = if l.is_none() {
        None
    } else {
        within_limits(&r, &l)
    };
    let d = PyDict::new(py);
    d.set_item("cuspidal", cuspidal)?;
    d.set_item(
        "cuspidal_within_limits",
        if l.is_none() {
            cuspidal
        } else {
            found.is_some()
        },
    )?;
    d.set_item("limits", (!l.is_none()).then(|| l.degrees().to_vec()))?;
    d.set_item("point", found.map(|c| c.point.to_vec()))?;
    d.set_item(
        "postures",
        found.map(|c| c.postures.iter().map(|q| q.to_vec()).collect::<Vec<_>>()),
    )?;
    Ok(d)
}

/// The indices over the joint box of flat arrays of robots (one stop box
/// for all): the columns of `ortho3r indices --limits --json`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn indices_limited<'py>(
    py: Python<'py>,
    d3: Vec<f64>,
    d4: Vec<f64>,
    r2: Vec<f64>,
    alpha2: Vec<f64>,
    alpha3: Vec<f64>,
    r3: Vec<f64>,
    stops: [Option<(f64, f64)>; 3],
) -> PyResult<Bound<'py, PyDict>> {
    use ortho3r_core::limits::indices::{kinv_in_box, proportions_in_box};
    use rayon::prelude::*;
    let l = limits(stops)?;
    let robots = (0..d3.len())
        .map(|k| robot(d3[k], d4[k], r2[k], alpha2[k], alpha3[k], r3[k]))
        .collect::<PyResult<Vec<Robot>>>()?;
    const NAMES: [&str; 15] = [
        "kinv_mean",
        "kinv_max",
        "kinv_max_theta2",
        "kinv_max_theta3",
        "prop4",
        "prop3",
        "prop2",
        "prop1",
        "prop_reachable",
        "vol4",
        "vol3",
        "vol2",
        "vol1",
        "vol_reachable",
        "change",
    ];
    let rows: Vec<[f64; 15]> = py.detach(|| {
        robots
            .par_iter()
            .map(|r| {
                let k = kinv_in_box(r, &l);
                let p = proportions_in_box(r, &l);
                let (a, v) = (p.area, p.volume);
                [
                    k.mean,
                    k.max,
                    k.max_at[0],
                    k.max_at[1],
                    a[4],
                    a[3],
                    a[2],
                    a[1],
                    p.area_reachable(),
                    v[4],
                    v[3],
                    v[2],
                    v[1],
                    p.volume_reachable(),
                    p.change,
                ]
            })
            .collect()
    });
    let d = PyDict::new(py);
    for (c, name) in NAMES.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[c]).collect();
        d.set_item(*name, numpy::PyArray1::from_vec(py, col))?;
    }
    Ok(d)
}
