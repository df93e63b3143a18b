//! Chapter 2 — ray–object intersection and the closest hit.
//!
//! `trace()` in the course starts by finding the first thing a ray hits: every object is
//! asked for its nearest hit with `t` in the open interval `(t_min, t_max)`, and the smallest
//! wins. Each time a hit is found, `t_max` shrinks to it, so later objects only need to beat
//! the best so far.
//!
//! - [`sphere`]: the quadratic `|o + t·d − c|² = r²`, in the numerically stable form of
//!   Haines, Günther and Akenine-Möller (*Ray Tracing Gems*, ch. 7), with the textbook form
//!   kept beside it for comparison ([`SphereFormula`]).
//! - [`plane`]: `n·(o + t·d − p₀) = 0`, so `t = n·(p₀ − o) / n·d`; no hit when `n·d = 0`.
//!
//! A [`Hit`] carries the shape's outward normal and whether the ray struck the front
//! (outside) face. Non-finite input never produces a hit: every comparison is written so
//! that `NaN` fails it.

pub mod plane;
pub mod sphere;

use glam::Vec3;

use crate::ray::{Ray, RayKind, TRange};
use crate::raylog::TraceContext;
use crate::scene::Scene;

pub use plane::Plane;
pub use sphere::{Sphere, SphereFormula};

/// The closed set of shapes. Adding one means adding a variant and extending each `match`;
/// the compiler lists them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
}

/// What a shape reports: where along the ray, and its outward normal there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeHit {
    pub t: f32,
    /// Outward unit normal at the hit point.
    pub normal: Vec3,
}

/// A point on a surface, computed on the primitive itself, with a bound on its rounding
/// error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub point: Vec3,
    /// Outward unit normal.
    pub normal: Vec3,
    /// A bound on the absolute rounding error of each coordinate of `point`: the true
    /// surface point lies within `point ± error`. Chapter 4 offsets new rays by it.
    pub error: Vec3,
}

/// γₙ = n·u / (1 − n·u), with u = 2⁻²⁴ the unit roundoff of f32: the relative error bound of
/// n successive roundings (Higham; pbrt-v4 §6.8).
pub fn gamma(n: u32) -> f32 {
    let nu = n as f32 * (f32::EPSILON * 0.5);
    nu / (1.0 - nu)
}

impl Shape {
    /// The nearest hit with `t` strictly inside `range`, or `None`.
    pub fn intersect(&self, ray: &Ray, range: TRange, formula: SphereFormula) -> Option<ShapeHit> {
        match self {
            Shape::Sphere(s) => s.intersect(ray, range, formula),
            Shape::Plane(p) => p.intersect(ray, range),
        }
    }

    /// Only the `t` of the nearest hit in `range` (no normal): the searches' inner loop.
    pub fn hit_t(&self, ray: &Ray, range: TRange, formula: SphereFormula) -> Option<f32> {
        match self {
            Shape::Sphere(s) => s.hit_t(ray, range, formula),
            Shape::Plane(p) => p.hit_t(ray, range),
        }
    }

    /// The surface point where `ray` meets the shape at `t`, moved onto the surface and with
    /// its error bound (see [`Sphere::surface_at`], [`Plane::surface_at`]).
    pub fn surface_at(&self, ray: &Ray, t: f32) -> SurfacePoint {
        match self {
            Shape::Sphere(s) => s.surface_at(ray.at(t)),
            Shape::Plane(p) => p.surface_at(ray.at(t)),
        }
    }
}

/// The closest hit of a ray in a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Ray parameter of the hit: the point is `o + t·d`.
    pub t: f32,
    /// The hit point, computed on the primitive (not just `o + t·d`; see
    /// [`Shape::surface_at`]).
    pub point: Vec3,
    /// The shape's **outward** unit normal, whichever side the ray came from.
    pub normal: Vec3,
    /// Bound on the rounding error of each coordinate of `point`.
    pub error: Vec3,
    /// `true` when the ray hit the outside of the surface (`d·n < 0`), `false` when it hit
    /// it from inside (a ray leaving a sphere) or the back of a plane.
    pub front_face: bool,
    /// Index of the object in [`Scene::objects`].
    pub object: usize,
}

impl Hit {
    /// The normal turned to face the incoming ray: `n` on the front face, `−n` on the back.
    pub fn facing_normal(&self) -> Vec3 {
        if self.front_face {
            self.normal
        } else {
            -self.normal
        }
    }
}

// ANCHOR: closest_hit
/// The closest hit of `ray` among all objects of `scene`, with `t` in `range`.
pub fn closest_hit(scene: &Scene, ray: &Ray, range: TRange) -> Option<Hit> {
    let mut best: Option<(usize, f32)> = None;
    let mut range = range;
    for (index, object) in scene.objects.iter().enumerate() {
        if let Some(t) = object.shape.hit_t(ray, range, scene.sphere_formula) {
            // A closer hit: only hits nearer than this one can beat it now.
            range.max = t;
            best = Some((index, t));
        }
    }
    let (object, t) = best?;
    // Only the winner pays for its normal and an accurate hit point.
    let surface = scene.objects[object].shape.surface_at(ray, t);
    Some(Hit {
        t,
        point: surface.point,
        normal: surface.normal,
        error: surface.error,
        front_face: ray.dir.dot(surface.normal) < 0.0,
        object,
    })
}
// ANCHOR_END: closest_hit

// ANCHOR: any_hit
/// *Some* hit of `ray` with `t` in `range`, not necessarily the closest: enough to know that
/// something is in the way (shadow rays). It stops at the first object that reports a hit,
/// and returns that object's index and the hit's `t`.
pub fn any_hit(scene: &Scene, ray: &Ray, range: TRange) -> Option<(usize, f32)> {
    scene.objects.iter().enumerate().find_map(|(object, o)| {
        o.shape
            .hit_t(ray, range, scene.sphere_formula)
            .map(|t| (object, t))
    })
}
// ANCHOR_END: any_hit

/// The full [`Hit`] of `ray` on object `object` at `t` (for logs and diagrams).
pub fn hit_on(scene: &Scene, ray: &Ray, object: usize, t: f32) -> Hit {
    let surface = scene.objects[object].shape.surface_at(ray, t);
    Hit {
        t,
        point: surface.point,
        normal: surface.normal,
        error: surface.error,
        front_face: ray.dir.dot(surface.normal) < 0.0,
        object,
    }
}

// ANCHOR: trace_first_hit
/// Chapter 2's `trace()`: follow a primary ray to its first hit and show *which object* it
/// hit and *how the surface faces the eye*: the object's colour, darkened by the cosine
/// between the normal and the ray (`|n·d|`, 1 where the surface faces the eye, 0 at the
/// silhouette). A ray that hits nothing gets the scene's sky colour.
pub fn trace_first_hit(scene: &Scene, ray: &Ray, ctx: &mut TraceContext) -> Vec3 {
    let hit = closest_hit(scene, ray, TRange::FORWARD);
    ctx.record(
        RayKind::Primary,
        0,
        None,
        ray,
        TRange::FORWARD,
        hit.as_ref(),
    );
    match hit {
        Some(hit) => {
            let facing = ray.dir.dot(hit.normal).abs();
            scene.objects[hit.object].material.color * (0.25 + 0.75 * facing)
        }
        None => scene.sky,
    }
}
// ANCHOR_END: trace_first_hit
