//! Chapter 1 — the camera and its primary rays.
//!
//! Read `docs/ch01_rays.md` and `src/camera.rs`. The image shows each primary ray's
//! direction as a colour; the diagram shows the eye, the image plane and a fan of the rays.
//!
//!     cargo run --bin ch01_rays
//!     cargo run --bin ch01_rays -- --spp 4 --explain 320,240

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
        name: "ch01_rays",
        number: 1,
        title: "the camera and its primary rays",
        // The camera of chapter 2's scene: level, 6 units back, 45° vertical field of view.
        scenes: &[("three_spheres", Fixed(scenes::three_spheres))],
        settings: TraceSettings::DEFAULT,
        // The diagram shows the pixel column through the centre of the image.
        probe: (0.5, 0.5),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: eye, image plane, pixel grid, and a fan of rays down one column.
        diagram: diagram::CAMERA_FAN,
        // trace(): there is nothing to hit yet; a pixel's colour is its ray's direction.
        own: Plain(|tracer, ray| tracer.trace_direction(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
