//! The section and the joint space: clicks, hovers, the keyboard
//! cursors, the posture change and its animation.

use super::handlers::*;
use super::*;
use crate::model::path_lab::LabRobot;

/// Every inverse solution of `p` for the robot shown (the family's or the
/// general one).
fn solve_here(s: &PageState, p: [f64; 3]) -> ortho3r_core::Result<ik::IkSolutions> {
    match &s.general {
        Some(g) => ortho3r_core::general::ik::solve(&g.robot, p),
        None => ik::solve(&s.sel.man, p),
    }
}

/// The joint space's hover line: the aspect and K⁻¹ under the pointer.
fn joint_hover(s: &mut PageState, p: Option<(f64, f64)>) -> Update {
    s.hover[2] = match p {
        Some((t2, t3)) if s.general.is_some() => {
            let g = s.general.as_ref().expect("a general robot");
            format!(
                "θ2 = {:.1}°, θ3 = {:.1}°: aspect {} of {}, K⁻¹ = {:.4}",
                t2.to_degrees(),
                t3.to_degrees(),
                g.scene.aspects.label(&g.robot, t2, t3) + 1,
                g.scene.aspects.count,
                ortho3r_core::general::indices::kinv(&g.robot, t2, t3)
            )
        }
        Some((t2, t3)) => {
            let a = &s.sel.analysis.aspect_map;
            format!(
                "θ2 = {:.1}°, θ3 = {:.1}°: aspect {} of {}, K⁻¹ = {:.4}",
                t2.to_degrees(),
                t3.to_degrees(),
                a.label(t2, t3) + 1,
                a.count(),
                ortho3r_core::indices::kinv(&s.sel.man, t2, t3)
            )
        }
        None => String::new(),
    };
    Update::texts()
}

/// Routes a section or joint-space message.
pub(super) fn panel_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::SectionClick(rho, z) => match solve_here(s, [round4(rho), 0.0, round4(z)]) {
            Ok(solutions) => {
                let mut effects = stop_anim(s);
                effects.retain(|e| *e == Effect::StopTimer);
                s.posture_pair.clear();
                s.picked = Some(Picked {
                    point: (round4(rho), round4(z)),
                    solutions,
                });
                effects.push(Effect::WriteHash(s.hash()));
                Update {
                    redraw: Redraw::MANIPULATOR,
                    effects,
                }
            }
            Err(e) => reject(s, e.to_string()),
        },
        Msg::SectionHover(p) => {
            s.hover[1] = match p {
                Some((rho, z)) if rho >= 0.0 => {
                    let n = match &s.general {
                        Some(g) => ortho3r_core::general::ik::solution_count(&g.robot, rho, z),
                        None => ik::solution_count(&s.sel.man, rho, z),
                    };
                    // with stops: how many of them are inside the box
                    let within = match (&s.stops, solve_here(s, [rho, 0.0, z])) {
                        (Some(t), Ok(all)) => {
                            format!(", {} within the stops", t.count_within(&all))
                        }
                        _ => String::new(),
                    };
                    format!(
                        "ρ = {rho:.3}, z = {z:.3}: {n} inverse solution{}{within}",
                        if n == 1 { "" } else { "s" }
                    )
                }
                _ => String::new(),
            };
            Update::texts()
        }
        Msg::JointHover(p) => joint_hover(s, p),
        Msg::PostureChange => start_posture_change(s),
        Msg::AnimTick => anim_tick(s),
        Msg::SectionNudge { dx, dy, big } => {
            let rm = s.man().rho_max();
            let (rho, z) = s
                .picked
                .as_ref()
                .map(|p| p.point)
                .unwrap_or((0.5 * rm, 0.0));
            let step = if big { 0.1 } else { 0.01 } * rm;
            let rho = (rho + dx as f64 * step).clamp(0.0, 1.08 * rm);
            let z = (z + dy as f64 * step).clamp(-1.08 * rm, 1.08 * rm);
            update(s, Msg::SectionClick(rho, z), now)
        }
        Msg::JointNudge { dx, dy, big } => {
            let step = if big { 10f64 } else { 1.0 }.to_radians();
            let (a, b) = s.joint_cursor;
            let w = ortho3r_core::math::angle::wrap;
            s.joint_cursor = (w(a + dx as f64 * step), w(b + dy as f64 * step));
            let c = s.joint_cursor;
            update(s, Msg::JointHover(Some(c)), now)
        }
        other => unreachable!("not a section or joint-space message: {other:?}"),
    }
}

/// A posture change between two postures of the clicked point, when two
/// of them share an aspect: `(i, j, aspect, joint path)`.
fn clicked_pair(s: &PageState) -> Option<(usize, usize, usize, Vec<Joints>)> {
    let p = s.picked.as_ref()?;
    let q = &p.solutions.solutions;
    if !p.solutions.degenerate.is_empty() {
        return None;
    }
    // the robot's aspects, and a verified path inside one
    let label = |t2: f64, t3: f64| match &s.general {
        Some(g) => g.scene.aspects.label(&g.robot, t2, t3),
        None => s.sel.analysis.aspect_map.label(t2, t3),
    };
    let join = |a: Joints, b: Joints, aspect: usize| match &s.general {
        Some(g) => {
            ortho3r_core::posture::joint_path_robot(&g.robot, &g.scene.aspects, aspect, a, b)
        }
        None => ortho3r_core::path::plan(&s.sel.man, &s.sel.analysis.aspect_map, a, b).ok(),
    };
    for i in 0..q.len() {
        for j in i + 1..q.len() {
            let aspect = label(q[i][1], q[i][2]);
            if aspect != label(q[j][1], q[j][2]) {
                continue;
            }
            if let Some(path) = join(q[i], q[j], aspect) {
                return Some((i, j, aspect, path));
            }
        }
    }
    None
}

/// A posture change of the robot shown, near one of its cusps.
fn posture_change_here(
    s: &PageState,
) -> Result<ortho3r_core::posture::PostureChange, NoPostureChange> {
    match &s.general {
        Some(g) => ortho3r_core::posture::posture_change_robot(
            &g.robot,
            &g.scene.geometry,
            &g.scene.aspects,
        ),
        None => posture_change_in(&s.sel.analysis),
    }
}

/// The robot shown has a cusp.
fn cuspidal(s: &PageState) -> bool {
    match &s.general {
        Some(g) => g.scene.geometry.cuspidal,
        None => !s.sel.analysis.cusps.is_empty(),
    }
}

pub(super) fn start_posture_change(s: &mut PageState) -> Update {
    let mut effects = stop_anim(s);
    // the clicked point first, as the help text promises
    if let Some((i, j, aspect, path)) = clicked_pair(s) {
        let (rho, z) = s.picked.as_ref().map(|p| p.point).unwrap_or_default();
        let trajectory = LabRobot::of(&s.sel.analysis, s.general.as_ref()).trajectory(&path);
        s.posture_msg = format!(
            "Cuspidal: postures #{} and #{} of the clicked point (ρ, z) = ({rho:.3}, {z:.3}) \
             lie in aspect {}; the joint path joins them without meeting det J = 0.",
            i + 1,
            j + 1,
            aspect + 1
        );
        // the clicked point stays (its postures come back when the
        // animation ends); the moving arm has posture #i's colour
        s.posture_pair.clear();
        s.lab.animated = Some(i);
        s.anim = Some(Anim {
            path,
            trajectory,
            frame: 0,
            caption: None,
        });
        effects.push(Effect::StartTimer);
        return Update {
            redraw: Redraw::MANIPULATOR,
            effects,
        };
    }
    let note = match &s.picked {
        Some(p) if cuspidal(s) => format!(
            "The clicked point ({:.3}, {:.3}) has no two postures in one aspect (changing \
             posture there needs a singularity); here is a point near a cusp instead. ",
            p.point.0, p.point.1
        ),
        _ => String::new(),
    };
    match posture_change_here(s) {
        Ok(pc) => {
            let trajectory = LabRobot::of(&s.sel.analysis, s.general.as_ref()).trajectory(&pc.path);
            s.posture_msg = format!(
                "{note}Cuspidal: two postures of (ρ, z) = ({:.3}, {:.3}) lie in aspect {}; the \
                 path joins them without meeting det J = 0 (the end point loops around a cusp).",
                pc.target[0],
                pc.target[1],
                pc.aspect + 1
            );
            s.picked = None;
            s.posture_pair.clear();
            s.anim = Some(Anim {
                path: pc.path,
                trajectory,
                frame: 0,
                caption: None,
            });
            effects.push(Effect::StartTimer);
        }
        Err(NoPostureChange::NotCuspidal) => {
            s.posture_msg = "Not cuspidal: the workspace has no cusp, so every aspect holds at \
                             most one posture of each point — changing posture requires crossing \
                             a singularity."
                .into();
        }
        Err(NoPostureChange::NotFound) => {
            s.posture_msg =
                "Cuspidal, but no singularity-free path was found at this resolution.".into();
        }
    }
    Update {
        redraw: Redraw::MANIPULATOR,
        effects,
    }
}

pub(super) fn anim_tick(s: &mut PageState) -> Update {
    let Some(a) = s.anim.as_mut() else {
        return Update {
            redraw: Redraw::default(),
            effects: vec![Effect::StopTimer],
        };
    };
    // about 4 s for the whole path, whatever its length
    let step = (a.path.len() / 130).max(1);
    a.frame = (a.frame + step).min(a.last());
    let mut effects = vec![];
    if a.frame >= a.last() {
        // keep the two final postures on screen (a path's: its last one)
        let a = s.anim.take().expect("animating");
        if s.picked.is_some() {
            // a change between postures of the clicked point: its postures
            // are shown again, in their own colours
            s.posture_pair.clear();
            s.lab.animated = None;
        } else if s.lab.animated.is_some() {
            s.posture_pair = vec![a.path[a.last()]];
        } else {
            s.posture_pair = vec![a.path[0], a.path[a.last()]];
        }
        effects.push(Effect::StopTimer);
    }
    Update {
        redraw: Redraw {
            section: true,
            joint: true,
            arm: true,
            ..Redraw::default()
        },
        effects,
    }
}
