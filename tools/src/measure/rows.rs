//! What every section of the speed-against-error report uses: the `trace()`s it renders
//! with, its size, one timed sample, its error, and a section's rows as a table and a plot.

use std::fmt::Write as _;

use tiny_skia::Pixmap;

use super::plot::{COLORS, Plot, Series, draw, pareto_front};
use super::{Sample, measure};
use whitted::metrics::{ImageError, image_error};
use whitted::render::Trace;
use whitted::scene::Scene;
use whitted::tracer::TraceSettings;

/// The `trace()`s the report renders with: chapter 2's first hit, chapters 3–4's local
/// shading, and the recursive `trace` of chapters 5–7.
pub(super) const FIRST_HIT: Trace<'static> = &|t, ray| t.trace_first_hit(ray);
pub(super) const LOCAL: Trace<'static> = &|t, ray| t.trace_local(ray);
pub(super) const RECURSIVE: Trace<'static> = &|t, ray| t.trace_primary(ray);

/// How big a report to make.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    pub width: u32,
    pub height: u32,
    /// Renders per timing (the median is kept).
    pub runs: usize,
    pub quick: bool,
}

impl Size {
    /// The full report: 320×240, medians of 3.
    pub const FULL: Size = Size {
        width: 320,
        height: 240,
        runs: 3,
        quick: false,
    };
    /// A quick one for tests: 48×36, one run, fewer knobs.
    pub const QUICK: Size = Size {
        width: 48,
        height: 36,
        runs: 1,
        quick: true,
    };
}

/// Renders at the report's size: median of `size.runs` runs.
pub(super) fn sample(
    trace: Trace,
    scene: &Scene,
    settings: &TraceSettings,
    spp: u32,
    size: Size,
) -> Sample {
    measure(
        trace,
        scene,
        settings,
        (size.width, size.height, spp),
        size.runs,
    )
}

pub(super) fn err(a: &Sample, reference: &Sample) -> ImageError {
    image_error(&a.image, &reference.image).expect("same size")
}

fn psnr(e: &ImageError) -> String {
    if e.psnr.is_finite() {
        format!("{:.1}", e.psnr)
    } else {
        "∞".into()
    }
}

/// A row of measurements for the tables and plots.
pub(super) struct Row {
    pub(super) rule: &'static str,
    pub(super) setting: String,
    pub(super) sample: Sample,
    pub(super) error: ImageError,
}

/// Writes the table of `rows`, marking the Pareto front of rays per pixel against RMSE (rays
/// rather than seconds: they do not depend on how busy the machine was).
pub(super) fn table(out: &mut String, rows: &[Row]) {
    let series: Vec<Series> = vec![Series {
        name: String::new(),
        points: rows
            .iter()
            .map(|r| (r.sample.rays_per_pixel, r.error.rmse.max(1e-3)))
            .collect(),
        color: COLORS[0],
    }];
    let front: Vec<usize> = pareto_front(&series).into_iter().map(|(_, i)| i).collect();
    let _ = writeln!(
        out,
        "| rule | setting | rays/pixel | ms | RMSE | PSNR (dB) | max | Pareto |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|:---:|");
    for (i, r) in rows.iter().enumerate() {
        let _ = writeln!(
            out,
            "| {} | {} | {:.2} | {:.1} | {:.2} | {} | {} | {} |",
            r.rule,
            r.setting,
            r.sample.rays_per_pixel,
            r.sample.seconds * 1e3,
            r.error.rmse,
            psnr(&r.error),
            r.error.max,
            if front.contains(&i) { "★" } else { "" }
        );
    }
}

pub(super) fn plot_rows(title: &str, rows: &[Row], groups: &[&'static str]) -> Pixmap {
    let series = groups
        .iter()
        .enumerate()
        .map(|(k, &g)| Series {
            name: g.to_string(),
            points: rows
                .iter()
                .filter(|r| r.rule == g)
                .map(|r| (r.sample.rays_per_pixel, r.error.rmse.max(1e-3)))
                .collect(),
            color: COLORS[k % COLORS.len()],
        })
        .collect();
    draw(&Plot {
        title: title.into(),
        x_label: "rays per pixel".into(),
        y_label: "RMSE against the reference (8-bit levels)".into(),
        x_log: true,
        y_log: true,
        series,
        pareto: true,
    })
}
