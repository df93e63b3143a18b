//! Text on the canvas: labels placed clear of each other and of reserved areas, titles,
//! the legend, frames and the scale bar.

use glam::Vec2;
use tiny_skia::{Color, PathBuilder, Rect};

use super::canvas::{Canvas, overlaps};
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Swatch, TITLE_SIZE, palette};
use super::{text, trim_number};

impl Canvas {
    /// The pixel box text would occupy with its anchor point at `p` (vertically centred).
    fn text_box(text: &str, size: f32, p: Vec2, anchor: Anchor) -> Area {
        let w = text::width(text, size);
        let x0 = match anchor {
            Anchor::Left => p.x,
            Anchor::Center => p.x - w / 2.0,
            Anchor::Right => p.x - w,
        };
        let h = text::cap_height(size);
        (
            x0 - 3.0,
            p.y - h / 2.0 - 4.0,
            x0 + w + 3.0,
            p.y + h / 2.0 + 5.0,
        )
    }

    /// Text at a pixel point, vertically centred on it, on a white halo so that it stays
    /// readable over lines. Not clipped, not checked for overlap.
    pub fn text_px(&mut self, text: &str, size: f32, p: Vec2, anchor: Anchor, color: Color) {
        let b = Canvas::text_box(text, size, p, anchor);
        let baseline = p.y + text::cap_height(size) / 2.0;
        if let Some(path) = text::path(text, size, b.0 + 3.0, baseline) {
            self.stroke_px(&path, &Pen::solid(Color::WHITE, 4.0), false);
            self.fill_px(&path, color, false);
        }
    }

    /// A label near the section point `at`: tried at each of `offsets` (pixels) in turn,
    /// placed at the first spot that overlaps no label placed before and stays inside the
    /// view. Returns whether it found room (if not, it is placed at the first offset).
    /// Labels are drawn last, over all lines, in the order they were placed.
    pub fn label(
        &mut self,
        text: &str,
        at: Vec2,
        offsets: &[(Vec2, Anchor)],
        color: Color,
    ) -> bool {
        let p = self.px(at);
        let area = self.area;
        let inside = |b: &Area| b.0 >= area.0 && b.2 <= area.2 && b.1 >= area.1 && b.3 <= area.3;
        let mut choice = None;
        for &(off, anchor) in offsets {
            let b = Canvas::text_box(text, LABEL_SIZE, p + off, anchor);
            if inside(&b) && !self.placed.iter().any(|q| overlaps(q, &b)) {
                choice = Some((off, anchor, b));
                break;
            }
        }
        let found = choice.is_some();
        let Some(&(off0, anchor0)) = offsets.first() else {
            return false;
        };
        let (off, anchor, b) = choice.unwrap_or((
            off0,
            anchor0,
            Canvas::text_box(text, LABEL_SIZE, p + off0, anchor0),
        ));
        self.placed.push(b);
        self.pending
            .push((text.to_string(), p + off, anchor, color));
        found
    }

    /// Keeps labels out of a pixel box (a legend, a title).
    pub fn reserve(&mut self, area: Area) {
        self.placed.push(area);
    }

    /// A title across the top.
    pub fn title(&mut self, text: &str) {
        let p = Vec2::new(24.0, 28.0);
        self.reserve(Canvas::text_box(text, TITLE_SIZE, p, Anchor::Left));
        self.text_px(text, TITLE_SIZE, p, Anchor::Left, palette::BLACK);
    }

    /// A legend box with its top-left corner at `corner` (pixels).
    pub fn legend(&mut self, corner: Vec2, entries: &[(Swatch, &str)]) {
        let row = LABEL_SIZE + 10.0;
        let swatch_w = 44.0;
        let text_w = entries
            .iter()
            .map(|(_, t)| text::width(t, LABEL_SIZE))
            .fold(0.0, f32::max);
        let (w, h) = (swatch_w + text_w + 36.0, row * entries.len() as f32 + 16.0);
        let area = (corner.x, corner.y, corner.x + w, corner.y + h);
        if let Some(r) = Rect::from_ltrb(area.0, area.1, area.2, area.3) {
            let path = PathBuilder::from_rect(r);
            self.fill_px(&path, Color::from_rgba8(255, 255, 255, 235), false);
            self.stroke_px(&path, &Pen::solid(palette::LIGHT_GREY, 1.5), false);
        }
        self.reserve(area);
        for (i, (swatch, label)) in entries.iter().enumerate() {
            let y = corner.y + 8.0 + row * (i as f32 + 0.5);
            let (a, b) = (
                Vec2::new(corner.x + 12.0, y),
                Vec2::new(corner.x + 12.0 + swatch_w, y),
            );
            match swatch {
                Swatch::Line(pen) => self.polyline_px(&[a, b], *pen, false),
                Swatch::Arrow(pen) => self.arrow_px(a, b, *pen, false),
                Swatch::Dot(color) => self.dot_px((a + b) * 0.5, 5.0, *color, false),
                Swatch::Fill(color) => {
                    if let Some(r) = Rect::from_ltrb(a.x + 8.0, y - 8.0, b.x - 8.0, y + 8.0) {
                        let path = PathBuilder::from_rect(r);
                        self.fill_px(&path, *color, false);
                        self.stroke_px(&path, &Pen::solid(palette::GREY, 1.0), false);
                    }
                }
            }
            self.text_px(
                label,
                LABEL_SIZE,
                Vec2::new(b.x + 14.0, y),
                Anchor::Left,
                palette::BLACK,
            );
        }
    }

    /// A frame around a pixel area.
    pub fn frame(&mut self, area: Area) {
        if let Some(r) = Rect::from_ltrb(area.0, area.1, area.2, area.3) {
            self.stroke_px(
                &PathBuilder::from_rect(r),
                &Pen::solid(palette::LIGHT_GREY, 1.0),
                false,
            );
        }
    }

    /// A scale bar of a round length (1, 2 or 5 × 10ᵏ section units, about 120 pixels long)
    /// in the bottom-right corner of the current view.
    pub fn scale_bar(&mut self) {
        let target = 120.0 / self.scale;
        let k = 10f32.powf(target.log10().floor());
        let len = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * k)
            .rfind(|&l| l <= target)
            .unwrap_or(k);
        let y = self.area.3 - 22.0;
        let x1 = self.area.2 - 24.0;
        let x0 = x1 - len * self.scale;
        let pen = Pen::solid(palette::BLACK, 2.0);
        self.polyline_px(
            &[
                Vec2::new(x0, y - 6.0),
                Vec2::new(x0, y),
                Vec2::new(x1, y),
                Vec2::new(x1, y - 6.0),
            ],
            pen,
            false,
        );
        let label = format!(
            "{} unit{}",
            trim_number(len),
            if len == 1.0 { "" } else { "s" }
        );
        let at = Vec2::new((x0 + x1) / 2.0, y - 14.0);
        self.reserve(Canvas::text_box(&label, LABEL_SIZE, at, Anchor::Center));
        self.reserve((x0, y - 8.0, x1, y + 2.0));
        self.text_px(&label, LABEL_SIZE, at, Anchor::Center, palette::BLACK);
    }
}
