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
use ortho3r_core::classify::Topology;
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

/// How many classes outside the family's counts get a colour of their own
/// (the commonest; the others share [`RARE`]).
pub const COLOURED: usize = OTHER.len();

/// The colour of each class of `map`, in the order of its classes (see
/// [`keep_colours`]).
pub fn class_colours(map: &ClassMap) -> Vec<(CellClass, Rgb)> {
    keep_colours(&[], map)
}

/// The topology whose counts a class has (cusps, nodes, most solutions,
/// cavity): a robot of the family, or any robot with a WT's counts, is
/// drawn in that WT's colour on every map.
pub fn topology_like(c: &CellClass) -> Option<Topology> {
    c.wt.or_else(|| {
        Topology::ALL.into_iter().find(|&t| {
            let w = CellClass::of_topology(t);
            (w.cusps, w.nodes, w.max_solutions, w.cavity)
                == (c.cusps, c.nodes, c.max_solutions, c.cavity)
        })
    })
}

/// The colours of `map`'s classes, keeping those of `kept` where it can (a
/// map being refined): a class with a topology's counts takes that WT's
/// colour; of the others, the [`COLOURED`] commonest (by cells) keep their
/// colour or take the first one of the palette not in use, and the rest are
/// [`RARE`] — never a common class in grey because rarer ones came first.
/// In the order of the map's classes.
pub fn keep_colours(kept: &[(CellClass, Rgb)], map: &ClassMap) -> Vec<(CellClass, Rgb)> {
    let classes = map.classes();
    let common: Vec<CellClass> = classes
        .iter()
        .map(|e| e.0)
        .filter(|c| topology_like(c).is_none())
        .take(COLOURED)
        .collect();
    let kept_of = |c: &CellClass| {
        kept.iter()
            .find(|e| e.0 == *c && e.1 != RARE)
            .map(|e| e.1)
            .filter(|_| common.contains(c))
    };
    let mut used: Vec<Rgb> = common.iter().filter_map(kept_of).collect();
    classes
        .into_iter()
        .map(|(c, _)| {
            let col = match (topology_like(&c), kept_of(&c)) {
                (Some(t), _) => palette::topology(t),
                (None, Some(col)) => col,
                (None, None) if common.contains(&c) => {
                    let col = OTHER
                        .iter()
                        .copied()
                        .find(|o| !used.contains(o))
                        .unwrap_or(RARE);
                    used.push(col);
                    col
                }
                (None, None) => RARE,
            };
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
    legend_rows(map, colours)
        .into_iter()
        .map(|(label, col, _)| (label, col))
        .collect()
}

/// [`legend_with`]'s entries with the class each stands for (`None` for
/// the rarer classes together).
pub fn legend_rows(
    map: &ClassMap,
    colours: &[(CellClass, Rgb)],
) -> Vec<(String, Rgb, Option<CellClass>)> {
    let counts = map.classes();
    let mut out = Vec::new();
    let (mut rare, mut cells) = (0, 0);
    for ((c, col), (_, n)) in colours.iter().copied().zip(counts) {
        if col == RARE && c.wt.is_none() {
            rare += 1;
            cells += n;
        } else {
            out.push((c.describe(), col, Some(c)));
        }
    }
    if rare > 0 {
        out.push((
            format!(
                "{rare} rarer class{} ({cells} cell{})",
                if rare == 1 { "" } else { "es" },
                if cells == 1 { "" } else { "s" }
            ),
            RARE,
            None,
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
    bg: Background,
) -> PlotResult<View> {
    draw_plot_over(root, map, colours, None, style, bg)
}

/// [`draw_plot_with`], or with an iso-value overlay (its values on the
/// map's axes) in place of the classes' colours, the class boundaries
/// still drawn over it.
pub fn draw_plot_over<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &ClassMap,
    colours: &[(CellClass, Rgb)],
    overlay: Option<&crate::param_map::Overlay>,
    style: FrameStyle,
    mut bg: Background,
) -> PlotResult<View> {
    root.fill(&WHITE).map_err(pe)?;
    let top = root;
    let (x, y) = (map.spec.x, map.spec.y);
    // the left label area holds the widest tick label and the axis title;
    // the margin half the widest bottom label (its ends are centred on the
    // plot's edges)
    let chars = |a: &ortho3r_core::maps::classes::Axis| {
        [a.min, a.max, 0.5 * (a.min + a.max)]
            .iter()
            .map(|v| format!("{v:.1}").chars().count())
            .max()
            .unwrap_or(3) as f64
    };
    let font = f64::from(style.font);
    let style = FrameStyle {
        y_label_area: style
            .y_label_area
            .max((0.62 * font * chars(&y) + 2.2 * font).ceil() as u32),
        margin: style.margin.max((0.34 * font * chars(&x)).ceil() as u32),
        ..style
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
    if let Some(o) = overlay {
        let win = crate::view::Window {
            d3: (x.min, x.max),
            d4: (y.min, y.max),
        };
        crate::param_map::paint_overlay(&mut chart, &mut bg, &view, o, win, None, style)?;
        return boundaries(&mut chart, map).map(|()| view);
    }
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
    boundaries(&mut chart, map)?;
    Ok(view)
}

/// The lines where the class changes.
fn boundaries<DB: DrawingBackend>(
    chart: &mut crate::chart::Chart<DB>,
    map: &ClassMap,
) -> PlotResult<()> {
    let (x, y) = (map.spec.x, map.spec.y);
    for line in map.boundaries() {
        for piece in clip_polyline(&line, (x.min, x.max), (y.min, y.max)) {
            chart
                .draw_series(LineSeries::new(piece, rgb(palette::INK).stroke_width(2)))
                .map_err(pe)?;
        }
    }
    Ok(())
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
        // those with a topology's counts take its colour, ten others theirs
        let like = map
            .cells
            .iter()
            .filter(|c| topology_like(c).is_some())
            .count();
        assert!(like >= 1, "4 cusps, 0 nodes is WT3's");
        let rare = 14 - like - COLOURED;
        assert_eq!(cols.iter().filter(|c| c.1 == RARE).count(), rare);
        let entries = legend_entries(&map);
        assert_eq!(entries.len(), like + COLOURED + 1);
        assert_eq!(
            entries.last().unwrap().0,
            format!("{rare} rarer classes ({rare} cells)")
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

    #[test]
    fn a_common_class_is_never_grey_and_a_wts_counts_keep_its_colour() {
        let spec = MapSpec::new(
            Axis::parse("d3:1:2", 40).unwrap(),
            Axis::parse("alpha3:80:100", 1).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap();
        let class = |k: usize| CellClass {
            cusps: k,
            nodes: 9,
            max_solutions: 4,
            cavity: false,
            cuspidal: k > 0,
            wt: None,
        };
        // twelve rare classes first (one cell each), then one big class
        let rare: Vec<CellClass> = (0..12).map(class).collect();
        let first = ClassMap {
            spec,
            cells: [rare.clone(), vec![class(12); 28]].concat(),
        };
        let kept = class_colours(&first);
        let later = ClassMap {
            spec,
            cells: [vec![class(20); 28], rare].concat(),
        };
        let now = keep_colours(&kept, &later);
        let big = now.iter().find(|e| e.0 == class(20)).unwrap().1;
        assert_ne!(big, RARE, "the commonest class has a colour");
        // a general robot with WT3's counts is drawn in WT3's colour
        let wt3 = CellClass {
            wt: None,
            ..CellClass::of_topology(Topology::WT3)
        };
        let m = ClassMap {
            spec,
            cells: vec![wt3; 40],
        };
        assert_eq!(class_colours(&m)[0].1, palette::topology(Topology::WT3));
    }
}
