//! Text on the canvas: labels placed clear of each other and of reserved areas, titles,
//! the legend, frames and the scale bar.

use glam::Vec2;
use tiny_skia::{Color, PathBuilder, Rect};

use super::canvas::{Canvas, LabelRequest, overlaps};
use super::kit::trim_number;
use super::kit::{Anchor, Area, HEADING_SIZE, LABEL_SIZE, Pen, Swatch, TITLE_SIZE, palette};
use super::text;

impl Canvas {
    /// The pixel box text would occupy with its anchor point at `p` (vertically centred).
    pub(super) fn text_box(text: &str, size: f32, p: Vec2, anchor: Anchor) -> Area {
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

    /// Text at a pixel point, vertically centred on it, on a halo so that it stays readable
    /// over lines: white, or on a canvas with a dark plot ([`Canvas::set_dark_plot`]) the
    /// plot's dark behind light letters. Not clipped, not checked for overlap.
    pub fn text_px(&mut self, text: &str, size: f32, p: Vec2, anchor: Anchor, color: Color) {
        let b = Canvas::text_box(text, size, p, anchor);
        // The letters' own extent (the box pads them by 3 to 5 pixels).
        let (w, h) = (self.size.0 as f32, self.size.1 as f32);
        if b.0 + 3.0 < 0.0 || b.1 + 4.0 < 0.0 || b.2 - 3.0 > w || b.3 - 5.0 > h {
            self.texts_cut += 1;
        }
        let baseline = p.y + text::cap_height(size) / 2.0;
        if let Some(path) = text::path(text, size, b.0 + 3.0, baseline) {
            let halo = match self.dark_plot {
                Some(dark) if luminance(color) > 0.5 => dark,
                _ => Color::WHITE,
            };
            self.stroke_px(&path, &Pen::solid(halo, 4.0), false);
            self.fill_px(&path, color, false);
        }
    }

    /// A label near the section point `at`, at the first of `offsets` (pixels, in order of
    /// preference) where it overlaps no other label, no reserved area, no dot and no line
    /// and stays inside the current view. The labels are placed when the drawing is
    /// finished ([`Canvas::into_figure`]), so that they keep off lines drawn after them too,
    /// in the order they were asked for, and drawn over everything.
    pub fn label(&mut self, text: &str, at: Vec2, offsets: &[(Vec2, Anchor)], color: Color) {
        let request = LabelRequest {
            text: text.to_string(),
            at: self.px(at),
            offsets: offsets.to_vec(),
            color,
            view: self.area,
        };
        self.requests.push(request);
    }

    /// Places every label asked for and draws it; returns how many had to sit on another
    /// label, a reserved area or a dot, and how many have a line through them.
    ///
    /// Each label tries its offsets in order, then the same offsets farther out (×1.6, ×2.4),
    /// and takes the spot that costs least: another label, a reserved area or a dot under it
    /// costs 10 (text on text is unreadable), a line through it 1 (its white halo keeps the
    /// letters clear), and moving farther out 2 or 4 (a label far from its point loses it).
    /// On a tie the earlier spot wins.
    pub(super) fn place_labels(&mut self) -> (usize, usize) {
        let (mut on_marks, mut on_lines) = (0, 0);
        for request in std::mem::take(&mut self.requests) {
            let candidates =
                [(1.0, 0), (1.6, 2), (2.4, 4)]
                    .into_iter()
                    .flat_map(|(scale, penalty)| {
                        let offsets = request.offsets.iter();
                        offsets.map(move |&(off, anchor)| (off * scale, anchor, penalty))
                    });
            let v = request.view;
            let mut best: Option<Spot> = None;
            for (off, anchor, penalty) in candidates {
                let b = Canvas::text_box(&request.text, LABEL_SIZE, request.at + off, anchor);
                if !(b.0 >= v.0 && b.2 <= v.2 && b.1 >= v.1 && b.3 <= v.3) {
                    continue;
                }
                let (boxes, lines) = self.conflicts(&b);
                let cost = 10 * boxes + lines + self.disks_under(&b) + penalty;
                if best.as_ref().is_none_or(|(c, ..)| cost < *c) {
                    best = Some((cost, (boxes, lines), off, anchor, b));
                }
                if cost == 0 {
                    break;
                }
            }
            let (_, (boxes, lines), off, anchor, b) = best.unwrap_or_else(|| {
                let first = request.offsets.first().copied();
                let (off, anchor) = first.unwrap_or((Vec2::ZERO, Anchor::Center));
                let b = Canvas::text_box(&request.text, LABEL_SIZE, request.at + off, anchor);
                (0, self.conflicts(&b), off, anchor, b)
            });
            on_marks += usize::from(boxes > 0);
            on_lines += usize::from(lines > 0);
            self.placed.push(b);
            // Moved out from its point: a thin leader line says whose label it is.
            let nearest = request.offsets.first().map_or(0.0, |(o, _)| o.length());
            if off.length() > nearest * 1.3 + 1.0 {
                let edge = Vec2::new(request.at.x.clamp(b.0, b.2), request.at.y.clamp(b.1, b.3));
                let leader = Pen::solid(palette::GREY, 1.0);
                let (from, to) = (request.at, edge);
                if (to - from).length() > 8.0 {
                    let start = from + (to - from).normalize() * 6.0;
                    self.polyline_px(&[start, to], leader, false);
                }
            }
            self.text_px(
                &request.text,
                LABEL_SIZE,
                request.at + off,
                anchor,
                request.color,
            );
        }
        (on_marks, on_lines)
    }

    /// What a label in box `b` would sit on: (labels, reserved areas and dots under it;
    /// lines that pass through it), each more than 2 pixels inside its edge — the box's
    /// margin and the text's white halo cover what only grazes it.
    fn conflicts(&self, b: &Area) -> (usize, usize) {
        // Text boxes carry 3 to 5 pixels of margin: boxes that touch by 2 pixels or less
        // leave the letters apart.
        let inner = (b.0 + 2.0, b.1 + 2.0, b.2 - 2.0, b.3 - 2.0);
        let boxes = (self.placed.iter().chain(&self.marks))
            .filter(|q| overlaps(q, &inner))
            .count();
        let lines = (self.strokes.iter())
            .filter(|(p, q)| segment_meets_box(*p, *q, &inner))
            .count();
        (boxes, lines)
    }

    /// How many filled circles lie under a label in box `b` (each costs as a line does).
    fn disks_under(&self, b: &Area) -> usize {
        let inner = (b.0 + 2.0, b.1 + 2.0, b.2 - 2.0, b.3 - 2.0);
        (self.disks.iter())
            .filter(|(c, r)| {
                let nearest = Vec2::new(c.x.clamp(inner.0, inner.2), c.y.clamp(inner.1, inner.3));
                nearest.distance(*c) < *r
            })
            .count()
    }

    /// Keeps labels out of a pixel box (a legend, a title).
    pub fn reserve(&mut self, area: Area) {
        self.placed.push(area);
    }

    /// A part's heading at height `y`, on the left, kept clear of labels.
    pub fn heading(&mut self, text: &str, y: f32) {
        let at = Vec2::new(30.0, y);
        self.reserve(Canvas::text_box(text, HEADING_SIZE, at, Anchor::Left));
        self.text_px(text, HEADING_SIZE, at, Anchor::Left, palette::BLACK);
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
        (self.legend_entries).extend(entries.iter().map(|(s, t)| (s.clone(), t.to_string())));
        self.in_legend = true;
        for (i, (swatch, label)) in entries.iter().enumerate() {
            let y = corner.y + 8.0 + row * (i as f32 + 0.5);
            let (a, b) = (
                Vec2::new(corner.x + 12.0, y),
                Vec2::new(corner.x + 12.0 + swatch_w, y),
            );
            match swatch {
                Swatch::Line(pen) => {
                    // On a dark plot's legend a light line (white light) would not show on
                    // the legend's white: it is drawn on a chip of the plot's dark.
                    if let Some(dark) = self.dark_plot {
                        let chip = Rect::from_ltrb(a.x - 4.0, y - 7.0, b.x + 4.0, y + 7.0);
                        if let (true, Some(r)) = (luminance(pen.color) > 0.8, chip) {
                            self.fill_px(&PathBuilder::from_rect(r), dark, false);
                        }
                    }
                    self.polyline_px(&[a, b], *pen, false)
                }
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
        self.in_legend = false;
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
        // In the bottom right corner, or the bottom left when fewer lines and labels wait
        // there: a bar among a ray's lines, or beside its "miss", reads as part of the ray.
        let width = len * self.scale;
        let busy = |x0: f32| {
            let zone = (x0 - 40.0, y - 70.0, x0 + width + 40.0, self.area.3);
            let lines = (self.strokes.iter())
                .filter(|(p, q)| segment_meets_box(*p, *q, &zone))
                .count();
            let labels = (self.requests.iter())
                .filter(|r| overlaps(&zone, &(r.at.x, r.at.y, r.at.x, r.at.y)))
                .count();
            lines + labels
        };
        let (right, left) = (self.area.2 - 24.0 - width, self.area.0 + 24.0);
        let x0 = if busy(left) < busy(right) {
            left
        } else {
            right
        };
        let x1 = x0 + width;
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

/// A place a label could go: its cost, what it sits on (boxes, lines), its offset and
/// anchor, and its box.
type Spot = (usize, (usize, usize), Vec2, Anchor, Area);

/// Does the segment `p`–`q` pass through the box `b`? (Liang–Barsky: clip the segment's
/// parameter range to each pair of the box's edges.)
fn segment_meets_box(p: Vec2, q: Vec2, b: &Area) -> bool {
    let d = q - p;
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for (delta, low, high, start) in [(d.x, b.0, b.2, p.x), (d.y, b.1, b.3, p.y)] {
        if delta == 0.0 {
            if start < low || start > high {
                return false;
            }
            continue;
        }
        let (a, c) = ((low - start) / delta, (high - start) / delta);
        let (a, c) = (a.min(c), a.max(c));
        t0 = t0.max(a);
        t1 = t1.min(c);
        if t0 > t1 {
            return false;
        }
    }
    true
}

/// How light a colour looks, 0 to 1 (Rec. 709 weights on its sRGB values: enough to tell
/// light letters from dark).
fn luminance(c: Color) -> f32 {
    0.2126 * c.red() + 0.7152 * c.green() + 0.0722 * c.blue()
}
