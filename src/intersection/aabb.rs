//! Axis-aligned bounding boxes and the slab test (chapter 8).
//!
//! A box is the set of points between `min` and `max` in each coordinate. A ray
//! `o + t·d` is inside the slab `min.x ≤ x ≤ max.x` for `t` between
//! `(min.x − o.x)/d.x` and `(max.x − o.x)/d.x`; it is inside the box where it is inside all
//! three slabs at once: from the largest entry to the smallest exit. When the ray runs
//! parallel to a slab, `1/d.x = ±∞` and the slab's interval is all or nothing (IEEE gives
//! `±∞`; an origin exactly on the slab's face gives `0·∞ = NaN`, which the comparisons
//! below treat as "no narrowing").
//!
//! **Rounding.** Each slab distance is rounded twice (a subtraction and a product), so the
//! computed entry and exit can each be off by a relative γ₃-ish amount. A ray that grazes a
//! box — through its edge, or a ray whose true entry and exit are equal — can then see
//! `entry > exit` and miss a box that holds the object it should hit. Scaling the exit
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
        let t0 = (self.min - ray.origin) * inv_dir;
        let t1 = (self.max - ray.origin) * inv_dir;
        let near = t0.min(t1);
        let far = t0.max(t1);
        // `max`/`min` of glam ignore a NaN operand in favour of the other (IEEE minNum),
        // so a slab the origin lies exactly in does not narrow the interval.
        let entry = near.max_element().max(t_min);
        let mut exit = far.min_element().min(t_max);
        if ROBUST {
            exit *= 1.0 + 2.0 * gamma(3);
        }
        (entry <= exit).then_some(entry)
    }
    // ANCHOR_END: slab
}
