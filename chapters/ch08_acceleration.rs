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
use whitted::bvh::BvhKind;
use whitted::cli::Opt;
use whitted::diagram;
use whitted::scenes;
use whitted::tracer::TraceSettings;

fn main() -> ExitCode {
    let chapter = Chapter {
        name: "ch08_acceleration",
        title: "a spatial data structure: boxes, a BVH, triangle meshes",
        scenes: &[
            ("spheres", scenes::many_spheres),
            ("mesh", scenes::glass_mesh),
            ("glass", scenes::glass),
        ],
        // Chapter 6's tracer, with the objects in a tree built by the surface area
        // heuristic.
        settings: TraceSettings {
            max_depth: 6,
            bvh: Some(BvhKind::Sah),
            ..TraceSettings::DEFAULT
        },
        options: &[
            Opt::Offset,
            Opt::MaxDepth,
            Opt::Fresnel,
            Opt::MinWeight,
            Opt::MaterialStop,
            Opt::Bvh,
            Opt::Count,
            Opt::Mesh,
        ],
        // Pixel (330, 240) at 640×480: a sphere in the middle of the field.
        probe: (0.515625, 0.5),
        heat_maps: false,
    };
    chapter.run_with(
        // trace(): chapter 6's, unchanged; only the search for the closest hit is new.
        |tracer, ray| tracer.trace_primary(ray),
        diagram::BVH_BOXES,
        // The scenes, with --count and --mesh.
        scenes::acceleration,
    )
}
