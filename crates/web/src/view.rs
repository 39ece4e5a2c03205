//! Pixel ↔ value transforms of a plot's drawing area.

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
    }
}
