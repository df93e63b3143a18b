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

use crate::intersection::{Hit, Shape};
use crate::offset::spawn_ray_to;
use crate::ray::{Ray, TRange};
use crate::tracer::Tracer;

impl Tracer<'_> {
    // ANCHOR: in_shadow
    /// The course's `inShadow()`: is the light at `light` hidden from `hit`? One shadow
    /// ray, from the hit point (offset as the settings' `offset` policy says) to the
    /// light; any hit with `t_min < t < t_max` blocks it.
    pub fn in_shadow(&mut self, hit: &Hit, light: Vec3) -> bool {
        let (ray, range) = spawn_ray_to(hit, light, self.settings.offset);
        let blocker = self.scene.any_hit(&ray, range);
        self.note_shadow_ray(hit, &ray, range, blocker);
        blocker.is_some()
    }
    // ANCHOR_END: in_shadow

    /// Counts and logs a shadow ray. A shadow ray blocked by the very object it starts on is
    /// counted as *acne* (`TraceLog::self_occluded`) when that cannot really happen: a line
    /// meets a plane (or a triangle) only once, and a ray leaving the *outside* of a sphere (a front-face
    /// hit) cannot meet the sphere again. From the inside of a sphere (a back-face hit,
    /// inside glass) the far wall really can be in the way, so that is not counted.
    #[inline]
    fn note_shadow_ray(
        &mut self,
        hit: &Hit,
        ray: &Ray,
        range: TRange,
        blocker: Option<(usize, f32)>,
    ) {
        // Whether the ray's own surface is in its way, asked of that surface itself: which
        // blocker `any_hit` reports first depends on the order it tries objects in (a
        // BVH's differs from the list's), and the acne count must not.
        // (A ray that heads into its own surface, as a shadow ray from a smooth triangle
        // can, towards a light the shading normal faces and the surface does not, really
        // is blocked by it: not acne.)
        if let Some((blocker, _)) = blocker {
            let own = &self.scene.objects()[hit.object].shape();
            let outward = if hit.front_face {
                hit.geometric
            } else {
                -hit.geometric
            };
            let impossible = ray.dir.dot(outward) > 0.0
                && match own {
                    Shape::Plane(_) | Shape::Triangle(_) => true,
                    Shape::Sphere(_) => hit.front_face,
                };
            let formula = self.scene.sphere_formula;
            // When the blocker found is the surface itself, that is the answer already.
            let self_hit =
                impossible && (blocker == hit.object || own.hit_t(ray, range, formula).is_some());
            self.log.self_occluded += u64::from(self_hit);
        }
        let scene = self.scene;
        self.log.shadow_ray(ray, range, blocker, |object, t| {
            scene.hit_on(ray, object, t)
        });
    }
}
