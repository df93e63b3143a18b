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
use rayon::prelude::*;

use crate::camera::Camera;
use crate::ray::Ray;
use crate::raylog::{PixelLog, RayCounts, TraceLog};
use crate::sampling::SampleIndex;
pub use crate::tally::PixelStats;
use crate::tally::{self, SLOTS, Tally};
use crate::tracer::Tracer;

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

    /// The rays per pixel the render reports for `spp` asked: 0 for a rule whose pixels
    /// take as many as they need.
    fn reported_spp(&self, spp: u32) -> u32 {
        spp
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
    /// Rays per pixel; 0 under a [`PixelRule`] whose pixels take as many as they need
    /// (adaptive supersampling).
    pub spp: u32,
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
    let spp = options.pixels.map_or(spp, |rule| rule.reported_spp(spp));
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

/// The image being rendered, with its optional per-pixel statistics.
struct Image {
    width: u32,
    height: u32,
    pixels: Vec<Vec3>,
    stats: Vec<PixelStats>,
}

/// One row of the image, to write pixels into.
struct Row<'a> {
    pixels: &'a mut [Vec3],
    stats: &'a mut [PixelStats],
}

impl Row<'_> {
    /// Writes pixel `x` and, when statistics are kept, what its rays cost.
    fn set(&mut self, x: u32, color: Vec3, stats: PixelStats) {
        self.pixels[x as usize] = color;
        if let Some(s) = self.stats.get_mut(x as usize) {
            *s = stats;
        }
    }
}

impl Image {
    fn new(width: u32, height: u32, pixel_stats: bool) -> Image {
        let n = width as usize * height as usize;
        Image {
            width,
            height,
            pixels: vec![Vec3::ZERO; n],
            stats: vec![PixelStats::default(); if pixel_stats { n } else { 0 }],
        }
    }

    /// The rows to trace with their `y`, top first, each a slice of the one buffer (and of
    /// the statistics, or an empty slice when none are kept): every row, or under
    /// `probe_rows_only` those holding a probe pixel.
    fn rows(&mut self, options: &RenderOptions) -> Vec<(u32, Row<'_>)> {
        let w = self.width as usize;
        let mut stats: Vec<&mut [PixelStats]> = self.stats.chunks_mut(w).collect();
        stats.resize_with(self.height as usize, Default::default);
        let wanted = |y: u32| !options.probe_rows_only || options.probes.iter().any(|p| p.1 == y);
        (0..self.height)
            .zip(self.pixels.chunks_mut(w).zip(stats))
            .filter(|(y, _)| wanted(*y))
            .map(|(y, (pixels, stats))| (y, Row { pixels, stats }))
            .collect()
    }

    /// The finished render: the rows' tallies summed in row order.
    fn finish(self, rows: (Vec<RowTally>, usize), spp: u32, seconds: f64) -> Render {
        let (rows, threads) = rows;
        let (mut log, mut probes) = (TraceLog::counting(), Vec::new());
        let (mut tallies, mut tally_pixels) = ([0; SLOTS], [0; SLOTS]);
        for row in rows {
            log.add_counts(&row.tracer.log);
            probes.extend(row.logs);
            for slot in 0..SLOTS {
                tallies[slot] += row.tallies[slot];
                tally_pixels[slot] += row.tally_pixels[slot];
            }
        }
        probes.sort_by_key(|(index, _)| *index);
        Render {
            width: self.width,
            height: self.height,
            spp,
            pixels: self.pixels,
            counts: log.counts,
            max_depth_reached: log.max_depth_reached,
            tallies,
            tally_pixels,
            probes: probes.into_iter().map(|(_, log)| log).collect(),
            pixel_stats: self.stats,
            seconds,
            threads,
        }
    }
}

/// A row's tracer and what its pixels add up to: their ray counts, each figure the modules
/// count ([`crate::tally`]) and the pixels with a share of it, and the logs of its probe
/// pixels (with their place in `RenderOptions::probes`).
///
/// One tracer counts the whole row; a pixel's own figures (for the heat maps) are what the
/// counts grew by while it was traced. A probe pixel gets a logging tracer of its own,
/// whose counts join the row's when the pixel is done.
struct RowTally<'s> {
    tracer: Tracer<'s>,
    /// The row's probe pixels: column and place in `RenderOptions::probes`.
    probes: Vec<(u32, usize)>,
    /// The probe pixel being traced, with its place and its tracer.
    probe: Option<(usize, Tracer<'s>)>,
    /// The row's rays and deepest ray before the pixel being traced, and the thread's
    /// figures then.
    before: (u64, u32),
    tallies_before: [u64; SLOTS],
    tallies: [u64; SLOTS],
    tally_pixels: [u64; SLOTS],
    logs: Vec<(usize, PixelLog)>,
}

impl<'s> RowTally<'s> {
    fn new(tracer: &Tracer<'s>, probes: &[(u32, u32)], y: u32) -> RowTally<'s> {
        RowTally {
            tracer: tracer.fresh(false),
            probes: (probes.iter().enumerate())
                .filter(|(_, p)| p.1 == y)
                .map(|(i, p)| (p.0, i))
                .collect(),
            probe: None,
            before: (0, 0),
            tallies_before: [0; SLOTS],
            tallies: [0; SLOTS],
            tally_pixels: [0; SLOTS],
            logs: Vec::new(),
        }
    }

    /// The tracer for pixel `x` of the row.
    fn start_pixel(&mut self, x: u32) -> &mut Tracer<'s> {
        self.tallies_before = tally::read_all();
        if let Some(&(_, index)) = self.probes.iter().find(|(px, _)| *px == x) {
            let probe = self.probe.insert((index, self.tracer.fresh(true)));
            return &mut probe.1;
        }
        let log = &mut self.tracer.log;
        self.before = (log.counts.total(), log.max_depth_reached);
        log.max_depth_reached = 0;
        &mut self.tracer
    }

    /// What pixel `(x, y)` (of `spp` samples, `color`) cost, once it is traced; a probe
    /// pixel's log is kept.
    fn end_pixel(&mut self, (x, y, spp): (u32, u32, u32), color: Vec3) -> PixelStats {
        let now = tally::read_all();
        let mut shares = [0; SLOTS];
        for slot in 0..SLOTS {
            let share = now[slot] - self.tallies_before[slot];
            self.tallies[slot] += share;
            self.tally_pixels[slot] += u64::from(share > 0);
            shares[slot] = share as u32;
        }
        let Some((index, mut probe)) = self.probe.take() else {
            let log = &mut self.tracer.log;
            let (rays, depth) = self.before;
            let stats = PixelStats {
                rays: (log.counts.total() - rays) as u32,
                depth: log.max_depth_reached,
                tallies: shares,
            };
            log.max_depth_reached = log.max_depth_reached.max(depth);
            return stats;
        };
        let rays = probe.take_rays().unwrap_or_default();
        let log = probe.log;
        self.tracer.log.add_counts(&log);
        let stats = PixelStats {
            rays: log.counts.total() as u32,
            depth: log.max_depth_reached,
            tallies: shares,
        };
        let pixel = PixelLog {
            x,
            y,
            samples: spp,
            color,
            log: rays,
        };
        self.logs.push((index, pixel));
        stats
    }
}

/// Runs `render_row` on each of `rows` (with its `y`), on `threads` worker threads (0: one
/// per core), and returns the rows' results in row order with the number of threads used.
/// Without a thread pool, serially: the result is the same either way.
fn in_parallel<T: Send>(
    threads: usize,
    rows: Vec<(u32, Row<'_>)>,
    render_row: impl Fn(u32, Row<'_>) -> T + Sync,
) -> (Vec<T>, usize) {
    let render = |(y, row): (u32, Row<'_>)| render_row(y, row);
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => (
            pool.install(|| {
                rows.into_par_iter()
                    // One row per task, so an idle thread can always take one. Without it,
                    // on chapter 5's uneven rows two threads rendered only 1.6× as fast as
                    // one (docs/performance.md).
                    .with_max_len(1)
                    .map(render)
                    .collect()
            }),
            pool.current_num_threads(),
        ),
        Err(_) => (rows.into_iter().map(render).collect(), 1),
    }
}
