//! The render loop's machinery, apart from [`compute_image`](super::compute_image): the
//! image buffer and its rows, what each row's pixels cost, and the rows run in parallel.

use glam::Vec3;
use rayon::prelude::*;

use super::{PixelRays, PixelStats, Render, RenderOptions};
use crate::raylog::{PixelLog, TraceLog};
use crate::tally::{self, SLOTS};
use crate::tracer::Tracer;

/// The image being rendered, with its optional per-pixel statistics.
pub(super) struct Image {
    width: u32,
    height: u32,
    pixels: Vec<Vec3>,
    stats: Vec<PixelStats>,
}

/// One row of the image, to write pixels into.
pub(super) struct Row<'a> {
    pixels: &'a mut [Vec3],
    stats: &'a mut [PixelStats],
}

impl Row<'_> {
    /// Writes pixel `x` and, when statistics are kept, what its rays cost.
    pub(super) fn set(&mut self, x: u32, color: Vec3, stats: PixelStats) {
        self.pixels[x as usize] = color;
        if let Some(s) = self.stats.get_mut(x as usize) {
            *s = stats;
        }
    }
}

impl Image {
    pub(super) fn new(width: u32, height: u32, pixel_stats: bool) -> Image {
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
    pub(super) fn rows(&mut self, options: &RenderOptions) -> Vec<(u32, Row<'_>)> {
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
    pub(super) fn finish(
        self,
        rows: (Vec<RowTally>, usize),
        spp: PixelRays,
        seconds: f64,
    ) -> Render {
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
pub(super) struct RowTally<'s> {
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
    pub(super) fn new(tracer: &Tracer<'s>, probes: &[(u32, u32)], y: u32) -> RowTally<'s> {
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
    pub(super) fn start_pixel(&mut self, x: u32) -> &mut Tracer<'s> {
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
    pub(super) fn end_pixel(&mut self, (x, y, spp): (u32, u32, u32), color: Vec3) -> PixelStats {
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
pub(super) fn in_parallel<T: Send>(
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
