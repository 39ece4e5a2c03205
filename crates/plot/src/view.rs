//! Pixel ↔ value transforms of a plot area, and the visible window of the
//! parameter plane.

/// Maps the rectangle `[x0, x1] × [y0, y1]` (values) onto the pixel
/// rectangle `[px0, px1) × [py0, py1)` with y pointing up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Value range of the horizontal axis.
    pub x: (f64, f64),
    /// Value range of the vertical axis.
    pub y: (f64, f64),
    /// Pixel range, horizontal.
    pub px: (i32, i32),
    /// Pixel range, vertical (top, bottom).
    pub py: (i32, i32),
}

impl View {
    /// Value at the pixel `(u, v)` (canvas coordinates), or `None` outside.
    pub fn to_value(&self, u: f64, v: f64) -> Option<(f64, f64)> {
        let (px0, px1) = (self.px.0 as f64, self.px.1 as f64);
        let (py0, py1) = (self.py.0 as f64, self.py.1 as f64);
        if u < px0 || u > px1 || v < py0 || v > py1 {
            return None;
        }
        let x = self.x.0 + (u - px0) / (px1 - px0) * (self.x.1 - self.x.0);
        let y = self.y.1 - (v - py0) / (py1 - py0) * (self.y.1 - self.y.0);
        Some((x, y))
    }

    /// Pixel of the value `(x, y)`.
    pub fn to_pixel(&self, x: f64, y: f64) -> (f64, f64) {
        let (px0, px1) = (self.px.0 as f64, self.px.1 as f64);
        let (py0, py1) = (self.py.0 as f64, self.py.1 as f64);
        (
            px0 + (x - self.x.0) / (self.x.1 - self.x.0) * (px1 - px0),
            py0 + (self.y.1 - y) / (self.y.1 - self.y.0) * (py1 - py0),
        )
    }

    /// Width and height in pixels.
    pub fn size(&self) -> (usize, usize) {
        (
            (self.px.1 - self.px.0).max(1) as usize,
            (self.py.1 - self.py.0).max(1) as usize,
        )
    }

    /// The transform as the page publishes it (`data-view` of a canvas):
    /// `x0,x1,y0,y1,px0,px1,py0,py1`.
    pub fn to_attribute(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{}",
            self.x.0, self.x.1, self.y.0, self.y.1, self.px.0, self.px.1, self.py.0, self.py.1
        )
    }
}

/// The visible window of the parameter plane `(d3, d4)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// d3 range.
    pub d3: (f64, f64),
    /// d4 range.
    pub d4: (f64, f64),
}

impl Window {
    /// The default window `[0, 5] × [0, 5]` (the paper's).
    pub const DEFAULT: Window = Window {
        d3: (0.0, 5.0),
        d4: (0.0, 5.0),
    };

    /// Zooms by `factor` (< 1 zooms in) about `(cx, cy)`; spans stay within
    /// `[0.01, 100]` on both axes and the window does not reach below 0 (it
    /// slides back).
    pub fn zoom(&self, cx: f64, cy: f64, factor: f64) -> Window {
        let f = factor.clamp(0.1, 10.0);
        let sc = |(a, b): (f64, f64), c: f64| (c - (c - a) * f, c + (b - c) * f);
        let w = Window {
            d3: sc(self.d3, cx),
            d4: sc(self.d4, cy),
        };
        if !span_ok(w.d3) || !span_ok(w.d4) {
            return *self;
        }
        // no negative lengths in view: a window past 0 slides back
        let up = |(a, b): (f64, f64)| if a < 0.0 { (0.0, b - a) } else { (a, b) };
        Window {
            d3: up(w.d3),
            d4: up(w.d4),
        }
    }

    /// Whether `(d3, d4)` is inside.
    pub fn contains(&self, d3: f64, d4: f64) -> bool {
        d3 >= self.d3.0 && d3 <= self.d3.1 && d4 >= self.d4.0 && d4 <= self.d4.1
    }
}

/// A window side's span is within the zoom's limits, 0.01 to 100 (to
/// 1e-9: `2.01 − 2` is a hair under 0.01 in floating point).
pub fn span_ok((a, b): (f64, f64)) -> bool {
    (0.01 - 1e-9..=100.0 + 1e-9).contains(&(b - a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip() {
        let v = View {
            x: (0.0, 5.0),
            y: (0.0, 4.0),
            px: (40, 540),
            py: (10, 410),
        };
        let (u, w) = v.to_pixel(2.0, 1.5);
        let (x, y) = v.to_value(u, w).unwrap();
        assert!((x - 2.0).abs() < 1e-12 && (y - 1.5).abs() < 1e-12);
        assert_eq!(v.to_value(0.0, 0.0), None);
        assert_eq!(v.to_pixel(0.0, 4.0), (40.0, 10.0));
        assert_eq!(v.to_attribute(), "0,5,0,4,40,540,10,410");
    }

    #[test]
    fn zoom_keeps_the_centre_and_bounds() {
        let w = Window::DEFAULT.zoom(2.0, 3.0, 0.5);
        assert_eq!(w.d3, (1.0, 3.5));
        assert_eq!(w.d4, (1.5, 4.0));
        // spans below 0.01 are refused: 5 → 0.5 → 0.05, then stays
        let z = Window::DEFAULT.zoom(1.0, 1.0, 0.1).zoom(1.0, 1.0, 0.1);
        assert!((z.d3.1 - z.d3.0 - 0.05).abs() < 1e-12);
        assert_eq!(z.zoom(1.0, 1.0, 0.1), z);
        assert!(w.contains(2.0, 2.0) && !w.contains(0.5, 2.0));
        // zooming out about a point near the axes never shows negative
        // lengths: the window slides, its span is kept
        let out = Window::DEFAULT.zoom(0.5, 1.0, 4.0);
        assert_eq!(out.d3.0, 0.0);
        assert_eq!(out.d4.0, 0.0);
        assert!((out.d3.1 - 20.0).abs() < 1e-12 && (out.d4.1 - 20.0).abs() < 1e-12);
        // both spans bound the zoom (a window from a link may be narrow in d4)
        let narrow = Window {
            d3: (0.0, 5.0),
            d4: (1.0, 1.015),
        };
        assert_eq!(narrow.zoom(2.0, 1.007, 0.5), narrow);
    }
}
