//! The measuring tools, apart from the teaching library: one way to time a render and keep
//! its image ([`measure`]), the speed-against-error report ([`report`]) and its plots
//! ([`plot`]). The report binary, the depth-sweep example and the benches share them.

mod accel;
mod dispersion;
pub mod plot;
pub mod report;
mod rows;
mod sampling;
mod sections;

use std::time::Instant;

use whitted::camera::Camera;
use whitted::output::{Rgb8, to_srgb8};
use whitted::render::Trace;
use whitted::render::{RenderOptions, compute_image};
use whitted::scene::Scene;
use whitted::tracer::{TraceSettings, Tracer};

/// One measured render: its median time, what it cost, and its image.
pub struct Sample {
    /// Median wall-clock seconds of the runs.
    pub seconds: f64,
    pub rays_per_pixel: f64,
    /// The image as 8-bit sRGB.
    pub image: Rgb8,
    /// Pixels with shadow acne (chapter 4).
    pub acne: u64,
    /// Chapter 8: tree nodes visited and objects tested per ray (0 without a tree).
    pub nodes_per_ray: f64,
    pub tests_per_ray: f64,
}

/// Renders `scene` at `width × height` with `spp` rays per pixel and the chapter's `trace`
/// on one thread, `runs` times (at least once); keeps the median time and the last image.
pub fn measure(
    trace: Trace,
    scene: &Scene,
    settings: &TraceSettings,
    size: (u32, u32, u32),
    runs: usize,
) -> Sample {
    measure_with(trace, scene, settings, size, runs, None)
}

/// [`measure`], with chapter 10's adaptive supersampling in place of `spp` when `adaptive`
/// says.
pub fn measure_with(
    trace: Trace,
    scene: &Scene,
    settings: &TraceSettings,
    (width, height, spp): (u32, u32, u32),
    runs: usize,
    adaptive: Option<whitted::adaptive::Adaptive>,
) -> Sample {
    let options = RenderOptions {
        spp,
        threads: 1,
        pixels: adaptive
            .as_ref()
            .map(|a| a as &dyn whitted::render::PixelRule),
        ..RenderOptions::default()
    };
    measure_render(trace, scene, settings, (width, height), runs, &options)
}

/// [`measure`] with the render's options as given (threads, adaptive or a pixel made its
/// own way, chapter 11's `--faithful`).
pub fn measure_render(
    trace: Trace,
    scene: &Scene,
    settings: &TraceSettings,
    (width, height): (u32, u32),
    runs: usize,
    options: &RenderOptions,
) -> Sample {
    let camera =
        Camera::new(&scene.camera, width, height).expect("measured scenes have valid cameras");
    let tracer = Tracer::new(scene, *settings);
    let mut times = Vec::with_capacity(runs.max(1));
    let mut render = None;
    for _ in 0..runs.max(1) {
        let start = Instant::now();
        render = Some(compute_image(&camera, &tracer, options, trace));
        times.push(start.elapsed().as_secs_f64());
    }
    let r = render.expect("at least one run");
    let rays = r.counts.total().max(1) as f64;
    Sample {
        nodes_per_ray: r.total(&whitted::bvh::NODES) as f64 / rays,
        tests_per_ray: r.total(&whitted::bvh::TESTS) as f64 / rays,
        seconds: median(&mut times),
        rays_per_pixel: r.counts.total() as f64 / f64::from(width * height),
        image: to_srgb8(r.width, r.height, &r.pixels),
        acne: r.pixels_with(&whitted::query::ACNE),
    }
}

/// The median of `values` (the upper one of the middle two for an even count); NaN for none.
pub fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(f64::NAN)
}
