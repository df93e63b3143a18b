//! Speed against error for chapters 5 and 6: for each maximum depth from 1 to 10, the rays
//! per pixel, the render time and the image's error against a deep reference (depth 20);
//! then, for chapter 6, Schlick against exact Fresnel at the chapter's depth. Prints
//! Markdown tables.
//!
//!     cargo run --release -p whitted-tools --example depth_sweep
//!
//! Every setting of a scene is rendered once per round, for 7 rounds, so that a slow spell
//! of a shared machine falls on all of them alike; times are the medians over the rounds, on
//! one thread at 640×480. Errors are on 8-bit sRGB (see `whitted::metrics`).

use whitted::metrics::image_error;
use whitted::refraction::Fresnel;
use whitted::render::Trace;
use whitted::scene::Scene;
use whitted::scenes;
use whitted::tracer::TraceSettings;
use whitted_tools::measure::{Sample, measure, median};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
const REFERENCE_DEPTH: u32 = 20;
const ROUNDS: usize = 7;
/// Chapter 6's depth, where Schlick is compared with the exact formula.
const CH06_DEPTH: u32 = 6;
/// Chapters 5 and 6's `trace()`.
const TRACE: Trace<'static> = &|t, ray| t.trace_primary(ray);

/// One render at 640×480, one ray per pixel, on one thread.
fn render(scene: &Scene, settings: &TraceSettings) -> Sample {
    measure(TRACE, scene, settings, (WIDTH, HEIGHT, 1), 1)
}

/// Renders every setting once per round, [`ROUNDS`] times; each sample's `seconds` is the
/// median of its rounds. Also returns, per setting, its time in each round.
fn interleaved(scene: &Scene, settings: &[TraceSettings]) -> (Vec<Sample>, Vec<Vec<f64>>) {
    let mut times = vec![Vec::with_capacity(ROUNDS); settings.len()];
    let mut last = Vec::new();
    for _ in 0..ROUNDS {
        last = (settings.iter().zip(&mut times))
            .map(|(s, t)| {
                let sample = render(scene, s);
                t.push(sample.seconds);
                sample
            })
            .collect();
    }
    for (sample, t) in last.iter_mut().zip(&times) {
        sample.seconds = median(&mut t.clone());
    }
    (last, times)
}

fn main() {
    // Each scene, and whether to compare Schlick with exact Fresnel on it (glass only).
    for (title, scene, glass) in [
        ("ch05 mirrors", scenes::mirrors(), false),
        ("ch06 glass", scenes::glass(), true),
    ] {
        let base = TraceSettings::DEFAULT;
        let at_depth = |max_depth| TraceSettings { max_depth, ..base };
        let reference = render(&scene, &at_depth(REFERENCE_DEPTH));
        let mut settings: Vec<TraceSettings> = (1..=10).map(at_depth).collect();
        let schlick = TraceSettings {
            fresnel: Fresnel::Schlick,
            ..at_depth(CH06_DEPTH)
        };
        if glass {
            settings.push(schlick);
        }
        let (samples, times) = interleaved(&scene, &settings);
        println!(
            "\n### {title}: max depth against a depth-{REFERENCE_DEPTH} reference ({:.2} rays/pixel)\n",
            reference.rays_per_pixel
        );
        println!("| max depth | rays/pixel | seconds | RMSE | PSNR (dB) | max error |");
        println!("|---:|---:|---:|---:|---:|---:|");
        for (depth, sample) in (1..=10).zip(&samples) {
            let e = image_error(&sample.image, &reference.image).expect("same size");
            println!(
                "| {depth} | {:.2} | {:.3} | {:.2} | {:.1} | {} |",
                sample.rays_per_pixel, sample.seconds, e.rmse, e.psnr, e.max
            );
        }
        if glass {
            // The exact row is the depth table's depth-6 render; Schlick's is the last one.
            let (d, last) = (CH06_DEPTH as usize - 1, samples.len() - 1);
            let times = (&times[d][..], &times[last][..]);
            fresnel_table(&samples[d], &samples[last], &reference, times);
        }
    }
}

/// Schlick against exact Fresnel at chapter 6's depth: the times (from the same rounds as
/// the depth table, so the exact row is that table's depth-6 row), the per-round ratio, and
/// the errors.
fn fresnel_table(exact: &Sample, schlick: &Sample, reference: &Sample, times: (&[f64], &[f64])) {
    let mut ratios: Vec<f64> = times.0.iter().zip(times.1).map(|(e, s)| s / e).collect();
    let ratio = median(&mut ratios);
    println!("\n### ch06 glass: Schlick against exact Fresnel (depth {CH06_DEPTH})\n");
    println!(
        "| Fresnel | seconds | RMSE vs exact | max vs exact | RMSE vs depth-{REFERENCE_DEPTH} exact |"
    );
    println!("|---|---:|---:|---:|---:|");
    for (name, run) in [("exact", exact), ("Schlick", schlick)] {
        let vs_exact = image_error(&run.image, &exact.image).expect("same size");
        let vs_ref = image_error(&run.image, &reference.image).expect("same size");
        println!(
            "| {name} | {:.3} | {:.2} | {} | {:.2} |",
            run.seconds, vs_exact.rmse, vs_exact.max, vs_ref.rmse
        );
    }
    println!("\nSchlick's time over exact's, median of the {ROUNDS} rounds' ratios: {ratio:.3}");
}
