//! Speed against error for chapters 5 and 6: for each maximum depth from 1 to 10, the rays
//! per pixel, the render time and the image's error against a deep reference (depth 20);
//! then Schlick against exact Fresnel. Prints Markdown tables.
//!
//!     cargo run --release --example depth_sweep
//!
//! Times are medians of 3 renders on one thread, at 640×480; errors are on 8-bit sRGB (see
//! `whitted::metrics`).

use whitted::measure::{Sample, measure};
use whitted::metrics::image_error;
use whitted::refraction::Fresnel;
use whitted::scene::Scene;
use whitted::scenes;
use whitted::tracer::{TraceFn, TraceSettings};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
const REFERENCE_DEPTH: u32 = 20;
/// Chapters 5 and 6's `trace()`.
const TRACE: TraceFn = |t, ray| t.trace_primary(ray);

/// The median of `runs` renders at 640×480, one ray per pixel, on one thread.
fn render(scene: &Scene, settings: &TraceSettings, runs: usize) -> Sample {
    measure(TRACE, scene, settings, (WIDTH, HEIGHT, 1), runs)
}

fn main() {
    for (title, scene, base) in [
        ("ch05 mirrors", scenes::mirrors(), TraceSettings::DEFAULT),
        ("ch06 glass", scenes::glass(), TraceSettings::DEFAULT),
    ] {
        let reference = render(
            &scene,
            &TraceSettings {
                max_depth: REFERENCE_DEPTH,
                ..base
            },
            1,
        );
        println!(
            "\n### {title}: max depth against a depth-{REFERENCE_DEPTH} reference ({:.2} rays/pixel)\n",
            reference.rays_per_pixel
        );
        println!("| max depth | rays/pixel | seconds | RMSE | PSNR (dB) | max error |");
        println!("|---:|---:|---:|---:|---:|---:|");
        for depth in 1..=10 {
            let sample = render(
                &scene,
                &TraceSettings {
                    max_depth: depth,
                    ..base
                },
                3,
            );
            let e = image_error(&sample.image, &reference.image).expect("same size");
            println!(
                "| {depth} | {:.2} | {:.3} | {:.2} | {:.1} | {} |",
                sample.rays_per_pixel, sample.seconds, e.rmse, e.psnr, e.max
            );
        }
    }

    let scene = scenes::glass();
    let exact = TraceSettings {
        max_depth: 6,
        fresnel: Fresnel::Exact,
        ..TraceSettings::DEFAULT
    };
    let schlick = TraceSettings {
        fresnel: Fresnel::Schlick,
        ..exact
    };
    let reference = render(
        &scene,
        &TraceSettings {
            max_depth: REFERENCE_DEPTH,
            ..exact
        },
        1,
    );
    println!("\n### ch06 glass: Schlick against exact Fresnel (depth 6)\n");
    println!(
        "| Fresnel | seconds | RMSE vs exact | max vs exact | RMSE vs depth-{REFERENCE_DEPTH} exact |"
    );
    println!("|---|---:|---:|---:|---:|");
    let exact_run = render(&scene, &exact, 5);
    let schlick_run = render(&scene, &schlick, 5);
    for (name, run) in [("exact", &exact_run), ("Schlick", &schlick_run)] {
        let vs_exact = image_error(&run.image, &exact_run.image).expect("same size");
        let vs_ref = image_error(&run.image, &reference.image).expect("same size");
        println!(
            "| {name} | {:.3} | {:.2} | {} | {:.2} |",
            run.seconds, vs_exact.rmse, vs_exact.max, vs_ref.rmse
        );
    }
}
