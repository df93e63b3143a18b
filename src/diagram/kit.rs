//! The drawing kit the diagrams share: the section plane, the canvas with its pens, text,
//! arrows, labels placed clear of each other, legend, frame and scale bar, and the palette.
//! Nothing here knows about rays or scenes.

use glam::{Vec2, Vec3};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, Path, PathBuilder, Pixmap, Rect, Stroke,
    StrokeDash, Transform,
};

use super::{text, trim_number};

/// Width and height of every diagram, in pixels: 1200×800 reads well on a slide.
pub const SIZE: (u32, u32) = (1200, 800);

/// Text sizes, in pixels.
pub const TITLE_SIZE: f32 = 24.0;
pub const LABEL_SIZE: f32 = 17.0;

/// The diagram palette: Okabe–Ito colours, which stay distinct for colour-blind readers.
pub mod palette {
    use tiny_skia::Color;

    /// An opaque colour from 8-bit sRGB components, usable in constants.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        // SAFETY: every component is n/255 with n ≤ 255, so inside [0, 1] as required.
        unsafe {
            Color::from_rgba_unchecked(r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0)
        }
    }
    pub const BLACK: Color = rgb(0, 0, 0);
    pub const WHITE: Color = rgb(255, 255, 255);
    pub const GREY: Color = rgb(120, 120, 120);
    pub const LIGHT_GREY: Color = rgb(200, 200, 200);
    pub const ORANGE: Color = rgb(230, 159, 0);
    pub const SKY_BLUE: Color = rgb(86, 180, 233);
    pub const GREEN: Color = rgb(0, 158, 115);
    pub const BLUE: Color = rgb(0, 114, 178);
    pub const VERMILION: Color = rgb(213, 94, 0);
    pub const PURPLE: Color = rgb(204, 121, 167);
}

/// A plane through `origin` spanned by the unit, perpendicular vectors `x` and `y`: the
/// section a diagram shows. A point projects to `((p − o)·x, (p − o)·y)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    pub origin: Vec3,
    pub x: Vec3,
    pub y: Vec3,
}

impl Section {
    /// The plane through `origin` that holds the ray direction `dir` and the unit vector
    /// `axis` (perpendicular to `dir` or not): `axis` and the part of `dir` perpendicular to
    /// it. Returns that perpendicular part, normalised: "forward" within the plane.
    pub fn forward_within(dir: Vec3, axis: Vec3) -> Vec3 {
        (dir - dir.dot(axis) * axis).normalize()
    }

    pub fn project(&self, p: Vec3) -> Vec2 {
        let d = p - self.origin;
        Vec2::new(d.dot(self.x), d.dot(self.y))
    }

    /// Unit normal of the plane.
    pub fn normal(&self) -> Vec3 {
        self.x.cross(self.y)
    }

    /// The circle in which the plane cuts a sphere: centre and radius in section
    /// coordinates, or `None` if the plane misses it.
    pub fn cut_sphere(&self, center: Vec3, radius: f32) -> Option<(Vec2, f32)> {
        let off = (center - self.origin).dot(self.normal());
        let r2 = radius * radius - off * off;
        (r2 > 0.0).then(|| (self.project(center), r2.sqrt()))
    }

    /// The line in which the plane cuts another plane, as a point and a unit direction in
    /// section coordinates; `None` when the two are parallel.
    pub fn cut_plane(&self, point: Vec3, normal: Vec3) -> Option<(Vec2, Vec2)> {
        // Points o + a·x + b·y with n·(o + a·x + b·y − p) = 0: a line in (a, b).
        let (nx, ny) = (normal.dot(self.x), normal.dot(self.y));
        let k = normal.dot(point - self.origin);
        let len2 = nx * nx + ny * ny;
        if !(len2 > 1e-12) {
            return None;
        }
        let foot = Vec2::new(nx, ny) * (k / len2);
        Some((foot, Vec2::new(-ny, nx).normalize()))
    }
}

/// A stroke style: colour, width in pixels, and an optional dash pattern.
#[derive(Clone, Copy, Debug)]
pub struct Pen {
    pub color: Color,
    pub width: f32,
    pub dashed: bool,
}

impl Pen {
    pub const fn solid(color: Color, width: f32) -> Pen {
        Pen {
            color,
            width,
            dashed: false,
        }
    }
    pub const fn dashed(color: Color, width: f32) -> Pen {
        Pen {
            color,
            width,
            dashed: true,
        }
    }
}

/// One row of a legend.
#[derive(Clone, Debug)]
pub enum Swatch {
    Line(Pen),
    Arrow(Pen),
    Dot(Color),
    Fill(Color),
}

/// Where a label sits relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    Left,
    Center,
    Right,
}

/// A pixel rectangle `(x0, y0, x1, y1)`.
pub type Area = (f32, f32, f32, f32);

/// A diagram being drawn: the pixmap, the current mapping from section coordinates to
/// pixels, and the boxes of the labels placed so far (so new labels avoid them).
pub struct Canvas {
    pixmap: Pixmap,
    size: (u32, u32),
    area: Area,
    scale: f32,
    center_world: Vec2,
    clip: Option<Mask>,
    placed: Vec<Area>,
    /// Labels placed but not yet drawn: they go on top of everything, in [`Canvas::into_pixmap`].
    pending: Vec<(String, Vec2, Anchor, Color)>,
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

fn overlaps(a: &Area, b: &Area) -> bool {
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
            pending: Vec::new(),
        }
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

    fn stroke_px(&mut self, path: &Path, pen: &Pen, clipped: bool) {
        let mask = if clipped { self.clip.as_ref() } else { None };
        self.pixmap.stroke_path(
            path,
            &paint(pen.color),
            &stroke(pen),
            Transform::identity(),
            mask,
        );
    }

    fn fill_px(&mut self, path: &Path, color: Color, clipped: bool) {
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
        }
        if let Some(pen) = outline {
            self.stroke_px(&path, &pen, true);
        }
    }

    /// A dot of `radius` pixels at a pixel point, with a white rim.
    pub fn dot_px(&mut self, p: Vec2, radius: f32, color: Color, clipped: bool) {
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

    /// The finished diagram, with the placed labels drawn on top.
    pub fn into_pixmap(mut self) -> Pixmap {
        for (text, p, anchor, color) in std::mem::take(&mut self.pending) {
            self.text_px(&text, LABEL_SIZE, p, anchor, color);
        }
        self.pixmap
    }
}

impl Default for Canvas {
    fn default() -> Self {
        Canvas::new()
    }
}
