//! The canvas: a pixmap with a mapping from section coordinates to pixels, and the shapes
//! drawn on it (lines, arrows, polygons, circles, dots, arcs). Text and labels are in
//! [`super::labels`].

use crate::own::figure::Figure;
use glam::Vec2;
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, Path, PathBuilder, Pixmap, Rect, Stroke,
    StrokeDash, Transform,
};

use super::kit::{Anchor, Area, Pen, SIZE, Swatch};

/// A diagram being drawn: the pixmap, the current mapping from section coordinates to
/// pixels, and the boxes of the labels placed so far (so new labels avoid them).
pub struct Canvas {
    pub(super) pixmap: Pixmap,
    pub(super) size: (u32, u32),
    pub(super) area: Area,
    pub(super) scale: f32,
    pub(super) center_world: Vec2,
    pub(super) clip: Option<Mask>,
    /// The pixel boxes of the labels placed so far, and of reserved areas.
    pub(super) placed: Vec<Area>,
    /// Every line drawn, as pixel segments, and every dot, as a pixel box: labels keep off
    /// them.
    pub(super) strokes: Vec<(Vec2, Vec2)>,
    pub(super) marks: Vec<Area>,
    /// Filled circles (objects cut by the plane), in pixels: a label over one is harder to
    /// read, so placing avoids them where it can.
    pub(super) disks: Vec<(Vec2, f32)>,
    /// Labels asked for, placed when the drawing is finished and every line is known.
    pub(super) requests: Vec<LabelRequest>,
    /// The styles drawn in the plot (not in the legend), and the legend's entries: so that
    /// a finished figure can say which legend entries name something never drawn.
    pub(super) drawn: Vec<Swatch>,
    pub(super) legend_entries: Vec<(Swatch, String)>,
    /// While the legend draws its swatches (which are not marks of the drawing).
    pub(super) in_legend: bool,
    /// Texts written with [`Canvas::text_px`] that run past the figure's edge.
    pub(super) texts_cut: usize,
    /// The colour of a dark plot, when the diagram draws on one ([`Canvas::set_dark_plot`]).
    pub(super) dark_plot: Option<Color>,
}

/// A label asked for: its text and colour, the pixel point it belongs to, where it may go
/// (offsets from that point, in order of preference), and the view it must stay inside.
pub(super) struct LabelRequest {
    pub(super) text: String,
    pub(super) at: Vec2,
    pub(super) offsets: Vec<(Vec2, Anchor)>,
    pub(super) color: Color,
    pub(super) view: Area,
}

fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(color);
    p.anti_alias = true;
    p
}

fn stroke(pen: &Pen) -> Stroke {
    Stroke {
        width: pen.width,
        line_cap: if pen.dashed {
            LineCap::Butt
        } else {
            LineCap::Round
        },
        line_join: LineJoin::Round,
        dash: if pen.dashed {
            StrokeDash::new(vec![3.0 * pen.width + 4.0, 2.0 * pen.width + 4.0], 0.0)
        } else {
            None
        },
        ..Stroke::default()
    }
}

pub(super) fn overlaps(a: &Area, b: &Area) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

impl Canvas {
    /// A white canvas of [`SIZE`].
    pub fn new() -> Canvas {
        Canvas::with_size(SIZE.0, SIZE.1)
    }

    /// A white canvas of `width × height` pixels (at least 1×1).
    pub fn with_size(width: u32, height: u32) -> Canvas {
        let (width, height) = (width.max(1), height.max(1));
        let mut pixmap = Pixmap::new(width, height).expect("canvas size is at least 1×1");
        pixmap.fill(Color::WHITE);
        Canvas {
            pixmap,
            size: (width, height),
            area: (0.0, 0.0, width as f32, height as f32),
            scale: 1.0,
            center_world: Vec2::ZERO,
            clip: None,
            placed: Vec::new(),
            strokes: Vec::new(),
            disks: Vec::new(),
            marks: Vec::new(),
            requests: Vec::new(),
            drawn: Vec::new(),
            legend_entries: Vec::new(),
            in_legend: false,
            texts_cut: 0,
            dark_plot: None,
        }
    }

    /// Whether anything was drawn in the style of `swatch` (for a legend that names only
    /// what was drawn).
    pub fn has_drawn(&self, swatch: &Swatch) -> bool {
        self.drawn.contains(swatch)
    }

    /// Says the diagram draws on a plot of colour `dark` (chapter 9's night, on which light
    /// of every colour shows): light letters get a halo of that dark instead of white, and a
    /// light line in the legend is drawn on a chip of it.
    pub fn set_dark_plot(&mut self, dark: Color) {
        self.dark_plot = Some(dark);
    }

    /// Maps the box `min..max` of section coordinates into the pixel `area`, as large as
    /// fits with one scale for both axes (y up), centred. Drawing in section coordinates is
    /// clipped to `area` from now on.
    pub fn set_view(&mut self, min: Vec2, max: Vec2, area: Area) {
        let size = (max - min).max(Vec2::splat(1e-6));
        self.scale = ((area.2 - area.0) / size.x).min((area.3 - area.1) / size.y);
        self.center_world = (min + max) * 0.5;
        self.area = area;
        self.clip = Mask::new(self.size.0, self.size.1).map(|mut m| {
            if let Some(r) = Rect::from_ltrb(area.0, area.1, area.2, area.3) {
                m.fill_path(
                    &PathBuilder::from_rect(r),
                    FillRule::Winding,
                    false,
                    Transform::identity(),
                );
            }
            m
        });
    }

    /// Pixels per section unit in the current view.
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// Section coordinates to pixel coordinates.
    pub fn px(&self, p: Vec2) -> Vec2 {
        let c = Vec2::new(
            (self.area.0 + self.area.2) * 0.5,
            (self.area.1 + self.area.3) * 0.5,
        );
        let d = (p - self.center_world) * self.scale;
        Vec2::new(c.x + d.x, c.y - d.y)
    }

    /// Section coordinates of the current view's corners (min, max).
    pub fn view_bounds(&self) -> (Vec2, Vec2) {
        let c = self.center_world;
        let h = Vec2::new(self.area.2 - self.area.0, self.area.3 - self.area.1) * 0.5 / self.scale;
        (c - h, c + h)
    }

    pub(super) fn stroke_px(&mut self, path: &Path, pen: &Pen, clipped: bool) {
        let mask = if clipped { self.clip.as_ref() } else { None };
        self.pixmap.stroke_path(
            path,
            &paint(pen.color),
            &stroke(pen),
            Transform::identity(),
            mask,
        );
    }

    pub(super) fn fill_px(&mut self, path: &Path, color: Color, clipped: bool) {
        let mask = if clipped { self.clip.as_ref() } else { None };
        self.pixmap.fill_path(
            path,
            &paint(color),
            FillRule::Winding,
            Transform::identity(),
            mask,
        );
    }

    /// A polyline through pixel points.
    pub fn polyline_px(&mut self, points: &[Vec2], pen: Pen, clipped: bool) {
        if !self.in_legend {
            self.drawn.push(Swatch::Line(pen));
        }
        self.strokes
            .extend(points.windows(2).map(|pair| (pair[0], pair[1])));
        let mut pb = PathBuilder::new();
        for (i, p) in points.iter().enumerate() {
            if i == 0 {
                pb.move_to(p.x, p.y)
            } else {
                pb.line_to(p.x, p.y)
            }
        }
        if let Some(path) = pb.finish() {
            self.stroke_px(&path, &pen, clipped);
        }
    }

    /// A line between two section points.
    pub fn line(&mut self, a: Vec2, b: Vec2, pen: Pen) {
        let (a, b) = (self.px(a), self.px(b));
        self.polyline_px(&[a, b], pen, true);
    }

    /// An arrow from `a` to `b` (section points) with a filled head at `b`.
    pub fn arrow(&mut self, a: Vec2, b: Vec2, pen: Pen) {
        let (a, b) = (self.px(a), self.px(b));
        self.arrow_px(a, b, pen, true);
    }

    /// An arrow between pixel points.
    pub fn arrow_px(&mut self, a: Vec2, b: Vec2, pen: Pen, clipped: bool) {
        let dir = (b - a).normalize_or_zero();
        if dir == Vec2::ZERO {
            return;
        }
        if !self.in_legend {
            self.drawn.push(Swatch::Arrow(pen));
        }
        let head = 4.0 * pen.width + 6.0;
        let base = b - dir * head;
        self.polyline_px(&[a, base + dir * 1.0], pen, clipped);
        let side = dir.perp() * head * 0.45;
        let mut pb = PathBuilder::new();
        pb.move_to(b.x, b.y);
        pb.line_to(base.x + side.x, base.y + side.y);
        pb.line_to(base.x - side.x, base.y - side.y);
        pb.close();
        if let Some(path) = pb.finish() {
            self.fill_px(&path, pen.color, clipped);
        }
    }

    /// A filled polygon in section coordinates.
    pub fn polygon(&mut self, points: &[Vec2], color: Color) {
        let mut pb = PathBuilder::new();
        for (i, p) in points.iter().enumerate() {
            let p = self.px(*p);
            if i == 0 {
                pb.move_to(p.x, p.y)
            } else {
                pb.line_to(p.x, p.y)
            }
        }
        pb.close();
        if let Some(path) = pb.finish() {
            self.fill_px(&path, color, true);
        }
    }

    /// A circle in section coordinates, filled and/or outlined.
    pub fn circle(&mut self, center: Vec2, radius: f32, fill: Option<Color>, outline: Option<Pen>) {
        let c = self.px(center);
        let Some(path) = PathBuilder::from_circle(c.x, c.y, radius * self.scale) else {
            return;
        };
        if let Some(color) = fill {
            self.fill_px(&path, color, true);
            self.disks.push((c, radius * self.scale));
        }
        if let Some(pen) = outline {
            self.stroke_px(&path, &pen, true);
        }
    }

    /// A dot of `radius` pixels at a pixel point, with a white rim.
    pub fn dot_px(&mut self, p: Vec2, radius: f32, color: Color, clipped: bool) {
        let r = radius + 1.5;
        if !self.in_legend {
            self.drawn.push(Swatch::Dot(color));
        }
        self.marks.push((p.x - r, p.y - r, p.x + r, p.y + r));
        if let Some(path) = PathBuilder::from_circle(p.x, p.y, radius + 1.5) {
            self.fill_px(&path, Color::WHITE, clipped);
        }
        if let Some(path) = PathBuilder::from_circle(p.x, p.y, radius) {
            self.fill_px(&path, color, clipped);
        }
    }

    /// A dot at a section point.
    pub fn dot(&mut self, p: Vec2, radius: f32, color: Color) {
        let p = self.px(p);
        self.dot_px(p, radius, color, true);
    }

    /// An arc of `radius` pixels around a section point, from angle `a0` to `a1` (radians,
    /// counter-clockwise from the section's x axis).
    pub fn arc(&mut self, center: Vec2, radius: f32, a0: f32, a1: f32, pen: Pen) {
        let c = self.px(center);
        let steps = 48;
        let points: Vec<Vec2> = (0..=steps)
            .map(|i| {
                let a = a0 + (a1 - a0) * i as f32 / steps as f32;
                c + Vec2::new(a.cos(), -a.sin()) * radius
            })
            .collect();
        self.polyline_px(&points, pen, true);
    }
    /// Writes 8-bit RGB pixels straight into the canvas with their top-left corner at
    /// `(x0, y0)` (for heat maps).
    pub fn blit_rgb(&mut self, x0: u32, y0: u32, width: u32, height: u32, rgb: &[u8]) {
        let stride = self.size.0;
        let pixels = self.pixmap.pixels_mut();
        for y in 0..height.min(self.size.1.saturating_sub(y0)) {
            for x in 0..width.min(stride.saturating_sub(x0)) {
                let i = ((y * width + x) * 3) as usize;
                let (r, g, b) = (rgb[i], rgb[i + 1], rgb[i + 2]);
                pixels[((y0 + y) * stride + x0 + x) as usize] =
                    tiny_skia::ColorU8::from_rgba(r, g, b, 255).premultiply();
            }
        }
    }

    /// The finished diagram, with its labels placed and drawn on top.
    pub fn into_pixmap(self) -> Pixmap {
        self.into_figure().pixmap
    }

    /// The finished diagram, with its labels placed and drawn on top, and how many of them
    /// found no clear spot.
    pub fn into_figure(mut self) -> Figure {
        let (labels_on_marks, labels_on_lines) = self.place_labels();
        let (legend_undrawn, unexplained) = super::audit::legend(&self.legend_entries, &self.drawn);
        Figure {
            pixmap: self.pixmap,
            labels_on_marks,
            labels_on_lines,
            legend_undrawn,
            unexplained,
            texts_cut: self.texts_cut,
        }
    }
}

impl Default for Canvas {
    fn default() -> Self {
        Canvas::new()
    }
}
