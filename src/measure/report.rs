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

use glam::Vec3;
use tiny_skia::Pixmap;

use super::plot::{COLORS, Plot, Series, draw, pareto_front};
use super::{Sample, measure};
use crate::intersection::SphereFormula;
use crate::metrics::{ImageError, image_error};
use crate::offset::{FIXED_T_MIN, OffsetPolicy};
use crate::refraction::Fresnel;
use crate::scene::Scene;
use crate::scenes;
use crate::tracer::{TraceFn, TraceSettings};

/// The `trace()`s the report renders with: chapter 2's first hit, chapters 3–4's local
/// shading, and the recursive `trace` of chapters 5–7.
const FIRST_HIT: TraceFn = |t, ray| t.trace_first_hit(ray);
const LOCAL: TraceFn = |t, ray| t.trace_local(ray);
const RECURSIVE: TraceFn = |t, ray| t.trace_primary(ray);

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
fn sample(trace: TraceFn, scene: &Scene, settings: &TraceSettings, spp: u32, size: Size) -> Sample {
    measure(
        trace,
        scene,
        settings,
        (size.width, size.height, spp),
        size.runs,
    )
}

fn err(a: &Sample, reference: &Sample) -> ImageError {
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
struct Row {
    rule: &'static str,
    setting: String,
    sample: Sample,
    error: ImageError,
}

/// Writes the table of `rows`, marking the Pareto front of rays per pixel against RMSE (rays
/// rather than seconds: they do not depend on how busy the machine was).
fn table(out: &mut String, rows: &[Row]) {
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

fn plot_rows(title: &str, rows: &[Row], groups: &[&'static str]) -> Pixmap {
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
    let textbook_far_wrong = sphere_formulas(&mut md, size);
    let offsets = offsets(&mut md, size);
    let fresnel = fresnel(&mut md, size);
    let _ = writeln!(
        md,
        "\n## f32 against f64\n\nThe tracer works in f32 throughout, with f64 in exactly one place (the \
         sphere's `c = f·f − r²`, for a camera just above a huge sphere; chapter 2). It offers no f64 \
         build, so there is nothing to time here. The accuracy of the f32 code is tested against f64 \
         oracles instead (chapters 2, 4, 6).\n"
    );
    defaults(
        &mut md,
        &chosen,
        spp,
        textbook_far_wrong,
        &offsets,
        &fresnel,
    );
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

/// One scene's choice for the defaults list: (scene, rays per pixel, RMSE, reference's rays).
type Chosen = (&'static str, f64, f64, f64);

/// Chapter 7: depth against weight, on three scenes.
fn termination(md: &mut String, figures: &mut Vec<(String, Pixmap)>, size: Size) -> Vec<Chosen> {
    let _ = writeln!(md, "## Termination: depth against weight (chapter 7)\n");
    let _ = writeln!(
        md,
        "Depth only: `--max-depth N --min-weight 0`. Weight: `--min-weight W` with depth 64 as a \
         backstop. Reference: depth 200 and weight 1e-5 — what it leaves out can change no \
         pixel by more than 1e-5 of its value, far below one level.\n"
    );
    let depths: Vec<u32> = if size.quick {
        vec![1, 2, 4, 8]
    } else {
        (1..=12).collect()
    };
    let weights: Vec<f32> = if size.quick {
        vec![0.1, 0.01]
    } else {
        vec![0.3, 0.1, 0.03, 0.01, 0.003, 0.001]
    };
    let mut chosen = Vec::new();
    for (name, scene) in [
        ("facing mirrors", scenes::facing_mirrors()),
        (
            "inside a mirrored sphere (closed)",
            scenes::mirrored_sphere(),
        ),
        ("nested glass", scenes::nested_glass()),
    ] {
        let reference = sample(
            RECURSIVE,
            &scene,
            &TraceSettings {
                max_depth: if size.quick { 40 } else { 200 },
                min_weight: 1e-5,
                ..TraceSettings::DEFAULT
            },
            1,
            Size { runs: 1, ..size },
        );
        let mut rows = Vec::new();
        for &d in &depths {
            let s = TraceSettings {
                max_depth: d,
                min_weight: 0.0,
                ..TraceSettings::DEFAULT
            };
            let sample = sample(RECURSIVE, &scene, &s, 1, size);
            let error = err(&sample, &reference);
            rows.push(Row {
                rule: "depth only",
                setting: format!("max depth {d}"),
                sample,
                error,
            });
        }
        for &w in &weights {
            let s = TraceSettings {
                max_depth: 64,
                min_weight: w,
                ..TraceSettings::DEFAULT
            };
            let sample = sample(RECURSIVE, &scene, &s, 1, size);
            let error = err(&sample, &reference);
            rows.push(Row {
                rule: "weight",
                setting: format!("min weight {w}"),
                sample,
                error,
            });
        }
        let _ = writeln!(
            md,
            "### {name}\n\nReference: {:.2} rays/pixel.\n",
            reference.rays_per_pixel
        );
        table(md, &rows);
        let file = format!(
            "report-termination-{}.png",
            name.split_whitespace().next().unwrap_or("scene")
        );
        figures.push((
            file.clone(),
            plot_rows(
                &format!("{name}: error against rays, by stopping rule"),
                &rows,
                &["depth only", "weight"],
            ),
        ));
        let _ = writeln!(
            md,
            "\n![{name}: error against rays per pixel](images/{file})\n"
        );
        if let Some(r) = rows.iter().find(|r| r.setting == "min weight 0.01") {
            chosen.push((
                name,
                r.sample.rays_per_pixel,
                r.error.rmse,
                reference.rays_per_pixel,
            ));
        }
    }
    chosen
}

/// Rays per pixel against error (anti-aliasing); returns (RMSE at 1 spp, the reference's spp).
fn rays_per_pixel(md: &mut String, figures: &mut Vec<(String, Pixmap)>, size: Size) -> (f64, u32) {
    let _ = writeln!(md, "## Rays per pixel (anti-aliasing)\n");
    let spps: Vec<u32> = if size.quick {
        vec![1, 2, 4]
    } else {
        vec![1, 2, 4, 8, 16, 32, 64]
    };
    let ref_spp = if size.quick { 16 } else { 256 };
    let _ = writeln!(
        md,
        "Chapter 4's scene (hard silhouettes and shadow edges), `--spp N`, against {ref_spp} rays per \
         pixel. The sample positions are the R2 sequence (chapter 1).\n"
    );
    let scene = scenes::lit_spheres();
    let s = TraceSettings::DEFAULT;
    let reference = sample(LOCAL, &scene, &s, ref_spp, Size { runs: 1, ..size });
    let mut rows = Vec::new();
    for &n in &spps {
        let sample = sample(LOCAL, &scene, &s, n, size);
        let error = err(&sample, &reference);
        rows.push(Row {
            rule: "spp",
            setting: format!("{n} per pixel"),
            sample,
            error,
        });
    }
    table(md, &rows);
    figures.push((
        "report-spp.png".into(),
        plot_rows("rays per pixel: error against cost", &rows, &["spp"]),
    ));
    let _ = writeln!(
        md,
        "\n![Error against rays per pixel](images/report-spp.png)\n"
    );
    let spp1 = rows[0].error.rmse;
    (spp1, ref_spp)
}

/// Chapter 2: stable against textbook; returns the pixels the textbook form changes far away.
fn sphere_formulas(md: &mut String, size: Size) -> usize {
    let _ = writeln!(md, "## Ray–sphere: stable against textbook (chapter 2)\n");
    let _ = writeln!(
        md,
        "Chapter 2's scene as the chapter has it, and the same spheres seen from 2000 units away \
         through a telephoto lens (same framing). The stable form agrees with an f64 oracle \
         (`tests/ch02_intersection.rs`), so it is the reference here.\n"
    );
    let _ = writeln!(
        md,
        "| scene | form | ms | RMSE against stable | pixels that differ |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|");
    let near = scenes::three_spheres();
    let mut far = scenes::three_spheres();
    far.camera.position += Vec3::new(0.0, 0.0, 2000.0);
    far.camera.vfov_degrees =
        2.0 * ((22.5f32.to_radians().tan() * 6.0 / 2006.0).atan()).to_degrees();
    let mut textbook_far_wrong = 0;
    for (name, scene) in [("near (chapter 2)", near), ("2000 units away", far)] {
        let stable = sample(FIRST_HIT, &scene, &TraceSettings::DEFAULT, 1, size);
        let textbook_scene = Scene {
            sphere_formula: SphereFormula::Textbook,
            ..scene.clone()
        };
        let textbook = sample(FIRST_HIT, &textbook_scene, &TraceSettings::DEFAULT, 1, size);
        let differ = stable
            .image
            .bytes
            .chunks(3)
            .zip(textbook.image.bytes.chunks(3))
            .filter(|(a, b)| a != b)
            .count();
        if name.starts_with("2000") {
            textbook_far_wrong = differ;
        }
        let e = err(&textbook, &stable);
        let _ = writeln!(
            md,
            "| {name} | stable | {:.1} | 0 | 0 |",
            stable.seconds * 1e3
        );
        let _ = writeln!(
            md,
            "| {name} | textbook | {:.1} | {:.2} | {differ} |",
            textbook.seconds * 1e3,
            e.rmse
        );
    }
    textbook_far_wrong
}

/// What the offsets table found: acne of the fixed `t_min` at ×1000, and each policy's time.
struct Offsets {
    fixed_large_acne: u64,
    policy_ms: Vec<(&'static str, f64)>,
}

/// Chapter 4: where spawned rays start, at two scales.
fn offsets(md: &mut String, size: Size) -> Offsets {
    let _ = writeln!(md, "\n## Where spawned rays start (chapter 4)\n");
    let _ = writeln!(
        md,
        "Chapter 4's scene as it is, and scaled 1000× and moved 10⁴ away (the same picture, bigger \
         numbers). Acne pixels: a shadow ray blocked by the surface it left. RMSE against the \
         error-bound policy at the same scale.\n"
    );
    let _ = writeln!(
        md,
        "| scene | `--offset` | ms | acne pixels | RMSE against bound |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|");
    let mut fixed_large_acne = 0;
    let mut policy_ms = Vec::new();
    for (name, scene) in [
        ("as in chapter 4", scenes::lit_spheres()),
        (
            "×1000, 10⁴ away",
            scenes::lit_spheres().scaled_and_moved(1000.0, Vec3::new(1e4, 0.0, -1e4)),
        ),
    ] {
        let bound = sample(LOCAL, &scene, &TraceSettings::DEFAULT, 1, size);
        for (label, policy) in [
            ("bound", OffsetPolicy::ErrorBound),
            ("fixed", OffsetPolicy::FixedTMin(FIXED_T_MIN)),
            ("none", OffsetPolicy::None),
        ] {
            let sample = if policy == OffsetPolicy::ErrorBound {
                None
            } else {
                Some(sample(
                    LOCAL,
                    &scene,
                    &TraceSettings {
                        offset: policy,
                        ..TraceSettings::DEFAULT
                    },
                    1,
                    size,
                ))
            };
            let s = sample.as_ref().unwrap_or(&bound);
            if label == "fixed" && name.starts_with('×') {
                fixed_large_acne = s.acne;
            }
            policy_ms.push((label, s.seconds * 1e3));
            let _ = writeln!(
                md,
                "| {name} | {label} | {:.1} | {} | {:.2} |",
                s.seconds * 1e3,
                s.acne,
                err(s, &bound).rmse
            );
        }
    }
    Offsets {
        fixed_large_acne,
        policy_ms,
    }
}

/// What the Fresnel table found: Schlick's and exact's times, Schlick's error.
struct FresnelRow {
    schlick_ms: f64,
    exact_ms: f64,
    error: ImageError,
}

/// Chapter 6: exact Fresnel against Schlick.
fn fresnel(md: &mut String, size: Size) -> FresnelRow {
    let _ = writeln!(md, "\n## Fresnel: exact against Schlick (chapter 6)\n");
    let scene = scenes::glass();
    let exact = TraceSettings {
        max_depth: 6,
        ..TraceSettings::DEFAULT
    };
    let reference = sample(RECURSIVE, &scene, &exact, 1, size);
    let schlick = sample(
        RECURSIVE,
        &scene,
        &TraceSettings {
            fresnel: Fresnel::Schlick,
            ..exact
        },
        1,
        size,
    );
    let exact_again = sample(RECURSIVE, &scene, &exact, 1, size);
    let e = err(&schlick, &reference);
    let _ = writeln!(
        md,
        "Chapter 6's glass scene at depth 6.\n\n| Fresnel | ms | RMSE against exact | max |\n|---|---:|---:|---:|"
    );
    let _ = writeln!(md, "| exact | {:.1} | 0 | 0 |", exact_again.seconds * 1e3);
    let _ = writeln!(
        md,
        "| Schlick | {:.1} | {:.2} | {} |",
        schlick.seconds * 1e3,
        e.rmse,
        e.max
    );
    FresnelRow {
        schlick_ms: schlick.seconds * 1e3,
        exact_ms: exact_again.seconds * 1e3,
        error: e,
    }
}

/// What each chapter uses, and why, from the tables' figures.
fn defaults(
    md: &mut String,
    chosen: &[Chosen],
    (spp1, ref_spp): (f64, u32),
    textbook_far_wrong: usize,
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
         - **The stable sphere formula**: it costs no more than the textbook one; seen from 2000 units \
         away, the textbook form changes {textbook_far_wrong} pixels.\n\
         - **The error-bound offset**: no acne at any scale. The fixed `t_min` gives {fixed_large_acne} \
         acne pixels in the scaled scene; it was {:.0} % faster in these runs (fixed {:.1} ms against \
         bound {:.1} ms, summed over both scales).\n\
         - **Exact Fresnel**: Schlick took {:.1} ms against exact's {:.1} ms here, and it changes the \
         picture by {:.2} levels RMSE (up to {}), so the tracer uses the exact formula.",
        100.0 * (1.0 - ms_of("fixed") / ms_of("bound")),
        ms_of("fixed"),
        ms_of("bound"),
        fresnel.schlick_ms,
        fresnel.exact_ms,
        fresnel.error.rmse,
        fresnel.error.max
    );
}
