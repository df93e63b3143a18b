//! Chapter 2 — ray–object intersection: the shapes.
//!
//! `trace()` in the course starts by finding the first thing a ray hits: every object is
//! asked for its nearest hit with `t` in the open interval `(t_min, t_max)`, and the smallest
//! wins ([`Scene::closest_hit`](crate::scene::Scene::closest_hit)). Each time a hit is found,
//! `t_max` shrinks to it, so later objects only need to beat the best so far. This module is
//! the shapes' side of it: each answers with `t` alone ([`Shape::hit_t`]), and only the
//! winner is asked for its point, normal and error bound ([`Shape::surface_at`]).
//!
//! - [`sphere`]: the quadratic `|o + t·d − c|² = r²`, in the numerically stable form of
//!   Haines, Günther and Akenine-Möller (*Ray Tracing Gems*, ch. 7), with the textbook form
//!   kept beside it for comparison ([`SphereFormula`]).
//! - [`plane`]: `n·(o + t·d − p₀) = 0`, so `t = n·(p₀ − o) / n·d`; no hit when `n·d = 0`.
//! - [`triangle`] (chapter 8): the watertight test of Woop, Benthin and Wald, with
//!   Möller–Trumbore kept to compare; [`aabb`], the boxes a BVH is made of.
//!
//! A [`Hit`] carries the shape's outward normal and whether the ray struck the front
//! (outside) face. Non-finite input never produces a hit: every comparison is written so
//! that `NaN` fails it.

pub mod aabb;
pub mod plane;
pub mod sphere;
pub mod triangle;

use glam::Vec3;

use crate::ray::{GeometryError, Ray, TRange};

pub use aabb::Aabb;
pub use plane::Plane;
pub use sphere::{Sphere, SphereFormula};
pub use triangle::{Triangle, TriangleHit};

/// The closed set of shapes. Adding one means adding a variant and extending each `match`;
/// the compiler lists them (every `match` on `Shape` in the crate names each variant: no
/// `_` arm, no `if let`, no `matches!`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
    Triangle(Triangle),
}

/// A point on a surface, computed on the primitive itself, with a bound on its rounding
/// error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub point: Vec3,
    /// Outward unit normal of the surface itself (the geometric normal).
    pub normal: Vec3,
    /// The outward unit normal to shade with: the same, except on a smooth triangle
    /// (chapter 8), where it is interpolated from the corners' normals.
    pub shading: Vec3,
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
    /// A sphere ([`Sphere::new`]), refused with the reason when it cannot be traced.
    pub fn sphere(center: Vec3, radius: f32) -> Result<Shape, GeometryError> {
        Sphere::new(center, radius).map(Shape::Sphere)
    }

    /// A plane ([`Plane::new`]), refused with the reason when it cannot be traced.
    pub fn plane(point: Vec3, normal: Vec3) -> Result<Shape, GeometryError> {
        Plane::new(point, normal).map(Shape::Plane)
    }

    /// A triangle ([`Triangle::new`]), refused with the reason when it cannot be traced.
    pub fn triangle(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Shape, GeometryError> {
        Triangle::new(p0, p1, p2).map(Shape::Triangle)
    }

    /// A box that holds every point where a ray can hit the shape, or `None` when it is
    /// unbounded (a plane). A sphere's box is widened by a few ulps of its size, so that a
    /// hit rounding puts just outside the exact box is still inside (chapter 8's tree must
    /// find every hit the list does).
    pub fn bounds(&self) -> Option<Aabb> {
        match self {
            Shape::Sphere(s) => {
                let r = s.radius() + (s.center().abs().max_element() + s.radius()) * gamma(4);
                Some(Aabb {
                    min: s.center() - Vec3::splat(r),
                    max: s.center() + Vec3::splat(r),
                })
            }
            Shape::Plane(_) => None,
            Shape::Triangle(t) => {
                let [a, b, c] = t.corners();
                Some(Aabb::EMPTY.grow(a).grow(b).grow(c))
            }
        }
    }

    /// The same shape `scale` times larger about the origin and moved by `offset`.
    pub fn scaled_and_moved(&self, scale: f32, offset: Vec3) -> Result<Shape, GeometryError> {
        match self {
            Shape::Sphere(s) => s.scaled_and_moved(scale, offset).map(Shape::Sphere),
            Shape::Plane(p) => p.scaled_and_moved(scale, offset).map(Shape::Plane),
            Shape::Triangle(t) => t.scaled_and_moved(scale, offset).map(Shape::Triangle),
        }
    }

    /// Only the `t` of the nearest hit in `range` (no normal): the searches' inner loop.
    pub fn hit_t(&self, ray: &Ray, range: TRange, formula: SphereFormula) -> Option<f32> {
        match self {
            Shape::Sphere(s) => s.hit_t(ray, range, formula),
            Shape::Plane(p) => p.hit_t(ray, range),
            Shape::Triangle(t) => t.hit(ray, range).map(|h| h.t),
        }
    }

    /// The surface point where `ray` meets the shape at `t`, moved onto the surface and with
    /// its error bound (see [`Sphere::surface_at`], [`Plane::surface_at`]).
    pub fn surface_at(&self, ray: &Ray, t: f32) -> SurfacePoint {
        match self {
            Shape::Sphere(s) => s.surface_at(ray.at(t), ray.dir()),
            Shape::Plane(p) => p.surface_at(ray.at(t)),
            Shape::Triangle(tri) => tri.surface_at(ray, t),
        }
    }
}

/// A list of shapes is what a tree is built over ([`crate::bvh::Bvh::build`]), as a list
/// of the scene's objects is.
impl AsRef<Shape> for Shape {
    fn as_ref(&self) -> &Shape {
        self
    }
}

/// A shape already built is a shape that was not refused: so that `Scene::with` takes a
/// `Shape` as well as what `Shape::sphere` and `Shape::plane` return.
impl From<Shape> for Result<Shape, GeometryError> {
    fn from(shape: Shape) -> Self {
        Ok(shape)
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
    /// The shape's **outward** unit normal, whichever side the ray came from: the one to
    /// shade, reflect and refract with. On a smooth triangle (chapter 8) it is interpolated
    /// from the corners' normals, and differs a little from [`Hit::geometric`].
    pub normal: Vec3,
    /// The outward normal of the surface itself: which side was hit, and where spawned rays
    /// start (chapter 4), go by it. The same as `normal` except on a smooth triangle.
    pub geometric: Vec3,
    /// Bound on the rounding error of each coordinate of `point`.
    pub error: Vec3,
    /// `true` when the ray hit the outside of the surface (`d·n < 0`), `false` when it hit
    /// it from inside (a ray leaving a sphere) or the back of a plane.
    pub front_face: bool,
    /// Index of the object in [`Scene::objects`](crate::scene::Scene::objects).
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
