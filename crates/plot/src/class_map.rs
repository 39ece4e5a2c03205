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

/// The colour of the classes beyond the palette's (the rarest, drawn
/// alike; the legend lumps them together).
pub const RARE: Rgb = (190, 190, 190);

/// The colour of each class of `map`, in the order of its classes: a
/// topology's own, or the next of the palette; once the palette is used
/// up, [`RARE`] (never one colour for two listed classes).
pub fn class_colours(map: &ClassMap) -> Vec<(CellClass, Rgb)> {
    keep_colours(&[], map)
}

/// The colours of `map`'s classes keeping those of `kept` (a map being
/// refined keeps its colours): a class not kept takes its topology's
/// colour, or the next colour of the palette not used yet (by cell count),
/// or [`RARE`]; in the order of the map's classes.
pub fn keep_colours(kept: &[(CellClass, Rgb)], map: &ClassMap) -> Vec<(CellClass, Rgb)> {
    let mut used: Vec<Rgb> = kept.iter().map(|e| e.1).collect();
    map.classes()
        .into_iter()
        .map(|(c, _)| {
            if let Some(e) = kept.iter().find(|e| e.0 == c) {
                return *e;
            }
            let col = match c.wt {
                Some(t) => palette::topology(t),
                None => OTHER
                    .iter()
                    .copied()
                    .find(|o| !used.contains(o))
                    .unwrap_or(RARE),
            };
            used.push(col);
            (c, col)
        })
        .collect()
}

/// The legend's entries: each class in words with its colour, the rare
/// ones (beyond the palette) in one entry with their number of cells.
pub fn legend_entries(map: &ClassMap) -> Vec<(String, Rgb)> {
    legend_with(map, &class_colours(map))
}

/// [`legend_entries`] with the colours `colours` (those of
/// [`keep_colours`] for this map, in the order of its classes).
pub fn legend_with(map: &ClassMap, colours: &[(CellClass, Rgb)]) -> Vec<(String, Rgb)> {
    let counts = map.classes();
    let mut out = Vec::new();
    let (mut rare, mut cells) = (0, 0);
    for ((c, col), (_, n)) in colours.iter().copied().zip(counts) {
        if col == RARE && c.wt.is_none() {
            rare += 1;
            cells += n;
        } else {
            out.push((c.describe(), col));
        }
    }
    if rare > 0 {
        out.push((
            format!(
                "{rare} rarer class{} ({cells} cell{}: hover to read)",
                if rare == 1 { "" } else { "es" },
                if cells == 1 { "" } else { "s" }
            ),
            RARE,
        ));
    }
    out
}

/// The legend's title.
pub fn title(map: &ClassMap) -> String {
    format!(
        "classes over {} × {} (the other parameters fixed)",
        map.spec.x.param.name(),
        map.spec.y.param.name()
    )
}

/// Draws `map` on `root` (the plot above, its legend strip below); returns
/// the transform of the plot area.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &ClassMap,
    style: FrameStyle,
    bg: Background,
) -> PlotResult<View> {
    root.fill(&WHITE).map_err(pe)?;
    let (w, h) = root.dim_in_pixel();
    let entries = legend_entries(map);
    let title = title(map);
    let strip = strip_height(&title, &entries, w, style.font).min(h / 2);
    let (top, bottom) = root.split_vertically(h - strip);
    let view = draw_plot(&top, map, style, bg)?;
    draw_strip(&bottom, &title, &entries, style.font)?;
    root.present().map_err(pe)?;
    Ok(view)
}

/// Draws the plot of `map` on `root` (no legend, no `present`: the page
/// lists the classes beside it); returns the transform of the plot area.
pub fn draw_plot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &ClassMap,
    style: FrameStyle,
    bg: Background,
) -> PlotResult<View> {
    draw_plot_with(root, map, &class_colours(map), style, bg)
}

/// [`draw_plot`] in the colours `colours` (see [`keep_colours`]).
pub fn draw_plot_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &ClassMap,
    colours: &[(CellClass, Rgb)],
    style: FrameStyle,
    mut bg: Background,
) -> PlotResult<View> {
    root.fill(&WHITE).map_err(pe)?;
    let top = root;
    let (x, y) = (map.spec.x, map.spec.y);
    // tick labels of three digits or a sign (degrees) need a wider margin
    let style = if y.min < 0.0 || y.max >= 100.0 {
        FrameStyle {
            y_label_area: style.y_label_area + style.font,
            ..style
        }
    } else {
        style
    };
    let (mut chart, view) = frame(
        top,
        (x.min, x.max),
        (y.min, y.max),
        (x.param.label(), y.param.label()),
        style,
    )?;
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
                assert!(
                    a.1 != b.1 || a.1 == RARE,
                    "{:?} and {:?} share a colour",
                    a.0,
                    b.0
                );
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

    #[test]
    fn classes_beyond_the_palette_share_one_grey_and_one_legend_entry() {
        let spec = MapSpec::new(
            Axis::parse("d3:1:2", 14).unwrap(),
            Axis::parse("alpha3:80:100", 1).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap();
        // 14 made-up classes, one cell each
        let cells = (0..14)
            .map(|k| CellClass {
                cusps: k,
                nodes: 0,
                max_solutions: 4,
                cavity: false,
                cuspidal: k > 0,
                wt: None,
            })
            .collect();
        let map = ClassMap { spec, cells };
        let cols = class_colours(&map);
        assert_eq!(cols.iter().filter(|c| c.1 == RARE).count(), 4);
        let entries = legend_entries(&map);
        assert_eq!(entries.len(), OTHER.len() + 1);
        assert_eq!(
            entries.last().unwrap().0,
            "4 rarer classes (4 cells: hover to read)"
        );
        let distinct: std::collections::HashSet<_> = entries.iter().map(|e| e.1).collect();
        assert_eq!(distinct.len(), entries.len(), "one colour per entry");
    }

    #[test]
    fn a_refined_map_keeps_its_classes_colours() {
        let spec = MapSpec::new(
            Axis::parse("d3:1:2", 4).unwrap(),
            Axis::parse("alpha3:80:100", 1).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap();
        let class = |k: usize| CellClass {
            cusps: k,
            nodes: 0,
            max_solutions: 4,
            cavity: false,
            cuspidal: k > 0,
            wt: None,
        };
        let first = ClassMap {
            spec,
            cells: vec![class(1), class(1), class(1), class(2)],
        };
        let kept = class_colours(&first);
        // the second class grows past the first: its colour stays, and a
        // new class takes a colour neither has
        let later = ClassMap {
            spec,
            cells: vec![class(1), class(2), class(2), class(3)],
        };
        let now = keep_colours(&kept, &later);
        for (c, col) in &kept {
            assert_eq!(now.iter().find(|e| e.0 == *c).unwrap().1, *col);
        }
        let new = now.iter().find(|e| e.0 == class(3)).unwrap().1;
        assert!(kept.iter().all(|e| e.1 != new));
        assert_ne!(
            class_colours(&later),
            now,
            "by count alone the colours swap"
        );
    }
}
