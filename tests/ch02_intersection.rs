//! Chapter 2: ray–sphere and ray–plane intersection, the closest hit.
//!
//! Known answers worked out by hand, the hard cases of `docs/numerics.md` against an
//! f64 oracle (with the textbook form's errors shown beside the stable form's), snapshots
//! of probe pixels' ray trees, and the image and diagram against the references.

mod common;

use common::{Rng, render_chapter};
use glam::DVec3;
use whitted::Vec3;
use whitted::camera::CameraSettings;
use whitted::intersection::{Plane, Shape, Sphere, SphereFormula};
use whitted::ray::{Ray, TRange};
use whitted::scene::{Material, Scene};

const EXE: &str = env!("CARGO_BIN_EXE_ch02_intersection");
const BOTH: [SphereFormula; 2] = [SphereFormula::Stable, SphereFormula::Textbook];

fn ray(o: [f32; 3], d: [f32; 3]) -> Ray {
    Ray::new(Vec3::from(o), Vec3::from(d)).unwrap()
}

/// A hit as these tests look at it: where, and the outward normal there.
#[derive(Debug, PartialEq)]
struct ShapeHit {
    t: f32,
    normal: Vec3,
}

/// The two steps the tracer takes for a shape, put together: `hit_t` finds where, then
/// `surface_at` gives the normal there.
trait Intersect {
    fn intersect(&self, r: &Ray, range: TRange, formula: SphereFormula) -> Option<ShapeHit>;
}

impl Intersect for Sphere {
    fn intersect(&self, r: &Ray, range: TRange, formula: SphereFormula) -> Option<ShapeHit> {
        let t = self.hit_t(r, range, formula)?;
        let normal = self.surface_at(r.at(t), r.dir()).normal;
        Some(ShapeHit { t, normal })
    }
}

impl Intersect for Plane {
    fn intersect(&self, r: &Ray, range: TRange, _: SphereFormula) -> Option<ShapeHit> {
        let t = self.hit_t(r, range)?;
        let normal = self.surface_at(r.at(t)).normal;
        Some(ShapeHit { t, normal })
    }
}

fn unit_sphere_at(z: f32) -> Sphere {
    Sphere::new(Vec3::new(0.0, 0.0, z), 1.0).unwrap()
}

#[test]
fn a_unit_sphere_five_away_is_hit_at_4_and_6() {
    // From the origin along −z, the sphere |p − (0,0,−5)| = 1 is entered at z = −4 and left
    // at z = −6: t = 4 and t = 6. Every step is exact in f32, so both forms must give exactly
    // these numbers.
    for formula in BOTH {
        let s = unit_sphere_at(-5.0);
        let r = ray([0.0; 3], [0.0, 0.0, -1.0]);
        let roots = match formula {
            SphereFormula::Stable => s.roots_stable(&r),
            SphereFormula::Textbook => s.roots_textbook(&r),
        };
        assert_eq!(roots, Some((4.0, 6.0)), "{formula:?}");
        let near = s
            .intersect(&r, TRange::FORWARD, formula)
            .expect("the near side is hit");
        assert_eq!(
            (near.t, near.normal),
            (4.0, Vec3::Z),
            "{formula:?}: near hit, normal towards the ray"
        );
        // Starting past the near hit, the far side is next; its outward normal points away.
        let far = s
            .intersect(&r, TRange::FORWARD.after(4.5), formula)
            .expect("the far side is hit");
        assert_eq!((far.t, far.normal), (6.0, -Vec3::Z), "{formula:?}: far hit");
        // And nothing when t_max stops short of the sphere.
        assert_eq!(
            s.intersect(&r, TRange::FORWARD.until(3.9), formula),
            None,
            "{formula:?}"
        );
    }
}

#[test]
fn a_tangent_ray_touches_once_at_t_5() {
    // The ray (0, 1, 0) + t(0, 0, −1) passes at distance 1 from the centre (0, 0, −5): the
    // discriminant is exactly 0 and both roots are t = 5, at the point (0, 1, −5).
    let s = unit_sphere_at(-5.0);
    let r = ray([0.0, 1.0, 0.0], [0.0, 0.0, -1.0]);
    assert_eq!(
        s.roots_stable(&r),
        Some((5.0, 5.0)),
        "a tangent ray has a double root at t = 5 (stable form)"
    );
    assert_eq!(
        s.roots_textbook(&r),
        Some((5.0, 5.0)),
        "a tangent ray has a double root at t = 5 (textbook form)"
    );
}

#[test]
fn a_ray_that_passes_by_misses() {
    // Closest approach 1.5 > r = 1.
    let r = ray([0.0, 1.5, 0.0], [0.0, 0.0, -1.0]);
    for formula in BOTH {
        assert_eq!(
            unit_sphere_at(-5.0).intersect(&r, TRange::FORWARD, formula),
            None,
            "{formula:?}"
        );
    }
}

#[test]
fn a_ray_starting_inside_the_sphere_hits_the_far_side() {
    // From the centre, the roots are −1 and 1: the first one in (0, ∞) is 1, and the ray
    // meets the surface from inside, so it is a back-face hit with the normal along the ray.
    let s = unit_sphere_at(-5.0);
    let r = ray([0.0, 0.0, -5.0], [0.0, 1.0, 0.0]);
    assert_eq!(
        s.roots_stable(&r),
        Some((-1.0, 1.0)),
        "from the centre of a unit sphere the roots are −1 and +1: the near root is behind the origin"
    );
    let scene = Scene::new(
        CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 45.0),
        Vec3::ZERO,
    )
    .with("ball", Shape::Sphere(s), Material::matte(Vec3::ONE));
    let hit = scene
        .closest_hit(&r, TRange::FORWARD)
        .expect("the inside of the sphere is hit");
    assert_eq!(
        hit.t, 1.0,
        "from inside, the hit is the far side at t = 1 (the first root inside the range, not the smaller root)"
    );
    assert_eq!(hit.normal, Vec3::Y, "the normal is outward, along the ray");
    assert!(!hit.front_face, "hit from inside: back face");
    assert_eq!(
        hit.facing_normal(),
        -Vec3::Y,
        "the facing normal points back at the ray"
    );
}

#[test]
fn a_sphere_behind_the_ray_is_not_hit() {
    // Roots −6 and −4: both behind the origin.
    let r = ray([0.0; 3], [0.0, 0.0, -1.0]);
    assert_eq!(
        unit_sphere_at(5.0).roots_stable(&r),
        Some((-6.0, -4.0)),
        "a sphere behind the ray has both roots negative; hit_t must then report no hit"
    );
    for formula in BOTH {
        assert_eq!(
            unit_sphere_at(5.0).intersect(&r, TRange::FORWARD, formula),
            None,
            "{formula:?}"
        );
    }
}

#[test]
fn planes_are_hit_where_the_formula_says_and_parallel_rays_miss() {
    let floor = Plane::new(Vec3::ZERO, Vec3::Y).unwrap();
    // From height 2 at 30° below the horizon: t = 2 / sin 30° = 4. Tolerance 1e-6.
    let (s, c) = (30f32.to_radians().sin(), 30f32.to_radians().cos());
    let hit = floor
        .intersect(
            &ray([0.0, 2.0, 0.0], [c, -s, 0.0]),
            TRange::FORWARD,
            SphereFormula::Stable,
        )
        .expect("hit");
    assert!((hit.t - 4.0).abs() < 1e-6, "t = {}", hit.t);
    // From below: hit, t = 4 as well, same outward normal (planes are two-sided).
    let from_below = floor
        .intersect(
            &ray([0.0, -2.0, 0.0], [c, s, 0.0]),
            TRange::FORWARD,
            SphereFormula::Stable,
        )
        .expect("hit");
    assert_eq!(
        from_below.normal,
        Vec3::Y,
        "a plane's normal is the same from either side (it is two-sided; front_face tells the side)"
    );
    // Parallel above the plane, and lying in it: no hit, and nothing infinite or NaN.
    assert_eq!(
        floor.intersect(
            &ray([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
            TRange::FORWARD,
            SphereFormula::Stable
        ),
        None,
        "a ray parallel to the plane, above it, never meets it"
    );
    assert_eq!(
        floor.intersect(
            &ray([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
            TRange::FORWARD,
            SphereFormula::Stable
        ),
        None,
        "a ray lying in the plane must report no hit (the formula would be 0/0)"
    );
    // Pointing away: the hit would be at t < 0.
    assert_eq!(
        floor.intersect(
            &ray([0.0, 2.0, 0.0], [0.0, 1.0, 0.0]),
            TRange::FORWARD,
            SphereFormula::Stable
        ),
        None,
        "a ray pointing away from the plane would hit it at t < 0, outside the range"
    );
    // Almost parallel: d·n = −1e-39, a subnormal, so t = 1 / 1e-39 overflows f32 (max 3.4e38)
    // to ∞, which the open range (0, ∞) rejects: no infinity escapes as a hit.
    let r = Ray::from_unit(Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, -1e-39, 0.0));
    assert_eq!(
        floor.intersect(&r, TRange::FORWARD, SphereFormula::Stable),
        None,
        "t overflowed to infinity: the open range (0, ∞) must not accept it"
    );
    // At d·n = −1e-30 the plane really is hit, at the finite t = 1e30.
    let r = Ray::from_unit(Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, -1e-30, 0.0));
    assert_eq!(
        floor
            .intersect(&r, TRange::FORWARD, SphereFormula::Stable)
            .map(|h| h.t),
        Some(1e30),
        "an almost parallel ray still hits at the finite t = 1e30"
    );
}

#[test]
fn non_finite_rays_never_hit() {
    // Ray::new refuses these directions; a ray built by hand with one (outside every
    // routine's contract) must still hit nothing rather than report a NaN hit.
    let scene = whitted::scenes::three_spheres();
    for dir in [Vec3::NAN, Vec3::ZERO, Vec3::new(f32::INFINITY, 0.0, 0.0)] {
        let origin = Vec3::new(0.0, 1.0, 6.0);
        assert!(Ray::new(origin, dir).is_err(), "Ray::new must refuse {dir}");
        let r = Ray::from_unit(origin, dir);
        assert_eq!(
            scene.closest_hit(&r, TRange::FORWARD),
            None,
            "direction {dir}"
        );
    }
}

#[test]
fn the_closest_hit_wins_whatever_the_order_of_the_objects() {
    // Spheres at z = −4, −8, −12 along the ray: the nearest is entered at t = 3.
    let r = ray([0.0; 3], [0.0, 0.0, -1.0]);
    let spheres = [
        unit_sphere_at(-8.0),
        unit_sphere_at(-4.0),
        unit_sphere_at(-12.0),
    ];
    for rotation in 0..3 {
        let mut scene = Scene::new(
            CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 45.0),
            Vec3::ZERO,
        );
        for k in 0..3 {
            let s = spheres[(k + rotation) % 3];
            scene = scene.with(
                &format!("z{}", s.center().z),
                Shape::Sphere(s),
                Material::matte(Vec3::ONE),
            );
        }
        let hit = scene.closest_hit(&r, TRange::FORWARD).unwrap();
        let got = (hit.t, scene.objects()[hit.object].name.as_str());
        assert_eq!(
            got,
            (3.0, "z-4"),
            "spheres at z = -8, -4, -12 (listed in rotation {rotation}): the closest hit is the \
             near side of z-4 at t = 3, got t = {} on {}. Either a later object's hit replaced a \
             nearer one (after a hit, only nearer hits may win: the range ends at it), or a \
             sphere gave its far root (t0 ≤ t1, the nearer first) — docs/ch02_intersection.md, \
             \"The closest hit, and which face\"",
            got.0,
            got.1
        );
    }
}

/// The oracle: the same ray and sphere, converted exactly to f64 and solved there. The ray
/// is o + t·d with the f32 `d` exactly as given, which is unit length only to about 1e-7, so
/// the oracle keeps a = d·d: a t² + 2b t + c = 0 with b = f·d, c = f·f − r², discriminant
/// a·r² − |f × d|² (the closest-approach form), stable roots c/q and q/a. In f64 its error
/// is about 1e-16 · |o − c|, far below anything f32 can show.
fn oracle(s: &Sphere, r: &Ray) -> Option<f64> {
    let (o, d, c, rad) = (
        r.origin().as_dvec3(),
        r.dir().as_dvec3(),
        s.center().as_dvec3(),
        f64::from(s.radius()),
    );
    let f = o - c;
    let (a, b) = (d.dot(d), f.dot(d));
    let disc = a * rad * rad - f.cross(d).length_squared();
    if disc < 0.0 {
        return None;
    }
    let q = -(b + disc.sqrt().copysign(b));
    let (t0, t1) = ((f.length_squared() - rad * rad) / q, q / a);
    let (t0, t1) = (t0.min(t1), t0.max(t1));
    [t0, t1].into_iter().find(|&t| t > 0.0)
}

/// Rays from the origin towards a unit sphere `distance` away, aimed to pass its centre at
/// impact parameters uniform in [0, 1.3) (so about 3 in 4 hit), around a random axis.
fn rays_at_a_far_sphere(distance: f64, n: usize, seed: u64) -> (Sphere, Vec<Ray>) {
    let center = DVec3::new(0.3, -0.2, -1.0).normalize() * distance;
    let sphere = Sphere::new(center.as_vec3(), 1.0).unwrap();
    let mut rng = Rng(seed);
    let axis = center.normalize();
    let side = axis.cross(DVec3::Y).normalize();
    let up = side.cross(axis);
    let rays = (0..n)
        .map(|_| {
            let (b, phi) = (rng.range(0.0, 1.3), rng.range(0.0, std::f64::consts::TAU));
            let target = center + (side * phi.cos() + up * phi.sin()) * b;
            Ray::new(Vec3::ZERO, target.as_vec3()).unwrap()
        })
        .collect();
    (sphere, rays)
}

/// Does the ray pass the silhouette so closely that f32 cannot decide hit or miss? The
/// closest-approach vector f − (f·d)d is made from products of size |f|, so its length is
/// known only to a few ε·|f|: a ray whose true closest approach is within 8ε·|f| of r is in
/// that band, whatever the formula.
fn undecidable_in_f32(s: &Sphere, r: &Ray) -> bool {
    let (f, d) = (
        r.origin().as_dvec3() - s.center().as_dvec3(),
        r.dir().as_dvec3(),
    );
    let closest = f.cross(d).length() / d.length();
    (closest - f64::from(s.radius())).abs() < 8.0 * f64::from(f32::EPSILON) * f.length()
}

/// For one formula: how many rays (outside the undecidable band) get hit-or-miss wrong
/// against the oracle, and the largest error in t (relative to t) over the rays both call
/// hits.
fn errors(sphere: &Sphere, rays: &[Ray], formula: SphereFormula) -> (usize, f64) {
    let (mut wrong, mut worst) = (0, 0.0f64);
    for r in rays.iter().filter(|r| !undecidable_in_f32(sphere, r)) {
        match (
            sphere.intersect(r, TRange::FORWARD, formula),
            oracle(sphere, r),
        ) {
            (Some(h), Some(t)) => worst = worst.max((f64::from(h.t) - t).abs() / t),
            (None, None) => {}
            _ => wrong += 1,
        }
    }
    (wrong, worst)
}

#[test]
fn far_and_small_spheres_stay_exact_with_the_stable_form() {
    // Hard case (docs/numerics.md): the textbook discriminant b² − 4ac cancels catastrophically for a unit
    // sphere 1e3 or 1e4 away. The stable form must agree with the f64 oracle on every ray's
    // hit or miss, and put t within 16ε relative (ε = 2⁻²³). Why 16: t comes from f·d, a
    // three-term dot product of numbers of size |f| ≈ t (three roundings of ε·t), a square
    // root, a division and a few subtractions, and the f32 d is unit only to about 1e-7 —
    // about eight roundings of size ε·t in all; 6.4ε was the worst seen over these 40 000
    // rays. The textbook form is off by far more (the table below).
    // Rays that pass within 8ε·|f| of the silhouette (see `undecidable_in_f32`) are left out
    // of the count: no f32 formula can decide them; the table says how many there were.
    let mut table =
        String::from("distance  formula    wrong hit/miss (of 20000)  worst relative t error\n");
    for (distance, seed) in [(1e3, 3), (1e4, 4)] {
        let (sphere, rays) = rays_at_a_far_sphere(distance, 20_000, seed);
        let band = rays
            .iter()
            .filter(|r| undecidable_in_f32(&sphere, r))
            .count();
        table.push_str(&format!(
            "{distance:>8.0}  ({band} rays within 8ε·|f| of the silhouette left out)\n"
        ));
        let (wrong, worst) = errors(&sphere, &rays, SphereFormula::Stable);
        let (tb_wrong, tb_worst) = errors(&sphere, &rays, SphereFormula::Textbook);
        assert_eq!(
            wrong, 0,
            "stable form, sphere {distance} away: {wrong} rays get hit/miss wrong (textbook: {tb_wrong})"
        );
        assert!(
            worst <= 16.0 * f64::from(f32::EPSILON),
            "stable form, sphere {distance} away: t off by {worst:e} (relative)"
        );
        // The comparison only means something if the textbook form really fails here.
        assert!(
            tb_wrong > 100,
            "the textbook form got only {tb_wrong} of 20000 wrong at {distance}: is it still the textbook form?"
        );
        table.push_str(&format!(
            "{distance:>8.0}  stable     {wrong:>25}  {worst:>22.1e}\n"
        ));
        table.push_str(&format!(
            "{distance:>8.0}  textbook   {tb_wrong:>25}  {tb_worst:>22.1e}\n"
        ));
    }
    crate::reviewed_snapshot!("far_sphere_errors", table);
}

#[test]
fn grazing_rays_just_outside_the_sphere_miss() {
    // Hard case (docs/numerics.md): rays that pass a unit sphere at 1 + 1e-6 from its centre, starting 10
    // away. They miss; the oracle confirms it for the rounded f32 inputs. The stable form
    // computes the closest approach directly and must report no hit at all.
    let sphere = Sphere::new(Vec3::ZERO, 1.0).unwrap();
    let mut rng = Rng(7);
    let (mut n, mut stable_hits, mut textbook_hits) = (0, 0, 0);
    for _ in 0..10_000 {
        let toward = rng.unit_vector();
        let side = toward.any_orthonormal_vector();
        let start = -toward * 10.0 + side * (1.0 + 1e-6);
        let r = Ray::new(start.as_vec3(), toward.as_vec3()).unwrap();
        if oracle(&sphere, &r).is_some() {
            continue; // rounding to f32 moved this one inside; not a grazing miss any more
        }
        n += 1;
        stable_hits += usize::from(
            sphere
                .intersect(&r, TRange::FORWARD, SphereFormula::Stable)
                .is_some(),
        );
        textbook_hits += usize::from(
            sphere
                .intersect(&r, TRange::FORWARD, SphereFormula::Textbook)
                .is_some(),
        );
    }
    assert!(
        n > 9000,
        "only {n} of the grazing rays stayed misses after rounding"
    );
    assert_eq!(
        stable_hits, 0,
        "stable form: {stable_hits} of {n} grazing misses reported as hits (textbook: {textbook_hits})"
    );
    assert!(
        textbook_hits > n / 2,
        "the textbook form should fail on most of these (docs/numerics.md), got {textbook_hits} of {n}"
    );
    let reviewed = format!(
        "{n} grazing misses: stable form reports {stable_hits} hits, textbook form {textbook_hits}"
    );
    crate::reviewed_snapshot!("grazing_rays", reviewed);
}

#[test]
fn a_camera_just_above_a_huge_sphere_gets_t_right() {
    // Hard case (docs/numerics.md): radius 1e5, eye 1 above the surface. In f32, c = f·f − r² is the small
    // difference of two numbers near 1e10 (ulp 1024): every pure-f32 form is ~1 % off. The
    // stable form computes c in f64. Looking 2° to 85° below the horizon, the relative
    // error in t must stay below 1e-4: near the horizon the f32 discriminant
    // r² − |f − (f·d)d|² still loses a few digits (ulp 1024 out of Δ ≈ 3e6 at 2°).
    let sphere = Sphere::new(Vec3::new(0.0, -1e5, 0.0), 1e5).unwrap();
    let (mut worst, mut worst_textbook) = (0.0f64, 0.0f64);
    for k in 0..=83 {
        let below = (2.0 + f64::from(k)).to_radians();
        let r = Ray::new(
            Vec3::new(0.0, 1.0, 0.0),
            DVec3::new(below.cos(), -below.sin(), 0.0).as_vec3(),
        )
        .unwrap();
        let t = oracle(&sphere, &r).expect("looking down at the sphere must hit it");
        let got = sphere
            .intersect(&r, TRange::FORWARD, SphereFormula::Stable)
            .expect("stable form must hit");
        worst = worst.max((f64::from(got.t) - t).abs() / t);
        if let Some(h) = sphere.intersect(&r, TRange::FORWARD, SphereFormula::Textbook) {
            worst_textbook = worst_textbook.max((f64::from(h.t) - t).abs() / t);
        }
    }
    println!("stable: worst relative error {worst:.1e}; textbook: {worst_textbook:.1e}");
    assert!(
        worst < 0.5,
        "stable form: t off by {worst:e} relative, far more than rounding could do: the hit \
         must be the nearest root in front of the ray (t₀ before t₁, Sphere::hit)"
    );
    assert!(
        worst < 1e-4,
        "stable form: t off by {worst:e} relative (textbook: {worst_textbook:e})"
    );
    assert!(
        worst_textbook > 1e-3,
        "the textbook form should be visibly off here, was {worst_textbook:e}"
    );
}

#[test]
fn sphere_hit_points_lie_on_the_sphere() {
    // Invariant (docs/numerics.md): ||p − c| − r| ≤ 8ε(|o − c| + r), over random spheres and rays
    // (radius 1e-3 to 1e3, centre up to 1e4 away). p = o + t·d carries the error of t, which
    // scales with |o − c| + r. The usual statement is for scenes near the origin; away from it
    // the point's own f32 coordinates round by half an ulp each, (√3/2)·ε·|p| in all, which no
    // formula can avoid, so the bound here adds ε·|p|.
    let mut rng = Rng(11);
    let mut checked = 0;
    for _ in 0..20_000 {
        let radius = 10f64.powf(rng.range(-3.0, 3.0));
        let center = rng.unit_vector() * 10f64.powf(rng.range(0.0, 4.0));
        let origin = center + rng.unit_vector() * radius * rng.range(1.01, 50.0);
        let aim = center + rng.unit_vector() * radius * rng.range(0.0, 0.99);
        let sphere = Sphere::new(center.as_vec3(), radius as f32).unwrap();
        let r = Ray::new(origin.as_vec3(), (aim - origin).as_vec3()).unwrap();
        let Some(h) = sphere.intersect(&r, TRange::FORWARD, SphereFormula::Stable) else {
            continue;
        };
        checked += 1;
        let p = r.at(h.t).as_dvec3();
        let c = sphere.center().as_dvec3();
        let residual = ((p - c).length() - f64::from(sphere.radius())).abs();
        let eps = f64::from(f32::EPSILON);
        let bound = 8.0 * eps * ((r.origin().as_dvec3() - c).length() + f64::from(sphere.radius()))
            + eps * p.length();
        assert!(
            residual <= bound,
            "hit point off the sphere by {residual:e} (bound {bound:e}); sphere r = {radius:e} at {center}"
        );
    }
    assert!(
        checked > 15_000,
        "only {checked} rays hit; the generator is off"
    );
}

#[test]
fn probe_pixel_rays_are_as_reviewed() {
    // Reviewed by hand against the scene (src/scenes/mod.rs; eye at (0, 1, 6)):
    // - (320, 235) looks nearly straight ahead and hits the green sphere (centre z = −2.5,
    //   radius 1) on its front, at t ≈ 8.5 − 1 ≈ 7.6;
    // - (100, 240) hits the red sphere (centre (−2, 1, 0)) on its front, t ≈ 5.3;
    // - (320, 60) looks up: no object, a miss (sky);
    // - (400, 460) looks down and hits the floor from above (normal +y, front face).
    let mut text = String::new();
    for probe in ["320,235", "100,240", "320,60", "400,460"] {
        let (_, _, stdout) = render_chapter(EXE, "ch02_probe_rays", &["--explain", probe]);
        text.push_str(&format!(
            "$ ch02_intersection --explain {probe}\n{stdout}\n"
        ));
    }
    crate::reviewed_snapshot!("ch02_probe_rays", text);
}

/// Both roots, in `f64`, of the line the `f32` ray really is (its `d` is unit length only to
/// about 6e-8, so `a = d·d` is kept): the closest-approach form with `|f × d|²`. In `f64` it cancels
/// too, but only by `1e-16·r²/Δ`: for the chords below `Δ` is never under about `1e-7·r²`
/// (the `f32` origin sits up to half an ulp off the sphere, and that alone makes
/// `|f·f − r²|` about `1e-7·r²`), so the oracle is good to about 1e-9 relative, far inside
/// the 2-ulp tolerance it checks.
fn oracle_roots(s: &Sphere, r: &Ray) -> Option<(f64, f64)> {
    let (f, d) = (
        r.origin().as_dvec3() - s.center().as_dvec3(),
        r.dir().as_dvec3(),
    );
    let (rad, a) = (f64::from(s.radius()), d.dot(d));
    let disc = a * rad * rad - f.cross(d).length_squared();
    if disc < 0.0 {
        return None;
    }
    let b = f.dot(d);
    let q = -(b + disc.sqrt().copysign(b));
    let (t0, t1) = ((f.length_squared() - rad * rad) / q, q / a);
    Some((t0.min(t1), t0.max(t1)))
}

#[test]
fn chords_from_the_surface_keep_their_digits() {
    // Hard case (docs/numerics.md, "Ray–sphere: chords from the surface"). A refracted or
    // internally reflected ray starts on the sphere. From a random point of a random sphere
    // (radius 1e-3 to 1e3, centre up to 1e4 away, as f32: c + r·n), a ray goes into the
    // sphere at angle θ to the tangent plane; its far root is the chord, about 2r·sin θ.
    // The closest-approach form cancels there (Δ = r² sin² θ from two numbers near r²);
    // the tracer's form from the surface must stay within 2 ulps (2ε relative: the f64
    // work is exact to about 1e-9, then one rounding to f32) of the f64 oracle, down to
    // θ = 1e-6. The table keeps the worst relative error of each form at each angle.
    let mut rng = Rng(23);
    let mut table = String::from(
        "theta    closest approach   from the surface   (worst relative error of t1)\n",
    );
    for exponent in 1..=6 {
        let theta = 10f64.powi(-exponent);
        let (mut worst_closest, mut worst_surface, mut checked) = (0.0f64, 0.0f64, 0);
        for _ in 0..2000 {
            let radius = 10f64.powf(rng.range(-3.0, 3.0));
            let center = rng.unit_vector() * 10f64.powf(rng.range(0.0, 4.0));
            let Ok(sphere) = Sphere::new(center.as_vec3(), radius as f32) else {
                continue; // smaller than the f32 spacing at its centre: refused
            };
            let n = rng.unit_vector();
            let tangent = n.any_orthonormal_vector();
            let origin = sphere.center() + (n * radius).as_vec3();
            let dir = (tangent * theta.cos() - n * theta.sin()).as_vec3();
            let r = Ray::new(origin, dir).unwrap();
            let Some((_, far)) = oracle_roots(&sphere, &r) else {
                continue; // the rounded origin is outside and the line misses
            };
            if far <= 0.0 {
                continue;
            }
            checked += 1;
            let error =
                |t: Option<(f32, f32)>| t.map_or(1.0, |(_, t1)| (f64::from(t1) - far).abs() / far);
            worst_closest = worst_closest.max(error(sphere.roots_closest_approach(&r)));
            let surface = error(sphere.roots_from_surface(&r));
            assert!(
                surface <= 2.0 * f64::from(f32::EPSILON),
                "θ = {theta:e}, radius {radius:e}, centre {center}: the chord from the surface \
                 is off by {surface:e} relative (oracle t = {far:e}); a spawned ray inside glass \
                 would come out in the wrong place"
            );
            worst_surface = worst_surface.max(surface);
            // And roots_stable must pick the surface form for such a ray.
            assert_eq!(
                sphere.roots_stable(&r),
                sphere.roots_from_surface(&r),
                "roots_stable must take the surface form for a ray that starts on the sphere"
            );
        }
        // Some rounded origins sit outside the sphere by more than the chord dips in, and
        // their lines miss: fewer chords are left at small angles, never none.
        assert!(
            checked >= 500,
            "θ = {theta:e}: only {checked} chords checked"
        );
        table.push_str(&format!(
            "{theta:>7.0e}  {worst_closest:>16.1e}   {worst_surface:>16.1e}   ({checked} chords)\n"
        ));
    }
    crate::reviewed_snapshot!("chords_from_the_surface", table);
}

#[test]
fn a_spheres_normal_is_unit_length_at_any_radius() {
    // A sphere of radius 2.5 at (1, −2, 0.5), hit by a ray aimed at the point of its surface
    // in the direction u = (2, 3, 6)/7 from the centre: the normal there is u itself, of
    // length 1. (Dividing the radial vector by anything but the radius would give it length
    // 2.5 or 1/2.5 here, which no unit sphere shows.)
    let center = Vec3::new(1.0, -2.0, 0.5);
    let u = Vec3::new(2.0, 3.0, 6.0) / 7.0;
    let on = center + 2.5 * u;
    let scene = Scene::new(
        CameraSettings::look_at(Vec3::new(0.0, 0.0, 9.0), Vec3::ZERO, 45.0),
        Vec3::ONE,
    )
    .with(
        "ball",
        Shape::sphere(center, 2.5),
        Material::matte(Vec3::ONE),
    );
    let from = on + 4.0 * u + Vec3::new(0.3, -0.2, 0.1);
    let r = Ray::new(from, on - from).expect("a direction");
    let hit = scene
        .closest_hit(&r, TRange::FORWARD)
        .expect("the ray is aimed at the sphere");
    assert!(
        (hit.normal.length() - 1.0).abs() < 1e-6 && (hit.normal - u).length() < 1e-5,
        "the normal of a sphere of radius 2.5 at the point c + 2.5·u must be u = {u}, of \
         length 1: got {} (length {}); it is (p − c)/r",
        hit.normal,
        hit.normal.length()
    );
}
