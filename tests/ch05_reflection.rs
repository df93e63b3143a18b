//! Chapter 5: the recursive `trace` with reflected rays, to a fixed depth.
//!
//! `reflect`'s invariants as property tests, the closed form of two facing mirrors for
//! depths 0 to 10, which rays are (not) spawned, the probe's ray tree as a snapshot, and the
//! image and diagram against the references.

mod common;

use common::{Rng, facing_mirrors, matte_ball, render_chapter};
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::Shape;
use whitted::ray::Ray;
use whitted::reflection::reflect;
use whitted::scene::{Material, Scene};
use whitted::tracer::TraceSettings;

const EXE: &str = env!("CARGO_BIN_EXE_ch05_reflection");

#[test]
fn reflect_keeps_length_and_angle_and_undoes_itself() {
    // Invariants (docs/numerics.md) over 100 000 random unit l, n (fixed seed): |r| = 1 within
    // 1e-6; the angle to the normal is kept, r·n = l·n within 1e-6; reflecting twice gives
    // l back within 2e-6. And the course's form equals d − 2(d·n)n for d = −l.
    let mut rng = Rng(31);
    let (mut worst_len, mut worst_angle, mut worst_twice) = (0.0f32, 0.0f32, 0.0f32);
    for _ in 0..100_000 {
        let l = rng.unit_vector().as_vec3();
        let n = rng.unit_vector().as_vec3();
        let r = reflect(l, n);
        worst_len = worst_len.max((r.length() - 1.0).abs());
        worst_angle = worst_angle.max((r.dot(n) - l.dot(n)).abs());
        worst_twice = worst_twice.max((reflect(r, n) - l).abs().max_element());
        let d = -l;
        assert!(
            (r - (d - 2.0 * d.dot(n) * n)).abs().max_element() < 1e-6,
            "reflect(d, n) must equal d − 2(d·n)n for every unit d and n"
        );
    }
    assert!(worst_len <= 1e-6, "|reflect| off by {worst_len:e}");
    assert!(
        worst_angle <= 1e-6,
        "angle in ≠ angle out by {worst_angle:e}"
    );
    assert!(
        worst_twice <= 2e-6,
        "reflect(reflect(l)) ≠ l by {worst_twice:e}"
    );
}

#[test]
fn facing_mirrors_match_the_closed_form_at_every_depth() {
    // The ray bounces between the mirrors for ever. With depth limit N it meets them N + 1
    // times (depths 0..N), each adding a·ρ^k, so the pixel is the geometric sum
    //   a·(1 − ρ^(N+1)) / (1 − ρ),
    // and exactly N reflected rays are traced. Tolerance 1e-6: eleven f32 terms below 0.1.
    let (a, rho) = (0.1f32, 0.9f32);
    let scene = facing_mirrors(a, rho);
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    for depth in 0..=10u32 {
        let settings = TraceSettings {
            max_depth: depth,
            ..TraceSettings::DEFAULT
        };
        let (color, ctx) = common::trace_ray(&scene, &ray, settings, false);
        let want = a * (1.0 - rho.powi(depth as i32 + 1)) / (1.0 - rho);
        assert!(
            (color - Vec3::splat(want)).abs().max_element() < 1e-6,
            "depth limit {depth}: {color} vs the closed form a·(1 − ρ^(N+1))/(1 − ρ) = {want}: \
             with a depth limit of N and the default weight limit of 0 (which no weight \
             falls below), the ray meets the mirrors N + 1 times, at depths 0 to \
             N: TraceSettings::stops must stop a hit at depth N, and no hit before it"
        );
        assert_eq!(
            ctx.counts.reflection,
            u64::from(depth),
            "depth {depth}: one reflected ray per bounce"
        );
        assert_eq!(
            ctx.max_depth_reached, depth,
            "the deepest ray should be at the depth limit between facing mirrors: check the depth test in TraceSettings::stops"
        );
    }
}

#[test]
fn depth_0_traces_no_reflected_ray_and_matte_surfaces_spawn_none() {
    // At depth 0 only the primary ray is traced, even at a mirror.
    let scene = facing_mirrors(0.1, 0.9);
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    let (_, ctx) = common::trace_ray(
        &scene,
        &ray,
        TraceSettings {
            max_depth: 0,
            ..TraceSettings::DEFAULT
        },
        false,
    );
    assert_eq!(
        (ctx.counts.primary, ctx.counts.reflection),
        (1, 0),
        "at depth 0 only the primary ray is traced, even at a mirror"
    );
    // A matte ball (k_r = 0) spawns no reflected ray, whatever the depth allows.
    let matte = matte_ball();
    let (_, ctx) = common::trace_ray(
        &matte,
        &ray,
        TraceSettings {
            max_depth: 10,
            ..TraceSettings::DEFAULT
        },
        false,
    );
    assert_eq!(
        (
            ctx.counts.primary,
            ctx.counts.reflection,
            ctx.counts.refraction
        ),
        (1, 0, 0),
        "material stopping: nothing to reflect"
    );
}

#[test]
fn a_mirror_shows_what_lies_in_the_mirror_direction() {
    // A perfect mirror floor (k_r = 1, nothing of its own) and a red ball: the ray from
    // (0, 1, 0) along (1, −1, 0)/√2 meets the floor at (1, 0, 0) and leaves along
    // (1, 1, 0)/√2, straight into a ball centred on that line at (3, 2, 0). The pixel is the
    // ball's colour as that reflected ray sees it, times 1; the ball alone gives its ambient
    // k_a·C = 0.1·(1, 0, 0) (no lights).
    let mirror = Material {
        ambient: 0.0,
        diffuse: 0.0,
        specular: 0.0,
        reflectance: Vec3::ONE,
        ..Material::matte(Vec3::ONE)
    };
    let scene = Scene::new(
        CameraSettings::look_at(Vec3::ZERO, Vec3::X, 45.0),
        Vec3::ZERO,
    )
    .with("floor", Shape::plane(Vec3::ZERO, Vec3::Y), mirror)
    .with(
        "ball",
        Shape::sphere(Vec3::new(3.0, 2.0, 0.0), 0.5),
        Material::matte(Vec3::X),
    );
    let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, -1.0, 0.0)).unwrap();
    let color = common::trace_ray(&scene, &ray, TraceSettings::DEFAULT, false).0;
    assert!(
        (color - Vec3::new(0.1, 0.0, 0.0)).abs().max_element() < 1e-6,
        "a perfect mirror floor must show the red ball along the mirror direction, \
         0.1·(1, 0, 0); got {color}. Black means the reflected ray was not traced: did a \
         stopping rule (depth, weight, material) stop a ray of weight 1 at depth 0?"
    );
}

#[test]
fn probe_pixel_ray_tree_is_as_reviewed() {
    // Reviewed by hand: pixel (340, 240) hits the chrome sphere (k_r 0.8) just right of its
    // centre, reflects to the right mirror (weight 0.8), then to the left mirror
    // (0.8·0.85 = 0.68) and the right one again (0.578); depth 3 stops there. Each hit also
    // sends a shadow ray to each light in front of it.
    let (_, _, stdout) = render_chapter(EXE, "ch05_probe", &["--explain", "340,240"]);
    crate::reviewed_snapshot!("ch05_probe_tree", stdout);
}
