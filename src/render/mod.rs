//! `compute_image`: spawn one or more primary rays per pixel from the camera, trace each,
//! and average — in parallel, with the same bytes for any number of threads.
//!
//! Rows are independent: each is rendered by one thread into its own slice of the one image
//! buffer, with its own ray counts, and the counts are summed in row order. Nothing depends
//! on which thread ran which row, so `--threads 1` and `--threads 8` give identical images
//! and counts.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use glam::Vec3;

mod rows;

use crate::camera::Camera;
use crate::ray::Ray;
use crate::raylog::{PixelLog, RayCounts};
use crate::sampling::SampleIndex;
pub use crate::tally::PixelStats;
use crate::tally::{SLOTS, Tally};
use crate::tracer::Tracer;
use rows::{Image, RowTally, in_parallel};

/// How to render, apart from the scene and the camera.
#[derive(Clone)]
pub struct RenderOptions<'a> {
    /// Rays per pixel, at least 1.
    pub spp: u32,
    /// Worker threads; 0 means one per core.
    pub threads: usize,
    /// Pixels `(x, y)` whose rays are logged for `--explain` and the diagram.
    pub probes: Vec<(u32, u32)>,
    /// Counts finished rows, for a progress indicator; `None` for no progress.
    pub progress: Option<&'a AtomicUsize>,
    /// Keep what each pixel cost ([`PixelStats`]: its rays, its deepest ray, its share of
    /// every figure the modules count), for the heat maps.
    pub pixel_stats: bool,
    /// How a pixel is made from its rays, when not as the mean of `spp` rays placed by the
    /// sampling ([`mean_of_samples`]): a chapter's own [`PixelRule`].
    pub pixels: Option<&'a dyn PixelRule>,
    /// Trace only the rows that hold a probe pixel, and leave the rest black: the probes'
    /// logs (and so the diagram) are exactly the full render's, since rows are independent,
    /// for a few hundredths of the time. The image and the counts are the probe rows' only.
    pub probe_rows_only: bool,
}

/// A chapter's `trace()` of a primary ray, as the pixel rules call it.
pub type Trace<'t> = &'t (dyn Fn(&mut Tracer, &Ray) -> Vec3 + Sync);

/// A way of making a pixel from primary rays other than the mean of `spp` samples (Whitted's
/// adaptive supersampling, the business card's own pixel).
pub trait PixelRule: Sync {
    /// The rule for one row, made afresh at the start of each (so that rows are
    /// independent and any number of threads gives the same bytes); it may remember what
    /// the pixel to its left traced.
    fn row(&self) -> Box<dyn RowRule + '_>;

    /// The rays per pixel the render reports for `spp` asked: [`PixelRays::AsNeeded`] for
    /// a rule whose pixels take as many as they need.
    fn reported_spp(&self, spp: u32) -> PixelRays {
        PixelRays::Each(spp)
    }
}

/// How many primary rays each pixel of a render took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelRays {
    /// `n` for every pixel (`n ≥ 1`).
    Each(u32),
    /// As many as each pixel needed (Whitted's adaptive supersampling).
    AsNeeded,
}

impl PixelRays {
    /// The number the `--json` summary gives: `n`, or 0 for as many as each needed.
    pub fn json(self) -> u32 {
        match self {
            PixelRays::Each(n) => n,
            PixelRays::AsNeeded => 0,
        }
    }
}

/// A [`PixelRule`] within one row.
pub trait RowRule {
    /// The colour of pixel `(x, y)` from `spp` asked, traced with `trace` by the pixel's
    /// tracer (which logs, for a probe pixel), and how many samples it took.
    fn pixel(
        &mut self,
        tracer: &mut Tracer,
        camera: &Camera,
        trace: Trace,
        pixel: (u32, u32),
        spp: u32,
    ) -> (Vec3, u32);
}

impl Default for RenderOptions<'_> {
    fn default() -> Self {
        RenderOptions {
            spp: 1,
            threads: 0,
            probes: Vec::new(),
            progress: None,
            pixel_stats: false,
            pixels: None,
            probe_rows_only: false,
        }
    }
}

/// A finished render: linear pixels, what it cost, and the logs of the probe pixels.
#[derive(Clone, Debug)]
pub struct Render {
    pub width: u32,
    pub height: u32,
    /// Rays per pixel: the same for each, or as many as each needs under a [`PixelRule`]
    /// such as adaptive supersampling.
    pub spp: PixelRays,
    /// Row-major, top row first, linear RGB.
    pub pixels: Vec<Vec3>,
    pub counts: RayCounts,
    pub max_depth_reached: u32,
    /// Each slot's figure ([`crate::tally`]) over the whole render, and the pixels whose
    /// share of it is not zero: ask with [`Render::total`] and [`Render::pixels_with`].
    tallies: [u64; SLOTS],
    tally_pixels: [u64; SLOTS],
    /// One per probe pixel, in the order asked.
    pub probes: Vec<PixelLog>,
    /// Per pixel, row-major: what it cost; empty unless `RenderOptions::pixel_stats`.
    pub pixel_stats: Vec<PixelStats>,
    /// Wall-clock time of the render alone.
    pub seconds: f64,
    /// Worker threads actually used.
    pub threads: usize,
}

impl Render {
    pub fn pixel(&self, x: u32, y: u32) -> Vec3 {
        self.pixels[(y * self.width + x) as usize]
    }

    /// Figure `tally` over the whole render (shadow acne's rays, the tree's nodes…).
    pub fn total(&self, tally: &Tally) -> u64 {
        self.tallies[tally.slot]
    }

    /// The pixels whose share of figure `tally` is not zero (the pixels acne spoils).
    pub fn pixels_with(&self, tally: &Tally) -> u64 {
        self.tally_pixels[tally.slot]
    }
}

// ANCHOR: compute_image
/// The course's `computeImage()`: for every pixel, `spp` primary rays from the camera, each
/// followed by the chapter's `trace`, and the mean of their colours (or the chapter's own
/// [`PixelRule`], such as Whitted's adaptive corners and subdivision). Rows are rendered in
/// parallel, each with a tracer of its own.
pub fn compute_image(
    camera: &Camera,
    tracer: &Tracer,
    options: &RenderOptions,
    trace: impl Fn(&mut Tracer, &Ray) -> Vec3 + Sync,
) -> Render {
    render_rows(camera, tracer, options, &trace)
}

/// [`compute_image`]'s work, compiled once in this crate (not once per caller's `trace`,
/// where the loop's calls into this crate could not be inlined: chapter 1 ran 6–9 %
/// slower so).
fn render_rows(camera: &Camera, tracer: &Tracer, options: &RenderOptions, trace: Trace) -> Render {
    let start = Instant::now();
    let spp = options.spp.max(1);
    let mut image = Image::new(camera.width(), camera.height(), options.pixel_stats);
    let rows = in_parallel(options.threads, image.rows(options), |y, mut row| {
        let mut tally = RowTally::new(tracer, &options.probes, y);
        let mut rule = options.pixels.map(|rule| rule.row());
        for x in 0..camera.width() {
            // The row's tracer, or for a probe pixel one that logs every ray.
            let pixel = tally.start_pixel(x);
            let (color, samples) = match rule.as_mut() {
                Some(rule) => rule.pixel(pixel, camera, trace, (x, y), spp),
                None => (mean_of_samples(pixel, camera, trace, (x, y), spp), spp),
            };
            row.set(x, color, tally.end_pixel((x, y, samples), color));
        }
        if let Some(done) = options.progress {
            done.fetch_add(1, Ordering::Relaxed);
        }
        tally
    });
    let spp = options
        .pixels
        .map_or(PixelRays::Each(spp), |rule| rule.reported_spp(spp));
    image.finish(rows, spp, start.elapsed().as_secs_f64())
}

/// The mean colour of `spp` primary rays through pixel `(x, y)`, each placed by the
/// tracer's sampling (chapter 1's R2 through a pinhole until chapter 10), traced, and
/// weighted by the sampling's filter (all alike until chapter 10).
pub fn mean_of_samples(
    pixel: &mut Tracer,
    camera: &Camera,
    trace: Trace,
    (x, y): (u32, u32),
    spp: u32,
) -> Vec3 {
    let (mut sum, mut weights) = (Vec3::ZERO, 0.0);
    for sample in 0..spp {
        pixel.set_sample(SampleIndex {
            pixel: (x, y),
            k: sample,
            n: spp,
            seed: pixel.settings.sampling.seed,
        });
        // With chapter 10's tent filter a sample counts by its distance from the centre; a
        // box counts every one alike (weight 1, so this is the plain mean).
        let sampling = pixel.settings.sampling;
        let (ray, weight) = sampling.weighted_ray(camera, (x, y), sample, spp);
        sum += weight * trace(pixel, &ray);
        weights += weight;
    }
    if weights > 0.0 {
        sum / weights
    } else {
        Vec3::ZERO
    }
}
// ANCHOR_END: compute_image
