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
//! a highlight is computed only where `r·v > 0` and the material has `k_s > 0`. With
//! chapter 4's shadows on, a light for which [`in_shadow`] is true
//! adds nothing either, so a point in shadow of every light shows the ambient term alone.

use glam::Vec3;

use crate::intersection::{Hit, closest_hit};
use crate::ray::{Ray, RayKind, TRange};
use crate::raylog::{LightNote, TraceContext};
use crate::scene::Scene;
use crate::shadows::{OffsetPolicy, in_shadow};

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

// ANCHOR: direct_illumination
/// The light that reaches the eye from `hit` directly from the lights: ambient, plus diffuse
/// and specular for each light that is in front of the surface (and, when `shadows` is
/// `Some`, not in shadow). `view` is the unit vector from the hit point towards the eye.
/// `parent` (the log index of the ray that found `hit`) and its `depth` place any shadow
/// rays in the ray tree.
pub fn direct_illumination(
    scene: &Scene,
    hit: &Hit,
    view: Vec3,
    shadows: Option<OffsetPolicy>,
    ctx: &mut TraceContext,
    parent: Option<usize>,
    depth: u32,
) -> Vec3 {
    let m = &scene.objects[hit.object].material;
    let n = hit.facing_normal();
    // Ambient: light from everywhere, whatever the lights do.
    let albedo = m.color_at(hit.point);
    let mut color = m.ambient * albedo * scene.ambient;
    for (index, light) in scene.lights.iter().enumerate() {
        let to_light = light.position - hit.point;
        let l = to_light.normalize();
        let n_dot_l = n.dot(l);
        // A light behind the surface adds nothing.
        let facing = n_dot_l > 0.0;
        // Chapter 4: nor does a light something else hides.
        let shadowed = facing
            && shadows
                .is_some_and(|p| in_shadow(scene, hit, light.position, p, ctx, parent, depth + 1));
        let (mut diffuse, mut specular, mut r_dot_v) = (Vec3::ZERO, Vec3::ZERO, 0.0);
        if facing && !shadowed {
            // Lambert: k_d·C·I·(n·l).
            diffuse = m.diffuse * n_dot_l * albedo * light.color;
            // Phong highlight: k_s·I·(r·v)^shininess, r the mirror image of l.
            r_dot_v = reflect(l, n).dot(view);
            if m.specular > 0.0 && r_dot_v > 0.0 {
                specular = m.specular * r_dot_v.powf(m.shininess) * light.color;
            }
            color += diffuse + specular;
        }
        ctx.note_light(|| LightNote {
            ray: parent,
            light: index,
            point: hit.point,
            normal: n,
            view,
            to_light: l,
            n_dot_l,
            r_dot_v,
            diffuse,
            specular,
            shadowed,
        });
    }
    color
}
// ANCHOR_END: direct_illumination

// ANCHOR: trace_local
/// Chapters 3 and 4's `trace()`: the first hit, lit by [`direct_illumination`]; the sky for
/// a miss. No reflected or refracted rays yet.
pub fn trace_local(
    scene: &Scene,
    ray: &Ray,
    shadows: Option<OffsetPolicy>,
    ctx: &mut TraceContext,
) -> Vec3 {
    let hit = closest_hit(scene, ray, TRange::FORWARD);
    let id = ctx.record(
        RayKind::Primary,
        0,
        None,
        ray,
        TRange::FORWARD,
        hit.as_ref(),
    );
    match hit {
        Some(hit) => direct_illumination(scene, &hit, -ray.dir, shadows, ctx, id, 0),
        None => scene.sky,
    }
}
// ANCHOR_END: trace_local
