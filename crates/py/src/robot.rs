//! Any 3R robot from Python: the same functions with the twists α2, α3
//! (degrees) and the offset r3 as arrays beside the lengths. A robot
//! exactly of the family answers with the family's closed forms.

use crate::{arr1, arr3, value_error};
use numpy::{PyArray2, PyReadonlyArray1};
use ortho3r_core::classify::{classify as analytic, nearest_surface};
use ortho3r_core::general::{analyse, indices as gi};
use ortho3r_core::Robot;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// The robots of six equal-length arrays (angles in degrees).
fn robots(v: [&[f64]; 6]) -> PyResult<Vec<Robot>> {
    let n = v[0].len();
    if v.iter().any(|a| a.len() != n) {
        return Err(value_error("the six arrays must have the same length"));
    }
    (0..n)
        .map(|k| {
            Robot::from_degrees(v[3][k], v[4][k], v[0][k], v[1][k], v[2][k], v[5][k]).map_err(|e| {
                if n == 1 {
                    value_error(e)
                } else {
                    value_error(format!("{e} (at index {k})"))
                }
            })
        })
        .collect()
}

type Arrays<'py> = (
    PyReadonlyArray1<'py, f64>,
    PyReadonlyArray1<'py, f64>,
    PyReadonlyArray1<'py, f64>,
    PyReadonlyArray1<'py, f64>,
    PyReadonlyArray1<'py, f64>,
    PyReadonlyArray1<'py, f64>,
);

fn read(a: &Arrays) -> PyResult<Vec<Robot>> {
    robots([
        a.0.as_slice()?,
        a.1.as_slice()?,
        a.2.as_slice()?,
        a.3.as_slice()?,
        a.4.as_slice()?,
        a.5.as_slice()?,
    ])
}

/// The class of every robot: the family's keys (its WT and surfaces where
/// the robot is of the family, 0 / "" / NaN elsewhere) and the general
/// analysis' counts.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn classify_robot<'py>(
    py: Python<'py>,
    d3: PyReadonlyArray1<'py, f64>,
    d4: PyReadonlyArray1<'py, f64>,
    r2: PyReadonlyArray1<'py, f64>,
    alpha2: PyReadonlyArray1<'py, f64>,
    alpha3: PyReadonlyArray1<'py, f64>,
    r3: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let rs = read(&(d3, d4, r2, alpha2, alpha3, r3))?;
    type Row = (
        i64,
        i64,
        i64,
        i64,
        bool,
        String,
        f64,
        f64,
        i64,
        bool,
        bool,
        bool,
        bool,
    );
    let rows: Vec<Row> = py.detach(|| {
        rs.par_iter()
            .map(|r| {
                let g = analyse(r);
                let fam = r.as_family();
                let (wt, domain, surf, dist, off) = match fam {
                    Some(m) => {
                        let c = analytic(&m);
                        let s = nearest_surface(&m);
                        (
                            c.wt.index() as i64,
                            c.domain.number() as i64,
                            s.surface.label().to_string(),
                            s.distance(),
                            s.offset,
                        )
                    }
                    None => (0, 0, String::new(), f64::NAN, f64::NAN),
                };
                // the family's counts are its class's (as `classify` says)
                let (cu, no) = match fam {
                    Some(m) => {
                        let (c, n) = analytic(&m).wt.cusps_nodes();
                        (c as i64, n as i64)
                    }
                    None => (g.cusps as i64, g.nodes as i64),
                };
                (
                    wt,
                    domain,
                    cu,
                    no,
                    cu > 0,
                    surf,
                    dist,
                    off,
                    g.aspects as i64,
                    g.four_solution_region,
                    g.cavity,
                    g.generic,
                    fam.is_some(),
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
    d.set_item("aspects", arr1(py, rows.iter().map(|r| r.8).collect()))?;
    d.set_item(
        "four_solution_region",
        arr1(py, rows.iter().map(|r| r.9).collect()),
    )?;
    d.set_item("cavity", arr1(py, rows.iter().map(|r| r.10).collect()))?;
    d.set_item("generic", arr1(py, rows.iter().map(|r| r.11).collect()))?;
    d.set_item("family", arr1(py, rows.iter().map(|r| r.12).collect()))?;
    Ok(d)
}

/// K⁻¹ mean/max and the proportions of every robot.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn indices_robot<'py>(
    py: Python<'py>,
    d3: PyReadonlyArray1<'py, f64>,
    d4: PyReadonlyArray1<'py, f64>,
    r2: PyReadonlyArray1<'py, f64>,
    alpha2: PyReadonlyArray1<'py, f64>,
    alpha3: PyReadonlyArray1<'py, f64>,
    r3: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let rs = read(&(d3, d4, r2, alpha2, alpha3, r3))?;
    let rows: Vec<[f64; 10]> = py.detach(|| {
        rs.par_iter()
            .map(|r| match r.as_family() {
                Some(m) => {
                    let i = ortho3r_core::indices::indices(&m);
                    let p = i.proportions;
                    [
                        i.kinv.mean,
                        i.kinv.max,
                        i.kinv.max_at[0],
                        i.kinv.max_at[1],
                        p.prop4,
                        p.prop2,
                        p.prop_reachable,
                        p.vol4,
                        p.vol2,
                        p.vol_reachable,
                    ]
                }
                None => {
                    let k = gi::kinv_stats(r);
                    let p = gi::proportions(r);
                    [
                        k.mean,
                        k.max,
                        k.max_at[0],
                        k.max_at[1],
                        p.prop4,
                        p.prop2,
                        p.prop_reachable,
                        p.vol4,
                        p.vol2,
                        p.vol_reachable,
                    ]
                }
            })
            .collect()
    });
    let d = PyDict::new(py);
    for (k, name) in [
        "kinv_mean",
        "kinv_max",
        "kinv_max_theta2",
        "kinv_max_theta3",
        "prop4",
        "prop2",
        "prop_reachable",
        "vol4",
        "vol2",
        "vol_reachable",
    ]
    .into_iter()
    .enumerate()
    {
        d.set_item(name, arr1(py, rows.iter().map(|r| r[k]).collect()))?;
    }
    Ok(d)
}

/// Every inverse solution of one point of one robot.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn ik_robot<'py>(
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
) -> PyResult<(Bound<'py, PyArray2<f64>>, Vec<crate::Continuum>)> {
    let r = Robot::from_degrees(alpha2, alpha3, d3, d4, r2, r3).map_err(value_error)?;
    let s = ortho3r_core::general::ik::solve_robot(&r, [x, y, z]).map_err(value_error)?;
    Ok((arr3(py, &s.solutions), crate::continua(&s)))
}
