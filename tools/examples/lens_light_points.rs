//! Chapter 10: how many points of each area light a lens ray needs. Chapter 10's scene
//! through a lens of aperture 0.3 focused on the middle sphere, 16 rays per pixel, each
//! lit from 16, 4 or 1 points of each light, against a 256-ray reference lit from one point
//! per ray and drawn with other numbers (seed 1): RMSE in 8-bit levels and the render's
//! time on one thread (median of three).
//!
//!     cargo run --release -p whitted-tools --example lens_light_points    # 320×240, about a minute

use whitted::metrics::image_error;
use whitted::render::RenderOptions;
use whitted::sampling::{Lens, Sampler, Sampling};
use whitted::scenes::sampling::{FOCUS_DISTANCE, garden};
use whitted::tracer::TraceSettings;
use whitted_tools::measure::{Sample, measure_render};

const SIZE: (u32, u32) = (320, 240);

/// Chapter 10's settings with the lens open and `light_samples` points of each light.
fn settings(light_samples: u32, seed: u64) -> TraceSettings {
    TraceSettings {
        max_depth: 6,
        light_samples,
        sampling: Sampling {
            sampler: Sampler::Halton,
            seed,
            lens: Lens {
                aperture: 0.3,
                focus_distance: FOCUS_DISTANCE,
            },
            ..Sampling::PINHOLE
        },
        ..TraceSettings::DEFAULT
    }
}

fn render(light_samples: u32, seed: u64, spp: u32, threads: usize, runs: usize) -> Sample {
    let options = RenderOptions {
        spp,
        threads,
        ..RenderOptions::default()
    };
    let trace = &|t: &mut whitted::tracer::Tracer, r: &whitted::ray::Ray| t.trace_primary(r);
    let scene = garden();
    let at = settings(light_samples, seed);
    measure_render(trace, &scene, &at, SIZE, runs, &options)
}

fn main() {
    let reference = render(1, 1, 256, 0, 1);
    println!(
        "chapter 10's scene at {}×{}, aperture 0.3, 16 rays per pixel; against 256 rays per \
         pixel, one light point each, seed 1",
        SIZE.0, SIZE.1
    );
    println!("| light points per ray | rays per pixel | RMSE (8-bit levels) | seconds, 1 thread |");
    println!("|---:|---:|---:|---:|");
    for light_samples in [16, 4, 1] {
        let s = render(light_samples, 0, 16, 1, 3);
        let e = image_error(&s.image, &reference.image).expect("same size");
        println!(
            "| {light_samples} | {:.0} | {:.2} | {:.2} |",
            s.rays_per_pixel, e.rmse, s.seconds
        );
    }
}
