//! Chapter 3 — direct illumination: ambient, diffuse and specular light (Phong).
//!
//! Read `docs/ch03_shading.md` and `src/shading.rs`. The image shows the spheres lit by two
//! coloured lights, without shadows; the diagram shows N, L, V and R at one hit, with the
//! numbers of each term.
//!
//!     cargo run --bin ch03_shading
//!     cargo run --bin ch03_shading -- --explain 300,300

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
        name: "ch03_shading",
        number: 3,
        title: "direct illumination: ambient + Phong diffuse and specular, two lights",
        // Chapter 2's spheres, plastic, with a warm and a cool light.
        scenes: &[("lit_spheres", Fixed(scenes::lit_spheres))],
        // Nothing casts a shadow yet: shadows arrive in chapter 4.
        settings: TraceSettings {
            shadows: false,
            ..TraceSettings::DEFAULT
        },
        // Pixel (100, 200) at 640×480: on the red sphere, in the warm light's highlight.
        probe: (0.15625, 0.4167),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: N, L, V and R at the probe's hit, with the numbers of each term.
        diagram: diagram::VECTORS,
        // trace(): the first hit, lit by every light in front of it.
        own: Plain(|tracer, ray| tracer.trace_local(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
