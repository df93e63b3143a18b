//! Ray–plane intersection.
//!
//! A plane through `p₀` with unit normal `n` holds the points with `n·(p − p₀) = 0`. With
//! `p = o + t·d`:
//!
//! ```text
//! t = n·(p₀ − o) / (n·d)
//! ```
//!
//! When `n·d = 0` the ray runs parallel to the plane: no hit — including the ray that lies
//! *in* the plane, which would otherwise give `0/0 = NaN`. A denominator so small that `t`
//! overflows to `±∞` fails the range test, so no infinity escapes either. Planes are
//! two-sided: [`super::Hit::front_face`] tells which side was hit.

use glam::Vec3;

use super::{SurfacePoint, gamma};
use crate::ray::{GeometryError, Ray, TRange, unit};

/// An infinite plane through `point` with unit `normal` (the "outward" side). Build it with
/// [`Plane::new`], which refuses what cannot be traced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    point: Vec3,
    normal: Vec3,
}

impl Plane {
    /// A plane through `point` with normal `normal` (made unit length here), refused when the
    /// point is not finite or the normal has no direction (zero or not finite).
    pub fn new(point: Vec3, normal: Vec3) -> Result<Plane, GeometryError> {
        if !point.is_finite() {
            return Err(GeometryError::PointNotFinite);
        }
        let normal = unit(normal).ok_or(GeometryError::BadDirection)?;
        Ok(Plane { point, normal })
    }

    /// A point on the plane.
    pub fn point(&self) -> Vec3 {
        self.point
    }

    /// The unit normal.
    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    /// The same plane with its point scaled about the origin and moved by `offset`.
    pub fn scaled_and_moved(&self, scale: f32, offset: Vec3) -> Result<Plane, GeometryError> {
        let point = self.point * scale + offset;
        if !point.is_finite() {
            return Err(GeometryError::PointNotFinite);
        }
        // The normal is unit length already: kept as it is, not normalised again.
        Ok(Plane {
            point,
            normal: self.normal,
        })
    }

    /// The point near `p` that is on the plane (`p` moved along `n` by its signed distance),
    /// with its error bound: about seven roundings of numbers no larger than `|p| + |p₀|`,
    /// so γ₇·(max|p| + max|p₀|) per coordinate.
    pub fn surface_at(&self, p: Vec3) -> SurfacePoint {
        let point = p - self.normal * self.normal.dot(p - self.point);
        let size = point.abs().max_element() + self.point.abs().max_element();
        SurfacePoint {
            point,
            normal: self.normal,
            shading: self.normal,
            error: Vec3::splat(gamma(7) * size),
        }
    }

    // ANCHOR: plane_intersect
    /// The `t` of the hit strictly inside `range`, or `None` (parallel rays never hit).
    pub fn hit_t(&self, ray: &Ray, range: TRange) -> Option<f32> {
        // How fast the ray approaches the plane; zero when it runs parallel.
        let denom = self.normal.dot(ray.dir());
        if denom == 0.0 {
            return None;
        }
        // t = n·(p₀ − o) / (n·d).
        let t = self.normal.dot(self.point - ray.origin()) / denom;
        range.surrounds(t).then_some(t)
    }
    // ANCHOR_END: plane_intersect
}
