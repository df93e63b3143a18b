//! Chapter 4: shadows — `in_shadow` with `t_max`, and where spawned rays start.
//!
//! Known answers for the shadow test, the light that sits exactly on a surface, the
//! re-intersection and thin-shell tests of every ray-origin policy across scales (with the
//! counts as a snapshot), acne in the chapter's image, and the references.

mod common;

use common::{Rng, render_chapter, run_into, scratch_dir};
use glam::DVec3;
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::{Hit, Shape, Sphere, SphereFormula};
use whitted::offset::{FIXED_T_MIN, OffsetPolicy, offset_ray_origin, spawn_ray};
use whitted::ray::{Ray, TRange};
use whitted::scene::{Material, Scene};
use whitted::tracer::{TraceSettings, Tracer};

const EXE: &str = env!("CARGO_BIN_EXE_ch04_shadows");
const POLICIES: [OffsetPolicy; 3] = [
    OffsetPolicy::ErrorBound,
    OffsetPolicy::FixedTMin(FIXED_T_MIN),
    OffsetPolicy::None,
];

fn empty_scene() -> Scene {
    Scene::new(
        CameraSettings::look_at(Vec3::new(0.0, 1.0, 5.0), Vec3::ZERO, 45.0),
        Vec3::ZERO,
    )
}

/// A floor at y = 0, and optionally a unit sphere centred at `blocker`.
fn floor_scene(blocker: Option<Vec3>) -> Scene {
    let mut s = empty_scene().with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        Material::matte(Vec3::ONE),
    );
    if let Some(c) = blocker {
        s = s.with("ball", Shape::sphere(c, 1.0), Material::matte(Vec3::ONE));
    }
    s
}

/// Where a ray skimming in low from the side, from (x + 3, 1, z), meets the floor at
/// (x, 0, z): it stays below height 1, so it passes under the balls these tests put above.
fn floor_hit(scene: &Scene, x: f32, z: f32) -> Hit {
    let ray = Ray::new(Vec3::new(x + 3.0, 1.0, z), Vec3::new(-3.0, -1.0, 0.0)).unwrap();
    let hit = scene
        .closest_hit(&ray, TRange::FORWARD)
        .expect("the floor is ahead");
    assert_eq!(
        scene.objects()[hit.object].name,
        "floor",
        "the probe ray should reach the floor"
    );
    hit
}

fn shadowed(scene: &Scene, hit: &Hit, light: Vec3) -> bool {
    Tracer::new(scene, TraceSettings::DEFAULT).in_shadow(hit, light)
}

#[test]
fn a_shadow_needs_something_between_the_point_and_the_light() {
    let light = Vec3::new(0.0, 10.0, 0.0);
    // Nothing in the way: lit.
    let s = floor_scene(None);
    assert!(
        !shadowed(&s, &floor_hit(&s, 0.0, 0.0), light),
        "a floor point with nothing between it and the light is lit, but in_shadow said it \
         is hidden: in_shadow is true only when the shadow ray finds some hit in \
         (t_min, t_max) (and a hit at t ≈ 0 is the floor itself, shadow acne: \"Where it \
         starts\") — docs/ch04_shadows.md, \"Where it ends: `t_max`\""
    );
    // A ball at height 5, on the segment: shadowed.
    let s = floor_scene(Some(Vec3::new(0.0, 5.0, 0.0)));
    assert!(
        shadowed(&s, &floor_hit(&s, 0.0, 0.0), light),
        "a ball between point and light"
    );
    // A ball above the light (centre y = 13, so it spans 12..14 > 10): beyond it, so lit.
    // This is the t_max test: the ray would hit the ball at t = 12.
    let s = floor_scene(Some(Vec3::new(0.0, 13.0, 0.0)));
    assert!(
        !shadowed(&s, &floor_hit(&s, 0.0, 0.0), light),
        "a ball beyond the light (from t = 12 on, the light at t = 10) must not shadow: a \
         shadow ray stops at the light, t_max just under its distance (spawn_ray_to)"
    );
    // A ball behind the point (below the floor, centre y = −3): the ray never goes there.
    let s = floor_scene(Some(Vec3::new(0.0, -3.0, 0.0)));
    assert!(
        !shadowed(&s, &floor_hit(&s, 0.0, 0.0), light),
        "a ball behind the point must not shadow"
    );
    // Off to the side (x = 3): the segment passes 3 from its centre, radius 1: lit.
    let s = floor_scene(Some(Vec3::new(3.0, 5.0, 0.0)));
    assert!(
        !shadowed(&s, &floor_hit(&s, 0.0, 0.0), light),
        "a ball beside the segment"
    );
}

#[test]
fn in_shadow_of_every_light_leaves_the_ambient_term_alone() {
    // Two lights above, both hidden by a ball: the colour is k_a·C·A = 0.1·C exactly, the
    // same as with no lights at all.
    let mut s = floor_scene(Some(Vec3::new(0.0, 3.0, 0.0)));
    s.objects_mut()[0].material = Material::plastic(Vec3::new(0.5, 0.7, 0.9));
    let s = s
        .with_light(Vec3::new(0.0, 10.0, 0.0), Vec3::ONE)
        .with_light(Vec3::new(0.2, 8.0, 0.1), Vec3::ONE);
    let hit = floor_hit(&s, 0.0, 0.0);
    let mut tracer = Tracer::new(&s, TraceSettings::DEFAULT);
    let shaded = tracer.direct_illumination(&hit, Vec3::Y);
    assert_eq!(
        shaded,
        0.1 * Vec3::new(0.5, 0.7, 0.9),
        "in shadow of both lights only ambient remains"
    );
    assert_eq!(
        tracer.log.counts.shadow, 2,
        "one shadow ray per light in front of the surface"
    );
    // And without shadows both lights would add light.
    let no_shadows = TraceSettings {
        shadows: false,
        ..TraceSettings::DEFAULT
    };
    let unshadowed = Tracer::new(&s, no_shadows).direct_illumination(&hit, Vec3::Y);
    assert!(
        unshadowed.min_element() > shaded.max_element(),
        "without shadows both lights add light, so the unshadowed point must be brighter in every channel"
    );
}

#[test]
fn a_light_exactly_on_a_surface_is_not_hidden_by_it() {
    // Hard case (docs/numerics.md): a light lying exactly on a surface. Here it sits on the side of a unit
    // ball, at L = (1, 1, 0), whose outward normal there is +x. Every floor point with
    // x > 1.5 is on the outer side of the ball's tangent plane at L, so the segment to L
    // touches the ball only at L itself: lit. With t_max equal to the full distance the
    // rounding of L's own hit decides, and a share of these points come out shadowed; with
    // t_max = (1 − 1e-4)·distance none may.
    let ball = Vec3::new(0.0, 1.0, 0.0);
    let light = Vec3::new(1.0, 1.0, 0.0);
    let s = floor_scene(Some(ball));
    let mut rng = Rng(21);
    let (mut false_shadows, mut strict_false_shadows, n) = (0, 0, 2000);
    for _ in 0..n {
        let hit = floor_hit(&s, rng.range(1.5, 10.0) as f32, rng.range(-5.0, 5.0) as f32);
        false_shadows += usize::from(shadowed(&s, &hit, light));
        // The same shadow ray with t_max = the whole distance.
        let origin = offset_ray_origin(&hit, light - hit.point);
        let ray = Ray::new(origin, light - origin).unwrap();
        strict_false_shadows += usize::from(
            s.any_hit(&ray, TRange::FORWARD.until((light - origin).length()))
                .is_some(),
        );
    }
    assert_eq!(
        false_shadows, 0,
        "{false_shadows} of {n} floor points hidden from a light on the ball's surface: a \
         shadow ray must stop just short of the light (t_max a little under its distance, \
         spawn_ray_to), not run on into what lies behind it"
    );
    assert!(
        strict_false_shadows > 0,
        "with t_max = distance some should fail (docs/numerics.md); none did — is the case still hard?"
    );
    let reviewed = format!(
        "{n} floor points, light on a ball's surface: t_max = distance hides it from {strict_false_shadows}, t_max = (1 − 1e-4)·distance from {false_shadows}"
    );
    crate::reviewed_snapshot!("light_on_a_surface", reviewed);

    // And a light lying on the floor itself, seen from the upper half of the ball: the floor
    // is where the light is, not in front of it.
    let light = Vec3::new(5.0, 0.0, 0.0);
    let mut hidden = 0;
    for k in 0..500 {
        let a = (k as f32 / 500.0) * std::f32::consts::PI;
        let toward = Vec3::new(a.cos(), 0.6, 0.3 * a.sin()).normalize();
        let ray = Ray::new(ball + 5.0 * toward, -toward).unwrap();
        let hit = s
            .closest_hit(&ray, TRange::FORWARD)
            .expect("aimed at the ball");
        if hit.normal.dot(light - hit.point) > 0.0 {
            hidden += usize::from(shadowed(&s, &hit, light));
        }
    }
    assert_eq!(
        hidden, 0,
        "a light lying on the floor was hidden by the floor {hidden} times: a shadow ray must \
         start off the surface it leaves (spawn_ray_to's offset), or it hits that surface \
         again at t ≈ 0 (shadow acne)"
    );
}

/// What becomes of rays spawned from hit points, for one policy.
#[derive(Default)]
struct Outcome {
    /// Rays into the outer hemisphere that hit the sphere they left (zero is right).
    self_hits: usize,
    /// Rays continuing into a thin shell that skipped its inner wall (zero is right).
    leaks: usize,
    /// Rays continuing into a shell that hit the outer wall again at once.
    re_hits: usize,
    n: usize,
    /// False when the shell cannot be made at this scale (its gap would not be below r/2).
    shell: bool,
}

/// From `n` random hit points on a sphere of `radius` centred `distance` from the origin:
/// rays into the outer hemisphere (they must never hit the sphere again), and rays that go
/// on through a thin shell, the same sphere with a second, inner wall `gap` inside it (they
/// must hit the inner wall next).
fn reintersect(radius: f32, distance: f32, policy: OffsetPolicy, n: usize, seed: u64) -> Outcome {
    let mut rng = Rng(seed);
    let center = (DVec3::new(0.48, 0.6, -0.64) * f64::from(distance)).as_vec3();
    let outer = Sphere::new(center, radius).unwrap();
    // The shell is as thin as the error of the numbers allows: 2e-5 of the scale, where
    // f32 coordinates are good to 6e-8 of it. A tiny sphere far away (radius 1e-3 at 1e4,
    // whose own position is only good to 6e-4) cannot have such a shell at all.
    let gap = 2e-5 * (radius + distance);
    let shell = gap < 0.5 * radius;
    // (Without a shell the inner wall is not used; the outer sphere stands in for it.)
    let inner = Sphere::new(center, if shell { radius - gap } else { radius }).unwrap();
    let one = |s: Sphere| empty_scene().with("s", Ok(Shape::Sphere(s)), Material::matte(Vec3::ONE));
    let outer_scene = one(outer);
    let mut out = Outcome {
        n,
        shell,
        ..Outcome::default()
    };
    for _ in 0..n {
        // A ray from outside towards a random point of the sphere.
        let toward = rng.unit_vector();
        let start = center.as_dvec3() + toward * f64::from(radius) * 3.0;
        let aim = center.as_dvec3() + rng.unit_vector() * f64::from(radius) * 0.7;
        let ray = Ray::new(start.as_vec3(), (aim - start).as_vec3()).unwrap();
        let Some(hit) = outer_scene.closest_hit(&ray, TRange::FORWARD) else {
            continue;
        };
        // Into the outer hemisphere.
        let mut d = rng.unit_vector().as_vec3();
        if d.dot(hit.normal) < 0.0 {
            d = -d;
        }
        let (r, range) = spawn_ray(&hit, d, policy);
        out.self_hits += usize::from(outer.hit_t(&r, range, SphereFormula::Stable).is_some());
        // On into the shell: the inner wall must come before anything else.
        if !shell {
            continue;
        }
        // Going inwards, the ray must meet the inner wall from outside (its front face);
        // meeting it from inside means the near wall was skipped and this is the far side.
        let (r, range) = spawn_ray(&hit, ray.dir(), policy);
        let to_inner = inner.hit_t(&r, range, SphereFormula::Stable).map(|t| {
            (
                t,
                r.dir().dot(inner.surface_at(r.at(t), r.dir()).normal) < 0.0,
            )
        });
        let to_outer = outer.hit_t(&r, range, SphereFormula::Stable);
        match (to_inner, to_outer) {
            (Some((a, _)), Some(b)) if b < a => out.re_hits += 1,
            (Some((_, true)), _) => {}
            _ => out.leaks += 1,
        }
    }
    out
}

#[test]
fn spawned_rays_never_hit_their_own_surface_and_never_leak_at_any_scale() {
    // The test that matters most (docs/numerics.md, "Self-intersection and shadow acne"). Radius 1e-3, 1, 1e3, centre at the origin
    // and 1e4 away. The error-bound policy must give zero of N everywhere; the table shows
    // what the fixed t_min and no offset do.
    let mut table =
        String::from("radius  centre at   policy   self-hits  re-hits  leaks  (of 4000)\n");
    for &radius in &[1e-3f32, 1.0, 1e3] {
        for &distance in &[0.0f32, 1e4] {
            for policy in POLICIES {
                let o = reintersect(radius, distance, policy, 4000, 5);
                let (re_hits, leaks) = if o.shell {
                    (o.re_hits.to_string(), o.leaks.to_string())
                } else {
                    ("n/a".into(), "n/a".into())
                };
                table.push_str(&format!(
                    "{radius:>6}  {distance:>9}   {:<6} {:>9} {re_hits:>8} {leaks:>6}\n",
                    policy.name(),
                    o.self_hits
                ));
                if policy == OffsetPolicy::ErrorBound {
                    assert!(o.n == 4000, "generator off");
                    assert_eq!(
                        (o.self_hits, o.re_hits, o.leaks),
                        (0, 0, 0),
                        "error-bound offset, radius {radius}, centre {distance} away: {} self-hits, {} re-hits, {} leaks of {}",
                        o.self_hits,
                        o.re_hits,
                        o.leaks,
                        o.n
                    );
                }
            }
        }
    }
    crate::reviewed_snapshot!("offset_policies", table);
}

#[test]
fn acne_in_the_chapter_image_for_each_policy() {
    // Acne pixels (a shadow ray blocked by the surface it left) in the default render: none
    // with the error bound; the naive origin speckles every lit surface; the fixed t_min
    // fails only at grazing light (where a ray that starts just inside a sphere leaves it
    // again at a t larger than 1e-4).
    let mut table = String::new();
    for policy in ["bound", "fixed", "none"] {
        let dir = scratch_dir(&format!("acne_{policy}"));
        let run = run_into(EXE, &dir, &["--quiet", "--json", "--offset", policy]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let json = String::from_utf8_lossy(&run.stdout);
        let acne: u64 = json
            .split("\"acne_pixels\":")
            .nth(1)
            .and_then(|s| s.split([',', '}']).next()?.trim().parse().ok())
            .expect("acne_pixels in the summary");
        match policy {
            "bound" => assert_eq!(
                acne, 0,
                "the error-bound offset must leave no acne (offset_ray_origin, this chapter). \
                 If you changed chapter 3's shading: a shadow ray cast to a light behind the \
                 surface runs into the surface itself and counts as acne too, so check the \
                 n·l > 0 guard in direct_illumination"
            ),
            "none" => assert!(
                acne > 10_000,
                "the naive origin should show acne plainly, got {acne} pixels"
            ),
            _ => {}
        }
        table.push_str(&format!(
            "--offset {policy}: {acne} acne pixels of 307200\n"
        ));
    }
    crate::reviewed_snapshot!("acne_pixels", table);
}

#[test]
fn probe_pixel_shadow_rays_are_as_reviewed() {
    // Reviewed by hand: pixel (250, 320) hits the floor just right of the red sphere's
    // base. The warm light 0 at (−4, 6, 5) is behind the red sphere (centre (−2, 1, 0)) as
    // seen from there, so its shadow ray is blocked by the red sphere about 1 unit out; the
    // cool light 1 at (5, 3.5, 3) is clear. n·l > 0 for both (both lights are above the
    // floor). The blocked light adds nothing.
    let (_, _, stdout) = render_chapter(EXE, "ch04_probe", &["--explain", "250,320"]);
    crate::reviewed_snapshot!("ch04_probe_rays", stdout);
}

#[test]
fn the_error_bound_picture_does_not_depend_on_the_scenes_scale() {
    // Lights do not fall off with distance, so chapter 4's scene made 1000× larger and moved
    // 1e4 away is the same picture with larger numbers. With the error-bound offset it must
    // stay the same: no acne, and within half a level RMSE. Measured here: identical (RMSE 0);
    // the bound leaves room for a few silhouette pixels that another platform's rounding
    // could flip. With the fixed t_min it must not stay the same: acne appears.
    use whitted::camera::Camera;
    use whitted::metrics::image_error;
    use whitted::output::to_srgb8;
    use whitted::render::{RenderOptions, compute_image};
    let render = |scene: &Scene, offset| {
        let camera = Camera::new(&scene.camera, 160, 120).unwrap();
        let settings = TraceSettings {
            offset,
            ..TraceSettings::DEFAULT
        };
        let r = compute_image(
            &camera,
            &Tracer::new(scene, settings),
            &RenderOptions::default(),
            |t, ray| t.trace_local(ray),
        );
        (
            to_srgb8(r.width, r.height, &r.pixels),
            r.pixels_with(&whitted::query::ACNE),
        )
    };
    let near = whitted::scenes::lit_spheres();
    let far = near
        .clone()
        .scaled_and_moved(1000.0, Vec3::new(1e4, 0.0, -1e4));
    let (a, acne_near) = render(&near, OffsetPolicy::ErrorBound);
    let (b, acne_far) = render(&far, OffsetPolicy::ErrorBound);
    let e = image_error(&a, &b).unwrap();
    assert_eq!(
        (acne_near, acne_far),
        (0, 0),
        "the error-bound offset must leave no acne at either scale (offset_ray_origin, this \
         chapter; or, if you changed chapter 3, a shadow ray to a light behind the surface: \
         the n·l > 0 guard in direct_illumination)"
    );
    assert!(
        e.rmse < 0.5,
        "the scaled scene differs by {} levels RMSE (max {})",
        e.rmse,
        e.max
    );
    let (_, fixed_far) = render(&far, OffsetPolicy::FixedTMin(FIXED_T_MIN));
    assert!(
        fixed_far > 100,
        "the fixed t_min should show acne at this scale, showed {fixed_far} pixels"
    );
}

#[test]
fn a_ray_leaving_exactly_along_the_tangent_starts_outside() {
    // A ray that leaves a sphere exactly along its tangent plane (d·n = 0, here at the top
    // of a unit sphere, going along +x) belongs outside: pushed inward instead, it would
    // start inside and meet the sphere again at once, on a tiny chord. The offset takes the
    // outward side when d·n is not negative. (Found by mutation testing: `< 0` made `≤ 0`
    // changed no other test.)
    let sphere = Sphere::new(Vec3::ZERO, 1.0).unwrap();
    let down = Ray::new(Vec3::new(0.0, 5.0, 0.0), -Vec3::Y).unwrap();
    let t = sphere
        .hit_t(&down, TRange::FORWARD, SphereFormula::Stable)
        .expect("the top of the sphere");
    let s = sphere.surface_at(down.at(t), down.dir());
    let hit = Hit {
        t,
        point: s.point,
        normal: s.normal,
        geometric: s.normal,
        error: s.error,
        front_face: true,
        object: 0,
    };
    assert_eq!(
        hit.normal.dot(Vec3::X),
        0.0,
        "the set-up needs d·n = 0 exactly"
    );
    let origin = offset_ray_origin(&hit, Vec3::X);
    assert!(
        origin.y > hit.point.y,
        "a tangent ray must start on the outside: origin {origin}, hit {}",
        hit.point
    );
    let (ray, range) = spawn_ray(&hit, Vec3::X, OffsetPolicy::ErrorBound);
    assert_eq!(
        sphere.hit_t(&ray, range, SphereFormula::Stable),
        None,
        "a ray leaving along the tangent must not hit the sphere it leaves"
    );
}

#[test]
fn the_origin_moves_by_the_bound_along_the_normal_then_one_ulp_further_and_nowhere_else() {
    // A hit at (1, 2, 3) on a surface whose normal is −x, with an error bound of 2⁻¹⁰ in x
    // and none in y and z: the bound projected on the normal is |n|·error = 2⁻¹⁰, so the
    // origin moves 2⁻¹⁰ along x, to the side the new ray leaves, and then one ulp further
    // that way (so that the rounding of the sum cannot undo the push); y and z, which the
    // push does not move, stay exactly as they are. Every step is exact in f32: 1 ± 2⁻¹⁰
    // is representable, an ulp is 2⁻²⁴ just below 1 and 2⁻²³ just above it.
    let hit = Hit {
        t: 1.0,
        point: Vec3::new(1.0, 2.0, 3.0),
        normal: -Vec3::X,
        geometric: -Vec3::X,
        error: Vec3::new(2f32.powi(-10), 0.0, 0.0),
        front_face: true,
        object: 0,
    };
    let step = 2f32.powi(-10);
    // Leaving along the normal's side (d·n > 0): towards −x, and one ulp down.
    assert_eq!(
        offset_ray_origin(&hit, Vec3::new(-1.0, 0.5, 0.0)),
        Vec3::new(1.0 - step - 2f32.powi(-24), 2.0, 3.0),
        "a ray leaving on the normal's side starts 2⁻¹⁰ along it and one ulp further (a \
         push towards −x must be rounded down), with y and z untouched"
    );
    // Leaving on the other side (d·n < 0): towards +x, and one ulp up.
    assert_eq!(
        offset_ray_origin(&hit, Vec3::new(1.0, 0.5, 0.0)),
        Vec3::new(1.0 + step + 2f32.powi(-23), 2.0, 3.0),
        "a ray leaving on the far side starts 2⁻¹⁰ against the normal and one ulp further (a \
         push towards +x must be rounded up), with y and z untouched"
    );
}
