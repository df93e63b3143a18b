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
//!   the textbook form is off in `t` by up to 0.7 % (`tests/ch02_intersection.rs`,
//!   `a_camera_just_above_a_huge_sphere_gets_t_right`; docs/numerics.md).
//!
//! Edge cases: an origin inside the sphere has one negative root, so the first root inside
//! `(t_min, t_max)` is taken, not the smaller one; `q = 0` (the ray starts on the sphere and
//! grazes it) is no hit; `Δ < 0` or `Δ = NaN` is no hit.

use glam::Vec3;

use super::{SurfacePoint, gamma};
use crate::ray::{GeometryError, Ray, TRange};

/// A sphere with centre and radius. Build it with [`Sphere::new`], which refuses what
/// cannot be traced; the fields are read-only from outside the crate's geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    center: Vec3,
    radius: f32,
}

/// How near the sphere a ray's origin must be (`|f·f − r²| < r²·NEAR`) for
/// [`Sphere::roots_from_surface`]: anywhere inside, or outside within `(√2 − 1)·r` of the
/// surface. Spawned rays start within a few ulps of it — and for a sphere only a few `f32`
/// spacings across, a few ulps are a good part of its radius, hence the wide band. Rays
/// from farther away keep the closest-approach form, which is right for them; the `f64`
/// textbook form is right for every origin in the band (`c = f·f − r²` is at most `r²`
/// there, so `b² − c` cancels only for lines that barely touch the sphere, and by no more
/// than `f64` has digits to spare for).
const NEAR: f32 = 1.0;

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
    /// A sphere of `radius` around `center`, refused with the reason when the centre is not
    /// finite, the radius is not positive or its square does not fit an `f32` (radius 0,
    /// −0, negative, NaN, below about 1.1e-19 or above about 1.8e19), or the radius is below
    /// the spacing of `f32` numbers at the centre's largest coordinate (then a point of the
    /// surface can round onto the centre, and its normal is 0/0).
    pub fn new(center: Vec3, radius: f32) -> Result<Sphere, GeometryError> {
        if !center.is_finite() {
            return Err(GeometryError::PointNotFinite);
        }
        let r2 = radius * radius;
        if !(radius > 0.0 && (f32::MIN_POSITIVE..f32::INFINITY).contains(&r2)) {
            return Err(GeometryError::BadRadius(radius));
        }
        let largest = center.abs().max_element();
        let spacing = largest.next_up() - largest;
        if radius < spacing {
            return Err(GeometryError::RadiusBelowSpacing { radius, spacing });
        }
        Ok(Sphere { center, radius })
    }

    /// The centre.
    pub fn center(&self) -> Vec3 {
        self.center
    }

    /// The radius (positive).
    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// The same sphere `scale` times larger about the origin and moved by `offset`
    /// (`Scene::scaled_and_moved`), refused as [`Sphere::new`] refuses.
    pub fn scaled_and_moved(&self, scale: f32, offset: Vec3) -> Result<Sphere, GeometryError> {
        Sphere::new(self.center * scale + offset, self.radius * scale)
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
    ///
    /// When `p` has rounded onto the centre (a ray from far away at a sphere only a few
    /// ulps across), `p − c` has no direction; the point is then taken on the side facing
    /// `dir`, the direction of the ray that found it, rather than made NaN.
    pub fn surface_at(&self, p: Vec3, dir: Vec3) -> SurfacePoint {
        let local = p - self.center;
        let local = local * (self.radius / local.length());
        let local = if local.is_finite() {
            local
        } else {
            -dir * self.radius
        };
        let point = self.center + local;
        let normal = local / self.radius;
        SurfacePoint {
            point,
            normal,
            shading: normal,
            error: gamma(5) * local.abs() + gamma(1) * point.abs(),
        }
    }
    // ANCHOR_END: surface_at_sphere

    // ANCHOR: roots_stable
    /// Both roots `t0 ≤ t1` of the quadratic, stable form; `None` if the line misses. A ray
    /// from (nearly) on the surface — every reflected and refracted ray — gets the form that
    /// is accurate for it, every other ray the closest-approach form.
    #[inline]
    pub fn roots_stable(&self, ray: &Ray) -> Option<(f32, f32)> {
        let f = ray.origin() - self.center;
        let b = f.dot(ray.dir());
        let r2 = self.radius * self.radius;
        // A clear miss, the line farther from the centre than rounding can explain (the
        // f32 discriminant is good to a few ε·r² here): most tests end at this line.
        let discriminant = r2 - (f - b * ray.dir()).length_squared();
        if !(discriminant > -16.0 * f32::EPSILON * r2) {
            return None;
        }
        let outside = f.length_squared() - r2;
        if !(outside.abs() < r2 * NEAR) {
            return self.roots_closest_approach(ray);
        }
        // Clearly outside (beyond the f32 error of `outside`, about 3ε·r²) and moving away
        // from the centre: both roots are behind the origin. Every ray leaving the outside
        // of the sphere ends here, without the f64 work.
        if outside > 8.0 * f32::EPSILON * r2 && b > 0.0 {
            return None;
        }
        self.roots_from_surface(ray)
    }
    // ANCHOR_END: roots_stable

    // ANCHOR: roots_closest_approach
    /// Both roots `t0 ≤ t1` from the closest approach (*Ray Tracing Gems* ch. 7); `None` if
    /// the line misses. Right for a ray from anywhere but the sphere's own surface.
    #[inline]
    pub fn roots_closest_approach(&self, ray: &Ray) -> Option<(f32, f32)> {
        // Vector from the centre to the ray origin.
        let f = ray.origin() - self.center;
        // Half the textbook b (a = d·d = 1 for unit d).
        let b = f.dot(ray.dir());
        // Discriminant from the closest approach: Δ = r² − |f − (f·d)d|².
        let closest = f - b * ray.dir();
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
    // ANCHOR_END: roots_closest_approach

    // ANCHOR: roots_from_surface
    /// Both roots for a ray whose origin lies on the sphere, or near it
    /// (`|f·f − r²| < r²`): a ray spawned from a hit.
    ///
    /// The closest-approach discriminant `r² − |f − (f·d)d|²` cancels here: for a chord at
    /// angle θ to the surface the closest approach is `r·cos θ`, so Δ = `r² sin² θ` is the
    /// small difference of two numbers near `r²`, and at θ = 1e-4 the far side's `t` is off
    /// by several per cent. With the origin on the sphere `c = f·f − r²` is nearly zero
    /// instead, so the textbook discriminant `b² − a·c` does not cancel, and the far root is
    /// close to `−2b`. Both `b` and `c` are worked out in `f64` from the `f32` inputs (whose
    /// differences are exact in `f64`): `b = f·d` itself cancels for a grazing chord (`f`
    /// and `d` are nearly perpendicular), by a factor `1/θ` that `f64` has digits to spare
    /// for.
    // Kept out of line, so that the common tests above stay small enough to inline.
    #[inline(never)]
    pub fn roots_from_surface(&self, ray: &Ray) -> Option<(f32, f32)> {
        let f = ray.origin().as_dvec3() - self.center.as_dvec3();
        let d = ray.dir().as_dvec3();
        // a = d·d: 1 to within an ulp or two, but kept, since f64 can tell.
        let (a, b) = (d.dot(d), f.dot(d));
        let c = f.length_squared() - f64::from(self.radius).powi(2);
        let discriminant = b * b - a * c;
        if !(discriminant >= 0.0) {
            return None;
        }
        let q = -(b + discriminant.sqrt().copysign(b));
        if q == 0.0 {
            return None;
        }
        let (t0, t1) = ((c / q) as f32, (q / a) as f32);
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }
    // ANCHOR_END: roots_from_surface

    // ANCHOR: roots_textbook
    /// Both roots `t0 ≤ t1`, textbook form; kept for comparison, not used by default.
    pub fn roots_textbook(&self, ray: &Ray) -> Option<(f32, f32)> {
        let f = ray.origin() - self.center;
        let a = ray.dir().dot(ray.dir());
        let b = 2.0 * f.dot(ray.dir());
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
