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
//! `local` is [`direct_illumination`] at the hit, `k_r` the material's mirror colour (plus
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
//!   *largest* of its three channels — is below `min_weight` (0 turns the rule off). A ray
//!   that can change no channel of the pixel by more than `min_weight` is not worth tracing.
//!
//! A ray that one of these rules stops is noted in the ray log with the rule, so that the
//! diagrams can show where the tree was pruned and why.

use glam::Vec3;

use crate::intersection::closest_hit;
use crate::ray::{Ray, RayKind, TRange};
use crate::raylog::{Pruned, TraceContext};
use crate::refraction::{Fresnel, interface, refract};
use crate::scene::Scene;
use crate::shading::direct_illumination;
pub use crate::shading::reflect;
use crate::shadows::{OffsetPolicy, spawn_ray};

/// The knobs of the tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    /// Where rays spawned from a surface start (chapter 4); the error bound by default.
    pub offset: OffsetPolicy,
    /// Shadow rays on (chapter 4 on) or off (chapter 3).
    pub shadows: bool,
    /// The deepest ray: 0 traces primary rays only, `N` allows `N` bounces (chapter 5).
    pub max_depth: u32,
    /// How reflected and refracted light are split at glass (chapter 6).
    pub fresnel: Fresnel,
    /// Stop a branch when its weight (largest channel) falls below this; 0 = never
    /// (chapter 7).
    pub min_weight: f32,
    /// Spawn no ray a material gives no weight to (chapter 7 turns it off to compare).
    pub material_stop: bool,
}

impl TraceSettings {
    /// Error-bound offsets, shadows, depth 3 (the course's "often enough"), exact Fresnel.
    pub const DEFAULT: TraceSettings = TraceSettings {
        offset: OffsetPolicy::ErrorBound,
        shadows: true,
        max_depth: 3,
        fresnel: Fresnel::Exact,
        min_weight: 0.0,
        material_stop: true,
    };
}

impl Default for TraceSettings {
    fn default() -> Self {
        TraceSettings::DEFAULT
    }
}

/// Where a ray sits in the ray tree: why it was traced, how deep, its parent in the log,
/// and its weight (the product of the `k`s from the eye to here).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Branch {
    pub kind: RayKind,
    pub depth: u32,
    pub parent: Option<usize>,
    pub weight: Vec3,
}

impl Branch {
    /// A primary ray: depth 0, weight 1.
    pub const PRIMARY: Branch = Branch {
        kind: RayKind::Primary,
        depth: 0,
        parent: None,
        weight: Vec3::ONE,
    };
}

// ANCHOR: trace
/// The course's `trace()`: the colour seen along `ray` (hits count for `t` in `range`).
pub fn trace(
    scene: &Scene,
    ray: &Ray,
    range: TRange,
    branch: Branch,
    settings: &TraceSettings,
    ctx: &mut TraceContext,
) -> Vec3 {
    // The first hit.
    let hit = closest_hit(scene, ray, range);
    let id = ctx.record(
        branch.kind,
        branch.depth,
        branch.parent,
        ray,
        range,
        hit.as_ref(),
    );
    ctx.note_weight(id, branch.weight);
    let Some(hit) = hit else { return scene.sky };
    let m = &scene.objects[hit.object].material;

    // Direct illumination: what the lights do here.
    let shadows = settings.shadows.then_some(settings.offset);
    let mut color = direct_illumination(scene, &hit, -ray.dir, shadows, ctx, id, branch.depth);

    // How much is reflected (k_r) and refracted (k_t), and where the refracted ray goes.
    let mut k_r = m.reflectance;
    let (mut k_t, mut refracted) = (Vec3::ZERO, None);
    if m.transmission != Vec3::ZERO || !settings.material_stop {
        // Chapter 6: which way the ray crosses, Snell, and Fresnel's split.
        let (n, eta) = interface(hit.normal, hit.front_face, m.ior, m.outside_ior);
        match refract(ray.dir, n, eta) {
            Some(t) => {
                let r = settings.fresnel.reflectance(-n.dot(ray.dir), eta);
                k_r += Vec3::splat(r) * m.transmission;
                k_t = (1.0 - r) * m.transmission;
                refracted = Some(t.normalize());
            }
            // Total internal reflection: all of it is reflected.
            None => k_r += m.transmission,
        }
    }

    // The reflected ray, r = 2(n·l)n − l with l = −d, weighted by k_r; then the refracted
    // ray, weighted by k_t = (1 − R)·transmission.
    let reflected = Some(reflect(-ray.dir, hit.facing_normal()));
    for (kind, k, dir) in [
        (RayKind::Reflection, k_r, reflected),
        (RayKind::Refraction, k_t, refracted),
    ] {
        let Some(dir) = dir else { continue };
        let weight = branch.weight * k;
        // The three ways to stop: the material gives this ray nothing, it would be too
        // deep, or it could change the pixel too little.
        let stop = if settings.material_stop && k == Vec3::ZERO {
            continue;
        } else if branch.depth >= settings.max_depth {
            Some(Pruned::Depth)
        } else if weight.max_element() < settings.min_weight {
            Some(Pruned::Weight)
        } else {
            None
        };
        if let Some(reason) = stop {
            ctx.note_pruned(id, kind, weight, reason);
            continue;
        }
        let (r, r_range) = spawn_ray(&hit, dir, settings.offset);
        let child = Branch {
            kind,
            depth: branch.depth + 1,
            parent: id,
            weight,
        };
        color += k * trace(scene, &r, r_range, child, settings, ctx);
    }
    color
}
// ANCHOR_END: trace

/// `trace` for a primary ray: what `compute_image` calls for chapters 5 on.
pub fn trace_primary(
    scene: &Scene,
    ray: &Ray,
    settings: &TraceSettings,
    ctx: &mut TraceContext,
) -> Vec3 {
    trace(scene, ray, TRange::FORWARD, Branch::PRIMARY, settings, ctx)
}
