//! Chapter 6 — refraction: Snell's law in vector form, total internal reflection, Fresnel.
//!
//! When a ray meets the boundary between two transparent media it splits: part of the light
//! is reflected, part is refracted into the other medium, bent towards the normal when it
//! slows down (η₁ < η₂) and away from it when it speeds up.
//!
//! ## Snell's law, the course's vector form
//!
//! With unit incoming direction `i`, unit normal `n` on the side `i` comes from (`n·i < 0`),
//! and `η = η₁/η₂`:
//!
//! ```text
//! c₁ = cos θ₁ = −n·i
//! c₂ = cos θ₂ = √(1 − η²(1 − c₁²))
//! t  = η·i + (η·c₁ − c₂)·n
//! ```
//!
//! When the value under the root is negative there is no refracted ray: **total internal
//! reflection** (TIR), which happens going from a denser medium into a less dense one
//! (η = η₁/η₂ > 1) past the critical angle θc = asin(1/η). [`refract`] returns `None` then,
//! never a NaN vector.
//!
//! The value under the root is computed as `(1 − η)(1 + η) + (η·c₁)²` ([`cos_transmitted`]),
//! which equals `1 − η²(1 − c₁²)` without ever forming `1 − c₁²`: at η = 1 it is `c₁²`
//! itself, so a ray that passes between two media of the same index goes on exactly as it
//! came (the textbook form moves grazing rays by up to 1.7e-4). It is no more accurate near
//! total internal reflection at η = 1.5, where both forms cancel terms of about 1.25
//! (`docs/ch06_refraction.md` gives the measured errors).
//!
//! ## Which side, which index
//!
//! [`crate::intersection::Hit::normal`] points outwards. A ray that hits the front face is
//! entering the object: `η = outside/inside`, normal as is. A ray that hits the back face is
//! leaving it: the normal is flipped to face the ray and η inverted, `η = inside/outside`.
//! Forgetting the flip turns the ray back into the medium. The invariant is that the
//! refracted ray goes on through the surface: `sign(t·n) = sign(i·n)`.
//!
//! ## Fresnel
//!
//! How much is reflected, `R`, and refracted, `T = 1 − R`, follows from Maxwell's equations
//! for unpolarised light ([`fresnel_exact`]): the mean of the s- and p-polarised
//! reflectances. Schlick's approximation ([`schlick`]) is the usual cheap stand-in; its
//! error is measured in the tests and on the chapter's page.

use glam::Vec3;

// ANCHOR: indices
/// Refractive indices from the course's table (at visible wavelengths; each varies a little
/// with the wavelength, which is what makes dispersion).
pub mod index {
    /// Air at sea level.
    pub const AIR: f32 = 1.0003;
    /// Vacuum (the materials' constructors put air, [`AIR`], outside an object).
    pub const VACUUM: f32 = 1.0;
    /// Water.
    pub const WATER: f32 = 1.33;
    /// Glass spans 1.45 (fused silica) to about 1.9 (the densest flints); 1.5 is common
    /// crown glass, and 1.65 a dense flint.
    pub const GLASS: f32 = 1.5;
    pub const GLASS_LOW: f32 = 1.45;
    pub const GLASS_HIGH: f32 = 1.65;
    /// Rock salt.
    pub const SALT: f32 = 1.54;
    /// Diamond.
    pub const DIAMOND: f32 = 2.42;
}
// ANCHOR_END: indices

// ANCHOR: refract
/// The refracted direction of the unit direction `i` at a surface with unit normal `n`
/// facing the incoming ray (`n·i ≤ 0`), with `eta = η₁/η₂`; `None` on total internal
/// reflection, and for an `eta` outside its domain (a positive finite number), where no
/// refracted ray exists.
pub fn refract(i: Vec3, n: Vec3, eta: f32) -> Option<Vec3> {
    // c₁ = cos θ₁ = −n·i.
    let c1 = -n.dot(i);
    // c₂ = cos θ₂ = √(1 − η²(1 − c₁²)), or total internal reflection.
    let c2 = cos_transmitted(c1, eta)?;
    // t = η·i + (η·c₁ − c₂)·n.
    Some(eta * i + (eta * c1 - c2) * n)
}
// ANCHOR_END: refract

/// The normal to use and `η = η₁/η₂` for a ray crossing a surface with outward normal
/// `outward`, moving from outside to inside when `front_face`: the normal facing the ray,
/// and the ratio of the index it leaves to the index it enters.
pub fn interface(
    outward: Vec3,
    front_face: bool,
    inside_ior: f32,
    outside_ior: f32,
) -> (Vec3, f32) {
    if front_face {
        (outward, outside_ior / inside_ior)
    } else {
        // Leaving the solid: flip the normal, invert η.
        (-outward, inside_ior / outside_ior)
    }
}

// ANCHOR: cos_transmitted
/// `cos θ₂` of the refracted ray for `cos_i = cos θ₁` and `eta = η₁/η₂`: Snell's law,
/// `√(1 − η²(1 − c₁²))`, with the radicand written `(1 − η)(1 + η) + (η·c₁)²` so that
/// `1 − c₁²` is never formed: for a grazing ray `c₁²` is tiny, rounding `1 − c₁²` drops its
/// low bits, and subtracting from 1 then leaves little but rounding error. At η = 1 the
/// rearranged form is `c₁²` itself. `None` when the radicand is negative (total internal
/// reflection) or NaN, and when `eta` is not a positive finite number. (The TIR radicand
/// lives here only: `refract`, `fresnel_exact` and `schlick` all call this.)
pub fn cos_transmitted(cos_i: f32, eta: f32) -> Option<f32> {
    if !(eta > 0.0 && eta < f32::INFINITY) {
        return None; // no medium has a zero, negative or infinite index
    }
    let k = (1.0 - eta) * (1.0 + eta) + (eta * cos_i) * (eta * cos_i);
    if !(k >= 0.0) {
        return None; // total internal reflection (or NaN input)
    }
    Some(k.sqrt())
}
// ANCHOR_END: cos_transmitted

// ANCHOR: fresnel
/// The exact Fresnel reflectance of unpolarised light at a dielectric boundary, for
/// `cos_i = cos θ₁ ≥ 0` and `eta = η₁/η₂`: `(R_s + R_p) / 2` with
///
/// ```text
/// R_s = ((η₁ cos θ₁ − η₂ cos θ₂) / (η₁ cos θ₁ + η₂ cos θ₂))²
/// R_p = ((η₁ cos θ₂ − η₂ cos θ₁) / (η₁ cos θ₂ + η₂ cos θ₁))²
/// ```
///
/// (divided through by η₂). 1 on total internal reflection. `T = 1 − R`.
///
/// Defined everywhere, never NaN: at η = 1 there is no interface and `R = 0` at every angle
/// (the formula is 0/0 at grazing incidence, and `(η·c₁)²` underflows below `c₁ ≈ 1e-22`);
/// `cos_i` is clamped to `[0, 1]`; and outside the domain — `cos_i` NaN, `eta` not a positive
/// finite number — `R = 1`: all of the light is reflected, as [`schlick`] says too.
pub fn fresnel_exact(cos_i: f32, eta: f32) -> f32 {
    let Some(cos_i) = fresnel_cosine(cos_i, eta) else {
        return 1.0;
    };
    if eta == 1.0 {
        return 0.0;
    }
    let Some(cos_t) = cos_transmitted(cos_i, eta) else {
        return 1.0;
    };
    let rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    let rp = (eta * cos_t - cos_i) / (eta * cos_t + cos_i);
    0.5 * (rs * rs + rp * rp)
}
// ANCHOR_END: fresnel

// ANCHOR: schlick
/// Schlick's approximation of [`fresnel_exact`]: `R₀ + (1 − R₀)(1 − cos θ)⁵` with
/// `R₀ = ((1 − η)/(1 + η))²`. θ is the angle on the side of the *lower* index (the
/// refracted angle when leaving a denser medium); 1 on total internal reflection.
///
/// Its domain and its answers outside it are [`fresnel_exact`]'s: 0 at η = 1 (where
/// Schlick's formula would still give `(1 − cos θ)⁵`), `cos_i` clamped to `[0, 1]`, and 1
/// for a NaN cosine or an `eta` that is not a positive finite number.
pub fn schlick(cos_i: f32, eta: f32) -> f32 {
    let Some(cos_i) = fresnel_cosine(cos_i, eta) else {
        return 1.0;
    };
    if eta == 1.0 {
        return 0.0;
    }
    let r0 = ((1.0 - eta) / (1.0 + eta)).powi(2);
    let cos = if eta > 1.0 {
        // Leaving the denser medium: use the angle outside, or TIR.
        let Some(cos_t) = cos_transmitted(cos_i, eta) else {
            return 1.0;
        };
        cos_t
    } else {
        cos_i
    };
    r0 + (1.0 - r0) * (1.0 - cos).powi(5)
}
// ANCHOR_END: schlick

/// The cosine both Fresnel formulas work with: `cos_i` clamped to `[0, 1]` (rounding can
/// take `−n·d` a hair past 1; a negative cosine is a ray on the wrong side, taken as
/// grazing); `None` outside the domain (a NaN cosine, `eta` not a positive finite number).
fn fresnel_cosine(cos_i: f32, eta: f32) -> Option<f32> {
    if cos_i.is_nan() || !(eta > 0.0 && eta < f32::INFINITY) {
        return None;
    }
    Some(cos_i.clamp(0.0, 1.0))
}

/// Which Fresnel formula the tracer uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Fresnel {
    /// [`fresnel_exact`], the default.
    #[default]
    Exact,
    /// [`schlick`], for comparison.
    Schlick,
}

impl Fresnel {
    pub fn reflectance(self, cos_i: f32, eta: f32) -> f32 {
        match self {
            Fresnel::Exact => fresnel_exact(cos_i, eta),
            Fresnel::Schlick => schlick(cos_i, eta),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Fresnel::Exact => "exact",
            Fresnel::Schlick => "schlick",
        }
    }
}

/// How light splits where a ray meets a surface: the weight of the reflected ray `k_r`, of
/// the refracted ray `k_t`, and where the refracted ray goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Split {
    pub k_r: Vec3,
    pub k_t: Vec3,
    /// The refracted direction (unit length); `None` for an opaque surface or on total
    /// internal reflection.
    pub refracted: Option<Vec3>,
}

impl Split {
    /// An opaque surface: its mirror colour, no refracted ray.
    pub fn opaque(reflectance: Vec3) -> Split {
        Split {
            k_r: reflectance,
            k_t: Vec3::ZERO,
            refracted: None,
        }
    }
}

// ANCHOR: split
/// Fresnel's split at a surface with mirror colour `reflectance` and transmission filter
/// `transmission`, for a ray of unit direction `d` meeting it with the normal `n` facing
/// the ray and `eta = η₁/η₂`: `R·transmission` joins the reflected ray and
/// `(1 − R)·transmission` goes to the refracted one; on total internal reflection all of
/// it is reflected.
pub fn split(
    reflectance: Vec3,
    transmission: Vec3,
    d: Vec3,
    (n, eta): (Vec3, f32),
    fresnel: Fresnel,
) -> Split {
    match refract(d, n, eta) {
        Some(t) => {
            let r = fresnel.reflectance(-n.dot(d), eta);
            Split {
                k_r: reflectance + Vec3::splat(r) * transmission,
                k_t: (1.0 - r) * transmission,
                refracted: Some(t.normalize()),
            }
        }
        // Total internal reflection: all of it is reflected.
        None => Split::opaque(reflectance + transmission),
    }
}
// ANCHOR_END: split

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refract_returns_none_past_the_critical_angle_not_nan() {
        // Glass to air at 60° (past θc = 41.8°).
        let a = 60f32.to_radians();
        let i = Vec3::new(a.sin(), -a.cos(), 0.0);
        assert_eq!(
            refract(i, Vec3::Y, 1.5),
            None,
            "glass to air (η = 1.5) at 60°, past the critical angle of 41.8°: no refracted ray"
        );
        assert_eq!(
            fresnel_exact(a.cos(), 1.5),
            1.0,
            "past the critical angle everything is reflected: R = 1"
        );
    }
}
