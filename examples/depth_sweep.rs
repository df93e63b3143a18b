//! Speed against error for chapters 5 and 6: for each maximum depth from 1 to 10, the rays
//! per pixel, the render time and the image's error against a deep reference (depth 20);
//! then Schlick against exact Fresnel. Prints Markdown tables.
//!
//!     cargo run --release --example depth_sweep
//!
//! Times are medians of 3 renders on one thread, at 640×480; errors are on 8-bit sRGB (see
//! `whitted::metrics`).

use std::time::Instant;

use whitted::camera::Camera;
use whitted::metrics::image_error;
use whitted::output::{Rgb8, to_srgb8};
use whitted::reflection::TraceSettings;
use whitted::refraction::Fresnel;
use whitted::render::RenderOptions;
use whitted::scene::Scene;
use whitted::scenes;
use whitted::stage::Stage;

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
const REFERENCE_DEPTH: u32 = 20;

/// Renders and returns (image, median seconds of `runs`, rays per pixel).
fn render(stage: Stage, scene: &Scene, settings: &TraceSettings, runs: usize) -> (Rgb8, f64, f64) {
    let camera = Camera::new(&scene.camera, WIDTH, HEIGHT).expect("the scene's camera is valid");
    let options = RenderOptions {
        threads: 1,
        ..RenderOptions::default()
    };
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let r = stage.render(scene, &camera, &options, settings);
        times.push(start.elapsed().as_secs_f64());
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    let r = last.expect("at least one run");
    let rays_per_pixel = r.counts.total() as f64 / f64::from(WIDTH * HEIGHT);
    (
        to_srgb8(r.width, r.height, &r.pixels),
        times[times.len() / 2],
        rays_per_pixel,
    )
}

fn main() {
    for (title, stage, scene, base) in [
        (
            "ch05 mirrors",
            Stage::Reflection,
            scenes::mirrors(),
            TraceSettings::DEFAULT,
        ),
        (
            "ch06 glass",
            Stage::Refraction,
            scenes::glass(),
            TraceSettings::DEFAULT,
        ),
    ] {
        let (reference, _, ref_rays) = render(
            stage,
            &scene,
            &TraceSettings {
                max_depth: REFERENCE_DEPTH,
                ..base
            },
            1,
        );
        println!(
            "\n### {title}: max depth against a depth-{REFERENCE_DEPTH} reference ({ref_rays:.2} rays/pixel)\n"
        );
        println!("| max depth | rays/pixel | seconds | RMSE | PSNR (dB) | max error |");
        println!("|---:|---:|---:|---:|---:|---:|");
        for depth in 1..=10 {
            let (image, seconds, rays) = render(
                stage,
                &scene,
                &TraceSettings {
                    max_depth: depth,
                    ..base
                },
                3,
            );
            let e = image_error(&image, &reference).expect("same size");
            println!(
                "| {depth} | {rays:.2} | {seconds:.3} | {:.2} | {:.1} | {} |",
                e.rmse, e.psnr, e.max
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
    let (reference, _, _) = render(
        Stage::Refraction,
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
    let (exact_image, exact_seconds, _) = render(Stage::Refraction, &scene, &exact, 5);
    let (schlick_image, schlick_seconds, _) = render(Stage::Refraction, &scene, &schlick, 5);
    for (name, image, seconds) in [
        ("exact", &exact_image, exact_seconds),
        ("Schlick", &schlick_image, schlick_seconds),
    ] {
        let vs_exact = image_error(image, &exact_image).expect("same size");
        let vs_ref = image_error(image, &reference).expect("same size");
        println!(
            "| {name} | {seconds:.3} | {:.2} | {} | {:.2} |",
            vs_exact.rmse, vs_exact.max, vs_ref.rmse
        );
    }
}
