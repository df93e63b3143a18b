//! Text for the diagrams: glyph outlines of an embedded font, filled by tiny-skia.
//!
//! tiny-skia draws paths, not text. The font is DejaVu Sans Mono (`assets/fonts`, Bitstream
//! Vera licence: free to use and redistribute), read with `ttf-parser`, a small
//! dependency-free parser; each glyph's outline becomes a tiny-skia path (as resvg does).

use std::sync::OnceLock;

use tiny_skia::{Path, PathBuilder};
use ttf_parser::{Face, GlyphId, OutlineBuilder};

static FONT_DATA: &[u8] = include_bytes!("../../assets/fonts/DejaVuSansMono.ttf");

fn face() -> Option<&'static Face<'static>> {
    static FACE: OnceLock<Option<Face<'static>>> = OnceLock::new();
    FACE.get_or_init(|| Face::parse(FONT_DATA, 0).ok()).as_ref()
}

/// Appends glyph outlines to a path, scaled from font units and flipped (fonts are y-up).
struct Sink {
    path: PathBuilder,
    scale: f32,
    x: f32,
    y: f32,
}

impl Sink {
    fn p(&self, x: f32, y: f32) -> (f32, f32) {
        (self.x + x * self.scale, self.y - y * self.scale)
    }
}

impl OutlineBuilder for Sink {
    fn move_to(&mut self, x: f32, y: f32) {
        let (x, y) = self.p(x, y);
        self.path.move_to(x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        let (x, y) = self.p(x, y);
        self.path.line_to(x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let ((x1, y1), (x, y)) = (self.p(x1, y1), self.p(x, y));
        self.path.quad_to(x1, y1, x, y);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let ((x1, y1), (x2, y2), (x, y)) = (self.p(x1, y1), self.p(x2, y2), self.p(x, y));
        self.path.cubic_to(x1, y1, x2, y2, x, y);
    }
    fn close(&mut self) {
        self.path.close();
    }
}

/// The width in pixels of `text` at `size` pixels per em.
pub fn width(text: &str, size: f32) -> f32 {
    let Some(face) = face() else { return 0.0 };
    let scale = size / f32::from(face.units_per_em());
    text.chars()
        .map(|c| {
            let glyph = face.glyph_index(c).unwrap_or(GlyphId(0));
            f32::from(face.glyph_hor_advance(glyph).unwrap_or(0)) * scale
        })
        .sum()
}

/// Height above the baseline of capital letters, for centring text vertically.
pub fn cap_height(size: f32) -> f32 {
    face().map_or(size * 0.73, |f| {
        f32::from(f.capital_height().unwrap_or(1493)) * size / f32::from(f.units_per_em())
    })
}

/// The outline of `text` with its baseline starting at `(x, y)` (pixels, y down). `None`
/// for text with no visible glyph.
pub fn path(text: &str, size: f32, x: f32, y: f32) -> Option<Path> {
    let face = face()?;
    let scale = size / f32::from(face.units_per_em());
    let mut sink = Sink {
        path: PathBuilder::new(),
        scale,
        x,
        y,
    };
    for c in text.chars() {
        let glyph = face.glyph_index(c).unwrap_or(GlyphId(0));
        face.outline_glyph(glyph, &mut sink);
        sink.x += f32::from(face.glyph_hor_advance(glyph).unwrap_or(0)) * scale;
    }
    sink.path.finish()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_embedded_font_parses_and_has_the_symbols_the_diagrams_use() {
        let face = super::face().expect("embedded font parses");
        for c in "tθφ°→×·≈NLVR0123456789".chars() {
            assert!(face.glyph_index(c).is_some(), "font lacks {c:?}");
        }
        // A monospaced font: every glyph advances the same.
        assert_eq!(
            super::width("iiii", 20.0),
            super::width("WWWW", 20.0),
            "the diagrams' font is monospaced: \"iiii\" and \"WWWW\" are as wide"
        );
    }
}
