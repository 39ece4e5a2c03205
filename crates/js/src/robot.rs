//! Any 3R robot from JavaScript: the optional trailing arguments
//! `alpha2`, `alpha3` (degrees) and `r3` of `classify`, `indices`, `ik`.

use crate::err;
use ortho3r_core::general::analyse;
use ortho3r_core::Robot;
use serde::Serialize;
use wasm_bindgen::JsError;

/// The robot the optional twists make, or `None` when they are absent or
/// exactly the family's (the family's closed forms answer).
pub fn general(
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<Option<Robot>, JsError> {
    if alpha2.is_none() && alpha3.is_none() && r3.is_none() {
        return Ok(None);
    }
    let r = Robot::from_degrees(
        alpha2.unwrap_or(-90.0),
        alpha3.unwrap_or(90.0),
        d3,
        d4,
        r2,
        r3.unwrap_or(0.0),
    )
    .map_err(err)?;
    Ok(r.as_family().is_none().then_some(r))
}

/// The robot of the lengths and optional twists, family or not.
pub fn any(
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<Robot, JsError> {
    match general(d3, d4, r2, alpha2, alpha3, r3)? {
        Some(r) => Ok(r),
        None => Ok(Robot::family(&crate::man(d3, d4, r2)?)),
    }
}

/// The class of a general robot: the family's keys (`null` where only the
/// family has an answer) and the general analysis.
#[derive(Serialize)]
pub struct GeneralClassOut {
    d3: f64,
    d4: f64,
    r2: f64,
    wt: Option<&'static str>,
    domain: Option<u8>,
    cusps: usize,
    nodes: usize,
    cuspidal: bool,
    nearest_surface: Option<&'static str>,
    surface_distance: Option<f64>,
    surface_offset: Option<f64>,
    near_boundary: Option<bool>,
    family: &'static str,
    alpha2: f64,
    alpha3: f64,
    r3: f64,
    aspects: usize,
    four_solution_region: bool,
    cavity: bool,
    generic: bool,
}

/// [`GeneralClassOut`] of `r`.
pub fn class_out(r: &Robot) -> GeneralClassOut {
    let g = analyse(r);
    let deg = |a: f64| (a.to_degrees() * 1e9).round() / 1e9;
    GeneralClassOut {
        d3: r.d3(),
        d4: r.d4(),
        r2: r.r2(),
        wt: None,
        domain: None,
        cusps: g.cusps,
        nodes: g.nodes,
        cuspidal: g.cuspidal,
        nearest_surface: None,
        surface_distance: None,
        surface_offset: None,
        near_boundary: None,
        family: "general",
        alpha2: deg(r.alpha2()),
        alpha3: deg(r.alpha3()),
        r3: r.r3(),
        aspects: g.aspects,
        four_solution_region: g.four_solution_region,
        cavity: g.cavity,
        generic: g.generic,
    }
}
