//! Raster backgrounds (topology cells, solution counts, aspects, colour
//! maps) and the three ways they reach a backend.

use crate::chart::Chart;
use crate::palette::{rgb, Rgb};
use crate::view::View;
use crate::{pe, PlotResult};
use plotters::prelude::*;

/// `w × h` colours, row-major from the top-left.
#[derive(Debug, Clone, PartialEq)]
pub struct Raster {
    /// Columns.
    pub w: usize,
    /// Rows.
    pub h: usize,
    /// The colours.
    pub pixels: Vec<Rgb>,
}

impl Raster {
    /// Samples `colors(xs, ys)` at the centres of a `w × h` lattice over the
    /// value rectangle `x × y` (`ys` from the top).
    pub fn sample(
        w: usize,
        h: usize,
        x: (f64, f64),
        y: (f64, f64),
        colors: impl FnOnce(&[f64], &[f64]) -> Vec<Rgb>,
    ) -> Raster {
        let (w, h) = (w.max(1), h.max(1));
        let xs: Vec<f64> = (0..w)
            .map(|i| x.0 + (i as f64 + 0.5) * (x.1 - x.0) / w as f64)
            .collect();
        let ys: Vec<f64> = (0..h)
            .map(|j| y.1 - (j as f64 + 0.5) * (y.1 - y.0) / h as f64)
            .collect();
        let pixels = colors(&xs, &ys);
        assert_eq!(pixels.len(), w * h, "one colour per lattice point");
        Raster { w, h, pixels }
    }

    /// The raster resampled to `w × h` by nearest neighbour: the target
    /// pixel centre `(i + ½, j + ½)` takes the source pixel it falls in.
    /// (The page samples the topology map at CSS pixels and enlarges it to
    /// the device pixels of a HiDPI canvas: a quarter of the classifications
    /// at a device pixel ratio of 2, the curves drawn crisp on top.)
    pub fn resized(&self, w: usize, h: usize) -> Raster {
        let (w, h) = (w.max(1), h.max(1));
        let cols: Vec<usize> = (0..w)
            .map(|i| (((i as f64 + 0.5) * self.w as f64 / w as f64) as usize).min(self.w - 1))
            .collect();
        let mut pixels = Vec::with_capacity(w * h);
        for j in 0..h {
            let sj = (((j as f64 + 0.5) * self.h as f64 / h as f64) as usize).min(self.h - 1);
            let row = &self.pixels[sj * self.w..(sj + 1) * self.w];
            pixels.extend(cols.iter().map(|&si| row[si]));
        }
        Raster { w, h, pixels }
    }

    /// RGBA bytes (opaque), e.g. for a canvas `ImageData`.
    pub fn rgba(&self) -> Vec<u8> {
        let mut out = vec![255; self.pixels.len() * 4];
        for (px, &(r, g, b)) in out.chunks_exact_mut(4).zip(&self.pixels) {
            px[..3].copy_from_slice(&[r, g, b]);
        }
        out
    }
}

/// A function that paints a pixel-exact raster at the top-left pixel
/// `(x, y)` of the plot area (a canvas `putImageData`).
pub type Painter<'a> = &'a mut dyn FnMut(&Raster, (i32, i32)) -> Result<(), String>;

/// How a panel's raster background reaches the backend.
pub enum Background<'a> {
    /// Run-length rectangles on a lattice this many rows high (vector
    /// documents: small files, crisp at any zoom).
    Cells(usize),
    /// Pixel-exact, drawn pixel by pixel through the backend (bitmaps).
    Pixels,
    /// Pixel-exact, painted by the caller in one call (a canvas).
    Painter(Painter<'a>),
}

/// The lattice size the background needs for a plot area of `view`.
pub fn lattice(bg: &Background, view: &View) -> (usize, usize) {
    let (pw, ph) = view.size();
    match bg {
        Background::Cells(cells) => {
            let h = (*cells).max(2);
            (
                ((h as f64) * pw as f64 / ph.max(1) as f64).round().max(2.0) as usize,
                h,
            )
        }
        _ => (pw, ph),
    }
}

/// Draws `raster` (sampled at [`lattice`]) as the plot area's background.
pub fn paint<DB: DrawingBackend>(
    bg: &mut Background,
    chart: &mut Chart<DB>,
    view: &View,
    raster: &Raster,
) -> PlotResult<()> {
    let (x, y) = (view.x, view.y);
    match bg {
        Background::Painter(p) => p(raster, (view.px.0, view.py.0)).map_err(crate::PlotError),
        Background::Pixels => {
            let area = chart.plotting_area().strip_coord_spec();
            for j in 0..raster.h {
                for i in 0..raster.w {
                    let c = raster.pixels[j * raster.w + i];
                    area.draw_pixel((i as i32, j as i32), &rgb(c)).map_err(pe)?;
                }
            }
            Ok(())
        }
        Background::Cells(_) => {
            let (w, h) = (raster.w, raster.h);
            let (dx, dy) = ((x.1 - x.0) / w as f64, (y.1 - y.0) / h as f64);
            let mut rects = Vec::new();
            for j in 0..h {
                let row = &raster.pixels[j * w..(j + 1) * w];
                let mut i0 = 0;
                for i in 1..=w {
                    if i == w || row[i] != row[i0] {
                        let top = y.1 - j as f64 * dy;
                        rects.push(Rectangle::new(
                            [(x.0 + i0 as f64 * dx, top), (x.0 + i as f64 * dx, top - dy)],
                            rgb(row[i0]).filled(),
                        ));
                        i0 = i;
                    }
                }
            }
            chart.draw_series(rects).map_err(pe)?;
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn numbered(w: usize, h: usize) -> Raster {
        let pixels = (0..w * h).map(|k| (k as u8, (k / w) as u8, 7)).collect();
        Raster { w, h, pixels }
    }

    #[test]
    fn doubling_repeats_every_pixel_in_a_two_by_two_block() {
        let r = numbered(3, 2);
        let d = r.resized(6, 4);
        assert_eq!((d.w, d.h), (6, 4));
        for j in 0..4 {
            for i in 0..6 {
                assert_eq!(
                    d.pixels[j * 6 + i],
                    r.pixels[(j / 2) * 3 + i / 2],
                    "({i}, {j})"
                );
            }
        }
    }

    #[test]
    fn resizing_to_an_odd_size_keeps_the_corners_and_the_same_size_is_identity() {
        let r = numbered(5, 4);
        assert_eq!(r.resized(5, 4), r);
        let d = r.resized(11, 9);
        assert_eq!(d.pixels[0], r.pixels[0]);
        assert_eq!(d.pixels[11 * 9 - 1], r.pixels[5 * 4 - 1]);
        assert_eq!(d.pixels[10], r.pixels[4], "top-right");
    }
}
