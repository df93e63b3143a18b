//! What is in the world: objects with a shape and a material, the sky, and the camera set-up.

use glam::Vec3;

use crate::camera::CameraSettings;
use crate::intersection::{Shape, SphereFormula};

/// What an object looks like: its colour and the weights of the Phong terms
/// (chapter 3). Later chapters add the terms their shading needs (mirror, glass), each with
/// a named constructor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Linear RGB, each channel in `[0, 1]`: the colour diffuse and ambient light take on.
    pub color: Vec3,
    /// `k_a`, the share of the scene's ambient light the surface returns.
    pub ambient: f32,
    /// `k_d`, the weight of Lambert's diffuse term.
    pub diffuse: f32,
    /// `k_s`, the weight of the highlight; 0 for a matte surface (no highlight is computed).
    pub specular: f32,
    /// The Phong exponent: large for a small, sharp highlight.
    pub shininess: f32,
}

impl Material {
    /// A dull surface: ambient 0.1, diffuse 0.9, no highlight.
    pub const fn matte(color: Vec3) -> Material {
        Material {
            color,
            ambient: 0.1,
            diffuse: 0.9,
            specular: 0.0,
            shininess: 1.0,
        }
    }

    /// A glossy surface with a white highlight: ambient 0.1, diffuse 0.9, specular 0.9,
    /// shininess 200 (the classic defaults whose known answers chapter 3 tests).
    pub const fn plastic(color: Vec3) -> Material {
        Material {
            color,
            ambient: 0.1,
            diffuse: 0.9,
            specular: 0.9,
            shininess: 200.0,
        }
    }

    /// This material with another highlight exponent.
    pub const fn with_shininess(mut self, shininess: f32) -> Material {
        self.shininess = shininess;
        self
    }
}

/// A point light: it shines equally in all directions, with no fall-off with distance (as
/// the course's model has it), in the colour and intensity `color`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    pub position: Vec3,
    /// Linear RGB intensity; may exceed 1.
    pub color: Vec3,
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
    pub lights: Vec<PointLight>,
    /// Linear RGB of the ambient light, the stand-in for light bounced around the scene.
    pub ambient: Vec3,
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
            lights: Vec::new(),
            ambient: Vec3::ONE,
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

    /// Adds a point light.
    pub fn with_light(mut self, position: Vec3, color: Vec3) -> Scene {
        self.lights.push(PointLight { position, color });
        self
    }
}
