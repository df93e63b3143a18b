//! Chapter 10 — Whitted's adaptive supersampling (1980): trace a pixel's four corners; where they differ
//! by more than a threshold, split the pixel into four and trace the new corners, down to a
//! deepest level; the pixel is the mean of its squares, each the mean of its corners.
//!
//! A pixel shares its left corners with the pixel before it in the row, so a flat region
//! costs about two rays per pixel (its top and bottom corners); rows are traced on their own
//! (so that any number of threads gives the same bytes), which traces each corner between
//! two rows twice. The rays are pinhole rays through the exact points: no lens.

use glam::Vec3;

use crate::camera::Camera;
use crate::render::{PixelRays, PixelRule, RowRule, Trace};
use crate::sampling::SampleIndex;
use crate::tracer::Tracer;

/// `--adaptive T --max-level N`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adaptive {
    /// Split a square when its corners differ by more than this in some channel.
    pub threshold: f32,
    /// The deepest split: level L squares are 2^−L of a pixel across.
    pub max_level: u32,
}

/// The most levels `--max-level` accepts: 8 is 256 × 256 squares in a pixel.
pub const MAX_LEVEL: u32 = 8;

/// The `n` an adaptive pixel's points are numbered out of (the count is not known before
/// the pixel is done): more than level 8's (2⁸ + 1)² points.
const POINTS: u32 = 1 << 17;

/// A pixel's two left corners, top and bottom, carried from the pixel before it in a row.
pub type LeftCorners = Option<(Vec3, Vec3)>;

impl Adaptive {
    // ANCHOR: adaptive_pixel
    /// The colour of pixel `(x, y)`: its corners (the left ones from `left`, when the pixel
    /// before it traced them), then [`Adaptive::square`]. Leaves its right corners in `left`
    /// for the next pixel.
    pub fn pixel(
        &self,
        tracer: &mut Tracer,
        camera: &Camera,
        trace: Trace,
        (x, y): (u32, u32),
        left: &mut LeftCorners,
    ) -> Vec3 {
        // Each point traced is a sample of its own for the lights' points (chapter 10's
        // area lights): numbered in the order the pixel traces them.
        let seed = tracer.settings.sampling.seed;
        let mut k = 0;
        let mut at = |px: f32, py: f32| {
            tracer.set_sample(SampleIndex {
                pixel: (x, y),
                k,
                n: POINTS,
                seed,
            });
            k += 1;
            trace(tracer, &camera.ray_at(px, py))
        };
        let (x0, y0) = (x as f32, y as f32);
        let (top_left, bottom_left) = match *left {
            Some(corners) => corners,
            None => (at(x0, y0), at(x0, y0 + 1.0)),
        };
        let top_right = at(x0 + 1.0, y0);
        let bottom_right = at(x0 + 1.0, y0 + 1.0);
        *left = Some((top_right, bottom_right));
        let corners = [top_left, top_right, bottom_left, bottom_right];
        self.square(&mut at, (x0, y0), 1.0, corners, 0)
    }

    /// The mean colour of the square of side `size` with top-left corner `(x, y)` and these
    /// `corners` (top left, top right, bottom left, bottom right): the corners' mean, or,
    /// where they differ by more than the threshold and the level allows, the mean of its
    /// four quarters, tracing the five points they add (the edges' midpoints and the centre).
    pub fn square(
        &self,
        at: &mut impl FnMut(f32, f32) -> Vec3,
        (x, y): (f32, f32),
        size: f32,
        corners: [Vec3; 4],
        level: u32,
    ) -> Vec3 {
        let [a, b, c, d] = corners;
        let lo = a.min(b).min(c.min(d));
        let hi = a.max(b).max(c.max(d));
        if level >= self.max_level || (hi - lo).max_element() <= self.threshold {
            return (a + b + c + d) / 4.0;
        }
        let h = size / 2.0;
        let top = at(x + h, y);
        let left = at(x, y + h);
        let centre = at(x + h, y + h);
        let right = at(x + size, y + h);
        let bottom = at(x + h, y + size);
        let quarters = [
            ((x, y), [a, top, left, centre]),
            ((x + h, y), [top, b, centre, right]),
            ((x, y + h), [left, centre, c, bottom]),
            ((x + h, y + h), [centre, right, bottom, d]),
        ];
        let mut sum = Vec3::ZERO;
        for (corner, q) in quarters {
            sum += self.square(at, corner, h, q, level + 1);
        }
        sum / 4.0
    }
    // ANCHOR_END: adaptive_pixel
}

impl PixelRule for Adaptive {
    fn row(&self) -> Box<dyn RowRule + '_> {
        Box::new(AdaptiveRow {
            rule: self,
            left: None,
        })
    }

    /// A pixel takes as many rays as its corners ask for: no fixed number.
    fn reported_spp(&self, _: u32) -> PixelRays {
        PixelRays::AsNeeded
    }
}

/// Adaptive supersampling along one row: the corners the pixel to the left traced.
struct AdaptiveRow<'a> {
    rule: &'a Adaptive,
    left: LeftCorners,
}

impl RowRule for AdaptiveRow<'_> {
    fn pixel(
        &mut self,
        tracer: &mut Tracer,
        camera: &Camera,
        trace: Trace,
        pixel: (u32, u32),
        _spp: u32,
    ) -> (Vec3, u32) {
        let color = self
            .rule
            .pixel(tracer, camera, trace, pixel, &mut self.left);
        // The points are numbered from 0: the last one's number says how many were traced.
        (color, tracer.sample().k + 1)
    }
}
