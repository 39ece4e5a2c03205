//! The parameter map's axes as the page and the URL hold them: two of
//! d3, d4, r2, r3, α2, α3 (degrees for the twists), each with its range,
//! `mx=NAME:MIN:MAX&my=NAME:MIN:MAX` in the hash (absent: d3 × d4 over
//! [0, 5]², the family's map).

use ortho3r_core::maps::classes::{Axis, MapSpec, Param, RobotParams};
use serde::{Deserialize, Serialize};

/// Cells of the map (the panel's aspect, as the family's overlays).
pub const COLUMNS: usize = 200;
/// Rows.
pub const ROWS: usize = 162;

/// One axis as chosen: a parameter and its range (degrees for α).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisRange {
    /// The parameter.
    pub param: Param,
    /// Low edge.
    pub min: f64,
    /// High edge.
    pub max: f64,
}

impl AxisRange {
    /// `NAME:MIN:MAX` (the hash's form; the core checks it).
    pub fn parse(spec: &str) -> Result<AxisRange, String> {
        let spec = spec.replace("%3A", ":").replace("%3a", ":");
        let a = Axis::parse(&spec, 1).map_err(|e| e.to_string())?;
        let twist = matches!(a.param, Param::Alpha2 | Param::Alpha3);
        if twist && (a.min < -360.0 || a.max > 360.0) {
            return Err(format!(
                "the page maps {} within −360° to 360°",
                a.param.symbol()
            ));
        }
        Ok(AxisRange {
            param: a.param,
            min: a.min,
            max: a.max,
        })
    }

    /// `NAME:MIN:MAX`.
    pub fn format(&self) -> String {
        format!(
            "{}:{}:{}",
            self.param.name(),
            trim(self.min),
            trim(self.max)
        )
    }

    pub(crate) fn axis(&self, n: usize) -> Result<Axis, String> {
        Axis::new(self.param, self.min, self.max, n).map_err(|e| e.to_string())
    }
}

/// The range an axis takes when its parameter is chosen, for a robot whose
/// value of it is `v`: the family map's [0, 5] for d3 and d4, [0, 3] for
/// r2, [−1, 1] for r3, and the side of 0° that holds `v` for the twists
/// (1° to 179°: an axis across 0° would hold robots outside the domain).
pub fn default_range(p: Param, v: f64) -> (f64, f64) {
    match p {
        Param::D3 | Param::D4 => (0.0, 5.0),
        Param::R2 => (0.0, 3.0),
        Param::R3 => (-1.0, 1.0),
        Param::Alpha2 | Param::Alpha3 if v < 0.0 => (-179.0, -1.0),
        Param::Alpha2 | Param::Alpha3 => (1.0, 179.0),
    }
}

/// The shortest form that reads back to the same number (the page's own
/// hash coming back must not look like other axes).
fn trim(v: f64) -> String {
    format!("{}", v + 0.0)
}

/// The two axes of the map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MapAxes {
    /// Horizontal.
    pub x: AxisRange,
    /// Vertical.
    pub y: AxisRange,
}

impl MapAxes {
    /// d3 × d4 over the family map's default window, `[0, 5]²`.
    pub const DEFAULT: MapAxes = MapAxes {
        x: AxisRange {
            param: Param::D3,
            min: 0.0,
            max: 5.0,
        },
        y: AxisRange {
            param: Param::D4,
            min: 0.0,
            max: 5.0,
        },
    };

    /// The axes as typed (`mx`, `my` of the hash; two different
    /// parameters).
    pub fn parse(mx: &str, my: &str) -> Result<MapAxes, String> {
        let (x, y) = (AxisRange::parse(mx)?, AxisRange::parse(my)?);
        if x.param == y.param {
            return Err(format!(
                "the map's two axes are both {}: choose two different parameters",
                x.param.name()
            ));
        }
        Ok(MapAxes { x, y })
    }

    /// The axes of a hash: `None` without `mx`/`my` (both are needed),
    /// `Some(Err)` when they do not make a map.
    pub fn from_hash(h: &str) -> Option<Result<MapAxes, String>> {
        let (mut mx, mut my) = (None, None);
        for part in h.trim_start_matches('#').split('&') {
            match part.split_once('=') {
                Some(("mx", v)) => mx = Some(v),
                Some(("my", v)) => my = Some(v),
                _ => {}
            }
        }
        match (mx, my) {
            (None, None) => None,
            (Some(x), Some(y)) => Some(MapAxes::parse(x, y)),
            _ => Some(Err("a map needs both axes, mx and my".into())),
        }
    }

    /// `&mx=…&my=…`, or nothing for the default axes.
    pub fn hash_part(&self) -> String {
        if *self == MapAxes::DEFAULT {
            return String::new();
        }
        format!("&mx={}&my={}", self.x.format(), self.y.format())
    }

    /// Why these axes make no map with the other parameters of `fixed`:
    /// the axis at fault (`mx`, `my`) and a sentence, when one of them holds
    /// robots outside the domain on its own (else the map's own error).
    pub fn fault(&self, fixed: RobotParams) -> Option<(&'static str, String)> {
        let e = self.spec(fixed).err()?;
        for (field, which, a, other) in [
            ("mx", "horizontal", self.x, self.y),
            ("my", "vertical", self.y, self.x),
        ] {
            let here = fixed.get(other.param);
            let (Ok(pin), Ok(axis)) = (
                Axis::new(other.param, here - 1e-9, here + 1e-9, 1),
                a.axis(COLUMNS),
            ) else {
                continue;
            };
            if let Err(why) = MapSpec::new(axis, pin, fixed) {
                return Some((
                    field,
                    format!(
                        "the {which} axis, {} from {} to {}, holds robots outside the domain ({why})",
                        a.param.symbol(),
                        trim(a.min),
                        trim(a.max)
                    ),
                ));
            }
        }
        Some(("mx", e))
    }

    /// The map of these axes with the other parameters of `fixed`, at
    /// [`COLUMNS`] × [`ROWS`] cells.
    pub fn spec(&self, fixed: RobotParams) -> Result<MapSpec, String> {
        MapSpec::new(self.x.axis(COLUMNS)?, self.y.axis(ROWS)?, fixed).map_err(|e| e.to_string())
    }
}
/// The axes of a map over any two parameters and the parameters not
/// mapped: what an overlay's job needs to know the robot of a pixel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MapOver {
    /// The horizontal axis's parameter.
    pub x: Param,
    /// The vertical axis's parameter.
    pub y: Param,
    /// The others.
    pub fixed: RobotParams,
}

impl MapOver {
    /// The parameters of the point `(x, y)`.
    pub fn params(&self, x: f64, y: f64) -> RobotParams {
        self.fixed.with(self.x, x).with(self.y, y)
    }
}
