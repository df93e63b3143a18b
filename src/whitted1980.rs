//! Chapter 12 — Whitted's illumination model of 1980, term by term, on the workbook's parts.
//!
//! Whitted's paper ("An improved illumination model for shaded display", Communications of
//! the ACM 23(6), 343–349, 1980) starts from the shading of its day (ambient, Lambert, and
//! a highlight), and adds the light that arrives along the mirror direction and through the
//! surface, each found by tracing a ray:
//!
//! ```text
//! I = I_a + k_d Σ_j (N·L_j) + k_s Σ_j (N·L'_j)^n + k_s S + k_t T
//! ```
//!
//! - `I_a`: the ambient term; `k_d Σ_j (N·L_j)`: Lambert's term for each light `j` whose
//!   shadow ray reaches it;
//! - `k_s Σ_j (N·L'_j)^n`: the highlight of the model before it (the paper's equation 1),
//!   which its equation 2 leaves out but its text keeps for point lights ("Phong's model is
//!   used at the point of reflection", p. 345), with `L'_j` the unit vector halfway between
//!   the direction to the viewer `V` and to light `j` and `n` the surface's glossiness;
//! - `k_s S`: `S`, the light arriving from the mirror direction `R`, weighted by the same
//!   `k_s`;
//! - `k_t T`: `T`, the light arriving through the surface from the refracted direction `P`
//!   (Snell's law), weighted by the transmission coefficient `k_t`.
//!
//! [`trace_whitted1980`] is that sum. It differs from the workbook's
//! [`Tracer::trace`] in three places, which chapter 12 measures one by one:
//!
//! 1. **Constant `k_s` and `k_t`.** The paper's weights are numbers of the material; the
//!    workbook's glass splits by Fresnel (chapter 6), which reflects 4 % head on and all of
//!    the light at grazing incidence. Under total internal reflection the paper's `T` has no
//!    direction and adds nothing, and no more is reflected than `k_s`: that light is lost
//!    (the workbook reflects all of it).
//! 2. **The half-way highlight.** `(N·L')^n` is broader than the workbook's `(R·V)^n` for the
//!    same `n`: at 30° between the light and the viewer's mirror image the one is
//!    `cos(15°)^n` and the other `cos(30°)^n`.
//! 3. **Where a spawned ray starts.** The chapter runs the paper's model with the fixed
//!    `t_min` of chapter 4 (the workbook's constant, 10⁻⁴; the paper does not say what it
//!    used) and the workbook's model with error-bound offsets.
//!
//! Left out, as docs/ch12_whitted1980.md says: the paper's attenuation of each node's
//! intensity by a linear function of distance (p. 346), whose coefficients it does not
//! give, and its trees cut where they exceed the allotted storage (p. 345), for which this
//! chapter has a depth limit.
//!
//! Materials map onto the workbook's [`Material`](crate::scene::Material): `I_a` is
//! `ambient · colour · the scene's ambient light`, `k_d` is `diffuse · colour`, `k_s` is
//! `specular` (both the highlight's weight and `S`'s, as in the paper), `n` is `shininess`
//! and `k_t` is `transmission`. The workbook's `reflectance` is not read: the paper has one
//! `k_s`. Lights light a surface from its outside only; a ray inside glass sees `S` and `T`.

use glam::Vec3;

use crate::intersection::Hit;
use crate::offset::{FIXED_T_MIN, OffsetPolicy};
use crate::ray::{Branch, Ray, RayKind, TRange};
use crate::raylog::{LightNote, Terms};
use crate::refraction::{interface, refract};
use crate::scene::Scene;
use crate::shading::reflect;
use crate::tracer::{TraceSettings, Tracer};

/// Which illumination model the chapter-12 `trace()` uses (`--model`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Model {
    /// The workbook's: chapter 6's [`Tracer::trace`], Fresnel at glass, the Phong highlight.
    #[default]
    Workbook,
    /// Whitted's 1980 model: [`trace_whitted1980`].
    Paper,
}

impl Model {
    /// The name `--model` takes.
    pub fn name(self) -> &'static str {
        match self {
            Model::Workbook => "workbook",
            Model::Paper => "paper",
        }
    }

    /// Where the model's spawned rays start unless `--offset` says: the fixed `t_min` for the
    /// paper's, the error bound for the workbook's.
    pub fn offset(self) -> OffsetPolicy {
        match self {
            Model::Workbook => OffsetPolicy::ErrorBound,
            Model::Paper => OffsetPolicy::FixedTMin(FIXED_T_MIN),
        }
    }
}

/// Chapter 12's settings: the paper's model with its fixed `t_min`, depth 6 (two
/// refractions through a sphere and a few reflections; the paper cuts a branch where it
/// exceeds the allotted storage, which it does not give), no tree (three objects need none).
pub fn settings() -> TraceSettings {
    TraceSettings {
        offset: Model::Paper.offset(),
        max_depth: 6,
        ..TraceSettings::DEFAULT
    }
}

/// The paper's highlight for one light: `(N·L')^n`, with `L'` the unit vector halfway
/// between `v` (to the viewer) and `l` (to the light); 0 where `N·L' ≤ 0`.
pub fn half_way_highlight(n: Vec3, l: Vec3, v: Vec3, exponent: f32) -> f32 {
    let half = (l + v).normalize_or_zero();
    let n_dot_h = n.dot(half);
    if n_dot_h > 0.0 {
        n_dot_h.powf(exponent)
    } else {
        0.0
    }
}

// ANCHOR: trace_whitted1980
/// Whitted's 1980 model: the colour seen along `ray`,
/// `I = I_a + k_d Σ (N·L_j) + k_s Σ (N·L'_j)^n + k_s S + k_t T`.
pub fn trace_whitted1980(t: &mut Tracer, ray: &Ray, range: TRange, branch: Branch) -> Vec3 {
    let Some(hit) = t.first_hit(ray, range, branch) else {
        return t.scene.sky.color(ray.dir());
    };
    let m = t.scene.objects()[hit.object].material;
    let color = m.color_at(hit.point);
    let (n, v) = (hit.facing_normal(), -ray.dir());

    // I_a: the ambient term.
    let mut i = m.ambient * color * t.scene.ambient;

    // k_d Σ (N·L_j) + k_s Σ (N·L'_j)^n: each light the point sees, from outside.
    if hit.front_face && (m.diffuse > 0.0 || m.specular > 0.0) {
        i += lights_1980(t, &hit, v, m.diffuse * color, m.specular, m.shininess);
    }

    // k_s S: the light from the mirror direction R.
    let r = reflect(v, n);
    let k_s = Vec3::splat(m.specular);
    i += secondary_1980(t, &hit, r, branch, RayKind::Reflection, k_s);

    // k_t T: the light from the refracted direction P, when there is one (past the
    // critical angle there is none, and T adds nothing).
    if m.transmission != Vec3::ZERO {
        let crossing = interface(hit.normal, hit.front_face, m.ior, m.outside_ior);
        if let Some(p) = refract(ray.dir(), crossing.0, crossing.1) {
            let p = p.normalize();
            i += secondary_1980(t, &hit, p, branch, RayKind::Refraction, m.transmission);
        }
    }
    i
}
// ANCHOR_END: trace_whitted1980

/// `k_d Σ (N·L_j) + k_s Σ (N·L'_j)^n` over the lights (point lights: the paper's), with
/// a shadow ray to each light in front of the surface.
fn lights_1980(t: &mut Tracer, hit: &Hit, v: Vec3, k_d: Vec3, k_s: f32, exponent: f32) -> Vec3 {
    let n = hit.facing_normal();
    let mut sum = Vec3::ZERO;
    for light in t.light_points(hit) {
        let l = (light.position - hit.point).normalize();
        let n_dot_l = n.dot(l);
        let facing = n_dot_l > 0.0;
        if facing && !(t.settings.shadows && t.in_shadow(hit, light.position)) {
            let highlight = half_way_highlight(n, l, v, exponent);
            sum += (k_d * n_dot_l + Vec3::splat(k_s * highlight)) * light.share;
        }
    }
    sum
}

/// The paper's terms of a noted light point (the ray log's [`Shade`](crate::raylog::Shade)
/// for chapter 12's paper model): `k_d (N·L_j)` and `k_s (N·L'_j)^n`, times the light's
/// intensity, for a light in front and not in shadow; the Phong cosine `R·V` for the
/// diagram's angle.
pub fn paper_terms(scene: &Scene, hit: &Hit, note: &LightNote) -> Terms {
    let m = &scene.objects()[hit.object].material;
    let (n, l, v) = (note.normal, note.to_light, note.view);
    let r_dot_v = reflect(l, n).dot(v);
    let lit = note.n_dot_l > 0.0 && !note.shadowed;
    if !lit {
        return Terms {
            r_dot_v,
            ..Terms::default()
        };
    }
    let k_d = m.diffuse * m.color_at(hit.point);
    let highlight = half_way_highlight(n, l, v, m.shininess);
    Terms {
        diffuse: k_d * note.n_dot_l * note.share,
        specular: Vec3::splat(m.specular * highlight) * note.share,
        r_dot_v,
    }
}

/// `k ·` the light along `dir` from `hit` (`S` or `T`), unless `k` is zero or the
/// depth and weight rules stop the ray.
fn secondary_1980(
    t: &mut Tracer,
    hit: &Hit,
    dir: Vec3,
    parent: Branch,
    kind: RayKind,
    k: Vec3,
) -> Vec3 {
    t.trace_secondary_with(hit, (dir, kind, k), parent, trace_whitted1980)
}

/// The paper's `trace()` for a primary ray.
pub fn trace_paper(tracer: &mut Tracer, ray: &Ray) -> Vec3 {
    trace_whitted1980(tracer, ray, TRange::FORWARD, Branch::PRIMARY)
}
