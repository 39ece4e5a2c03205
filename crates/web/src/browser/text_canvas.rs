//! The page's plotters backend: plotters-canvas's for every shape, with
//! its own text.
//!
//! Two costs of text on a click, found with a profile of 60 clicks in
//! Chromium: (1) plotters-canvas sets the context's `font` before every
//! label, and each assignment parses the font string (about 4 ms a click
//! over the panels' labels); (2) a text's size is estimated by plotters'
//! web font code, which puts a `<span>` in the page and reads its
//! `offsetHeight` — a layout of the whole page each time. Here the font is
//! set only when it differs from the context's (read back when a drawing
//! starts; kept across `save`/`restore` by setting it outside them), and a
//! size is measured on the canvas itself (`measureText`: the advance
//! width, the font's ascent + descent). A font set forces a style
//! recalculation of the page when its texts changed (about 0.4 ms).

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::FontTransform;
use plotters_backend::{
    BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

type Error = DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>;

/// A JS failure of the text calls, as plotters reports a font's.
#[derive(Debug)]
struct TextError(String);

impl std::fmt::Display for TextError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "canvas text: {}", self.0)
    }
}

impl std::error::Error for TextError {}

fn js(e: wasm_bindgen::JsValue) -> Error {
    DrawingErrorKind::FontError(Box::new(TextError(format!("{e:?}"))))
}

/// A canvas's backend (see the module doc), one per drawing.
pub struct PageCanvas {
    shapes: CanvasBackend,
    ctx: CanvasRenderingContext2d,
    font: String,
}

impl PageCanvas {
    /// The backend of `canvas` (`None` without a 2-D context). The
    /// context's font is read back (a getter: no parsing), so that a canvas
    /// drawn again with its labels' font sets none.
    pub fn new(canvas: &HtmlCanvasElement) -> Option<PageCanvas> {
        let ctx = super::canvas::context(canvas).ok()?;
        Some(PageCanvas {
            shapes: CanvasBackend::with_canvas_object(canvas.clone())?,
            font: ctx.font(),
            ctx,
        })
    }

    /// Sets the context's font to `style`'s unless it already is.
    fn use_font<S: BackendTextStyle>(&mut self, style: &S) {
        let font = font_of(style);
        if font != self.font {
            self.ctx.set_font(&font);
            self.font = font;
        }
    }
}

/// The CSS font of `style` as a canvas context reads it back (`normal`
/// left out: "13px sans-serif", "italic 13px serif").
fn font_of<S: BackendTextStyle>(style: &S) -> String {
    let (kind, family) = (style.style(), style.family());
    let size = style.size();
    match kind.as_str() {
        "normal" => format!("{size}px {}", family.as_str()),
        k => format!("{k} {size}px {}", family.as_str()),
    }
}

impl DrawingBackend for PageCanvas {
    type ErrorType = <CanvasBackend as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.shapes.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Error> {
        self.shapes.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Error> {
        self.shapes.present()
    }

    fn draw_pixel(
        &mut self,
        p: BackendCoord,
        c: plotters_backend::BackendColor,
    ) -> Result<(), Error> {
        self.shapes.draw_pixel(p, c)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
    ) -> Result<(), Error> {
        self.shapes.draw_line(a, b, s)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.shapes.draw_rect(a, b, s, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        s: &S,
    ) -> Result<(), Error> {
        self.shapes.draw_path(path, s)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        c: BackendCoord,
        r: u32,
        s: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.shapes.draw_circle(c, r, s, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        v: I,
        s: &S,
    ) -> Result<(), Error> {
        self.shapes.fill_polygon(v, s)
    }

    fn blit_bitmap(&mut self, at: BackendCoord, size: (u32, u32), src: &[u8]) -> Result<(), Error> {
        self.shapes.blit_bitmap(at, size, src)
    }

    /// The text at `pos`, aligned by the style's anchor, turned by its
    /// transform (a quarter turn per step, about `pos`).
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Error> {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        // before `save`: `restore` then leaves this font in place
        self.use_font(style);
        let quarter_turns = match style.transform() {
            FontTransform::None => 0,
            FontTransform::Rotate90 => 1,
            FontTransform::Rotate180 => 2,
            FontTransform::Rotate270 => 3,
        };
        let ctx = &self.ctx;
        let (x, y) = if quarter_turns == 0 {
            (f64::from(pos.0), f64::from(pos.1))
        } else {
            ctx.save();
            ctx.translate(f64::from(pos.0), f64::from(pos.1))
                .map_err(js)?;
            ctx.rotate(f64::from(quarter_turns) * std::f64::consts::FRAC_PI_2)
                .map_err(js)?;
            (0.0, 0.0)
        };
        let anchor = style.anchor();
        ctx.set_text_baseline(match anchor.v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        });
        ctx.set_text_align(match anchor.h_pos {
            HPos::Left => "left",
            HPos::Center => "center",
            HPos::Right => "right",
        });
        let (r, g, b) = c.rgb;
        ctx.set_fill_style_str(&format!("rgba({r},{g},{b},{})", c.alpha));
        let drawn = ctx.fill_text(text, x, y).map_err(js);
        if quarter_turns != 0 {
            ctx.restore();
        }
        drawn
    }

    /// The advance width of `text` and the font's ascent + descent, in
    /// pixels (what a line of it takes).
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Error> {
        // measured with the context's font set for it and then put back,
        // so that the cache of `use_font` stays true (`&self` here)
        let font = font_of(style);
        let changed = font != self.font;
        if changed {
            self.ctx.set_font(&font);
        }
        let m = self.ctx.measure_text(text).map_err(js)?;
        if changed && !self.font.is_empty() {
            self.ctx.set_font(&self.font);
        }
        let h = m.font_bounding_box_ascent() + m.font_bounding_box_descent();
        Ok((m.width().ceil() as u32, h.ceil() as u32))
    }
}
