//! Chapter 5 — the recursive `trace()`: mirrors, reflected rays, a fixed depth.
//!
//! Read `docs/ch05_reflection.md` and `src/reflection.rs`. The image shows a chrome sphere
//! between two facing mirrors; the diagram shows the ray tree of one pixel, bounce by bounce,
//! with each bounce's weight.
//!
//!     cargo run --bin ch05_reflection
//!     cargo run --bin ch05_reflection -- --max-depth 10 --explain 320,240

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
        name: "ch05_reflection",
        number: 5,
        title: "recursive trace with reflected rays, to a fixed depth",
        // A chrome sphere between two facing mirrors.
        scenes: &[("mirrors", Fixed(scenes::mirrors))],
        // Depth 3, as the course suggests ("3 is often enough").
        settings: TraceSettings {
            max_depth: 3,
            ..TraceSettings::DEFAULT
        },
        // Pixel (340, 240) at 640×480: the chrome sphere, then right, left and right mirror.
        probe: (0.53125, 0.5),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: the probe's reflection path, bounce by bounce, with each weight.
        diagram: diagram::REFLECTION_PATH,
        // trace(): the recursive trace, following the reflected ray from every hit.
        own: Plain(|tracer, ray| tracer.trace_primary(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
