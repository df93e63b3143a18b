//! What chapter 8 brings of its own: its scenes built from `--count` (spheres in the
//! field) and `--mesh` (the mesh scene's glass object, from an OBJ file).

use std::path::PathBuf;

use glam::Vec3;

use super::{SPHERES, mesh_scene, spheres};
use crate::app::{Own, OwnFlag};
use crate::cli::{Options, in_range};
use crate::mesh::Mesh;
use crate::ray::Ray;
use crate::scene::Scene;
use crate::tracer::Tracer;

/// The most spheres `--count` accepts: a million (about 0.3 GB with their tree).
pub const MAX_COUNT: u32 = 1_000_000;

/// Chapter 8's own part: chapter 6's `trace()` (only the search for the closest hit is
/// new), and what its scenes are built from.
#[derive(Clone, Debug, Default, PartialEq)]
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
        Ok(spheres(self.count.unwrap_or(SPHERES)))
    }

    /// The mesh scene, around the `--mesh` file's mesh fitted to a unit ball, or chapter
    /// 8's icosphere.
    pub fn mesh(&self) -> Result<Scene, String> {
        let Some(path) = &self.mesh else {
            return Ok(super::glass_mesh());
        };
        let scene = mesh_scene(&fitted(Mesh::read_obj(path)?).with_smooth_normals());
        // A triangle fitting made unusable is the file's fault too: say which.
        match scene.check() {
            Ok(()) => Ok(scene),
            Err(e) => Err(format!("--mesh {}: {e}", path.display())),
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
    fn finish(
        &mut self,
        _: &mut Options,
        scene: &str,
        _: &dyn Fn(&str) -> bool,
    ) -> Result<(), String> {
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

/// A mesh moved and scaled to fill the unit ball standing on the floor at the origin.
fn fitted(mesh: crate::mesh::Mesh) -> crate::mesh::Mesh {
    let (lo, hi) = mesh.positions().iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let center = 0.5 * (lo + hi);
    let radius = mesh
        .positions()
        .iter()
        .map(|p| (*p - center).length())
        .fold(0.0, f32::max);
    let scale = if radius > 0.0 { 1.0 / radius } else { 1.0 };
    let moved = mesh.transformed(1.0, -center);
    moved.transformed(scale, Vec3::new(0.0, 1.0, 0.0))
}
