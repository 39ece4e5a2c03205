//! The class map's messages (its axes, the workers' replies) and keeping
//! it in step with the selected robot: [`sync_classes`] runs after every
//! message and restarts the map when its axes or a parameter it does not
//! map changed, or drops it when the family's map is shown again.

use super::handlers::{reject, round4};
use super::overlay_handlers::{class_posts, free_slot, refill, restart_overlay};
use super::select::try_select;
use super::*;
use crate::model::class_map::{AxisRange, ClassOff, ClassReply, ClassRun, MapAxes};
use crate::model::robot_edit::Twist;
use ortho3r_core::maps::classes::{Param, RobotParams};

/// Routes a class-map message.
pub(super) fn class_msg(s: &mut PageState, msg: Msg, now: f64) -> Update {
    match msg {
        Msg::MapAxes { x, y } => match typed_axes(&x, &y) {
            Ok(a) => set_axes(s, a, now),
            Err((e, field)) => refuse_axes(s, e, field),
        },
        Msg::MapAxesDefault => set_axes(s, MapAxes::DEFAULT, now),
        Msg::ClassWorker(k, r) => on_class_reply(s, k, r, now),
        other => unreachable!("not a class-map message: {other:?}"),
    }
}

/// The axes as typed: a parameter's name, MIN and MAX each (decimal
/// commas too); the error names the axis's fields (`mx`, `my`).
fn typed_axes(x: &[String; 3], y: &[String; 3]) -> Result<MapAxes, (String, &'static str)> {
    let one = |a: &[String; 3], field: &'static str| {
        let param = Param::from_name(&a[0]).map_err(|e| (e.to_string(), field))?;
        let num =
            |t: &str| crate::model::hash::parse_number(param.name(), t).map_err(|e| (e, field));
        let (min, max) = (num(&a[1])?, num(&a[2])?);
        AxisRange::parse(&format!("{}:{min}:{max}", param.name())).map_err(|e| (e, field))
    };
    let (ax, ay) = (one(x, "mx")?, one(y, "my")?);
    if ax.param == ay.param {
        return Err((
            format!(
                "the map's two axes are both {}: choose two different parameters",
                ax.param.name()
            ),
            "my",
        ));
    }
    Ok(MapAxes { x: ax, y: ay })
}

/// Axes refused: why, the axis's fields marked, the map shown kept.
fn refuse_axes(s: &mut PageState, e: String, field: &'static str) -> Update {
    s.error = format!("{e} — keeping the map shown");
    s.invalid = Some(field);
    Update::texts()
}

/// New axes: checked against the selected robot (every robot of the map
/// valid), shown, in the URL.
fn set_axes(s: &mut PageState, a: MapAxes, now: f64) -> Update {
    if let Some((field, e)) = a.fault(s.robot_params()) {
        return refuse_axes(s, e, field);
    }
    s.error.clear();
    s.invalid = None;
    s.axes = a;
    let mut u = sync_classes(s, now);
    u.redraw.map = true;
    u.redraw.texts = true;
    u.effects.push(Effect::WriteHash(s.hash()));
    u
}

impl PageState {
    /// The selected robot's six parameters (α in degrees).
    pub fn robot_params(&self) -> RobotParams {
        let m = self.man();
        RobotParams {
            d3: m.d3(),
            d4: m.d4(),
            r2: m.r2(),
            r3: self.twist.r3,
            alpha2: self.twist.alpha2,
            alpha3: self.twist.alpha3,
        }
    }

    /// The class map is shown instead of the family's: other axes, or a
    /// robot outside the family.
    pub fn shows_classes(&self) -> bool {
        self.axes != MapAxes::DEFAULT || !self.twist.is_family()
    }
}

/// Starts, keeps or drops the class map so that it is the map of the
/// page's axes for the selected robot's other parameters.
pub(super) fn sync_classes(s: &mut PageState, now: f64) -> Update {
    if !s.shows_classes() {
        s.class_off = None;
        if s.classes.take().is_none() {
            return Update::default();
        }
        s.class_gen = s.class_gen.wrapping_add(1);
        // the family's map again, with its overlay if one is chosen
        let mut u = restart_overlay(s, now);
        u.redraw.map = true;
        return u;
    }
    let fixed = s.robot_params();
    let key =
        |axes: &MapAxes, p: RobotParams| (*axes, p.with(axes.x.param, 0.0).with(axes.y.param, 0.0));
    let wanted = key(&s.axes, fixed);
    let running = s.classes.as_ref().map(|r| key(&r.axes, r.plan.spec.fixed));
    let off = s.class_off.as_ref().map(|o| o.key);
    if running == Some(wanted) || off == Some(wanted) {
        return Update::default();
    }
    s.class_gen = s.class_gen.wrapping_add(1);
    s.class_off = None;
    let mut u = Update {
        redraw: Redraw {
            map: true,
            status: true,
            ..Redraw::default()
        },
        effects: Vec::new(),
    };
    if s.overlay.take().is_some() {
        s.gen = s.gen.wrapping_add(1);
    }
    match s.axes.spec(fixed) {
        Ok(spec) if s.workers_available() => {
            let mut run = ClassRun::new(s.axes, spec, s.class_gen, now, s.workers);
            u.effects = class_posts(run.dispatch(&mut s.map_load));
            s.classes = Some(run);
            s.last_overlay_draw = now;
            // an overlay chosen follows the class map (its jobs after the map's)
            if s.overlay_choice.is_some() {
                u.effects.extend(restart_overlay(s, now).effects);
            }
        }
        Ok(_) => {
            s.classes = None;
            let why = "web workers are unavailable: the class map is off".into();
            s.class_off = Some(ClassOff { key: wanted, why });
            u.redraw.texts = true;
        }
        Err(e) => {
            s.classes = None;
            let why = format!("no class map for this robot: {e}");
            s.class_off = Some(ClassOff { key: wanted, why });
            u.redraw.texts = true;
        }
    }
    u
}

/// A worker answered a class-map job: the next job to it (a cancelled
/// map's reply frees its slot for the current map or overlay).
fn on_class_reply(s: &mut PageState, worker: usize, r: ClassReply, now: f64) -> Update {
    free_slot(s, worker);
    let Some(run) = s.classes.as_mut().filter(|c| c.gen == r.gen) else {
        return Update {
            redraw: Redraw::default(),
            effects: refill(s),
        };
    };
    let level = match r.classes {
        Ok(c) => run.receive(r.start, &c, now),
        Err(e) => Err(e),
    };
    let level = match level {
        Ok(l) => l,
        Err(e) => {
            run.fail(format!("a worker failed ({e})"));
            s.error = format!("the class map stopped: a worker failed ({e})");
            return Update {
                redraw: Redraw {
                    map: true,
                    ..Redraw::TEXTS
                },
                effects: Vec::new(),
            };
        }
    };
    let done = run.done();
    // the class map's next jobs, then an overlay's over it
    let effects = refill(s);
    let redraw_map = level || done || now - s.last_overlay_draw > 400.0;
    if redraw_map {
        s.last_overlay_draw = now;
    }
    Update {
        redraw: Redraw {
            map: redraw_map,
            status: true,
            ..Redraw::default()
        },
        effects,
    }
}

/// A press, drag or release on the class map at `(x, y)` (the map's axes'
/// values): the robot of that point, its other parameters kept.
pub(super) fn select_at(s: &mut PageState, x: f64, y: f64, hash: bool, now: f64) -> Update {
    let a = s.axes;
    let p = s
        .robot_params()
        .with(a.x.param, round4(x))
        .with(a.y.param, round4(y));
    select_params(s, p, hash, now)
}

/// Selects the robot of `p` (lengths and twists).
fn select_params(s: &mut PageState, p: RobotParams, hash: bool, now: f64) -> Update {
    if let Err(e) = p.robot() {
        return reject(s, e.to_string());
    }
    s.twist = Twist {
        alpha2: p.alpha2,
        alpha3: p.alpha3,
        r3: p.r3 + 0.0,
    };
    try_select(s, p.d3, p.d4, p.r2, hash, now)
}

/// The arrow keys on the class map: a step of a hundredth (a tenth with
/// Shift) of each axis's range.
pub(super) fn nudge(s: &mut PageState, dx: i32, dy: i32, big: bool, now: f64) -> Update {
    let (a, p) = (s.axes, s.robot_params());
    let f = if big { 0.1 } else { 0.01 };
    let step = |r: &AxisRange, k: i32| k as f64 * f * (r.max - r.min);
    let p = p
        .with(a.x.param, round4(p.get(a.x.param) + step(&a.x, dx)))
        .with(a.y.param, round4(p.get(a.y.param) + step(&a.y, dy)));
    select_params(s, p, true, now)
}

/// The wheel on the class map: both ranges scaled by `f` about `(cx, cy)`,
/// kept within each parameter's domain (a twist on its side of 0°).
pub(super) fn zoom(s: &mut PageState, cx: f64, cy: f64, f: f64, now: f64) -> Update {
    let scale = |r: AxisRange, c: f64| {
        let (lo, hi) = domain(r);
        AxisRange {
            param: r.param,
            min: round4(c + (r.min - c) * f).max(lo),
            max: round4(c + (r.max - c) * f).min(hi),
        }
    };
    let a = MapAxes {
        x: scale(s.axes.x, cx),
        y: scale(s.axes.y, cy),
    };
    let ok = |r: &AxisRange| r.max - r.min >= 1e-3;
    if a == s.axes || !ok(&a.x) || !ok(&a.y) || a.spec(s.robot_params()).is_err() {
        return Update::default();
    }
    set_axes(s, a, now)
}

/// The widest range of an axis's parameter: [0, 100] for d3, d4, r2,
/// ±100 for r3; for a twist the side of 0° its range is on, α2 within
/// 1°–179° of it, α3 within 0°–180° (no cell centre lands on 0° or 180°).
fn domain(r: AxisRange) -> (f64, f64) {
    let max = ortho3r_core::params::MAX_LENGTH;
    let up = r.min + r.max > 0.0;
    match (r.param, up) {
        (Param::D3 | Param::D4 | Param::R2, _) => (0.0, max),
        (Param::R3, _) => (-max, max),
        (Param::Alpha2, true) => (1.0, 179.0),
        (Param::Alpha2, false) => (-179.0, -1.0),
        (Param::Alpha3, true) => (0.0, 180.0),
        (Param::Alpha3, false) => (-180.0, 0.0),
    }
}

/// The hover read-out of the class map at `(x, y)`: the class of its cell
/// as computed so far.
pub(super) fn hover_text(s: &PageState, x: f64, y: f64) -> String {
    let a = s.axes;
    let name = |r: &AxisRange, v: f64| match r.param {
        Param::Alpha2 => format!("α2 = {v:.2}°"),
        Param::Alpha3 => format!("α3 = {v:.2}°"),
        p => format!("{} = {v:.3}", p.name()),
    };
    let cell = |v: f64, ax: &ortho3r_core::maps::classes::Axis| {
        let k = ((v - ax.min) / (ax.max - ax.min) * ax.n as f64).floor();
        (k >= 0.0 && k < ax.n as f64).then_some(k as usize)
    };
    let picture = s.classes.as_ref().and_then(|c| c.picture());
    let at = picture.and_then(|m| Some((m, cell(x, &m.spec.x)?, cell(y, &m.spec.y)?)));
    // an overlay over the map: its value there (its rows from the top)
    let value = at
        .zip(s.overlay.as_ref().filter(|o| o.over.is_some()))
        .and_then(|((_, i, j), o)| {
            let g = o.plan.grid;
            let v = *o.plan.values.get((g.h().checked_sub(j + 1)?) * g.w() + i)?;
            v.is_finite()
                .then(|| format!(" · {} = {v:.4}", o.plan.index.label()))
        })
        .unwrap_or_default();
    match at {
        Some((m, i, j)) => format!(
            "{}, {}: {} (map){value}",
            name(&a.x, x),
            name(&a.y, y),
            m.at(i, j).describe()
        ),
        None => format!("{}, {}", name(&a.x, x), name(&a.y, y)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::panels::Panel;
    use crate::model::wire::{work, FromWorker, ToWorker};

    fn axes(x: [&str; 3], y: [&str; 3]) -> Msg {
        Msg::MapAxes {
            x: x.map(String::from),
            y: y.map(String::from),
        }
    }

    /// Runs every class job posted (and those they lead to, and an
    /// overlay's) through the workers' code, as the page's workers would;
    /// returns the replies.
    fn serve(s: &mut PageState, mut effects: Vec<Effect>, now: f64) -> usize {
        let mut n = 0;
        while let Some(e) = effects.pop() {
            let msg = match e {
                Effect::PostClasses { worker, job } => {
                    let wire = work(&ToWorker::Classes(job).to_wire());
                    let Ok(FromWorker::Classes(r)) = FromWorker::from_wire(&wire) else {
                        panic!("not a class reply: {wire}");
                    };
                    Msg::ClassWorker(worker, r)
                }
                Effect::Post { worker, job } => {
                    let wire = work(&ToWorker::Map(job).to_wire());
                    let Ok(FromWorker::Map(r)) = FromWorker::from_wire(&wire) else {
                        panic!("not a map reply: {wire}");
                    };
                    Msg::Worker(worker, r)
                }
                _ => continue,
            };
            n += 1;
            effects.extend(update(s, msg, now + n as f64).effects);
        }
        n
    }

    /// The legend's sketches: one per class, of a robot of that class (its
    /// cusps and nodes marked as many times as the class's words say).
    fn sketches_say_what_the_legend_says(s: &PageState) {
        let rows = crate::model::class_panel::legend(s);
        let sketches = crate::model::class_panel::sketches(s, 44);
        assert_eq!(rows.len(), sketches.len());
        for ((label, _), svg) in rows.iter().zip(&sketches) {
            let Some(svg) = svg else {
                assert!(label.contains("rarer"), "{label} has no sketch");
                continue;
            };
            let count = |what: &str| svg.matches(&format!("class=\"{what}\"")).count();
            let said = |what: &str| -> usize {
                let w: Vec<&str> = label.split([' ', ',', ':']).collect();
                w.windows(2)
                    .find(|p| p[1].starts_with(what))
                    .and_then(|p| p[0].parse().ok())
                    .unwrap()
            };
            assert_eq!(
                (count("cusp"), count("node")),
                (said("cusp"), said("node")),
                "{label}"
            );
        }
    }

    #[test]
    fn on_the_familys_plane_the_sketches_are_the_familys() {
        // (d3, r2) at the family's twists: every cell a WT by its closed form
        let mut s = PageState::new(2);
        let u = update(&mut s, axes(["d3", "0", "5"], ["r2", "0", "3"]), 0.0);
        serve(&mut s, u.effects, 0.0);
        assert!(s.classes.as_ref().is_some_and(|c| c.done()));
        assert!(crate::model::class_panel::legend(&s).len() >= 4);
        sketches_say_what_the_legend_says(&s);
    }

    #[test]
    fn an_overlay_over_a_class_maps_axes_is_each_robots_value() {
        use ortho3r_core::maps::MapIndex;
        let mut s = PageState::new(2);
        let mut effects = update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0).effects;
        effects
            .extend(update(&mut s, axes(["d3", "1", "3"], ["alpha3", "80", "100"]), 0.0).effects);
        serve(&mut s, effects, 0.0);
        let o = s.overlay.as_ref().expect("an overlay over the class map");
        assert!(o.full_ms.is_some(), "complete");
        let over = o.over.expect("over the class map's axes");
        assert_eq!((over.x, over.y), (Param::D3, Param::Alpha3));
        let g = o.plan.grid;
        use crate::model::map_axes::{COLUMNS, ROWS};
        assert_eq!((g.w(), g.h()), (COLUMNS, ROWS));
        // sampled cells: the value drawn is the robot's K⁻¹ mean there (the
        // plan interpolates where that is accurate: within 2e-3)
        let mut worst = 0.0f64;
        for (i, j) in [
            (10, 10),
            (60, 80),
            (100, 40),
            (150, 120),
            (190, 150),
            (5, 81),
        ] {
            let (x, y) = g.at(i, j);
            let want = MapIndex::KinvMean.value_of(&over.params(x, y), &[]).0;
            let got = o.plan.values[j * g.w() + i];
            worst = worst.max((got - want).abs());
        }
        assert!(worst < 2e-3, "worst {worst}");
        // the hover reads the value under the pointer
        let (x, y) = g.at(60, 80);
        let text = hover_text(&s, x, y);
        let want = o.plan.values[80 * g.w() + 60];
        assert!(text.ends_with(&format!("mean K⁻¹ = {want:.4}")), "{text}");
        // the picture has the overlay: its key is not the classes' alone
        let with = crate::model::class_panel::base_key(&s);
        update(&mut s, Msg::Overlay(None), 1.0);
        assert_ne!(crate::model::class_panel::base_key(&s), with);
        // a link with both: the class map's jobs go first, the overlay's after
        let mut t = PageState::new(2);
        let u = update(
            &mut t,
            Msg::Hash("#d3=2&d4=1.5&r2=1&mx=d3:1:3&my=alpha3:80:100&ov=kinv-max".into()),
            0.0,
        );
        serve(&mut t, u.effects, 0.0);
        assert!(t.classes.as_ref().is_some_and(|c| c.done()));
        assert!(t
            .overlay
            .as_ref()
            .is_some_and(|o| o.full_ms.is_some() && o.over.is_some()));
        // the 4-solution area ratio over these axes too: at sampled cells
        // within 5e-3 of the robot's ratio on a fully solved 400 × 800 grid
        let effects = update(&mut s, Msg::Overlay(Some(MapIndex::Prop4)), 2.0).effects;
        serve(&mut s, effects, 2.0);
        let o = s
            .overlay
            .as_ref()
            .expect("the area ratio over the class map");
        assert!(o.full_ms.is_some() && o.over.is_some());
        for (i, j) in [(20, 30), (120, 100), (180, 20)] {
            let (x, y) = g.at(i, j);
            let r = over.params(x, y).robot().unwrap();
            let want = ortho3r_core::general::indices::proportions(&r).prop4;
            let got = o.plan.values[j * g.w() + i];
            assert!((got - want).abs() < 5e-3, "({x}, {y}): {got} vs {want}");
        }
        assert!(crate::model::class_panel::note(&s).contains("4-solution area"));
        // the legend says the colours are the overlay's: its swatches are
        // white (no class colour is drawn), each sketch beside its class
        let legend = crate::model::class_panel::legend(&s);
        assert!(
            legend[0].0.starts_with("colours: 4-solution area ratio"),
            "{legend:?}"
        );
        assert!(legend[1..].iter().all(|(_, c)| *c == (255, 255, 255)));
        let sketches = crate::model::class_panel::sketches(&s, 40);
        assert_eq!(sketches.len(), legend.len());
        assert!(sketches[0].is_none() && sketches[1].is_some());
        update(&mut s, Msg::Overlay(None), 3.0);
        let plain = crate::model::class_panel::legend(&s);
        assert_eq!(plain.len() + 1, legend.len());
        assert!(plain.iter().all(|(_, c)| *c != (255, 255, 255)));
    }

    #[test]
    fn a_map_of_other_axes_is_computed_in_the_workers_and_a_click_selects_its_robot() {
        let mut s = PageState::new(2);
        let u = update(
            &mut s,
            axes(["d3", "0,5", "4"], ["alpha3", "40", "140"]),
            0.0,
        );
        assert_eq!(s.error, "");
        assert!(s.shows_classes() && u.redraw.map);
        let h = s.hash();
        assert!(h.ends_with("&mx=d3:0.5:4&my=alpha3:40:140"), "{h}");
        assert!(u.effects.contains(&Effect::WriteHash(h)));
        // the first level goes out at once, to both workers
        let posted: Vec<usize> = u
            .effects
            .iter()
            .filter_map(|e| match e {
                Effect::PostClasses { worker, .. } => Some(*worker),
                _ => None,
            })
            .collect();
        assert!(posted.contains(&0) && posted.contains(&1), "{posted:?}");
        let title = |s: &PageState| crate::model::panels::export_legend(Panel::Map, s).0;
        assert!(
            title(&s).contains("partial, still being computed"),
            "{}",
            title(&s)
        );
        let waiting = crate::model::class_panel::base_key(&s);
        serve(&mut s, u.effects, 0.0);
        let complete = crate::model::class_panel::base_key(&s);
        assert_ne!(waiting, complete, "a new picture is a new key");
        assert!(
            title(&s).contains("classes over d3 / d2 × α3 (°)"),
            "{}",
            title(&s)
        );
        assert!(!title(&s).contains("partial"));
        let run = s.classes.as_ref().expect("a class map");
        assert!(run.done(), "{}", run.status());
        // the classes at sampled cells are the core's, away from a change
        let map = run.picture().unwrap();
        for (i, j) in [(20, 20), (150, 40), (100, 140), (5, 80)] {
            let (x, y) = (map.spec.x.centre(i), map.spec.y.centre(j));
            let r = ortho3r_core::Robot::from_degrees(-90.0, y, x, 1.5, 1.0, 0.0).unwrap();
            let near = |di: i64, dj: i64| {
                let (a, b) = ((i as i64 + di) as usize, (j as i64 + dj) as usize);
                map.at(a, b) == map.at(i, j)
            };
            if (-2..=2).all(|d| near(d, 0) && near(0, d)) {
                assert_eq!(
                    *map.at(i, j),
                    ortho3r_core::maps::classes::CellClass::of(&r),
                    "({x}, {y})"
                );
            }
        }
        sketches_say_what_the_legend_says(&s);
        // a click selects the robot of the point; the map stays (its other
        // parameters did not change)
        let gen = s.class_gen;
        update(&mut s, Msg::MapDown(2.5, 87.0), 1.0);
        update(&mut s, Msg::MapUp(Some((2.5, 87.0))), 1.0);
        assert_eq!((s.man().d3(), s.twist.alpha3), (2.5, 87.0));
        assert!(s.general.is_some(), "α3 = 87° is not of the family");
        assert_eq!(s.class_gen, gen);
        // the same picture under a new ring: kept, not drawn again
        assert_eq!(crate::model::class_panel::base_key(&s), complete);
        // the press reads out the class it selected
        assert!(
            s.hover[0].starts_with("d3 = 2.500, α3 = 87.00°: "),
            "{}",
            s.hover[0]
        );
        update(&mut s, Msg::MapMove(Some((2.0, 90.5))), 2.0);
        assert!(s.hover[0].contains("α3 = 90.50°") && s.hover[0].contains("cusp"));
        // an arrow key moves the selection, and the read-out with it (the
        // keyboard has no hover)
        let nudge = Msg::Nudge {
            dx: 1,
            dy: 0,
            big: false,
        };
        update(&mut s, nudge, 2.5);
        assert!(
            s.hover[0].starts_with(&format!("d3 = {:.3}, α3 = 87.00°: ", s.man().d3())),
            "{}",
            s.hover[0]
        );
        assert!(s.man().d3() > 2.5);
        // another r2 is another map
        update(&mut s, Msg::R2Slider("0.5".into()), 3.0);
        assert_ne!(s.class_gen, gen);
        // back to d3 × d4 with the family's twists: the family's map
        update(&mut s, Msg::Family, 4.0);
        update(&mut s, Msg::MapAxesDefault, 4.0);
        assert!(!s.shows_classes() && s.classes.is_none());
        assert!(!s.hash().contains("mx="));
    }

    #[test]
    fn axes_that_make_no_map_are_refused_with_their_fields_marked() {
        let mut s = PageState::new(2);
        for (x, y, field, want) in [
            (["d3", "4", "1"], ["d4", "0", "5"], "mx", "MIN < MAX"),
            (["d3", "0", "x"], ["d4", "0", "5"], "mx", "not a number"),
            (["d4", "0", "5"], ["d4", "0", "2"], "my", "both d4"),
            (
                ["alpha2", "-30", "30"],
                ["d4", "0", "5"],
                "mx",
                "axes 1 and 2",
            ),
            (
                ["theta", "0", "1"],
                ["d4", "0", "5"],
                "mx",
                "unknown map parameter",
            ),
        ] {
            update(&mut s, axes(x, y), 0.0);
            assert!(s.error.contains(want), "{x:?} {y:?}: {}", s.error);
            assert_eq!(s.invalid, Some(field));
            assert!(!s.shows_classes() && s.classes.is_none());
        }
        // a link with broken axes shows the d3 × d4 map and says why
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1&mx=d3:0:2".into()), 0.0);
        assert!(s.error.contains("both axes"), "{}", s.error);
        assert!(!s.shows_classes());
        // a link with axes draws them
        let u = update(
            &mut s,
            Msg::Hash("#d3=2&d4=1.5&r2=1&mx=r2:0:2&my=alpha2:-120:-60".into()),
            0.0,
        );
        assert!(s.classes.is_some());
        assert!(u
            .effects
            .iter()
            .any(|e| matches!(e, Effect::PostClasses { .. })));
    }

    #[test]
    fn a_robot_outside_the_family_gets_its_d3_d4_class_map_with_the_overlay_over_it() {
        let mut s = PageState::new(2);
        update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0);
        assert!(s.overlay.is_some());
        update(
            &mut s,
            Msg::Hash("#d3=2&d4=1.5&r2=1&a3=87&ov=kinv-mean".into()),
            0.0,
        );
        assert!(s.shows_classes() && s.classes.is_some());
        assert_eq!(s.overlay_choice, Some(MapIndex::KinvMean));
        let over = s.overlay.as_ref().and_then(|o| o.over);
        assert_eq!(over.map(|o| (o.x, o.y)), Some((Param::D3, Param::D4)));
        // the family again: its map and its overlay
        update(&mut s, Msg::Family, 1.0);
        assert!(s.classes.is_none());
        assert!(s.overlay.as_ref().is_some_and(|o| o.over.is_none()));
    }

    #[test]
    fn without_workers_the_map_says_why_once_and_the_robot_is_still_shown() {
        let mut s = PageState::new(0);
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1&a3=87".into()), 0.0);
        assert_eq!(s.error, "", "not an input error");
        assert!(s.general.is_some() && s.classes.is_none());
        let why = &s.class_off.as_ref().expect("the reason").why;
        assert!(why.contains("web workers are unavailable"), "{why}");
        assert!(crate::model::class_panel::note(&s).contains("unavailable"));
        // it is not asked again on every message
        let u = update(&mut s, Msg::MapMove(Some((2.0, 88.0))), 1.0);
        assert!(!u.redraw.map, "a hover does not redraw the map");
    }

    #[test]
    fn our_own_hash_coming_back_a_refused_apply_and_zooms_keep_the_map_as_it_should_be() {
        let mut s = PageState::new(2);
        update(
            &mut s,
            axes(["d3", "0.1234567", "4"], ["alpha3", "40", "140"]),
            0.0,
        );
        let gen = s.class_gen;
        let h = s.hash();
        assert!(h.contains("mx=d3:0.1234567:4"), "{h}");
        update(&mut s, Msg::Hash(h), 1.0);
        assert_eq!(
            s.class_gen, gen,
            "the page's own hash does not restart the map"
        );
        // a refused Apply keeps the twists shown, and the map with them
        let bad = Msg::Apply {
            d3: "x".into(),
            d4: "1.5".into(),
            r2: "1".into(),
            twist: ["-90".into(), "60".into(), "0".into()],
            limits: Default::default(),
        };
        update(&mut s, bad, 2.0);
        assert!(s.error.contains("d3"), "{}", s.error);
        assert_eq!((s.twist.alpha3, s.class_gen), (90.0, gen));
        // zooming out stops at the domain: d3 from 0, α3 within 0°–180°
        for _ in 0..20 {
            update(&mut s, Msg::Zoom(2.0, 90.0, 1.25), 3.0);
        }
        let a = s.axes;
        assert_eq!((a.x.min, a.y.min, a.y.max), (0.0, 0.0, 180.0), "{a:?}");
        assert!(a.x.max > 4.0);
        // a zoomed d3 × d4 class map of a twisted robot gives way to the
        // family's plane when the family is chosen
        update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1&a3=87".into()), 4.0);
        update(&mut s, Msg::Zoom(2.0, 1.5, 0.8), 5.0);
        assert!(s.axes != MapAxes::DEFAULT && s.shows_classes());
        update(&mut s, Msg::Family, 6.0);
        assert!(!s.shows_classes() && s.axes == MapAxes::DEFAULT);
    }

    #[test]
    fn a_tap_on_a_class_map_leaves_its_read_out_for_a_touch_screen() {
        use crate::model::gesture::{Phase, PixelMap, PointerInput};
        use ortho3r_plot::view::View;
        let mut s = PageState::new(2);
        let u = update(
            &mut s,
            axes(["d3", "0.5", "4"], ["alpha3", "40", "140"]),
            0.0,
        );
        serve(&mut s, u.effects, 0.0);
        // the plot fills a 350 × 200 canvas at the client's origin
        let map = PixelMap {
            origin: (0.0, 0.0),
            scale: (1.0, 1.0),
            view: View {
                x: (0.5, 4.0),
                y: (40.0, 140.0),
                px: (0, 350),
                py: (0, 200),
            },
        };
        for touch in [true, false] {
            for phase in [Phase::Down, Phase::Up, Phase::Leave] {
                let input = PointerInput {
                    phase,
                    id: 7,
                    x: 150.0,
                    y: 100.0,
                    touch,
                };
                update(&mut s, Msg::MapPointer { input, map }, 1.0);
            }
            // (2.0, 90°): its class stays read out after a finger lifts;
            // a mouse that leaves clears it
            assert_eq!(
                s.hover[0].contains(" cusp"),
                touch,
                "touch {touch}: {:?}",
                s.hover[0]
            );
        }
    }
}
