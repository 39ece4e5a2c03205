//! A legend strip for exported images: a title line (what and which
//! manipulator) and colour swatches with their labels, flowing in rows.

use crate::palette::{rgb, Rgb};
use crate::{pe, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Row height of the strip for a font size (px).
fn row(font: u32) -> u32 {
    font + 7
}

/// The swatch entries laid out in rows of `width` px: `(row, x)` of each.
fn layout(entries: &[(String, Rgb)], width: u32, font: u32) -> Vec<(u32, u32)> {
    let (mut r, mut x) = (0u32, 8u32);
    entries
        .iter()
        .map(|(label, _)| {
            let w = font + 6 + (label.chars().count() as f64 * 0.56 * font as f64) as u32 + 16;
            if x + w > width && x > 8 {
                r += 1;
                x = 8;
            }
            let at = (r, x);
            x += w;
            at
        })
        .collect()
}

/// The title broken into lines that fit `width` px (at word boundaries).
pub fn title_lines(title: &str, width: u32, font: u32) -> Vec<String> {
    let max = ((width.saturating_sub(16)) as f64 / (0.56 * font as f64)).max(8.0) as usize;
    let mut lines: Vec<String> = vec![String::new()];
    for word in title.split(' ') {
        let last = lines.last_mut().expect("a line");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > max {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

/// The height the strip needs for `title` and `entries` at `width` px.
pub fn strip_height(title: &str, entries: &[(String, Rgb)], width: u32, font: u32) -> u32 {
    let rows = layout(entries, width, font).last().map_or(0, |l| l.0 + 1);
    let t = title_lines(title, width, font).len() as u32;
    row(font) * (rows + t) + 6
}

/// Draws the strip on `area`.
pub fn draw_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    entries: &[(String, Rgb)],
    font: u32,
) -> PlotResult<()> {
    let (w, _) = area.dim_in_pixel();
    area.fill(&WHITE).map_err(pe)?;
    let style = ("sans-serif", font).into_font().color(&BLACK);
    let lines = title_lines(title, w, font);
    for (k, l) in lines.iter().enumerate() {
        let y = 3 + (row(font) * k as u32) as i32;
        area.draw(&Text::new(l.clone(), (8, y), style.clone()))
            .map_err(pe)?;
    }
    let t = lines.len() as u32;
    for ((label, c), (r, x)) in entries.iter().zip(layout(entries, w, font)) {
        let y = (row(font) * (r + t) + 3) as i32;
        let (x, s) = (x as i32, font as i32);
        area.draw(&Rectangle::new(
            [(x, y), (x + s, y + s)],
            ShapeStyle::from(&rgb(*c)).filled(),
        ))
        .map_err(pe)?;
        area.draw(&Rectangle::new(
            [(x, y), (x + s, y + s)],
            BLACK.stroke_width(1),
        ))
        .map_err(pe)?;
        area.draw(&Text::new(label.clone(), (x + s + 5, y), style.clone()))
            .map_err(pe)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{bitmap, pixel};

    #[test]
    fn swatches_carry_their_colours_and_rows_wrap() {
        let e: Vec<(String, Rgb)> = (0..9)
            .map(|k| {
                (
                    format!("WT{} (4 cusps, 0 nodes)", k + 1),
                    crate::palette::WT[k],
                )
            })
            .collect();
        let h = strip_height("title", &e, 420, 12);
        let long = "ortho3r — workspace half-section (ρ, z) — (d3, d4, r2) = (2, 1.5, 1), WT3";
        let lines = title_lines(long, 238, 12);
        assert!(
            lines.len() >= 2 && lines.concat().contains("WT3"),
            "{lines:?}"
        );
        assert!(h > 3 * row(12), "rows wrap: {h}");
        let buf = bitmap(420, h, |root| draw_strip(root, "title", &e, 12).unwrap());
        let at = layout(&e, 420, 12);
        for (k, (r, x)) in at.iter().enumerate() {
            let y = row(12) * (r + 1) + 3 + 6;
            assert_eq!(pixel(&buf, 420, (*x + 6) as f64, y as f64), e[k].1);
        }
    }
}
