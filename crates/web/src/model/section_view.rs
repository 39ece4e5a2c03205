//! The section's zoom: a window `(ρ range, z range)` of the half-section,
//! or the whole workspace. The wheel, a pinch and the zoom buttons scale
//! the window shown about a point; zooming out past the whole workspace
//! returns to it. The URL keeps a zoomed window as `swin=ρ0,ρ1,z0,z1`.
//! A new manipulator shows its whole workspace again.

/// `(ρ range, z range)`, in units of d2.
pub type Window2 = ((f64, f64), (f64, f64));

/// The deepest zoom, in times the whole workspace's span.
pub const MAX_ZOOM: f64 = 400.0;

/// The section's view: `window` `None` shows the whole workspace.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionView {
    /// The window when zoomed.
    pub window: Option<Window2>,
    /// The ρ span of the whole workspace's view (as drawn when the zoom
    /// started: the panel widens one range to keep circles round).
    pub whole_span: f64,
}

impl SectionView {
    /// The view after scaling the window `current` (the one drawn) by
    /// `factor` (> 1 zooms out, < 1 in) about `at` (`None`: its centre).
    /// A window as wide as the whole workspace's view is the whole
    /// workspace; none narrower than `1 / MAX_ZOOM` of it is made.
    pub fn zoom(&self, current: Window2, at: Option<(f64, f64)>, factor: f64) -> SectionView {
        let ((r0, r1), (z0, z1)) = current;
        let whole = match self.window {
            None => r1 - r0,
            Some(_) => self.whole_span,
        };
        let f = if factor.is_finite() && factor > 0.0 {
            factor
        } else {
            1.0
        };
        let span = (r1 - r0) * f;
        if whole.is_nan() || whole <= 0.0 || span >= whole * 0.999 {
            return SectionView::default();
        }
        let f = if span < whole / MAX_ZOOM {
            whole / MAX_ZOOM / (r1 - r0)
        } else {
            f
        };
        let (cr, cz) = at.unwrap_or((0.5 * (r0 + r1), 0.5 * (z0 + z1)));
        let s = |a: f64, c: f64| c + (a - c) * f;
        SectionView {
            window: Some(((s(r0, cr), s(r1, cr)), (s(z0, cz), s(z1, cz)))),
            whole_span: whole,
        }
    }

    /// How many times the window is narrower than the whole workspace's.
    pub fn level(&self) -> f64 {
        self.window
            .map_or(1.0, |((r0, r1), _)| self.whole_span / (r1 - r0).max(1e-12))
    }
}

/// The `swin` key of a hash: a window with increasing, finite ranges
/// within the zoom's limits for a workspace whose whole view spans
/// `whole_span` in ρ (`None` otherwise, or when absent).
pub fn from_hash(h: &str, whole_span: f64) -> Option<Window2> {
    let v = h
        .trim_start_matches('#')
        .split('&')
        .find_map(|p| p.strip_prefix("swin="))?;
    let n: Vec<f64> = v
        .split(',')
        .map(|t| t.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<Vec<f64>>>()?;
    // the bounds are loose (the whole span drawn depends on the canvas's
    // shape): a window the zoom made always reads back
    let ok = n.len() == 4
        && n[1] > n[0]
        && n[3] > n[2]
        && n[1] - n[0] >= whole_span / MAX_ZOOM * 0.25
        && n[1] - n[0] < 2.0 * whole_span
        && n.iter().all(|x| x.abs() <= 10.0 * whole_span);
    ok.then(|| ((n[0], n[1]), (n[2], n[3])))
}

/// The `swin` key of a zoomed view (empty for the whole workspace).
pub fn to_hash(v: &SectionView) -> String {
    match v.window {
        Some(((a, b), (c, d))) => {
            let f = ortho3r_core::error::short;
            format!("swin={},{},{},{}", f(a), f(b), f(c), f(d))
        }
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHOLE: Window2 = ((0.0, 5.0), (-5.0, 5.0));

    #[test]
    fn the_wheel_zooms_about_the_pointer_and_back_to_the_whole() {
        let whole = SectionView::default();
        // in by 0.8 about (1.355, -0.505), a cusp: the point stays put
        let v = whole.zoom(WHOLE, Some((1.355, -0.505)), 0.8);
        let ((r0, r1), (z0, z1)) = v.window.unwrap();
        assert!(((r1 - r0) - 4.0).abs() < 1e-12 && ((z1 - z0) - 8.0).abs() < 1e-12);
        // the point keeps its place in the window (same fractions)
        assert!(((1.355 - r0) / (r1 - r0) - 1.355 / 5.0).abs() < 1e-12);
        assert!(((-0.505 - z0) / (z1 - z0) - (-0.505 + 5.0) / 10.0).abs() < 1e-12);
        assert!((v.level() - 1.25).abs() < 1e-12);
        // out again, past the whole: the whole workspace
        let back = v.zoom(v.window.unwrap(), None, 1.25 * 1.25);
        assert_eq!(back, SectionView::default());
        // never deeper than MAX_ZOOM, never from nonsense
        let mut z = whole.zoom(WHOLE, None, 0.5);
        for _ in 0..100 {
            z = z.zoom(z.window.unwrap(), None, 0.5);
        }
        assert!((z.level() - MAX_ZOOM).abs() < 1e-6, "{}", z.level());
        assert_eq!(whole.zoom(WHOLE, None, f64::NAN).window, None);
    }

    #[test]
    fn the_hash_keeps_a_zoomed_window_and_refuses_nonsense() {
        let v = SectionView::default().zoom(WHOLE, Some((1.355, -0.505)), 0.1);
        let h = to_hash(&v);
        assert!(h.starts_with("swin="));
        assert_eq!(from_hash(&format!("#d3=2&d4=1.5&r2=1&{h}"), 5.0), v.window);
        assert_eq!(to_hash(&SectionView::default()), "");
        // the deepest zoom reads back (the URL is written at every step)
        let mut deep = SectionView::default().zoom(WHOLE, None, 0.5);
        for _ in 0..20 {
            deep = deep.zoom(deep.window.unwrap(), None, 0.5);
        }
        assert_eq!(from_hash(&to_hash(&deep), 5.0), deep.window);
        for bad in [
            "swin=1,0,0,1",
            "swin=0,1,0",
            "swin=0,1e-9,0,1",
            "swin=0,19,0,1",
            "swin=0,x,0,1",
            "swin=0,1,0,NaN",
        ] {
            assert_eq!(from_hash(bad, 5.0), None, "{bad}");
        }
    }
}
