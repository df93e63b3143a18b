//! What is in the world: objects with a shape and a material ([`crate::material`]), the
//! lights and the sky ([`crate::light`]), and the camera set-up.

use glam::Vec3;

use crate::bvh::{Bvh, BvhKind};
use crate::camera::CameraSettings;
use crate::intersection::{Hit, Shape, SphereFormula, Triangle};
use crate::mesh::Mesh;
use crate::ray::{GeometryError, Ray, TRange};

pub use crate::light::{Light, PointLight, Sky};
pub use crate::material::{Checker, Material};

impl AsRef<Shape> for Object {
    fn as_ref(&self) -> &Shape {
        &self.shape
    }
}

/// One thing in the scene: made by [`Scene::with`]. Its name and material may be changed
/// ([`Scene::objects_mut`]; [`Scene::check`] checks the materials again); its shape is
/// private, since a tree built over the scene holds the shapes' boxes.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Shown by `--explain` and in the diagrams.
    pub name: String,
    shape: Shape,
    pub material: Material,
}

impl Object {
    /// Its shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
}

/// A scene: its objects, what a ray that hits nothing sees, and where the camera stands.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: CameraSettings,
    pub lights: Vec<Light>,
    /// Linear RGB of the ambient light, the stand-in for light bounced around the scene.
    pub ambient: Vec3,
    /// What rays that hit nothing see.
    pub sky: Sky,
    /// How ray–sphere hits are solved; [`SphereFormula::Stable`] unless a comparison asks
    /// for the textbook form.
    pub sphere_formula: SphereFormula,
    /// Which pixel line the scene's diagram cuts along: the probe's row (default) or its
    /// column (for a scene whose story is vertical, like looking up through water).
    pub diagram_cut: DiagramCut,
    /// What [`Scene::with`] and [`Scene::with_light`] refused, with the reasons; the runner
    /// will not render a scene that refused anything ([`Scene::check`]). Private, so that
    /// no refusal can be forgotten.
    refused: Vec<String>,
    /// Chapter 8: a tree over the objects ([`Scene::with_bvh`]); `None` tests every
    /// object, as chapters 1–7 do. Private with the objects, so that the tree is always
    /// the tree of these shapes: whatever adds or removes an object drops it.
    bvh: Option<Bvh>,
    /// Private: see [`Object`].
    objects: Vec<Object>,
}

/// See [`Scene::diagram_cut`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DiagramCut {
    #[default]
    Row,
    Column,
}

impl Scene {
    /// An empty scene seen from `camera`.
    pub fn new(camera: CameraSettings, sky: Vec3) -> Scene {
        Scene {
            camera,
            objects: Vec::new(),
            lights: Vec::new(),
            ambient: Vec3::ONE,
            sky: Sky::Uniform(sky),
            sphere_formula: SphereFormula::default(),
            diagram_cut: DiagramCut::default(),
            refused: Vec::new(),
            bvh: None,
        }
    }

    /// Adds an object; returns `self` so scenes read as a list. A shape its constructor
    /// refused (`Shape::sphere`, `Shape::plane`), or a material [`Material::check`] refuses,
    /// is left out and the reason kept in [`Scene::refused`].
    pub fn with(
        mut self,
        name: &str,
        shape: impl Into<Result<Shape, GeometryError>>,
        material: Material,
    ) -> Scene {
        self.bvh = None;
        match (shape.into(), material.check()) {
            (Ok(shape), Ok(())) => self.objects.push(Object {
                name: name.to_string(),
                shape,
                material,
            }),
            (Err(e), _) => self.refused.push(format!("object \"{name}\": {e}")),
            (_, Err(e)) => self.refused.push(format!("object \"{name}\": {e}")),
        }
        self
    }

    /// Whether the scene can be traced: nothing was refused while it was built, and every
    /// material and light (whose fields are public, and may have changed since) is still
    /// one the tracer can shade. The reasons, one line, when not.
    pub fn check(&self) -> Result<(), String> {
        let mut reasons = self.refused.clone();
        for o in &self.objects {
            if let Err(e) = o.material.check() {
                reasons.push(format!("object \"{}\": {e}", o.name));
            }
        }
        for (i, light) in self.lights.iter().enumerate() {
            if let Err(e) = crate::light::check(light) {
                reasons.push(format!("light {i}: {e}"));
            }
        }
        if !(self.ambient.is_finite() && self.ambient.min_element() >= 0.0) {
            reasons.push(format!(
                "the ambient light {} is not finite and non-negative",
                self.ambient
            ));
        }
        let (Sky::Uniform(sky) | Sky::Fade { color: sky, .. }) = self.sky;
        if !(sky.is_finite() && sky.min_element() >= 0.0) {
            reasons.push(format!("the sky {sky} is not finite and non-negative"));
        }
        if reasons.is_empty() {
            Ok(())
        } else {
            Err(reasons.join("; "))
        }
    }

    /// The same scene `scale` times larger and moved by `offset`: every shape, light and the
    /// camera. Lights do not fall off with distance, so the picture stays the same; only the
    /// numbers grow (for testing the ray offsets at other scales).
    pub fn scaled_and_moved(mut self, scale: f32, offset: Vec3) -> Scene {
        let map = |p: Vec3| p * scale + offset;
        let objects = std::mem::take(&mut self.objects);
        for mut object in objects {
            if let Some(c) = &mut object.material.checker {
                c.size *= scale;
            }
            let shape = object.shape.scaled_and_moved(scale, offset);
            self = self.with(&object.name, shape, object.material);
        }
        for light in &mut self.lights {
            match light {
                Light::Point(p) => p.position = map(p.position),
                Light::Sphere(l) => {
                    l.center = map(l.center);
                    l.radius *= scale;
                }
                Light::Rect(l) => {
                    l.corner = map(l.corner);
                    l.u *= scale;
                    l.v *= scale;
                }
            }
        }
        self.camera.position = map(self.camera.position);
        self
    }

    /// Adds a point light; one with a position that is not finite, or a colour that is not
    /// finite and non-negative, is left out and the reason kept in [`Scene::refused`].
    pub fn with_light(self, position: Vec3, color: Vec3) -> Scene {
        self.with_area_light(Light::Point(PointLight { position, color }))
    }

    /// This scene with `light` added (chapter 10's area lights, or a point), or the reason
    /// it was refused noted ([`Scene::check`]).
    pub fn with_area_light(mut self, light: Light) -> Scene {
        match crate::light::check(&light) {
            Ok(()) => self.lights.push(light),
            Err(e) => self
                .refused
                .push(format!("light at {}: {e}", light.position())),
        }
        self
    }
}

impl Scene {
    /// The closest hit of `ray` among all objects, with `t` in `range`: through the tree
    /// when the scene has one (chapter 8: the same hit, testing fewer objects), else by
    /// chapter 2's [`Scene::closest_in_list`].
    #[inline]
    pub fn closest_hit(&self, ray: &Ray, range: TRange) -> Option<Hit> {
        debug_assert_unit(ray);
        if let Some(bvh) = self.tree() {
            let (object, t) = bvh.closest(&self.objects, ray, range, self.sphere_formula)?;
            return Some(self.hit_on(ray, object, t));
        }
        self.closest_in_list(ray, range)
    }

    // ANCHOR: closest_hit
    /// The closest hit of `ray` among all objects, with `t` in `range`, testing each.
    pub fn closest_in_list(&self, ray: &Ray, range: TRange) -> Option<Hit> {
        let mut best: Option<(usize, f32)> = None;
        let mut range = range;
        for (index, object) in self.objects.iter().enumerate() {
            if let Some(t) = object.shape.hit_t(ray, range, self.sphere_formula) {
                // A closer hit: only hits nearer than this one can beat it now.
                range = range.until(t);
                best = Some((index, t));
            }
        }
        // Only the winner pays for its normal and an accurate hit point.
        let (object, t) = best?;
        Some(self.hit_on(ray, object, t))
    }
    // ANCHOR_END: closest_hit

    /// *Some* hit of `ray` with `t` in `range`: through the tree when the scene has one
    /// (chapter 8), else by chapter 4's [`Scene::any_in_list`].
    #[inline]
    pub fn any_hit(&self, ray: &Ray, range: TRange) -> Option<(usize, f32)> {
        debug_assert_unit(ray);
        if let Some(bvh) = self.tree() {
            return bvh.any(&self.objects, ray, range, self.sphere_formula);
        }
        self.any_in_list(ray, range)
    }

    // ANCHOR: any_hit
    /// *Some* hit of `ray` with `t` in `range`, not necessarily the closest: enough to know
    /// that something is in the way (shadow rays). It stops at the first object that reports
    /// a hit, and returns that object's index and the hit's `t`.
    pub fn any_in_list(&self, ray: &Ray, range: TRange) -> Option<(usize, f32)> {
        self.objects.iter().enumerate().find_map(|(object, o)| {
            o.shape
                .hit_t(ray, range, self.sphere_formula)
                .map(|t| (object, t))
        })
    }
    // ANCHOR_END: any_hit

    /// Adds each triangle of `mesh` as an object named `name` (chapter 8), smooth when the
    /// mesh has normals at its corners. The mesh comes whole or not at all: if any
    /// triangle is one the tracer cannot use (a corner not finite, no area, an edge too
    /// long), or the mesh has none, nothing of it is added and the reason, naming the
    /// triangle (and its line, for a mesh read from a file), is kept in [`Scene::refused`].
    pub fn with_mesh(mut self, name: &str, mesh: &Mesh, material: Material) -> Scene {
        if mesh.triangles().is_empty() {
            self.refused
                .push(format!("mesh \"{name}\": it has no triangles"));
            return self;
        }
        if let Err(e) = material.check() {
            self.refused.push(format!("mesh \"{name}\": {e}"));
            return self;
        }
        let mut shapes = Vec::with_capacity(mesh.triangles().len());
        for i in 0..mesh.triangles().len() {
            let [a, b, c] = mesh.corners(i);
            let shape = match mesh.corner_normals(i) {
                Some(n) => Triangle::smooth([a, b, c], n).map(Shape::Triangle),
                None => Shape::triangle(a, b, c),
            };
            match shape {
                Ok(shape) => shapes.push(shape),
                Err(e) => {
                    let line = mesh.line_of(i).map(|n| format!(", from line {n}"));
                    self.refused.push(format!(
                        "mesh \"{name}\": triangle {i}{}: {e}",
                        line.unwrap_or_default()
                    ));
                    return self;
                }
            }
        }
        for shape in shapes {
            self = self.with(name, Ok(shape), material);
        }
        self
    }

    /// This scene with a tree of `kind` over its objects (chapter 8); [`BvhKind::None`]
    /// keeps testing every object, counted as the tree counts.
    pub fn with_bvh(mut self, kind: BvhKind) -> Scene {
        self.bvh = Some(Bvh::build(kind, &self.objects));
        self
    }

    /// The tree, if there is one ([`Scene::with_bvh`]); it is always the tree of these
    /// objects, since anything that adds or removes one drops it.
    pub fn tree(&self) -> Option<&Bvh> {
        self.bvh.as_ref()
    }

    /// The objects, in the order they were added (the order ties are broken in).
    pub fn objects(&self) -> &[Object] {
        &self.objects
    }

    /// The objects, to change their names and materials (not their shapes, which a tree
    /// may hold; [`Scene::check`] checks the materials again).
    pub fn objects_mut(&mut self) -> &mut [Object] {
        &mut self.objects
    }

    /// The scene without the objects `keep` says no to (and without its tree, which held
    /// them).
    pub fn retain_objects(mut self, keep: impl FnMut(&Object) -> bool) -> Scene {
        self.objects.retain(keep);
        self.bvh = None;
        self
    }

    /// What was refused while the scene was built, one reason each.
    pub fn refused(&self) -> &[String] {
        &self.refused
    }

    /// The full [`Hit`] of `ray` on object `object` at `t`: the point moved onto the
    /// surface, with its error bound and normal.
    pub fn hit_on(&self, ray: &Ray, object: usize, t: f32) -> Hit {
        let surface = self.objects[object].shape.surface_at(ray, t);
        Hit {
            t,
            point: surface.point,
            normal: surface.shading,
            geometric: surface.normal,
            error: surface.error,
            front_face: ray.dir().dot(surface.normal) < 0.0,
            object,
        }
    }
}

/// Every intersection test takes `t` along a unit direction (a sphere's `t` solves
/// `|o + t·d − c| = r` with `|d| = 1`), so a ray written as a literal with a direction that
/// is not unit length would miss or hit at the wrong `t` without a word. Debug builds
/// (`cargo run`, `cargo test`) say so here; [`Ray::new`] normalises. The band is
/// `||d|² − 1| < 1e-3`: a direction left unnormalised is off by far more (`(1, 1, 0)`: 1),
/// while the rounding that a deep chain of reflections piles up stays far inside it
/// (chapter 7's closed mirror ball, hundreds of bounces deep, reaches `|d| = 1.0000051`).
/// A direction that is zero or not finite is no mistake of length: such a ray hits nothing.
#[inline]
fn debug_assert_unit(ray: &Ray) {
    debug_assert!(
        !ray.dir().is_finite()
            || ray.dir() == Vec3::ZERO
            || (ray.dir().length_squared() - 1.0).abs() < 1e-3,
        "a ray's direction must be unit length (|d| = {}): build rays with Ray::new, \
         which normalises, or normalise the direction of a Ray literal",
        ray.dir().length()
    );
}
