//! Chapter 1 — the camera and its primary rays.
//!
//! Read `docs/ch01_rays.md` and `src/camera.rs`. The image shows each primary ray's
//! direction as a colour; the diagram shows the eye, the image plane and a fan of the rays.
//!
//!     cargo run --bin ch01_rays
//!     cargo run --bin ch01_rays -- --spp 4 --explain 320,240

use std::process::ExitCode;

use whitted::app::{self, Chapter};
use whitted::cli::Uses;
use whitted::scenes;
use whitted::stage::{Stage, TraceSettings};

fn main() -> ExitCode {
    app::main(&Chapter {
        name: "ch01_rays",
        title: "the camera and its primary rays",
        // Only primary rays: each pixel's colour is its ray's direction.
        stage: Stage::Rays,
        // The camera of chapter 2's scene: level, 6 units back, 45° vertical field of view.
        scenes: &[("three_spheres", scenes::three_spheres)],
        // The diagram shows the pixel column through the centre of the image.
        probe: (0.5, 0.5),
        settings: TraceSettings::DEFAULT,
        uses: Uses::default(),
    })
}
