//! The drawing kit the diagrams share: sizes, the palette, pens, legend swatches, anchors,
//! and the section plane a diagram cuts the scene with. The canvas that draws with them is
//! in [`super::canvas`] (shapes) and [`super::labels`] (text, labels placed clear of each
//! other, legend, frame and scale bar). Nothing here knows about rays or scenes.

use glam::{Vec2, Vec3};
use tiny_skia::{Color, Pixmap};

use crate::output::{PngColor, write_png_atomic};

/// Width and height of every diagram, in pixels: 1200×800 reads well on a slide.
pub const SIZE: (u32, u32) = (1200, 800);

/// Text sizes, in pixels.
pub const TITLE_SIZE: f32 = 24.0;
pub const LABEL_SIZE: f32 = 17.0;
/// The size of a part's heading in a figure of several parts (chapter 10's).
pub const HEADING_SIZE: f32 = 19.0;
/// The colour a figure gives the rays this run traced, beside rays it made to explain.
pub const THIS_RUN: Color = palette::BLUE;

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

    /// The segment in which the plane cuts a triangle, in section coordinates; `None` when
    /// the triangle lies wholly on one side.
    pub fn cut_triangle(&self, corners: [Vec3; 3]) -> Option<(Vec2, Vec2)> {
        let n = self.normal();
        let side = corners.map(|p| (p - self.origin).dot(n));
        let mut ends = Vec::with_capacity(2);
        for i in 0..3 {
            let j = (i + 1) % 3;
            let (a, b) = (side[i], side[j]);
            if (a <= 0.0) != (b <= 0.0) {
                let f = a / (a - b);
                ends.push(self.project(corners[i] + (corners[j] - corners[i]) * f));
            }
        }
        (ends.len() == 2).then(|| (ends[0], ends[1]))
    }
}

/// A stroke style: colour, width in pixels, and an optional dash pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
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
#[derive(Clone, Debug, PartialEq)]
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

/// A number with no trailing zeros: 0.5, 2, 0.001.
pub fn trim_number(x: f32) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A colour for an object in a diagram: its material colour, lightened, as tiny-skia wants it.
pub fn tint(linear: Vec3, lighten: f32) -> Color {
    let c = linear.clamp(Vec3::ZERO, Vec3::ONE);
    let srgb = |x: f32| crate::output::linear_to_srgb(x) * (1.0 - lighten) + lighten;
    Color::from_rgba(srgb(c.x), srgb(c.y), srgb(c.z), 1.0).unwrap_or(palette::GREY)
}

/// Writes a diagram as an RGB PNG, whole or not at all (its background is opaque white).
pub fn write(pixmap: &Pixmap, path: &std::path::Path) -> std::io::Result<()> {
    write_png_atomic(
        path,
        pixmap.width(),
        pixmap.height(),
        PngColor::Rgb8,
        &rgb_bytes(pixmap),
    )
}

/// The diagram as RGB bytes (for the image tests).
pub fn rgb_bytes(pixmap: &Pixmap) -> Vec<u8> {
    pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue()]
        })
        .collect()
}
