//! A class map over any two robot parameters ([`ClassMap`]): each cell in
//! the colour of its class, the traced boundaries on top, the classes
//! present listed in a legend strip below.
//!
//! Colours: a class of the orthogonal family keeps its topology's colour
//! (the page's WT colours); any other class takes the next colour of a
//! qualitative palette, in the order of [`ClassMap::classes`] (most cells
//! first), so the same map always gets the same colours.

use crate::chart::{frame, FrameStyle};
use crate::legend::{draw_strip, strip_height};
use crate::palette::{self, rgb, Rgb};
use crate::raster::{lattice, paint, Background, Raster};
use crate::view::View;
use crate::{clip_polyline, pe, PlotResult};
use ortho3r_core::maps::classes::{CellClass, ClassMap};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The colours of classes outside the family (Okabe–Ito and Tol's
/// qualitative sets, light enough for black lines on top).
const OTHER: [Rgb; 10] = [
    (230, 159, 0),
    (86, 180, 233),
    (0, 158, 115),
    (240, 228, 66),
    (204, 121, 167),
    (213, 94, 0),
    (160, 120, 60),
    (221, 204, 119),
    (170, 68, 153),
    (153, 153, 51),
];

/// The colour of each class of `map`, in the order of its classes.
pub fn class_colours(map: &ClassMap) -> Vec<(CellClass, Rgb)> {
    let mut k = 0;
    map.classes()
        .into_iter()
        .map(|(c, _)| {
            let col = match c.wt {
                Some(t) => palette::topology(t),
                None => {
                    k += 1;
                    OTHER[(k - 1) % OTHER.len()]
                }
            };
            (c, col)
        })
        .collect()
}

/// The legend's entries: each class in words with its colour.
pub fn legend_entries(map: &ClassMap) -> Vec<(String, Rgb)> {
    class_colours(map)
        .into_iter()
        .map(|(c, col)| (c.describe(), col))
        .collect()
}

/// Draws `map` on `root` (the plot above, its legend strip below); returns
/// the transform of the plot area.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &ClassMap,
    style: FrameStyle,
    mut bg: Background,
) -> PlotResult<View> {
    root.fill(&WHITE).map_err(pe)?;
    let (w, h) = root.dim_in_pixel();
    let entries = legend_entries(map);
    let title = format!(
        "classes over {} × {} (the other parameters fixed)",
        map.spec.x.param.name(),
        map.spec.y.param.name()
    );
    let strip = strip_height(&title, &entries, w, style.font).min(h / 2);
    let (top, bottom) = root.split_vertically(h - strip);
    let (x, y) = (map.spec.x, map.spec.y);
    let (mut chart, view) = frame(
        &top,
        (x.min, x.max),
        (y.min, y.max),
        (x.param.label(), y.param.label()),
        style,
    )?;
    let colours = class_colours(map);
    let colour_of = |c: &CellClass| {
        colours
            .iter()
            .find(|(d, _)| d == c)
            .map_or(palette::INVALID, |e| e.1)
    };
    let (pw, ph) = lattice(&bg, &view);
    let raster = Raster::sample(pw, ph, (x.min, x.max), (y.min, y.max), |xs, ys| {
        let cell = |v: f64, a: &ortho3r_core::maps::classes::Axis| {
            (((v - a.min) / (a.max - a.min) * a.n as f64)
                .floor()
                .max(0.0) as usize)
                .min(a.n - 1)
        };
        let mut out = Vec::with_capacity(xs.len() * ys.len());
        for &yv in ys {
            let j = cell(yv, &y);
            out.extend(xs.iter().map(|&xv| colour_of(map.at(cell(xv, &x), j))));
        }
        out
    });
    paint(&mut bg, &mut chart, &view, &raster)?;
    for line in map.boundaries() {
        for piece in clip_polyline(&line, (x.min, x.max), (y.min, y.max)) {
            chart
                .draw_series(LineSeries::new(piece, rgb(palette::INK).stroke_width(2)))
                .map_err(pe)?;
        }
    }
    draw_strip(&bottom, &title, &entries, style.font)?;
    root.present().map_err(pe)?;
    Ok(view)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ortho3r_core::maps::classes::{Axis, MapSpec, RobotParams};
    use plotters::backend::BitMapBackend;

    #[test]
    fn every_class_has_its_own_colour_and_the_picture_shows_them() {
        let spec = MapSpec::new(
            Axis::parse("d3:0.5:4.5", 12).unwrap(),
            Axis::parse("d4:0.5:4.5", 10).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap();
        let map = ClassMap::compute(spec).unwrap();
        let cols = class_colours(&map);
        for (i, a) in cols.iter().enumerate() {
            for b in &cols[i + 1..] {
                assert_ne!(a.1, b.1, "{:?} and {:?} share a colour", a.0, b.0);
            }
        }
        crate::register_system_font().expect("a TrueType font for the tests");
        let (w, h) = (480u32, 420u32);
        let mut buf = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            draw(&root, &map, FrameStyle::PANEL, Background::Pixels).unwrap();
        }
        // each class's colour is on the picture
        for (c, col) in &cols {
            let found = buf.chunks_exact(3).any(|p| (p[0], p[1], p[2]) == *col);
            assert!(found, "{} not drawn", c.describe());
        }
    }
}
