//! Chapter 9's `trace()`: chapter 6's, with one case more (the indices and the colour of
//! each band are in [`crate::dispersion`], which the materials use; this module is the
//! tracing, above them). At the first surface on a white
//! ray's path whose index depends on the wavelength, [`trace_dispersed`] splits the
//! refracted light into one ray per band of the [`Dispersion`] mode, each carrying its
//! wavelength from then on; a ray of one wavelength refracts with the material's index at
//! that wavelength ([`Tracer::split`]) and never splits again, so chapter 6's `trace()`
//! follows it.

use glam::Vec3;

use crate::dispersion::{Dispersion, jitter};
use crate::intersection::Hit;
use crate::ray::{Branch, Ray, RayKind, TRange};
use crate::refraction::Split;
use crate::shading::reflect;
use crate::tracer::Tracer;

/// Chapter 9's `trace()` for a primary ray under dispersion `mode`.
pub fn trace(tracer: &mut Tracer, mode: Dispersion, ray: &Ray) -> Vec3 {
    match mode {
        // Nothing splits: chapter 6's trace.
        Dispersion::Off => tracer.trace_primary(ray),
        _ => trace_white(tracer, mode, ray, TRange::FORWARD, Branch::PRIMARY),
    }
}

/// The colour seen along the white ray `ray`: chapter 6's `trace()`, except that at glass
/// whose index depends on the wavelength the refracted light splits.
pub fn trace_white(
    t: &mut Tracer,
    mode: Dispersion,
    ray: &Ray,
    range: TRange,
    branch: Branch,
) -> Vec3 {
    let Some(hit) = t.first_hit(ray, range, branch) else {
        return t.scene.sky.color(ray.dir());
    };
    let color = t.direct_illumination(&hit, -ray.dir());
    if disperses(t, &hit) {
        return color + trace_dispersed(t, mode, &hit, ray, branch);
    }
    // Elsewhere chapter 6's split, with both rays still white.
    let Split {
        k_r,
        k_t,
        refracted,
    } = t.split(&hit, ray.dir(), branch);
    let reflected = reflect(-ray.dir(), hit.facing_normal());
    let mut color = color + white(t, mode, &hit, reflected, branch, RayKind::Reflection, k_r);
    if let Some(refracted) = refracted {
        color += white(t, mode, &hit, refracted, branch, RayKind::Refraction, k_t);
    }
    color
}

/// Chapter 6's `trace_secondary` for a ray that stays white: the same three ways to stop
/// ([`Tracer::secondary`]), and [`trace_white`] for the ray.
fn white(
    t: &mut Tracer,
    mode: Dispersion,
    hit: &Hit,
    dir: Vec3,
    parent: Branch,
    kind: RayKind,
    k: Vec3,
) -> Vec3 {
    t.trace_secondary_with(hit, (dir, kind, k), parent, |t, ray, range, child| {
        trace_white(t, mode, ray, range, child)
    })
}

/// Whether the white ray that found `hit` splits there: the surface lets light through
/// with an index that depends on the wavelength.
#[inline]
pub fn disperses(t: &Tracer, hit: &Hit) -> bool {
    t.scene.objects()[hit.object].material.medium.is_some()
}

// ANCHOR: trace_dispersed
/// The reflected and refracted light at `hit`, the first surface on the white ray `ray`'s
/// path whose index depends on the wavelength: one refracted ray for each band of the
/// dispersion mode, with that band's wavelength and weight; one reflected ray, still
/// white, with the bands' reflected shares added up.
pub fn trace_dispersed(
    t: &mut Tracer,
    mode: Dispersion,
    hit: &Hit,
    ray: &Ray,
    branch: Branch,
) -> Vec3 {
    let u = jitter(ray, t.sample().k);
    let band_at = |i| mode.band(i, u);
    // Each band's split: the reflected shares are added into one white ray.
    let mut k_r = Vec3::ZERO;
    for i in 0..mode.rays() {
        let band = band_at(i);
        let one = branch.with_wavelength(band.wavelength);
        k_r += band.weight * t.split(hit, ray.dir(), one).k_r;
    }
    let mirror = reflect(-ray.dir(), hit.facing_normal());
    let mut color = white(t, mode, hit, mirror, branch, RayKind::Reflection, k_r);
    // One refracted ray per band, which keeps its wavelength from here on.
    for i in 0..mode.rays() {
        let band = band_at(i);
        let parent = branch.with_wavelength(band.wavelength);
        let split = t.split(hit, ray.dir(), parent);
        if let Some(refracted) = split.refracted {
            let k_t = band.weight * split.k_t;
            color += t.trace_secondary(hit, refracted, parent, RayKind::Refraction, k_t);
        }
    }
    color
}
// ANCHOR_END: trace_dispersed
