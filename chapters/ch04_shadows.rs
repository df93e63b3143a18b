//! Chapter 4 — shadows: a shadow ray to every light, and where it must start.
//!
//! Read `docs/ch04_shadows.md` and `src/shadows.rs`. The image is chapter 3's scene with
//! shadows; `--offset none` shows the shadow acne that a naive ray origin causes. The
//! diagram shows the shadow rays of one hit, clear or blocked.
//!
//!     cargo run --bin ch04_shadows
//!     cargo run --bin ch04_shadows -- --offset none --out out/acne.png

use std::process::ExitCode;

use whitted::app::{self, Chapter};
use whitted::cli::Uses;
use whitted::scenes;
use whitted::stage::{Stage, TraceSettings};

fn main() -> ExitCode {
    app::main(&Chapter {
        name: "ch04_shadows",
        title: "shadows: in_shadow with t_max, and where shadow rays start",
        // Chapter 3's lighting, with a shadow ray to each light in front of the surface.
        stage: Stage::Shadows,
        // The same scene as chapter 3, so that the cost of shadows reads off the summaries.
        scenes: &[("lit_spheres", scenes::lit_spheres)],
        // Pixel (250, 320) at 640×480: on the floor, in the red sphere's shadow from the warm
        // light, lit by the cool one.
        probe: (0.3907, 0.6667),
        settings: TraceSettings::DEFAULT,
        uses: Uses {
            offset: true,
            ..Uses::default()
        },
    })
}
