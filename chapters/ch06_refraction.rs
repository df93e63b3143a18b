//! Chapter 6 — refraction: Snell's law, total internal reflection, Fresnel.
//!
//! Read `docs/ch06_refraction.md` and `src/refraction.rs`. The image shows glass, water and
//! diamond spheres; `--scene underwater` looks up through a water surface, where total
//! internal reflection is plain to see. The diagram follows a bundle of rays through them.
//!
//!     cargo run --bin ch06_refraction
//!     cargo run --bin ch06_refraction -- --scene underwater --out out/underwater.png

use std::process::ExitCode;

use whitted::app::{self, Chapter};
use whitted::cli::Uses;
use whitted::scenes;
use whitted::stage::{Stage, TraceSettings};

fn main() -> ExitCode {
    app::main(&Chapter {
        name: "ch06_refraction",
        title: "refraction: Snell's law, total internal reflection, Fresnel",
        // trace() with the refracted ray as well as the reflected one.
        stage: Stage::Refraction,
        scenes: &[("glass", scenes::glass), ("underwater", scenes::underwater)],
        // A ray through a sphere needs two refractions to come out, and then meets the floor:
        // depth 6 leaves room for that and a reflection or two (see the depth table).
        settings: TraceSettings {
            max_depth: 6,
            ..TraceSettings::DEFAULT
        },
        // The centre pixel: the glass sphere (or, under water, straight up the middle).
        probe: (0.5, 0.5),
        uses: Uses {
            offset: true,
            max_depth: true,
            fresnel: true,
            ..Uses::default()
        },
    })
}
