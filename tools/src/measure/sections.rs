//! The report's sections: one table (and plot) per knob that costs time, each measured
//! against the error it saves. [`super::report::run`] puts them together.

use std::fmt::Write as _;

use glam::Vec3;
use tiny_skia::Pixmap;

use super::Sample;
use super::rows::{FIRST_HIT, LOCAL, RECURSIVE, Row, Size, err, plot_rows, sample, table};
use whitted::intersection::SphereFormula;
use whitted::metrics::ImageError;
use whitted::offset::{FIXED_T_MIN, OffsetPolicy};
use whitted::refraction::Fresnel;
use whitted::scene::Scene;
use whitted::scenes;
use whitted::tracer::TraceSettings;

/// One scene's choice for the defaults list: (scene, rays per pixel, RMSE, reference's rays).
pub(super) type Chosen = (&'static str, f64, f64, f64);

/// Chapter 7: depth against weight, on three scenes.
pub(super) fn termination(
    md: &mut String,
    figures: &mut Vec<(String, Pixmap)>,
    size: Size,
) -> Vec<Chosen> {
    let _ = writeln!(md, "## Termination: depth against weight (chapter 7)\n");
    let _ = writeln!(
        md,
        "Depth only: `--max-depth N --min-weight 0`. Weight: `--min-weight W` with depth 64 as a \
         backstop. Reference: depth 200 and weight 1e-5: a ray it leaves out could add at most \
         1e-5 times the light its subtree returns.\n"
    );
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
        let rows = stopping_rules(&scene, &reference, size);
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
        figure(md, &format!("{name}: error against rays per pixel"), &file);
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

/// One scene's rows for the termination table: each depth limit alone, then each weight
/// threshold with depth 64 as a backstop, against `reference`.
fn stopping_rules(scene: &Scene, reference: &Sample, size: Size) -> Vec<Row> {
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
    let depth_rows = depths.iter().map(|&d| {
        let rule = TraceSettings {
            max_depth: d,
            min_weight: 0.0,
            ..TraceSettings::DEFAULT
        };
        ("depth only", format!("max depth {d}"), rule)
    });
    let weight_rows = weights.iter().map(|&w| {
        let rule = TraceSettings {
            max_depth: 64,
            min_weight: w,
            ..TraceSettings::DEFAULT
        };
        ("weight", format!("min weight {w}"), rule)
    });
    depth_rows
        .chain(weight_rows)
        .map(|(rule, setting, settings)| {
            let sample = sample(RECURSIVE, scene, &settings, 1, size);
            let error = err(&sample, reference);
            Row {
                rule,
                setting,
                sample,
                error,
            }
        })
        .collect()
}

/// Rays per pixel against error (anti-aliasing); returns (RMSE at 1 spp, the reference's spp).
pub(super) fn rays_per_pixel(
    md: &mut String,
    figures: &mut Vec<(String, Pixmap)>,
    size: Size,
) -> (f64, u32) {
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
    figure(md, "Error against rays per pixel", "report-spp.png");
    let spp1 = rows[0].error.rmse;
    (spp1, ref_spp)
}

/// What the sphere-formula table found: the pixels the textbook form changes far away, and
/// each form's time summed over both views.
pub(super) struct Formulas {
    pub(super) textbook_far_wrong: usize,
    pub(super) stable_ms: f64,
    pub(super) textbook_ms: f64,
}

/// Chapter 2: stable against textbook.
pub(super) fn sphere_formulas(md: &mut String, size: Size) -> Formulas {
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
    let (mut textbook_far_wrong, mut stable_ms, mut textbook_ms) = (0, 0.0, 0.0);
    for (name, scene) in [("near (chapter 2)", near), ("2000 units away", far)] {
        let stable = sample(FIRST_HIT, &scene, &TraceSettings::DEFAULT, 1, size);
        let mut textbook_scene = scene.clone();
        textbook_scene.sphere_formula = SphereFormula::Textbook;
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
        stable_ms += stable.seconds * 1e3;
        textbook_ms += textbook.seconds * 1e3;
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
    Formulas {
        textbook_far_wrong,
        stable_ms,
        textbook_ms,
    }
}

/// What the offsets table found: acne of the fixed `t_min` at ×1000, and each policy's time.
pub(super) struct Offsets {
    pub(super) fixed_large_acne: u64,
    pub(super) policy_ms: Vec<(&'static str, f64)>,
}

/// Chapter 4: where spawned rays start, at two scales.
pub(super) fn offsets(md: &mut String, size: Size) -> Offsets {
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
pub(super) struct FresnelRow {
    pub(super) schlick_ms: f64,
    pub(super) exact_ms: f64,
    pub(super) error: ImageError,
}

/// Chapter 6: exact Fresnel against Schlick.
pub(super) fn fresnel(md: &mut String, size: Size) -> FresnelRow {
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

/// A figure on the page: the image (opening full size on click) and its caption.
pub(super) fn figure(md: &mut String, caption: &str, file: &str) {
    let _ = writeln!(
        md,
        "\n[![{caption}](images/{file})](images/{file})\\\n*{caption}*\n"
    );
}
