//! Chapter 3: direct illumination (ambient + Phong diffuse and specular).
//!
//! Known answers for a single point of a surface, derived in the comments from
//! `k_a·C·A + Σ [k_d·C·I·max(0, n·l) + k_s·I·max(0, r·v)^shininess]`, then properties
//! (Lambert's cosine, the highlight peak, linearity in the lights), the probe pixel's terms
//! as a snapshot, and the image and diagram against the references.

mod common;

use common::render_chapter;
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::{Hit, Shape};
use whitted::scene::{Material, Scene};
use whitted::shading::reflect;
use whitted::tracer::{TraceSettings, Tracer};

const EXE: &str = env!("CARGO_BIN_EXE_ch03_shading");

/// A scene holding one white object of `material` and the given white lights; ambient
/// light white.
fn scene(material: Material, lights: &[Vec3]) -> Scene {
    let mut s = Scene::new(
        CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 45.0),
        Vec3::ZERO,
    )
    .with(
        "surface",
        Shape::sphere(Vec3::new(0.0, 0.0, 1.0), 1.0),
        material,
    );
    for &p in lights {
        s = s.with_light(p, Vec3::ONE);
    }
    s
}

/// The point (0, 0, 0) of a surface whose normal is (0, 0, −1), seen from `eye` (a unit
/// vector from the point towards the eye).
fn shade(scene: &Scene, eye: Vec3) -> Vec3 {
    let hit = Hit {
        t: 1.0,
        point: Vec3::ZERO,
        normal: -Vec3::Z,
        geometric: -Vec3::Z,
        error: Vec3::ZERO,
        front_face: true,
        object: 0,
    };
    let no_shadows = TraceSettings {
        shadows: false,
        ..TraceSettings::DEFAULT
    };
    Tracer::new(scene, no_shadows).direct_illumination(&hit, eye)
}

fn assert_grey(got: Vec3, want: f32, tol: f32, why: &str) {
    assert!(
        (got - Vec3::splat(want)).abs().max_element() <= tol,
        "{why}: expected {want} in every channel (±{tol}), got {got}"
    );
}

const S: f32 = std::f32::consts::FRAC_1_SQRT_2;

#[test]
fn the_classic_known_answers() {
    // White plastic, k_a = 0.1, k_d = 0.9, k_s = 0.9, shininess 200, one white light.
    // The published values are rounded to 4 decimals, so the tolerance is 1e-4.
    let m = Material::plastic(Vec3::ONE);

    // Eye between the light and the surface: n·l = 1, r = n, r·v = 1:
    // 0.1 + 0.9·1 + 0.9·1 = 1.9.
    assert_grey(
        shade(&scene(m, &[Vec3::new(0.0, 0.0, -10.0)]), -Vec3::Z),
        1.9,
        1e-4,
        "eye between light and surface",
    );

    // Eye 45° off the normal: r·v = cos 45° = 0.7071, and 0.7071^200 ≈ 1e-30: no highlight.
    // 0.1 + 0.9 + 0 = 1.0.
    assert_grey(
        shade(
            &scene(m, &[Vec3::new(0.0, 0.0, -10.0)]),
            Vec3::new(0.0, S, -S),
        ),
        1.0,
        1e-4,
        "eye 45° off the normal: the highlight k_s·(r·v)^shininess is 0.9·0.7071^200 ≈ 0, so \
         ambient + diffuse = 1; a highlight here means the exponent (shininess) was lost",
    );

    // Light 45° off the normal, eye on the normal: n·l = 0.7071, r·v = 0.7071 again:
    // 0.1 + 0.9·0.7071 + 0 = 0.7364.
    assert_grey(
        shade(&scene(m, &[Vec3::new(0.0, 10.0, -10.0)]), -Vec3::Z),
        0.7364,
        1e-4,
        "light 45° off, eye on the normal",
    );

    // Eye on the reflection path of that light: r = v, r·v = 1:
    // 0.1 + 0.9·0.7071 + 0.9 = 1.6364.
    assert_grey(
        shade(
            &scene(m, &[Vec3::new(0.0, 10.0, -10.0)]),
            Vec3::new(0.0, -S, -S),
        ),
        1.6364,
        1e-4,
        "eye on the reflection path",
    );

    // Light behind the surface: n·l < 0, only the ambient term: 0.1.
    assert_grey(
        shade(&scene(m, &[Vec3::new(0.0, 0.0, 10.0)]), -Vec3::Z),
        0.1,
        1e-6,
        "light behind the surface",
    );
}

#[test]
fn diffuse_light_follows_lamberts_cosine() {
    // Diffuse only (k_a = 0, k_s = 0, k_d = 0.9): 0.9·cos θ for a light θ off the normal.
    // The light is 10 away, so l is exact to a few ulps: tolerance 1e-6.
    let m = Material {
        ambient: 0.0,
        ..Material::matte(Vec3::ONE)
    };
    for degrees in [0.0f32, 15.0, 30.0, 45.0, 60.0, 75.0, 89.0] {
        let (s, c) = degrees.to_radians().sin_cos();
        let got = shade(&scene(m, &[Vec3::new(0.0, 10.0 * s, -10.0 * c)]), -Vec3::Z);
        assert_grey(
            got,
            0.9 * c,
            1e-6,
            &format!("light {degrees}° off the normal"),
        );
    }
}

#[test]
fn the_highlight_peaks_where_r_equals_v() {
    // Light 30° off the normal in the y–z plane; its mirror direction is 30° off on the
    // other side. The highlight alone (k_a = k_d = 0, k_s = 0.9, shininess 50) is
    // 0.9·cos(δ)^50 for an eye δ away from the mirror direction: 0.9 at δ = 0, falling on
    // both sides. Tolerance 1e-5 (a few roundings of the unit vectors).
    let m = Material {
        ambient: 0.0,
        diffuse: 0.0,
        ..Material::plastic(Vec3::ONE).with_shininess(50.0)
    };
    let s = scene(m, &[Vec3::new(0.0, 10.0 * 0.5, -10.0 * 0.75f32.sqrt())]);
    for delta in [-20.0f32, -10.0, -3.0, 0.0, 3.0, 10.0, 20.0] {
        let a = (-30.0 + delta).to_radians();
        let eye = Vec3::new(0.0, a.sin(), -a.cos());
        let want = 0.9 * delta.to_radians().cos().powf(50.0);
        assert_grey(
            shade(&s, eye),
            want,
            1e-5,
            &format!("eye {delta}° from the mirror direction"),
        );
    }
}

#[test]
fn lights_add_and_a_light_behind_adds_nothing() {
    // The model is a sum over lights: the result with two lights, less the ambient term,
    // is the sum of the results with each light alone, less theirs. Tolerance: f32 sums of
    // three terms of size ≤ 2, 1e-6.
    let m = Material::plastic(Vec3::new(0.8, 0.3, 0.1));
    let (a, b) = (Vec3::new(2.0, 5.0, -6.0), Vec3::new(-4.0, 1.0, -3.0));
    let eye = Vec3::new(0.3, 0.2, -1.0).normalize();
    let ambient = shade(&scene(m, &[]), eye);
    let both = shade(&scene(m, &[a, b]), eye) - ambient;
    let sum = (shade(&scene(m, &[a]), eye) - ambient) + (shade(&scene(m, &[b]), eye) - ambient);
    assert!(
        (both - sum).abs().max_element() < 1e-6,
        "two lights {both} ≠ sum of each {sum}"
    );
    // Ambient alone is k_a·C: (0.08, 0.03, 0.01).
    assert!(
        (ambient - Vec3::new(0.08, 0.03, 0.01)).abs().max_element() < 1e-7,
        "ambient {ambient}"
    );
    // A light behind the surface leaves the result exactly as without it.
    assert_eq!(
        shade(&scene(m, &[a, Vec3::new(0.0, 0.0, 9.0)]), eye),
        shade(&scene(m, &[a]), eye),
        "a light behind the surface (n·l < 0) adds nothing, not a negative amount: check the n·l > 0 guard in direct_illumination"
    );
}

#[test]
fn the_highlight_has_the_lights_colour_and_diffuse_light_the_surfaces() {
    // A red light on a green plastic: diffuse is C·I = green·red = 0, so the diffuse term is
    // black, while the highlight is k_s·I, red.
    let m = Material {
        ambient: 0.0,
        ..Material::plastic(Vec3::new(0.0, 1.0, 0.0))
    };
    let mut s = scene(m, &[]);
    s = s.with_light(Vec3::new(0.0, 0.0, -10.0), Vec3::new(1.0, 0.0, 0.0));
    let got = shade(&s, -Vec3::Z);
    assert!(
        (got - Vec3::new(0.9, 0.0, 0.0)).abs().max_element() < 1e-6,
        "expected a red highlight only, got {got}"
    );
}

#[test]
fn reflect_is_the_courses_formula_and_keeps_length_and_angle() {
    // r = 2(n·l)n − l. For an incoming d, l = −d gives r = d − 2(d·n)n (chapter 5).
    let n = Vec3::Y;
    let l = Vec3::new(1.0, 1.0, 0.0).normalize();
    let r = reflect(l, n);
    assert!(
        (r - Vec3::new(-l.x, l.y, 0.0)).length() < 1e-7,
        "l mirrored about y, got {r}"
    );
    let d = Vec3::new(0.3, -0.8, 0.2).normalize();
    let r = reflect(-d, n);
    assert!(
        (r - (d - 2.0 * d.dot(n) * n)).length() < 1e-7,
        "reflect(d, n) must equal d − 2(d·n)n: check the formula r = 2(n·l)n − l with l = −d"
    );
    assert!(
        (r.length() - 1.0).abs() < 1e-6 && (r.dot(n) - (-d).dot(n)).abs() < 1e-6,
        "length and angle kept"
    );
}

#[test]
fn probe_pixel_terms_are_as_reviewed() {
    // Reviewed by hand: pixel (100, 200) hits the red sphere (centre (−2, 1, 0)) on its
    // upper left, where the warm light 0 at (−4, 6, 5) makes a highlight: r·v ≈ 0.99, so
    // (r·v)^60 ≈ 0.53; the cool light 1 at (5, 3.5, 3) is low on the other side: diffuse only,
    // r·v ≈ 0.19 gives no highlight. The red channel sums past 1 (the image clamps it).
    let (_, _, stdout) = render_chapter(EXE, "ch03_probe", &["--explain", "100,200"]);
    crate::reviewed_snapshot!("ch03_probe_terms", stdout);
}

#[test]
fn the_ambient_term_takes_the_ambient_lights_colour() {
    // Ambient alone is k_a·C·A: the surface's colour times the scene's ambient light, per
    // channel. With C = (1, 0.5, 0.25), A = (0.5, 1, 0.8) and no lights:
    // 0.1·(0.5, 0.5, 0.2) = (0.05, 0.05, 0.02). (Every chapter's ambient light is white,
    // where a wrong operation on A, A's inverse or A itself, changes nothing.)
    let mut s = scene(Material::plastic(Vec3::new(1.0, 0.5, 0.25)), &[]);
    s.ambient = Vec3::new(0.5, 1.0, 0.8);
    let got = shade(&s, -Vec3::Z);
    let want = Vec3::new(0.05, 0.05, 0.02);
    assert!(
        (got - want).abs().max_element() < 1e-6,
        "ambient k_a·C·A should be {want}, got {got}: is the ambient light multiplied in?"
    );
}

#[test]
fn a_light_in_the_plane_of_the_surface_adds_nothing() {
    // The light exactly in the tangent plane of the point (z = 0 for the normal −z): n·l is
    // 0, so no diffuse light, and it must add no highlight either, although its mirror
    // direction r = 2(n·l)n − l = −l is seen by an eye on the other side (r·v = 0.8 > 0).
    // Shininess 1, so that such a highlight would be 0.9·0.8 = 0.72, not 0.8²⁰⁰ ≈ 0.
    let m = Material::plastic(Vec3::ONE).with_shininess(1.0);
    let eye = Vec3::new(0.8, 0.0, -0.6);
    let got = shade(&scene(m, &[Vec3::new(-10.0, 0.0, 0.0)]), eye);
    assert_grey(
        got,
        0.1,
        1e-6,
        "a light exactly in the tangent plane (n·l = 0) counts as behind the surface: \
         ambient only",
    );
}

#[test]
fn no_highlight_when_the_mirror_direction_points_away_from_the_eye() {
    // A light at 45° (n·l = √½) and an eye on the same side as the light, far from the
    // mirror direction: r = (√½, 0, −√½), v ≈ (−0.990, 0, −0.141), so r·v ≈ −0.6. Phong's
    // (r·v)ˢ is only taken for r·v > 0; with an even exponent (2 here) a negative r·v
    // would otherwise light a highlight of 0.9·0.36 on the wrong side. Expected:
    // ambient + diffuse = 0.1 + 0.9·√½ = 0.7364.
    let m = Material::plastic(Vec3::ONE).with_shininess(2.0);
    let eye = Vec3::new(-0.99, 0.0, -0.141).normalize();
    let got = shade(&scene(m, &[Vec3::new(-10.0, 0.0, -10.0)]), eye);
    assert_grey(
        got,
        0.1 + 0.9 * S,
        1e-5,
        "r·v < 0: the highlight must be 0, not (r·v)ˢ (an even power of a negative number is \
         positive); if r·v came out positive, check reflect(): r = 2(n·l)n − l",
    );
}

#[test]
fn a_coloured_light_tints_the_diffuse_term_once_per_channel() {
    // A matte white ball (diffuse 0.9, no highlight) lit by one light of colour
    // (1, 0.5, 0.25) at 60° from the normal, with no ambient light: Lambert's term is
    // k_d·C·I·(n·l) = 0.9 · 1 · (1, 0.5, 0.25) · cos 60° = (0.45, 0.225, 0.1125). The light's
    // colour multiplies once: twice would give (0.45, 0.1125, 0.028).
    let light = Vec3::new(1.0, 0.5, 0.25);
    let (ball, at) = common::unlit_ball();
    let scene = ball.with_light(at, light);
    // Chapter 3's settings: no shadows yet (chapter 4's in_shadow is not needed here).
    let settings = TraceSettings {
        shadows: false,
        ..TraceSettings::DEFAULT
    };
    let mut tracer = Tracer::new(&scene, settings);
    let color = tracer.trace_local(&common::straight_down());
    let expected = 0.9 * 0.5 * light;
    assert!(
        (color - expected).abs().max_element() < 1e-5,
        "white matte ball, light (1, 0.5, 0.25) at 60°: the diffuse term must be \
         0.9·cos 60°·light = {expected}, got {color}; the light's colour multiplies once"
    );
}
