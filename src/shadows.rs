//! Chapter 4 — shadows: is anything between the point and the light?
//!
//! The course's `inShadow()` traces a *shadow ray* from the hit point towards the light and
//! asks whether it hits anything with `0 < t < t_max`, `t_max` the distance to the light.
//! Unlike a primary ray it does not need the *closest* hit: any hit will do
//! ([`Scene::any_hit`](crate::scene::Scene::any_hit)), so the search stops at the first.
//!
//! Where the shadow ray starts decides whether a surface shadows itself (*shadow acne*):
//! see [`crate::offset`], and the `--offset` option of chapter 4.
//!
//! ## Where it ends
//!
//! `t_max` is the distance to the light, less a relative `1e-4` (the margin pbrt-v4 calls
//! `ShadowEpsilon`)
//! ([`SHADOW_T_MAX_FRACTION`](crate::offset::SHADOW_T_MAX_FRACTION)): a light that sits exactly on a surface (on the floor, on a
//! sphere) must not be hidden by that very surface at `t ≈ t_max`.

use glam::Vec3;

use crate::intersection::Hit;
use crate::offset::spawn_ray_to;
use crate::tracer::Tracer;

impl Tracer<'_> {
    // ANCHOR: in_shadow
    /// The course's `inShadow()`: is the light at `light` hidden from `hit`? One shadow
    /// ray, from the hit point (offset as the settings' `offset` policy says) to the
    /// light; any hit with `t_min < t < t_max` blocks it, the first found will do.
    pub fn in_shadow(&mut self, hit: &Hit, light: Vec3) -> bool {
        let (ray, range) = spawn_ray_to(hit, light, self.settings.offset);
        self.shadow_blocker(hit, light, &ray, range).is_some()
    }
    // ANCHOR_END: in_shadow
}
