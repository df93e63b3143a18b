//! The kernels one at a time: ray–sphere (stable and textbook), ray–plane, the shadow
//! any-hit query, reflect, refract, Fresnel (exact and Schlick). Each is run over 4096
//! fixed inputs (seeded), in batches; the median batch gives nanoseconds per call.
//!
//!     cargo bench --bench kernels

use std::hint::black_box;
use std::time::Instant;

use whitted::Vec3;
use whitted::intersection::{Plane, Sphere, SphereFormula};
use whitted::ray::{Ray, TRange};
use whitted::refraction::{fresnel_exact, refract, schlick};
use whitted::scenes;
use whitted::shading::reflect;

/// SplitMix64, for fixed inputs.
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }
    fn dir(&mut self) -> Vec3 {
        Vec3::new(self.unit() - 0.5, self.unit() - 0.5, self.unit() - 0.5).normalize_or(Vec3::Z)
    }
}

/// Median nanoseconds per call of `f` over `n` inputs, 21 batches.
fn time<F: FnMut(usize)>(n: usize, mut f: F) -> f64 {
    let mut batches: Vec<f64> = (0..21)
        .map(|_| {
            let start = Instant::now();
            for i in 0..n {
                f(i);
            }
            start.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    batches[batches.len() / 2]
}

fn main() {
    const N: usize = 4096;
    let mut rng = Rng(1);
    let rays: Vec<Ray> = (0..N)
        .map(|_| {
            Ray::new(
                Vec3::new(0.0, 1.0, 6.0),
                Vec3::new(0.0, 1.0, 0.0) + 2.5 * rng.dir() - Vec3::new(0.0, 1.0, 6.0),
            )
            .unwrap()
        })
        .collect();
    let sphere = Sphere::new(Vec3::new(0.0, 1.0, 0.0), 1.0).unwrap();
    let plane = Plane::new(Vec3::ZERO, Vec3::Y).unwrap();
    let scene = scenes::lit_spheres();
    let normals: Vec<Vec3> = (0..N).map(|_| rng.dir()).collect();
    let dirs: Vec<Vec3> = (0..N)
        .map(|i| {
            let d = rng.dir();
            if d.dot(normals[i]) > 0.0 { -d } else { d }
        })
        .collect();
    let cosines: Vec<f32> = (0..N).map(|_| rng.unit()).collect();
    let range = TRange::FORWARD;
    let rows: Vec<(&str, f64)> = vec![
        (
            "ray–sphere, stable",
            time(N, |i| {
                black_box(sphere.hit_t(black_box(&rays[i]), range, SphereFormula::Stable));
            }),
        ),
        (
            "ray–sphere, textbook",
            time(N, |i| {
                black_box(sphere.hit_t(black_box(&rays[i]), range, SphereFormula::Textbook));
            }),
        ),
        (
            "ray–plane",
            time(N, |i| {
                black_box(plane.hit_t(black_box(&rays[i]), range));
            }),
        ),
        (
            "any hit, chapter 4's scene (4 objects)",
            time(N, |i| {
                black_box(scene.any_hit(black_box(&rays[i]), range));
            }),
        ),
        (
            "reflect",
            time(N, |i| {
                black_box(reflect(black_box(dirs[i]), normals[i]));
            }),
        ),
        (
            "refract, η = 1/1.5",
            time(N, |i| {
                black_box(refract(black_box(dirs[i]), normals[i], 1.0 / 1.5));
            }),
        ),
        (
            "Fresnel, exact",
            time(N, |i| {
                black_box(fresnel_exact(black_box(cosines[i]), 1.0 / 1.5));
            }),
        ),
        (
            "Fresnel, Schlick",
            time(N, |i| {
                black_box(schlick(black_box(cosines[i]), 1.0 / 1.5));
            }),
        ),
    ];
    println!("| kernel | ns per call | M calls/s |");
    println!("|---|---:|---:|");
    for (name, ns) in rows {
        println!("| {name} | {ns:.2} | {:.0} |", 1e3 / ns);
    }
}
