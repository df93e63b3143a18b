//! The speed-against-error report: every knob that costs time, measured beside the error it
//! saves, on the chapters' own scenes. `cargo run --release --bin report` writes it to
//! `docs/speed-vs-error.md` with its plots; `--quick` runs a small version in seconds (the
//! tests run that).
//!
//! Times are medians of several renders on **one thread** (so the figures do not depend on
//! what else the machine runs on its other core, as far as that goes); errors are RMSE, PSNR
//! and the largest difference on 8-bit sRGB against a converged reference of the same scene
//! ([`crate::metrics`]).

use std::fmt::Write as _;

use tiny_skia::Pixmap;

use super::plot::{COLORS, Plot, Series, draw, pareto_front};
use super::sections::{
    Chosen, Formulas, FresnelRow, Offsets, fresnel, offsets, rays_per_pixel, sphere_formulas,
    termination,
};
use super::{Sample, measure};
use crate::metrics::{ImageError, image_error};
use crate::scene::Scene;
use crate::tracer::{TraceFn, TraceSettings};

/// The `trace()`s the report renders with: chapter 2's first hit, chapters 3–4's local
/// shading, and the recursive `trace` of chapters 5–7.
pub(super) const FIRST_HIT: TraceFn = |t, ray| t.trace_first_hit(ray);
pub(super) const LOCAL: TraceFn = |t, ray| t.trace_local(ray);
pub(super) const RECURSIVE: TraceFn = |t, ray| t.trace_primary(ray);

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

/// The report: Markdown, and the figures it shows (file names under `images/`).
pub struct Report {
    pub markdown: String,
    pub figures: Vec<(String, Pixmap)>,
}

/// Renders at the report's size: median of `size.runs` runs.
pub(super) fn sample(
    trace: TraceFn,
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

/// Builds the report.
pub fn run(size: Size) -> Report {
    let mut md = String::new();
    let mut figures = Vec::new();
    preamble(&mut md, size);
    let chosen = termination(&mut md, &mut figures, size);
    let spp = rays_per_pixel(&mut md, &mut figures, size);
    let formulas = sphere_formulas(&mut md, size);
    let offsets = offsets(&mut md, size);
    let fresnel = fresnel(&mut md, size);
    let _ = writeln!(
        md,
        "\n## f32 against f64\n\nThe tracer works in f32, with f64 where f32 would lose the answer: \
         the sphere's `c = f·f − r²` (a camera just above a huge sphere), a ray from a sphere's \
         own surface (`Sphere::roots_from_surface`: grazing chords), the camera's `tan(φ/2)` and \
         the R2 sample offsets (chapters 1 and 2). It offers no f64 build, so there is nothing to \
         time here. The accuracy of the f32 code is tested against f64 oracles instead (chapters \
         2, 4, 6, and `tests/robustness.rs`).\n"
    );
    defaults(&mut md, &chosen, spp, &formulas, &offsets, &fresnel);
    Report {
        markdown: md,
        figures,
    }
}

/// The heading and how the figures were made.
fn preamble(md: &mut String, size: Size) {
    let _ = writeln!(md, "# Speed against error\n");
    let _ = writeln!(
        md,
        "Generated by `cargo run --release --bin report`{}. Every render is {}×{}, timed on one \
         thread (median of {} run{}); every error is against a converged reference of the same \
         scene, on 8-bit sRGB: RMSE and the largest difference in levels of 255, PSNR = \
         20·log₁₀(255/RMSE). ★ marks the Pareto front: no other setting of the same table traces \
         fewer rays per pixel and is also more accurate (rays, not seconds, because they do not \
         depend on how busy the machine was). The machine these figures come from is shared and noisy: \
         compare rows of one table, not absolute times across runs.\n",
        if size.quick {
            " --quick (a small run for the tests; the figures mean little)"
        } else {
            ""
        },
        size.width,
        size.height,
        size.runs,
        if size.runs == 1 { "" } else { "s" }
    );
}

/// What each chapter uses, and why, from the tables' figures.
fn defaults(
    md: &mut String,
    chosen: &[Chosen],
    (spp1, ref_spp): (f64, u32),
    formulas: &Formulas,
    offsets: &Offsets,
    fresnel: &FresnelRow,
) {
    let Offsets {
        fixed_large_acne,
        policy_ms,
    } = offsets;
    let ms_of = |label: &str| {
        policy_ms
            .iter()
            .filter(|(l, _)| *l == label)
            .map(|(_, ms)| ms)
            .sum::<f64>()
    };

    let _ = writeln!(md, "## What each chapter uses, and why\n");
    for (name, rays, rmse, ref_rays) in chosen {
        let _ = writeln!(
            md,
            "- **Chapter 7, min weight 0.01** ({name}): {rays:.2} rays per pixel for an RMSE of {rmse:.2} \
             against the reference's {ref_rays:.2} rays per pixel."
        );
    }
    let _ = writeln!(
        md,
        "- **Chapters 5 and 6, fixed depth 3 and 6**: the course's rule, kept to teach it. Their own depth \
         tables (`cargo run --release --example depth_sweep`) show what it leaves out.\n\
         - **One ray per pixel** in every chapter: an RMSE of {spp1:.2} against {ref_spp} rays per pixel, \
         at a fraction of the cost. Use `--spp` for final images.\n\
         - **The stable sphere formula**: {:.1} ms against the textbook form's {:.1} ms here (both \
         views), and seen from 2000 units away the textbook form changes {} pixels.\n\
         - **The error-bound offset**: no acne at any scale. The fixed `t_min` gives {fixed_large_acne} \
         acne pixels in the scaled scene; it was {:.0} % faster in these runs (fixed {:.1} ms against \
         bound {:.1} ms, summed over both scales).\n\
         - **Exact Fresnel**: Schlick took {:.1} ms against exact's {:.1} ms here, and it changes the \
         picture by {:.2} levels RMSE (up to {}), so the tracer uses the exact formula.",
        formulas.stable_ms,
        formulas.textbook_ms,
        formulas.textbook_far_wrong,
        100.0 * (1.0 - ms_of("fixed") / ms_of("bound")),
        ms_of("fixed"),
        ms_of("bound"),
        fresnel.schlick_ms,
        fresnel.exact_ms,
        fresnel.error.rmse,
        fresnel.error.max
    );
}
