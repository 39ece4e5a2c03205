//! Native tests of the page logic: every message, and what it redraws.

use super::*;
use crate::model::design::DesignJob;

fn apply(d3: &str, d4: &str, r2: &str) -> Msg {
    Msg::Apply {
        d3: d3.into(),
        d4: d4.into(),
        r2: r2.into(),
        twist: Default::default(),
        limits: Default::default(),
    }
}

/// The design jobs among `effects`, with their workers.
fn design_posts(effects: Vec<Effect>) -> Vec<(usize, DesignJob)> {
    effects
        .into_iter()
        .filter_map(|e| match e {
            Effect::PostDesign { worker, job } => Some((worker, job)),
            _ => None,
        })
        .collect()
}

/// Answers `pending` and every job the answers post, as the workers would,
/// one millisecond apart from `t`; the time of the last answer.
fn answer_designs(s: &mut PageState, mut pending: Vec<(usize, DesignJob)>, mut t: f64) -> f64 {
    while let Some((k, job)) = pending.pop() {
        t += 1.0;
        let u = update(
            s,
            Msg::DesignWorker(k, crate::model::design::answer(&job)),
            t,
        );
        pending.extend(design_posts(u.effects));
    }
    t
}

#[test]
fn apply_takes_all_three_typed_values() {
    let mut s = PageState::new(2);
    let u = update(&mut s, apply("2.5", "2,5", "1.2"), 0.0);
    let m = s.man();
    assert_eq!((m.d3(), m.d4(), m.r2()), (2.5, 2.5, 1.2));
    assert!(u.redraw.map && u.redraw.section && u.redraw.texts);
    assert!(u
        .effects
        .contains(&Effect::WriteHash("#d3=2.5&d4=2.5&r2=1.2".into())));
    assert_eq!(s.error, "");
}

#[test]
fn bad_input_keeps_the_last_valid_state() {
    let mut s = PageState::new(2);
    let before = s.man();
    for (d3, want) in [
        ("banana", "not a number"),
        ("-2", "d3 must be > 0"),
        ("1e9", "outside the validated range"),
    ] {
        let u = update(&mut s, apply(d3, "1.5", "1"), 0.0);
        assert!(s.error.contains(want), "{}", s.error);
        assert_eq!(s.man(), before);
        assert_eq!(u.redraw, Redraw::TEXTS);
        assert!(u.effects.is_empty());
    }
    update(&mut s, Msg::Hash("#d3=1&d4=-1&r2=1".into()), 0.0);
    assert!(s.error.contains("showing the last valid manipulator"));
    assert_eq!(s.man(), before);
    update(&mut s, Msg::Hash("#d3=3&d4=1.7&r2=1".into()), 0.0);
    assert_eq!((s.man().d3(), s.error.as_str()), (3.0, ""));
}

#[test]
fn back_to_the_empty_hash_shows_the_default_manipulator() {
    let mut s = PageState::new(0);
    for (d3, d4, r2) in [
        ("1.5", "2.25", "0.5"),
        ("3", "1", "2"),
        ("0.7", "0.4", "1.2"),
    ] {
        update(&mut s, apply(d3, d4, r2), 0.0);
    }
    assert_eq!((s.man().d3(), s.man().d4(), s.man().r2()), (0.7, 0.4, 1.2));
    // Back to the page's first entry: the browser reports an empty hash
    let u = update(&mut s, Msg::Hash(String::new()), 1.0);
    let d = super::default_manipulator();
    assert_eq!(s.man(), d);
    assert_eq!((d.d3(), d.d4(), d.r2()), (2.0, 1.5, 1.0));
    assert!(s.error.is_empty(), "{}", s.error);
    assert!(u.redraw.map, "the map's marker moves back");
    // no new history entry: Back must not be undone by the page
    assert!(!u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
}

#[test]
fn the_section_zooms_into_the_url_and_a_new_manipulator_shows_it_whole() {
    let mut s = PageState::new(0);
    let whole = ((0.0, 5.2), (-5.2, 5.2));
    let u = update(
        &mut s,
        Msg::SectionZoom {
            at: Some((1.355, -0.505)),
            factor: 0.25,
            current: whole,
        },
        0.0,
    );
    assert!(u.redraw.section);
    let h = replaced(&u).expect("the zoom is in the URL");
    assert!(hash_of(&u).is_none(), "a zoom step adds no history entry");
    assert!(h.contains("&swin="), "{h}");
    let w = s.section_view.window.unwrap();
    assert!(((w.0 .1 - w.0 .0) - 1.3).abs() < 1e-9);
    // the URL brings it back into another page; our own echo changes nothing
    let mut other = PageState::new(0);
    update(&mut other, Msg::Hash(h.clone()), 0.0);
    assert_eq!(other.section_view.window, Some(w));
    assert!(!update(&mut s, Msg::Hash(h), 1.0).redraw.section);
    // zooming out past the whole workspace is the whole workspace
    let u = update(
        &mut s,
        Msg::SectionZoom {
            at: None,
            factor: 8.0,
            current: w,
        },
        2.0,
    );
    assert_eq!(s.section_view.window, None);
    assert!(!replaced(&u).unwrap().contains("swin"));
    // zoomed, then another manipulator: its whole workspace
    update(
        &mut s,
        Msg::SectionZoom {
            at: None,
            factor: 0.5,
            current: whole,
        },
        3.0,
    );
    assert!(s.section_view.window.is_some());
    update(&mut s, apply("3", "1.7", "1"), 4.0);
    assert_eq!(s.section_view.window, None);
}

fn replaced(u: &Update) -> Option<String> {
    u.effects.iter().find_map(|e| match e {
        Effect::ReplaceHash(h) => Some(h.clone()),
        _ => None,
    })
}

#[test]
fn animating_a_chosen_posture_keeps_it_chosen() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::PathPreset("cusp".into()), 0.0);
    let other = (s.lab.chosen + 1) % 2;
    update(&mut s, Msg::PathPosture(other), 0.0);
    update(&mut s, Msg::PathAnimate, 0.0);
    assert!(s.lab.pinned && s.lab.chosen == other);
    assert!(s.hash().contains(&format!("pposture={}", other + 1)));
}

#[test]
fn a_drag_selects_without_history_entries_until_release() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::MapDown(1.0, 1.0), 0.0);
    assert!(s.dragging && u.redraw.map);
    assert!(!u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
    let u = update(&mut s, Msg::MapMove(Some((4.0, 3.0))), 1.0);
    assert_eq!((s.man().d3(), s.man().d4()), (4.0, 3.0));
    assert!(!u.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
    assert!(s.hover[0].contains("d3 = 4.000"));
    let u = update(&mut s, Msg::MapUp(Some((4.0, 3.0))), 2.0);
    assert!(!s.dragging);
    assert_eq!(u.effects, vec![Effect::WriteHash("#d3=4&d4=3&r2=1".into())]);
    // a move without the button only hovers
    let u = update(&mut s, Msg::MapMove(Some((1.0, 1.0))), 3.0);
    assert_eq!((s.man().d3(), u.redraw), (4.0, Redraw::TEXTS));
}

#[test]
fn nudges_step_by_one_or_ten_percent_of_the_window() {
    let mut s = PageState::new(0);
    update(
        &mut s,
        Msg::Nudge {
            dx: 1,
            dy: 0,
            big: false,
        },
        0.0,
    );
    assert!((s.man().d3() - 2.05).abs() < 1e-12);
    update(
        &mut s,
        Msg::Nudge {
            dx: 0,
            dy: -1,
            big: true,
        },
        0.0,
    );
    assert!((s.man().d4() - 1.0).abs() < 1e-12);
    // the keyboard has no hover: the read-out names the new selection and
    // its class (WT3 by `ortho3r classify 2.05 1 1`)
    assert_eq!(s.hover[0], "d3 = 2.050, d4 = 1.000: WT3");
}

#[test]
fn the_overlay_runs_in_workers_and_drops_stale_replies() {
    let mut s = PageState::new(2);
    let u = update(&mut s, Msg::Overlay(Some(MapIndex::KinvMax)), 0.0);
    let jobs = posts(&u);
    let in_flight = crate::model::dealer::IN_FLIGHT as usize;
    let coarse_jobs = crate::model::dealer::COARSE_JOBS as usize;
    let coarse = s.overlay.as_ref().unwrap().coarse;
    assert_eq!(
        jobs.len(),
        2 * coarse_jobs,
        "each worker gets its share of the coarse level at once"
    );
    assert_eq!(
        jobs.iter().map(|(_, j)| j.pixels.len() / 2).sum::<usize>(),
        coarse,
        "the whole coarse level"
    );
    for k in 0..2 {
        assert_eq!(jobs.iter().filter(|(w, _)| *w == k).count(), coarse_jobs);
    }
    assert!(u.redraw.map);
    // (a cancelled map's replies: see the next test)
    // an export of the map now would say it is not finished
    let progress_note = |s: &PageState| {
        crate::model::panels::export_legend(crate::model::panels::Panel::Map, s)
            .1
            .iter()
            .any(|(t, _)| t.starts_with("map in progress: 0 %"))
    };
    assert!(progress_note(&s));
    let legend = crate::model::panels::export_legend(crate::model::panels::Panel::Map, &s).1;
    assert!(legend[0].0.ends_with("= …"), "no values yet: {legend:?}");
    // the real answers fill the map; each answer posts the next job to the
    // worker that answered (or to both when a level completes), never more
    // than IN_FLIGHT at a time
    let mut pending: Vec<(usize, Job)> = jobs;
    let mut t = 10.0;
    let mut both = 0;
    while let Some((k, job)) = pending.pop() {
        t += 1.0;
        let u = update(
            &mut s,
            Msg::Worker(k, crate::model::overlay::answer(&job)),
            t,
        );
        let posted = posts(&u);
        pending.extend(posted.iter().cloned());
        for (worker, job) in &posted {
            assert!(
                job.start >= coarse,
                "the coarse level went out at the start"
            );
            assert!(
                pending.iter().filter(|(w, _)| w == worker).count() <= in_flight,
                "worker {worker} has more than {in_flight} jobs"
            );
        }
        both += usize::from(posted.len() >= 2);
    }
    assert!(both >= 1, "a completed level wakes the idle worker");
    let o = s.overlay.as_ref().unwrap();
    assert!(o.done() && o.plan.values.iter().all(|v| v.is_finite()));
    assert!(o.status().starts_with("done in"));
    assert!(
        !progress_note(&s),
        "a finished map exports without the note"
    );
    // the hover shows the map's value at the pixel, to the map's accuracy
    let (d3, d4) = (2.0, 1.5);
    let direct = MapIndex::KinvMax.value(d3, d4, s.man().r2());
    update(&mut s, Msg::MapMove(Some((d3, d4))), t);
    let shown: f64 = s.hover[0]
        .split("≈ ")
        .nth(1)
        .and_then(|v| v.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no map value in {:?}", s.hover[0]));
    assert!(s.hover[0].ends_with("(map)"), "{}", s.hover[0]);
    assert!(
        (shown - direct).abs() < 0.03,
        "{shown} vs {direct} (one pixel away at most)"
    );
    // changing r2 restarts it with a new generation
    let gen = s.gen;
    let u = update(&mut s, Msg::R2Slider("2".into()), t);
    assert_eq!(s.gen, gen + 1);
    assert_eq!(
        u.effects
            .iter()
            .filter(|e| matches!(e, Effect::Post { .. }))
            .count(),
        2 * coarse_jobs
    );
    assert!(!s.overlay.as_ref().unwrap().done());
    // the hover shows the value where it is computed
    update(&mut s, Msg::Overlay(None), t);
    assert!(s.overlay.is_none());
}

#[test]
fn a_wheel_step_restarts_the_overlay_once_and_the_status_clears_when_off() {
    let mut s = PageState::new(2);
    update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0);
    let gen = s.gen;
    // an awkward zoom factor: the window has more decimals than the hash
    let u = update(&mut s, Msg::Zoom(2.123456, 1.654321, 0.8123), 1.0);
    assert_eq!(s.gen, gen + 1);
    let hash = hash_of(&u).expect("the zoom is written to the hash");
    // the browser's hashchange brings the written hash back: the same view
    update(&mut s, Msg::Hash(hash), 2.0);
    assert_eq!(s.gen, gen + 1, "no second restart for the same window");
    // at the zoom limit a wheel step changes nothing, and restarts nothing
    let mut deep = PageState::new(2);
    update(&mut deep, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0);
    update(
        &mut deep,
        Msg::Hash("#d3=2&d4=1.5&r2=1&ov=kinv-mean&win=2,2.01,1.5,1.51".into()),
        0.0,
    );
    let g = deep.gen;
    let w = deep.window;
    assert_eq!(
        update(&mut deep, Msg::Zoom(2.005, 1.505, 0.8), 1.0),
        Update::default()
    );
    assert_eq!((deep.gen, deep.window), (g, w));
    assert!(s.overlay.is_some());
    // the legend's top before any value arrived
    let texts = crate::model::readouts::texts(&s);
    let top = texts.iter().find(|(id, _)| *id == "overlay-max").unwrap();
    assert_eq!(top.1, "…");
    update(&mut s, Msg::Overlay(None), 3.0);
    let texts = crate::model::readouts::texts(&s);
    assert!(texts
        .iter()
        .any(|(id, t)| *id == "overlay-status" && t.is_empty()));
}

#[test]
fn a_restart_waits_for_the_workers_and_a_failed_job_stops_the_map_with_a_message() {
    let coarse_jobs = crate::model::dealer::COARSE_JOBS as usize;
    let mut s = PageState::new(2);
    let first = posts(&update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0));
    assert_eq!(first.len(), 2 * coarse_jobs);
    // another index at once: the workers still hold the first map's jobs,
    // so the new map's jobs wait for their answers instead of piling up
    let u = update(&mut s, Msg::Overlay(Some(MapIndex::Prop4)), 1.0);
    assert!(
        posts(&u).is_empty(),
        "nothing queued behind the cancelled jobs"
    );
    let (k, old) = &first[0];
    let u = update(
        &mut s,
        Msg::Worker(*k, crate::model::overlay::answer(old)),
        2.0,
    );
    let next = posts(&u);
    assert_eq!(next.len(), 1, "the freed slot goes to the new map");
    assert_eq!(next[0].0, *k);
    assert_eq!(next[0].1.index, MapIndex::Prop4);
    assert_eq!(
        s.overlay.as_ref().unwrap().received,
        0,
        "the stale values are dropped"
    );
    assert!(!u.redraw.map && !u.redraw.texts);
    // the new map's job fails in the worker: the map stops, the page says
    // why, the selection stays
    let man = s.man();
    let mut r = crate::model::overlay::answer(&next[0].1);
    r.values = Err("unreachable executed".into());
    let u = update(&mut s, Msg::Worker(*k, r), 3.0);
    assert!(u.redraw.texts && u.redraw.map && posts(&u).is_empty());
    let o = s.overlay.as_ref().unwrap();
    assert!(o.status().starts_with("stopped at"), "{}", o.status());
    assert!(s.error.contains("unreachable executed"), "{}", s.error);
    let legend = crate::model::panels::export_legend(crate::model::panels::Panel::Map, &s).1;
    assert!(
        legend.iter().any(|(t, _)| t.starts_with("map stopped at")),
        "{legend:?}"
    );
    assert_eq!(s.man(), man);
    // later replies give the stopped map no more work
    let (k2, old2) = &first[1];
    let u = update(
        &mut s,
        Msg::Worker(*k2, crate::model::overlay::answer(old2)),
        4.0,
    );
    assert!(posts(&u).is_empty());
    // choosing the overlay again starts afresh (with the slots still free)
    update(&mut s, Msg::Overlay(None), 5.0);
    let u = update(&mut s, Msg::Overlay(Some(MapIndex::Prop4)), 6.0);
    assert!(!posts(&u).is_empty());
    assert!(!s.overlay.as_ref().unwrap().status().starts_with("stopped"));
    // an unreadable reply stops the map too
    let u = update(
        &mut s,
        Msg::WorkerGarbled {
            worker: 0,
            error: "a worker reply: expected value".into(),
        },
        7.0,
    );
    assert!(u.redraw.texts);
    assert!(s
        .overlay
        .as_ref()
        .unwrap()
        .status()
        .contains("expected value"));
    // a worker whose script stopped: the map says so, the next maps go to
    // the other worker, and with none left the overlays are off
    update(&mut s, Msg::Overlay(None), 8.0);
    s.map_load = vec![0, 0];
    update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 9.0);
    update(&mut s, Msg::WorkerDied(0), 10.0);
    assert!(s.overlay.as_ref().unwrap().status().starts_with("stopped"));
    assert!(s.error.contains("reload the page"), "{}", s.error);
    s.map_load[1] = 0;
    update(&mut s, Msg::Overlay(None), 11.0);
    let u = update(&mut s, Msg::Overlay(Some(MapIndex::Prop4)), 12.0);
    let to = posts(&u);
    assert!(
        !to.is_empty() && to.iter().all(|(w, _)| *w == 1),
        "only the live worker"
    );
    update(&mut s, Msg::WorkerDied(1), 13.0);
    update(&mut s, Msg::Overlay(None), 14.0);
    update(&mut s, Msg::Overlay(Some(MapIndex::KinvMax)), 15.0);
    assert!(s.overlay.is_none());
    assert!(
        s.error.contains("web workers are unavailable"),
        "{}",
        s.error
    );
    // the status line says so too (the error line clears with the next hash)
    let texts = crate::model::readouts::texts(&s);
    assert!(texts
        .iter()
        .any(|(id, t)| *id == "overlay-status" && t.starts_with("web workers are unavailable")));
}

#[test]
fn animation_ticks_redraw_only_the_manipulator_panels() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::PostureChange, 0.0);
    assert!(u.effects.contains(&Effect::StartTimer));
    assert!(s.posture_msg.starts_with("Cuspidal"));
    let mut ticks = 0;
    loop {
        let u = update(&mut s, Msg::AnimTick, 0.0);
        assert!(!u.redraw.map, "an animation tick never redraws the map");
        assert!(u.redraw.section && u.redraw.joint && u.redraw.arm);
        ticks += 1;
        if u.effects.contains(&Effect::StopTimer) {
            break;
        }
        assert!(ticks < 1000);
    }
    assert_eq!(s.postures().len(), 2);
    // a non-cuspidal manipulator explains why not
    update(&mut s, Msg::Hash("#d3=2.234&d4=0.119&r2=1".into()), 0.0);
    let u = update(&mut s, Msg::PostureChange, 0.0);
    assert!(s.posture_msg.starts_with("Not cuspidal") && u.effects.is_empty());
}

#[test]
fn a_section_click_lists_the_solutions_and_hovers_count_them() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    assert_eq!(u.redraw, Redraw::MANIPULATOR);
    let p = s.picked.as_ref().unwrap();
    assert_eq!(p.solutions.count(), 4);
    assert_eq!(s.postures().len(), 4);
    update(&mut s, Msg::SectionHover(Some((2.2, 0.3))), 0.0);
    assert!(s.hover[1].ends_with("4 inverse solutions"));
    update(&mut s, Msg::JointHover(Some((0.1, 0.2))), 0.0);
    assert!(s.hover[2].contains("aspect") && s.hover[2].contains("K⁻¹"));
    // selecting another manipulator clears the clicked point
    update(&mut s, apply("3", "1.7", "1"), 0.0);
    assert!(s.picked.is_none());
}

#[test]
fn reselecting_the_same_manipulator_only_writes_the_hash() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 0.0);
    assert_eq!(u.redraw, Redraw::TEXTS);
    assert!(u.effects.is_empty());
}

#[test]
fn a_design_study_runs_in_workers_selects_and_lives_in_the_hash() {
    use crate::model::design::answer;
    let mut s = PageState::new(2);
    let text = QueryText {
        maximize: "kinv_mean".into(),
        minimize: "length".into(),
        d3: "0.5:3".into(),
        d4: "0.5:3".into(),
        r2: "1:1".into(),
        ..QueryText::default()
    };
    // a bad query is explained in the panel, nothing runs
    let bad = QueryText {
        d3: "3:1".into(),
        ..text.clone()
    };
    let u = update(&mut s, Msg::DesignRun(bad), 0.0);
    assert!(s.design_error.contains("d3 range") && s.design.is_none());
    assert!(u.effects.is_empty());
    // the real one posts a job to each worker and writes the hash
    let u = update(&mut s, Msg::DesignRun(text), 0.0);
    assert!(s.design_error.is_empty());
    let hash = hash_of(&u).unwrap();
    assert!(
        hash.contains("&dmax=kinv_mean&dmin=length") && hash.contains("dr2=1:1"),
        "{hash}"
    );
    let pending = design_posts(u.effects);
    assert_eq!(pending.len(), 2);
    // a reply of an older generation is dropped
    let mut stale = answer(&pending[0].1);
    stale.gen = stale.gen.wrapping_sub(1);
    assert_eq!(
        update(&mut s, Msg::DesignWorker(0, stale), 1.0),
        Update::default()
    );
    let t = answer_designs(&mut s, pending, 1.0);
    let d = s.design.as_ref().unwrap();
    assert!(d.done() && d.front.len() >= 3);
    // picking a design selects it (and keeps the study in the hash)
    let (d3, d4) = (d.front[2].eval.d3, d.front[2].eval.d4);
    let u = update(&mut s, Msg::DesignPick(2), t);
    assert!((s.man().d3() - d3).abs() < 1e-4 && (s.man().d4() - d4).abs() < 1e-4);
    assert_eq!(s.design_selected, Some(2));
    assert!(u.redraw.front && u.redraw.section);
    assert!(u
        .effects
        .iter()
        .any(|e| matches!(e, Effect::WriteHash(h) if h.contains("dmax=kinv_mean"))));
    // the keyboard on the plot: from the selected design, right goes to the
    // next larger x, left back; the ends stay put; Up orders by y
    let pts = crate::model::panels::front_points(&s);
    let xs: Vec<f64> = pts.iter().map(|p| p.x).collect();
    update(
        &mut s,
        Msg::DesignStep {
            vertical: false,
            forward: true,
        },
        t,
    );
    let k = s.design_hover.unwrap();
    let larger: Vec<f64> = xs.iter().copied().filter(|&x| x > xs[2]).collect();
    if larger.is_empty() {
        assert_eq!(k, 2);
    } else {
        let next = larger.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(xs[k], next, "the next design to the right");
    }
    update(
        &mut s,
        Msg::DesignStep {
            vertical: false,
            forward: false,
        },
        t,
    );
    assert_eq!(s.design_hover, Some(2), "left returns");
    for _ in 0..pts.len() + 2 {
        update(
            &mut s,
            Msg::DesignStep {
                vertical: true,
                forward: true,
            },
            t,
        );
    }
    let top = s.design_hover.unwrap();
    assert!(
        pts.iter().all(|p| p.y <= pts[top].y),
        "Up ends at the largest y"
    );
    let texts: std::collections::HashMap<_, _> =
        crate::model::readouts::texts(&s).into_iter().collect();
    assert!(texts["design-hover"].starts_with(&format!(
        "d3 = {:.4}",
        s.design.as_ref().unwrap().front[top].eval.d3
    )));
    // the map marks the front's designs at this r2
    assert_eq!(
        s.design_markers().len(),
        s.design.as_ref().unwrap().front.len()
    );
    // the same hash in a fresh page runs the same study
    let mut other = PageState::new(1);
    let h = s.hash();
    let u = update(&mut other, Msg::Hash(h.clone()), 0.0);
    assert!(other.design.is_some());
    assert_eq!(
        other.design.as_ref().unwrap().search.query,
        s.design.as_ref().unwrap().search.query
    );
    assert!(u
        .effects
        .iter()
        .any(|e| matches!(e, Effect::PostDesign { .. })));
    // and the same hash again does not restart it
    let u = update(&mut other, Msg::Hash(h), 1.0);
    assert!(!u
        .effects
        .iter()
        .any(|e| matches!(e, Effect::PostDesign { .. })));
    // the task disc from the section lands in the query text
    update(&mut s, Msg::TaskDisc(Some((2.0, 0.2, 0.15))), t);
    assert_eq!(s.design_text.task, "2,0.2,0.15");
    assert_eq!(s.task_disc(), Some((2.0, 0.2, 0.15)));
    // cancel: later replies are dropped
    update(&mut other, Msg::DesignCancel, 2.0);
    let job = DesignJob {
        gen: other.design.as_ref().unwrap().gen.wrapping_sub(1),
        start: 0,
        query: other.design.as_ref().unwrap().search.query.clone(),
        points: vec![[1.0, 1.0, 1.0]],
    };
    assert_eq!(
        update(&mut other, Msg::DesignWorker(0, answer(&job)), 3.0),
        Update::default()
    );
}

/// The map jobs an update posts: `(worker, job)`.
fn posts(u: &Update) -> Vec<(usize, Job)> {
    u.effects
        .iter()
        .filter_map(|e| match e {
            Effect::Post { worker, job } => Some((*worker, job.clone())),
            _ => None,
        })
        .collect()
}

fn hash_of(u: &Update) -> Option<String> {
    u.effects.iter().find_map(|e| match e {
        Effect::WriteHash(h) => Some(h.clone()),
        _ => None,
    })
}

#[test]
fn a_path_is_drawn_by_clicks_and_closed_by_a_double_click_on_its_first_point() {
    let mut s = PageState::new(0);
    // without the drawing mode a press does nothing
    let u = update(
        &mut s,
        Msg::PathPress {
            rho: 1.2,
            z: -0.6,
            tol: 0.05,
        },
        0.0,
    );
    assert_eq!(u, Update::default());
    update(&mut s, Msg::PathDraw(true), 0.0);
    // a loop around the cusp at (1.355, -0.505): four clicks
    let pts = [(1.75, -0.5), (1.355, -0.1), (0.95, -0.5), (1.355, -0.9)];
    for (k, &(rho, z)) in pts.iter().enumerate() {
        let u = update(&mut s, Msg::PathPress { rho, z, tol: 0.05 }, 0.0);
        update(&mut s, Msg::PathRelease, 0.0);
        assert_eq!(s.lab.poly.vertices.len(), k + 1);
        assert!(u.redraw.section && u.redraw.joint);
    }
    assert!(s.lab.tracked.is_some(), "tracked from two points on");
    // a double-click on the first point: its presses pick that vertex, then
    // the loop closes
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.751,
            z: -0.5,
            tol: 0.05,
        },
        0.0,
    );
    update(&mut s, Msg::PathRelease, 0.0);
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.751,
            z: -0.5,
            tol: 0.05,
        },
        0.0,
    );
    update(&mut s, Msg::PathRelease, 0.0);
    let u = update(
        &mut s,
        Msg::PathEnd {
            rho: 1.751,
            z: -0.5,
            tol: 0.05,
        },
        0.0,
    );
    assert_eq!(s.lab.poly.vertices.len(), 4);
    assert!(s.lab.poly.closed && s.lab.finished);
    let (_, t) = s.lab.tracked.as_ref().unwrap();
    assert!(t.closed);
    assert!(t.changes_posture(), "{}", t.verdict());
    let h = hash_of(&u).unwrap();
    assert!(
        h.contains("path=1.75,-0.5;1.355,-0.1;0.95,-0.5;1.355,-0.9&pclosed=1"),
        "{h}"
    );
    let texts: std::collections::HashMap<_, _> =
        crate::model::readouts::texts(&s).into_iter().collect();
    assert!(
        texts["path-verdict"].contains("changes posture"),
        "{}",
        texts["path-verdict"]
    );
    assert!(texts["path-branches"].contains("returns as posture #"));
    // the arm view and joint space show the start postures
    assert_eq!(s.postures().len(), 4);
    // a finished path: presses away from it add nothing
    update(
        &mut s,
        Msg::PathPress {
            rho: 3.0,
            z: 1.0,
            tol: 0.05,
        },
        0.0,
    );
    assert_eq!(s.lab.poly.vertices.len(), 4);
    assert!(s.lab.message.contains("finished"));
}

#[test]
fn dragging_a_vertex_retracks_and_the_hash_restores_the_path() {
    let mut s = PageState::new(0);
    update(
        &mut s,
        Msg::PathText {
            text: "2,0.5; 2.05,0.55; 1.97,0.56".into(),
            closed: false,
        },
        0.0,
    );
    update(&mut s, Msg::PathClosed(true), 0.0);
    let before = s.lab.tracked.clone().unwrap().1;
    assert_eq!(before.permutation, vec![Some(0), Some(1), Some(2), Some(3)]);
    update(&mut s, Msg::PathDraw(true), 0.0);
    update(
        &mut s,
        Msg::PathPress {
            rho: 2.05,
            z: 0.55,
            tol: 0.01,
        },
        0.0,
    );
    assert_eq!(s.lab.drag, Some(1));
    let u = update(&mut s, Msg::PathDrag(2.1, 0.6), 0.0);
    assert!(u.redraw.section && u.redraw.joint && u.redraw.arm);
    assert_eq!(s.lab.poly.vertices[1], [2.1, 0.6]);
    let after = s.lab.tracked.clone().unwrap();
    assert_ne!(after.1, before);
    let u = update(&mut s, Msg::PathRelease, 0.0);
    let h = hash_of(&u).unwrap();
    // our own hash coming back changes nothing (the drawing goes on)
    let finished = s.lab.finished;
    let u = update(&mut s, Msg::Hash(h.clone()), 0.0);
    assert_eq!(s.lab.finished, finished);
    assert!(!u.redraw.section);
    // a fresh page from that hash has the same path and tracking
    let mut t = PageState::new(0);
    update(&mut t, Msg::Hash(h.clone()), 0.0);
    assert_eq!(t.lab.poly, s.lab.poly);
    assert_eq!(t.lab.tracked.as_ref().unwrap().1, after.1);
    // the back button to a hash without a path clears it
    update(&mut t, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 0.0);
    assert!(t.lab.tracked.is_none() && t.lab.poly.vertices.is_empty());
    // a bad typed path keeps the last one, with a message
    let kept = s.lab.poly.clone();
    update(
        &mut s,
        Msg::PathText {
            text: "1,2; x,3".into(),
            closed: false,
        },
        0.0,
    );
    assert_eq!(s.lab.poly, kept);
    assert!(s.lab.message.contains("ρ = \"x\""), "{}", s.lab.message);
    update(
        &mut s,
        Msg::PathText {
            text: "-1,0; 2,0".into(),
            closed: false,
        },
        0.0,
    );
    assert!(s.lab.message.contains("ρ must be >= 0"));
    assert_eq!(s.lab.poly, kept);
}

#[test]
fn the_lab_chooses_the_posture_that_changes_and_says_what_it_became() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::PathPreset("cusp".into()), 0.0);
    let t = s.lab.tracked.clone().unwrap().1;
    // nobody chose: the lab's choice is a posture that comes back as another
    let k = s.lab.chosen;
    let j = t.permutation[k].expect("it goes round");
    assert_ne!(j, k, "{}", t.verdict());
    assert!(
        !hash_of(&u).unwrap().contains("pposture"),
        "the default is not written"
    );
    // the verdict says the key fact first
    assert!(
        t.verdict()
            .starts_with("repeating this loop changes posture: after one turn posture #"),
        "{}",
        t.verdict()
    );
    update(&mut s, Msg::PathAnimate, 0.0);
    let (_, moving) = crate::model::panels::arm_postures(&s);
    assert!(
        moving.contains(&format!("comes back as posture #{}", j + 1)),
        "{moving}"
    );
    for _ in 0..400 {
        update(&mut s, Msg::AnimTick, 0.0);
    }
    assert!(s.anim.is_none());
    let (shown, arrived) = crate::model::panels::arm_postures(&s);
    assert_eq!(
        arrived,
        format!(
            "posture #{} → #{}: one turn changed the posture, without a singularity",
            k + 1,
            j + 1
        )
    );
    assert_eq!(shown.len(), 1);
    // choosing the same posture by hand pins it in the URL
    let u = update(&mut s, Msg::PathPosture(k), 0.0);
    assert!(hash_of(&u)
        .unwrap()
        .contains(&format!("pposture={}", k + 1)));
    // a URL without pposture gets the lab's choice back
    let mut other = PageState::new(0);
    let h = format!("#d3=2&d4=1.5&r2=1&{}", {
        let mut l = s.lab.clone();
        l.pinned = false;
        l.hash()
    });
    update(&mut other, Msg::Hash(h), 0.0);
    assert_eq!(other.lab.chosen, k);
}

#[test]
fn presets_animation_and_the_non_cuspidal_comparison() {
    let mut s = PageState::new(0);
    let u = update(&mut s, Msg::PathPreset("cusp".into()), 0.0);
    assert!(hash_of(&u).unwrap().contains("pclosed=1"));
    let t = s.lab.tracked.clone().unwrap().1;
    assert!(t.changes_posture());
    // a preset this manipulator lacks: a message, the path kept
    update(&mut s, Msg::PathPreset("node".into()), 0.0);
    assert!(s.lab.message.contains("no node"));
    assert_eq!(s.lab.tracked.as_ref().unwrap().1, t);
    // choose the posture that changes and animate it
    let k = t
        .branches
        .iter()
        .find(|b| matches!(t.permutation[b.branch], Some(j) if j != b.branch && b.start_i == 0))
        .unwrap()
        .branch;
    let u = update(&mut s, Msg::PathPosture(k), 0.0);
    assert!(hash_of(&u)
        .unwrap()
        .contains(&format!("pposture={}", k + 1)));
    let u = update(&mut s, Msg::PathAnimate, 0.0);
    assert!(u.effects.contains(&Effect::StartTimer));
    let frames = s.anim.as_ref().unwrap().path.len();
    assert_eq!(frames, t.branches[k].trace.len());
    assert_eq!(s.lab.animated, Some(k));
    for _ in 0..400 {
        update(&mut s, Msg::AnimTick, 0.0);
    }
    assert!(s.anim.is_none());
    // the last posture shown is the posture it returns as
    let j = t.permutation[k].unwrap();
    let last = s.posture_pair[0];
    assert!(ortho3r_core::path::joint_distance(last, t.start_postures()[j]) < 1e-9);
    // compare: a non-cuspidal manipulator, the same path, no posture change
    let (d3, d4, r2) = (s.man().d3(), s.man().d4(), s.man().r2());
    let path = s.lab.poly.clone();
    update(&mut s, Msg::PathCompare, 0.0);
    assert_eq!(s.sel.geometry.cusps, 0);
    assert_eq!(s.lab.poly, path);
    let t2 = &s.lab.tracked.as_ref().unwrap().1;
    assert!(!t2.changes_posture(), "{}", t2.verdict());
    let texts: std::collections::HashMap<_, _> =
        crate::model::readouts::texts(&s).into_iter().collect();
    assert!(texts["path-compare"].starts_with("Back to (2, 1.5, 1)"));
    // the message says why this one
    let msg = &texts["path-msg"];
    assert!(
        msg.contains("nearest non-cuspidal") && msg.contains("r2 = 1"),
        "{msg}"
    );
    assert!(msg.contains("reaches every point of the path"), "{msg}");
    let dist = (s.man().d3() - d3).hypot(s.man().d4() - d4);
    assert!(msg.contains(&format!("{dist:.2} away")), "{msg}");
    // again: back
    update(&mut s, Msg::PathCompare, 0.0);
    assert_eq!((s.man().d3(), s.man().d4(), s.man().r2()), (d3, d4, r2));
    assert!(s.lab.tracked.as_ref().unwrap().1.changes_posture());
    assert!(s.lab.message.is_empty(), "{}", s.lab.message);
    // clear
    update(&mut s, Msg::PathClear, 0.0);
    assert!(s.lab.tracked.is_none());
}

#[test]
fn two_quick_clicks_at_two_places_are_not_a_double_click() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::PathDraw(true), 0.0);
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.7,
            z: -0.5,
            tol: 0.02,
        },
        0.0,
    );
    update(&mut s, Msg::PathRelease, 0.0);
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.3,
            z: -0.1,
            tol: 0.02,
        },
        0.0,
    );
    update(&mut s, Msg::PathRelease, 0.0);
    // the browser's dblclick after two presses at two places: ignored
    update(
        &mut s,
        Msg::PathEnd {
            rho: 1.3,
            z: -0.1,
            tol: 0.02,
        },
        0.0,
    );
    assert!(!s.lab.finished);
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.0,
            z: -0.5,
            tol: 0.02,
        },
        0.0,
    );
    assert_eq!(s.lab.poly.vertices.len(), 3);
    // a real double-click: the second press picks the vertex just placed
    update(&mut s, Msg::PathRelease, 0.0);
    update(
        &mut s,
        Msg::PathPress {
            rho: 1.001,
            z: -0.5,
            tol: 0.02,
        },
        0.0,
    );
    update(&mut s, Msg::PathRelease, 0.0);
    update(
        &mut s,
        Msg::PathEnd {
            rho: 1.001,
            z: -0.5,
            tol: 0.02,
        },
        0.0,
    );
    assert!(s.lab.finished && !s.lab.poly.closed);
    assert_eq!(s.lab.poly.vertices.len(), 3);
}

#[test]
fn the_posture_button_uses_the_clicked_point() {
    use ortho3r_core::kinematics::forward;
    let mut s = PageState::new(0);
    // a point of the 4-solution region of (2, 1.5, 1), well away from the cusps
    update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    assert_eq!(s.picked.as_ref().unwrap().solutions.count(), 4);
    update(&mut s, Msg::PostureChange, 0.0);
    assert!(
        s.posture_msg
            .contains("of the clicked point (ρ, z) = (2.200, 0.300)"),
        "{}",
        s.posture_msg
    );
    let a = s.anim.as_ref().unwrap();
    // both ends reach the clicked point (an independent forward check)
    for q in [a.path[0], *a.path.last().unwrap()] {
        let p = forward(&s.man(), q);
        assert!((p[0].hypot(p[1]) - 2.2).abs() < 1e-9 && (p[2] - 0.3).abs() < 1e-9);
    }
    // the moving arm has the colour of the posture it starts from; at the
    // end the clicked point's postures are back, the hash keeps the point
    let first = s.lab.animated.expect("coloured");
    assert!(s.posture_msg.contains(&format!("postures #{}", first + 1)));
    for _ in 0..400 {
        update(&mut s, Msg::AnimTick, 0.0);
    }
    assert!(s.anim.is_none() && s.lab.animated.is_none());
    assert_eq!(s.postures().len(), 4);
    assert!(s.hash().contains("pick=2.2,0.3"));
    // a point with only 2 solutions (one per aspect): said so, then a point near a cusp
    let mut s = PageState::new(0);
    update(&mut s, Msg::SectionClick(1.0, 2.5), 0.0);
    assert_eq!(s.picked.as_ref().unwrap().solutions.count(), 2);
    update(&mut s, Msg::PostureChange, 0.0);
    assert!(
        s.posture_msg
            .starts_with("The clicked point (1.000, 2.500) has no two postures in one aspect"),
        "{}",
        s.posture_msg
    );
    assert!(s.anim.is_some());
}

#[test]
fn the_hash_keeps_the_overlay_the_zoom_the_heat_map_and_the_clicked_point() {
    let mut s = PageState::new(2);
    update(&mut s, Msg::Overlay(Some(MapIndex::KinvMax)), 0.0);
    update(&mut s, Msg::Zoom(2.0, 1.5, 0.5), 0.0);
    update(&mut s, Msg::Heat(true), 0.0);
    let u = update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    let h = hash_of(&u).unwrap();
    assert!(
        h.starts_with("#d3=2&d4=1.5&r2=1&ov=kinv-max&win=1,3.5,0.75,3.25&heat=1&pick=2.2,0.3"),
        "{h}"
    );
    // our own hash coming back changes nothing
    let gen = s.gen;
    let u = update(&mut s, Msg::Hash(h.clone()), 0.0);
    assert_eq!(s.gen, gen, "no overlay restart");
    assert!(!u.redraw.map && !u.redraw.section);
    // a fresh page from the link shows the same view
    let mut t = PageState::new(2);
    update(&mut t, Msg::Hash(h.clone()), 0.0);
    assert_eq!(t.overlay_choice, Some(MapIndex::KinvMax));
    assert_eq!(t.window, s.window);
    assert!(t.heat);
    assert_eq!(t.picked.as_ref().unwrap().solutions.count(), 4);
    assert_eq!(t.hash(), h);
    // the back button to the plain manipulator restores the default view
    update(&mut t, Msg::Hash("#d3=2&d4=1.5&r2=1".into()), 0.0);
    assert_eq!(t.window, Window::DEFAULT);
    assert!(t.overlay_choice.is_none() && !t.heat && t.picked.is_none());
}

#[test]
fn a_selection_off_the_map_or_beyond_the_slider_is_noted() {
    let mut s = PageState::new(0);
    assert_eq!(s.map_note(), "");
    update(&mut s, apply("2", "50", "10"), 0.0);
    let n = s.map_note();
    assert!(
        n.contains("outside the map's window") && n.contains("r2 = 10 is beyond the slider"),
        "{n}"
    );
}

#[test]
fn the_tour_sets_each_step_and_can_be_left_anywhere() {
    let mut s = PageState::new(2);
    let u = update(&mut s, Msg::Tour(Some(0)), 0.0);
    assert_eq!(s.tour, Some(0));
    assert!(hash_of(&u).unwrap().ends_with("&tour=1"));
    for k in 1..crate::model::tour::STEPS.len() {
        let u = update(&mut s, Msg::Tour(Some(k)), 0.0);
        let h = hash_of(&u).unwrap();
        assert!(h.ends_with(&format!("tour={}", k + 1)), "{h}");
        // the hash coming back changes nothing
        let again = update(&mut s, Msg::Hash(h), 0.0);
        assert!(!again.redraw.map || k == 7, "step {k}");
        assert_eq!(s.tour, Some(k));
        match k {
            2 => assert_eq!(s.picked.as_ref().unwrap().solutions.count(), 4),
            3 => {
                assert!(s.anim.is_some(), "step 4 animates");
                assert!(
                    s.posture_msg.contains("of the clicked point"),
                    "{}",
                    s.posture_msg
                );
            }
            4 => {
                assert!(s.sel.geometry.cavity && s.sel.geometry.nodes == 2);
                assert_eq!(s.sel.class.wt.label(), "WT2");
            }
            7 => assert_eq!(s.overlay_choice, Some(MapIndex::KinvMean)),
            9 => assert!(s.lab.tracked.as_ref().unwrap().1.changes_posture()),
            10 => {
                let g = s
                    .general
                    .as_ref()
                    .expect("step 11: a robot outside the family");
                assert!(g.scene.geometry.cuspidal && g.twist.alpha3 == 87.0);
            }
            _ => {}
        }
    }
    // leaving keeps the step's state
    let man = s.man();
    let u = update(&mut s, Msg::Tour(None), 0.0);
    assert_eq!(s.tour, None);
    assert!(!hash_of(&u).unwrap().contains("tour="));
    assert_eq!(s.man(), man);
    assert!(s.general.is_some(), "the twisted robot stays");
    // a deep link to a step
    let mut t = PageState::new(2);
    update(&mut t, Msg::Hash("#tour=5".into()), 0.0);
    assert_eq!(t.tour, Some(4));
    assert_eq!((t.man().d3(), t.man().d4()), (3.0, 0.5));
    assert_eq!(t.error, "");
}

#[test]
fn the_keyboard_picks_section_points_and_reads_joint_space() {
    let mut s = PageState::new(0);
    let rm = s.man().rho_max();
    update(
        &mut s,
        Msg::SectionNudge {
            dx: 1,
            dy: 0,
            big: false,
        },
        0.0,
    );
    let p = s.picked.as_ref().unwrap().point;
    assert!((p.0 - 0.51 * rm).abs() < 1e-3 && p.1 == 0.0, "{p:?}");
    update(
        &mut s,
        Msg::SectionNudge {
            dx: 0,
            dy: 1,
            big: true,
        },
        0.0,
    );
    let q = s.picked.as_ref().unwrap().point;
    assert!((q.1 - 0.1 * rm).abs() < 1e-3);
    update(
        &mut s,
        Msg::JointNudge {
            dx: -1,
            dy: 0,
            big: true,
        },
        0.0,
    );
    assert!(
        s.hover[2].starts_with("θ2 = -10.0°, θ3 = 0.0°: aspect"),
        "{}",
        s.hover[2]
    );
}

#[test]
fn every_canvas_is_described() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    let l: std::collections::HashMap<_, _> = crate::model::readouts::canvas_labels(&s)
        .into_iter()
        .collect();
    assert!(
        l["section"].contains("4 cusps, 0 nodes") && l["section"].contains("4 inverse solutions")
    );
    assert!(l["param-map"].contains("topology WT3"));
    assert!(l["joint-space"].contains("2 aspects"));
    assert!(l["arm"].contains("4 postures"));
}

#[test]
fn a_fixed_colour_scale_compares_r2_and_lives_in_the_hash() {
    let mut s = PageState::new(2);
    update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 0.0);
    let u = update(&mut s, Msg::FixedScale(true), 0.0);
    assert!(u.redraw.map);
    assert_eq!(s.overlay_range(), (0.0, 1.0));
    assert!(hash_of(&u).unwrap().contains("scale=fixed"));
    update(&mut s, Msg::FixedScale(false), 0.0);
    // without values yet the relative scale is its floor, never 0–0
    assert!(s.overlay_range().1 > 0.0);
}

#[test]
fn exported_panels_carry_their_parameters_and_legend() {
    let mut s = PageState::new(0);
    let svg = crate::model::panels::svg_with_legend(crate::model::panels::Panel::Map, &s, 640, 520)
        .unwrap();
    assert!(svg.contains("(d3, d4, r2) = (2, 1.5, 1), WT3"));
    assert!(
        svg.contains("WT9 (0 cusps, 2 nodes)") && svg.contains("WT2 (4 cusps, 2 nodes; cavity)")
    );
    update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    let svg =
        crate::model::panels::svg_with_legend(crate::model::panels::Panel::Section, &s, 340, 620)
            .unwrap();
    assert!(svg.contains("workspace half-section") && svg.contains("4 solutions"));
    // one well-formed document (a single root element)
    assert_eq!(
        svg.matches("<svg").count(),
        1,
        "{}",
        svg.chars().rev().take(200).collect::<String>()
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    // the strip is below the panel: the document is taller than the panel
    let h: u32 = svg
        .split("height=\"")
        .nth(1)
        .and_then(|t| t.split('"').next())
        .and_then(|t| t.parse().ok())
        .unwrap();
    assert!(h > 620, "{h}");
}

#[test]
fn a_rejected_length_field_is_marked_until_a_valid_apply() {
    let mut s = PageState::new(0);
    update(&mut s, apply("abc", "1.5", "1"), 0.0);
    assert_eq!(s.invalid, Some("d3"));
    update(&mut s, apply("2", "-1", "1"), 0.0);
    assert_eq!(s.invalid, Some("d4"), "{}", s.error);
    update(&mut s, apply("2", "1.5", "1"), 0.0);
    assert_eq!(s.invalid, None);
    assert_eq!(s.error, "");
}

#[test]
fn a_slider_drag_is_one_history_entry() {
    let mut s = PageState::new(0);
    let u1 = update(&mut s, Msg::R2Slider("1.1".into()), 10_000.0);
    assert!(
        u1.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))),
        "the first step adds an entry"
    );
    let u2 = update(&mut s, Msg::R2Slider("1.2".into()), 10_050.0);
    assert!(u2
        .effects
        .iter()
        .any(|e| matches!(e, Effect::ReplaceHash(h) if h.contains("r2=1.2"))));
    assert!(!u2.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
    let u3 = update(
        &mut s,
        Msg::Nudge {
            dx: 1,
            dy: 0,
            big: false,
        },
        10_900.0,
    );
    assert!(u3
        .effects
        .iter()
        .any(|e| matches!(e, Effect::ReplaceHash(_))));
    // a pause: the next step is a new entry
    let u4 = update(&mut s, Msg::R2Slider("1.3".into()), 13_000.0);
    assert!(u4.effects.iter().any(|e| matches!(e, Effect::WriteHash(_))));
}

#[test]
fn compare_without_a_path_says_why_that_manipulator() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::PathCompare, 0.0);
    assert_eq!(s.sel.geometry.cusps, 0);
    let msg = &s.lab.message;
    assert!(
        msg.contains("nearest non-cuspidal") && msg.contains("draw a path"),
        "{msg}"
    );
    // another manipulator, chosen otherwise: the message was about the last one
    update(
        &mut s,
        Msg::Apply {
            d3: "3".into(),
            d4: "1.7".into(),
            r2: "1".into(),
            twist: Default::default(),
            limits: Default::default(),
        },
        0.0,
    );
    assert_eq!(s.man().d3(), 3.0);
    assert!(s.lab.message.is_empty(), "{}", s.lab.message);
}

#[test]
fn a_design_study_of_a_twisted_robot_designs_robots_of_its_twists() {
    let mut s = PageState::new(2);
    let twisted = Msg::Apply {
        d3: "2".into(),
        d4: "1.5".into(),
        r2: "1".into(),
        twist: ["-90".into(), "87".into(), "0".into()],
        limits: Default::default(),
    };
    update(&mut s, twisted, 0.0);
    assert!(s.general.is_some());
    let line = crate::model::design_form::studied_robots(&s.twist);
    assert!(
        line.contains("α3 = 87°") && line.contains("no margin"),
        "{line}"
    );
    let text = QueryText {
        maximize: "kinv_mean".into(),
        minimize: "length".into(),
        cuspidal: "yes".into(),
        d3: "1.8:2.4".into(),
        d4: "1.2:1.8".into(),
        r2: "1:1".into(),
        ..QueryText::default()
    };
    // a topology is the family's word: refused with a sentence saying so
    let wt = QueryText {
        wt: "WT3".into(),
        ..text.clone()
    };
    update(&mut s, Msg::DesignRun(wt), 0.0);
    assert!(
        s.design_error.contains("family") && s.design.is_none(),
        "{}",
        s.design_error
    );
    let u = update(&mut s, Msg::DesignRun(text), 0.0);
    assert!(s.design_error.is_empty(), "{}", s.design_error);
    let pending = design_posts(u.effects);
    // the workers are told the twists (in radians)
    let tw = pending[0].1.query.twists.unwrap();
    assert!((tw.alpha3.to_degrees() - 87.0).abs() < 1e-12 && tw.r3 == 0.0);
    let t = answer_designs(&mut s, pending, 1.0);
    let d = s.design.as_ref().unwrap();
    assert!(d.done() && !d.front.is_empty());
    assert!(d
        .front
        .iter()
        .all(|r| r.eval.wt.is_none() && r.eval.cuspidal));
    let (d3, d4) = (d.front[0].eval.d3, d.front[0].eval.d4);
    // back to the family's twists, then a pick: the design is a robot of
    // the study's twists, not the family's
    update(&mut s, Msg::Family, t);
    assert!(s.general.is_none());
    update(&mut s, Msg::DesignPick(0), t);
    assert_eq!(
        (s.twist.alpha2, s.twist.alpha3, s.twist.r3),
        (-90.0, 87.0, 0.0)
    );
    assert!((s.man().d3() - d3).abs() < 1e-4 && (s.man().d4() - d4).abs() < 1e-4);
    let g = s.general.as_ref().expect("the general robot is shown");
    assert!(g.scene.geometry.cusps > 0);
    s.design_hover = Some(0);
    let texts = crate::model::readouts::texts(&s);
    let hover = &texts
        .iter()
        .find(|(id, _)| *id == "design-hover")
        .unwrap()
        .1;
    assert!(
        hover.contains(": cuspidal") && !hover.contains("WT"),
        "{hover}"
    );
}
