//! Chapter 8 — a spatial data structure: boxes, a BVH, triangle meshes.
//!
//! Read `docs/ch08_acceleration.md`, `src/bvh/mod.rs`, `src/intersection/aabb.rs` and
//! `src/intersection/triangle.rs`. The image is a field of spheres (or, with `--scene`, a
//! glass mesh, or chapter 6's scene); beside it, a heat map of the tree nodes each pixel's
//! rays visited; the diagram shows the tree's boxes where the probe pixel's ray hits.
//!
//!     cargo run --bin ch08_acceleration
//!     cargo run --bin ch08_acceleration -- --count 100000 --bvh midpoint
//!     cargo run --bin ch08_acceleration -- --scene mesh --mesh assets/meshes/torus.obj

use std::process::ExitCode;

use whitted::app::Chapter;
use whitted::app::SceneFn::{Fixed, FromOptions};
use whitted::bvh::BvhKind;
use whitted::cli::Frame;
use whitted::diagram;
use whitted::scenes::{self, acceleration::Acceleration};
use whitted::tracer::TraceSettings;

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Acceleration> {
    Chapter {
        name: "ch08_acceleration",
        number: 8,
        title: "a spatial data structure: boxes, a BVH, triangle meshes",
        // The field of spheres (--count) and the mesh (--mesh) are built from the chapter's
        // own options.
        scenes: &[
            ("spheres", FromOptions(Acceleration::spheres)),
            ("mesh", FromOptions(Acceleration::mesh)),
            ("glass", Fixed(scenes::glass)),
        ],
        // Chapter 6's tracer, with the objects in a tree built by the surface area
        // heuristic.
        settings: TraceSettings {
            max_depth: 6,
            bvh: Some(BvhKind::Sah),
            ..TraceSettings::DEFAULT
        },
        // Pixel (290, 260) at 640×480: a sphere left of the middle, so that the probe ray does
        // not run along the root box's split and the boxes it entered show.
        probe: (0.453125, 0.5417),
        leaves_out: &[],
        frame: Frame::VGA,
        diagram: diagram::BVH_BOXES,
        // trace(): chapter 6's, unchanged; only the search for the closest hit is new. Its
        // own options: --count and --mesh.
        own: Acceleration::DEFAULT,
    }
}

fn main() -> ExitCode {
    chapter().run()
}
