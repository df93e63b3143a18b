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

use std::path::PathBuf;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::{Fixed, FromOptions};
use whitted::bvh::BvhKind;
use whitted::cli::{Frame, in_range};
use whitted::diagram;
use whitted::own::{Own, OwnFlag, Run};
use whitted::ray::Ray;
use whitted::scene::Scene;
use whitted::scenes::acceleration::{self, MAX_COUNT};
use whitted::scenes::{self, SPHERES};
use whitted::tracer::{TraceSettings, Tracer};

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

/// Chapter 8's own part: chapter 6's `trace()` (only the search for the closest hit is
/// new), and what its scenes are built from.
#[derive(Clone, Debug, PartialEq)]
pub struct Acceleration {
    /// `--count N`: spheres in the spheres scene; `None` for [`SPHERES`].
    count: Option<u32>,
    /// `--mesh FILE.obj`: the mesh scene's object; `None` for an icosphere.
    mesh: Option<PathBuf>,
}

impl Acceleration {
    /// No option given: [`SPHERES`] spheres, the icosphere.
    pub const DEFAULT: Acceleration = Acceleration {
        count: None,
        mesh: None,
    };

    /// The spheres scene with `--count` spheres.
    pub fn spheres(&self) -> Result<Scene, String> {
        Ok(scenes::spheres(self.count.unwrap_or(SPHERES)))
    }

    /// The mesh scene, around the `--mesh` file's mesh fitted to a unit ball, or chapter
    /// 8's icosphere.
    pub fn mesh(&self) -> Result<Scene, String> {
        match &self.mesh {
            None => Ok(scenes::glass_mesh()),
            Some(path) => acceleration::mesh_from_obj(path),
        }
    }
}

const FLAGS: &[OwnFlag<Acceleration>] = &[
    OwnFlag {
        flag: "--count",
        value: "N",
        help: "spheres in the spheres scene (1..=1000000)",
        default: |_| SPHERES.to_string(),
        set: |o, value| {
            o.count = Some(in_range("--count", value, 1, u64::from(MAX_COUNT))? as u32);
            Ok(())
        },
    },
    OwnFlag {
        flag: "--mesh",
        value: "FILE.obj",
        help: "the mesh scene's glass object, from a Wavefront OBJ file (fitted to a unit ball)",
        default: |_| "an icosphere of 1280 triangles".to_string(),
        set: |o, value| {
            let path = PathBuf::from(value);
            if !path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("obj"))
            {
                return Err(format!(
                    "--mesh expects a file name ending in .obj, got \"{value}\""
                ));
            }
            o.mesh = Some(path);
            Ok(())
        },
    },
];

impl Own for Acceleration {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        tracer.trace_primary(ray)
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        FLAGS
    }

    /// An option the scene does not use is refused, not ignored.
    fn finish(&mut self, run: Run, _: &dyn Fn(&str) -> bool) -> Result<(), String> {
        let scene = run.scene;
        if scene != "spheres" && self.count.is_some() {
            return Err(format!(
                "--count is used by the spheres scene only, not by {scene}"
            ));
        }
        if scene != "mesh" && self.mesh.is_some() {
            return Err(format!(
                "--mesh is used by the mesh scene only, not by {scene}"
            ));
        }
        Ok(())
    }

    fn name_parts(&self) -> Vec<String> {
        let count = self.count.map(|n| format!("count-{n}"));
        let stem = self.mesh.as_deref().and_then(std::path::Path::file_stem);
        let mesh = stem.map(|s| format!("mesh-{}", s.to_string_lossy()));
        count.into_iter().chain(mesh).collect()
    }
}
