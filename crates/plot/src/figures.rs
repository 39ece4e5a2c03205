//! The paper's figures, composed from the panels.
//!
//! | figure | content |
//! |---|---|
//! | fig2 | joint-space branches S1, S2 and the workspace section of one manipulator |
//! | fig3 | the cusp surfaces C1–C4 and the five domains (0, 4, 2, 4, 0 cusps) |
//! | fig4 | the seven curves and the nine topologies `WTi(cusps, nodes)` |
//! | fig6 | iso-values of mean K⁻¹ over (d3, d4) with the classification curves |
//! | fig7 | iso-values of max K⁻¹ |
//! | fig8 | iso-values of the 4-solution area ratio (prop4) |

use crate::chart::FrameStyle;
use crate::joint_space::{self, JointScene};
use crate::palette;
use crate::param_map::{self, CellLabels, MapScene, Overlay};
use crate::raster::Background;
use crate::section::{self, SectionScene};
use crate::view::Window;
use crate::{pe, PlotResult};
use ortho3r_core::maps::{Grid, MapIndex};
use ortho3r_core::topology::Analysis;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A figure of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Figure {
    /// Joint space and section of one manipulator.
    Fig2,
    /// The five cusp domains.
    Fig3,
    /// The nine topologies.
    Fig4,
    /// Iso-values of mean K⁻¹.
    Fig6,
    /// Iso-values of max K⁻¹.
    Fig7,
    /// Iso-values of the 4-solution area ratio.
    Fig8,
}

impl Figure {
    /// All figures.
    pub const ALL: [Figure; 6] = [
        Figure::Fig2,
        Figure::Fig3,
        Figure::Fig4,
        Figure::Fig6,
        Figure::Fig7,
        Figure::Fig8,
    ];

    /// `fig2` … `fig8`.
    pub fn name(self) -> &'static str {
        match self {
            Figure::Fig2 => "fig2",
            Figure::Fig3 => "fig3",
            Figure::Fig4 => "fig4",
            Figure::Fig6 => "fig6",
            Figure::Fig7 => "fig7",
            Figure::Fig8 => "fig8",
        }
    }

    /// The index mapped by an iso-value figure.
    pub fn map_index(self) -> Option<MapIndex> {
        match self {
            Figure::Fig6 => Some(MapIndex::KinvMean),
            Figure::Fig7 => Some(MapIndex::KinvMax),
            Figure::Fig8 => Some(MapIndex::Prop4),
            _ => None,
        }
    }
}

/// The parameter-plane window of the figures (the paper's).
pub const WINDOW: Window = Window::DEFAULT;

/// Frame sizes of the figures (a little larger than the page's).
pub const STYLE: FrameStyle = FrameStyle {
    margin: 14,
    x_label_area: 40,
    y_label_area: 48,
    font: 14,
};

/// Writes `title` in a strip at the top of `root`; returns the rest.
fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> PlotResult<DrawingArea<DB, Shift>> {
    let (top, rest) = root.split_vertically(34);
    let (w, _) = top.dim_in_pixel();
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, 18),
        ("sans-serif", 19)
            .into_font()
            .color(&BLACK)
            .pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Center,
            )),
    ))
    .map_err(pe)?;
    Ok(rest)
}

/// Figure 2: the joint space (left) and the section (right) of one
/// manipulator, with legends.
pub fn fig2<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    analysis: &Analysis,
    bg: fn() -> Background<'static>,
) -> PlotResult<()> {
    let man = &analysis.manipulator;
    let (left, right) = root.split_horizontally(root.dim_in_pixel().0 / 2);
    let left = titled(
        &left,
        &format!("joint space ({}, {}, {})", man.d3(), man.d4(), man.r2()),
    )?;
    let right = titled(&right, "workspace section (ρ, z)")?;
    let scene = JointScene {
        legend: true,
        style: STYLE,
        ..JointScene::of(analysis)
    };
    joint_space::draw(&left, &scene, bg())?;
    let scene = SectionScene {
        style: STYLE,
        ..SectionScene::of(analysis)
    };
    section::draw(&right, &scene, bg())?;
    Ok(())
}

/// Figure 2 for any 3R robot: its joint space and section as the general
/// analysis finds them ([`crate::robot`]), its parameters and findings in
/// the title.
pub fn fig2_robot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &crate::robot::RobotScene,
    bg: fn() -> Background<'static>,
) -> PlotResult<()> {
    let area = titled(root, &crate::robot::caption(scene))?;
    let (left, right) = area.split_horizontally(area.dim_in_pixel().0 / 2);
    let none = crate::robot::RobotMarks::default();
    crate::robot::joint_space(&left, scene, STYLE, none, bg())?;
    crate::robot::section(&right, scene, STYLE, none, bg())?;
    Ok(())
}

/// Figures 3 and 4: the classification curves of the plane for `r2`, with
/// the domain (fig3) or topology (fig4) labels.
pub fn plane<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r2: f64,
    topologies: bool,
) -> PlotResult<()> {
    let title = if topologies {
        format!("the nine workspace topologies, r2 = {r2}")
    } else {
        format!("cusp surfaces and the five domains, r2 = {r2}")
    };
    let area = titled(root, &title)?;
    let scene = MapScene {
        fill: false,
        node_surfaces: topologies,
        labels: if topologies {
            CellLabels::Topologies
        } else {
            CellLabels::Domains
        },
        style: STYLE,
        ..MapScene::page(r2, WINDOW, None)
    };
    param_map::draw(&area, &scene, Background::Cells(2))?;
    Ok(())
}

/// Figures 6–8: the iso-values of `index` (computed on `grid`) with the
/// classification curves and a colour bar.
pub fn iso<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r2: f64,
    index: MapIndex,
    grid: &Grid,
    values: &[f64],
    bg: Background,
) -> PlotResult<()> {
    let vmax = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let area = titled(root, &format!("iso-values of {}, r2 = {r2}", index.label()))?;
    let (main, bar) = area.split_horizontally(area.dim_in_pixel().0 * 88 / 100);
    let scene = MapScene {
        overlay: Some(Overlay {
            grid,
            values,
            range: (0.0, vmax),
        }),
        style: STYLE,
        ..MapScene::page(r2, WINDOW, None)
    };
    param_map::draw(&main, &scene, bg)?;
    colour_bar(&bar, (0.0, vmax))
}

/// A vertical colour bar of the scale over `range`.
pub fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    range: (f64, f64),
) -> PlotResult<()> {
    let mut b = ChartBuilder::on(area)
        .margin_top(50)
        .margin_bottom(50)
        .y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, range.0..range.1)
        .map_err(pe)?;
    b.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .draw()
        .map_err(pe)?;
    let span = range.1 - range.0;
    b.draw_series((0..100).map(|k| {
        let v0 = range.0 + span * k as f64 / 100.0;
        let v1 = range.0 + span * (k + 1) as f64 / 100.0;
        Rectangle::new(
            [(0.0, v0), (1.0, v1)],
            palette::rgb(palette::scale(k as f64 / 100.0)).filled(),
        )
    }))
    .map_err(pe)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ortho3r_core::Manipulator;

    fn svg(w: u32, h: u32, f: impl FnOnce(&DrawingArea<SVGBackend, Shift>)) -> String {
        #[cfg(feature = "ttf")]
        crate::register_system_font().expect("a TrueType font for the tests");
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            f(&root);
            root.present().unwrap();
        }
        out
    }

    #[test]
    fn every_figure_draws_its_parts() {
        let a = Analysis::new(&Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let s = svg(900, 700, |r| fig2(r, &a, || Background::Cells(60)).unwrap());
        assert!(
            s.contains("joint space (2, 1.5, 1)") && s.contains("S1") && s.contains("<polyline")
        );
        let s = svg(900, 700, |r| plane(r, 1.0, true).unwrap());
        for wt in ["WT1(0,0)", "WT3(4,0)", "WT7(4,4)", "WT9(0,2)", "E3", "C1"] {
            assert!(s.contains(wt), "{wt}");
        }
        let s = svg(900, 700, |r| plane(r, 1.0, false).unwrap());
        assert!(s.contains("domain 2 (4 cusps)") && !s.contains("E3"));
        let g = Grid::new((0.05, 5.0), (0.05, 5.0), 8, 8).unwrap();
        let v: Vec<f64> = (0..64).map(|k| k as f64 / 64.0).collect();
        let s = svg(900, 700, |r| {
            iso(r, 1.0, MapIndex::KinvMean, &g, &v, Background::Cells(40)).unwrap()
        });
        assert!(s.contains("iso-values of mean K⁻¹") && s.matches("<rect").count() > 100);
        assert_eq!(Figure::ALL.map(|f| f.name()).len(), 6);
    }
}
