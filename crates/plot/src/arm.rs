//! The arm's postures of one end point in an oblique 3-D view (axis 1
//! vertical).

use crate::palette::{self, rgb};
use crate::{pe, PlotResult};
use ortho3r_core::general::kinematics::arm_points;
use ortho3r_core::kinematics::Joints;
use ortho3r_core::Robot;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Oblique projection: azimuth 35°, elevation 25° (x right, z up).
pub fn project(p: [f64; 3]) -> (f64, f64) {
    let (sa, ca) = 35f64.to_radians().sin_cos();
    let (se, ce) = 25f64.to_radians().sin_cos();
    let x = ca * p[0] - sa * p[1];
    let depth = sa * p[0] + ca * p[1];
    (x, ce * p[2] + se * depth)
}

/// What the panel shows.
#[derive(Debug, Clone, Copy)]
pub struct ArmScene<'a> {
    /// The robot (a family manipulator as [`Robot::family`]).
    pub robot: &'a Robot,
    /// Its postures, in the colours [`palette::posture`] by index (plus
    /// `color_offset`).
    pub postures: &'a [Joints],
    /// Added to the index of each posture's colour (an animated posture
    /// keeps the colour of its number).
    pub color_offset: usize,
    /// The caption.
    pub caption: &'a str,
    /// Caption font size.
    pub font: u32,
}

/// Draws the panel on `root`.
pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, scene: &ArmScene) -> PlotResult<()> {
    let man = scene.robot;
    let r = man.rho_max() * 1.05;
    let (w, h) = root.dim_in_pixel();
    let aspect = w as f64 / h.max(1) as f64;
    // the view fits the drawn postures (and the base), not the whole
    // workspace: the arms fill the panel
    let mut lo = (f64::INFINITY, f64::INFINITY);
    let mut hi = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    for q in scene.postures {
        for p in arm_points(man, *q) {
            let (x, y) = project(p);
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
    }
    let (cx, cy, half) = if lo.0.is_finite() {
        let half = (0.5 * (hi.1 - lo.1))
            .max(0.5 * (hi.0 - lo.0) / aspect)
            .max(0.25 * r)
            * 1.15;
        (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1), half)
    } else {
        (0.0, 0.0, r)
    };
    let mut chart = ChartBuilder::on(root)
        .caption(scene.caption, ("sans-serif", scene.font))
        .margin(8)
        .build_cartesian_2d(cx - half * aspect..cx + half * aspect, cy - half..cy + half)
        .map_err(pe)?;
    let axis = [project([0.0, 0.0, -r]), project([0.0, 0.0, r])];
    chart
        .draw_series(LineSeries::new(axis, rgb(palette::GUIDE).stroke_width(1)))
        .map_err(pe)?;
    for (k, q) in scene.postures.iter().enumerate() {
        let pts: Vec<(f64, f64)> = arm_points(man, *q).iter().map(|p| project(*p)).collect();
        let col = rgb(palette::posture(k + scene.color_offset));
        chart
            .draw_series(LineSeries::new(pts.clone(), col.stroke_width(3)))
            .map_err(pe)?;
        chart
            .draw_series(
                pts.iter()
                    .map(|p| Circle::new(*p, 3, ShapeStyle::from(&BLACK).filled())),
            )
            .map_err(pe)?;
    }
    root.present().map_err(pe)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::bitmap;

    #[test]
    fn each_posture_is_drawn_in_its_colour() {
        let man = Robot::family(&ortho3r_core::Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let qs = [[0.0, 0.3, 0.5], [1.0, -2.0, 2.5]];
        let buf = bitmap(420, 360, |root| {
            draw(
                root,
                &ArmScene {
                    robot: &man,
                    postures: &qs,
                    color_offset: 0,
                    caption: "t",
                    font: 13,
                },
            )
            .unwrap()
        });
        for k in 0..2 {
            let c = palette::posture(k);
            let n = buf.chunks(3).filter(|p| (p[0], p[1], p[2]) == c).count();
            assert!(n > 50, "posture {k}: {n} pixels");
        }
    }

    #[test]
    fn the_postures_fill_the_panel() {
        let man = Robot::family(&ortho3r_core::Manipulator::new(2.0, 1.5, 1.0).unwrap());
        let qs = [[0.0, 0.3, 0.5]];
        let (w, h) = (420u32, 360u32);
        let buf = bitmap(w, h, |root| {
            draw(
                root,
                &ArmScene {
                    robot: &man,
                    postures: &qs,
                    color_offset: 0,
                    caption: "",
                    font: 13,
                },
            )
            .unwrap()
        });
        let c = palette::posture(0);
        let rows: Vec<u32> = (0..h)
            .filter(|&y| (0..w).any(|x| crate::testing::pixel(&buf, w, x as f64, y as f64) == c))
            .collect();
        let cols: Vec<u32> = (0..w)
            .filter(|&x| (0..h).any(|y| crate::testing::pixel(&buf, w, x as f64, y as f64) == c))
            .collect();
        let tall = rows.last().unwrap() - rows[0];
        let wide = cols.last().unwrap() - cols[0];
        assert!(
            tall.max(wide * h / w) > h / 2,
            "the arm is {wide} x {tall} px in {w} x {h}"
        );
    }
}
