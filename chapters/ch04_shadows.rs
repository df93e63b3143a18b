//! Chapter 4 — shadows: a shadow ray to every light, and where it must start.
//!
//! Read `docs/ch04_shadows.md` and `src/shadows.rs`. The image is chapter 3's scene with
//! shadows; `--offset none` shows the shadow acne that a naive ray origin causes. The
//! diagram shows the shadow rays of one hit, clear or blocked.
//!
//!     cargo run --bin ch04_shadows
//!     cargo run --bin ch04_shadows -- --offset none --out out/acne.png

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
        name: "ch04_shadows",
        number: 4,
        title: "shadows: in_shadow with t_max, and where shadow rays start",
        // The same scene as chapter 3, so that the cost of shadows reads off the summaries.
        scenes: &[("lit_spheres", Fixed(scenes::lit_spheres))],
        // Shadows on, from error-bound ray origins (`--offset` picks another policy).
        settings: TraceSettings::DEFAULT,
        // Pixel (250, 320) at 640×480: on the floor, in the red sphere's shadow from the warm
        // light, lit by the cool one.
        probe: (0.3907, 0.6667),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: the shadow rays of the probe's hit, clear or blocked, with t_max.
        diagram: diagram::SHADOW_RAYS,
        // trace(): chapter 3's, with a shadow ray to each light in front of the surface.
        own: Plain(|tracer, ray| tracer.trace_local(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
