//! The frame every panel shares: margins, axis label areas, axis
//! descriptions, no grid.

use crate::view::View;
use crate::{pe, PlotResult};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The chart type every panel uses.
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Sizes of a frame, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameStyle {
    /// Margin around the chart.
    pub margin: u32,
    /// Height of the bottom label area.
    pub x_label_area: u32,
    /// Width of the left label area.
    pub y_label_area: u32,
    /// Font size of the tick labels and axis descriptions.
    pub font: u32,
}

impl FrameStyle {
    /// The page's panels.
    pub const PANEL: FrameStyle = FrameStyle {
        margin: 10,
        x_label_area: 36,
        y_label_area: 44,
        font: 13,
    };

    /// The same scaled by `k` (device pixel ratio, projector legibility).
    pub fn scaled(self, k: f64) -> FrameStyle {
        let s = |v: u32| ((v as f64) * k).round().max(1.0) as u32;
        FrameStyle {
            margin: s(self.margin),
            x_label_area: s(self.x_label_area),
            y_label_area: s(self.y_label_area),
            font: s(self.font),
        }
    }
}

/// Builds the frame on `root` for the value ranges `x`, `y`; returns the
/// chart and the pixel ↔ value transform of its plot area.
pub fn frame<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    x: (f64, f64),
    y: (f64, f64),
    desc: (&str, &str),
    style: FrameStyle,
) -> PlotResult<(Chart<'a, DB>, View)> {
    let mut chart = ChartBuilder::on(root)
        .margin(style.margin)
        .x_label_area_size(style.x_label_area)
        .y_label_area_size(style.y_label_area)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(pe)?;
    // as many tick labels as fit: one per ~3.5 em of width (a narrow panel
    // gets fewer, never overlapping)
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    let em = style.font.max(1) as f64;
    let x_labels = ((pw as f64 / (3.5 * em)) as usize).clamp(2, 11);
    let y_labels = ((ph as f64 / (2.2 * em)) as usize).clamp(2, 11);
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_desc(desc.0)
        .y_desc(desc.1)
        .label_style(("sans-serif", style.font))
        .draw()
        .map_err(pe)?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let view = View {
        x,
        y,
        px: (xr.start, xr.end),
        py: (yr.start, yr.end),
    };
    Ok((chart, view))
}
