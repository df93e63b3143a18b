//! Chapter 2 — ray–sphere and ray–plane intersection, and the closest hit.
//!
//! Read `docs/ch02_intersection.md` and `src/intersection/`. The image shows which object
//! each pixel's ray hits first and how its surface faces the eye; the diagram cuts the scene
//! along one pixel row and labels every hit with its `t`.
//!
//!     cargo run --bin ch02_intersection
//!     cargo run --bin ch02_intersection -- --explain 100,240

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
        name: "ch02_intersection",
        number: 2,
        title: "ray–sphere and ray–plane intersection, the closest hit",
        // Three spheres on a floor, seen by a level camera; the stable sphere formula.
        scenes: &[("three_spheres", Fixed(scenes::three_spheres))],
        settings: TraceSettings::DEFAULT,
        // The diagram cuts the scene along the row of the probe pixel: just above the middle,
        // whose rays climb a little, so that those between the spheres miss.
        probe: (0.5, 0.49),
        leaves_out: &[],
        frame: Frame::VGA,
        // The diagram: the rays of the probe's row, every hit labelled with its t.
        diagram: diagram::ROW_HITS,
        // trace(): the first hit of each primary ray: which object, and how it faces the eye.
        own: Plain(|tracer, ray| tracer.trace_first_hit(ray)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
