//! The report's chapter 10 section: error against rays for each sampler and for Whitted's
//! adaptive supersampling, and light samples against shadow noise.

use std::fmt::Write as _;

use tiny_skia::Pixmap;

use super::measure_with;
use super::rows::{RECURSIVE, Row, Size, err, plot_rows, sample, table};
use super::sections::figure;
use whitted::adaptive::Adaptive;
use whitted::sampling::{Sampler, Sampling};
use whitted::scenes::sampling::garden;
use whitted::tracer::TraceSettings;

/// What the section found for the summary: the adaptive row that came closest to Halton's
/// cost at the same error, as (its rays per pixel, its RMSE, Halton's rays per pixel at
/// that RMSE, interpolated).
pub(super) struct Found {
    pub(super) adaptive: Option<(f64, f64, f64)>,
}

/// Chapter 10: the garden scene, one point of each light (so that the pixel's sampler is
/// what is measured), each sampler at a few rays per pixel and adaptive at a few
/// thresholds, against Halton at many rays per pixel; then 1 to 64 light points against
/// 1024.
pub(super) fn sampling(md: &mut String, figures: &mut Vec<(String, Pixmap)>, size: Size) -> Found {
    let _ = writeln!(
        md,
        "## Sampling: samplers and adaptive supersampling (chapter 10)\n"
    );
    let (ref_spp, spps): (u32, &[u32]) = if size.quick {
        (16, &[1, 4])
    } else {
        (256, &[1, 4, 16, 64])
    };
    let _ = writeln!(
        md,
        "Chapter 10's scene, one point of each area light per ray, each `--sampler` at a few \
         rays per pixel and `--adaptive T --max-level 3` at a few thresholds, against Halton \
         at {ref_spp} rays per pixel drawn with other numbers (seed 1, so that no row shares \
         the reference's samples). Rays per pixel count every ray, shadow rays included \
         ([Chapter 10](ch10_sampling.md)).\n"
    );
    let scene = garden();
    let at = |sampler| TraceSettings {
        max_depth: 6,
        light_samples: 1,
        sampling: Sampling {
            sampler,
            ..Sampling::PINHOLE
        },
        ..TraceSettings::DEFAULT
    };
    let once = Size { runs: 1, ..size };
    // The reference draws other numbers (seed 1) than the rows (seed 0): Halton's first n
    // points are the first n of its 256, and a reference that shared a row's samples would
    // agree with that row more than chance allows.
    let other_numbers = TraceSettings {
        sampling: Sampling {
            seed: 1,
            ..at(Sampler::Halton).sampling
        },
        ..at(Sampler::Halton)
    };
    let reference = sample(RECURSIVE, &scene, &other_numbers, ref_spp, once);
    let mut rows = Vec::new();
    for sampler in [
        Sampler::Random,
        Sampler::Jitter,
        Sampler::R2,
        Sampler::Halton,
    ] {
        for &n in spps {
            let s = sample(RECURSIVE, &scene, &at(sampler), n, size);
            let error = err(&s, &reference);
            rows.push(Row {
                rule: sampler.name(),
                setting: format!("{n} per pixel"),
                sample: s,
                error,
            });
        }
    }
    let thresholds: &[f32] = if size.quick {
        &[0.1]
    } else {
        &[0.2, 0.1, 0.05]
    };
    for &threshold in thresholds {
        let adaptive = Adaptive {
            threshold,
            max_level: 3,
        };
        let s = measure_with(
            RECURSIVE,
            &scene,
            &at(Sampler::R2),
            (size.width, size.height, 1),
            size.runs,
            Some(adaptive),
        );
        let error = err(&s, &reference);
        rows.push(Row {
            rule: "adaptive",
            setting: format!("T = {threshold}, level 3"),
            sample: s,
            error,
        });
    }
    table(md, &rows);
    figures.push((
        "report-sampling.png".into(),
        plot_rows(
            "samplers: error against cost",
            &rows,
            &["random", "jitter", "r2", "halton", "adaptive"],
        ),
    ));
    figure(
        md,
        "Error against rays per pixel, samplers",
        "report-sampling.png",
    );
    // What adaptive saves or costs: each adaptive row against Halton at the same error,
    // interpolated on log–log axes between the two Halton rows that bracket it.
    let halton: Vec<(f64, f64)> = (rows.iter())
        .filter(|r| r.rule == "halton")
        .map(|r| (r.sample.rays_per_pixel, r.error.rmse))
        .collect();
    let adaptive = (rows.iter())
        .filter(|r| r.rule == "adaptive")
        .filter_map(|a| {
            let e = a.error.rmse;
            let pair = halton.windows(2).find(|p| p[0].1 >= e && e >= p[1].1)?;
            let ((r0, e0), (r1, e1)) = (pair[0], pair[1]);
            let f = if e0 > e1 {
                (e0.ln() - e.ln()) / (e0.ln() - e1.ln())
            } else {
                0.0
            };
            let equal = (r0.ln() + f * (r1.ln() - r0.ln())).exp();
            Some((a.sample.rays_per_pixel, e, equal))
        })
        .min_by(|a, b| (a.0 / a.2).total_cmp(&(b.0 / b.2)));
    light_samples(md, size);
    Found { adaptive }
}

/// Light points per hit against the noise in the soft shadows.
fn light_samples(md: &mut String, size: Size) {
    let (reference_n, counts): (u32, &[u32]) = if size.quick {
        (16, &[1, 4])
    } else {
        (1024, &[1, 4, 16, 64])
    };
    let _ = writeln!(
        md,
        "\nThe same scene at one ray per pixel (Halton), each area light sampled at a few \
         points per hit, against {reference_n}: the soft shadows' noise. (This reference \
         shares the rows' pixel positions, which one ray per pixel needs.)\n"
    );
    let scene = garden();
    let at = |n| TraceSettings {
        max_depth: 6,
        light_samples: n,
        sampling: Sampling {
            sampler: Sampler::Halton,
            ..Sampling::PINHOLE
        },
        ..TraceSettings::DEFAULT
    };
    // The same numbers as the rows (seed 0) for the reference: at one ray per pixel the
    // seed also moves each pixel's one ray, and a reference with other pixel positions
    // differs from every row at every edge (17.5 levels RMSE whatever the light points).
    let reference = sample(
        RECURSIVE,
        &scene,
        &at(reference_n),
        1,
        Size { runs: 1, ..size },
    );
    let mut rows = Vec::new();
    for &n in counts {
        let s = sample(RECURSIVE, &scene, &at(n), 1, size);
        let error = err(&s, &reference);
        rows.push(Row {
            rule: "light samples",
            setting: format!("{n} per light"),
            sample: s,
            error,
        });
    }
    table(md, &rows);
    let _ = writeln!(md);
}
