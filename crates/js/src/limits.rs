//! Joint limits from JavaScript: `ik(…, limits)` keeps the solutions inside
//! the stops and counts the others; `cuspidalWithinLimits` says whether a
//! posture change without singularity stays inside them;
//! `indicesWithinLimits` gives the indices over the joint box. Limits are an
//! array of three `[min, max]` pairs in degrees (`null` for a free joint; a
//! range of 360° or more is free).

use crate::{err, robot, to_js};
use ortho3r_core::limits::{posture::within_limits, Limits};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The stops of a JS value: `undefined`/`null` = none.
pub fn read(v: &JsValue) -> Result<Option<Limits>, JsError> {
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    let pairs: Vec<Option<[f64; 2]>> = serde_wasm_bindgen::from_value(v.clone()).map_err(|_| {
        JsError::new("limits must be three [min, max] pairs in degrees (null: free)")
    })?;
    let [a, b, c] = pairs[..] else {
        return Err(JsError::new(
            "limits must be three [min, max] pairs in degrees (null: free)",
        ));
    };
    let free = [-180.0, 180.0];
    let p = |x: Option<[f64; 2]>| {
        let [lo, hi] = x.unwrap_or(free);
        (lo, hi)
    };
    Limits::from_degrees([p(a), p(b), p(c)])
        .map(Some)
        .map_err(err)
}

#[derive(Serialize)]
struct WithinOut {
    limits: Option<[[f64; 2]; 3]>,
    cuspidal: bool,
    cuspidal_within_limits: bool,
    point: Option<[f64; 3]>,
    postures: Option<[[f64; 3]; 2]>,
}

/// Whether two postures of some point are joined inside the stops without
/// meeting a singularity (and, when so, the point and the two postures,
/// radians), for the robot of the lengths and optional twists.
#[wasm_bindgen(js_name = cuspidalWithinLimits, unchecked_return_type = "WithinLimits")]
pub fn cuspidal_within_limits(
    d3: f64,
    d4: f64,
    r2: f64,
    #[wasm_bindgen(
        unchecked_param_type = "[[number, number] | null, [number, number] | null, [number, number] | null] | null"
    )]
    limits: JsValue,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<JsValue, JsError> {
    let r = robot::any(d3, d4, r2, alpha2, alpha3, r3)?;
    let l = read(&limits)?.unwrap_or(Limits::NONE);
    let cuspidal = ortho3r_core::general::analyse(&r).cuspidal;
    let found = if l.is_none() {
        None
    } else {
        within_limits(&r, &l)
    };
    to_js(&WithinOut {
        limits: (!l.is_none()).then(|| l.degrees()),
        cuspidal,
        cuspidal_within_limits: if l.is_none() {
            cuspidal
        } else {
            found.is_some()
        },
        point: found.map(|c| c.point),
        postures: found.map(|c| c.postures),
    })
}

#[derive(Serialize)]
struct IndicesOut {
    limits: Option<[[f64; 2]; 3]>,
    kinv_mean: f64,
    kinv_max: f64,
    kinv_max_at: [f64; 2],
    prop4: f64,
    prop3: f64,
    prop2: f64,
    prop1: f64,
    prop_reachable: f64,
    vol4: f64,
    vol3: f64,
    vol2: f64,
    vol1: f64,
    vol_reachable: f64,
}

/// The indices over the joint box (as `ortho3r indices --limits --json`):
/// K⁻¹ over the (θ2, θ3) box, the area and volume ratios by the number of
/// solutions inside it. About 0.7 s natively (more in wasm).
#[wasm_bindgen(js_name = indicesWithinLimits, unchecked_return_type = "IndicesWithinLimits")]
pub fn indices_within_limits(
    d3: f64,
    d4: f64,
    r2: f64,
    #[wasm_bindgen(
        unchecked_param_type = "[[number, number] | null, [number, number] | null, [number, number] | null] | null"
    )]
    limits: JsValue,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<JsValue, JsError> {
    use ortho3r_core::limits::indices::{kinv_in_box, proportions_in_box};
    let r = robot::any(d3, d4, r2, alpha2, alpha3, r3)?;
    let l = read(&limits)?.unwrap_or(Limits::NONE);
    let k = kinv_in_box(&r, &l);
    let p = proportions_in_box(&r, &l);
    let (a, v) = (p.area, p.volume);
    to_js(&IndicesOut {
        limits: (!l.is_none()).then(|| l.degrees()),
        kinv_mean: k.mean,
        kinv_max: k.max,
        kinv_max_at: k.max_at,
        prop4: a[4],
        prop3: a[3],
        prop2: a[2],
        prop1: a[1],
        prop_reachable: p.area_reachable(),
        vol4: v[4],
        vol3: v[3],
        vol2: v[2],
        vol1: v[1],
        vol_reachable: p.volume_reachable(),
    })
}
