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
use crate::raylog::{PixelLog, RayCounts, TraceContext};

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

/// What one row reports besides its pixels and their statistics (which it writes in place).
struct Row {
    counts: RayCounts,
    max_depth_reached: u32,
    self_occluded_rays: u64,
    acne_pixels: u64,
    probes: Vec<(usize, PixelLog)>,
}

// ANCHOR: compute_image
/// Renders the image: for every pixel, `spp` primary rays from the camera, each followed by
/// `trace`, and the mean of their colours.
///
/// `trace` is the chapter's `trace()`; it must record every ray it traces in the
/// [`TraceContext`] (that is how rays are counted and probe pixels logged).
pub fn compute_image<F>(camera: &Camera, options: &RenderOptions, trace: F) -> Render
where
    F: Fn(&Ray, &mut TraceContext) -> Vec3 + Sync,
{
    let (width, height, spp) = (camera.width, camera.height, options.spp.max(1));
    let render_row = |y: u32, pixels: &mut [Vec3], stats: &mut [PixelStats]| -> Row {
        let mut row = Row {
            counts: RayCounts::default(),
            max_depth_reached: 0,
            self_occluded_rays: 0,
            acne_pixels: 0,
            probes: Vec::new(),
        };
        // The mean of spp primary rays through pixel (x, y).
        let shade_pixel = |x: u32, ctx: &mut TraceContext| -> Vec3 {
            let mut sum = Vec3::ZERO;
            for sample in 0..spp {
                ctx.sample = sample;
                sum += trace(&camera.primary_ray(x, y, sample), ctx);
            }
            sum / spp as f32
        };
        let mut ctx = TraceContext::counting();
        let probes_in_row: Vec<usize> = (0..options.probes.len())
            .filter(|&i| options.probes[i].1 == y)
            .collect();
        for x in 0..width {
            let probe = probes_in_row.iter().find(|&&i| options.probes[i].0 == x);
            // A probe pixel gets a context of its own that logs every ray.
            let mut logging = probe.map(|_| TraceContext::logging());
            let c = logging.as_mut().unwrap_or(&mut ctx);
            let (rays_before, occluded_before, depth_before) =
                (c.counts.total(), c.self_occluded, c.max_depth_reached);
            c.max_depth_reached = 0;
            let color = shade_pixel(x, c);
            row.acne_pixels += u64::from(c.self_occluded > occluded_before);
            if let Some(stats) = stats.get_mut(x as usize) {
                stats.rays = (c.counts.total() - rays_before) as u32;
                stats.depth = c.max_depth_reached;
            }
            c.max_depth_reached = c.max_depth_reached.max(depth_before);
            if let (Some(&index), Some(logging)) = (probe, logging) {
                row.counts.add(&logging.counts);
                row.self_occluded_rays += logging.self_occluded;
                row.max_depth_reached = row.max_depth_reached.max(logging.max_depth_reached);
                let log = logging.log.unwrap_or_default();
                row.probes.push((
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
            pixels[x as usize] = color;
        }
        row.counts.add(&ctx.counts);
        row.self_occluded_rays += ctx.self_occluded;
        row.max_depth_reached = row.max_depth_reached.max(ctx.max_depth_reached);
        if let Some(done) = options.progress {
            done.fetch_add(1, Ordering::Relaxed);
        }
        row
    };

    let start = Instant::now();
    // Parallel over rows, each written in place into the one image buffer (and the one
    // statistics buffer, when asked for); `collect` keeps the rows' reports in order.
    // Without a pool, serially.
    let (w, n) = (width as usize, width as usize * height as usize);
    let mut pixels = vec![Vec3::ZERO; n];
    let mut pixel_stats = vec![PixelStats::default(); if options.pixel_stats { n } else { 0 }];
    // Each row's slice of the statistics; an empty slice per row when none are kept.
    let stat_rows: Vec<&mut [PixelStats]> = if options.pixel_stats {
        pixel_stats.chunks_mut(w).collect()
    } else {
        (0..height).map(|_| Default::default()).collect()
    };
    let render =
        |(y, (p, s)): (usize, (&mut [Vec3], &mut [PixelStats]))| render_row(y as u32, p, s);
    let (rows, threads): (Vec<Row>, usize) = match rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads)
        .build()
    {
        Ok(pool) => (
            pool.install(|| {
                (pixels.par_chunks_mut(w).zip(stat_rows))
                    .enumerate()
                    // One row per task, so an idle thread can always take one. Without
                    // it, on chapter 5's uneven rows two threads rendered only 1.6× as fast
                    // as one (docs/performance.md).
                    .with_max_len(1)
                    .map(render)
                    .collect()
            }),
            pool.current_num_threads(),
        ),
        Err(_) => (
            pixels
                .chunks_mut(w)
                .zip(stat_rows)
                .enumerate()
                .map(render)
                .collect(),
            1,
        ),
    };
    let seconds = start.elapsed().as_secs_f64();
    // ANCHOR_END: compute_image

    let mut render = Render {
        width,
        height,
        spp,
        pixels,
        counts: RayCounts::default(),
        max_depth_reached: 0,
        self_occluded_rays: 0,
        acne_pixels: 0,
        probes: Vec::new(),
        pixel_stats,
        seconds,
        threads,
    };
    let mut probes = Vec::new();
    for row in rows {
        render.counts.add(&row.counts);
        render.self_occluded_rays += row.self_occluded_rays;
        render.acne_pixels += row.acne_pixels;
        render.max_depth_reached = render.max_depth_reached.max(row.max_depth_reached);
        probes.extend(row.probes);
    }
    probes.sort_by_key(|(index, _)| *index);
    render.probes = probes.into_iter().map(|(_, log)| log).collect();
    render
}
