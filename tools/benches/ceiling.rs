//! The ceiling: how fast a Whitted tracer can go on this machine, scalar and four rays at a
//! time, and what each of this crate's accuracy features costs on the way from the fastest
//! plain one to the course's `trace()`.
//!
//!     cargo bench -p whitted-tools --bench ceiling                          # chapters 5 and 6, 1024×768
//!     WHITTED_BENCH_RUNS=9 WHITTED_BENCH_SIZE=640x480 cargo bench -p whitted-tools --bench ceiling
//!
//! Step 0, `lean`, is the tracer a speed-minded tutorial would write: the spheres and the
//! planes in two lists of their own, each plane's `n·p` computed once, a sphere behind the
//! ray dropped before its square root, the hit point taken as `o + t·d`, and the tutorials'
//! fixed `t_min = 1e-4` for the rays that leave a surface (as [`OffsetPolicy::FixedTMin`]:
//! the ray starts at the hit point, so a shadow ray runs along the shading's own `l`). No ray
//! log, no hooks. Its shading, Fresnel and recursion are the crate's (same terms, same depth),
//! so it traces the same rays as the chapter.
//!
//! Each next step swaps one lean piece for the crate's own, and keeps the ones before:
//!
//! 1. the crate's shape tests (`Sphere::hit_t`, stable, with its `f64` `c`; `Plane::hit_t`);
//! 2. the crate's hit record (`hit_on`: the point projected back onto the surface, and the
//!    bound on its error);
//! 3. the crate's ray origins (`OffsetPolicy::ErrorBound`: pushed off by that bound, then
//!    one ulp; `spawn_ray_to`, `spawn_ray`);
//! 4. the crate itself: `Tracer::trace`, as `cargo run --bin ch05_reflection` runs it
//!    (the scene's one list of shapes, the ray log's hooks).
//!
//! Steps 5 and 6 trace *packets*: the primary rays of 2×2 pixels together, one per SIMD lane
//! (glam's `Vec4`: SSE2 on x86-64), then their shadow rays to each light, their reflected
//! rays and their refracted rays, four at a time. The shape tests run on the four lanes at
//! once; hit records, shading and new rays are worked out lane by lane, by the same code as
//! the scalar steps. Step 5 is step 0 in packets; step 6 adds steps 2 and 3 (its shape tests
//! stay the lean `f32` ones).
//!
//! Step 9 is the packet tracer the course could keep: the primary rays of 2×2 pixels and
//! their shadow rays four at a time, as step 6, but every reflected and refracted ray traced
//! one at a time by the scalar `trace`, with step 3's pieces.
//!
//! Steps 7 and 8 try a cheaper robust origin in place of step 3's: Wächter and Binder's
//! (Ray Tracing Gems, 2019, ch. 6), the hit point moved along its normal by 256 units in the
//! last place of each coordinate, with no error bound to carry. Step 7 applies it to step 1's
//! `o + t·d`, step 8 to step 2's point on the surface; the ×1000 table says whether either
//! keeps chapter 4's hard case clean.
//!
//! Every step renders the image and compares it with step 4's (8-bit sRGB, as the reference
//! images are compared), so each second saved is shown beside the error it costs. Then the
//! hard case of chapter 4: the same scene ×1000 and moved 10⁴ away, where a fixed `t_min`
//! no longer covers the error of the hit point.
//!
//! Runs are interleaved (every step once, then again), on one thread; the table gives the
//! median and the minimum of the render alone.
//!
//! Read the ends more than the rungs between them: a rung also measures how the compiler lays
//! out that variant. While this bench was written, step 1's cost over step 0 moved between
//! 5 % and 20 % with changes to the lean code's shadow rays, which step 1 does not touch.

// `!(x >= 0.0)` is the crate's way of saying "no, or NaN" (src/lib.rs).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::time::Instant;

use glam::{BVec4A, Vec3, Vec4};

use whitted::camera::Camera;
use whitted::intersection::{Hit, Plane, Shape, Sphere, SphereFormula};
use whitted::metrics::image_error;
use whitted::offset::{FIXED_T_MIN, OffsetPolicy, SHADOW_T_MAX_FRACTION, spawn_ray, spawn_ray_to};
use whitted::output::{PngColor, Rgb8, to_srgb8, write_png_atomic};
use whitted::ray::{Ray, TRange};
use whitted::scene::{Material, Scene};
use whitted::scenes;
use whitted::shading::{phong, reflect};
use whitted::tracer::{TraceSettings, Tracer};
use whitted_tools::measure::median;

/// What each step swaps in (see the module docs): step 0 is all lean, step 4 the crate,
/// steps 5, 6 and 9 trace in packets, and 7 and 8 try another ray origin.
const STEPS: [&str; 10] = [
    "lean: typed lists, `n·p` stored, early sphere exit, fixed `t_min`",
    "+ the crate's shape tests (stable sphere, `f64` `c`)",
    "+ the crate's hit record (point on the surface, error bound)",
    "+ the crate's ray origins (error-bound offset)",
    "the crate: `Tracer::trace`",
    "packets of 2×2 rays (SIMD), lean as step 0",
    "packets, with steps 2 and 3 (hit record, ray origins)",
    "step 1 + Wächter and Binder's origins (`o + t·d`, 256 ulps along the normal)",
    "step 2 + Wächter and Binder's origins (point on the surface, 256 ulps along the normal)",
    "packets for primary rays and their shadow rays only, the recursion per ray (step 3's pieces)",
];

/// Where a step's rays leave a surface from.
#[derive(PartialEq)]
enum Origins {
    /// At the hit point, with hits closer than `FIXED_T_MIN` ignored.
    FixedTMin,
    /// The crate's: pushed off by the hit point's error bound, then one ulp.
    ErrorBound,
    /// Wächter and Binder's: pushed along the normal by a fixed number of ulps.
    Ulps,
}

/// Which steps use the crate's shape tests, its hit record, and which ray origins.
const fn crate_shapes(step: u8) -> bool {
    step >= 1
}
const fn crate_hit_record(step: u8) -> bool {
    matches!(step, 2..=4 | 8 | 9)
}
const fn origins(step: u8) -> Origins {
    match step {
        3 | 4 | 9 => Origins::ErrorBound,
        7 | 8 => Origins::Ulps,
        _ => Origins::FixedTMin,
    }
}

/// Wächter and Binder's ray origin ("A Fast and Robust Method for Avoiding
/// Self-Intersection", Ray Tracing Gems, 2019, ch. 6), for a ray leaving `hit` along `dir`:
/// the hit point moved along the geometric normal `n`, turned to the side `dir` goes, by
/// `256·nᵢ` units in the last place of each coordinate, added to the float's bits as an
/// integer; a coordinate within 1/32 of 0, where ulps are tiny, moves by `nᵢ/65536` instead.
/// No error bound is needed: the push is a fixed number of ulps, so it scales with the
/// point's magnitude as its rounding error does (the same call as
/// [`whitted::offset::offset_ray_origin`]).
fn ulps_origin(hit: &Hit, dir: Vec3) -> Vec3 {
    let (p, n) = (hit.point, hit.geometric);
    let n = if dir.dot(n) < 0.0 { -n } else { n };
    let one = |p: f32, n: f32| {
        if p.abs() < 1.0 / 32.0 {
            return p + n / 65536.0;
        }
        let ulps = (256.0 * n) as i32;
        let ulps = if p < 0.0 { -ulps } else { ulps };
        f32::from_bits((p.to_bits() as i32).wrapping_add(ulps) as u32)
    };
    Vec3::new(one(p.x, n.x), one(p.y, n.y), one(p.z, n.z))
}

/// A shadow ray from `origin` to the light at `target`: hits count from `t_min` to just short
/// of the light (as `spawn_ray_to` makes them).
fn ray_to(origin: Vec3, target: Vec3, t_min: f32) -> (Ray, TRange) {
    let to_target = target - origin;
    let distance = to_target.length();
    let ray = Ray::from_unit(origin, to_target / distance);
    (
        ray,
        TRange::FORWARD
            .after(t_min)
            .until(distance * SHADOW_T_MAX_FRACTION),
    )
}

/// The step that is the crate itself, which the others are compared with.
const CRATE: usize = 4;
/// The step that uses all of the crate's pieces, and so must give the crate's image.
const MATCHES_CRATE: usize = 3;

struct LeanSphere {
    shape: Sphere,
    r2: f32,
    object: usize,
}

struct LeanPlane {
    shape: Plane,
    /// `n·p`, so that `t = (d − n·o) / (n·dir)`.
    d: f32,
    object: usize,
}

/// The scene with its shapes sorted by kind, traced with the pieces of step `STEP`. The step
/// is a constant, so each step is compiled on its own, with no test of it in the loops.
struct Lean<'a, const STEP: u8> {
    scene: &'a Scene,
    spheres: Vec<LeanSphere>,
    planes: Vec<LeanPlane>,
    settings: TraceSettings,
}

/// The smaller root of the sphere in `range`, or infinity. The stable form, in `f32`.
fn lean_sphere(s: &LeanSphere, ray: &Ray, range: TRange) -> f32 {
    let f = ray.origin() - s.shape.center();
    let b = f.dot(ray.dir());
    let c = f.length_squared() - s.r2;
    if c > 0.0 && b > 0.0 && range.min() >= 0.0 {
        return f32::INFINITY; // outside the sphere and moving away: both roots are negative
    }
    let discriminant = s.r2 - (f - b * ray.dir()).length_squared();
    if !(discriminant >= 0.0) {
        return f32::INFINITY;
    }
    let q = -(b + discriminant.sqrt().copysign(b));
    let (t0, t1) = (c / q, q);
    let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
    if range.surrounds(t0) {
        t0
    } else if range.surrounds(t1) {
        t1
    } else {
        f32::INFINITY
    }
}

fn lean_plane(p: &LeanPlane, ray: &Ray, range: TRange) -> f32 {
    let t = (p.d - p.shape.normal().dot(ray.origin())) / p.shape.normal().dot(ray.dir());
    if range.surrounds(t) { t } else { f32::INFINITY }
}

impl<const STEP: u8> Lean<'_, STEP> {
    fn new(scene: &Scene, settings: TraceSettings) -> Lean<'_, STEP> {
        let (mut spheres, mut planes) = (Vec::new(), Vec::new());
        for (object, o) in scene.objects().iter().enumerate() {
            match *o.shape() {
                Shape::Sphere(shape) => spheres.push(LeanSphere {
                    shape,
                    r2: shape.radius() * shape.radius(),
                    object,
                }),
                Shape::Plane(shape) => planes.push(LeanPlane {
                    shape,
                    d: shape.normal().dot(shape.point()),
                    object,
                }),
                // The ceiling is measured on the sphere-and-plane chapters only.
                Shape::Triangle(_) => panic!("the ceiling bench has no triangle kernel"),
            }
        }
        Lean {
            scene,
            spheres,
            planes,
            settings,
        }
    }

    fn sphere_t(&self, s: &LeanSphere, ray: &Ray, range: TRange) -> f32 {
        if crate_shapes(STEP) {
            let t = s.shape.hit_t(ray, range, SphereFormula::Stable);
            t.unwrap_or(f32::INFINITY)
        } else {
            lean_sphere(s, ray, range)
        }
    }

    fn plane_t(&self, p: &LeanPlane, ray: &Ray, range: TRange) -> f32 {
        if crate_shapes(STEP) {
            p.shape.hit_t(ray, range).unwrap_or(f32::INFINITY)
        } else {
            lean_plane(p, ray, range)
        }
    }

    fn closest(&self, ray: &Ray, range: TRange) -> Option<Hit> {
        let (mut range, mut best) = (range, None);
        for p in &self.planes {
            let t = self.plane_t(p, ray, range);
            if t < range.max() {
                (range, best) = (range.until(t), Some((p.object, t)));
            }
        }
        for s in &self.spheres {
            let t = self.sphere_t(s, ray, range);
            if t < range.max() {
                (range, best) = (range.until(t), Some((s.object, t)));
            }
        }
        let (object, t) = best?;
        Some(self.hit_record(ray, object, t))
    }

    fn blocked(&self, ray: &Ray, range: TRange) -> bool {
        self.planes
            .iter()
            .any(|p| self.plane_t(p, ray, range) < f32::INFINITY)
            || self
                .spheres
                .iter()
                .any(|s| self.sphere_t(s, ray, range) < f32::INFINITY)
    }

    /// The unit vector from `hit` to the light (for shading), and the shadow ray there.
    fn towards(&self, hit: &Hit, light: Vec3) -> (Vec3, (Ray, TRange)) {
        if origins(STEP) == Origins::ErrorBound {
            let l = (light - hit.point).normalize();
            (l, spawn_ray_to(hit, light, OffsetPolicy::ErrorBound))
        } else if origins(STEP) == Origins::Ulps {
            let l = (light - hit.point).normalize();
            (l, ray_to(ulps_origin(hit, l), light, 0.0))
        } else {
            // A fixed t_min: the ray starts at the hit point, so it runs along l itself.
            let (ray, range) = ray_to(hit.point, light, FIXED_T_MIN);
            (ray.dir(), (ray, range))
        }
    }

    /// The reflected or refracted ray leaving `hit` along `dir`.
    fn leave(&self, hit: &Hit, dir: Vec3) -> (Ray, TRange) {
        if origins(STEP) == Origins::ErrorBound {
            spawn_ray(hit, dir, OffsetPolicy::ErrorBound)
        } else if origins(STEP) == Origins::Ulps {
            (Ray::from_unit(ulps_origin(hit, dir), dir), TRange::FORWARD)
        } else {
            let ray = Ray::from_unit(hit.point, dir);
            (ray, TRange::FORWARD.after(FIXED_T_MIN))
        }
    }

    /// The hit record of step `STEP`: `o + t·d` and no error bound, or the crate's.
    fn hit_record(&self, ray: &Ray, object: usize, t: f32) -> Hit {
        if crate_hit_record(STEP) {
            return self.scene.hit_on(ray, object, t);
        }
        let point = ray.at(t);
        let normal = match self.scene.objects()[object].shape() {
            Shape::Sphere(s) => (point - s.center()) / s.radius(),
            Shape::Plane(p) => p.normal(),
            Shape::Triangle(t) => t.normal(),
        };
        Hit {
            t,
            point,
            normal,
            geometric: normal,
            error: Vec3::ZERO,
            front_face: ray.dir().dot(normal) < 0.0,
            object,
        }
    }

    /// The crate's `trace` and `direct_illumination` (same terms, same rays), on the lean
    /// pieces. Counts every ray it traces into `rays`.
    fn trace(&self, ray: &Ray, range: TRange, depth: u32, rays: &mut u64) -> Vec3 {
        *rays += 1;
        let scene = self.scene;
        let Some(hit) = self.closest(ray, range) else {
            return scene.sky.color(ray.dir());
        };
        let m = &scene.objects()[hit.object].material;
        let n = hit.facing_normal();
        let albedo = m.color_at(hit.point);
        let mut color = m.ambient * albedo * scene.ambient;
        for light in &scene.lights {
            let (l, (shadow, shadow_range)) = self.towards(&hit, light.position());
            if !(n.dot(l) > 0.0) {
                continue;
            }
            *rays += 1;
            if !self.blocked(&shadow, shadow_range) {
                color += lit(m, albedo, (n, l, -ray.dir()), light.color());
            }
        }
        for (k, dir) in children(m, ray, &hit, &self.settings) {
            let Some(dir) = dir else { continue };
            if k == Vec3::ZERO || depth >= self.settings.max_depth {
                continue;
            }
            let (r, r_range) = self.leave(&hit, dir);
            color += k * self.trace(&r, r_range, depth + 1, rays);
        }
        color
    }
}

/// What an unblocked light adds at a hit: the crate's Phong terms, for the unit vectors
/// `n` (facing the viewer), `l` (to the light) and `view`.
fn lit(m: &Material, albedo: Vec3, (n, l, view): (Vec3, Vec3, Vec3), light: Vec3) -> Vec3 {
    let (diffuse, specular, _) = phong(m, albedo, (n, l, view), n.dot(l), light);
    diffuse + specular
}

/// The weights and directions of the reflected and the refracted ray: the crate's split
/// (Snell, total internal reflection, Fresnel) and mirror direction, as `trace` uses them.
fn children(
    m: &Material,
    ray: &Ray,
    hit: &Hit,
    settings: &TraceSettings,
) -> [(Vec3, Option<Vec3>); 2] {
    let split = m.split(hit, ray.dir(), settings.fresnel, None);
    [
        (split.k_r, Some(reflect(-ray.dir(), hit.facing_normal()))),
        (split.k_t, split.refracted),
    ]
}

// ---------------------------------------------------------------------------------------
// Packets: four rays at a time, one per SIMD lane (glam's `Vec4`: SSE2 on x86-64). The
// primary rays of 2×2 pixels go together, and so do their shadow rays to one light, their
// reflected rays and their refracted rays. Tests run on all four lanes at once; shading,
// hit records and new rays are worked out lane by lane, with the scalar code above.

/// Four rays and the ranges their hits count in. A lane with nothing to trace is not
/// `active`, and gets an empty range (`t_max = −∞`), so that no test can count a hit in it.
#[derive(Clone, Copy)]
struct Rays4 {
    rays: [Ray; 4],
    active: [bool; 4],
    ox: Vec4,
    oy: Vec4,
    oz: Vec4,
    dx: Vec4,
    dy: Vec4,
    dz: Vec4,
    t_min: Vec4,
    t_max: Vec4,
}

impl Rays4 {
    /// Four empty lanes; [`Rays4::set`] fills them.
    fn empty() -> Rays4 {
        Rays4 {
            rays: [Ray::from_unit(Vec3::ZERO, Vec3::Z); 4],
            ox: Vec4::ZERO,
            oy: Vec4::ZERO,
            oz: Vec4::ZERO,
            dx: Vec4::ZERO,
            dy: Vec4::ZERO,
            dz: Vec4::ZERO,
            t_min: Vec4::ZERO,
            t_max: Vec4::NEG_INFINITY,
            active: [false; 4],
        }
    }

    fn set(&mut self, i: usize, (ray, range): (Ray, TRange)) {
        (self.rays[i], self.active[i]) = (ray, true);
        let lanes = [
            (&mut self.ox, ray.origin().x),
            (&mut self.oy, ray.origin().y),
            (&mut self.oz, ray.origin().z),
            (&mut self.dx, ray.dir().x),
            (&mut self.dy, ray.dir().y),
            (&mut self.dz, ray.dir().z),
            (&mut self.t_min, range.min()),
            (&mut self.t_max, range.max()),
        ];
        for (v, x) in lanes {
            v.as_mut()[i] = x;
        }
    }

    /// Lanes whose hit at `t` counts: inside `(t_min, t_max)`.
    fn in_range(&self, t: Vec4, t_max: Vec4) -> BVec4A {
        t.cmpgt(self.t_min) & t.cmplt(t_max)
    }
}

fn plane4(p: &LeanPlane, r: &Rays4, t_max: Vec4) -> (BVec4A, Vec4) {
    let n = p.shape.normal();
    let n_dot_o = r.ox * n.x + r.oy * n.y + r.oz * n.z;
    let t = (Vec4::splat(p.d) - n_dot_o) / (r.dx * n.x + r.dy * n.y + r.dz * n.z);
    (r.in_range(t, t_max), t)
}

/// The lean sphere test on four lanes: the first root in range, where there is one.
fn sphere4(s: &LeanSphere, r: &Rays4, t_max: Vec4) -> (BVec4A, Vec4) {
    let c = s.shape.center();
    let (fx, fy, fz) = (r.ox - c.x, r.oy - c.y, r.oz - c.z);
    let b = fx * r.dx + fy * r.dy + fz * r.dz;
    let (lx, ly, lz) = (fx - b * r.dx, fy - b * r.dy, fz - b * r.dz);
    let discriminant = Vec4::splat(s.r2) - (lx * lx + ly * ly + lz * lz);
    let meets = discriminant.cmpge(Vec4::ZERO);
    if !meets.any() {
        return (meets, Vec4::INFINITY);
    }
    let q = -(b + discriminant.max(Vec4::ZERO).sqrt().copysign(b));
    let other = (fx * fx + fy * fy + fz * fz - s.r2) / q;
    let (t0, t1) = (other.min(q), other.max(q));
    let (in0, in1) = (r.in_range(t0, t_max), r.in_range(t1, t_max));
    (meets & (in0 | in1), Vec4::select(in0, t0, t1))
}

impl<const STEP: u8> Lean<'_, STEP> {
    /// The closest hit in each lane: its `t` and object.
    fn closest4(&self, r: &Rays4) -> [Option<(usize, f32)>; 4] {
        let (mut t_max, mut object) = (r.t_max, Vec4::splat(-1.0));
        for p in &self.planes {
            let (hit, t) = plane4(p, r, t_max);
            t_max = Vec4::select(hit, t, t_max);
            object = Vec4::select(hit, Vec4::splat(p.object as f32), object);
        }
        for s in &self.spheres {
            let (hit, t) = sphere4(s, r, t_max);
            t_max = Vec4::select(hit, t, t_max);
            object = Vec4::select(hit, Vec4::splat(s.object as f32), object);
        }
        let (t, object) = (t_max.to_array(), object.to_array());
        [0, 1, 2, 3].map(|i| (object[i] >= 0.0).then(|| (object[i] as usize, t[i])))
    }

    /// Which lanes' shadow rays something blocks.
    fn blocked4(&self, r: &Rays4) -> BVec4A {
        let mut done = !BVec4A::from_array(r.active);
        for p in &self.planes {
            done |= plane4(p, r, r.t_max).0;
            if done.all() {
                return done;
            }
        }
        for s in &self.spheres {
            done |= sphere4(s, r, r.t_max).0;
            if done.all() {
                return done;
            }
        }
        done
    }

    /// `trace` for four rays at once: the same rays, the same shading.
    fn trace4(&self, r: &Rays4, depth: u32, rays: &mut u64) -> [Vec3; 4] {
        let scene = self.scene;
        *rays += r.active.iter().filter(|&&a| a).count() as u64;
        let closest = self.closest4(r);
        let mut hits = [None; 4];
        let sky = |i: usize| scene.sky.color(r.rays[i].dir());
        let (mut color, mut albedo) = ([sky(0), sky(1), sky(2), sky(3)], [Vec3::ZERO; 4]);
        for i in 0..4 {
            let Some((object, t)) = closest[i] else {
                continue;
            };
            let hit = self.hit_record(&r.rays[i], object, t);
            let m = &scene.objects()[object].material;
            albedo[i] = m.color_at(hit.point);
            color[i] = m.ambient * albedo[i] * scene.ambient;
            hits[i] = Some(hit);
        }
        for light in &scene.lights {
            let (mut shadow, mut to_light) = (Rays4::empty(), [Vec3::ZERO; 4]);
            for i in 0..4 {
                let Some(hit) = &hits[i] else { continue };
                let (l, ray) = self.towards(hit, light.position());
                if hit.facing_normal().dot(l) > 0.0 {
                    (to_light[i], *rays) = (l, *rays + 1);
                    shadow.set(i, ray);
                }
            }
            let blocked = self.blocked4(&shadow);
            for i in 0..4 {
                if let (Some(hit), true, false) = (&hits[i], shadow.active[i], blocked.test(i)) {
                    let m = &scene.objects()[hit.object].material;
                    let (n, view) = (hit.facing_normal(), -r.rays[i].dir());
                    color[i] += lit(m, albedo[i], (n, to_light[i], view), light.color());
                }
            }
        }
        if depth >= self.settings.max_depth {
            return color;
        }
        let mut split = [[(Vec3::ZERO, None); 2]; 4];
        for i in 0..4 {
            if let Some(hit) = &hits[i] {
                let m = &scene.objects()[hit.object].material;
                split[i] = children(m, &r.rays[i], hit, &self.settings);
            }
        }
        if STEP == 9 {
            // The recursion per ray, as the course's `trace` does it.
            for i in 0..4 {
                let Some(hit) = &hits[i] else { continue };
                for (k, dir) in split[i] {
                    let Some(dir) = dir else { continue };
                    if k != Vec3::ZERO {
                        let (child, range) = self.leave(hit, dir);
                        color[i] += k * self.trace(&child, range, depth + 1, rays);
                    }
                }
            }
            return color;
        }
        for child in [0, 1] {
            let mut spawned = Rays4::empty();
            for i in 0..4 {
                if let (Some(hit), (k, Some(dir))) = (&hits[i], split[i][child]) {
                    if k != Vec3::ZERO {
                        spawned.set(i, self.leave(hit, dir));
                    }
                }
            }
            if !spawned.active.contains(&true) {
                continue;
            }
            let seen = self.trace4(&spawned, depth + 1, rays);
            for i in 0..4 {
                if spawned.active[i] {
                    color[i] += split[i][child].0 * seen[i];
                }
            }
        }
        color
    }
}

/// One render of `scene` at step `STEP`, in packets of 2×2 pixels when `packets`: the
/// image, the rays traced, and the seconds it took.
fn render_step<const STEP: u8>(
    scene: &Scene,
    settings: TraceSettings,
    size: (u32, u32),
    packets: bool,
) -> (Rgb8, u64, f64) {
    let camera = Camera::new(&scene.camera, size.0, size.1).expect("a valid camera");
    let lean = Lean::<STEP>::new(scene, settings);
    let start = Instant::now();
    let (pixels, rays) = if packets {
        in_packets(&lean, &camera, size)
    } else if STEP == 4 {
        let mut tracer = Tracer::new(scene, settings);
        let pixels = pixel_by_pixel(&camera, size, |ray| tracer.trace_primary(ray));
        (pixels, tracer.log.counts.total())
    } else {
        let mut rays = 0;
        let trace = |ray: &Ray| lean.trace(ray, TRange::FORWARD, 0, &mut rays);
        (pixel_by_pixel(&camera, size, trace), rays)
    };
    let seconds = start.elapsed().as_secs_f64();
    (to_srgb8(size.0, size.1, &pixels), rays, seconds)
}

/// Every pixel's primary ray through `trace`, row by row.
fn pixel_by_pixel(
    camera: &Camera,
    size: (u32, u32),
    mut trace: impl FnMut(&Ray) -> Vec3,
) -> Vec<Vec3> {
    let mut pixels = Vec::with_capacity((size.0 * size.1) as usize);
    for y in 0..size.1 {
        for x in 0..size.0 {
            pixels.push(trace(&camera.primary_ray(x, y, 0)));
        }
    }
    pixels
}

/// Every pixel through `lean`'s packet tracer, 2×2 pixels at a time: the pixels and the
/// rays traced.
fn in_packets<const STEP: u8>(
    lean: &Lean<STEP>,
    camera: &Camera,
    size: (u32, u32),
) -> (Vec<Vec3>, u64) {
    let mut pixels = vec![Vec3::ZERO; (size.0 * size.1) as usize];
    let mut rays = 0;
    for y in (0..size.1).step_by(2) {
        for x in (0..size.0).step_by(2) {
            let block = [(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)];
            let inside = |(i, j): (u32, u32)| i < size.0 && j < size.1;
            let mut primary = Rays4::empty();
            for (k, &(i, j)) in block.iter().enumerate() {
                if inside((i, j)) {
                    primary.set(k, (camera.primary_ray(i, j, 0), TRange::FORWARD));
                }
            }
            let seen = lean.trace4(&primary, 0, &mut rays);
            for (k, &(i, j)) in block.iter().enumerate() {
                if inside((i, j)) {
                    pixels[(j * size.0 + i) as usize] = seen[k];
                }
            }
        }
    }
    (pixels, rays)
}

fn render(
    scene: &Scene,
    settings: TraceSettings,
    step: usize,
    size: (u32, u32),
) -> (Rgb8, u64, f64) {
    match step {
        0 => render_step::<0>(scene, settings, size, false),
        1 => render_step::<1>(scene, settings, size, false),
        2 => render_step::<2>(scene, settings, size, false),
        3 => render_step::<3>(scene, settings, size, false),
        4 => render_step::<4>(scene, settings, size, false),
        5 => render_step::<0>(scene, settings, size, true),
        6 => render_step::<3>(scene, settings, size, true),
        7 => render_step::<7>(scene, settings, size, false),
        8 => render_step::<8>(scene, settings, size, false),
        _ => render_step::<9>(scene, settings, size, true),
    }
}

/// RMSE, largest difference, and how many pixels differ at all (8-bit sRGB).
fn error(image: &Rgb8, reference: &Rgb8) -> String {
    let differing = (image.bytes.chunks(3))
        .zip(reference.bytes.chunks(3))
        .filter(|(a, b)| a != b)
        .count();
    match image_error(image, reference) {
        Some(_) if differing == 0 => "identical | 0 | 0".into(),
        Some(e) => format!("{:.3} | {} | {differing}", e.rmse, e.max),
        None => "— | — | —".into(),
    }
}

fn save(path: &std::path::Path, image: &Rgb8) {
    let (w, h, bytes) = (image.width, image.height, &image.bytes);
    write_png_atomic(path, w, h, PngColor::Rgb8, bytes).expect("write the step's image");
}

fn main() {
    let runs: usize = std::env::var("WHITTED_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7)
        .max(1);
    let size = match std::env::var("WHITTED_BENCH_SIZE") {
        Ok(s) => s
            .split_once('x')
            .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
            .expect("WHITTED_BENCH_SIZE is WIDTHxHEIGHT, e.g. 1024x768"),
        Err(_) => (1024, 768),
    };
    // WHITTED_BENCH_IMAGES=folder: write each step's image there, to look at what it changes.
    let images = std::env::var_os("WHITTED_BENCH_IMAGES").map(std::path::PathBuf::from);
    let depth = |max_depth| TraceSettings {
        max_depth,
        ..TraceSettings::DEFAULT
    };
    // The chapters' scenes and depths (chapters/ch05_reflection.rs, ch06_refraction.rs).
    let chapters = [
        ("ch05 mirrors", scenes::mirrors(), depth(3)),
        ("ch06 glass", scenes::glass(), depth(6)),
    ];
    println!(
        "{}×{}, one thread, {runs} interleaved runs of each step.\n",
        size.0, size.1
    );
    println!(
        "| scene | step | ms (median / min) | M rays/s (min) | rays | RMSE vs step 4 | max | pixels differing |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|");
    let mut mismatches = Vec::new();
    for (name, scene, settings) in &chapters {
        let mut seconds = vec![Vec::new(); STEPS.len()];
        let mut last = Vec::new();
        for _ in 0..runs {
            last.clear();
            for (i, seconds) in seconds.iter_mut().enumerate() {
                let (image, rays, s) = render(scene, *settings, i, size);
                seconds.push(s);
                last.push((image, rays));
            }
        }
        let crate_image = &last[CRATE].0;
        must_match(&mut mismatches, name, &last[MATCHES_CRATE].0, crate_image);
        for (i, what) in STEPS.iter().enumerate() {
            let min = seconds[i].iter().copied().fold(f64::INFINITY, f64::min);
            let (image, rays) = &last[i];
            if let Some(dir) = &images {
                let file = format!("{}_step{i}.png", name.replace(' ', "_"));
                save(&dir.join(file), image);
            }
            println!(
                "| {name} | {i}. {what} | {:.1} / {:.1} | {:.2} | {rays} | {} |",
                median(&mut seconds[i].clone()) * 1e3,
                min * 1e3,
                *rays as f64 / min / 1e6,
                error(image, crate_image),
            );
        }
    }

    // The hard case: the same picture with bigger numbers, where the hit points' errors
    // outgrow the fixed t_min. Compared with the crate at the same scale, as the report's
    // offset table does (rounding at this scale moves a few checker edges by itself).
    println!("\nThe same scenes ×1000 and moved (10⁴, 0, −10⁴) away, against step 4 there:\n");
    println!("| scene | step | RMSE vs step 4 | max | pixels differing |");
    println!("|---|---|---:|---:|---:|");
    for (name, scene, settings) in &chapters {
        let far = scene
            .clone()
            .scaled_and_moved(1000.0, Vec3::new(1e4, 0.0, -1e4));
        let (crate_image, _, _) = render(&far, *settings, CRATE, size);
        for (i, what) in STEPS.iter().enumerate().filter(|&(i, _)| i != CRATE) {
            let (image, _, _) = render(&far, *settings, i, size);
            if i == MATCHES_CRATE {
                must_match(
                    &mut mismatches,
                    &format!("{name} ×1000"),
                    &image,
                    &crate_image,
                );
            }
            if let Some(dir) = &images {
                let file = format!("{}_x1000_step{i}.png", name.replace(' ', "_"));
                save(&dir.join(file), &image);
            }
            println!(
                "| {name} ×1000 | {i}. {what} | {} |",
                error(&image, &crate_image)
            );
        }
    }
    if !mismatches.is_empty() {
        eprintln!(
            "ceiling: step {MATCHES_CRATE} must give the crate's image byte for byte, and does not on: {}. \
             The bench's pieces have drifted from the crate's `trace` (see `children` and `lit`).",
            mismatches.join(", ")
        );
        std::process::exit(1);
    }
}

/// Notes `scene` in `mismatches` when `image` is not `crate_image` byte for byte.
fn must_match(mismatches: &mut Vec<String>, scene: &str, image: &Rgb8, crate_image: &Rgb8) {
    if image.bytes != crate_image.bytes {
        mismatches.push(scene.to_string());
    }
}
