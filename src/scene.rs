//! What is in the world: objects with a shape and a material, the sky, and the camera set-up.

use glam::Vec3;

use crate::camera::CameraSettings;
use crate::intersection::{Shape, SphereFormula};

/// What an object looks like. It holds only what the chapters so far need: a colour.
/// Later chapters add the terms their shading needs, each with a named constructor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Linear RGB, each channel in `[0, 1]`.
    pub color: Vec3,
}

impl Material {
    /// A surface that just has a colour.
    pub const fn matte(color: Vec3) -> Material {
        Material { color }
    }
}

/// One thing in the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Shown by `--explain` and in the diagrams.
    pub name: String,
    pub shape: Shape,
    pub material: Material,
}

/// A scene: its objects, what a ray that hits nothing sees, and where the camera stands.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: CameraSettings,
    pub objects: Vec<Object>,
    /// Linear RGB seen by rays that hit nothing.
    pub sky: Vec3,
    /// How ray–sphere hits are solved; [`SphereFormula::Stable`] unless a comparison asks
    /// for the textbook form.
    pub sphere_formula: SphereFormula,
}

impl Scene {
    /// An empty scene seen from `camera`.
    pub fn new(camera: CameraSettings, sky: Vec3) -> Scene {
        Scene {
            camera,
            objects: Vec::new(),
            sky,
            sphere_formula: SphereFormula::default(),
        }
    }

    /// Adds an object; returns `self` so scenes read as a list.
    pub fn with(mut self, name: &str, shape: Shape, material: Material) -> Scene {
        self.objects.push(Object {
            name: name.to_string(),
            shape,
            material,
        });
        self
    }
}
