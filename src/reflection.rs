//! Chapter 5 — the recursive `trace()`: reflected rays, their weights, and a fixed depth.
//! Chapter 6 adds the refracted ray to the same function.
//!
//! The course's `trace()` finds the first hit, calls `directIllumination()`, then calls
//! `trace()` again for the reflected and the refracted ray, and weights the colours
//! together (Whitted 1980):
//!
//! ```text
//! colour = local + k_r · trace(reflected ray) + k_t · trace(refracted ray)
//! ```
//!
//! `local` is [`direct_illumination`](Tracer::direct_illumination) at the hit, `k_r` the material's mirror colour (plus
//! the Fresnel reflectance for glass), `k_t` its transmission times `1 − R`. Each ray also
//! carries its *weight*, the product of the `k`s along its path from the eye: how much it
//! can still add to the pixel (chapter 7 stops when that is too little).
//!
//! ## The reflected direction
//!
//! The course writes the mirror direction as `r = 2(n·l)n − l`, with `l` pointing *away*
//! from the surface. For an incoming ray of direction `d`, `l = −d`, and the same formula
//! reads `r = d − 2(d·n)n`. One function, [`reflect`], serves both: the highlight of
//! chapter 3 (with `l` towards the light) and the mirror ray here (with `l = −d`).
//!
//! ## Stopping (chapter 7)
//!
//! The course gives three rules, and `trace` applies all three to every ray it could spawn:
//!
//! - **depth**: no ray deeper than `max_depth` (the primary ray is depth 0; the course says
//!   3 is often enough, sometimes 10);
//! - **material**: no reflected ray when `k_r = 0`, no refracted ray when `k_t = 0`
//!   (`material_stop`, always on except to measure what it saves);
//! - **weight**: no ray whose weight — the product of the `k`s from the eye, taking the
//!   *largest* of its three channels — is below `min_weight` (0 turns the rule off). What
//!   such a ray would have added is its weight times the light its subtree returns, which
//!   can exceed 1 (docs/ch07_termination.md, "What the weight rule can cost").
//!
//! A ray that one of these rules stops is noted in the ray log with the rule, so that the
//! diagrams can show where the tree was pruned and why.
//!
//! Chapter 9's `trace()` ([`crate::dispersive::trace`]) is this one with one case more: a
//! white ray meeting glass whose index depends on the wavelength splits there.

use glam::Vec3;

use crate::intersection::Hit;
use crate::offset::spawn_ray;
use crate::ray::{Ray, RayKind, TRange};
use crate::refraction::Split;
pub use crate::shading::reflect;
use crate::tracer::Tracer;
pub use crate::tracer::{Branch, TraceSettings};

impl Tracer<'_> {
    // ANCHOR: trace
    /// The course's `trace()`: the colour seen along `ray`, whose hits count for `t` in
    /// `range`; `branch` says where the ray sits in the ray tree (its kind, depth and
    /// weight).
    pub fn trace(&mut self, ray: &Ray, range: TRange, branch: Branch) -> Vec3 {
        // The first hit.
        let Some(hit) = self.first_hit(ray, range, branch) else {
            return self.scene.sky.color(ray.dir());
        };

        // Direct illumination: what the lights do here.
        let mut color = self.direct_illumination(&hit, -ray.dir());

        // How much is reflected (k_r) and refracted (k_t), and where the refracted ray goes.
        let Split {
            k_r,
            k_t,
            refracted,
        } = self.split(&hit, ray.dir(), branch);

        // The reflected ray, r = 2(n·l)n − l with l = −d, weighted by k_r.
        let reflected = reflect(-ray.dir(), hit.facing_normal());
        color += self.trace_secondary(&hit, reflected, branch, RayKind::Reflection, k_r);

        // The refracted ray, weighted by k_t = (1 − R)·transmission.
        if let Some(refracted) = refracted {
            color += self.trace_secondary(&hit, refracted, branch, RayKind::Refraction, k_t);
        }
        color
    }
    // ANCHOR_END: trace

    /// `trace` for a primary ray: what `compute_image` calls for chapters 5 on.
    pub fn trace_primary(&mut self, ray: &Ray) -> Vec3 {
        self.trace(ray, TRange::FORWARD, Branch::PRIMARY)
    }

    // ANCHOR: trace_secondary
    /// `k · trace(the ray leaving hit along dir)`, unless one of the three ways to stop
    /// says the ray is not worth tracing ([`Tracer::secondary`]). `parent` is the branch
    /// of the ray that found `hit`.
    #[inline]
    pub fn trace_secondary(
        &mut self,
        hit: &Hit,
        dir: Vec3,
        parent: Branch,
        kind: RayKind,
        k: Vec3,
    ) -> Vec3 {
        self.trace_secondary_with(hit, (dir, kind, k), parent, Tracer::trace)
    }

    /// [`Tracer::trace_secondary`] with the chapter's own `trace` for the spawned ray (open
    /// recursion): chapter 9's white rays and chapter 12's model recurse into their own
    /// `trace` through the same three ways to stop. `(dir, kind, k)` is the ray to spawn:
    /// its direction, its kind and its factor.
    #[inline]
    pub fn trace_secondary_with(
        &mut self,
        hit: &Hit,
        (dir, kind, k): (Vec3, RayKind, Vec3),
        parent: Branch,
        trace: impl FnOnce(&mut Self, &Ray, TRange, Branch) -> Vec3,
    ) -> Vec3 {
        match self.secondary(hit, dir, parent, kind, k) {
            Some((ray, range, child)) => k * trace(self, &ray, range, child),
            None => Vec3::ZERO,
        }
    }

    /// The ray leaving `hit` along `dir`, with the range its hits count in and its branch
    /// (of kind `kind` and weight `k`), unless one of the three ways to stop says it is not
    /// worth tracing: the material gives it nothing, it would be too deep, or it could
    /// change the pixel too little.
    #[inline]
    pub fn secondary(
        &mut self,
        hit: &Hit,
        dir: Vec3,
        parent: Branch,
        kind: RayKind,
        k: Vec3,
    ) -> Option<(Ray, TRange, Branch)> {
        // The material gives this ray nothing: it is not traced.
        if self.settings.material_stop && k == Vec3::ZERO {
            return None;
        }
        // Too deep, or too little weight left to change the pixel: not traced.
        let child = parent.child(kind, k);
        if self.stopped(parent, child) {
            return None;
        }
        // Spawned off the surface (chapter 4).
        let (ray, range) = spawn_ray(hit, dir, self.settings.offset);
        Some((ray, range, child))
    }
    // ANCHOR_END: trace_secondary

    /// The [`Split`] at `hit` for a ray of direction `d` on `branch`: chapter 6's Fresnel
    /// split for a material that lets light through, the mirror colour alone for an opaque
    /// one ([`Material::split`](crate::scene::Material::split)). The material answers its
    /// index for the branch's light ([`Material::ior_at`](crate::scene::Material::ior_at):
    /// chapter 9's rays of one wavelength refract with the index at that wavelength).
    ///
    /// With the material rule off (chapter 7 measures what it saves), an opaque surface
    /// also works out the refracted ray it gives no weight, so that it is traced.
    #[inline]
    pub fn split(&self, hit: &Hit, d: Vec3, branch: Branch) -> Split {
        let m = &self.scene.objects()[hit.object].material;
        let (fresnel, wavelength) = (self.settings.fresnel, branch.wavelength);
        if self.settings.material_stop {
            m.split(hit, d, fresnel, wavelength)
        } else {
            m.fresnel_split(hit, d, fresnel, wavelength)
        }
    }
}
