//! Ray–triangle intersection, watertight (chapter 8).
//!
//! A mesh is many triangles that share edges and corners. A ray aimed exactly at a shared
//! edge must hit one of the two triangles (or both), never neither: a miss there is a
//! *hole*, a pixel of sky inside a closed glass ball. [`Triangle::hit`] is the watertight
//! test of Woop, Benthin and Wald (*Watertight ray/triangle intersection*, JCGT 2(1), 2013):
//!
//! 1. move the triangle so that the ray starts at the origin, and rename the axes so that
//!    the ray's largest component is `z`;
//! 2. shear the triangle so that the ray points straight along `z`: now the question is in
//!    2-D, whether the origin lies inside the projected triangle;
//! 3. answer it with the three edge functions `eᵢ = aₓb_y − a_yb_ₓ` of the projected corners.
//!    The ray is inside when all three have one sign.
//!
//! The edge function of an edge depends on its two corners only, computed the same way by
//! both triangles that share it (a product is the same whichever way round, and `x − y` is
//! exactly `−(y − x)`): the two triangles see exactly opposite values, so no ray passes
//! between them. When an edge function is exactly 0 it is recomputed in f64, where the
//! products are exact, so the sign of a ray exactly on an edge is right too. The barycentric
//! coordinates come for free, `bᵢ = eᵢ / (e₀ + e₁ + e₂)`.
//!
//! [`moller_trumbore`] is the textbook test (Möller and Trumbore 1997), kept to compare:
//! it computes each triangle's edge tests from its own first corner, so two neighbours round
//! differently along their shared edge, and some rays there miss both
//! (`tests/ch08_acceleration.rs` counts them).

use glam::{DVec2, Vec3};

use super::{SurfacePoint, gamma};
use crate::ray::{GeometryError, Ray, TRange};

/// A triangle with corners `p[0]`, `p[1]`, `p[2]`; its outward side is the one from which
/// the corners run anticlockwise (`(p₁ − p₀) × (p₂ − p₀)` points out). A *smooth* triangle
/// also has a normal at each corner, which [`Triangle::surface_at`] interpolates with the
/// barycentrics for shading: a mesh of flat triangles then shades as the curved surface
/// it stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    p: [Vec3; 3],
    normal: Vec3,
    corner_normals: Option<[Vec3; 3]>,
}

/// Where a ray meets a triangle: `t` and the barycentric coordinates, the weights of the
/// three corners (`b[0] + b[1] + b[2] = 1`, each in `[0, 1]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHit {
    pub t: f32,
    pub b: [f32; 3],
}

impl Triangle {
    /// The triangle with these corners, refused when a corner is not finite, an edge is
    /// longer than `f32` holds, or the triangle has no area (its normal cannot be found).
    ///
    /// The normal is the cross product of two edges, made unit length. Where its squared
    /// length is not a normal `f32` (legs below about 3e-10 or above about 4e9), the edges
    /// are first each divided by their largest component: unscaled, legs of 1e-12 give a
    /// squared length that underflows to 0, legs of 5e9 one that overflows, and legs of
    /// 1e-11 a normal of length 1.0097. So any triangle whose edges `f32` can hold gets a
    /// unit normal, and an ordinary one the plain normal, bit for bit.
    pub fn new(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Triangle, GeometryError> {
        if !(p0.is_finite() && p1.is_finite() && p2.is_finite()) {
            return Err(GeometryError::PointNotFinite);
        }
        let (e1, e2) = (p1 - p0, p2 - p0);
        if !(e1.is_finite() && e2.is_finite() && (p2 - p1).is_finite()) {
            return Err(GeometryError::EdgeTooLong);
        }
        let scaled = |e: Vec3| {
            let largest = e.abs().max_element();
            if largest > 0.0 { e / largest } else { e }
        };
        let n = e1.cross(e2);
        let normal = if (f32::MIN_POSITIVE..f32::INFINITY).contains(&n.length_squared()) {
            n.normalize()
        } else {
            crate::ray::unit(scaled(e1).cross(scaled(e2))).ok_or(GeometryError::NoArea)?
        };
        Ok(Triangle {
            p: [p0, p1, p2],
            normal,
            corner_normals: None,
        })
    }

    /// A smooth triangle: these corners, and these normals at them (made unit length),
    /// refused when a normal has no direction.
    pub fn smooth(p: [Vec3; 3], normals: [Vec3; 3]) -> Result<Triangle, GeometryError> {
        let mut t = Triangle::new(p[0], p[1], p[2])?;
        let mut unit = [Vec3::ZERO; 3];
        for (u, n) in unit.iter_mut().zip(normals) {
            *u = crate::ray::unit(n).ok_or(GeometryError::BadDirection)?;
        }
        t.corner_normals = Some(unit);
        Ok(t)
    }

    /// The corners' normals of a smooth triangle.
    pub fn corner_normals(&self) -> Option<[Vec3; 3]> {
        self.corner_normals
    }

    /// The three corners.
    pub fn corners(&self) -> [Vec3; 3] {
        self.p
    }

    /// The outward unit normal.
    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    /// The same triangle scaled about the origin and moved by `offset`.
    pub fn scaled_and_moved(&self, scale: f32, offset: Vec3) -> Result<Triangle, GeometryError> {
        let p = self.p.map(|p| p * scale + offset);
        match self.corner_normals {
            None => Triangle::new(p[0], p[1], p[2]),
            Some(n) => Triangle::smooth(p, n),
        }
    }

    // ANCHOR: triangle_hit
    /// The watertight test: `t` strictly inside `range` and the barycentrics, or `None`.
    pub fn hit(&self, ray: &Ray, range: TRange) -> Option<TriangleHit> {
        // 1. The triangle relative to the ray's origin, axes renamed so that z is the ray's
        //    largest component (so that the shear below divides by the largest number).
        let d = ray.dir();
        //    (x, y, z) ← (v[kz + 1], v[kz + 2], v[kz]), indices mod 3, as swizzles.
        let kz = d.abs().max_position();
        let permute = |v: Vec3| match kz {
            0 => Vec3::new(v.y, v.z, v.x),
            1 => Vec3::new(v.z, v.x, v.y),
            _ => v,
        };
        let d = permute(d);
        let [a, b, c] = self.p.map(|p| permute(p - ray.origin()));
        // 2. Shear so that the ray runs along z: a corner's (x, y) moves by −(d_x, d_y)/d_z
        //    per unit of its z.
        let (sx, sy, sz) = (-d.x / d.z, -d.y / d.z, 1.0 / d.z);
        let shear = |p: Vec3| Vec3::new(p.x + sx * p.z, p.y + sy * p.z, p.z * sz);
        let (a, b, c) = (shear(a), shear(b), shear(c));
        // 3. The edge functions: twice the signed area of the origin with each edge.
        let mut e = [edge(b, c), edge(c, a), edge(a, b)];
        if e.contains(&0.0) {
            // On an edge, or nearly: in f64 the products of f32 numbers are exact.
            e = [edge_f64(b, c), edge_f64(c, a), edge_f64(a, b)];
        }
        let inside = (e[0] >= 0.0 && e[1] >= 0.0 && e[2] >= 0.0)
            || (e[0] <= 0.0 && e[1] <= 0.0 && e[2] <= 0.0);
        let det = e[0] + e[1] + e[2];
        if !inside || det == 0.0 {
            return None;
        }
        // t, interpolated from the corners' distances along the ray; a hit only where t is
        // larger than its own rounding error (so a ray leaving the surface never meets it).
        let t = (e[0] * a.z + e[1] * b.z + e[2] * c.z) / det;
        if !(range.surrounds(t) && t > t_error(&[a, b, c], e, det)) {
            return None;
        }
        Some(TriangleHit {
            t,
            b: e.map(|ei| ei / det),
        })
    }
    // ANCHOR_END: triangle_hit

    /// The point where `ray` meets the triangle at `t`, from the barycentrics, with its error
    /// bound γ₇·Σ|bᵢpᵢ| (pbrt-v4 §6.8.5; `docs/numerics.md`).
    pub fn surface_at(&self, ray: &Ray, t: f32) -> SurfacePoint {
        let Some(h) = self.hit(ray, TRange::ALL) else {
            // Not reached for a t the test itself gave; a loose bound just in case.
            let point = ray.at(t);
            return SurfacePoint {
                point,
                normal: self.normal,
                shading: self.normal,
                error: Vec3::splat(gamma(16) * point.abs().max_element().max(1.0)),
            };
        };
        let [b0, b1, b2] = h.b;
        let [p0, p1, p2] = self.p;
        let point = b0 * p0 + b1 * p1 + b2 * p2;
        let sum = (b0 * p0).abs() + (b1 * p1).abs() + (b2 * p2).abs();
        SurfacePoint {
            point,
            normal: self.normal,
            shading: self.shading_normal(h.b),
            error: gamma(7) * sum,
        }
    }

    /// The normal to shade with at barycentrics `b`: the corners' normals weighted by `b`,
    /// turned to the outward side if the interpolation crossed over; the triangle's own
    /// normal for a flat triangle.
    pub fn shading_normal(&self, b: [f32; 3]) -> Vec3 {
        let Some(n) = self.corner_normals else {
            return self.normal;
        };
        let s = (b[0] * n[0] + b[1] * n[1] + b[2] * n[2])
            .try_normalize()
            .unwrap_or(self.normal);
        if s.dot(self.normal) < 0.0 { -s } else { s }
    }
}

/// A bound on the rounding error of the `t` the test computes from the sheared corners
/// `p` and edge functions `e` (pbrt-v4 §6.5.3, from the error of each step): a `t` below
/// it may really be zero or negative, as for a ray that starts on the triangle and leaves
/// it.
fn t_error(p: &[Vec3; 3], e: [f32; 3], det: f32) -> f32 {
    let max = |f: fn(Vec3) -> f32| p.iter().map(|&v| f(v).abs()).fold(0.0, f32::max);
    let (max_x, max_y, max_z) = (max(|v| v.x), max(|v| v.y), max(|v| v.z));
    let delta_z = gamma(3) * max_z;
    let delta_x = gamma(5) * (max_x + max_z);
    let delta_y = gamma(5) * (max_y + max_z);
    let delta_e = 2.0 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
    let max_e = e.iter().fold(0.0f32, |m, v| m.max(v.abs()));
    3.0 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) / det.abs()
}

/// The edge function of the projected corners `p`, `q`: `pₓq_y − p_yqₓ`, twice the signed
/// area of the triangle (origin, p, q).
fn edge(p: Vec3, q: Vec3) -> f32 {
    p.x * q.y - p.y * q.x
}

/// [`edge`] in f64, where the two products are exact, so the sign is the true one.
fn edge_f64(p: Vec3, q: Vec3) -> f32 {
    let (p, q) = (
        DVec2::new(p.x.into(), p.y.into()),
        DVec2::new(q.x.into(), q.y.into()),
    );
    let exact = p.x * q.y - p.y * q.x;
    let rounded = exact as f32;
    if rounded == 0.0 && exact != 0.0 {
        // Too small for f32: keep its sign, which is all the inside test asks of it.
        let tiny = f32::from_bits(1);
        return if exact < 0.0 { -tiny } else { tiny };
    }
    rounded
}

/// The Möller–Trumbore test (1997), the textbook one, to compare: `t` strictly inside
/// `range`, or `None`. Not watertight (see the module's introduction).
pub fn moller_trumbore(tri: &Triangle, ray: &Ray, range: TRange) -> Option<f32> {
    let [p0, p1, p2] = tri.p;
    let (e1, e2) = (p1 - p0, p2 - p0);
    let pv = ray.dir().cross(e2);
    let det = e1.dot(pv);
    if det == 0.0 {
        return None;
    }
    let inv = 1.0 / det;
    let s = ray.origin() - p0;
    let u = s.dot(pv) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let qv = s.cross(e1);
    let v = ray.dir().dot(qv) * inv;
    if !(v >= 0.0 && u + v <= 1.0) {
        return None;
    }
    let t = e2.dot(qv) * inv;
    range.surrounds(t).then_some(t)
}
