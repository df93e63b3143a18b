//! Chapter 3 — direct illumination: what the lights do at a hit point.
//!
//! The course's `directIllumination()` sums, over the lights, a diffuse and a specular term,
//! plus an ambient term for the light that arrives from everywhere at once (the Phong model):
//!
//! ```text
//! colour = k_a·C·A  +  Σ_lights  [ k_d·C·I·max(0, n·l)  +  k_s·I·max(0, r·v)^shininess ]
//! ```
//!
//! with `C` the material colour, `A` the ambient light, `I` each light's colour, all
//! linear RGB; `n` the unit normal turned towards the viewer, `l` the unit vector to the
//! light, `v` the unit vector to the eye, and `r = 2(n·l)n − l` the mirror image of `l`
//! about `n` ([`reflect`]). The highlight is the light's colour, not the surface's: a
//! plastic's highlight is white.
//!
//! Edge cases: a light behind the surface (`n·l ≤ 0`) adds nothing — not a negative amount;
//! a highlight is computed only where `r·v > 0` and the material has `k_s > 0` ([`phong`]).
//! With chapter 4's shadows on, a light for which [`Tracer::in_shadow`] is true
//! adds nothing either, so a point in shadow of every light shows the ambient term alone.

use glam::Vec3;

use crate::intersection::Hit;
use crate::ray::Ray;
use crate::raylog::{LightNote, Terms};
use crate::scene::{Material, Scene};
use crate::tracer::Tracer;

// ANCHOR: reflect
/// The mirror image of `l` about the unit normal `n`: `r = 2(n·l)n − l`, the course's form.
///
/// `l` points *away* from the surface (to the light, or back along an incoming ray). For a
/// direction `d` arriving at the surface, `l = −d` and `r = d − 2(d·n)n`: the same formula,
/// used by chapter 5 for mirror rays. `|r| = |l|`, and `r` makes the same angle with `n`.
pub fn reflect(l: Vec3, n: Vec3) -> Vec3 {
    2.0 * n.dot(l) * n - l
}
// ANCHOR_END: reflect

/// The two Phong terms of one light at one point (the `Σ` of the module docs, for one
/// light): Lambert's `k_d·C·I·(n·l)` and the highlight `k_s·I·(r·v)^shininess`, for a light
/// in front of the surface (`n·l > 0`). Returns `(diffuse, specular, r·v)`.
///
/// `n`, `l` and `view` are unit vectors: the normal facing the viewer, the direction to the
/// light, the direction to the eye; `albedo` is the material's colour at the point and
/// `light` the light's colour. The highlight is computed only where `r·v > 0` and
/// `k_s > 0`: `r·v` below zero means the mirror direction points away from the eye, and
/// raising it to a whole power would give a highlight on the wrong side (even powers) or a
/// negative light (odd ones).
pub fn phong(
    m: &Material,
    albedo: Vec3,
    (n, l, view): (Vec3, Vec3, Vec3),
    n_dot_l: f32,
    light: Vec3,
) -> (Vec3, Vec3, f32) {
    // Lambert: k_d·C·I·(n·l).
    let diffuse = m.diffuse * n_dot_l * albedo * light;
    // Phong highlight: k_s·I·(r·v)^shininess, r the mirror image of l.
    let r_dot_v = reflect(l, n).dot(view);
    let specular = if m.specular > 0.0 && r_dot_v > 0.0 {
        m.specular * r_dot_v.powf(m.shininess) * light
    } else {
        Vec3::ZERO
    };
    (diffuse, specular, r_dot_v)
}

/// Phong's terms of one noted light point, as [`Tracer::direct_illumination`] computes them
/// (the ray log's [`Shade`](crate::raylog::Shade) for every chapter that lights by Phong):
/// nothing for a light behind the surface or in shadow.
pub fn phong_terms(scene: &Scene, hit: &Hit, note: &LightNote) -> Terms {
    let m = &scene.objects()[hit.object].material;
    if note.n_dot_l <= 0.0 || note.shadowed {
        return Terms::default();
    }
    let vectors = (note.normal, note.to_light, note.view);
    let (diffuse, specular, r_dot_v) =
        phong(m, m.color_at(hit.point), vectors, note.n_dot_l, note.share);
    Terms {
        diffuse,
        specular,
        r_dot_v,
    }
}

impl Tracer<'_> {
    // ANCHOR: direct_illumination
    /// The course's `directIllumination()`: the light that reaches the eye from `hit`
    /// directly from the lights — ambient, plus diffuse and specular for each light that is
    /// in front of the surface and (with shadows on) not in shadow. `view` is the unit
    /// vector from the hit point towards the eye.
    pub fn direct_illumination(&mut self, hit: &Hit, view: Vec3) -> Vec3 {
        let m = &self.scene.objects()[hit.object].material;
        let n = hit.facing_normal();
        // Ambient: light from everywhere, whatever the lights do.
        let albedo = m.color_at(hit.point);
        let mut color = m.ambient * albedo * self.scene.ambient;
        // Each point of each light, with its share of the light (a point light: one point).
        for point in self.light_points(hit) {
            let l = (point.position - hit.point).normalize();
            let n_dot_l = n.dot(l);
            // A light behind the surface adds nothing; with shadows on (chapter 4), nor
            // does a light something else hides.
            let in_front = n_dot_l > 0.0;
            if !in_front || (self.settings.shadows && self.in_shadow(hit, point.position)) {
                continue;
            }
            let (diffuse, specular, _) = phong(m, albedo, (n, l, view), n_dot_l, point.share);
            color += diffuse + specular;
        }
        color
    }
    // ANCHOR_END: direct_illumination

    // ANCHOR: trace_local
    /// Chapters 3 and 4's `trace()`: the first hit, lit by `direct_illumination`; the sky
    /// for a miss. No reflected or refracted rays yet.
    pub fn trace_local(&mut self, ray: &Ray) -> Vec3 {
        match self.primary_hit(ray) {
            Some(hit) => self.direct_illumination(&hit, -ray.dir()),
            None => self.scene.sky.color(ray.dir()),
        }
    }
    // ANCHOR_END: trace_local
}
