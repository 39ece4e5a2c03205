//! # ortho3r for JavaScript
//!
//! The npm package built by `wasm-pack build crates/js --target web`: every
//! function takes numbers and returns a plain object (serde-wasm-bindgen)
//! with the keys of the command line's `--json` output; errors are thrown
//! as `Error` with the core's message. Lengths in units of d2, angles in
//! radians. No kinematics here: everything is `ortho3r-core`.

use ortho3r_core::classify::{classify as analytic, nearest_surface};
use ortho3r_core::indices::indices as compute_indices;
use ortho3r_core::maps::{plane_cells, plane_size, PlaneIndex};
use ortho3r_core::path::Path;
use ortho3r_core::singular::{joint_polylines, Branch};
use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod limits;
mod robot;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** The analytic class of a manipulator (the keys of `ortho3r classify --json`, flattened).
 * `classify(d3, d4, r2, alpha2?, alpha3?, r3?)`: the optional twists (degrees) and offset make
 * any 3R robot (absent: the orthogonal family's −90, 90, 0); outside the family the keys of
 * the classification surfaces are `null` and the general analysis' counts are given. */
export interface Classification {
  d3: number; d4: number; r2: number;
  /** "WT1" … "WT9" (null outside the family) */
  wt: string | null;
  /** cusp domain 1–5 (null outside the family) */
  domain: number | null;
  cusps: number; nodes: number; cuspidal: boolean;
  /** "C1" … "E3" (null outside the family) */
  nearest_surface: string | null;
  /** relative distance to the nearest classification surface */
  surface_distance: number | null;
  /** signed: > 0 above the surface */
  surface_offset: number | null;
  /** closer than 1e-4 to a surface: the counts are not certain */
  near_boundary: boolean | null;
  /** outside the family: "general", the twists (degrees) and r3, the general analysis */
  family?: "general"; alpha2?: number; alpha3?: number; r3?: number;
  aspects?: number; four_solution_region?: boolean; cavity?: boolean; generic?: boolean;
}
/** K⁻¹ (to 1e-4) and the area and volume ratios (to 1e-3). */
export interface Indices {
  kinv_mean: number; kinv_max: number;
  /** [θ2, θ3] of the max, radians */
  kinv_max_at: [number, number];
  prop4: number; prop2: number; prop_reachable: number;
  vol4: number; vol2: number; vol_reachable: number;
}
/** Every inverse solution of a point (as `ortho3r ik --json`). */
export interface IkSolutions {
  count: number;
  /** [θ1, θ2, θ3] radians, in `ortho3r ik` order */
  solutions: [number, number, number][];
  degenerate: { kind: string; free: string; theta3?: number; representatives: number[] }[];
  /** with `limits`: the solutions removed by the stops */
  outside_limits?: number;
}
/** Whether a posture change without singularity stays inside the stops. */
export interface WithinLimits {
  /** the stops in degrees, or null for none */
  limits: [[number, number], [number, number], [number, number]] | null;
  cuspidal: boolean;
  cuspidal_within_limits: boolean;
  /** a point with two such postures, and the postures (radians) */
  point: [number, number, number] | null;
  postures: [[number, number, number], [number, number, number]] | null;
}
/** The indices over a joint box (as `ortho3r indices --limits --json`). */
export interface IndicesWithinLimits {
  /** the stops in degrees, or null for none */
  limits: [[number, number], [number, number], [number, number]] | null;
  kinv_mean: number; kinv_max: number;
  /** [θ2, θ3] of the max inside the box, radians */
  kinv_max_at: [number, number];
  /** area ratios by the number of solutions inside the box */
  prop4: number; prop3: number; prop2: number; prop1: number; prop_reachable: number;
  /** volume ratios likewise */
  vol4: number; vol3: number; vol2: number; vol1: number; vol_reachable: number;
}
/** The geometry of a manipulator, ready for drawing. */
export interface AnalysisResult {
  wt: string;
  /** (ρ, z) polylines of the section's singular curves */
  ws1: [number, number][]; ws2: [number, number][];
  /** (θ2, θ3) polylines of the joint-space singular curves, radians */
  s1: [number, number][][]; s2: [number, number][][];
  axis2_lines: number[];
  cusps: [number, number][]; nodes: [number, number][];
  aspects: number; cavity: boolean; axial_void: boolean; generic: boolean;
  four_solution_region: boolean;
  regions: { cavities: number; two: number; four: number };
  rho_max: number;
}
/** A map of the (d3, d4) plane: values[j * w + i] at (d3[i], d4[j]), rows by increasing d4. */
export interface MapResult {
  index: string; w: number; h: number;
  d3: number[]; d4: number[];
  /** NaN where the parameters are invalid; "wt" gives 1–9 (0 invalid) */
  values: number[];
}
/** Every inverse branch along a path (as `ortho3r path --json`). */
export interface PathResult {
  closed: boolean; waypoints: number; verdict: string;
  permutation: (number | null)[];
  branches: {
    branch: number; start_i: number; end_i: number; completes: boolean;
    start: [number, number, number]; end: [number, number, number];
    singular_at?: [number, number, number]; born_at?: [number, number, number];
    /** with `limits`: where the branch ends at a joint stop */
    limit_at?: [number, number, number];
  }[];
}
"#;

fn err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

fn man(d3: f64, d4: f64, r2: f64) -> Result<Manipulator, JsError> {
    Manipulator::new(d3, d4, r2).map_err(err)
}

fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsError> {
    // maps as plain objects, not Map
    let s = serde_wasm_bindgen::Serializer::json_compatible();
    v.serialize(&s).map_err(err)
}

#[derive(Serialize)]
struct ClassOut {
    d3: f64,
    d4: f64,
    r2: f64,
    wt: &'static str,
    domain: u8,
    cusps: u32,
    nodes: u32,
    cuspidal: bool,
    nearest_surface: &'static str,
    surface_distance: f64,
    surface_offset: f64,
    near_boundary: bool,
}

fn class_out(m: &Manipulator) -> ClassOut {
    let c = analytic(m);
    let (cusps, nodes) = c.wt.cusps_nodes();
    let s = nearest_surface(m);
    ClassOut {
        d3: m.d3(),
        d4: m.d4(),
        r2: m.r2(),
        wt: c.wt.label(),
        domain: c.domain.number(),
        cusps,
        nodes,
        cuspidal: cusps > 0,
        nearest_surface: s.surface.label(),
        surface_distance: s.distance(),
        surface_offset: s.offset,
        near_boundary: s.near_boundary(),
    }
}

/// The analytic class of `(d3, d4, r2)` (with twists and r3: of any 3R
/// robot).
#[wasm_bindgen(unchecked_return_type = "Classification")]
pub fn classify(
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<JsValue, JsError> {
    match robot::general(d3, d4, r2, alpha2, alpha3, r3)? {
        None => to_js(&class_out(&man(d3, d4, r2)?)),
        Some(r) => to_js(&robot::class_out(&r)),
    }
}

/// The class of many manipulators at once: `lengths` is a flat
/// `[d3, d4, r2, d3, d4, r2, …]` array.
#[wasm_bindgen(js_name = classifyMany, unchecked_return_type = "Classification[]")]
pub fn classify_many(lengths: &[f64]) -> Result<JsValue, JsError> {
    if !lengths.len().is_multiple_of(3) {
        return Err(err("lengths must hold d3, d4, r2 triples"));
    }
    let out: Result<Vec<ClassOut>, JsError> = lengths
        .chunks(3)
        .enumerate()
        .map(|(k, c)| {
            Manipulator::new(c[0], c[1], c[2])
                .map(|m| class_out(&m))
                .map_err(|e| err(format!("{e} (manipulator {k})")))
        })
        .collect();
    to_js(&out?)
}

#[derive(Serialize)]
struct IndicesOut {
    kinv_mean: f64,
    kinv_max: f64,
    kinv_max_at: [f64; 2],
    prop4: f64,
    prop2: f64,
    prop_reachable: f64,
    vol4: f64,
    vol2: f64,
    vol_reachable: f64,
}

/// The performance indices of `(d3, d4, r2)` (with twists and r3: of any
/// 3R robot).
#[wasm_bindgen(unchecked_return_type = "Indices")]
pub fn indices(
    d3: f64,
    d4: f64,
    r2: f64,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
) -> Result<JsValue, JsError> {
    if let Some(r) = robot::general(d3, d4, r2, alpha2, alpha3, r3)? {
        let k = ortho3r_core::general::indices::kinv_stats(&r);
        let p = ortho3r_core::general::indices::proportions(&r);
        return to_js(&IndicesOut {
            kinv_mean: k.mean,
            kinv_max: k.max,
            kinv_max_at: k.max_at,
            prop4: p.prop4,
            prop2: p.prop2,
            prop_reachable: p.prop_reachable,
            vol4: p.vol4,
            vol2: p.vol2,
            vol_reachable: p.vol_reachable,
        });
    }
    let i = compute_indices(&man(d3, d4, r2)?);
    let (k, p) = (i.kinv, i.proportions);
    to_js(&IndicesOut {
        kinv_mean: k.mean,
        kinv_max: k.max,
        kinv_max_at: k.max_at,
        prop4: p.prop4,
        prop2: p.prop2,
        prop_reachable: p.prop_reachable,
        vol4: p.vol4,
        vol2: p.vol2,
        vol_reachable: p.vol_reachable,
    })
}

#[derive(Serialize)]
struct IkOut<'a> {
    count: usize,
    solutions: &'a [[f64; 3]],
    degenerate: &'a [ortho3r_core::kinematics::ik::Degenerate],
    #[serde(skip_serializing_if = "Option::is_none")]
    outside_limits: Option<usize>,
}

/// Every inverse solution of the point `(x, y, z)` (with twists and r3: of
/// any 3R robot).
#[wasm_bindgen(unchecked_return_type = "IkSolutions")]
#[allow(clippy::too_many_arguments)]
pub fn ik(
    d3: f64,
    d4: f64,
    r2: f64,
    x: f64,
    y: f64,
    z: f64,
    alpha2: Option<f64>,
    alpha3: Option<f64>,
    r3: Option<f64>,
    limits: Option<js_sys::Array>,
) -> Result<JsValue, JsError> {
    let stops = limits::read(&limits.map_or(JsValue::UNDEFINED, JsValue::from))?;
    let r = robot::any(d3, d4, r2, alpha2, alpha3, r3)?;
    let s = ortho3r_core::general::ik::solve_robot(&r, [x, y, z]).map_err(err)?;
    let (s, outside) = match stops {
        Some(l) => {
            let (kept, n) = l.filter(&s);
            (kept, Some(n))
        }
        None => (s, None),
    };
    to_js(&IkOut {
        count: s.count(),
        solutions: &s.solutions,
        degenerate: &s.degenerate,
        outside_limits: outside,
    })
}

#[derive(Serialize)]
struct AnalysisOut {
    wt: &'static str,
    ws1: Vec<[f64; 2]>,
    ws2: Vec<[f64; 2]>,
    s1: Vec<Vec<[f64; 2]>>,
    s2: Vec<Vec<[f64; 2]>>,
    axis2_lines: Vec<f64>,
    cusps: Vec<[f64; 2]>,
    nodes: Vec<[f64; 2]>,
    aspects: usize,
    cavity: bool,
    axial_void: bool,
    generic: bool,
    four_solution_region: bool,
    regions: ortho3r_core::topology::RegionCounts,
    rho_max: f64,
}

/// The singular curves (section and joint space), cusps, nodes and the
/// summary of `(d3, d4, r2)`.
#[wasm_bindgen(unchecked_return_type = "AnalysisResult")]
pub fn analysis(d3: f64, d4: f64, r2: f64) -> Result<JsValue, JsError> {
    let m = man(d3, d4, r2)?;
    let a = Analysis::new(&m);
    let g = a.geometry();
    to_js(&AnalysisOut {
        wt: analytic(&m).wt.label(),
        ws1: a.curves[Branch::S1.index()].points.clone(),
        ws2: a.curves[Branch::S2.index()].points.clone(),
        s1: joint_polylines(&m, Branch::S1, 720),
        s2: joint_polylines(&m, Branch::S2, 720),
        axis2_lines: ortho3r_core::kinematics::axis2_lines(&m),
        cusps: g.cusp_points.clone(),
        nodes: g.node_points.clone(),
        aspects: g.aspects,
        cavity: g.cavity,
        axial_void: g.axial_void,
        generic: g.generic,
        four_solution_region: g.four_solution_region,
        regions: g.regions,
        rho_max: m.rho_max(),
    })
}

#[derive(Serialize)]
struct MapOut {
    index: String,
    w: usize,
    h: usize,
    d3: Vec<f64>,
    d4: Vec<f64>,
    values: Vec<f64>,
}

/// A `w × h` map of the (d3, d4) plane for `r2`: `index` is `wt`,
/// `kinv_mean`, `kinv_max` or `prop4`.
#[wasm_bindgen(unchecked_return_type = "MapResult")]
#[allow(clippy::too_many_arguments)]
pub fn map(
    index: &str,
    r2: f64,
    d3_min: f64,
    d3_max: f64,
    d4_min: f64,
    d4_max: f64,
    w: f64,
    h: f64,
) -> Result<JsValue, JsError> {
    let r2 = ortho3r_core::params::valid_r2(r2).map_err(err)?;
    let idx = PlaneIndex::from_name(index).map_err(err)?;
    let w = plane_size("the number of columns", w).map_err(err)?;
    let h = plane_size("the number of rows", h).map_err(err)?;
    let (d3, d4) = plane_cells((d3_min, d3_max), (d4_min, d4_max), w, h).map_err(err)?;
    let values: Vec<f64> = d4
        .iter()
        .flat_map(|&b| d3.iter().map(move |&a| (a, b)))
        .map(|(a, b)| idx.value(a, b, r2))
        .collect();
    to_js(&MapOut {
        index: index.to_string(),
        w,
        h,
        d3,
        d4,
        values,
    })
}

#[derive(Serialize)]
struct BranchOut {
    branch: usize,
    start_i: usize,
    end_i: usize,
    completes: bool,
    start: [f64; 3],
    end: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    singular_at: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    born_at: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    limit_at: Option<[f64; 3]>,
}

#[derive(Serialize)]
struct PathOut {
    closed: bool,
    waypoints: usize,
    branches: Vec<BranchOut>,
    permutation: Vec<Option<usize>>,
    verdict: String,
}

/// Every inverse branch along a path: `points` is a flat `[x, y, z, …]`
/// array of waypoints (closed when the last repeats the first); `limits`
/// (optional, three `[min, max]` pairs in degrees, `null` free): only
/// postures inside the stops start or appear, a branch that reaches one
/// ends there (`limit_at`), as `ortho3r path --limits`.
#[wasm_bindgen(js_name = trackPath, unchecked_return_type = "PathResult")]
pub fn track_path(
    d3: f64,
    d4: f64,
    r2: f64,
    points: &[f64],
    limits: Option<js_sys::Array>,
) -> Result<JsValue, JsError> {
    let m = man(d3, d4, r2)?;
    let stops = limits::read(&limits.map_or(JsValue::UNDEFINED, JsValue::from))?
        .unwrap_or(ortho3r_core::limits::Limits::NONE);
    if !points.len().is_multiple_of(3) {
        return Err(err("points must hold x, y, z triples"));
    }
    let pts: Vec<[f64; 3]> = points.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    let path = Path::polyline(pts).map_err(err)?;
    let a = Analysis::new(&m);
    let label = |t2, t3| a.aspect_map.label(t2, t3);
    let t = ortho3r_core::path::track_within(&m, label, &path, &stops);
    to_js(&PathOut {
        closed: t.closed,
        waypoints: t.waypoints,
        verdict: t.verdict(),
        permutation: t.permutation.clone(),
        branches: t
            .branches
            .iter()
            .map(|b| BranchOut {
                branch: b.branch,
                start_i: b.start_i,
                end_i: b.end_i,
                completes: b.completes,
                start: b.start,
                end: b.end,
                singular_at: b.singular_at,
                born_at: b.born_at,
                limit_at: b.limit_at,
            })
            .collect(),
    })
}
