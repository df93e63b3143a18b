//! Chapter 5 — the recursive `trace()`: mirrors, reflected rays, a fixed depth.
//!
//! Read `docs/ch05_reflection.md` and `src/reflection.rs`. The image shows a chrome sphere
//! between two facing mirrors; the diagram shows the ray tree of one pixel, bounce by bounce,
//! with each bounce's weight.
//!
//!     cargo run --bin ch05_reflection
//!     cargo run --bin ch05_reflection -- --max-depth 10 --explain 320,240

use std::process::ExitCode;

use whitted::app::{self, Chapter};
use whitted::cli::Uses;
use whitted::scenes;
use whitted::stage::{Stage, TraceSettings};

fn main() -> ExitCode {
    app::main(&Chapter {
        name: "ch05_reflection",
        title: "recursive trace with reflected rays, to a fixed depth",
        // trace() recursing on the reflected ray.
        stage: Stage::Reflection,
        scenes: &[("mirrors", scenes::mirrors)],
        // Depth 3, as the course suggests ("3 is often enough").
        settings: TraceSettings {
            max_depth: 3,
            ..TraceSettings::DEFAULT
        },
        // Pixel (340, 240) at 640×480: the chrome sphere, then right, left and right mirror.
        probe: (0.53125, 0.5),
        uses: Uses {
            offset: true,
            max_depth: true,
            ..Uses::default()
        },
    })
}
