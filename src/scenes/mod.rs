//! The chapters' scenes. Each is a plain function, so tests render exactly what the chapter
//! binary renders.

use glam::Vec3;

use crate::camera::CameraSettings;
use crate::intersection::Shape;
use crate::scene::{Material, Scene};

pub mod acceleration;
pub mod card;
pub mod dispersion;
pub mod sampling;
pub mod whitted1980;

/// Three spheres on a floor, seen from a level camera 6 units back.
///
/// Chapter 1 uses only its camera; chapter 2 shows which object each pixel hits. The
/// camera is level at height 1, so the middle row of pixels sweeps a horizontal plane that
/// cuts all three spheres: the plane the chapter 2 diagram draws.
pub fn three_spheres() -> Scene {
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.0, 6.0), Vec3::new(0.0, 1.0, 0.0), 45.0);
    Scene::new(camera, Vec3::new(0.62, 0.74, 0.92))
        .with(
            "floor",
            Shape::plane(Vec3::ZERO, Vec3::Y),
            Material::matte(Vec3::splat(0.55)),
        )
        .with(
            "red sphere",
            Shape::sphere(Vec3::new(-2.0, 1.0, 0.0), 1.0),
            Material::matte(Vec3::new(0.80, 0.18, 0.12)),
        )
        .with(
            "green sphere",
            Shape::sphere(Vec3::new(0.4, 1.0, -2.5), 1.0),
            Material::matte(Vec3::new(0.15, 0.62, 0.25)),
        )
        .with(
            "blue sphere",
            Shape::sphere(Vec3::new(2.0, 0.7, 1.5), 0.7),
            Material::matte(Vec3::new(0.15, 0.35, 0.85)),
        )
}

/// Chapter 2's spheres, now plastic and lit: a warm light above and to the left, a cooler
/// one to the right. Chapters 3 and 4 render it, without and with shadows, so that the cost
/// of shadows can be read off their summaries.
pub fn lit_spheres() -> Scene {
    let mut scene = three_spheres()
        .with_light(Vec3::new(-4.0, 6.0, 5.0), Vec3::new(0.85, 0.72, 0.55))
        .with_light(Vec3::new(5.0, 3.5, 3.0), Vec3::new(0.40, 0.50, 0.75));
    for object in scene.objects_mut() {
        if object.name != "floor" {
            object.material = Material::plastic(object.material.color).with_shininess(60.0);
        }
    }
    scene
}

/// Chapter 5: two mirrors facing each other across a checkered floor, a chrome sphere and
/// two coloured ones between them, and a wall at the far end. The camera is level with the spheres' centres, so the
/// middle pixel row sweeps the plane that holds the spheres' centres and meets the mirrors
/// square on: reflections in it stay in it, and the diagram shows them exactly.
pub fn mirrors() -> Scene {
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.0, 7.5), Vec3::new(0.0, 1.0, 0.0), 50.0);
    Scene::new(camera, Vec3::new(0.62, 0.74, 0.92))
        .with(
            "floor",
            Shape::plane(Vec3::ZERO, Vec3::Y),
            Material::matte(Vec3::splat(0.75)).checkered(Vec3::splat(0.18), 1.0),
        )
        // A wall across the far end, so that the corridor between the mirrors ends.
        .with(
            "back wall",
            Shape::plane(Vec3::new(0.0, 0.0, -12.0), Vec3::Z),
            Material::matte(Vec3::new(0.75, 0.72, 0.62)),
        )
        .with(
            "left mirror",
            Shape::plane(Vec3::new(-3.5, 0.0, 0.0), Vec3::X),
            Material::mirror(Vec3::splat(0.85)),
        )
        .with(
            "right mirror",
            Shape::plane(Vec3::new(3.5, 0.0, 0.0), -Vec3::X),
            Material::mirror(Vec3::splat(0.85)),
        )
        .with(
            "chrome sphere",
            Shape::sphere(Vec3::new(0.0, 1.0, 0.0), 1.0),
            Material::mirror(Vec3::splat(0.8)),
        )
        .with(
            "red sphere",
            Shape::sphere(Vec3::new(-1.9, 1.0, -1.5), 0.75),
            Material::plastic(Vec3::new(0.80, 0.18, 0.12)).with_shininess(60.0),
        )
        .with(
            "blue sphere",
            Shape::sphere(Vec3::new(1.8, 1.0, 1.6), 0.6),
            Material::plastic(Vec3::new(0.15, 0.35, 0.85)).with_shininess(60.0),
        )
        .with_light(Vec3::new(-1.5, 6.0, 5.0), Vec3::new(0.9, 0.85, 0.75))
        .with_light(Vec3::new(2.0, 4.0, -3.0), Vec3::new(0.35, 0.4, 0.5))
}

/// Chapter 6: a glass, a water and a diamond sphere on a checkered floor, which shows how
/// each bends the light. The camera is level with their centres, so the middle pixel row's
/// plane holds the centres: rays refracted in it stay in it.
pub fn glass() -> Scene {
    use crate::refraction::index;
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.0, 7.0), Vec3::new(0.0, 1.0, 0.0), 45.0);
    Scene::new(camera, Vec3::new(0.62, 0.74, 0.92))
        .with(
            "floor",
            Shape::plane(Vec3::ZERO, Vec3::Y),
            Material::matte(Vec3::splat(0.8)).checkered(Vec3::new(0.55, 0.12, 0.10), 0.75),
        )
        .with(
            "water sphere",
            Shape::sphere(Vec3::new(-2.4, 1.0, -0.5), 1.0),
            Material::dielectric(index::WATER),
        )
        .with(
            "glass sphere",
            Shape::sphere(Vec3::new(0.0, 1.0, 0.0), 1.0),
            Material::dielectric(index::GLASS),
        )
        .with(
            "diamond sphere",
            Shape::sphere(Vec3::new(2.4, 1.0, -0.5), 1.0),
            Material::dielectric(index::DIAMOND),
        )
        .with(
            "green sphere",
            Shape::sphere(Vec3::new(0.6, 0.6, -4.0), 0.6),
            Material::plastic(Vec3::new(0.15, 0.62, 0.25)).with_shininess(60.0),
        )
        .with_light(Vec3::new(-4.0, 7.0, 6.0), Vec3::splat(0.9))
        .with_light(Vec3::new(5.0, 5.0, 2.0), Vec3::splat(0.35))
}

/// Chapter 6: total internal reflection plain to see. The camera is under water, looking
/// up at the level surface: within 48.8° of straight up (the critical angle of water to
/// air) rays escape and show the sky and a ball above (Snell's window); beyond it the
/// surface is a perfect mirror of the pool floor. The diagram cuts along a pixel column,
/// which holds the vertical normal of the surface, so every ray stays in the cut.
pub fn underwater() -> Scene {
    use crate::refraction::index;
    let camera =
        CameraSettings::look_at(Vec3::new(0.0, -2.0, 3.0), Vec3::new(0.0, 0.0, -1.0), 90.0);
    let mut scene = Scene::new(camera, Vec3::new(0.55, 0.72, 0.95))
        .with(
            "water surface",
            Shape::plane(Vec3::ZERO, Vec3::Y),
            Material::dielectric(index::WATER),
        )
        .with(
            "pool floor",
            Shape::plane(Vec3::new(0.0, -4.0, 0.0), Vec3::Y),
            Material::matte(Vec3::new(0.85, 0.85, 0.75))
                .checkered(Vec3::new(0.10, 0.35, 0.45), 1.0),
        )
        .with(
            "red ball above",
            Shape::sphere(Vec3::new(0.0, 2.5, -1.5), 0.8),
            Material::plastic(Vec3::new(0.80, 0.18, 0.12)).with_shininess(60.0),
        )
        // A lamp under water lights the pool; the sun above lights the ball. (Shadow rays
        // treat the water surface as opaque, so neither light crosses it.)
        .with_light(Vec3::new(1.0, -1.0, 1.0), Vec3::splat(0.8))
        .with_light(Vec3::new(-3.0, 8.0, 4.0), Vec3::splat(0.9));
    scene.diagram_cut = crate::scene::DiagramCut::Column;
    scene
}

/// Chapter 7: two facing mirrors of reflectance 0.9 with nothing at either end: a corridor of
/// reflections that never ends, where only a stopping rule ends a ray.
pub fn facing_mirrors() -> Scene {
    let mut scene = mirrors().retain_objects(|o| o.name != "back wall");
    for o in scene.objects_mut() {
        if o.name.ends_with("mirror") {
            o.material = Material::mirror(Vec3::splat(0.9));
        }
    }
    scene
}

/// Chapter 7: a closed model. The camera is inside a mirrored sphere (reflectance 0.9, radius
/// 6) with a lamp and two coloured balls: no ray ever escapes, so every ray not stopped by a
/// ball is stopped by a rule.
pub fn mirrored_sphere() -> Scene {
    let camera = CameraSettings::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 60.0);
    Scene::new(camera, Vec3::ZERO)
        .with(
            "mirrored sphere",
            Shape::sphere(Vec3::ZERO, 6.0),
            Material::mirror(Vec3::splat(0.9)),
        )
        .with(
            "red ball",
            Shape::sphere(Vec3::new(-1.5, -0.5, 0.0), 1.0),
            Material::plastic(Vec3::new(0.8, 0.18, 0.12)).with_shininess(60.0),
        )
        .with(
            "blue ball",
            Shape::sphere(Vec3::new(1.6, 0.4, -1.0), 0.8),
            Material::plastic(Vec3::new(0.15, 0.35, 0.85)).with_shininess(60.0),
        )
        .with_light(Vec3::new(0.0, 3.0, 2.0), Vec3::splat(0.9))
}

/// Chapter 7: nested glass. Three concentric solid glass spheres (radius 1.6, 1.1, 0.6) on a
/// checkered floor, each declared as glass in air — not a physical object (the inner ones
/// do not know they sit in glass), but a test of branching: every surface a ray meets
/// spawns two rays, so a depth-only limit lets the tree grow as 2^depth.
pub fn nested_glass() -> Scene {
    use crate::refraction::index;
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.6, 6.0), Vec3::new(0.0, 1.6, 0.0), 40.0);
    let mut scene = Scene::new(camera, Vec3::new(0.62, 0.74, 0.92)).with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        Material::matte(Vec3::splat(0.8)).checkered(Vec3::new(0.55, 0.12, 0.10), 0.5),
    );
    for (name, r) in [
        ("outer glass", 1.6),
        ("middle glass", 1.1),
        ("inner glass", 0.6),
    ] {
        scene = scene.with(
            name,
            Shape::sphere(Vec3::new(0.0, 1.6, 0.0), r),
            Material::dielectric(index::GLASS),
        );
    }
    scene.with_light(Vec3::new(-4.0, 7.0, 6.0), Vec3::splat(0.9))
}

/// Chapter 8's default number of spheres: about a second at 640×480 in the debug build
/// (`docs/ch08_acceleration.md`).
pub const SPHERES: u32 = 1000;

/// Chapter 8: [`SPHERES`] spheres.
pub fn many_spheres() -> Scene {
    spheres(SPHERES)
}

/// Chapter 8: `count` spheres on a checkered floor, in a square grid filled row by row
/// (the side is ⌈√count⌉), each a little off its cell's centre and of its own size, every
/// seventh a mirror. The grid keeps its overall size, so more spheres are smaller ones.
/// Placement comes from a hash of the index: the same count always gives the same scene.
pub fn spheres(count: u32) -> Scene {
    let camera =
        CameraSettings::look_at(Vec3::new(0.0, 9.0, 15.0), Vec3::new(0.0, 0.0, -1.0), 45.0);
    let mut scene = Scene::new(camera, Vec3::new(0.62, 0.74, 0.92)).with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        Material::matte(Vec3::splat(0.8)).checkered(Vec3::new(0.3, 0.3, 0.35), 1.0),
    );
    let side = (f64::from(count).sqrt().ceil() as u32).max(1);
    let cell = 20.0 / side as f32;
    let colours = [
        Vec3::new(0.80, 0.15, 0.12),
        Vec3::new(0.15, 0.55, 0.25),
        Vec3::new(0.15, 0.30, 0.75),
        Vec3::new(0.85, 0.65, 0.15),
        Vec3::new(0.55, 0.25, 0.65),
    ];
    for k in 0..count {
        let h = |salt: u32| hash01(k.wrapping_mul(3).wrapping_add(salt));
        let (i, j) = (k % side, k / side);
        let r = cell * (0.25 + 0.15 * h(0));
        let x = -10.0 + cell * (i as f32 + 0.3 + 0.4 * h(1));
        let z = -12.0 + cell * (j as f32 + 0.3 + 0.4 * h(2));
        let material = if k % 7 == 3 {
            Material::mirror(Vec3::splat(0.8))
        } else {
            Material::plastic(colours[k as usize % colours.len()]).with_shininess(60.0)
        };
        let shape = Shape::sphere(Vec3::new(x, r, z), r);
        scene = scene.with(&format!("sphere {k}"), shape, material);
    }
    scene
        .with_light(Vec3::new(-6.0, 12.0, 8.0), Vec3::splat(0.85))
        .with_light(Vec3::new(8.0, 6.0, 4.0), Vec3::splat(0.3))
}

/// A number in `[0, 1)` from `k`, the same on every machine (a 32-bit integer hash).
fn hash01(k: u32) -> f32 {
    let mut x = k.wrapping_mul(0x9E37_79B9) ^ 0x85EB_CA6B;
    x ^= x >> 16;
    x = x.wrapping_mul(0x7FEB_352D);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846C_A68B);
    x ^= x >> 16;
    (x >> 8) as f32 / (1 << 24) as f32
}

/// Chapter 8: a glass icosphere (1280 triangles) over the checkered floor, with a torus
/// behind it to be seen through the glass.
pub fn glass_mesh() -> Scene {
    let ball = crate::mesh::Mesh::icosphere(3).with_smooth_normals();
    mesh_scene(&ball.transformed(1.0, Vec3::new(0.0, 1.0, 0.0)))
}

/// Chapter 8's mesh scene around any mesh (`--mesh FILE.obj`), already placed: glass over
/// the checkered floor, with a plastic torus behind it.
pub fn mesh_scene(mesh: &crate::mesh::Mesh) -> Scene {
    use crate::mesh::Mesh;
    use crate::refraction::index;
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.6, 5.0), Vec3::new(0.0, 0.9, 0.0), 45.0);
    let scene = Scene::new(camera, Vec3::new(0.62, 0.74, 0.92)).with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        Material::matte(Vec3::splat(0.8)).checkered(Vec3::new(0.55, 0.12, 0.10), 0.5),
    );
    let scene = scene.with_mesh("glass mesh", mesh, Material::dielectric(index::GLASS));
    let torus = Mesh::torus(1.0, 0.3, 48, 16).with_smooth_normals();
    let torus = torus.transformed(1.0, Vec3::new(0.8, 0.3, -2.5));
    let scene = scene.with_mesh(
        "torus",
        &torus,
        Material::plastic(Vec3::new(0.15, 0.45, 0.75)).with_shininess(60.0),
    );
    scene
        .with_light(Vec3::new(-4.0, 7.0, 6.0), Vec3::splat(0.9))
        .with_light(Vec3::new(5.0, 5.0, 2.0), Vec3::splat(0.35))
}
