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
use crate::raylog::{PixelLog, RayCounts, TraceLog};
use crate::tracer::{TraceFn, Tracer};

/// How to render, apart from the scene and the camera.
#[derive(Clone, Debug)]
pub struct RenderOptions<'a> {
    /// Rays per pixel, at least 1.
    pub spp: u32,
    /// Worker threads; 0 means one per core.
    pub threads: usize,
    /// Pixels `(x, y)` whose rays are logged for `--explain` and the diagram.
    pub probes: Vec<(u32, u32)>,
    /// Counts finished rows, for a progress indicator; `None` for no progress.
    pub progress: Option<&'a AtomicUsize>,
    /// Keep each pixel's ray count and deepest ray (for chapter 7's heat maps).
    pub pixel_stats: bool,
}

impl Default for RenderOptions<'_> {
    fn default() -> Self {
        RenderOptions {
            spp: 1,
            threads: 0,
            probes: Vec::new(),
            progress: None,
            pixel_stats: false,
        }
    }
}

/// A finished render: linear pixels, what it cost, and the logs of the probe pixels.
#[derive(Clone, Debug)]
pub struct Render {
    pub width: u32,
    pub height: u32,
    pub spp: u32,
    /// Row-major, top row first, linear RGB.
    pub pixels: Vec<Vec3>,
    pub counts: RayCounts,
    pub max_depth_reached: u32,
    /// Shadow rays blocked by the surface they started on (chapter 4; 0 before).
    pub self_occluded_rays: u64,
    /// Pixels with at least one such ray: the pixels shadow acne spoils.
    pub acne_pixels: u64,
    /// One per probe pixel, in the order asked.
    pub probes: Vec<PixelLog>,
    /// Per pixel, row-major: rays traced and the deepest ray; empty unless
    /// `RenderOptions::pixel_stats`.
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
}

/// What one pixel cost (chapter 7's heat maps).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelStats {
    /// Rays traced for the pixel, all kinds, all samples.
    pub rays: u32,
    /// The deepest reflection or refraction level its rays reached.
    pub depth: u32,
}

// ANCHOR: compute_image
/// The course's `computeImage()`: for every pixel, `spp` primary rays from the camera, each
/// followed by the chapter's `trace`, and the mean of their colours. Rows are rendered in
/// parallel, each with tracers of its own.
pub fn compute_image(
    camera: &Camera,
    tracer: &Tracer,
    options: &RenderOptions,
    trace: TraceFn,
) -> Render {
    let start = Instant::now();
    let spp = options.spp.max(1);
    let mut image = Image::new(camera.width, camera.height, options.pixel_stats);
    let rows = in_parallel(options.threads, image.rows(), |y, mut row| {
        let mut tally = RowTally::default();
        for x in 0..camera.width {
            // A tracer for this pixel: it counts the pixel's rays, and logs them for a probe.
            let probe = options.probes.iter().position(|&p| p == (x, y));
            let mut pixel = tracer.fresh(probe.is_some());
            let mut sum = Vec3::ZERO;
            for sample in 0..spp {
                pixel.log.sample = sample;
                sum += trace(&mut pixel, &camera.primary_ray(x, y, sample));
            }
            let color = sum / spp as f32;
            row.set(x, color, &pixel.log);
            tally.add(pixel.log, probe, (x, y, spp, color));
        }
        if let Some(done) = options.progress {
            done.fetch_add(1, Ordering::Relaxed);
        }
        tally
    });
    image.finish(rows, spp, start.elapsed().as_secs_f64())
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
    fn set(&mut self, x: u32, color: Vec3, log: &TraceLog) {
        self.pixels[x as usize] = color;
        if let Some(stats) = self.stats.get_mut(x as usize) {
            stats.rays = log.counts.total() as u32;
            stats.depth = log.max_depth_reached;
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

    /// The rows, top first, each a slice of the one buffer (and of the statistics, or an
    /// empty slice when none are kept).
    fn rows(&mut self) -> Vec<Row<'_>> {
        let w = self.width as usize;
        let mut stats: Vec<&mut [PixelStats]> = self.stats.chunks_mut(w).collect();
        stats.resize_with(self.height as usize, Default::default);
        self.pixels
            .chunks_mut(w)
            .zip(stats)
            .map(|(pixels, stats)| Row { pixels, stats })
            .collect()
    }

    /// The finished render: the rows' tallies summed in row order.
    fn finish(self, rows: (Vec<RowTally>, usize), spp: u32, seconds: f64) -> Render {
        let (tallies, threads) = rows;
        let mut total = RowTally::default();
        for tally in tallies {
            total.log.add_counts(&tally.log);
            total.acne_pixels += tally.acne_pixels;
            total.probes.extend(tally.probes);
        }
        total.probes.sort_by_key(|(index, _)| *index);
        Render {
            width: self.width,
            height: self.height,
            spp,
            pixels: self.pixels,
            counts: total.log.counts,
            max_depth_reached: total.log.max_depth_reached,
            self_occluded_rays: total.log.self_occluded,
            acne_pixels: total.acne_pixels,
            probes: total.probes.into_iter().map(|(_, log)| log).collect(),
            pixel_stats: self.stats,
            seconds,
            threads,
        }
    }
}

/// What a row's pixels add up to: their ray counts, the pixels shadow acne spoils, and the
/// logs of its probe pixels (with their place in `RenderOptions::probes`).
#[derive(Default)]
struct RowTally {
    log: TraceLog,
    acne_pixels: u64,
    probes: Vec<(usize, PixelLog)>,
}

impl RowTally {
    /// Adds one finished pixel: its log, whether it is a probe (and which), and, for a
    /// probe, its place and colour.
    fn add(
        &mut self,
        log: TraceLog,
        probe: Option<usize>,
        (x, y, spp, color): (u32, u32, u32, Vec3),
    ) {
        self.acne_pixels += u64::from(log.self_occluded > 0);
        self.log.add_counts(&log);
        if let Some(index) = probe {
            let log = log.rays.unwrap_or_default();
            self.probes.push((
                index,
                PixelLog {
                    x,
                    y,
                    samples: spp,
                    color,
                    log,
                },
            ));
        }
    }
}

/// Runs `render_row` on every row, on `threads` worker threads (0: one per core), and
/// returns the rows' results in row order with the number of threads used. Without a
/// thread pool, serially: the result is the same either way.
fn in_parallel<T: Send>(
    threads: usize,
    rows: Vec<Row<'_>>,
    render_row: impl Fn(u32, Row<'_>) -> T + Sync,
) -> (Vec<T>, usize) {
    let render = |(y, row): (usize, Row<'_>)| render_row(y as u32, row);
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => (
            pool.install(|| {
                rows.into_par_iter()
                    .enumerate()
                    // One row per task, so an idle thread can always take one. Without it,
                    // on chapter 5's uneven rows two threads rendered only 1.6× as fast as
                    // one (docs/performance.md).
                    .with_max_len(1)
                    .map(render)
                    .collect()
            }),
            pool.current_num_threads(),
        ),
        Err(_) => (rows.into_iter().enumerate().map(render).collect(), 1),
    }
}
