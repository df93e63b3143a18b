//! No NaN from any finite input, and constructors that refuse what cannot be traced.
//!
//! Each case below once gave a wrong or non-finite answer through the public API; the
//! property test at the end throws random scenes and rays at the tracer (docs/numerics.md,
//! "Guards").

mod common;

use common::Rng;
use glam::DVec3;
use whitted::Vec3;
use whitted::camera::{Camera, CameraError, CameraSettings};
use whitted::intersection::{Plane, Shape, Sphere, SphereFormula};
use whitted::ray::{GeometryError, Ray, TRange};
use whitted::refraction::{fresnel_exact, refract, schlick};
use whitted::scene::{Material, Scene};
use whitted::tracer::{TraceSettings, Tracer};

fn camera() -> CameraSettings {
    CameraSettings::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 45.0)
}

#[test]
fn fresnel_at_eta_1_is_zero_at_every_angle() {
    // η = 1: no interface, nothing reflected. The exact formula is 0/0 at cos θ = 0, and
    // (η·cos θ)² underflows below cos θ ≈ 1e-22, which used to give R = 1.
    for cos in [0.0, 1e-38, 1e-30, 1e-22, 1e-10, 0.5, 1.0] {
        assert_eq!(
            fresnel_exact(cos, 1.0),
            0.0,
            "exact Fresnel at η = 1, cos θ = {cos}"
        );
        assert_eq!(schlick(cos, 1.0), 0.0, "Schlick at η = 1, cos θ = {cos}");
    }
}

#[test]
fn a_tangent_ray_through_an_index_matched_ball_sees_the_sky() {
    // A dielectric of index 1 in a medium of index 1 (outside_ior 1.0): the ray from
    // (−5, 1, 0) along +x touches the unit sphere at (0, 1, 0), exactly tangentially. There
    // is no interface: R = 0, the refracted ray goes straight on, and with no lights the
    // pixel is the sky, (0.2, 0.4, 0.6). It used to be (NaN, NaN, NaN): fresnel_exact(0, 1)
    // is 0/0.
    let sky = Vec3::new(0.2, 0.4, 0.6);
    let matched = Material {
        outside_ior: 1.0,
        ..Material::dielectric(1.0)
    };
    let scene = Scene::new(camera(), sky).with("ball", Shape::sphere(Vec3::ZERO, 1.0), matched);
    let ray = Ray::new(Vec3::new(-5.0, 1.0, 0.0), Vec3::X).unwrap();
    let color = Tracer::new(&scene, TraceSettings::DEFAULT).trace_primary(&ray);
    assert!(
        (color - sky).abs().max_element() < 1e-6,
        "an index-matched ball must be invisible, got {color}"
    );
}

#[test]
fn spheres_that_cannot_be_traced_are_refused() {
    // Radius 0 or −0 (r² = 0: the hit point is the centre and its normal 0/0), negative,
    // NaN, r² that underflows (1e-20) or overflows (1e20), and a sphere smaller than the f32
    // spacing at its centre (radius 1e-3 at x = 1e6, where f32 numbers are 0.0625 apart).
    for radius in [0.0, -0.0, -1.0, f32::NAN, 1e-20, 1e20] {
        assert!(
            matches!(
                Sphere::new(Vec3::ZERO, radius),
                Err(GeometryError::BadRadius(_))
            ),
            "radius {radius} must be refused as a bad radius"
        );
    }
    assert_eq!(
        Sphere::new(Vec3::new(1e6, 0.0, 0.0), 1e-3),
        Err(GeometryError::RadiusBelowSpacing {
            radius: 1e-3,
            spacing: 0.0625
        })
    );
    assert_eq!(
        Sphere::new(Vec3::new(f32::NAN, 0.0, 0.0), 1.0),
        Err(GeometryError::PointNotFinite)
    );
    // Just inside the domain: radius 1e-3 at 1e4, where the spacing is 2⁻¹⁰ ≈ 9.8e-4.
    assert!(Sphere::new(Vec3::new(1e4, 0.0, 0.0), 1e-3).is_ok());
    // The edge itself: a radius of exactly the spacing (0.0625 at 1e6) is accepted. Some
    // coordinate of r·n is at least r/√3 ≈ 0.58 spacings, more than the half spacing a
    // point must be within to round onto the centre; one f32 step less is refused.
    assert!(
        Sphere::new(Vec3::new(1e6, 0.0, 0.0), 0.0625).is_ok(),
        "a radius of exactly the spacing is traceable"
    );
    assert!(
        Sphere::new(Vec3::new(1e6, 0.0, 0.0), 0.0625f32.next_down()).is_err(),
        "a radius below the spacing is refused"
    );
}

#[test]
fn a_plane_scaled_and_moved_is_where_its_points_went() {
    // Chapter 4's scaled scenes take every point p to 1000·p + offset. The plane y = 1
    // (through (3, 1, −2), normal +y) then becomes y = 1000 + 5 = 1005, and a ray straight
    // down from y = 2000 meets it at t = 995 exactly (every number here is an integer that
    // f32 holds). The chapter's own ×1000 test moves the scene along x and z only, where a
    // floor through the origin cannot show a wrong move.
    let plane = Plane::new(Vec3::new(3.0, 1.0, -2.0), Vec3::Y)
        .and_then(|p| p.scaled_and_moved(1000.0, Vec3::new(7.0, 5.0, 0.0)))
        .expect("a finite plane scales to a finite plane");
    let down = Ray::new(Vec3::new(0.0, 2000.0, 0.0), -Vec3::Y).unwrap();
    assert_eq!(
        plane.hit_t(&down, TRange::FORWARD),
        Some(995.0),
        "the plane y = 1 scaled by 1000 and moved up by 5 is y = 1005 (Plane::scaled_and_moved)"
    );
}

#[test]
fn a_grazing_chord_from_the_surface_of_a_big_sphere_is_found() {
    // From a point exactly on a sphere of radius 1000 (Pythagorean points: 600² + 800² = 1000²,
    // and so on), a ray tilted θ into the sphere from its tangent plane runs along a chord
    // and leaves at t = 2r·sin θ = −2 f·d/|d|² (f the origin from the centre; worked out in
    // f64 from the same f32 direction). At θ = 1–3e-4 the closest-approach discriminant
    // r²·sin²θ = 0.01–0.09 is smaller than its own f32 rounding (a few ulps of r² = 1e6, each
    // 0.0625), and for 11 of these 144 rays it comes out below zero. The quick reject in
    // `roots_stable` must leave such rays to the f64 path: its margin, 16ε·r², has to grow
    // with r² (one scaled the other way, 16ε/r², is the same at r = 1 and drops those 11).
    let r = 1000.0f32;
    let sphere = Sphere::new(Vec3::ZERO, r).unwrap();
    let mut wrong = Vec::new();
    for (x, y) in [(600.0f32, 800.0f32), (280.0, 960.0), (936.0, 352.0)] {
        let p = Vec3::new(x, y, 0.0);
        let n = p / r;
        let tangent = Vec3::new(-n.y, n.x, 0.0);
        for k in 0..16 {
            let psi = k as f32 * 0.39;
            let along = tangent * psi.cos() + Vec3::Z * psi.sin();
            for theta in [1e-4f32, 2e-4, 3e-4] {
                let ray = Ray::new(p, along * theta.cos() - n * theta.sin()).unwrap();
                let (f, d) = (p.as_dvec3(), ray.dir().as_dvec3());
                let expected = -2.0 * f.dot(d) / d.length_squared();
                let got = sphere.hit_t(&ray, TRange::FORWARD, SphereFormula::Stable);
                // 1e-3 relative: the f64 path's t is the f64 root rounded to f32 (a few
                // 1e-8); the closest-approach form, wrong for rays from the surface, is off
                // here by per cents (Sphere::roots_from_surface's doc), so it cannot pass.
                if got.is_none_or(|t| (f64::from(t) - expected).abs() > 1e-3 * expected) {
                    wrong.push(format!("θ {theta}, ψ {psi}: {got:?}, not {expected:.6}"));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "grazing chords from the surface of a sphere of radius 1000 missed or misplaced \
         (Sphere::roots_stable's quick reject, or roots_from_surface): {} of 144\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

#[test]
fn a_hit_point_that_rounds_onto_the_centre_still_gets_a_finite_normal() {
    // A sphere only about one f32 spacing across (radius 0.07 at x = 1e6, spacing 0.0625),
    // hit by a ray along +x from the origin: o + t·d can round onto the centre itself, and
    // p − c is then zero. The point is taken on the side facing the ray: normal −x.
    let sphere = Sphere::new(Vec3::new(1e6, 0.0, 0.0), 0.07).unwrap();
    let surface = sphere.surface_at(sphere.center(), Vec3::X);
    assert_eq!(surface.normal, -Vec3::X, "the normal faces the ray");
    assert!(surface.point.is_finite() && surface.error.is_finite());
    let scene = Scene::new(camera(), Vec3::ZERO).with(
        "speck",
        Shape::Sphere(sphere),
        Material::matte(Vec3::ONE),
    );
    let ray = Ray::new(Vec3::ZERO, Vec3::X).unwrap();
    let hit = scene
        .closest_hit(&ray, TRange::FORWARD)
        .expect("the ray runs through the sphere");
    assert!(
        hit.point.is_finite() && hit.normal.is_finite() && hit.error.is_finite(),
        "{hit:?}"
    );
}

#[test]
fn a_ray_with_a_huge_direction_from_inside_a_sphere_finds_the_far_wall() {
    // Direction (0, 0, −1e30): |d|² overflows, and normalising unscaled gave a zero vector,
    // which then "hit" the sphere at t ≈ 0.927. Scaled first, it is −z. From (0.1, 0.2, 0.3)
    // inside the unit sphere, the far wall along −z is at z = −√(1 − 0.1² − 0.2²), so
    // t = 0.3 + √0.95 = 1.2746794 (tolerance 1e-6: a few roundings of numbers near 1).
    let sphere = Sphere::new(Vec3::ZERO, 1.0).unwrap();
    for scale in [1e30, 1e-20, 1.0] {
        let ray = Ray::new(Vec3::new(0.1, 0.2, 0.3), Vec3::new(0.0, 0.0, -scale)).unwrap();
        assert_eq!(ray.dir(), -Vec3::Z, "direction of length {scale}");
        let t = sphere
            .hit_t(&ray, TRange::FORWARD, SphereFormula::Stable)
            .expect("the far wall");
        assert!(
            (f64::from(t) - (0.3 + 0.95f64.sqrt())).abs() < 1e-6,
            "t = {t}"
        );
    }
}

#[test]
fn optics_outside_their_domain_answer_as_documented() {
    let i = Vec3::new(0.6, -0.8, 0.0);
    // No medium has an index of 0, a negative or an infinite one: no refracted ray.
    for eta in [0.0, -1.5, f32::INFINITY, f32::NAN] {
        assert_eq!(refract(i, Vec3::Y, eta), None, "η = {eta}");
        assert_eq!(fresnel_exact(0.8, eta), 1.0, "exact Fresnel, η = {eta}");
        assert_eq!(schlick(0.8, eta), 1.0, "Schlick, η = {eta}");
    }
    // A cosine outside [0, 1] is clamped: −0.5 counts as grazing, all reflected (it was
    // 280.3, a reflectance no surface has).
    assert_eq!(fresnel_exact(-0.5, 0.667), 1.0);
    assert!((fresnel_exact(1.0 + 1e-7, 1.0 / 1.5) - 0.04).abs() < 1e-7);
    // NaN in gives the same answer from both formulas: 1 (Schlick used to give NaN).
    assert_eq!(fresnel_exact(f32::NAN, 0.667), 1.0);
    assert_eq!(schlick(f32::NAN, 0.667), 1.0);
}

#[test]
fn cameras_planes_materials_and_lights_that_cannot_be_used_are_refused() {
    let mut settings = camera();
    settings.position.x = f32::NAN;
    assert_eq!(
        Camera::new(&settings, 4, 3),
        Err(CameraError::BadPosition),
        "a camera at NaN"
    );
    // A zero normal used to become NaN; a normal of length 1e-30 normalises fine.
    assert_eq!(
        Plane::new(Vec3::ZERO, Vec3::ZERO),
        Err(GeometryError::BadDirection)
    );
    assert_eq!(
        Plane::new(Vec3::ZERO, Vec3::new(0.0, 1e-30, 0.0)).map(|p| p.normal()),
        Ok(Vec3::Y)
    );
    let scene = Scene::new(camera(), Vec3::ZERO)
        .with(
            "ok",
            Shape::sphere(Vec3::ZERO, 1.0),
            Material::matte(Vec3::ONE),
        )
        .with(
            "shrunk",
            Shape::sphere(Vec3::ZERO, -1.0),
            Material::matte(Vec3::ONE),
        )
        .with(
            "dark",
            Shape::sphere(Vec3::X, 1.0),
            Material::matte(Vec3::new(-0.5, 0.0, 0.0)),
        )
        .with(
            "no index",
            Shape::sphere(Vec3::Y, 1.0),
            Material::dielectric(0.0),
        )
        .with_light(Vec3::new(f32::NAN, 1.0, 1.0), Vec3::ONE);
    assert_eq!(scene.objects().len(), 1, "only the valid object is kept");
    assert!(scene.lights.is_empty(), "the NaN light is left out");
    let reason = scene
        .check()
        .expect_err("a scene that refused things is unusable");
    for part in [
        "object \"shrunk\": the radius -1",
        "object \"dark\": the colour",
        "object \"no index\": the index of refraction 0",
        "light at",
    ] {
        assert!(
            reason.contains(part),
            "the reason should say {part:?}: {reason}"
        );
    }
    assert!(!reason.contains('\n'), "one line: {reason}");
    // A material changed after the fact (its fields are public) is caught too.
    let mut ok = Scene::new(camera(), Vec3::ZERO).with(
        "ok",
        Shape::sphere(Vec3::ZERO, 1.0),
        Material::matte(Vec3::ONE),
    );
    assert_eq!(ok.check(), Ok(()));
    ok.objects_mut()[0].material.ior = f32::NAN;
    assert!(ok.check().is_err());
}

// ---- The property test -------------------------------------------------------------------

/// The hit of `ray` on `sphere` as f64 sees it, for the same f32 inputs, and whether f32 can
/// be expected to agree: `None` for a miss; `Some((t, decidable))`.
///
/// Undecidable, and left out of the comparison: a line that passes the sphere within
/// rounding of tangent (|Δ| below 64ε·r·(r + |f|), the error of the f32 discriminant with
/// margin), or a far root within 64ε·(|f| + r) of t = 0 (an origin on the surface leaving
/// it, where hit or miss turns on which side the rounded origin fell). The near root's sign
/// decides which hit, not whether there is one.
fn oracle(sphere: &Sphere, ray: &Ray) -> Option<(f64, bool)> {
    let f = ray.origin().as_dvec3() - sphere.center().as_dvec3();
    let d = ray.dir().as_dvec3();
    let r = f64::from(sphere.radius());
    let a = d.dot(d);
    let disc = a * r * r - f.cross(d).length_squared();
    let eps = f64::from(f32::EPSILON);
    let size = f.length() + r;
    let decidable_line = disc.abs() > 64.0 * eps * r * size;
    if disc < 0.0 {
        return if decidable_line {
            None
        } else {
            Some((f64::NAN, false))
        };
    }
    let b = f.dot(d);
    let q = -(b + disc.sqrt().copysign(b));
    let (t0, t1) = ((f.length_squared() - r * r) / q, q / a);
    let (t0, t1) = (t0.min(t1), t0.max(t1));
    let near_zero = |t: f64| t.abs() <= 64.0 * eps * size;
    let decidable = decidable_line && !near_zero(t1);
    match [t0, t1].into_iter().find(|&t| t > 0.0) {
        Some(t) => Some((t, decidable)),
        None if decidable => None,
        None => Some((f64::NAN, false)),
    }
}

/// A random material: matte, mirror, glass of a random index, or index-matched.
fn material(rng: &mut Rng) -> Material {
    match (rng.unit() * 4.0) as u32 {
        0 => Material::matte(Vec3::new(0.8, 0.5, 0.2)),
        1 => Material::mirror(Vec3::splat(0.9)),
        2 => Material::dielectric(rng.range(1.0, 2.5) as f32),
        _ => {
            let n = [1.0, 1.0003, 1.33][(rng.unit() * 3.0) as usize];
            Material {
                outside_ior: n,
                ..Material::dielectric(n)
            }
        }
    }
}

/// A random scene of one to three spheres (radius 1e-3 to 1e3, centre up to 1e4 from the
/// origin) through the checked constructors, with a light; spheres the constructor
/// refuses (smaller than the f32 spacing at their centre) are redrawn.
fn scene(rng: &mut Rng) -> Scene {
    let mut scene = Scene::new(camera(), Vec3::new(0.3, 0.5, 0.7))
        .with_light(Vec3::new(3.0, 40.0, 10.0), Vec3::ONE);
    let count = 1 + (rng.unit() * 3.0) as usize;
    while scene.objects().len() < count {
        let radius = 10f64.powf(rng.range(-3.0, 3.0)) as f32;
        let center = (rng.unit_vector() * 10f64.powf(rng.range(0.0, 4.0))).as_vec3();
        let m = material(rng);
        if let Ok(sphere) = Shape::sphere(center, radius) {
            scene = scene.with("s", Ok(sphere), m);
        }
    }
    scene
}

/// A random ray at a random sphere of `scene`: from far away, from its surface, or from
/// inside it; aimed at it, grazing it, or anywhere.
fn ray(rng: &mut Rng, scene: &Scene) -> Ray {
    let k = (rng.unit() * scene.objects().len() as f64) as usize;
    let Shape::Sphere(s) = scene.objects()[k].shape() else {
        unreachable!("the random scenes hold spheres")
    };
    let (c, r) = (s.center().as_dvec3(), f64::from(s.radius()));
    let n = rng.unit_vector();
    let origin = match (rng.unit() * 3.0) as u32 {
        0 => c + n * r * 10f64.powf(rng.range(0.0, 4.0)),
        1 => c + n * r,
        _ => c + n * r * rng.unit(),
    };
    let to_center = (c - origin).normalize_or(DVec3::Z);
    let dir = match (rng.unit() * 3.0) as u32 {
        // Aimed near the centre.
        0 => (to_center + rng.unit_vector() * 0.3).normalize(),
        // Grazing: along the tangent plane at the origin's point, tipped by 10⁻⁶ to 10⁻¹.
        1 => {
            let tangent = n.any_orthonormal_vector();
            let tip = 10f64.powf(rng.range(-6.0, -1.0)) * if rng.unit() < 0.5 { 1.0 } else { -1.0 };
            (tangent + n * tip).normalize()
        }
        _ => rng.unit_vector(),
    };
    Ray::new(origin.as_vec3(), dir.as_vec3()).expect("a finite origin and a unit direction")
}

/// Runs `cases` random cases: no panic, no non-finite colour, no hit with a non-finite
/// point, normal or error, and each sphere's hit or miss equal to the f64 oracle's outside
/// the band f32 cannot decide. Returns (cases compared with the oracle, cases undecidable).
fn random_cases(cases: usize, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut compared, mut undecidable) = (0, 0);
    let settings = TraceSettings {
        max_depth: 6,
        ..TraceSettings::DEFAULT
    };
    for case in 0..cases {
        let scene = scene(&mut rng);
        let ray = ray(&mut rng, &scene);
        let what = || format!("case {case}: {ray:?} at {:?}", scene.objects());
        let color = Tracer::new(&scene, settings).trace_primary(&ray);
        assert!(color.is_finite(), "{}: colour {color}", what());
        if let Some(hit) = scene.closest_hit(&ray, TRange::FORWARD) {
            assert!(
                hit.point.is_finite() && hit.normal.is_finite() && hit.error.is_finite(),
                "{}: {hit:?}",
                what()
            );
        }
        for object in scene.objects() {
            let Shape::Sphere(s) = *object.shape() else {
                continue;
            };
            let got = s.hit_t(&ray, TRange::FORWARD, SphereFormula::Stable);
            match oracle(&s, &ray) {
                Some((_, false)) => undecidable += 1,
                want => {
                    compared += 1;
                    assert_eq!(
                        got.is_some(),
                        want.is_some(),
                        "{}: f32 says {got:?}, f64 {want:?}",
                        what()
                    );
                }
            }
        }
    }
    (compared, undecidable)
}

#[test]
fn random_scenes_and_rays_never_give_nan_and_agree_with_f64() {
    // 10⁵ cases in a few seconds (the harness is unoptimised; the tracer is not).
    let (compared, undecidable) = random_cases(100_000, 2026);
    assert!(
        compared > 100_000,
        "too few hit-or-miss comparisons: {compared} ({undecidable} undecidable)"
    );
    // A third of the rays graze a sphere by 1e-6 to 1e-1 rad on purpose, some of them from
    // its surface: those within rounding of tangent are the undecidable ones, about 5 %.
    assert!(
        undecidable * 10 < compared,
        "the undecidable band should be a small share: {undecidable} of {compared}"
    );
}

#[test]
#[ignore = "a larger run, about half a minute: cargo test --test robustness -- --ignored"]
fn random_scenes_and_rays_never_give_nan_and_agree_with_f64_many() {
    let (compared, undecidable) = random_cases(20_000_000, 7);
    println!("{compared} compared with f64, {undecidable} undecidable");
}

#[test]
fn the_runner_refuses_a_scene_that_refused_something_and_writes_nothing() {
    // A student's scene with a sphere of radius −1: the runner says why (exit 1, one line)
    // instead of rendering a picture with a hole in it.
    use std::process::ExitCode;
    use whitted::app::SceneFn::Fixed;
    use whitted::app::{Chapter, Plain, run};
    fn broken() -> Scene {
        Scene::new(
            CameraSettings::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 45.0),
            Vec3::ZERO,
        )
        .with(
            "ball",
            Shape::sphere(Vec3::ZERO, -1.0),
            Material::matte(Vec3::ONE),
        )
    }
    let chapter = Chapter {
        name: "my_scene",
        number: 6,
        title: "a scene with a mistake",
        scenes: &[("broken", Fixed(broken))],
        settings: TraceSettings::DEFAULT,
        probe: (0.5, 0.5),
        leaves_out: &[],
        frame: whitted::cli::Frame::VGA,
        diagram: whitted::diagram::RAY_TREE,
        own: Plain(|t, r| t.trace_primary(r)),
    };
    let dir = common::scratch_dir("refused_scene");
    let out = dir.join("image.png");
    let args = ["--quiet", "--out", out.to_str().unwrap(), "--diagram"]
        .map(std::ffi::OsString::from)
        .into_iter()
        .chain([dir.join("diagram.png").into_os_string()]);
    let code = run(&chapter, args);
    assert_eq!(
        code,
        ExitCode::FAILURE,
        "an unusable scene is exit status 1"
    );
    assert!(
        std::fs::read_dir(&dir).unwrap().next().is_none(),
        "nothing may be written for an unusable scene"
    );
}

#[test]
fn every_counted_figure_has_a_slot_of_its_own() {
    // The render loop reads each slot of the thread's counts around every pixel; two
    // figures in one slot would add into each other and both be wrong.
    let figures = [
        &whitted::query::ACNE,
        &whitted::bvh::NODES,
        &whitted::bvh::TESTS,
    ];
    for (i, a) in figures.iter().enumerate() {
        assert!(
            a.slot < whitted::tally::SLOTS,
            "{} has slot {}, past the {} slots (whitted::tally::SLOTS)",
            a.name,
            a.slot,
            whitted::tally::SLOTS
        );
        for b in &figures[i + 1..] {
            assert_ne!(
                a.slot, b.slot,
                "{} and {} share slot {}: give each figure a slot of its own",
                a.name, b.name, a.slot
            );
        }
    }
}
