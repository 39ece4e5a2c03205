//! The path lab's *Compare*: the same path for the nearest non-cuspidal
//! manipulator (the family's plane, [`ortho3r_core::classify`]) or robot
//! of the same twists ([`ortho3r_core::general::nearest`]); again, back.

use super::select::{select, try_select};
use super::*;

/// Compare (again: back where the comparison came from).
pub(super) fn path_compare(s: &mut PageState, now: f64) -> Update {
    let man = s.man();
    // again: back to the manipulator the comparison came from
    if let Some((from, to)) = s.lab.compared_from {
        if to == (man.d3(), man.d4(), man.r2()) {
            s.lab.compared_from = None;
            s.lab.message.clear();
            if let Ok(m) = Manipulator::new(from.0, from.1, from.2) {
                let mut u = select(s, m, true, now);
                u.redraw.texts = true;
                return u;
            }
        }
    }
    if let Some(r) = s.general.as_ref().map(|g| g.robot) {
        return compare_general(s, r, now);
    }
    // the nearest non-cuspidal manipulator that reaches the whole path (else
    // the nearest at all)
    let reaches = |n: &Manipulator| {
        s.lab.tracked.as_ref().is_none_or(|(p, _)| {
            p.points().iter().all(|q| {
                ortho3r_core::kinematics::ik::solution_count(n, q[0].hypot(q[1]), q[2]) > 0
            })
        })
    };
    let has_path = s.lab.tracked.is_some();
    let with_path = ortho3r_core::classify::nearest_non_cuspidal_with(&man, reaches);
    let reaches_all = with_path.is_some();
    let found = with_path.or_else(|| ortho3r_core::classify::nearest_non_cuspidal(&man));
    match found {
        Some(m) if m == man => {
            s.lab.message = "this manipulator is already non-cuspidal".into();
            Update::texts()
        }
        Some(m) => {
            // the page's lengths have 4 decimals (the URL's)
            let r4 = |v: f64| (v * 1e4).round() / 1e4;
            let m = Manipulator::new(r4(m.d3()), r4(m.d4()), m.r2()).unwrap_or(m);
            let mut u = select(s, m, true, now);
            s.lab.compared_from = Some(((man.d3(), man.d4(), man.r2()), (m.d3(), m.d4(), m.r2())));
            s.lab.message = compare_reason(&man, &m, has_path, reaches_all);
            u.redraw.texts = true;
            u
        }
        None => {
            s.lab.message = "no non-cuspidal manipulator was found near this one".into();
            Update::texts()
        }
    }
}

/// Why Compare chose `to` for `from`: the rule of
/// [`ortho3r_core::classify::nearest_non_cuspidal`] in one sentence, with
/// the distance in the (d3, d4) plane.
fn compare_reason(from: &Manipulator, to: &Manipulator, has_path: bool, reaches: bool) -> String {
    let dist = (to.d3() - from.d3()).hypot(to.d4() - from.d4());
    let which = match (has_path, reaches) {
        (true, true) => "that reaches every point of the path",
        (true, false) => "(none nearby reaches the whole path: some points are out of its reach)",
        (false, _) => "(draw a path to see how each posture follows it)",
    };
    format!(
        "Compared with the nearest non-cuspidal manipulator with the same r2 = {}, \
         {:.2} away in the (d3, d4) plane and at least 2 % from every surface, {which}",
        (to.r2() * 1e4).round() / 1e4,
        dist
    )
}

/// Compare for a robot outside the family: the nearest non-cuspidal robot
/// of the same twists, offsets and r2 that reaches every point of the
/// path (else the nearest at all); the twists stay.
fn compare_general(s: &mut PageState, r: ortho3r_core::Robot, now: f64) -> Update {
    use ortho3r_core::general::{ik::solution_count, nearest::nearest_non_cuspidal};
    let man = s.man();
    let points: Vec<[f64; 3]> = s
        .lab
        .tracked
        .as_ref()
        .map(|(p, _)| p.points().to_vec())
        .unwrap_or_default();
    let reaches = |q: &ortho3r_core::Robot| {
        points
            .iter()
            .all(|p| solution_count(q, p[0].hypot(p[1]), p[2]) > 0)
    };
    let has_path = !points.is_empty();
    // the nearest at all first: when it reaches the path it is also the
    // nearest that does (one search instead of two, 0.13–0.28 s each)
    let any = nearest_non_cuspidal(&r, |_| true);
    let with_path = match any {
        Some(q) if reaches(&q) => Some(q),
        Some(_) => nearest_non_cuspidal(&r, reaches),
        None => None,
    };
    let reaches_all = with_path.is_some();
    match with_path.or(any) {
        Some(q) if q == r => {
            s.lab.message = "this robot is already non-cuspidal".into();
            Update::texts()
        }
        Some(q) => {
            let r4 = |v: f64| (v * 1e4).round() / 1e4;
            let (d3, d4) = (r4(q.d3()), r4(q.d4()));
            let mut u = try_select(s, d3, d4, man.r2(), true, now);
            s.lab.compared_from = Some(((man.d3(), man.d4(), man.r2()), (d3, d4, man.r2())));
            let dist = (d3 - man.d3()).hypot(d4 - man.d4());
            let which = match (has_path, reaches_all) {
                (true, true) => "that reaches every point of the path",
                (true, false) => {
                    "(none found reaches the whole path: some points are out of its reach)"
                }
                (false, _) => "(draw a path to see how each posture follows it)",
            };
            s.lab.message = format!(
                "Compared with ({d3}, {d4}, {}), the nearest non-cuspidal robot with the same \
                 twists and r2, {dist:.2} away in the (d3, d4) plane and non-cuspidal at ±2 % of \
                 its d3 and d4 too, {which}.",
                r4(man.r2())
            );
            u.redraw.texts = true;
            u
        }
        None => {
            s.lab.message =
                "no non-cuspidal robot with these twists was found within 2.5 in the (d3, d4) plane"
                    .into();
            Update::texts()
        }
    }
}
