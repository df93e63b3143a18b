//! Chapter 8's BVH against obvhs's, on the same triangles and rays, one thread: build time,
//! closest-hit rays per second, and whether both find the same hits.
//!
//! The scene: a heightfield of 2·256² = 131 072 triangles under the chapter's mesh camera,
//! one ray per pixel at 640×480 (307 200 primary rays). Each tree is traversed with the
//! workbook's own watertight triangle test, so the comparison is of the trees and their
//! traversal only. Every measurement is taken once per round for 7 rounds, interleaved, and
//! the medians reported.

use std::time::{Duration, Instant};

use glam::{Vec3, Vec3A};
use obvhs::BvhBuildParams;
use obvhs::bvh2::builder::build_bvh2_from_tris;
use obvhs::cwbvh::builder::build_cwbvh_from_tris;
use obvhs::ray::{Ray as ObvhsRay, RayHit};
use whitted::bvh::{Bvh, BvhKind};
use whitted::camera::Camera;
use whitted::intersection::{Shape, SphereFormula, Triangle};
use whitted::mesh::Mesh;
use whitted::ray::TRange;

const ROUNDS: usize = 7;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Each ray's closest hit through one of obvhs's trees (`traverse`, which reports a hit of
/// primitive `id` by calling the test it is given), with the workbook's own ray and
/// triangle test in obvhs's current range: `(triangle, t's bits)`.
fn through_obvhs(
    rays: &[whitted::ray::Ray],
    tris: &[Triangle],
    indices: &[u32],
    traverse: impl Fn(ObvhsRay, &mut RayHit, &mut dyn FnMut(&ObvhsRay, usize) -> f32) -> bool,
) -> Vec<Option<(usize, u32)>> {
    rays.iter()
        .map(|r| {
            let ray = ObvhsRay::new_inf(r.origin().into(), r.dir().into());
            let mut hit = RayHit::none();
            let mut test = |ray: &ObvhsRay, id: usize| {
                let tri = &tris[indices[id] as usize];
                let range = TRange::FORWARD.after(ray.tmin).until(ray.tmax);
                tri.hit(r, range).map_or(f32::INFINITY, |h| h.t)
            };
            traverse(ray, &mut hit, &mut test).then(|| {
                let i = indices[hit.primitive_id as usize] as usize;
                (i, hit.t.to_bits())
            })
        })
        .collect()
}

fn main() {
    let mesh = Mesh::heightfield(256, |x, z| 0.15 * (9.0 * x).sin() * (7.0 * z).cos())
        .transformed(2.0, Vec3::new(0.0, 0.5, 0.0));
    let shapes: Vec<Shape> = (0..mesh.triangles().len())
        .filter_map(|i| {
            let [a, b, c] = mesh.corners(i);
            Shape::triangle(a, b, c).ok()
        })
        .collect();
    let tris: Vec<Triangle> = shapes
        .iter()
        .map(|s| match s {
            Shape::Triangle(t) => *t,
            _ => unreachable!("only triangles were made"),
        })
        .collect();
    let obvhs_tris: Vec<obvhs::triangle::Triangle> = tris
        .iter()
        .map(|t| {
            let [a, b, c] = t.corners().map(Vec3A::from);
            obvhs::triangle::Triangle {
                v0: a,
                v1: b,
                v2: c,
            }
        })
        .collect();
    let scene = whitted::scenes::glass_mesh();
    let camera = Camera::new(&scene.camera, 640, 480).expect("the chapter's camera");
    let rays: Vec<_> = (0..480)
        .flat_map(|y| (0..640).map(move |x| (x, y)))
        .map(|(x, y)| camera.primary_ray(x, y, 0))
        .collect();

    let (mut times, mut builds) = (vec![Vec::new(); 4], vec![Vec::new(); 4]);
    let mut hits = [0usize; 4];
    let mut disagree = [0usize; 4];
    for _ in 0..ROUNDS {
        let mut answers: Vec<Vec<Option<(usize, u32)>>> = Vec::new();
        for (k, kind) in [BvhKind::Sah, BvhKind::Midpoint].into_iter().enumerate() {
            let bvh = Bvh::build(kind, &shapes);
            builds[k].push(bvh.build_seconds);
            let start = Instant::now();
            let found: Vec<_> = rays
                .iter()
                .map(|r| {
                    bvh.closest(&shapes, r, TRange::FORWARD, SphereFormula::Stable)
                        .map(|(i, t)| (i, t.to_bits()))
                })
                .collect();
            times[k].push(start.elapsed().as_secs_f64());
            hits[k] = found.iter().flatten().count();
            answers.push(found);
        }
        let start = Instant::now();
        let bvh2 = build_bvh2_from_tris(
            &obvhs_tris,
            BvhBuildParams::medium_build(),
            &mut Duration::default(),
        );
        builds[2].push(start.elapsed().as_secs_f64());
        let start = Instant::now();
        let found = through_obvhs(&rays, &tris, &bvh2.primitive_indices, |ray, hit, test| {
            bvh2.ray_traverse(ray, hit, test)
        });
        times[2].push(start.elapsed().as_secs_f64());
        hits[2] = found.iter().flatten().count();
        answers.push(found);
        let start = Instant::now();
        let cw = build_cwbvh_from_tris(
            &obvhs_tris,
            BvhBuildParams::medium_build(),
            &mut Duration::default(),
        );
        builds[3].push(start.elapsed().as_secs_f64());
        let start = Instant::now();
        let found = through_obvhs(&rays, &tris, &cw.primitive_indices, |ray, hit, test| {
            cw.ray_traverse(ray, hit, test)
        });
        times[3].push(start.elapsed().as_secs_f64());
        hits[3] = found.iter().flatten().count();
        answers.push(found);
        for k in 1..4 {
            disagree[k] = (answers[k].iter().zip(&answers[0]))
                .filter(|(a, b)| a.map(|h| h.1) != b.map(|h| h.1))
                .count();
        }
    }
    println!(
        "{} triangles, {} rays at 640×480, one thread, medians of {ROUNDS} interleaved rounds\n",
        tris.len(),
        rays.len()
    );
    println!(
        "| tree | build (ms) | closest hits (M rays/s) | against whitted sah | rays that hit | hit t differs |"
    );
    println!("|---|---:|---:|---:|---:|---:|");
    let names = [
        "whitted sah",
        "whitted midpoint",
        "obvhs bvh2 (medium_build)",
        "obvhs cwbvh (medium_build)",
    ];
    let rate = |k: usize| rays.len() as f64 / median(times[k].clone()) / 1e6;
    for k in 0..4 {
        println!(
            "| {} | {:.1} | {:.2} | {:.2}× | {} | {} |",
            names[k],
            median(builds[k].clone()) * 1e3,
            rate(k),
            rate(k) / rate(0),
            hits[k],
            disagree[k]
        );
    }
}
