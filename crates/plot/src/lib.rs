//! # ortho3r-plot
//!
//! Every panel of the page and every figure of the command line, each drawn
//! by one function generic over plotters' [`DrawingBackend`]: the page
//! draws them on `<canvas>` (plotters-canvas) and exports them as SVG, the
//! command line writes SVG and PNG — the same pictures from the same code.
//!
//! * [`palette`] is the single source of every colour (the page's legends
//!   are generated from it);
//! * [`view`] holds the pixel ↔ value transform of a plot area (what a click
//!   means) and the visible window of the parameter plane;
//! * [`raster`] the raster backgrounds (topology cells, solution counts,
//!   aspects, colour maps) and the three ways they reach a backend;
//! * one module per panel: [`param_map`], [`section`], [`joint_space`], [`front`],
//!   [`arm`]; the paper's figures in [`figures`], composed from them.
//!
//! Numbers come from `ortho3r-core`; this crate only draws. Degrees appear
//! in axis labels only.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod arm;
pub mod chart;
pub mod class_map;
pub mod class_sketch;
pub mod figures;
pub mod front;
pub mod iso;
pub mod joint_space;
pub mod labels;
pub mod legend;
pub mod limits;
pub mod palette;
pub mod param_map;
pub mod path_lab;
pub mod raster;
pub mod robot;
pub mod section;
pub mod view;

pub use plotters::prelude::DrawingBackend;

/// Registers a TrueType font for the text of bitmap output (plotters'
/// `ab_glyph` backend needs one): `ORTHO3R_FONT`, or the first of the usual
/// Debian paths (`fonts-dejavu-core` comes with chromium).
#[cfg(feature = "ttf")]
pub fn register_system_font() -> Result<(), String> {
    use std::sync::OnceLock;
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let mut candidates: Vec<String> = std::env::var("ORTHO3R_FONT").into_iter().collect();
        candidates.extend(
            [
                "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
                "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        for c in candidates {
            if let Ok(bytes) = std::fs::read(&c) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font(
                    "sans-serif",
                    plotters::style::FontStyle::Normal,
                    bytes,
                )
                .is_ok()
                {
                    return Ok(());
                }
            }
        }
        Err("no TrueType font found (install fonts-dejavu-core or set ORTHO3R_FONT)".into())
    })
    .clone()
}

/// A drawing failure (the backend's message).
#[derive(Debug, Clone, PartialEq)]
pub struct PlotError(pub String);

impl std::fmt::Display for PlotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "drawing failed: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

/// Result of the drawing functions.
pub type PlotResult<T> = Result<T, PlotError>;

/// Wraps any backend error.
pub(crate) fn pe<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError(e.to_string())
}

/// Splits a polyline into the runs of points inside `[x0, x1] × [y0, y1]`.
pub fn clip_polyline(pts: &[[f64; 2]], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &[f64; 2]| p[0] >= x.0 && p[0] <= x.1 && p[1] >= y.0 && p[1] <= y.1;
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for p in pts {
        if inside(p) {
            cur.push((p[0], p[1]));
        } else if !cur.is_empty() {
            if cur.len() > 1 {
                out.push(std::mem::take(&mut cur));
            }
            cur.clear();
        }
    }
    if cur.len() > 1 {
        out.push(cur);
    }
    out
}

#[cfg(test)]
pub(crate) mod testing {
    //! Drawing into an RGB buffer, to read pixels back.
    use plotters::prelude::*;

    /// Draws with `f` into a `w × h` bitmap and returns the RGB bytes.
    pub fn bitmap(
        w: u32,
        h: u32,
        f: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>),
    ) -> Vec<u8> {
        crate::register_system_font().expect("a TrueType font for the tests");
        let mut buf = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            f(&root);
            root.present().unwrap();
        }
        buf
    }

    /// The RGB of pixel `(x, y)`.
    pub fn pixel(buf: &[u8], w: u32, x: f64, y: f64) -> (u8, u8, u8) {
        let k = 3 * (y.round() as usize * w as usize + x.round() as usize);
        (buf[k], buf[k + 1], buf[k + 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_runs() {
        let pts = [[0.0, 0.0], [1.0, 1.0], [5.0, 5.0], [1.0, 2.0], [2.0, 2.0]];
        let r = clip_polyline(&pts, (0.0, 3.0), (0.0, 3.0));
        assert_eq!(r.len(), 2);
        assert_eq!(r[0], vec![(0.0, 0.0), (1.0, 1.0)]);
    }
}
