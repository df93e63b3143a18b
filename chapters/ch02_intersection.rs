//! Chapter 2 — ray–sphere and ray–plane intersection, and the closest hit.
//!
//! Read `docs/ch02_intersection.md` and `src/intersection/`. The image shows which object
//! each pixel's ray hits first and how its surface faces the eye; the diagram cuts the scene
//! along one pixel row and labels every hit with its `t`.
//!
//!     cargo run --bin ch02_intersection
//!     cargo run --bin ch02_intersection -- --explain 100,240

use std::process::ExitCode;

use whitted::app::{self, Chapter};
use whitted::cli::Uses;
use whitted::scenes;
use whitted::stage::{Stage, TraceSettings};

fn main() -> ExitCode {
    app::main(&Chapter {
        name: "ch02_intersection",
        title: "ray–sphere and ray–plane intersection, the closest hit",
        // The first hit of each primary ray, stable sphere formula.
        stage: Stage::Intersection,
        // Three spheres on a floor, seen by a level camera.
        scenes: &[("three_spheres", scenes::three_spheres)],
        // The diagram cuts the scene along the row of the probe pixel: just above the middle,
        // whose rays climb a little, so that those between the spheres miss.
        probe: (0.5, 0.49),
        settings: TraceSettings::DEFAULT,
        uses: Uses::default(),
    })
}
