//! Chapter 6: refraction — Snell's law in vector form, total internal reflection, Fresnel.
//!
//! Property tests against f64 with the tolerances of docs/numerics.md, the golden values of
//! Fresnel's equations, a slab's lateral shift, a bubble in glass against an f64 oracle,
//! total internal reflection in the underwater scene, and the images against the references.

mod common;

use common::{Rng, render_chapter};
use glam::DVec3;
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::Shape;
use whitted::ray::{Ray, RayKind};
use whitted::refraction::{fresnel_exact, index, interface, refract, schlick};
use whitted::scene::{Material, Scene};
use whitted::tracer::TraceSettings;

const EXE: &str = env!("CARGO_BIN_EXE_ch06_refraction");

/// A random unit normal and a unit direction arriving at it (n·i < 0).
fn arriving(rng: &mut Rng) -> (Vec3, Vec3) {
    let n = rng.unit_vector().as_vec3();
    let mut i = rng.unit_vector().as_vec3();
    if i.dot(n) > 0.0 {
        i = -i;
    }
    (i, n)
}

/// sin of the angle between unit vectors, from |a × b| in f64.
fn sine(a: Vec3, b: Vec3) -> f64 {
    a.as_dvec3().cross(b.as_dvec3()).length() / (a.as_dvec3().length() * b.as_dvec3().length())
}

#[test]
fn snells_law_holds_and_the_refracted_ray_is_unit_and_goes_through() {
    // The tolerances of docs/numerics.md, over 200 000 random cases (fixed seed), η from 0.4 to 2.5:
    // |t| = 1 within 1e-6; η·sin θ₁ = sin θ₂ within 2e-5 relative (sines in f64, sin θ₂ >
    // 1e-3); t goes on through the surface (t·n < 0, like i); t lies in the plane of i and n.
    let mut rng = Rng(41);
    let (mut worst_len, mut worst_snell, mut worst_plane) = (0.0f32, 0.0f64, 0.0f64);
    let mut refracted = 0;
    for _ in 0..200_000 {
        let (i, n) = arriving(&mut rng);
        let eta = rng.range(0.4, 2.5) as f32;
        let Some(t) = refract(i, n, eta) else {
            continue;
        };
        refracted += 1;
        worst_len = worst_len.max((t.length() - 1.0).abs());
        assert!(
            t.dot(n) < 0.0 || i.dot(n) == 0.0,
            "refracted ray turned back: i {i}, n {n}, η {eta}, t {t}"
        );
        let (s1, s2) = (sine(i, n), sine(t, n));
        if s2 > 1e-3 {
            worst_snell = worst_snell.max((f64::from(eta) * s1 - s2).abs() / s2);
        }
        worst_plane = worst_plane.max(i.as_dvec3().cross(n.as_dvec3()).dot(t.as_dvec3()).abs());
    }
    // About half the cases have η > 1, and many of those are past the critical angle.
    assert!(refracted > 80_000, "only {refracted} refracted");
    assert!(worst_len <= 1e-6, "|t| off by {worst_len:e}");
    assert!(worst_snell <= 2e-5, "Snell off by {worst_snell:e} relative");
    assert!(
        worst_plane <= 1e-6,
        "t leaves the plane of i and n by {worst_plane:e}"
    );
}

#[test]
fn the_tir_decision_agrees_with_f64() {
    // Total internal reflection exactly when 1 − η²(1 − c₁²) < 0, decided in f64 on the
    // same f32 inputs; cases within 4 ulps of the critical angle are left out (there the f32
    // rounding of c₁ itself decides). Never a NaN.
    let mut rng = Rng(43);
    let mut checked = 0;
    for _ in 0..200_000 {
        let (i, n) = arriving(&mut rng);
        let eta = rng.range(1.0, 2.5) as f32;
        let c1 = -f64::from(n.dot(i));
        let k = 1.0 - f64::from(eta).powi(2) * (1.0 - c1 * c1);
        let cos_c = (1.0 - 1.0 / f64::from(eta).powi(2)).sqrt();
        if (c1 - cos_c).abs() <= 4.0 * f64::from(f32::EPSILON) {
            continue;
        }
        checked += 1;
        match refract(i, n, eta) {
            None => assert!(
                k < 0.0,
                "TIR reported below the critical angle: c₁ {c1}, η {eta}"
            ),
            Some(t) => {
                assert!(
                    k >= 0.0,
                    "refraction reported past the critical angle: c₁ {c1}, η {eta}"
                );
                assert!(
                    t.is_finite(),
                    "a refracted direction must be finite (no NaN from the square root: test for TIR first)"
                );
            }
        }
    }
    assert!(
        checked > 190_000,
        "most random cases should be checked; if not, the generator or the TIR filter changed"
    );
}

#[test]
fn the_critical_angle_of_glass_is_41_8103_degrees() {
    // θc = asin(1/1.5) = 41.8103149°. Sweep ±2000 ulps of cos θ around cos θc: the answer
    // must flip from refraction to TIR where f64 says it does.
    let theta_c = (1.0f64 / 1.5).asin().to_degrees();
    assert!(
        (theta_c - 41.810_314_9).abs() < 1e-7,
        "the critical angle of glass to air is asin(1/1.5) = 41.8103149°"
    );
    let cos_c = (theta_c.to_radians().cos()) as f32;
    let mut c = cos_c;
    for _ in 0..2000 {
        c = c.next_down();
    }
    for _ in 0..4000 {
        let s = (1.0 - f64::from(c) * f64::from(c)).sqrt() as f32;
        let i = Vec3::new(s, -c, 0.0);
        let k = 1.0 - 1.5f64.powi(2) * (1.0 - f64::from(c).powi(2));
        let got = refract(i, Vec3::Y, 1.5);
        if (f64::from(c) - f64::from(cos_c)).abs() > 4.0 * f64::from(f32::EPSILON) {
            assert_eq!(got.is_none(), k < 0.0, "cos θ = {c}: f64 says k = {k}");
        }
        c = c.next_up();
    }
}

/// The largest error of `cos θ₂` from each radicand, against f64 arithmetic on the same f32
/// inputs, over 200 000 evenly spaced `cos θ₁` in `[lo, hi]` (where f64 says no TIR).
fn cos_t_errors(eta: f32, lo: f64, hi: f64) -> (f64, f64) {
    let (mut rearranged, mut textbook) = (0.0f64, 0.0f64);
    let n = 200_000;
    for i in 0..n {
        let c = (lo + (hi - lo) * (f64::from(i) + 0.5) / f64::from(n)) as f32;
        let (e, cd) = (f64::from(eta), f64::from(c));
        let exact = 1.0 - e * e * (1.0 - cd * cd);
        if exact <= 0.0 {
            continue;
        }
        let textbook_k = 1.0 - eta * eta * (1.0 - c * c);
        let ours = f64::from(whitted::refraction::cos_transmitted(c, eta).unwrap_or(0.0));
        rearranged = rearranged.max((ours - exact.sqrt()).abs());
        textbook = textbook.max((f64::from(textbook_k.max(0.0).sqrt()) - exact.sqrt()).abs());
    }
    (rearranged, textbook)
}

#[test]
fn the_rearranged_radicand_wins_near_eta_1_and_not_near_total_internal_reflection() {
    // Near η = 1, for grazing rays (cos θ₁ in [1e-4, 0.05]), the textbook form forms 1 − c₁²
    // ≈ 1 and subtracts η²·that from 1: the difference is a few ulps of 1, all rounding,
    // and its root turns an ε-sized error into a √ε-sized one. The rearranged form never
    // forms 1 − c₁²: its terms are small, so its error is small with them. Measured:
    // 4.9e-8 against 1.6e-4.
    let (ours, textbook) = cos_t_errors(1.0001, 1e-4, 0.05);
    assert!(
        ours < 1e-6 && textbook > 1e-5,
        "near η = 1 the rearranged radicand should be far better for grazing rays: \
         rearranged {ours:e}, textbook {textbook:e}"
    );
    // Leaving glass (η = 1.5) within 0.01 of the critical cosine, both forms add terms of
    // size about 1.25 that cancel to near 0, so both are a few ε of 1 off before the root;
    // the rearranged form rounds (1 − η)(1 + η) = −1.25 as well and is no better here.
    // Measured: 3.2e-4 against 7.7e-5.
    let critical = (1.0 - 1.0 / 1.5f64.powi(2)).sqrt();
    let (ours, textbook) = cos_t_errors(1.5, critical - 0.01, critical + 0.01);
    assert!(
        ours >= textbook && ours < 1e-3,
        "near total internal reflection at η = 1.5 the rearranged radicand is no better \
         than the textbook one (and both stay below 1e-3): rearranged {ours:e}, textbook \
         {textbook:e}"
    );
}

#[test]
fn eta_1_is_exactly_the_identity_and_normal_incidence_goes_straight() {
    // With η = 1: k = 0·2 + c₁² = c₁² exactly, √(c₁²) = c₁ exactly (IEEE), so t = i with no
    // rounding at all. The textbook 1 − 1·(1 − c₁²) rounds twice and moves grazing rays.
    let mut rng = Rng(47);
    let mut textbook_worst = 0.0f32;
    for _ in 0..100_000 {
        let (i, n) = arriving(&mut rng);
        assert_eq!(
            refract(i, n, 1.0),
            Some(i),
            "η = 1 must leave {i} untouched"
        );
        let c1 = -n.dot(i);
        let c2 = (1.0 - (1.0 - c1 * c1)).sqrt();
        textbook_worst = textbook_worst.max(((c1 - c2) * n).length());
    }
    assert!(
        textbook_worst > 1e-5,
        "the textbook form should visibly move grazing rays, moved {textbook_worst:e}"
    );
    // Normal incidence: straight on, into any medium.
    for eta in [1.0 / 1.5, 1.5, 1.0 / 2.42] {
        let t = refract(-Vec3::Y, Vec3::Y, eta).unwrap();
        assert!((t + Vec3::Y).length() < 1e-7, "η {eta}: {t}");
    }
}

#[test]
fn a_slab_shifts_a_ray_sideways_and_sends_it_on_parallel() {
    // A glass slab 1 thick (η 1.5 in air): a ray at θ₁ enters, bends to θ₂ = asin(η_air
    // sin θ₁ / 1.5), crosses, and leaves parallel to itself, shifted sideways by
    //   d = thickness · sin(θ₁ − θ₂) / cos θ₂.
    // Both interfaces are worked by `interface` + `refract` as `trace` does. Tolerance 1e-5.
    let glass = Material::dielectric(index::GLASS);
    for degrees in [10.0f32, 30.0, 45.0, 60.0, 80.0] {
        let a = degrees.to_radians();
        let i = Vec3::new(a.sin(), -a.cos(), 0.0);
        // Top face y = 0, outward normal +y: the ray hits its front and goes in.
        let (n, eta) = interface(Vec3::Y, true, glass.ior, glass.outside_ior);
        let inside = refract(i, n, eta).unwrap().normalize();
        // Bottom face y = −1, outward normal −y: the ray, going down, hits its back and leaves.
        let (n, eta) = interface(-Vec3::Y, false, glass.ior, glass.outside_ior);
        let out = refract(inside, n, eta).unwrap().normalize();
        assert!(
            (out - i).abs().max_element() < 1e-6,
            "{degrees}°: a ray through a slab of glass must leave parallel to how it came \
             (Snell at the top face with η = 1/1.5, at the bottom with 1.5), but leaves along \
             {out}, came along {i}: check refract() and interface()'s η on the way out"
        );
        // Lateral shift: where the ray leaves the bottom, against where it would have been.
        let exit_x = inside.x / -inside.y;
        let straight_x = i.x / -i.y;
        let shift = (straight_x - exit_x) * a.cos();
        let t2 = (f64::from(index::AIR) * f64::from(a).sin() / 1.5).asin();
        let want = (f64::from(a) - t2).sin() / t2.cos();
        assert!(
            (f64::from(shift) - want).abs() < 1e-5,
            "{degrees}°: shift {shift}, formula {want}"
        );
    }
}

#[test]
fn fresnel_golden_values() {
    // R = ((1 − 1.5)/(1 + 1.5))² = 0.04 at normal incidence into glass.
    assert!(
        (fresnel_exact(1.0, 1.0 / 1.5) - 0.04).abs() < 1e-7,
        "R at normal incidence into glass is ((1 − 1.5)/(1 + 1.5))² = 0.04: check fresnel_exact"
    );
    // At 80° incidence into 1.5: R = 0.387704, refracted angle 41.036411° (docs/numerics.md).
    let c = 80f32.to_radians().cos();
    assert!(
        (fresnel_exact(c, 1.0 / 1.5) - 0.387_704).abs() < 1e-5,
        "R at 80° into glass of 1.5 is 0.387704 (exact Fresnel: the mean of R_s and R_p, each \
         from cos θ_i and the transmitted cos θ_t), got {}: check which cosine each term uses",
        fresnel_exact(c, 1.0 / 1.5)
    );
    let s = 80f32.to_radians().sin();
    let t = refract(Vec3::new(s, -c, 0.0), Vec3::Y, 1.0 / 1.5).unwrap();
    let angle = f64::from(t.x).atan2(-f64::from(t.y)).to_degrees();
    assert!(
        (angle - 41.036_411).abs() < 1e-4,
        "refracted angle {angle}°"
    );
    // At Brewster's angle atan(1.5) = 56.3099°, p-polarised light is not reflected at all:
    // R = R_s / 2, with R_s from its own formula.
    let b = 1.5f64.atan();
    assert!(
        (b.to_degrees() - 56.309_932).abs() < 1e-5,
        "Brewster's angle for glass is atan(1.5) = 56.309932°"
    );
    let (ci, ct) = (b.cos(), (1.0 - (b.sin() / 1.5).powi(2)).sqrt());
    let rs = ((ci - 1.5 * ct) / (ci + 1.5 * ct)).powi(2);
    assert!(
        (f64::from(fresnel_exact(b.cos() as f32, 1.0 / 1.5)) - rs / 2.0).abs() < 1e-6,
        "at Brewster's angle R_p = 0, so R = R_s / 2: check the p-polarised term of fresnel_exact"
    );
}

/// Exact Fresnel reflectance in f64, for the oracle: `cos_i` and `eta = η₁/η₂`.
fn fresnel_f64(cos_i: f64, eta: f64) -> f64 {
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return 1.0;
    }
    let ct = k.sqrt();
    let rs = (eta * cos_i - ct) / (eta * cos_i + ct);
    let rp = (eta * ct - cos_i) / (eta * ct + cos_i);
    0.5 * (rs * rs + rp * rp)
}

/// T on its own, in f64, from the amplitude transmission coefficients:
/// `t_s = 2η₁c₁/(η₁c₁ + η₂c₂)`, `t_p = 2η₁c₁/(η₂c₁ + η₁c₂)`,
/// `T = (η₂c₂)/(η₁c₁)·(t_s² + t_p²)/2`; 0 past the critical angle.
fn transmitted_f64(c1: f64, eta: f64) -> f64 {
    let (e1, e2) = (eta, 1.0);
    let s2 = e1 * e1 * (1.0 - c1 * c1);
    if s2 >= 1.0 {
        return 0.0;
    }
    let c2 = (1.0 - s2).sqrt();
    let ts = 2.0 * e1 * c1 / (e1 * c1 + e2 * c2);
    let tp = 2.0 * e1 * c1 / (e2 * c1 + e1 * c2);
    (e2 * c2) / (e1 * c1) * (ts * ts + tp * tp) / 2.0
}

#[test]
fn fresnel_reflected_and_transmitted_energy_add_to_one() {
    // R from the tracer (f32) plus T worked on its own (f64, above) must be 1. How close
    // depends on the angle, and the bound comes from the problem's conditioning, not from a
    // constant: near the critical angle R(cos θ) is steep (dR/dc grows like 1/cos θ₂, which
    // goes to infinity), so even the exact R of a cosine a few ulps away is far off. The f32
    // work is exact for an input within a few ulps of the one given — rounding (η·c)² and
    // the radicand's sum amounts to moving cos θ by about 2 ulps — so R_f32(c) + T(c) must
    // be within the spread of R over c·(1 ± 4ε), plus 1e-6 for the divisions and squares
    // that follow. Checked at 1001 cosines from 0 to 1 for four interfaces, and at every
    // ulp within ±3000 ulps of the critical cosine for glass 1.5 → 1 and diamond 2.42 → 1.
    let eps = f64::from(f32::EPSILON);
    for eta in [1.0 / 1.5, 1.5, 1.0 / 2.42, 2.42] {
        let e = f64::from(eta as f32);
        let mut cosines: Vec<f32> = (0..=1000).map(|k| k as f32 / 1000.0).collect();
        if e > 1.0 {
            let critical = (1.0 - 1.0 / (e * e)).sqrt() as f32;
            let mut c = critical;
            for _ in 0..3000 {
                c = c.next_down();
            }
            for _ in 0..6000 {
                cosines.push(c);
                c = c.next_up();
            }
        }
        let (mut worst, mut worst_bound) = (0.0f64, 0.0f64);
        for c in cosines.into_iter().filter(|&c| c > 0.0) {
            let c1 = f64::from(c);
            let (r, t) = (
                f64::from(fresnel_exact(c, eta as f32)),
                transmitted_f64(c1, e),
            );
            // The oracle agrees with itself: R + T = 1 in f64 to 1e-12.
            assert!(
                (fresnel_f64(c1, e) + t - 1.0).abs() < 1e-12,
                "oracle at η {e}, cos {c1}"
            );
            let spread = [c1 * (1.0 - 4.0 * eps), (c1 * (1.0 + 4.0 * eps)).min(1.0)]
                .into_iter()
                .map(|c| (fresnel_f64(c, e) - fresnel_f64(c1, e)).abs())
                .fold(0.0, f64::max);
            let error = (r + t - 1.0).abs();
            assert!(
                error <= spread + 1e-6,
                "η {e}, cos θ {c1}: R {r} + T {t} = {}, off by {error:e}; the conditioning \
                 allows {spread:e} here",
                r + t
            );
            worst = worst.max(error);
            worst_bound = worst_bound.max(spread);
        }
        println!(
            "η {e:.4}: |R + T − 1| up to {worst:.1e} (conditioning allows up to {worst_bound:.1e})"
        );
    }
}

#[test]
fn schlicks_largest_error_is_as_measured() {
    // Hard case (docs/numerics.md): Schlick's largest error against the exact formula is
    // 0.0357 for 1 → 1.5 and 0.0757 for 1 → 2.42 (an f64 sweep of 100 001 angles gives
    // 0.035693 and 0.075691). Swept here in f32 over 10 001 angles; held to ±0.002.
    let mut text = String::new();
    for (eta_out, want) in [(1.5f32, 0.0357), (2.42, 0.0757)] {
        let worst = (0..=10_000)
            .map(|k| {
                let c = k as f32 / 10_000.0;
                (schlick(c, 1.0 / eta_out) - fresnel_exact(c, 1.0 / eta_out)).abs()
            })
            .fold(0.0f32, f32::max);
        assert!(
            (worst - want).abs() < 0.002,
            "1 → {eta_out}: largest Schlick error {worst}, expected {want}"
        );
        text.push_str(&format!(
            "1 → {eta_out}: largest |Schlick − exact| = {worst:.4}\n"
        ));
    }
    crate::reviewed_snapshot!("schlick_error", text);
}

#[test]
fn a_bubble_in_glass_bends_light_as_its_four_interfaces_say() {
    // What the tracer supports for nested media: each surface names the index on either
    // side (`ior` inside, `outside_ior` outside). A glass ball of radius 2 holding a bubble
    // of air of radius 1 at its centre: the bubble's sphere has ior 1.0 inside and 1.5
    // outside. A ray 0.5 off the axis crosses air→glass, glass→air, air→glass, glass→air.
    // The oracle follows the same path in f64 with Snell's law; the tracer's last refracted
    // ray must point the same way within 1e-4 (four f32 refractions and intersections).
    let glass = Material::dielectric(index::GLASS);
    let bubble = Material {
        ior: 1.0,
        outside_ior: index::GLASS,
        ..Material::dielectric(1.0)
    };
    let scene = Scene::new(
        CameraSettings::look_at(Vec3::new(0.0, 0.5, 10.0), Vec3::ZERO, 45.0),
        Vec3::ZERO,
    )
    .with("glass ball", Shape::sphere(Vec3::ZERO, 2.0), glass)
    .with("bubble", Shape::sphere(Vec3::ZERO, 1.0), bubble);
    let ray = Ray::new(Vec3::new(0.0, 0.5, 10.0), -Vec3::Z).unwrap();
    let (_, ctx) = common::trace_ray(
        &scene,
        &ray,
        TraceSettings {
            max_depth: 4,
            ..TraceSettings::DEFAULT
        },
        true,
    );
    let log = ctx.rays.unwrap();
    // Follow the refracted child at each step.
    let mut node = 0;
    for crossing in 1..=4 {
        node = log
            .nodes
            .iter()
            .position(|n| n.parent == Some(node) && n.kind == RayKind::Refraction)
            .unwrap_or_else(|| {
                panic!(
                    "crossing {crossing} of 4 (air→glass→air→glass→air, 0.5 off the axis, all \
                     far from the critical angle) spawned no refracted ray: refract() must give \
                     t = η·i + (η·c₁ − c₂)·n, a unit direction into the second medium"
                )
            });
    }
    let got = log.nodes[node].ray.dir().as_dvec3();

    // The oracle: the same four crossings in f64.
    let sphere_hit = |o: DVec3, d: DVec3, r: f64, inside: bool| {
        let b = o.dot(d);
        let c = o.length_squared() - r * r;
        let root = (b * b - c).sqrt();
        let t = if inside { -b + root } else { -b - root };
        o + t * d
    };
    let snell = |d: DVec3, outward: DVec3, n1: f64, n2: f64| {
        let n = if d.dot(outward) < 0.0 {
            outward
        } else {
            -outward
        };
        let eta = n1 / n2;
        let c1 = -n.dot(d);
        let c2 = (1.0 - eta * eta * (1.0 - c1 * c1)).sqrt();
        (eta * d + (eta * c1 - c2) * n).normalize()
    };
    let (air, g) = (f64::from(index::AIR), f64::from(index::GLASS));
    let mut o = DVec3::new(0.0, 0.5, 10.0);
    let mut d = DVec3::new(0.0, 0.0, -1.0);
    for (radius, inside, n1, n2) in [
        (2.0, false, air, g),
        (1.0, false, g, 1.0),
        (1.0, true, 1.0, g),
        (2.0, true, g, air),
    ] {
        o = sphere_hit(o, d, radius, inside);
        d = snell(d, o.normalize(), n1, n2);
    }
    assert!(
        (got - d).length() < 1e-4,
        "after the bubble the ray goes {got}; Snell's law at the four crossings (in f64) sends \
         it along {d}: check η at each interface (η₁/η₂, the index it leaves over the index \
         it enters, inverted on the way out) and refract()"
    );
    // The bubble spreads the beam: the ray leaves bent away from the axis, not towards it.
    assert!(d.y > 0.0, "a bubble is a diverging lens");
}

#[test]
fn under_water_rays_past_the_critical_angle_reflect_totally() {
    // The underwater scene: centre column, from the top row (steep, inside Snell's window)
    // to the middle row (shallow). asin(1.0003/1.33) = 48.8°: a ray steeper than that from
    // the vertical escapes (a refracted child), a shallower one reflects with weight 1 (a
    // reflected child only). Both kinds must occur in the column.
    let (_, _, steep) = render_chapter(
        EXE,
        "ch06_underwater_steep",
        &[
            "--scene",
            "underwater",
            "--explain",
            "320,20",
            "--max-depth",
            "1",
        ],
    );
    let (_, _, shallow) = render_chapter(
        EXE,
        "ch06_underwater_shallow",
        &[
            "--scene",
            "underwater",
            "--explain",
            "320,240",
            "--max-depth",
            "1",
        ],
    );
    assert!(
        steep.contains("refraction ray from"),
        "a steep ray should leave the water:\n{steep}"
    );
    assert!(
        !shallow.contains("refraction ray")
            && shallow.contains("reflection ray")
            && shallow.contains("weight (1.0000, 1.0000, 1.0000)"),
        "a shallow ray should be totally reflected:\n{shallow}"
    );
    let reviewed = format!("$ --explain 320,20\n{steep}\n$ --explain 320,240\n{shallow}");
    crate::reviewed_snapshot!("underwater_probe_trees", reviewed);
}

#[test]
fn probe_pixel_ray_tree_is_as_reviewed() {
    // Reviewed by hand at depth 2: the centre pixel hits the glass sphere (centre (0,1,0),
    // r 1) almost head on, t ≈ 6: Fresnel R ≈ 0.04 at normal incidence (the reflected child
    // carries 0.04, the refracted 0.96), the refracted ray crosses the diameter (≈ 2) and
    // leaves through the back.
    let (_, _, stdout) = render_chapter(
        EXE,
        "ch06_probe",
        &["--explain", "320,240", "--max-depth", "2"],
    );
    crate::reviewed_snapshot!("ch06_probe_tree", stdout);
}

#[test]
fn an_index_ratio_that_is_not_a_positive_finite_number_refracts_nothing() {
    // η = η₁/η₂ of real media is positive and finite. Zero, a negative ratio, infinity and
    // NaN must give no refracted ray, not a number: at η = 0 the radicand would be
    // exactly 1 (a ray "refracted" straight along the normal), at η < 0 a real-looking
    // answer for a medium that cannot exist.
    use whitted::refraction::cos_transmitted;
    for eta in [0.0, -0.0, -1.5, f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        assert_eq!(
            cos_transmitted(0.5, eta),
            None,
            "η = {eta} is no ratio of two media's indices: cos_transmitted must refuse it"
        );
    }
}

#[test]
fn schlick_leaving_glass_uses_the_angle_outside() {
    // Glass to air (η = 1.5), cos θᵢ = 0.9: Schlick's θ is on the lower-index side, the
    // transmitted angle, cos θₜ = √(1 − 2.25·(1 − 0.81)) = √0.5725 = 0.756637. With
    // R₀ = 0.04: R = 0.04 + 0.96·(1 − 0.756637)⁵ = 0.0408194. (Using θᵢ instead would give
    // 0.04 + 0.96·0.1⁵ = 0.0400096.)
    let want = 0.04 + 0.96 * (1.0f64 - 0.5725f64.sqrt()).powi(5);
    let got = f64::from(schlick(0.9, 1.5));
    assert!(
        (got - want).abs() < 1e-6,
        "Schlick leaving glass: R = {got}, want {want} = R₀ + (1 − R₀)(1 − cos θ)⁵ with \
         R₀ = ((1 − η)/(1 + η))² = 0.04 and θ the angle outside, the transmitted one"
    );
}

#[test]
fn an_index_ratio_outside_the_domain_reflects_everything() {
    // Both Fresnel formulas answer 1 (all reflected, nothing refracted) for a ratio that no
    // two media have, as they do on total internal reflection.
    for eta in [-1.5, f32::INFINITY, f32::NAN] {
        assert_eq!(fresnel_exact(0.5, eta), 1.0, "exact Fresnel at η = {eta}");
        assert_eq!(schlick(0.5, eta), 1.0, "Schlick at η = {eta}");
    }
}

#[test]
fn tinted_glass_filters_both_rays_by_its_colour() {
    // Normal incidence from air into glass (η = 1/1.5): R = ((1 − 1.5)/(1 + 1.5))² = 0.04.
    // With transmission T = (0.5, 1, 1) and no mirror colour, the reflected ray carries
    // R·T = (0.02, 0.04, 0.04) and the refracted one (1 − R)·T = (0.48, 0.96, 0.96).
    use whitted::refraction::{Fresnel, split};
    let t = Vec3::new(0.5, 1.0, 1.0);
    let s = split(
        Vec3::ZERO,
        t,
        -Vec3::Y,
        (Vec3::Y, 1.0 / 1.5),
        Fresnel::Exact,
    );
    let (want_r, want_t) = (Vec3::new(0.02, 0.04, 0.04), Vec3::new(0.48, 0.96, 0.96));
    assert!(
        (s.k_r - want_r).abs().max_element() < 1e-6 && (s.k_t - want_t).abs().max_element() < 1e-6,
        "split of tinted glass: k_r {} (want {want_r}), k_t {} (want {want_t})",
        s.k_r,
        s.k_t
    );
}

#[test]
fn fresnel_is_fed_the_cosine_of_the_incident_ray_at_an_oblique_angle() {
    // From air into glass (η = 1/1.5) at 45°: Fresnel's exact reflectance is the mean of
    // r_s = ((cos θi − 1.5 cos θt)/(cos θi + 1.5 cos θt))² = 0.09202 and
    // r_p = ((cos θt − 1.5 cos θi)/(cos θt + 1.5 cos θi))² = 0.00847 with cos θt = 0.88192:
    // R = 0.050240 (f64). Fed the transmitted cosine instead, it would be R(28.1°) = 0.0411.
    let a = 45f32.to_radians();
    let d = Vec3::new(a.sin(), -a.cos(), 0.0);
    let s = whitted::refraction::split(
        Vec3::ZERO,
        Vec3::ONE,
        d,
        (Vec3::Y, 1.0 / 1.5),
        whitted::refraction::Fresnel::Exact,
    );
    assert!(
        (s.k_r - Vec3::splat(0.050240)).abs().max_element() < 1e-5,
        "at 45° from air into glass the reflected share is R = 0.050240 (cos θi = 0.7071 \
         goes to Fresnel), got {}; 0.0411 would mean the refracted ray's cosine was used",
        s.k_r
    );
    assert!(
        (s.k_t - Vec3::splat(1.0 - 0.050240)).abs().max_element() < 1e-5,
        "what is not reflected is refracted: T = 1 − R, got {}",
        s.k_t
    );
}
