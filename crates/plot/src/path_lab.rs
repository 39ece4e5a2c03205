//! The path lab drawn: a tracked path's branches as joint-space curves
//! (coloured by starting posture), its singular events as section marks,
//! and the two-panel figure of `ortho3r path --plot`.

use crate::chart::FrameStyle;
use crate::joint_space::{self, BranchCurve, JointScene};
use crate::palette;
use crate::raster::Background;
use crate::section::{self, PathMarks, SectionScene};
use crate::{pe, PlotResult};
use ortho3r_core::path::{Event, Path, Tracking};
use ortho3r_core::topology::Analysis;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The colour of a branch: its starting posture's (in `ortho3r ik` order),
/// or the path ink for a branch born on the way.
pub fn branch_color(t: &Tracking, branch: usize) -> palette::Rgb {
    match t.branches.get(branch) {
        Some(b) if b.start_i == 0 => palette::posture(branch),
        _ => palette::PATH,
    }
}

/// Every branch as a joint-space curve; `chosen` is drawn thicker.
pub fn branch_curves(t: &Tracking, chosen: Option<usize>) -> Vec<BranchCurve> {
    t.branches
        .iter()
        .map(|b| BranchCurve {
            curve: b.trace.iter().map(|q| [q[1], q[2]]).collect(),
            color: branch_color(t, b.branch),
            chosen: chosen == Some(b.branch),
            born: b.samples.first().map(|s| s.event) == Some(Event::Appear),
            ends: b.singular_at.is_some(),
        })
        .collect()
}

/// The section points `[ρ, z]` where branches end and where they are born.
pub fn event_points(t: &Tracking) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let rz = |p: [f64; 3]| [p[0].hypot(p[1]), p[2]];
    let ends = t
        .branches
        .iter()
        .filter_map(|b| b.singular_at.map(rz))
        .collect();
    let births = t
        .branches
        .iter()
        .filter_map(|b| b.born_at.map(rz))
        .collect();
    (ends, births)
}

/// The `[ρ, z]` where branches end at a joint stop (the event `limit`).
pub fn limit_points(t: &Tracking) -> Vec<[f64; 2]> {
    t.branches
        .iter()
        .filter_map(|b| b.limit_at)
        .map(|q| [q[0].hypot(q[1]), q[2]])
        .collect()
}

/// The waypoints `[ρ, z]` of a path.
pub fn section_line(p: &Path) -> Vec<[f64; 2]> {
    p.points()
        .iter()
        .map(|q| [q[0].hypot(q[1]), q[2]])
        .collect()
}

/// The figure: the section with the path and its events (left), the
/// branches in joint space (right), the verdict below.
pub fn figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    analysis: &Analysis,
    path: &Path,
    t: &Tracking,
    bg: fn() -> Background<'static>,
) -> PlotResult<()> {
    let style = FrameStyle {
        margin: 14,
        x_label_area: 40,
        y_label_area: 48,
        font: 14,
    };
    let (w, h) = root.dim_in_pixel();
    let (main, foot) = root.split_vertically(h.saturating_sub(56));
    let (left, right) = main.split_horizontally(w / 2);
    let line = section_line(path);
    let (ends, births) = event_points(t);
    // the window: the path's bounding box, three times as large, with the
    // aspect of the full section
    let (bx, by) = line.iter().fold(
        (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        ),
        |(x, y), p| {
            (
                (x.0.min(p[0]), x.1.max(p[0])),
                (y.0.min(p[1]), y.1.max(p[1])),
            )
        },
    );
    let (fx, _) = section::ranges(analysis);
    let half = (bx.1 - bx.0)
        .max(0.5 * (by.1 - by.0))
        .max(0.05 * (fx.1 - fx.0))
        * 1.5;
    let c = (0.5 * (bx.0 + bx.1), 0.5 * (by.0 + by.1));
    // the plot area's aspect (panel minus label areas), so circles stay round
    let aspect = (w as f64 / 2.0 - 76.0) / (h as f64 - 56.0 - 68.0).max(1.0);
    let window = if half < 0.5 * (fx.1 - fx.0) {
        let wx = 2.0 * half * aspect;
        let x0 = (c.0 - 0.5 * wx).max(0.0);
        Some(((x0, x0 + wx), (c.1 - half, c.1 + half)))
    } else {
        None
    };
    let scene = SectionScene {
        window,
        path: PathMarks {
            line: &line,
            vertices: &line[..1],
            ends: &ends,
            births: &births,
        },
        style,
        ..SectionScene::of(analysis)
    };
    section::draw(&left, &scene, bg())?;
    let curves = branch_curves(t, None);
    let scene = JointScene {
        branches: &curves,
        style,
        ..JointScene::of(analysis)
    };
    joint_space::draw(&right, &scene, bg())?;
    // the verdict, broken at its clauses into lines of at most ~130 chars
    let mut lines: Vec<String> = vec![String::new()];
    for clause in t.verdict().split("; ") {
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() && last.len() + clause.len() > 130 {
            lines.push(clause.to_string());
        } else {
            if !last.is_empty() {
                last.push_str("; ");
            }
            last.push_str(clause);
        }
    }
    for (k, l) in lines.iter().take(3).enumerate() {
        foot.draw(&Text::new(
            l.clone(),
            (10, 8 + 18 * k as i32),
            ("sans-serif", 14).into_font().color(&BLACK),
        ))
        .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{bitmap, pixel};
    use ortho3r_core::Manipulator;

    #[test]
    fn branches_are_drawn_in_their_posture_colours_where_they_run() {
        let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
        let a = Analysis::new(&man);
        let c = a.cusps[1].point;
        let path = Path::circle(c[0] + 0.04, c[1] + 0.015, 0.1, 200).unwrap();
        let t = ortho3r_core::path::track(&man, &a.aspect_map, &path);
        let curves = branch_curves(&t, Some(0));
        assert_eq!(curves.len(), t.branches.len());
        assert_eq!(curves[1].color, palette::posture(1));
        assert!(curves.iter().any(|c| c.born) && curves.iter().any(|c| c.ends));
        let (w, h) = (460, 520);
        let mut view = None;
        let scene = JointScene {
            branches: &curves,
            ..JointScene::of(&a)
        };
        let buf = bitmap(w, h, |root| {
            view = Some(joint_space::draw(root, &scene, Background::Pixels).unwrap())
        });
        let v = view.unwrap();
        // a mid-curve point of the chosen branch 0 (drawn 4 px wide) carries
        // posture 0's colour
        let b = &t.branches[0];
        // (early: the end of the trace crowds at the fold, under its ■)
        let q = b.trace[b.trace.len() / 8];
        let (u, y) = v.to_pixel(q[1].to_degrees(), q[2].to_degrees());
        let near = (-1..=1)
            .flat_map(|dx| (-1..=1).map(move |dy| (dx, dy)))
            .any(|(dx, dy)| pixel(&buf, w, u + dx as f64, y + dy as f64) == palette::posture(0));
        let around: Vec<_> = (-3..=3).map(|d| pixel(&buf, w, u + d as f64, y)).collect();
        assert!(
            near,
            "branch 0 not drawn at ({u}, {y}): {around:?} want {:?}, trace len {}",
            palette::posture(0),
            b.trace.len()
        );
    }
}
