//! Chapter 8's scenes as its own options build them: the field of `--count` spheres
//! ([`super::spheres`]) and the mesh scene around a `--mesh` OBJ file.

use std::path::Path;

use glam::Vec3;

use super::mesh_scene;
use crate::mesh::Mesh;
use crate::scene::Scene;

/// The most spheres `--count` accepts: a million (about 0.3 GB with their tree).
pub const MAX_COUNT: u32 = 1_000_000;

/// The mesh scene around the OBJ file at `path`, its mesh fitted to a unit ball standing on
/// the floor, with smooth normals; the reason, naming the file, when it cannot be read or
/// fitting made a triangle unusable.
pub fn mesh_from_obj(path: &Path) -> Result<Scene, String> {
    let scene = mesh_scene(&fitted(Mesh::read_obj(path)?).with_smooth_normals());
    // A triangle fitting made unusable is the file's fault too: say which.
    match scene.check() {
        Ok(()) => Ok(scene),
        Err(e) => Err(format!("--mesh {}: {e}", path.display())),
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
