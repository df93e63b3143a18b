//! Ray–sphere intersection, stable and textbook.
//!
//! Points on the sphere satisfy `|p − c|² = r²`. With `p = o + t·d`, `f = o − c` and unit
//! `d` this is the quadratic
//!
//! ```text
//! t² + 2(f·d) t + (f·f − r²) = 0,     t = −b ± √Δ,  b = f·d,  Δ = b² − (f·f − r²)
//! ```
//!
//! **Textbook form** ([`SphereFormula::Textbook`]): `a = d·d`, `b = 2 f·d`, `c = f·f − r²`,
//! `t = (−b ± √(b² − 4ac)) / 2a`. When the sphere is far away or small, `b²` and `4ac` are
//! both huge and nearly equal: their difference cancels catastrophically, and rays that
//! miss are reported as hits and the other way round. `−b ± √…` cancels again for the near
//! root.
//!
//! **Stable form** ([`SphereFormula::Stable`], the default; *Ray Tracing Gems* ch. 7):
//! - `Δ = r² − |f − (f·d)d|²`: `f − (f·d)d` is the vector from the centre to the ray's
//!   closest approach, so `Δ` subtracts two numbers of size `r²`, not of size `|f|²`;
//! - the root that does not cancel, `q = −(b + sign(b)√Δ)`, and the other from the product
//!   of the roots: `t₀ = c / q`, `t₁ = q`;
//! - `c = f·f − r²` in `f64`: with the camera just above a huge sphere (radius 1e5, height 1)
//!   every pure-`f32` form is about 1 % off in `t` (the workbook's hard-case catalogue).
//!
//! Edge cases: an origin inside the sphere has one negative root, so the first root inside
//! `(t_min, t_max)` is taken, not the smaller one; `q = 0` (the ray starts on the sphere and
//! grazes it) is no hit; `Δ < 0` or `Δ = NaN` is no hit.

use glam::Vec3;

use super::{SurfacePoint, gamma};
use crate::ray::{Ray, TRange};

/// A sphere with centre and radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub center: Vec3,
    /// Must be positive.
    pub radius: f32,
}

/// Which way to solve the ray–sphere quadratic. Kept as a setting so that the two can be
/// compared on the same scene (`Scene::sphere_formula`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SphereFormula {
    /// Haines et al., *Ray Tracing Gems* ch. 7. Used everywhere by default.
    #[default]
    Stable,
    /// `(−b ± √(b² − 4ac)) / 2a`, as most textbooks write it.
    Textbook,
}

impl Sphere {
    pub fn new(center: Vec3, radius: f32) -> Sphere {
        Sphere { center, radius }
    }

    /// Only the `t` of the nearest hit in `range`: what the closest-hit and any-hit searches
    /// need of every candidate (the winner's normal is worked out once, afterwards).
    pub fn hit_t(&self, ray: &Ray, range: TRange, formula: SphereFormula) -> Option<f32> {
        let roots = match formula {
            SphereFormula::Stable => self.roots_stable(ray),
            SphereFormula::Textbook => self.roots_textbook(ray),
        };
        let (t0, t1) = roots?;
        // The first root inside the range: t0 when in front, t1 when the origin is inside.
        if range.surrounds(t0) {
            Some(t0)
        } else if range.surrounds(t1) {
            Some(t1)
        } else {
            None
        }
    }

    // ANCHOR: surface_at_sphere
    /// The point near `p` that is on the sphere, with its error bound (pbrt-v4 §6.8.5).
    ///
    /// `o + t·d` is off the sphere by the error of `t`, which grows with the distance from
    /// the ray's origin. Re-projecting, `c + r·(p − c)/|p − c|`, leaves only the error of a
    /// few roundings of the point relative to the centre: at most γ₅·|p − c| per coordinate,
    /// plus half an ulp of each world coordinate for adding `c` back.
    pub fn surface_at(&self, p: Vec3) -> SurfacePoint {
        let local = p - self.center;
        let local = local * (self.radius / local.length());
        let point = self.center + local;
        SurfacePoint {
            point,
            normal: local / self.radius,
            error: gamma(5) * local.abs() + gamma(1) * point.abs(),
        }
    }
    // ANCHOR_END: surface_at_sphere

    // ANCHOR: roots_stable
    /// Both roots `t0 ≤ t1` of the quadratic, stable form; `None` if the line misses.
    pub fn roots_stable(&self, ray: &Ray) -> Option<(f32, f32)> {
        // Vector from the centre to the ray origin.
        let f = ray.origin - self.center;
        // Half the textbook b (a = d·d = 1 for unit d).
        let b = f.dot(ray.dir);
        // Discriminant from the closest approach: Δ = r² − |f − (f·d)d|².
        let closest = f - b * ray.dir;
        let r2 = self.radius * self.radius;
        let discriminant = r2 - closest.length_squared();
        if !(discriminant >= 0.0) {
            return None; // the line passes the sphere by (or the input is NaN)
        }
        // c = f·f − r², in f64 to keep the near root of a huge sphere accurate.
        let c = (f.as_dvec3().length_squared() - f64::from(self.radius).powi(2)) as f32;
        // The root that does not cancel, then the other from t0·t1 = c.
        let q = -(b + discriminant.sqrt().copysign(b));
        if q == 0.0 {
            return None; // origin on the sphere, ray tangent: the only contact is t = 0
        }
        let (t0, t1) = (c / q, q);
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }
    // ANCHOR_END: roots_stable

    // ANCHOR: roots_textbook
    /// Both roots `t0 ≤ t1`, textbook form; kept for comparison, not used by default.
    pub fn roots_textbook(&self, ray: &Ray) -> Option<(f32, f32)> {
        let f = ray.origin - self.center;
        let a = ray.dir.dot(ray.dir);
        let b = 2.0 * f.dot(ray.dir);
        let c = f.dot(f) - self.radius * self.radius;
        let discriminant = b * b - 4.0 * a * c;
        if !(discriminant >= 0.0) {
            return None;
        }
        let root = discriminant.sqrt();
        Some(((-b - root) / (2.0 * a), (-b + root) / (2.0 * a)))
    }
    // ANCHOR_END: roots_textbook
}
