//! Chapter 4, the second half — where a ray spawned from a surface starts.
//!
//! The hit point is computed in floating point, so it lies a little above or below the true
//! surface. A shadow ray started exactly there finds the surface it starts on in a large
//! share of cases (21–65 % in chapter 4's re-intersection table), at a tiny `t`, and the
//! point shadows itself: *shadow acne*, a speckle of dark pixels. Three policies ([`OffsetPolicy`]):
//!
//! - `None`: start at the hit point (acne; kept to show it);
//! - `FixedTMin(ε)`: ignore hits closer than a fixed `ε = 1e-4`, as most tutorials do. It
//!   works at the scale it was tuned for; it fails where the point's error exceeds `ε`
//!   (large scenes, far from the origin), and lets rays skip surfaces closer than `ε`
//!   (thin shells);
//! - `ErrorBound` (the default): the hit point is computed on the primitive with a bound on
//!   its error (`Hit::error`), and the ray's origin is pushed along the normal, to the side
//!   the new ray leaves, by exactly that bound, then rounded one ulp further (pbrt-v4
//!   §6.8.6, [`offset_ray_origin`]). The push scales with the point's own error, so it holds
//!   at every scale, and is far smaller than any real gap.
//!
//! The same policy governs every ray spawned from a surface: shadow rays (chapter 4),
//! reflected rays (chapter 5) and refracted rays (chapter 6).

use glam::Vec3;

use crate::intersection::Hit;
use crate::ray::{Ray, TRange};

/// Where rays spawned from a surface start. See the module docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OffsetPolicy {
    /// Start at the hit point itself: shows shadow acne.
    None,
    /// Start at the hit point but ignore hits closer than this `t` (tutorials use 1e-3 to
    /// 1e-5; [`FIXED_T_MIN`] here).
    FixedTMin(f32),
    /// Push the origin off the surface by the hit point's error bound. The default.
    ErrorBound,
}

impl OffsetPolicy {
    /// The name `--offset` takes.
    pub fn name(self) -> &'static str {
        match self {
            OffsetPolicy::None => "none",
            OffsetPolicy::FixedTMin(_) => "fixed",
            OffsetPolicy::ErrorBound => "bound",
        }
    }
}

/// The fixed `t_min` of [`OffsetPolicy::FixedTMin`] as the chapters use it.
pub const FIXED_T_MIN: f32 = 1e-4;

/// A shadow ray ends this fraction of the way to the light (`1 − 1e-4`), so that the surface
/// a light sits on does not hide it.
pub const SHADOW_T_MAX_FRACTION: f32 = 1.0 - 1e-4;

// ANCHOR: offset_ray_origin
/// The origin for a ray leaving `hit` in direction `dir`: the hit point pushed along the
/// surface's normal (its geometric one), to the side `dir` goes, by the point's error bound projected on the normal
/// (`Σ |nᵢ|·errorᵢ`), then each coordinate rounded one ulp further away (pbrt-v4 §6.8.6).
pub fn offset_ray_origin(hit: &Hit, dir: Vec3) -> Vec3 {
    let n = hit.geometric;
    let d = n.abs().dot(hit.error);
    // Push to the side the new ray leaves.
    let offset = if dir.dot(n) < 0.0 { -d * n } else { d * n };
    let p = hit.point + offset;
    // Round away from the surface, so that the rounding of the sum cannot undo the push.
    let away = |p: f32, o: f32| {
        if o > 0.0 {
            p.next_up()
        } else if o < 0.0 {
            p.next_down()
        } else {
            p
        }
    };
    Vec3::new(
        away(p.x, offset.x),
        away(p.y, offset.y),
        away(p.z, offset.z),
    )
}
// ANCHOR_END: offset_ray_origin

/// A ray leaving `hit` in the unit direction `dir` (a reflected or refracted ray), with the
/// range in which its hits count, under `policy`.
pub fn spawn_ray(hit: &Hit, dir: Vec3, policy: OffsetPolicy) -> (Ray, TRange) {
    match policy {
        OffsetPolicy::None => (Ray::from_unit(hit.point, dir), TRange::FORWARD),
        OffsetPolicy::FixedTMin(eps) => (
            Ray::from_unit(hit.point, dir),
            TRange::between(eps, f32::INFINITY),
        ),
        OffsetPolicy::ErrorBound => (
            Ray::from_unit(offset_ray_origin(hit, dir), dir),
            TRange::FORWARD,
        ),
    }
}

/// A ray from `hit` towards `target`, with the range in which a hit is a real blocker
/// (everything short of `target`), under `policy`.
pub fn spawn_ray_to(hit: &Hit, target: Vec3, policy: OffsetPolicy) -> (Ray, TRange) {
    let (origin, t_min) = match policy {
        OffsetPolicy::None => (hit.point, 0.0),
        OffsetPolicy::FixedTMin(eps) => (hit.point, eps),
        OffsetPolicy::ErrorBound => (offset_ray_origin(hit, target - hit.point), 0.0),
    };
    let to_target = target - origin;
    let distance = to_target.length();
    (
        Ray::from_unit(origin, to_target / distance),
        TRange::between(t_min, distance * SHADOW_T_MAX_FRACTION),
    )
}
