//! Chapter 7: the three ways to stop — fixed depth, material, weight below a threshold.
//!
//! The weight rule stops where ⌈ln w_min / ln ρ⌉ predicts; the facing-mirror closed form
//! holds at each rule's stopping depth; a closed model terminates with the predicted count
//! of rays; material stopping spawns nothing from a matte surface; nested glass grows as
//! 2^depth without the weight rule. Then the probe's tree and the images.

mod common;

use common::{facing_mirrors, matte_ball, render_chapter};
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::Shape;
use whitted::ray::Ray;
use whitted::raylog::TraceLog;
use whitted::scene::{Material, Scene};
use whitted::scenes;
use whitted::tracer::TraceSettings;

const EXE: &str = env!("CARGO_BIN_EXE_ch07_termination");

fn between_the_mirrors(scene: &Scene, settings: TraceSettings) -> (Vec3, TraceLog) {
    common::trace_ray(
        scene,
        &Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap(),
        settings,
        false,
    )
}

/// The first bounce k whose weight ρ^k falls below w: ⌈ln w / ln ρ⌉ (computed in f64).
fn first_cut(rho: f64, w: f64) -> u32 {
    (w.ln() / rho.ln()).floor() as u32 + 1
}

#[test]
fn the_weight_rule_stops_where_the_logarithm_says() {
    // The ray's weight after k bounces is ρ^k. The rule cuts a ray whose weight is strictly
    // below w_min, so it traces bounce k while ρ^k ≥ w_min, and the first bounce it cuts is
    // the smallest k with ρ^k < w_min: k* = ⌊ln w_min / ln ρ⌋ + 1 (which is ⌈ln w_min / ln ρ⌉
    // unless the ratio is whole), and k* − 1 reflected rays are traced. ρ = 0.9, w = 0.01 → 44 (docs/numerics.md); w = 1/256 → 53; and two more pairs. None of
    // these has ρ^k within rounding of w.
    for (rho, w, want) in [
        (0.9f32, 0.01f32, 44u32),
        (0.9, 1.0 / 256.0, 53),
        (0.5, 0.01, 7),
        (0.8, 0.1, 11),
    ] {
        assert_eq!(
            first_cut(f64::from(rho), f64::from(w)),
            want,
            "ρ {rho}, w {w}"
        );
        let settings = TraceSettings {
            max_depth: 1000,
            min_weight: w,
            ..TraceSettings::DEFAULT
        };
        let (_, ctx) = between_the_mirrors(&facing_mirrors(0.1, rho), settings);
        assert_eq!(
            ctx.counts.reflection,
            u64::from(want - 1),
            "ρ {rho}, w_min {w}: the weight rule should trace {} bounces",
            want - 1
        );
        assert_eq!(
            ctx.max_depth_reached,
            want - 1,
            "the weight rule must stop at the depth the logarithm predicts: check the weight test in TraceSettings::stops"
        );
    }
}

#[test]
fn the_closed_form_holds_at_each_rules_stopping_depth() {
    // a(1 − ρ^(N+1))/(1 − ρ) with N the depth each rule stops at: the depth limit itself,
    // k* − 1 for the weight rule, the smaller of the two when both are on. Tolerance 1e-5
    // (up to 44 f32 terms).
    let (a, rho) = (0.1f32, 0.9f32);
    let scene = facing_mirrors(a, rho);
    let closed = |n: u32| a * (1.0 - rho.powi(n as i32 + 1)) / (1.0 - rho);
    for (settings, n, rule) in [
        (
            TraceSettings {
                max_depth: 10,
                min_weight: 0.0,
                ..TraceSettings::DEFAULT
            },
            10,
            "depth 10",
        ),
        (
            TraceSettings {
                max_depth: 1000,
                min_weight: 0.01,
                ..TraceSettings::DEFAULT
            },
            43,
            "weight 0.01",
        ),
        (
            TraceSettings {
                max_depth: 20,
                min_weight: 0.01,
                ..TraceSettings::DEFAULT
            },
            20,
            "depth 20 and weight 0.01",
        ),
        (
            TraceSettings {
                max_depth: 64,
                min_weight: 0.3,
                ..TraceSettings::DEFAULT
            },
            11,
            "depth 64 and weight 0.3",
        ),
    ] {
        let (color, _) = between_the_mirrors(&scene, settings);
        assert!(
            (color.x - closed(n)).abs() < 1e-5,
            "{rule}: {} against the closed form {} at N = {n}",
            color.x,
            closed(n)
        );
    }
    // What stopping early costs: the truncation error is aρ^(N+1)/(1 − ρ), 0.0108 at N = 43.
    let (full, _) = between_the_mirrors(
        &scene,
        TraceSettings {
            max_depth: 1000,
            min_weight: 0.0,
            ..TraceSettings::DEFAULT
        },
    );
    let (cut, _) = between_the_mirrors(
        &scene,
        TraceSettings {
            max_depth: 1000,
            min_weight: 0.01,
            ..TraceSettings::DEFAULT
        },
    );
    let bound = a * rho.powi(44) / (1.0 - rho);
    assert!(
        (full.x - cut.x) <= bound * 1.0001 && (full.x - cut.x) > 0.0,
        "truncation {} against the bound {bound}",
        full.x - cut.x
    );
}

#[test]
fn a_closed_model_terminates_under_every_rule_with_the_predicted_count() {
    // Inside a mirrored sphere (ρ = 0.9) with one lamp: no ray escapes. Every hit is on the
    // inside, which faces the lamp, and nothing stands between them, so each hit sends one
    // shadow ray. Depth N: N reflected rays, N + 1 shadow rays. Weight 0.01: 43 and 44.
    let scene = Scene::new(
        CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 60.0),
        Vec3::ZERO,
    )
    .with(
        "mirror ball",
        Shape::sphere(Vec3::ZERO, 6.0),
        Material::mirror(Vec3::splat(0.9)),
    )
    .with_light(Vec3::new(0.0, 3.0, 2.0), Vec3::ONE);
    let ray = Ray::new(Vec3::new(0.3, -0.2, 1.0), Vec3::new(0.2, 0.1, -1.0)).unwrap();
    for (settings, n) in [
        (
            TraceSettings {
                max_depth: 10,
                min_weight: 0.0,
                ..TraceSettings::DEFAULT
            },
            10u64,
        ),
        (
            TraceSettings {
                max_depth: 1000,
                min_weight: 0.01,
                ..TraceSettings::DEFAULT
            },
            43,
        ),
        (
            TraceSettings {
                max_depth: 30,
                min_weight: 0.01,
                ..TraceSettings::DEFAULT
            },
            30,
        ),
    ] {
        let (color, ctx) = common::trace_ray(&scene, &ray, settings, false);
        assert!(
            color.is_finite(),
            "inside a closed mirror every rule must still end with a finite colour"
        );
        assert_eq!(
            (ctx.counts.primary, ctx.counts.reflection, ctx.counts.shadow),
            (1, n, n + 1),
            "{settings:?}"
        );
    }
}

#[test]
fn material_stopping_spawns_nothing_from_a_matte_surface() {
    // A matte ball: k_r = 0 and k_t = 0, so with material stopping on no ray follows the
    // primary, at any depth. Off, the tracer spawns rays of weight 0 — which then do nothing
    // but cost (with no weight rule to cut them).
    let scene = matte_ball().with(
        "floor",
        Shape::plane(Vec3::new(0.0, -1.0, 0.0), Vec3::Y),
        Material::matte(Vec3::ONE),
    );
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    let run = |material_stop, min_weight| {
        let settings = TraceSettings {
            max_depth: 6,
            min_weight,
            material_stop,
            ..TraceSettings::DEFAULT
        };
        let (color, ctx) = common::trace_ray(&scene, &ray, settings, false);
        (color, ctx.counts.reflection + ctx.counts.refraction)
    };
    let (on, spawned_on) = run(true, 0.0);
    assert_eq!(
        spawned_on, 0,
        "material stopping must spawn no ray from a matte surface"
    );
    let (off, spawned_off) = run(false, 0.0);
    assert!(
        spawned_off > 0,
        "with material stopping off, rays of weight 0 are traced"
    );
    assert_eq!(on, off, "rays of weight 0 cannot change the pixel");
    // The weight rule alone also refuses a ray of weight 0.
    assert_eq!(
        run(false, 0.01).1,
        0,
        "with the material rule off and a weight rule, no ray of zero weight may be spawned either"
    );
}

#[test]
fn nested_glass_grows_exponentially_without_the_weight_rule() {
    // Each glass surface spawns two rays, so a ray tree limited by depth alone doubles at
    // every level where the rays still meet glass. Through the centre of three nested spheres:
    // the tree at depth 10 traces far more rays than at depth 5, and the weight rule cuts it
    // back to a small fraction.
    let scene = scenes::nested_glass();
    let ray = Ray::new(scene.camera.position, Vec3::new(0.01, 0.0, -1.0)).unwrap();
    let count = |max_depth, min_weight| {
        let (_, ctx) = common::trace_ray(
            &scene,
            &ray,
            TraceSettings {
                max_depth,
                min_weight,
                ..TraceSettings::DEFAULT
            },
            false,
        );
        ctx.counts.reflection + ctx.counts.refraction
    };
    let (d5, d10, d14) = (count(5, 0.0), count(10, 0.0), count(14, 0.0));
    assert!(
        d5 >= 2 * 5 && d10 > 8 * d5 && d14 > 8 * d10,
        "depth only: {d5} rays at depth 5, {d10} at 10, {d14} at 14"
    );
    let weighted = count(64, 0.01);
    assert!(
        weighted * 20 < d14,
        "the weight rule (0.01) traced {weighted}, depth 14 alone {d14}"
    );
    let reviewed = format!(
        "one ray through three nested glass spheres: depth 5 → {d5}, 10 → {d10}, 14 → {d14} secondary rays; weight 0.01 (depth 64) → {weighted}"
    );
    crate::reviewed_snapshot!("nested_glass_growth", reviewed);
}

#[test]
fn probe_pixel_tree_is_as_reviewed() {
    // Reviewed by hand: pixel (400, 96) goes up the corridor between the 0.9 mirrors. With
    // --min-weight 0.3 the weights run 0.9, 0.81, …, 0.9^11 = 0.314; the 12th bounce would
    // carry 0.9^12 = 0.282 < 0.3 and is noted as not traced (⌈ln 0.3 / ln 0.9⌉ = 12).
    let (_, _, stdout) = render_chapter(
        EXE,
        "ch07_probe",
        &["--explain", "400,96", "--min-weight", "0.3"],
    );
    assert_eq!(
        stdout.matches("reflection ray from").count(),
        11,
        "the probe pixel's tree in the corridor should hold exactly 11 reflected rays at depth 11"
    );
    assert!(
        stdout.contains("weight below min weight (weight (0.2824, 0.2824, 0.2824))"),
        "{stdout}"
    );
    crate::reviewed_snapshot!("ch07_probe_tree", stdout);
}

/// The per-pixel statistics behind the heat maps are written in place, row by row, from
/// worker threads. Oracle: each pixel traced again on its own, in a fresh context, gives the
/// rays and the depth the heat maps hold for it; and the buffer is the same for 1 and 2
/// threads.
#[test]
fn heat_map_statistics_belong_to_their_pixels() {
    use whitted::camera::Camera;
    use whitted::render::{RenderOptions, compute_image};
    use whitted::tracer::Tracer;
    let scene = scenes::facing_mirrors();
    let settings = TraceSettings {
        max_depth: 12,
        ..TraceSettings::DEFAULT
    };
    let camera = Camera::new(&scene.camera, 48, 36).unwrap();
    let render = |threads| {
        let options = RenderOptions {
            threads,
            pixel_stats: true,
            ..RenderOptions::default()
        };
        compute_image(
            &camera,
            &Tracer::new(&scene, settings),
            &options,
            |t, ray| t.trace_primary(ray),
        )
    };
    let (one, two) = (render(1), render(2));
    assert_eq!(
        one.pixel_stats, two.pixel_stats,
        "the heat maps must not depend on the number of threads"
    );
    assert_eq!(
        one.pixel_stats.len(),
        48 * 36,
        "one statistics entry per pixel"
    );
    let total: u64 = one.pixel_stats.iter().map(|s| u64::from(s.rays)).sum();
    assert_eq!(
        total,
        one.counts.total(),
        "the per-pixel ray counts must add up to the summary's total"
    );
    let mut depths = std::collections::BTreeSet::new();
    for (i, stats) in one.pixel_stats.iter().enumerate() {
        let (x, y) = ((i % 48) as u32, (i / 48) as u32);
        let (_, ctx) = common::trace_ray(&scene, &camera.primary_ray(x, y, 0), settings, false);
        assert_eq!(
            stats.rays as u64,
            ctx.counts.total(),
            "rays of pixel ({x}, {y})"
        );
        assert_eq!(
            stats.depth, ctx.max_depth_reached,
            "depth of pixel ({x}, {y})"
        );
        depths.insert(stats.depth);
    }
    // Not a uniform buffer: the corridor's pixels reach different depths.
    assert!(depths.len() > 2, "depths seen: {depths:?}");
}
