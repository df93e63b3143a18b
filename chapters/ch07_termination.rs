//! Chapter 7 — termination: fixed depth, material, and weight below a threshold.
//!
//! Read `docs/ch07_termination.md` and `src/reflection.rs`. The image is a corridor of facing
//! mirrors (or, with `--scene`, the inside of a mirrored sphere, or nested glass); heat maps
//! of the depth reached and the rays traced per pixel are written beside it; the diagram is
//! one pixel's ray tree with the branches each rule cut.
//!
//!     cargo run --bin ch07_termination
//!     cargo run --bin ch07_termination -- --scene nested_glass --min-weight 0 --max-depth 8

use std::process::ExitCode;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::cli::Frame;
use whitted::diagram;
use whitted::own::{HeatMap, Own};
use whitted::ray::Ray;
use whitted::scenes;
use whitted::tracer::TraceSettings;
use whitted::tracer::Tracer;

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Termination> {
    Chapter {
        name: "ch07_termination",
        number: 7,
        title: "termination: fixed depth, material stopping, and the weight rule",
        scenes: &[
            ("facing_mirrors", Fixed(scenes::facing_mirrors)),
            ("closed", Fixed(scenes::mirrored_sphere)),
            ("nested_glass", Fixed(scenes::nested_glass)),
        ],
        // All three rules: weight below 0.01 (the course's threshold), the material, and a
        // depth of 64 as a backstop only.
        settings: TraceSettings {
            max_depth: 64,
            min_weight: 0.01,
            ..TraceSettings::DEFAULT
        },
        // Pixel (400, 96) at 640×480: up the corridor between the mirrors, 43 bounces.
        probe: (0.625, 0.2),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: the probe's whole ray tree, each node's weight, the branches cut.
        diagram: diagram::RAY_TREE,
        // trace(): the recursive trace, stopped by depth, material and weight; beside the
        // image, heat maps of the depth reached and the rays traced per pixel.
        own: Termination,
    }
}

fn main() -> ExitCode {
    chapter().run()
}

/// What chapter 7 brings of its own: chapter 5's `trace()`, and heat maps of the depth each
/// pixel reached and the rays it traced, beside the image.
#[derive(Clone, Copy, Debug, Default)]
pub struct Termination;

impl Own for Termination {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        tracer.trace_primary(ray)
    }

    fn heat_maps(&self) -> &'static [HeatMap] {
        &[
            HeatMap {
                suffix: "depth",
                field: |s| s.depth,
                title: "depth reached per pixel",
                unit: "bounces",
            },
            HeatMap {
                suffix: "rays",
                field: |s| s.rays,
                title: "rays traced per pixel (all kinds)",
                unit: "rays",
            },
        ]
    }
}
