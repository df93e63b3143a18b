//! Axis-aligned bounding boxes and the slab test (chapter 8).
//!
//! A box is the set of points between `min` and `max` in each coordinate. A ray
//! `o + t·d` is inside the slab `min.x ≤ x ≤ max.x` for `t` between
//! `(min.x − o.x)/d.x` and `(max.x − o.x)/d.x`; it is inside the box where it is inside all
//! three slabs at once: from the largest entry to the smallest exit.
//!
//! **A ray parallel to a slab.** Then `1/d.x = ±∞` and the slab's two distances are `±∞`:
//! both of one sign when the origin is outside the slab (the interval is empty), one of
//! each when it is inside (the interval is everything). An origin exactly on the slab's
//! face gives `0·∞ = NaN` for that face. Such a ray runs *in* the face, inside the closed
//! box, so the NaN must narrow nothing. Two things make sure of it:
//!
//! - which face is the near one is read from the sign of `1/d.x` (for `d.x = −0` it is
//!   `−∞`), not by comparing the two distances: a comparison with a NaN would pick the
//!   wrong one, and the face's partner `±∞` would then close the interval;
//! - the interval is narrowed by `if near > entry { entry = near }` and
//!   `if far < exit { exit = far }`: a comparison with a NaN is false, so a NaN leaves the
//!   interval as it was (the form of pbrt-v4's `Bounds3::IntersectP`).
//!
//! `min`/`max` would not do: glam's `Vec3::min(a, b)` is `if a < b { a } else { b }`, which
//! returns `b` whenever either is a NaN, and an entry of `+∞` (the partner of a NaN on the
//! min face) empties the interval. Chapter 8's tests put rays in every face plane of a tree's
//! boxes, with `+0` and `−0` components, to hold the tree to the list.
//!
//! **Rounding.** Each slab distance is rounded three times (`1/d`, the subtraction and the
//! product), so the computed entry and exit can each be off by a relative γ₃. A ray that
//! grazes a box — through its edge, or a ray whose true entry and exit are equal — can then
//! see `entry > exit` and miss a box that holds the object it should hit. Scaling the exit
//! distance by `1 + 2γ₃` makes the test conservative: it may accept a ray that misses by a
//! hair (which then only costs an object test), never reject one that hits (Ize, *Robust
//! BVH ray traversal*, JCGT 2(2), 2013; pbrt-v4 §6.1.2).

use glam::Vec3;

use super::gamma;
use crate::ray::Ray;

/// A box from `min` to `max`. The empty box has `min = +∞`, `max = −∞`, so that growing
/// it by any point gives that point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::splat(f32::INFINITY),
        max: Vec3::splat(f32::NEG_INFINITY),
    };

    /// The smallest box holding both.
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The smallest box holding this one and `p`.
    pub fn grow(self, p: Vec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    pub fn is_empty(&self) -> bool {
        !(self.min.cmple(self.max).all())
    }

    pub fn center(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// Half the surface area (the SAH compares areas, so the factor 2 does not matter); 0
    /// for the empty box.
    pub fn half_area(&self) -> f32 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.max - self.min;
        e.x * e.y + e.y * e.z + e.z * e.x
    }

    // ANCHOR: slab
    /// The slab test: the `t` at which the ray enters the box, if it meets the box with
    /// some `t` in `(t_min, t_max)`. `inv_dir` is `1/d` per component (computed once per
    /// ray). With `ROBUST` the exit is widened by `1 + 2γ₃`, so no hit is lost to rounding;
    /// without it (to compare) grazing rays can miss.
    pub fn enter<const ROBUST: bool>(
        &self,
        ray: &Ray,
        inv_dir: Vec3,
        t_min: f32,
        t_max: f32,
    ) -> Option<f32> {
        let t0 = (self.min - ray.origin()) * inv_dir;
        let t1 = (self.max - ray.origin()) * inv_dir;
        // The near face by the sign of 1/d (so a NaN distance stays with its own face).
        let negative = inv_dir.cmplt(Vec3::ZERO);
        let near = Vec3::select(negative, t1, t0);
        let far = Vec3::select(negative, t0, t1);
        // Narrowed only by a comparison that holds: a NaN (a ray in a face) narrows nothing.
        let (mut entry, mut exit) = (t_min, t_max);
        for axis in 0..3 {
            if near[axis] > entry {
                entry = near[axis];
            }
            if far[axis] < exit {
                exit = far[axis];
            }
        }
        if ROBUST {
            exit *= 1.0 + 2.0 * gamma(3);
        }
        (entry <= exit).then_some(entry)
    }
    // ANCHOR_END: slab
}
