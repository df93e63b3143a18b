//! Chapter 8: the tree must change how fast the answer comes, never the answer.
//!
//! The oracle for the tree is the list itself: the same scene searched object by object
//! (chapters 1–7's loop) must give the same object and the same `t`, bit for bit. The
//! oracle for watertightness is geometry: a ray aimed at a point of a closed mesh's shared
//! edge or corner passes through the surface there, so some triangle must report it.

mod common;

use common::{Rng, run_into, scratch_dir};
use glam::Vec3;
use whitted::bvh::BvhKind;
use whitted::intersection::triangle::moller_trumbore;
use whitted::intersection::{Aabb, Shape, Triangle};
use whitted::mesh::Mesh;
use whitted::ray::{Ray, TRange};
use whitted::scene::Scene;
use whitted::scenes;

const EXE: &str = env!("CARGO_BIN_EXE_ch08_acceleration");

fn ray(o: Vec3, d: Vec3) -> Ray {
    Ray::new(o, d).expect("a finite ray with a direction")
}

fn random_point(rng: &mut Rng, lo: Vec3, hi: Vec3) -> Vec3 {
    let f = |a: f32, b: f32, rng: &mut Rng| a + (b - a) * rng.unit() as f32;
    Vec3::new(f(lo.x, hi.x, rng), f(lo.y, hi.y, rng), f(lo.z, hi.z, rng))
}

/// `count` random rays through the scene's region, with each tree's answers compared with
/// the list's (found once), for closest hits and for shadow rays (any hit up to a random
/// distance).
fn trees_equal_list(list: &Scene, count: usize, seed: u64) {
    let trees = [BvhKind::Sah, BvhKind::Midpoint].map(|k| (k, list.clone().with_bvh(k)));
    for (kind, tree) in &trees {
        assert!(
            tree.tree().is_some_and(|b| b.node_count() > 1),
            "the {} test scene must be large enough to get a tree",
            kind.name()
        );
    }
    let (lo, hi) = (Vec3::new(-12.0, -1.0, -14.0), Vec3::new(12.0, 4.0, 10.0));
    let mut rng = Rng(seed);
    for n in 0..count {
        let o = random_point(&mut rng, lo, hi);
        let d = random_point(&mut rng, lo, hi) - o;
        let Ok(r) = Ray::new(o, d) else {
            continue;
        };
        let closest = list
            .closest_hit(&r, TRange::FORWARD)
            .map(|h| (h.object, h.t.to_bits()));
        let range = TRange::FORWARD.after(1e-4).until(30.0 * rng.unit() as f32);
        let blocked = list.any_hit(&r, range).is_some();
        // Compared bit for bit, printed as numbers.
        let show = |a: Option<(usize, u32)>| {
            a.map_or("nothing".to_string(), |(o, t)| {
                format!("object {o} at t = {}", f32::from_bits(t))
            })
        };
        for (kind, tree) in &trees {
            let got = tree
                .closest_hit(&r, TRange::FORWARD)
                .map(|h| (h.object, h.t.to_bits()));
            assert!(
                got == closest,
                "ray {n} ({o} → {d}): the {} tree finds {}, the list {}; the tree must find \
                 exactly what testing every object finds",
                kind.name(),
                show(got),
                show(closest)
            );
            assert_eq!(
                blocked,
                tree.any_hit(&r, range).is_some(),
                "shadow ray {n}: the {} tree and the list disagree on whether it is blocked",
                kind.name()
            );
        }
    }
}

// Random rays, each through both trees (SAH and midpoint) and the list: 100 000 among
// spheres of many sizes (300, and 40 for a small tree), and 20 000 among meshes. The meshes'
// list is 897 objects long, so each of its rays costs three times a ray among 300 spheres;
// a fifth as many rays keep the test under a second. (Rays exactly along the meshes' shared
// edges, where the tie rule decides, are the next test's.) One test per scene, so that they
// run side by side.

#[test]
fn the_tree_finds_the_same_object_and_t_as_testing_every_object() {
    trees_equal_list(&scenes::spheres(300), 100_000, 7);
}

#[test]
fn a_small_tree_finds_the_same_object_and_t_as_testing_every_object() {
    trees_equal_list(&scenes::spheres(40), 100_000, 9);
}

#[test]
fn the_tree_over_meshes_finds_the_same_triangle_and_t_as_testing_every_object() {
    // A glass icosphere of 320 smooth triangles and a torus of 576, on a floor.
    let meshes = Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::new(0.0, 2.0, 6.0), Vec3::ZERO, 45.0),
        Vec3::ONE,
    )
    .with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        whitted::scene::Material::matte(Vec3::ONE),
    );
    let ball = Mesh::icosphere(2).with_smooth_normals();
    let ball = ball.transformed(1.0, Vec3::new(0.0, 1.0, 0.0));
    let glass = whitted::scene::Material::dielectric(1.5);
    let meshes = meshes.with_mesh("ball", &ball, glass);
    let torus = Mesh::torus(1.0, 0.3, 24, 12).transformed(1.0, Vec3::new(1.5, 0.3, -1.0));
    let meshes = meshes.with_mesh("torus", &torus, glass);
    trees_equal_list(&meshes, 20_000, 8);
}

#[test]
fn rays_along_shared_edges_pick_the_same_triangle_as_the_list() {
    // A ray through a shared corner hits every triangle around it at the same t: the tie
    // goes to the earliest object, as in the list's loop.
    let list = scenes::glass_mesh();
    let tree = list.clone().with_bvh(BvhKind::Sah);
    let mesh = Mesh::icosphere(3).transformed(1.0, Vec3::new(0.0, 1.0, 0.0));
    let eye = Vec3::new(0.3, 2.7, 4.1);
    let mut ties = 0;
    for &p in mesh.positions() {
        let r = ray(eye, p - eye);
        let a = list
            .closest_hit(&r, TRange::FORWARD)
            .map(|h| (h.object, h.t));
        let b = tree
            .closest_hit(&r, TRange::FORWARD)
            .map(|h| (h.object, h.t));
        assert_eq!(
            a, b,
            "ray at corner {p}: the tree finds (object, t) = {b:?}, testing every object \
             {a:?}: the tree must find exactly the list's hit, the nearest, with ties to \
             the earliest object (Bvh::closest visits both children of a node it enters)"
        );
        ties += usize::from(a.is_some());
    }
    assert!(
        ties > 200,
        "most corners should be hit from this eye; {ties} were"
    );
}

#[test]
fn the_slab_test_loses_no_grazing_hit_and_loses_some_without_its_factor() {
    // Rays aimed exactly at points on a box's edges meet the box in one point: entry and
    // exit are equal in exact arithmetic, and rounding may put the entry past the exit.
    // Widened by 1 + 2γ₃ the exit is never before the entry (Ize 2013); without it some
    // rays miss a box they touch.
    let b = Aabb {
        min: Vec3::new(-1.3, 0.2, -2.1),
        max: Vec3::new(0.7, 1.9, 0.4),
    };
    let mut rng = Rng(21);
    let (mut robust_lost, mut naive_lost) = (0, 0);
    let n = 100_000;
    for _ in 0..n {
        // A point on one of the twelve edges: two coordinates at a face, one free.
        let free = (rng.next_u64() % 3) as usize;
        let mut p = Vec3::ZERO;
        for axis in 0..3 {
            p[axis] = if axis == free {
                b.min[axis] + (b.max[axis] - b.min[axis]) * rng.unit() as f32
            } else if rng.next_u64() % 2 == 0 {
                b.min[axis]
            } else {
                b.max[axis]
            };
        }
        let o = p + Vec3::new(5.0, 3.0, 4.0) * (rng.unit_vector().as_vec3() * 2.0);
        let r = ray(o, p - o);
        let inv = r.dir().recip();
        let inside = |q: Vec3| q.cmpge(b.min).all() && q.cmple(b.max).all();
        if inside(o) {
            continue;
        }
        robust_lost += usize::from(b.enter::<true>(&r, inv, 0.0, f32::INFINITY).is_none());
        naive_lost += usize::from(b.enter::<false>(&r, inv, 0.0, f32::INFINITY).is_none());
    }
    assert_eq!(
        robust_lost, 0,
        "the widened slab test must lose no ray that touches the box"
    );
    assert!(
        naive_lost > 0,
        "without the 1 + 2γ₃ factor some edge rays should be lost to rounding; none were \
         (so this test could not tell the factor matters)"
    );
}

/// Rays from outside at points on the shared edges and corners of a closed mesh: how many
/// find no triangle with the watertight test and with Möller–Trumbore. Each ray comes from
/// the side every triangle around its point faces (so it crosses the surface there, and
/// does not just graze a silhouette, where missing is right: an earlier version of this
/// test counted such grazes near a corner as holes).
fn holes(mesh: &Mesh, rays: usize, midpoints: bool) -> (usize, usize) {
    let triangles: Vec<Triangle> = (0..mesh.triangles().len())
        .map(|i| {
            let [a, b, c] = mesh.corners(i);
            Triangle::new(a, b, c).expect("the icosphere has no degenerate triangle")
        })
        .collect();
    // The triangles around each edge and each corner.
    let mut edges = std::collections::BTreeMap::<(u32, u32), Vec<usize>>::new();
    let mut corners = vec![Vec::new(); mesh.positions().len()];
    for (i, t) in mesh.triangles().iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push(i);
            corners[a as usize].push(i);
        }
    }
    // Edges with a triangle on each side (an open mesh's border has one), and the corners
    // on the border, where a ray may rightly pass just outside.
    let border: std::collections::BTreeSet<u32> = (edges.iter())
        .filter(|(_, t)| t.len() == 1)
        .flat_map(|((a, b), _)| [*a, *b])
        .collect();
    let edges: Vec<_> = edges.into_iter().filter(|(_, t)| t.len() == 2).collect();
    let mut rng = Rng(99);
    let (mut watertight, mut textbook, mut traced, mut n) = (0, 0, 0, 0usize);
    while traced < rays {
        n += 1;
        let corner = n % 10 == 0;
        let ((a, b), around) = &edges[n % edges.len()];
        let (pa, pb) = (mesh.positions()[*a as usize], mesh.positions()[*b as usize]);
        // Every tenth ray at a corner, the others at a point along an edge.
        // (Around an edge: the triangles at both its ends, since a point near one end
        // rounds as a point near that corner.)
        let ends: Vec<usize> = [*a, *b]
            .iter()
            .flat_map(|&k| corners[k as usize].iter().copied())
            .chain(around.iter().copied())
            .collect();
        if corner && border.contains(a) {
            continue; // a corner on the border is not a seam
        }
        let (p, around) = if corner {
            (pa, &corners[*a as usize])
        } else {
            let s = if midpoints { 0.5 } else { rng.unit() as f32 };
            (pa + (pb - pa) * s, &ends)
        };
        let toward = rng.unit_vector().as_vec3();
        if around
            .iter()
            .any(|&i| toward.dot(triangles[i].normal()) < 0.05)
        {
            continue; // not in front of every triangle there: draw another
        }
        let o = p + toward * 3.0;
        let r = ray(o, p - o);
        // Only the triangles around the point can hold it: a ray that misses them all has
        // gone through a hole (whatever it meets behind, such as the far side of a closed
        // mesh, which testing every triangle would have counted as no hole).
        let range = TRange::FORWARD;
        let around = around.iter().map(|&i| &triangles[i]);
        watertight += usize::from(!around.clone().any(|t| t.hit(&r, range).is_some()));
        textbook += usize::from(
            !around
                .clone()
                .any(|t| moller_trumbore(t, &r, range).is_some()),
        );
        traced += 1;
    }
    (watertight, textbook)
}

#[test]
fn meshes_have_no_holes_along_their_edges() {
    // 100 000 rays at the shared edges and corners of each mesh, from the side every
    // triangle around the point faces: each ray crosses the surface at the point it is aimed
    // at, so a miss of every triangle is a hole. A closed icosphere (320 triangles) 1000
    // units out, where f32's spacing is 6e-5, at random points along its edges; and a flat
    // 32 × 32 grid (2048 triangles) at the exact midpoints of its edges, which f32 holds
    // exactly, so the ray passes exactly through the seam.
    let far = Mesh::icosphere(2).transformed(1.0, Vec3::splat(1000.0));
    let (sphere_wt, sphere_mt) = holes(&far, 100_000, false);
    let grid = Mesh::heightfield(32, |_, _| 0.0);
    let (grid_wt, grid_mt) = holes(&grid, 100_000, true);
    assert_eq!(
        (sphere_wt, grid_wt),
        (0, 0),
        "the watertight test must close every seam (holes in the icosphere, in the grid)"
    );
    assert!(
        grid_mt > 0,
        "Möller–Trumbore should leak through some exact seams of the grid; it did not"
    );
    let reviewed = format!(
        "rays at each mesh's shared edges and corners: 100000\n\
         icosphere 1000 units out, random points on edges: watertight {sphere_wt}, \
         Möller–Trumbore {sphere_mt}\n\
         flat 32 × 32 grid, exact edge midpoints: watertight {grid_wt}, \
         Möller–Trumbore {grid_mt}\n"
    );
    crate::reviewed_snapshot!("holes_along_edges", reviewed);
}

#[test]
fn the_watertight_test_gives_known_barycentrics_and_t() {
    // Triangle (0,0,0), (2,0,0), (0,2,0) in the plane z = 0; a ray straight down from
    // (0.5, 0.5, 3) hits (0.5, 0.5, 0) at t = 3, where b = (1 − 0.25 − 0.25, 0.25, 0.25).
    let t = Triangle::new(
        Vec3::ZERO,
        Vec3::new(2.0, 0.0, 0.0),
        Vec3::new(0.0, 2.0, 0.0),
    )
    .unwrap();
    let h = t
        .hit(&ray(Vec3::new(0.5, 0.5, 3.0), -Vec3::Z), TRange::FORWARD)
        .expect("the ray passes through the triangle's inside");
    assert!((h.t - 3.0).abs() < 1e-6, "t = {}", h.t);
    // The textbook test it is compared with (holes, below) finds the same t.
    let mt = moller_trumbore(
        &t,
        &ray(Vec3::new(0.5, 0.5, 3.0), -Vec3::Z),
        TRange::FORWARD,
    );
    assert!(
        mt.is_some_and(|mt| (mt - 3.0).abs() < 1e-6),
        "Möller–Trumbore's t = e₂·q / det should be 3 as well: {mt:?}"
    );
    for (got, want) in h.b.iter().zip([0.5, 0.25, 0.25]) {
        assert!(
            (got - want).abs() < 1e-6,
            "barycentrics {:?}, want (0.5, 0.25, 0.25)",
            h.b
        );
    }
    assert!(
        t.hit(&ray(Vec3::new(1.5, 1.5, 3.0), -Vec3::Z), TRange::FORWARD)
            .is_none(),
        "(1.5, 1.5) is outside (x + y > 2)"
    );
    assert_eq!(
        Triangle::new(Vec3::ZERO, Vec3::X, Vec3::X * 2.0),
        Err(whitted::ray::GeometryError::NoArea),
        "corners on a line must be refused"
    );
    // A corner that is not finite is refused as such, whichever corner it is (its normal
    // would be NaN too, and "no area" would name the wrong fault).
    for bad in 0..3 {
        let mut p = [Vec3::ZERO, Vec3::X, Vec3::Y];
        p[bad] = Vec3::new(f32::INFINITY, 0.0, 0.0);
        assert_eq!(
            Triangle::new(p[0], p[1], p[2]),
            Err(whitted::ray::GeometryError::PointNotFinite),
            "a triangle whose corner {bad} is infinite must be refused for that corner"
        );
    }
}

#[test]
fn a_ray_exactly_through_an_edge_hits_the_triangle_whichever_way_it_winds() {
    // The ray from (0, −1, 5) straight down passes exactly through the edge y = −1 of the
    // triangle a = (0, 1, 0), b = (−1, −1, 0), c = (1, −1, 0): every number in the test is
    // a small integer, so the edge function of b, c is exactly 0 and the other two are 2
    // and 2 (−2 and −2 with b and c swapped). A point on an edge is inside, for either
    // winding: t = 5, the ray's height.
    let down = ray(Vec3::new(0.0, -1.0, 5.0), -Vec3::Z);
    let (a, b, c) = (
        Vec3::Y,
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
    );
    for (name, tri) in [
        ("b, c", Triangle::new(a, b, c)),
        ("c, b", Triangle::new(a, c, b)),
    ] {
        let t = tri.unwrap().hit(&down, TRange::FORWARD).map(|h| h.t);
        assert_eq!(
            t,
            Some(5.0),
            "a ray exactly on the edge must hit the triangle wound a, {name} (the inside test \
             counts an edge function of 0 as inside)"
        );
    }
    // Scaled by 1000 about the origin and moved by (7, 5, 3), every corner is where
    // 1000·p + (7, 5, 3) puts it.
    let moved = Triangle::new(a, b, c)
        .and_then(|t| t.scaled_and_moved(1000.0, Vec3::new(7.0, 5.0, 3.0)))
        .unwrap();
    assert_eq!(
        moved.corners(),
        [
            Vec3::new(7.0, 1005.0, 3.0),
            Vec3::new(-993.0, -995.0, 3.0),
            Vec3::new(1007.0, -995.0, 3.0)
        ],
        "Triangle::scaled_and_moved takes each corner p to scale·p + offset"
    );
}

#[test]
fn a_hit_nearer_than_the_bound_on_its_own_rounding_is_refused_and_one_beyond_it_found() {
    // The watertight test refuses a `t` below the bound on its own rounding error (pbrt-v4
    // §6.5.3; docs/ch08_acceleration.md), so that a ray leaving a triangle never meets it
    // again. The bound has four parts, one per step of the test; this checks its value,
    // worked out by hand, on a triangle where every part counts and every step is exact.
    //
    // The ray starts at the origin along +z, so the test's permutation and shear leave the
    // corners as they are: a = (−1, −1, 2), b = (1, −1, −2), c = (0, 1, 2τ). The edge
    // functions are e = (b×c, c×a, a×b)_z = (1, 1, 2), det = 4, and
    // t = (1·2 + 1·(−2) + 2·2τ)/4 = τ, every step exact for the τ below. With
    // max|x| = max|y| = 1, max|z| = 2, max|e| = 2 and u = 2⁻²⁴ (γₙ = nu/(1 − nu)):
    //   δ_z = γ₃·max|z| = 2γ₃,  δ_x = δ_y = γ₅·(1 + 2) = 3γ₅,
    //   δ_e = 2(γ₂·1·1 + δ_y·1 + δ_x·1) = 2γ₂ + 12γ₅,
    //   bound = 3(γ₃·max|e|·max|z| + δ_e·max|z| + δ_z·max|e|)/det
    //         = 3(4γ₃ + (4γ₂ + 24γ₅) + 4γ₃)/4 ≈ 3(12 + 8 + 120 + 12)u/4 = 114u.
    // Its smallest part, δ_z's 3·4γ₃/4 = 9u, is more than the 2u either side of the bound
    // that the two rays below leave: any one part dropped, or shrunk by more than 2u
    // (δ_z = γ₃/max|z| gives 107.25u, δ_x = γ₅(max|x| − max|z|) 54u), lets the nearer hit
    // through.
    let u = f32::EPSILON / 2.0;
    let origin_up = ray(Vec3::ZERO, Vec3::Z);
    let triangle_at = |tau: f32| {
        Triangle::new(
            Vec3::new(-1.0, -1.0, 2.0),
            Vec3::new(1.0, -1.0, -2.0),
            Vec3::new(0.0, 1.0, 2.0 * tau),
        )
        .unwrap()
    };
    let near = triangle_at(112.0 * u).hit(&origin_up, TRange::FORWARD);
    assert!(
        near.is_none(),
        "a hit at t = 112u, below the bound of 114u on the test's own rounding, must be \
         refused (a part of the triangle's t_error bound was dropped or shrunk): {near:?}"
    );
    let beyond = triangle_at(116.0 * u).hit(&origin_up, TRange::FORWARD);
    assert_eq!(
        beyond.map(|h| h.t),
        Some(116.0 * u),
        "a hit at t = 116u, beyond the bound of 114u, must be found, at exactly that t \
         (the t_error bound grew, or t is no longer exact here)"
    );
}

#[test]
fn the_shipped_obj_reads_back_as_the_mesh_that_wrote_it() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/meshes/torus.obj");
    let read = Mesh::read_obj(std::path::Path::new(path)).expect("read the shipped OBJ");
    assert_eq!(
        read,
        Mesh::torus(1.0, 0.4, 24, 12),
        "assets/meshes/torus.obj must be what `cargo run --example write_torus_obj` writes"
    );
    // A quad is split into a fan; negative indices count back from the last vertex.
    let quad = Mesh::parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3/1 -2//1 -1/1/1\n");
    assert_eq!(quad.unwrap().triangles(), vec![[0, 1, 2], [0, 2, 3]]);
}

#[test]
fn bad_meshes_and_counts_get_one_line_exit_2_and_no_file() {
    let dir = scratch_dir("ch08_bad_input");
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    let malformed = write("malformed.obj", "v 0 0 0\nv 1 zero 0\n");
    let out_of_range = write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    let nan = write("nan.obj", "v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n");
    let missing = dir.join("missing.obj").to_string_lossy().into_owned();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--scene", "mesh", "--mesh", &malformed],
            "malformed.obj:2: a vertex needs three",
        ),
        (
            vec!["--scene", "mesh", "--mesh", &out_of_range],
            "range.obj:4: vertex 9 does not exist",
        ),
        (
            vec!["--scene", "mesh", "--mesh", &nan],
            "nan.obj:2: a vertex needs three finite",
        ),
        (vec!["--scene", "mesh", "--mesh", &missing], "missing.obj"),
        (
            vec!["--count", "0"],
            "--count expects a whole number from 1 to 1000000, got 0",
        ),
        (
            vec!["--count", "20000000"],
            "--count expects a whole number from 1 to 1000000",
        ),
        (
            vec!["--bvh", "octree"],
            "--bvh expects sah, midpoint or none",
        ),
        (
            vec!["--mesh", "bunny.ply"],
            "--mesh expects a file name ending in .obj",
        ),
        // An option the scene does not use is refused, not ignored.
        (
            vec!["--mesh", &malformed],
            "--mesh is used by the mesh scene only, not by spheres",
        ),
        (
            vec!["--scene", "glass", "--count", "5"],
            "--count is used by the spheres scene only",
        ),
    ];
    for (args, want) in cases {
        let run = run_into(EXE, &dir, &args);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(
            run.status.code(),
            Some(2),
            "{args:?}: exit 2 expected, got {err}"
        );
        assert!(
            err.contains(want),
            "{args:?}: the message should say {want:?}: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{args:?}: one line, got {err}");
        assert!(
            !dir.join("image.png").exists(),
            "{args:?}: nothing may be written"
        );
    }
    let ch06 = env!("CARGO_BIN_EXE_ch06_refraction");
    let run = common::run_chapter(ch06, &["--bvh", "sah"]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2));
    assert!(err.contains("arrives in ch08_acceleration"), "{err}");
}

#[test]
fn the_summary_reports_the_tree_and_the_tree_changes_no_pixel() {
    // The same scene rendered through the tree and through the list: the same bytes.
    let dir = scratch_dir("ch08_same_pixels");
    let image = |bvh: &str| {
        let out = dir.join(format!("{bvh}.png"));
        let diagram = dir.join(format!("{bvh}-d.png"));
        let run = common::run_chapter(
            EXE,
            &[
                "--quiet",
                "--json",
                "--width",
                "160",
                "--height",
                "120",
                "--bvh",
                bvh,
                "--out",
                out.to_str().unwrap(),
                "--diagram",
                diagram.to_str().unwrap(),
            ],
        );
        assert!(run.status.success());
        (
            std::fs::read(&out).unwrap(),
            String::from_utf8_lossy(&run.stdout).into_owned(),
        )
    };
    let (sah, json) = image("sah");
    let (none, json_none) = image("none");
    assert!(sah == none, "the tree must not change a pixel");
    for key in [
        "\"accel\":{\"kind\":\"sah\"",
        "\"nodes\":",
        "\"depth\":",
        "\"build_seconds\":",
        "\"nodes_per_ray\":",
        "\"tests_per_ray\":",
    ] {
        assert!(
            json.contains(key),
            "the JSON summary should have {key}: {json}"
        );
    }
    assert!(json_none.contains("\"kind\":\"none\""), "{json_none}");
}

#[test]
fn bounds_hold_every_shape() {
    // A sphere's box holds the sphere (centre ± r, widened); a plane has none.
    let s = Shape::sphere(Vec3::new(1.0, 2.0, 3.0), 0.5).unwrap();
    let b = s.bounds().unwrap();
    assert!(
        b.min.cmple(Vec3::new(0.5, 1.5, 2.5)).all() && b.max.cmpge(Vec3::new(1.5, 2.5, 3.5)).all()
    );
    // And no bigger than it must be: 2r = 1 across, widened by (max|cᵢ| + r)·γ₄ =
    // 3.5·γ₄ ≈ 8.3e-7 on each side (1.7e-6 across), well under 1e-5 in all. A loose box still finds every hit; it only makes
    // the tree visit nodes it need not.
    let width = (b.max - b.min).max_element();
    assert!(
        width <= 1.0 + 1e-5,
        "the sphere's box should be tight, 2r plus a few ulps: {width}"
    );
    assert!(
        Shape::plane(Vec3::ZERO, Vec3::Y)
            .unwrap()
            .bounds()
            .is_none()
    );
}

#[test]
fn a_ray_leaving_a_triangle_never_meets_it_again() {
    // A triangle 10³ units out, hit by 100 000 rays from in front; from each hit, a ray is
    // spawned (error-bound offset, chapter 4) towards a random point in front. A plane meets
    // a line once, so the triangle must never block it.
    use whitted::offset::{OffsetPolicy, spawn_ray_to};
    let far = Vec3::new(1e3, -3e2, 7e2);
    let (a, b, c) = (
        far,
        far + Vec3::new(3.0, 0.5, 0.2),
        far + Vec3::new(0.4, 2.5, -1.0),
    );
    let scene = Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::ZERO, Vec3::Z, 45.0),
        Vec3::ONE,
    )
    .with(
        "triangle",
        Shape::triangle(a, b, c),
        whitted::scene::Material::matte(Vec3::ONE),
    );
    let tri = Triangle::new(a, b, c).unwrap();
    let n = tri.normal();
    let mut rng = Rng(5);
    let mut self_hits = 0;
    for _ in 0..100_000 {
        let (u, v) = (rng.unit() as f32, rng.unit() as f32);
        let (u, v) = if u + v > 1.0 {
            (1.0 - u, 1.0 - v)
        } else {
            (u, v)
        };
        let target = a + (b - a) * u + (c - a) * v;
        let side = if rng.next_u64() % 2 == 0 { 1.0 } else { -1.0 };
        let eye = target + (n * side + rng.unit_vector().as_vec3() * 0.9) * 5.0;
        let r = ray(eye, target - eye);
        let Some(hit) = scene.closest_hit(&r, TRange::FORWARD) else {
            continue;
        };
        // Towards a point in front, often nearly along the surface (grazing rays are the
        // ones rounding can turn back into the triangle).
        let along = (rng.unit_vector().as_vec3()).reject_from(n) * 3.0;
        // (At least 16 ulps of the coordinates above the plane, so that the target itself
        // does not round to the far side.)
        let lift = 10f32.powf(-3.0 * rng.unit() as f32);
        let away = hit.point + along + hit.facing_normal() * lift;
        let (shadow, range) = spawn_ray_to(&hit, away, OffsetPolicy::ErrorBound);
        self_hits += usize::from(tri.hit(&shadow, range).is_some());
    }
    assert_eq!(
        self_hits, 0,
        "rays leaving a triangle met it again: the hit point's error bound or the test's \
         t-error bound is too small"
    );
}

#[test]
fn the_glass_mesh_has_no_shadow_acne() {
    // Rays leave the glass icosphere's triangles from both sides, at every angle. Before
    // the triangle test refused a t below its own rounding error (`t_error`), 2 pixels at
    // 640×480 had a shadow ray blocked by the triangle it started on.
    let dir = scratch_dir("ch08_mesh_acne");
    let run = run_into(EXE, &dir, &["--quiet", "--json", "--scene", "mesh"]);
    let json = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success());
    assert!(
        json.contains("\"acne_pixels\":0,"),
        "the glass mesh shows shadow acne: {json}"
    );
}

#[test]
fn smooth_triangles_shade_with_the_surface_they_stand_for() {
    // The icosphere's corners lie on the unit sphere, so the true normal at a hit point p is
    // p/|p|. A flat triangle's normal is off by up to about the angle between its centre
    // and its corners (5.3° here, with 1280 triangles); the normals interpolated from the
    // corners (each the area-weighted mean of the faces around it) follow the sphere much
    // more closely (0.67° here). At a corner the interpolated normal is that corner's.
    let mesh = Mesh::icosphere(3).with_smooth_normals();
    let tris: Vec<Triangle> = (0..mesh.triangles().len())
        .map(|i| Triangle::smooth(mesh.corners(i), mesh.corner_normals(i).unwrap()).unwrap())
        .collect();
    let mut rng = Rng(17);
    let (mut flat, mut smooth) = (0.0f32, 0.0f32);
    for _ in 0..20_000 {
        let o = rng.unit_vector().as_vec3() * 4.0;
        let r = ray(o, -o + rng.unit_vector().as_vec3() * 0.5);
        let Some((tri, h)) = tris
            .iter()
            .filter_map(|t| t.hit(&r, TRange::FORWARD).map(|h| (t, h)))
            .min_by(|a, b| a.1.t.total_cmp(&b.1.t))
        else {
            continue;
        };
        let p = r.at(h.t);
        let truth = p.normalize();
        flat = flat.max(tri.normal().angle_between(truth).to_degrees());
        smooth = smooth.max(tri.shading_normal(h.b).angle_between(truth).to_degrees());
    }
    assert!(
        flat > 2.0,
        "a flat triangle's normal should be off by degrees: {flat}°"
    );
    assert!(
        smooth < flat / 3.0,
        "the interpolated normal should follow the sphere far better than the flat one: \
         {smooth}° against {flat}°"
    );
    let t = &tris[0];
    let n = t.corner_normals().unwrap();
    assert!((t.shading_normal([1.0, 0.0, 0.0]) - n[0]).length() < 1e-6);
}

// ---------------------------------------------------------------------------------------
// The tree gives the list's answer on the rays that break a naive slab test, at every
// depth a builder can reach; triangles and meshes are refused or kept whole, never lost.

/// The list's answer and each tree's, for the closest hit and a shadow ray to `reach`:
/// `(object, t bits)`, so that a difference of one ulp shows.
fn answers(list: &Scene, trees: &[(BvhKind, Scene)], r: &Ray, reach: f32) -> Option<String> {
    let closest = |s: &Scene| {
        s.closest_hit(r, TRange::FORWARD)
            .map(|h| (h.object, h.t.to_bits()))
    };
    let blocked = |s: &Scene| {
        s.any_hit(r, TRange::FORWARD.after(1e-4).until(reach))
            .is_some()
    };
    let (want, want_blocked) = (closest(list), blocked(list));
    let show = |a: Option<(usize, u32)>| {
        a.map_or("nothing".to_string(), |(o, t)| {
            format!("object {o} at t = {}", f32::from_bits(t))
        })
    };
    for (kind, tree) in trees {
        let got = closest(tree);
        if got != want {
            return Some(format!(
                "the {} tree finds {}, the list {}",
                kind.name(),
                show(got),
                show(want)
            ));
        }
        if blocked(tree) != want_blocked {
            return Some(format!(
                "a shadow ray to t = {reach}: the {} tree says blocked = {}, the list {want_blocked}",
                kind.name(),
                !want_blocked
            ));
        }
    }
    None
}

fn every_tree(list: &Scene) -> Vec<(BvhKind, Scene)> {
    [BvhKind::Sah, BvhKind::Midpoint, BvhKind::None]
        .map(|k| (k, list.clone().with_bvh(k)))
        .to_vec()
}

fn empty() -> Scene {
    Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::new(0.0, 2.0, 6.0), Vec3::ZERO, 45.0),
        Vec3::ONE,
    )
}

#[test]
fn a_ray_enters_a_box_at_its_near_face_whichever_way_it_goes() {
    // The box (−1, −2, −3)–(1, 2, 3) and, along each axis in each direction, a ray from 10
    // units out on that axis toward the centre: it enters at the face nearer its origin,
    // 10 − 1, 10 − 2 or 10 − 3 away. Going the negative way along an axis, that near face
    // is the box's max face, so the slab test must take its near and far distances by the
    // sign of 1/d.
    let b = Aabb {
        min: Vec3::new(-1.0, -2.0, -3.0),
        max: Vec3::new(1.0, 2.0, 3.0),
    };
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut o = Vec3::ZERO;
            o[axis] = -10.0 * sign;
            let mut d = Vec3::ZERO;
            d[axis] = sign;
            let r = ray(o, d);
            let want = 10.0 - b.max[axis];
            let got = b.enter::<true>(&r, r.dir().recip(), 0.0, f32::INFINITY);
            assert!(
                got.is_some_and(|t| (t - want).abs() < 1e-5),
                "a ray from {o} along {d} enters the box at t = {want}, got {got:?}: going the \
                 negative way along an axis the near face is the max face (Aabb::enter takes \
                 near and far by the sign of 1/d)"
            );
        }
    }
}

#[test]
fn a_ray_in_a_boxs_face_plane_is_inside_the_box_for_either_sign_of_zero() {
    // The box (−1, −0.25, −1)–(1, 0.25, 1), rays straight down (−y) from y = 1 with the
    // origin in a face plane of x or z: the ray runs in that face, inside the closed box,
    // from y = 0.25 to y = −0.25, so it enters at t = 1 − 0.25 = 0.75. The parallel
    // components are +0 or −0: both must give the same answer.
    let b = Aabb {
        min: Vec3::new(-1.0, -0.25, -1.0),
        max: Vec3::new(1.0, 0.25, 1.0),
    };
    for (x, z) in [
        (-1.0, 0.0),
        (1.0, 0.0),
        (0.0, -1.0),
        (0.0, 1.0),
        (-1.0, 1.0),
    ] {
        for (sx, sz) in [(0.0f32, 0.0f32), (-0.0, 0.0), (0.0, -0.0), (-0.0, -0.0)] {
            let r = ray(Vec3::new(x, 1.0, z), Vec3::new(sx, -1.0, sz));
            let inv = r.dir().recip();
            assert_eq!(
                b.enter::<true>(&r, inv, 0.0, f32::INFINITY),
                Some(0.75),
                "a ray in the box's face plane ({x}, ·, {z}), direction ({sx:?}, −1, {sz:?}): \
                 it runs inside the closed box from t = 0.75; 0·∞ = NaN on that face must \
                 narrow nothing"
            );
        }
    }
    // Just outside the face, the same ray misses.
    let r = ray(Vec3::new((-1.0f32).next_down(), 1.0, 0.0), Vec3::NEG_Y);
    assert_eq!(
        b.enter::<true>(&r, r.dir().recip(), 0.0, f32::INFINITY),
        None,
        "a ray parallel to the x slab one ulp outside it never enters the box"
    );
}

#[test]
fn a_shadow_ray_in_a_meshs_middle_plane_is_found_by_the_tree_as_by_the_list() {
    // A flat 4 × 4 heightfield over [−1, 1]² at y = 0 (32 triangles, enough for a tree).
    // The ray from (−1, 1, −0.3) along (0, −1, 0.25) runs in the plane x = −1, the min-x
    // face of every box on that side, and meets the floor's edge where y = 0: after one
    // unit down, t = |(0, −1, 0.25)| = √1.0625 = 1.0307764.
    let mesh = Mesh::heightfield(4, |_, _| 0.0);
    let list = empty().with_mesh("field", &mesh, whitted::scene::Material::matte(Vec3::ONE));
    let r = ray(Vec3::new(-1.0, 1.0, -0.3), Vec3::new(0.0, -1.0, 0.25));
    let hit = list.closest_hit(&r, TRange::FORWARD).map(|h| h.t);
    let expected = 1.0625f32.sqrt();
    assert!(
        hit.is_some_and(|t| (t - expected).abs() < 1e-6),
        "the list must hit the field's edge at t = √1.0625 = {expected}, got {hit:?}"
    );
    if let Some(why) = answers(&list, &every_tree(&list), &r, 2.0) {
        panic!("a ray in the min-x face plane of the tree's boxes: {why}");
    }
}

/// Rays that a slab test gets wrong if it lets a NaN or a rounding narrow the interval:
/// in each face plane of each box (with ±0 and subnormal components across it), along the
/// box's edges, and through its corners.
fn adversarial_rays(boxes: &[Aabb], rng: &mut Rng) -> Vec<Ray> {
    let mut rays = Vec::new();
    let zeros = [0.0f32, -0.0, 1e-40, -1e-40];
    for b in boxes {
        let pick = |rng: &mut Rng, a: usize| {
            let (lo, hi) = (b.min[a], b.max[a]);
            match (rng.unit() * 4.0) as u32 {
                0 => lo,
                1 => hi,
                _ => lo + (hi - lo) * rng.unit() as f32,
            }
        };
        for axis in 0..3 {
            for face in [b.min[axis], b.max[axis]] {
                // In the face plane, aimed anywhere within it.
                let mut o = Vec3::new(pick(rng, 0), pick(rng, 1), pick(rng, 2));
                o[axis] = face;
                o += {
                    let mut away = Vec3::ZERO;
                    away[(axis + 1) % 3] = 3.0 * (rng.unit() as f32 - 0.5);
                    away
                };
                let target = {
                    let mut t = Vec3::new(pick(rng, 0), pick(rng, 1), pick(rng, 2));
                    t[axis] = face;
                    t
                };
                let mut d = target - o;
                d[axis] = zeros[(rng.unit() * 4.0) as usize];
                if let Ok(r) = Ray::new(o, d) {
                    rays.push(r);
                }
                // Along an edge of the face, axis-parallel (two zero components).
                let along = (axis + 1) % 3;
                let mut o = Vec3::new(pick(rng, 0), pick(rng, 1), pick(rng, 2));
                o[axis] = face;
                o[(axis + 2) % 3] = if rng.unit() < 0.5 {
                    b.min[(axis + 2) % 3]
                } else {
                    b.max[(axis + 2) % 3]
                };
                o[along] = b.min[along] - 1.0;
                let mut d = Vec3::ZERO;
                d[along] = 1.0;
                d[axis] = zeros[(rng.unit() * 4.0) as usize];
                d[(axis + 2) % 3] = zeros[(rng.unit() * 4.0) as usize];
                if let Ok(r) = Ray::new(o, d) {
                    rays.push(r);
                }
            }
        }
        // Through a corner, from anywhere.
        let corner = Vec3::new(
            if rng.unit() < 0.5 { b.min.x } else { b.max.x },
            if rng.unit() < 0.5 { b.min.y } else { b.max.y },
            if rng.unit() < 0.5 { b.min.z } else { b.max.z },
        );
        let o = corner + (rng.unit_vector() * 4.0).as_vec3();
        if let Ok(r) = Ray::new(o, corner - o) {
            rays.push(r);
        }
    }
    rays
}

#[test]
fn the_tree_equals_the_list_on_rays_in_face_planes_along_edges_and_through_corners() {
    // Random scenes of triangles (many sharing corners and axis-aligned edges, so that the
    // face planes of the boxes hold edges the rays can hit) and spheres; every box of every
    // tree yields rays in its face planes, along its edges and through its corners. The
    // oracle is the list: each tree must give its object and its t, bit for bit.
    let mut rng = Rng(28);
    let mut compared = 0;
    for scene_index in 0..6 {
        let mut list = empty();
        let grid = Mesh::heightfield(3 + scene_index, |x, z| {
            if scene_index % 2 == 0 {
                0.0
            } else {
                0.25 * (x * z)
            }
        });
        list = list.with_mesh("field", &grid, whitted::scene::Material::matte(Vec3::ONE));
        for k in 0..24 {
            let p = random_point(&mut rng, Vec3::splat(-2.0), Vec3::splat(2.0));
            // Every third triangle snapped to a grid of quarters: shared coordinates.
            let snap = |v: Vec3| {
                if k % 3 == 0 {
                    (v * 4.0).round() / 4.0
                } else {
                    v
                }
            };
            let q = snap(p + random_point(&mut rng, Vec3::splat(-0.7), Vec3::splat(0.7)));
            let s = snap(p + random_point(&mut rng, Vec3::splat(-0.7), Vec3::splat(0.7)));
            list = list.with(
                "triangle",
                Shape::triangle(snap(p), q, s),
                whitted::scene::Material::matte(Vec3::ONE),
            );
        }
        for _ in 0..6 {
            let c = random_point(&mut rng, Vec3::splat(-2.0), Vec3::splat(2.0));
            list = list.with(
                "sphere",
                Shape::sphere(c, 0.1 + 0.4 * rng.unit() as f32),
                whitted::scene::Material::matte(Vec3::ONE),
            );
        }
        // The list's own refusals (a random triangle with no area) do not matter here.
        let trees = every_tree(&list);
        let boxes: Vec<Aabb> = trees
            .iter()
            .filter_map(|(_, t)| t.tree())
            .flat_map(|b| b.boxes().into_iter().map(|(b, ..)| b))
            .collect();
        assert!(
            boxes.len() > 10,
            "scene {scene_index} must be large enough to get a tree"
        );
        for r in adversarial_rays(&boxes, &mut rng) {
            let reach = 8.0 * rng.unit() as f32;
            if let Some(why) = answers(&list, &trees, &r, reach) {
                panic!(
                    "scene {scene_index}, ray {} → {:?}: {why}; the tree must find exactly what \
                     testing every object finds, also for rays in a box's face plane",
                    r.origin(),
                    r.dir()
                );
            }
            compared += 1;
        }
    }
    assert!(compared > 3000, "only {compared} rays were compared");
}

#[test]
fn no_tree_is_deeper_than_its_traversal_stack_even_over_spheres_growing_geometrically() {
    // 100 spheres at x = 1.5^k with radius 0.1·1.5^k: each split at the middle of the
    // centres' box puts one sphere on one side and the rest on the other, so the midpoint
    // builder alone would go 99 levels deep. The builder must bound the depth by its
    // median fallback (at most MAX_DEPTH), which the traversal's stack is sized for.
    let mut list = empty();
    for k in 0..100 {
        let x = 1.5f32.powi(k);
        list = list.with(
            "sphere",
            Shape::sphere(Vec3::new(x, 0.0, 0.0), 0.1 * x),
            whitted::scene::Material::matte(Vec3::ONE),
        );
    }
    assert!(
        list.check().is_ok(),
        "all 100 spheres are valid: {:?}",
        list.check()
    );
    let trees = every_tree(&list);
    for (kind, tree) in &trees {
        let depth = tree.tree().map_or(0, |b| b.depth);
        assert!(
            depth <= whitted::bvh::MAX_DEPTH,
            "the {} tree over spheres at x = 1.5^k is {depth} levels deep, past MAX_DEPTH = {}: \
             the traversal's stack holds one entry per level",
            kind.name(),
            whitted::bvh::MAX_DEPTH
        );
    }
    // Rays along the row of spheres (from inside the first, and from far out on the axis,
    // back towards the origin), which must pass every level of the tree.
    for (o, d) in [
        (Vec3::ZERO, Vec3::X),
        (Vec3::new(1e18, 0.0, 0.0), Vec3::NEG_X),
        (Vec3::new(1e17, 1e16, 0.0), Vec3::new(-1.0, -0.1, 0.0)),
    ] {
        let r = ray(o, d);
        if let Some(why) = answers(&list, &trees, &r, 1e19) {
            panic!("a ray along the row of spheres: {why}");
        }
    }
}

#[test]
fn triangles_keep_a_unit_normal_at_every_scale_f32_holds() {
    // A right triangle with legs L in the xy plane, anticlockwise from +z: its normal is
    // exactly +z at every scale. Unscaled, |n|² = L⁴ underflows below L ≈ 3e-10 and
    // overflows above L ≈ 4e9.
    for legs in [
        1e-30f32, 1e-20, 1e-12, 1e-11, 1e-3, 1.0, 1e3, 5e9, 1e19, 1e30,
    ] {
        let t = Triangle::new(
            Vec3::ZERO,
            Vec3::new(legs, 0.0, 0.0),
            Vec3::new(0.0, legs, 0.0),
        );
        let normal = t.map(|t| t.normal());
        assert!(
            normal.is_ok_and(|n| (n - Vec3::Z).length() < 1e-6),
            "a right triangle with legs {legs:e}: its normal must be +z, unit length, got \
             {normal:?} (the cross product must be scaled before it is normalised)"
        );
    }
    // An edge f32 cannot hold is refused with its own reason.
    assert_eq!(
        Triangle::new(
            Vec3::new(-3e38, 0.0, 0.0),
            Vec3::new(3e38, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0)
        )
        .map(|_| ()),
        Err(whitted::ray::GeometryError::EdgeTooLong)
    );
    // A whole mesh ×1e10 keeps every triangle, each with a unit normal, and is still hit
    // where the unit ball ×1e10 is: from z = 3e10 along −z, at t = 3e10 − 1e10 (to the
    // mesh's flatness, under 6 % of the radius at 80 triangles).
    let ball = Mesh::icosphere(1).transformed(1e10, Vec3::ZERO);
    let scene = empty().with_mesh("ball", &ball, whitted::scene::Material::matte(Vec3::ONE));
    assert_eq!(scene.check(), Ok(()), "icosphere(1) ×1e10");
    assert_eq!(
        scene.objects().len(),
        80,
        "icosphere(1) ×1e10 must keep all 80 triangles"
    );
    for o in scene.objects() {
        if let Shape::Triangle(t) = o.shape() {
            assert!((t.normal().length() - 1.0).abs() < 1e-6);
        }
    }
    let hit = scene.closest_hit(
        &ray(Vec3::new(0.0, 0.0, 3e10), Vec3::NEG_Z),
        TRange::FORWARD,
    );
    assert!(
        hit.is_some_and(|h| (h.t - 2e10).abs() < 0.06e10),
        "the ball ×1e10 seen from 3e10: {:?}",
        hit.map(|h| h.t)
    );
    // Smooth normals at that scale are unit too (their sums would overflow in f32).
    let smooth = ball.with_smooth_normals();
    assert!(
        smooth
            .normals()
            .iter()
            .all(|n| (n.length() - 1.0).abs() < 1e-5),
        "every corner normal of the ball ×1e10 must be unit length"
    );
}

#[test]
fn a_mesh_is_kept_whole_or_refused_with_the_triangle_and_the_reason() {
    // A corner index past the positions cannot make a Mesh.
    let out_of_range = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 3]]);
    assert!(
        out_of_range
            .as_ref()
            .is_err_and(|e| e.contains("corner 3") && e.contains("3 positions")),
        "a triangle naming corner 3 of 3 positions must be refused, got {out_of_range:?}"
    );
    let not_finite = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::NAN], vec![[0, 1, 2]]);
    assert!(not_finite.is_err(), "a NaN position must be refused");
    // One triangle without area in an otherwise good mesh: the whole mesh is refused, with
    // the triangle named, and the scene says so.
    let mesh = Mesh::new(
        vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(2.0, 0.0, 0.0)],
        vec![[0, 1, 2], [0, 1, 3]],
    )
    .expect("indices in range");
    let scene = empty().with_mesh("m", &mesh, whitted::scene::Material::matte(Vec3::ONE));
    assert_eq!(
        scene.objects().len(),
        0,
        "nothing of a refused mesh is added"
    );
    let reason = scene
        .check()
        .expect_err("a mesh that lost a triangle must be refused");
    assert!(
        reason.contains("mesh \"m\": triangle 1") && reason.contains("one line"),
        "the reason names the mesh, the triangle and why: {reason}"
    );
    // A mesh scaled to nothing loses every triangle: refused, never an empty scene.
    let gone = Mesh::icosphere(1).transformed(0.0, Vec3::ZERO);
    let scene = empty().with_mesh("gone", &gone, whitted::scene::Material::matte(Vec3::ONE));
    assert!(scene.check().is_err(), "a mesh scaled by 0 must be refused");
    // In a file, the reason names the line of the face.
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\n# a sliver\nf 1 2 4\n";
    let read = Mesh::parse_obj(text);
    assert!(
        read.as_ref()
            .is_err_and(|e| e.starts_with("7:") && e.contains("one line")),
        "the face on line 7 has its corners on one line: {read:?}"
    );
}

#[test]
fn a_scenes_tree_is_always_the_tree_of_its_objects() {
    // Adding an object after the tree was built drops the tree, so the new object is
    // found; removing objects drops it too. (Objects' shapes cannot be replaced: they are
    // private; the refusals cannot be cleared: they are private.)
    let mut list = empty();
    for k in 0..20 {
        list = list.with(
            "sphere",
            Shape::sphere(Vec3::new(k as f32 * 3.0, 0.0, -10.0), 1.0),
            whitted::scene::Material::matte(Vec3::ONE),
        );
    }
    let tree = list.with_bvh(BvhKind::Sah);
    assert!(tree.tree().is_some());
    let near = tree.with(
        "near",
        Shape::sphere(Vec3::new(0.0, 0.0, -4.0), 1.0),
        whitted::scene::Material::matte(Vec3::ONE),
    );
    assert!(near.tree().is_none(), "adding an object must drop the tree");
    let r = ray(Vec3::ZERO, Vec3::NEG_Z);
    assert_eq!(
        near.closest_hit(&r, TRange::FORWARD)
            .map(|h| (h.object, h.t)),
        Some((20, 3.0)),
        "the sphere added after the tree, at z = −4 with radius 1, is hit at t = 3"
    );
    let fewer = near
        .with_bvh(BvhKind::Sah)
        .retain_objects(|o| o.name != "near");
    assert!(
        fewer.tree().is_none(),
        "removing objects must drop the tree"
    );
    assert_eq!(
        fewer
            .closest_hit(&r, TRange::FORWARD)
            .map(|h| (h.object, h.t)),
        Some((0, 9.0)),
        "without it the first sphere, at z = −10, is hit at t = 9"
    );
}

/// Objects this thread's tree queries tested while `f` ran.
fn tests_during(f: impl FnOnce()) -> u64 {
    let before = whitted::bvh::thread_counts().1;
    f();
    whitted::bvh::thread_counts().1 - before
}

#[test]
fn after_a_hit_the_tree_searches_only_boxes_nearer_than_it() {
    // 100 unit spheres in a row down −z, 3 apart, and a ray from the origin along −z: it
    // hits the first at t = 2, and every box behind it is entered past t = 2. A search that
    // shrinks its range to the best hit drops them all unopened, so it tests only the
    // objects of the leaf holding the first sphere: at most 2 × 4 for the SAH's leaves, 4
    // for the midpoint's. One that kept t_max at ∞ would test every sphere on the ray.
    let mut list = empty();
    for k in 0..100 {
        list = list.with(
            "sphere",
            Shape::sphere(Vec3::new(0.0, 0.0, -3.0 * (k as f32 + 1.0) + 1.0), 1.0),
            whitted::scene::Material::matte(Vec3::ONE),
        );
    }
    let r = ray(Vec3::ZERO, Vec3::NEG_Z);
    for (kind, most) in [(BvhKind::Sah, 8), (BvhKind::Midpoint, 4)] {
        let tree = list.clone().with_bvh(kind);
        let mut hit = None;
        let tested = tests_during(|| hit = tree.closest_hit(&r, TRange::FORWARD));
        assert_eq!(
            hit.map(|h| (h.object, h.t)),
            Some((0, 1.0)),
            "the first sphere, centred at z = −2, is hit at t = 1"
        );
        assert!(
            tested <= most,
            "the {} tree tested {tested} spheres for a ray that hits the first at t = 1; after \
             a hit, boxes entered beyond it must be dropped (at most {most} tests)",
            kind.name()
        );
    }
}

#[test]
fn the_sah_splits_a_flat_mesh_whose_boxes_have_no_volume() {
    // A flat 16 × 16 heightfield (512 triangles at y = 0): every box has zero height, so
    // zero volume but a positive area, which is what the surface area heuristic weighs:
    // the tree must still split them down to small leaves. A ray straight down meets the
    // triangles of one spot: through the SAH tree it tests the leaves whose boxes hold that
    // spot (a few of at most 8 triangles), far fewer than 64 of the 512.
    let field = Mesh::heightfield(16, |_, _| 0.0);
    let list = empty().with_mesh("field", &field, whitted::scene::Material::matte(Vec3::ONE));
    let tree = list.with_bvh(BvhKind::Sah);
    let depth = tree.tree().map_or(0, |b| b.depth);
    assert!(
        depth >= 6,
        "the SAH tree over 512 flat triangles is {depth} levels deep: it must split them \
         (area, not volume: the boxes have no height)"
    );
    let r = ray(Vec3::new(0.13, 1.0, -0.41), Vec3::NEG_Y);
    let mut hit = None;
    let tested = tests_during(|| hit = tree.closest_hit(&r, TRange::FORWARD));
    assert!(hit.is_some(), "the ray meets the field");
    assert!(
        tested < 64,
        "a ray straight down onto the flat field tested {tested} of its 512 triangles"
    );
}

#[test]
fn a_smooth_triangles_normal_is_unit_length_between_its_corners() {
    // Corner normals 30° apart from +z in three directions; at the centroid the shading
    // normal is their mean made unit length: normalize(n₀ + n₁ + n₂) = +z here, by symmetry.
    // Interpolated but not normalised it would be shorter than 1 (cos 30° = 0.866).
    let tilt = |a: f32| {
        let a = a.to_radians();
        Vec3::new(0.5 * a.cos(), 0.5 * a.sin(), 3f32.sqrt() / 2.0)
    };
    let p = [0.0f32, 120.0, 240.0].map(|a| {
        let a = a.to_radians();
        Vec3::new(a.cos(), a.sin(), 0.0)
    });
    let t = Triangle::smooth(p, [tilt(0.0), tilt(120.0), tilt(240.0)]).expect("a triangle");
    let scene = empty().with(
        "smooth",
        Ok(Shape::Triangle(t)),
        whitted::scene::Material::matte(Vec3::ONE),
    );
    let hit = scene
        .closest_hit(&ray(Vec3::new(0.0, 0.0, 3.0), Vec3::NEG_Z), TRange::FORWARD)
        .expect("the ray is aimed at the centroid");
    assert!(
        (hit.normal - Vec3::Z).length() < 1e-5,
        "at the centroid the smooth normal is the corner normals' mean made unit length, +z: \
         got {} (length {})",
        hit.normal,
        hit.normal.length()
    );
}

#[test]
fn a_tiny_triangle_is_hit_as_a_large_one_is() {
    // The triangle (0,0,0), (s,0,0), (0,s,0) at z = −1 and a ray from the origin straight at
    // its inside point (s/4, s/4, −1): a hit at t ≈ 1 whatever the size s. The edge
    // functions, and Möller–Trumbore's determinant e₁·(d × e₂) = s², shrink with the square
    // of the size: at s = 10⁻⁴ they are 10⁻⁸, so a fixed threshold such as the textbook's
    // |det| < 10⁻⁶ throws every hit away. Only an exact 0 (a ray in the triangle's plane)
    // may be refused. (Smaller still, the watertight test's bound on t's rounding error
    // refuses by design: at s = 10⁻⁶, a thousandth of a pixel across at this distance, the
    // shear's rounding, which the bound counts at the scale of the distance (`t_error`, after
    // pbrt-v4 §6.5.3), is a third of the triangle's width, and t = 1 cannot be told from 0.)
    for s in [1.0f32, 1e-2, 1e-4] {
        let z = Vec3::new(0.0, 0.0, -1.0);
        let t = Triangle::new(z, z + Vec3::new(s, 0.0, 0.0), z + Vec3::new(0.0, s, 0.0))
            .expect("a valid triangle");
        let r = ray(Vec3::ZERO, Vec3::new(s / 4.0, s / 4.0, -1.0));
        let want = Vec3::new(s / 4.0, s / 4.0, -1.0).length();
        let got = t.hit(&r, TRange::FORWARD).map(|h| h.t);
        assert!(
            got.is_some_and(|t| (t - want).abs() < 1e-5),
            "a triangle of side {s:e} hit head-on at t = {want}: the watertight test found \
             {got:?}; a threshold on the determinant must not depend on the triangle's size \
             (Triangle::hit may refuse only det = 0)"
        );
        let mt = moller_trumbore(&t, &r, TRange::FORWARD);
        assert!(
            mt.is_some_and(|t| (t - want).abs() < 1e-5),
            "a triangle of side {s:e} hit head-on at t = {want}: Möller–Trumbore found {mt:?}; \
             its determinant is {s:e}² here, so a fixed threshold on it refuses small triangles"
        );
    }
}
