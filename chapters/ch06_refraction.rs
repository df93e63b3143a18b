//! Chapter 6 — refraction: Snell's law, total internal reflection, Fresnel.
//!
//! Read `docs/ch06_refraction.md` and `src/refraction.rs`. The image shows glass, water and
//! diamond spheres; `--scene underwater` looks up through a water surface, where total
//! internal reflection is plain to see. The diagram follows a bundle of rays through them.
//!
//!     cargo run --bin ch06_refraction
//!     cargo run --bin ch06_refraction -- --scene underwater --out out/underwater.png

use std::process::ExitCode;

use whitted::app::SceneFn::Fixed;
use whitted::app::{Chapter, Plain};
use whitted::cli::Frame;
use whitted::diagram;
use whitted::scenes;
use whitted::tracer::TraceSettings;

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Plain> {
    Chapter {
        name: "ch06_refraction",
        number: 6,
        title: "refraction: Snell's law, total internal reflection, Fresnel",
        // Glass, water and diamond spheres; under water, looking up through the surface.
        scenes: &[
            ("glass", Fixed(scenes::glass)),
            ("underwater", Fixed(scenes::underwater)),
        ],
        // A ray through a sphere needs two refractions to come out, and then meets the floor:
        // depth 6 leaves room for that and a reflection or two (see the depth table).
        settings: TraceSettings {
            max_depth: 6,
            ..TraceSettings::DEFAULT
        },
        // The centre pixel: the glass sphere (or, under water, straight up the middle).
        probe: (0.5, 0.5),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: a bundle of rays through what the probe sees.
        diagram: diagram::REFRACTION_BUNDLE,
        // trace(): the same recursive trace; at glass it adds the refracted ray.
        own: Plain(|tracer, ray| tracer.trace_primary(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
