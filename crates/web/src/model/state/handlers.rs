//! What each message does to the state (the bodies of [`super::update`]).

use super::*;

pub(super) fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

pub(super) fn reject(s: &mut PageState, e: String) -> Update {
    s.error = format!("{e} — keeping the last valid manipulator");
    Update::texts()
}

pub(super) fn write_hash(s: &PageState) -> Update {
    Update {
        redraw: Redraw::default(),
        effects: vec![Effect::WriteHash(s.hash())],
    }
}

pub(super) fn hover_map(s: &mut PageState, p: Option<(f64, f64)>) -> Update {
    s.hover[0] = match p {
        Some((d3, d4)) => match Manipulator::new(d3, d4, s.man().r2()) {
            Ok(m) => {
                let wt = ortho3r_core::classify::classify(&m).wt.label();
                let value = s.overlay.as_ref().and_then(|o| {
                    let ov = ortho3r_plot::param_map::Overlay {
                        grid: &o.plan.grid,
                        values: &o.plan.values,
                        range: s.overlay_range(),
                    };
                    ov.value_at(d3, d4).map(|v| (o.plan.index.label(), v))
                });
                match value {
                    Some((label, v)) => {
                        // the map's value at the pixel (nearest cell; the
                        // read-outs give the selection's exact value)
                        format!("d3 = {d3:.3}, d4 = {d4:.3}: {wt}, {label} ≈ {v:.3} (map)")
                    }
                    None => format!("d3 = {d3:.3}, d4 = {d4:.3}: {wt}"),
                }
            }
            Err(_) => String::new(),
        },
        None => String::new(),
    };
    Update::texts()
}

pub(super) fn stop_anim(s: &mut PageState) -> Vec<Effect> {
    s.lab.animated = None;
    if s.anim.take().is_some() {
        vec![Effect::StopTimer]
    } else {
        vec![]
    }
}
