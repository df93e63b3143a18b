//! The chapters' scenes. Each is a plain function, so tests render exactly what the chapter
//! binary renders.

use glam::Vec3;

use crate::camera::CameraSettings;
use crate::intersection::{Plane, Shape, Sphere};
use crate::scene::{Material, Scene};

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
            Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y)),
            Material::matte(Vec3::splat(0.55)),
        )
        .with(
            "red sphere",
            Shape::Sphere(Sphere::new(Vec3::new(-2.0, 1.0, 0.0), 1.0)),
            Material::matte(Vec3::new(0.80, 0.18, 0.12)),
        )
        .with(
            "green sphere",
            Shape::Sphere(Sphere::new(Vec3::new(0.4, 1.0, -2.5), 1.0)),
            Material::matte(Vec3::new(0.15, 0.62, 0.25)),
        )
        .with(
            "blue sphere",
            Shape::Sphere(Sphere::new(Vec3::new(2.0, 0.7, 1.5), 0.7)),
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
    for object in &mut scene.objects {
        if object.name != "floor" {
            object.material = Material::plastic(object.material.color).with_shininess(60.0);
        }
    }
    scene
}
