//! Chapter 10: samplers, a thin lens and area lights.
//!
//! The oracles: the samplers' own definitions (a grid cell holds one point, the first 2^k
//! Halton points split the unit interval into equal parts), the pinhole camera (a lens of
//! no aperture must be it, bit for bit), the thin-lens formula for the circle of confusion,
//! similar triangles for the penumbra behind an edge, and the Monte Carlo rates of
//! convergence (random points: error ∝ n^(−1/2); stratified and low-discrepancy points
//! converge faster on an edge).

mod common;

use glam::{DVec2, Vec3};
use whitted::camera::{Camera, CameraSettings};
use whitted::intersection::Shape;
use whitted::light::{Light, SphereLight};
use whitted::render::{RenderOptions, compute_image};
use whitted::sampling::{Lens, SAMPLERS, SampleIndex, Sampler, Sampling, radical_inverse, shuffle};
use whitted::scene::{Material, Scene};
use whitted::tracer::{TraceSettings, Tracer};

fn index(pixel: (u32, u32), k: u32, n: u32, seed: u64) -> SampleIndex {
    SampleIndex { pixel, k, n, seed }
}

#[test]
fn every_sampler_gives_points_of_the_unit_square_the_same_every_time() {
    for sampler in SAMPLERS {
        for dim in 0..4 {
            for k in 0..64 {
                let s = index((3, 7), k, 64, 1);
                let p = sampler.point(s, dim);
                assert!(
                    (0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y),
                    "{} dim {dim} sample {k}: {p} is outside [0, 1)²",
                    sampler.name()
                );
                assert_eq!(
                    p,
                    sampler.point(s, dim),
                    "{} must be deterministic",
                    sampler.name()
                );
            }
        }
    }
    // A seed changes the random samplers' points, and the lens dimensions of every one.
    for sampler in [
        Sampler::Jitter,
        Sampler::Random,
        Sampler::Halton,
        Sampler::Sobol,
    ] {
        let a = sampler.point(index((3, 7), 5, 16, 1), 0);
        let b = sampler.point(index((3, 7), 5, 16, 2), 0);
        assert_ne!(a, b, "{}: --seed must change the points", sampler.name());
    }
}

/// A camera 3 units in front of the plane z = 0 looking at it, over a sky of `sky`.
fn flat_view(sky: Vec3) -> Scene {
    Scene::new(
        CameraSettings::look_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, 40.0),
        sky,
    )
}

/// `scene` with a white lamp-triangle whose long edge crosses the view at a slant: the
/// edge the samplers and adaptive sampling are measured on.
fn with_edge(scene: Scene) -> Scene {
    scene.with(
        "white triangle",
        Shape::triangle(
            Vec3::new(-3.0, -1.6, 0.0),
            Vec3::new(3.0, 0.13, 0.0),
            Vec3::new(3.0, -3.0, 0.0),
        ),
        Material::lamp(1.0),
    )
}

#[test]
fn shuffle_deals_each_of_the_n_points_to_exactly_one_sample() {
    // A permutation of 0..n: every index comes out once. n runs past powers of two (where
    // the walk has the most numbers to skip) and the key changes with pixel and dimension.
    for n in 1..=70u32 {
        for (pixel, dim) in [((0, 0), 1), ((5, 9), 2), ((640, 3), 7)] {
            let mut seen = vec![false; n as usize];
            for k in 0..n {
                let j = shuffle(index(pixel, k, n, 3), dim);
                assert!(j < n, "n = {n}: sample {k} was dealt {j}, outside 0..{n}");
                assert!(!seen[j as usize], "n = {n}: point {j} was dealt twice");
                seen[j as usize] = true;
            }
        }
    }
    // Different dimensions deal in different orders (else the lens point would follow the
    // pixel point).
    let order = |dim| {
        (0..16)
            .map(|k| shuffle(index((2, 2), k, 16, 0), dim))
            .collect::<Vec<_>>()
    };
    assert_ne!(
        order(1),
        order(2),
        "two dimensions must not share one order"
    );
}

#[test]
fn the_lens_and_light_dimensions_spread_their_points_over_the_square() {
    // Sixteen points of one dimension of one pixel, counted in a 4 × 4 grid of cells.
    // Independent uniform points fill on average 16·(1 − (15/16)^16) = 10.3 of the 16
    // cells; a well-spread set fills more. Points on a line fill few: a line crosses at most
    // 4 + 4 − 1 = 7 cells of the grid, a few more where it wraps. (Halton in bases 17 and
    // 19, this crate's first choice for the second light, puts point k < 17 at (k/17, k/19):
    // 6.7 cells on average, never more than 8; chapter 10's diagram showed that line.)
    for sampler in [Sampler::R2, Sampler::Halton] {
        for dim in 1..=4 {
            let (mut total, mut fewest) = (0, 16);
            for pixel in 0..50 {
                let mut cells = [false; 16];
                for k in 0..16 {
                    let p = sampler.point(index((pixel, 2 * pixel), k, 16, 0), dim) * 4.0;
                    cells[(p.y as usize) * 4 + p.x as usize] = true;
                }
                let filled = cells.iter().filter(|c| **c).count();
                (total, fewest) = (total + filled, fewest.min(filled));
            }
            let mean = total as f64 / 50.0;
            eprintln!(
                "{} dimension {dim}: {mean:.2} cells on average, fewest {fewest}",
                sampler.name()
            );
            assert!(
                mean >= 12.0 && fewest >= 9,
                "{} dimension {dim}: 16 points fill {mean:.1} of 16 cells on average \
                 (fewest {fewest}); a well-spread set fills at least 12 (random points 10.3, \
                 a line at most about 8) — are the points on a line?",
                sampler.name()
            );
        }
    }
}

#[test]
fn grid_and_jitter_put_one_point_in_each_cell_and_halton_in_each_slice() {
    // n = 16: a 4 × 4 grid of cells, each holding exactly one point.
    for sampler in [Sampler::Grid, Sampler::Jitter] {
        let mut cells = [0u32; 16];
        for k in 0..16 {
            let p = sampler.point(index((1, 2), k, 16, 9), 0) * 4.0;
            cells[(p.y as usize) * 4 + p.x as usize] += 1;
        }
        assert_eq!(cells, [1; 16], "{}: one point per cell", sampler.name());
    }
    // The first 16 points of the base-2 radical inverse are 0, 1/16, …, 15/16 in some
    // order, so each slice [i/16, (i+1)/16) holds one, also after the pixel's shift
    // (modulo 1 a shift moves every point by the same amount).
    let mut slices = [0u32; 16];
    for k in 0..16 {
        let p = Sampler::Halton.point(index((5, 5), k, 16, 3), 0);
        slices[(p.x * 16.0) as usize] += 1;
    }
    assert_eq!(
        slices, [1; 16],
        "Halton's x coordinates stratify the unit interval"
    );
    // Known answers: 6 = 110₂ mirrors to 0.011₂ = 3/8; 5 = 12₃ mirrors to 0.21₃ = 7/9.
    assert_eq!(radical_inverse(6, 2), 0.375);
    assert!((radical_inverse(5, 3) - 7.0 / 9.0).abs() < 1e-15);
}

fn camera(scene: &Scene, w: u32, h: u32) -> Camera {
    Camera::new(&scene.camera, w, h).expect("a valid camera")
}

#[test]
fn a_lens_of_no_aperture_is_the_pinhole_camera_bit_for_bit() {
    let settings = CameraSettings::look_at(Vec3::new(1.0, 2.0, 3.0), Vec3::ZERO, 50.0);
    let cam = Camera::new(&settings, 64, 48).unwrap();
    let pinhole = Sampling {
        lens: Lens {
            aperture: 0.0,
            focus_distance: 3.0,
        },
        ..Sampling::PINHOLE
    };
    for (i, j, k) in [(0, 0, 0), (63, 47, 5), (17, 30, 2), (32, 24, 63)] {
        assert_eq!(
            pinhole.primary_ray(&cam, (i, j), k, 64),
            cam.primary_ray(i, j, k),
            "pixel ({i}, {j}) sample {k}: aperture 0 must give chapter 1's ray"
        );
    }
    // With an aperture, every ray of one pixel point passes through the same point of the
    // plane of focus (distance F along the view direction): the pinhole ray's point there.
    let lens = Sampling {
        sampler: Sampler::Center,
        lens: Lens {
            aperture: 0.5,
            focus_distance: 4.0,
        },
        ..Sampling::PINHOLE
    };
    let focus = {
        let r = cam.ray_at(20.5, 10.5);
        r.at(4.0 / r.dir().dot(cam.w()))
    };
    for k in 0..32 {
        let r = lens.primary_ray(&cam, (20, 10), k, 32);
        assert!(
            (r.origin() - cam.position()).length() <= 0.25 + 1e-6,
            "on the lens"
        );
        let t = (focus - r.origin()).dot(r.dir());
        let miss = (r.at(t) - focus).length();
        assert!(miss < 1e-5, "sample {k} misses the focus point by {miss}");
    }
}

/// Renders `scene` at `w × h` on one thread with `settings` and `spp`; linear pixels.
fn render(scene: &Scene, settings: TraceSettings, size: (u32, u32, u32)) -> Vec<Vec3> {
    render_rows(scene, settings, size, None)
}

/// [`render`], tracing only `rows` (the others are left black) when given: a measurement
/// that reads a few rows needs no more.
fn render_rows(
    scene: &Scene,
    settings: TraceSettings,
    (w, h, spp): (u32, u32, u32),
    rows: Option<std::ops::RangeInclusive<u32>>,
) -> Vec<Vec3> {
    let tracer = Tracer::new(scene, settings);
    let options = RenderOptions {
        spp,
        threads: 1,
        // A probe pixel in each row asked for, and only the probes' rows traced.
        probes: rows.clone().into_iter().flatten().map(|y| (0, y)).collect(),
        probe_rows_only: rows.is_some(),
        ..Default::default()
    };
    compute_image(&camera(scene, w, h), &tracer, &options, |t, r| {
        t.trace_primary(r)
    })
    .pixels
}

/// The width, in pixels, of the bright disk at the centre of a `w × h` image, at half its
/// plateau: across the three middle rows, averaged (to quiet the sampling noise), the two
/// points where the profile crosses half the mean of its five middle pixels, each found to
/// a fraction of a pixel by interpolation.
fn half_max_width(pixels: &[Vec3], w: u32, h: u32) -> f32 {
    let line: Vec<f32> = (0..w)
        .map(|x| {
            (h / 2 - 1..=h / 2 + 1)
                .map(|y| pixels[(y * w + x) as usize].x)
                .sum::<f32>()
                / 3.0
        })
        .collect();
    let mid = (w / 2) as usize;
    let half = line[mid - 2..=mid + 2].iter().sum::<f32>() / 5.0 / 2.0;
    let crossings: Vec<f32> = line
        .windows(2)
        .enumerate()
        .filter(|(_, p)| (p[0] < half) != (p[1] < half))
        .map(|(x, p)| x as f32 + 0.5 + (half - p[0]) / (p[1] - p[0]))
        .collect();
    assert_eq!(
        crossings.len(),
        2,
        "one bright disk along the row: {line:?}"
    );
    crossings[1] - crossings[0]
}

#[test]
fn a_point_off_the_plane_of_focus_blurs_into_the_thin_lens_circle_of_confusion() {
    // A thin lens of diameter A focused at distance F: the rays of one pixel point leave the
    // lens disk (radius A/2) and meet at the plane of focus, so at distance z they fill a
    // disk of radius (A/2)·|z − F|/F (similar triangles), which the eye at the lens centre
    // sees under the angle (A/2)·|z − F|/(F·z). A tiny lamp at distance z therefore shows as
    // a uniform disk of that angular radius: on the image plane at distance 1, radius
    // (A/2)·|z − F|/(F·z), and in pixels that over the pixel size 2·tan(fov/2)/height. Its
    // width at half its plateau is the disk's diameter: the lamp's own image (radius 1.9
    // px) blurs the disk's rim symmetrically about it, and 2048 rays per pixel leave about
    // 5 % noise per pixel; within a pixel.
    let (w, h, fov) = (96u32, 96u32, 40.0f32);
    let (a, f, z) = (0.4f32, 5.0f32, 2.5f32);
    let mut scene = Scene::new(
        CameraSettings::look_at(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0), fov),
        Vec3::ZERO,
    );
    scene = scene.with(
        "tiny lamp",
        Shape::sphere(Vec3::new(0.0, 0.0, -z), 0.035),
        Material::lamp(1.0),
    );
    let settings = TraceSettings {
        max_depth: 0,
        shadows: false,
        sampling: Sampling {
            sampler: Sampler::Halton,
            seed: 7,
            lens: Lens {
                aperture: a,
                focus_distance: f,
            },
            ..Sampling::PINHOLE
        },
        ..TraceSettings::DEFAULT
    };
    // The measurement reads the three middle rows only.
    let pixels = render_rows(&scene, settings, (w, h, 2048), Some(h / 2 - 1..=h / 2 + 1));
    let pixel_size = 2.0 * (fov.to_radians() / 2.0).tan() / h as f32;
    let expected = 2.0 * (a / 2.0) * (z - f).abs() / (f * z) / pixel_size;
    let measured = half_max_width(&pixels, w, h);
    eprintln!("circle of confusion: measured {measured:.2} px, thin lens {expected:.2} px");
    assert!(
        (measured - expected).abs() < 1.0,
        "the blur disk is {measured:.2} px wide; the thin-lens formula says {expected:.2} px \
         (a lens ray starts at a point of the lens disk and passes through the point in \
         focus: Sampling::weighted_ray)"
    );
}

#[test]
fn the_penumbra_behind_an_edge_is_as_wide_as_similar_triangles_say() {
    // A ball of light of radius R at height H over the floor, and an opaque sheet at height
    // h whose straight edge runs along z. The light's points at x = ±R throw the edge's
    // shadow to two places on the floor, 2R·h/(H − h) apart: the penumbra, where part of
    // the light is hidden. The camera looks straight down from height 5 (so the floor maps
    // linearly onto the image) and sees past the sheet's edge to the penumbra; the lit
    // fraction is the image with shadows divided by the image without. From the last pixel
    // in full shadow (fraction < 1 %) to the first fully lit (> 99 %), it spans the formula's
    // width within two pixels (one at each end: the crossings are whole pixels).
    let (light_h, radius, sheet_h, edge) = (20.0f32, 3.0f32, 2.0f32, -1.0f32);
    let (w, h, fov) = (96u32, 96u32, 40.0f32);
    let camera = CameraSettings {
        up: Vec3::new(0.0, 0.0, -1.0),
        ..CameraSettings::look_at(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, fov)
    };
    let sheet = |x0: f32, x1: f32| {
        [
            Shape::triangle(
                Vec3::new(x0, sheet_h, -50.0),
                Vec3::new(x1, sheet_h, -50.0),
                Vec3::new(x1, sheet_h, 50.0),
            ),
            Shape::triangle(
                Vec3::new(x0, sheet_h, -50.0),
                Vec3::new(x1, sheet_h, 50.0),
                Vec3::new(x0, sheet_h, 50.0),
            ),
        ]
    };
    let mut scene = Scene::new(camera, Vec3::ZERO).with(
        "floor",
        Shape::plane(Vec3::ZERO, Vec3::Y),
        Material {
            ambient: 0.0,
            ..Material::matte(Vec3::ONE)
        },
    );
    for t in sheet(-50.0, edge) {
        scene = scene.with("sheet", t, Material::matte(Vec3::splat(0.2)));
    }
    let scene = scene.with_area_light(Light::Sphere(SphereLight {
        center: Vec3::new(0.0, light_h, 0.0),
        radius,
        color: Vec3::ONE,
    }));
    let at = |shadows: bool| {
        let settings = TraceSettings {
            max_depth: 0,
            shadows,
            light_samples: 512,
            sampling: Sampling {
                sampler: Sampler::Halton,
                ..Sampling::PINHOLE
            },
            ..TraceSettings::DEFAULT
        };
        // The measurement reads the middle row only.
        render_rows(&scene, settings, (w, h, 1), Some(h / 2..=h / 2))
    };
    let (lit, all) = (at(true), at(false));
    let row = h / 2;
    let fraction: Vec<f32> = (0..w)
        .map(|x| {
            let i = (row * w + x) as usize;
            lit[i].x / all[i].x
        })
        .collect();
    let last_dark = fraction.iter().rposition(|&f| f < 0.01).expect("an umbra");
    // (Left of the umbra the sheet itself is seen, lit: the search starts at the umbra.)
    let first_lit = last_dark
        + fraction[last_dark..]
            .iter()
            .position(|&f| f > 0.99)
            .expect("full light");
    let measured = (first_lit - last_dark) as f32;
    // Floor units per pixel at distance 5 straight down.
    let per_pixel = 2.0 * 5.0 * (fov.to_radians() / 2.0).tan() * (w as f32 / h as f32) / w as f32;
    let expected = 2.0 * radius * sheet_h / (light_h - sheet_h) / per_pixel;
    eprintln!("penumbra: measured {measured} px, similar triangles {expected:.2} px");
    assert!(
        (measured - expected).abs() <= 2.0,
        "the penumbra spans {measured} px; similar triangles say {expected:.2} px ({fraction:?})"
    );
    // And a ball of light of radius 0 is chapter 4's point light, bit for bit.
    let point = scene.clone();
    let mut ball = scene;
    for l in &mut ball.lights {
        if let Light::Sphere(s) = l {
            s.radius = 0.0;
        }
    }
    let mut as_point = point;
    as_point.lights = vec![Light::Point(whitted::light::PointLight {
        position: Vec3::new(0.0, light_h, 0.0),
        color: Vec3::ONE,
    })];
    let settings = TraceSettings {
        max_depth: 0,
        light_samples: 64,
        ..TraceSettings::DEFAULT
    };
    assert!(
        render(&ball, settings, (w, h, 1)) == render(&as_point, settings, (w, h, 1)),
        "radius 0 must give the point light's image exactly"
    );
}

/// RMSE of `a` against `b` (linear, first channel).
fn rmse(a: &[Vec3], b: &[Vec3]) -> f64 {
    let sum: f64 = a
        .iter()
        .zip(b)
        .map(|(p, q)| f64::from(p.x - q.x).powi(2))
        .sum();
    (sum / a.len() as f64).sqrt()
}

/// The least-squares slope of log y against log x.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let cov: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let var: f64 = lx.iter().map(|x| (x - mx).powi(2)).sum();
    cov / var
}

#[test]
fn error_falls_as_the_inverse_square_root_for_random_points_and_faster_when_stratified() {
    // An edge: a white triangle against black, its long side at about 30° across a 32 × 32
    // image, so each pixel on it is the fraction of it the triangle covers. Against 4096
    // jittered rays per pixel, RMSE at 4, 16, 64 and 256 rays per pixel. Random points are
    // independent: the error of a mean of n falls as n^(−1/2), a slope of −0.5 on log–log
    // axes (−0.35 to −0.65 allows for the noise of a fit through four points). Jittered
    // points on an edge fall as n^(−3/4) in theory, and no placement of n points does
    // better than about n^(−3/4) on an edge at an angle (Beck's bound for half-planes), so
    // low-discrepancy ones (R2, Halton, Sobol) land near −0.75 too, not at the −1 they reach
    // on axis-aligned boxes; each of the four must be steeper than −0.65.
    // (Measured here: random −0.48, jitter −0.73, R2 −0.80, Halton −0.74.)
    let scene = with_edge(flat_view(Vec3::ZERO));
    let at = |sampler, spp| {
        let settings = TraceSettings {
            max_depth: 0,
            shadows: false,
            sampling: Sampling {
                sampler,
                seed: 11,
                ..Sampling::PINHOLE
            },
            ..TraceSettings::DEFAULT
        };
        render(&scene, settings, (32, 32, spp))
    };
    let reference = at(Sampler::Jitter, 4096);
    let mut report = String::new();
    for (sampler, range) in [
        (Sampler::Random, -0.65..-0.35),
        (Sampler::Jitter, -2.0..-0.65),
        (Sampler::R2, -2.0..-0.65),
        (Sampler::Halton, -2.0..-0.65),
        (Sampler::Sobol, -2.0..-0.65),
    ] {
        let points: Vec<(f64, f64)> = [4, 16, 64, 256]
            .iter()
            .map(|&n| (f64::from(n), rmse(&at(sampler, n), &reference)))
            .collect();
        let s = slope(&points);
        report.push_str(&format!("{}: {s:.3} {points:?}\n", sampler.name()));
        assert!(
            range.contains(&s),
            "{}: RMSE falls with slope {s:.3} on log–log axes; expected within {range:?} (a \
             stratified sampler puts its points one to a cell of a grid over the pixel; an \
             independent one falls as n^(−1/2), a slope of −0.5)\n{report}",
            sampler.name()
        );
    }
    // The fitted slopes (printed with `-- --nocapture`; docs/ch10_sampling.md quotes them).
    eprintln!("{report}");
    // The centre sampler does not converge at all: every ray goes through the centre.
    let c = [1, 64].map(|n| rmse(&at(Sampler::Center, n), &reference));
    assert_eq!(c[0], c[1], "centre sampling is the same image at any spp");
}

const EXE: &str = env!("CARGO_BIN_EXE_ch10_sampling");

#[test]
fn bad_sampling_arguments_get_one_line_exit_2_and_no_file() {
    use common::{run_chapter, scratch_dir};
    let dir = scratch_dir("ch10_bad");
    let out = dir.join("x.png");
    let cases: [(&[&str], &str); 18] = [
        (&["--filter", "gaussian"], "--filter expects"),
        (&["--spp", "0"], "--spp"),
        (&["--adaptive", "0"], "--adaptive expects"),
        (&["--adaptive", "1.5"], "--adaptive expects"),
        (&["--adaptive", "0.1", "--max-level", "9"], "--max-level"),
        (&["--max-level", "2"], "with --adaptive only"),
        (&["--adaptive", "0.1", "--spp", "4"], "without --spp"),
        (
            &["--adaptive", "0.1", "--aperture", "0.2"],
            "without --aperture",
        ),
        (&["--light-samples", "0"], "--light-samples"),
        (&["--light-samples", "5000"], "--light-samples"),
        (&["--aperture", "-0.1"], "--aperture"),
        (&["--aperture", "inf"], "--aperture"),
        (&["--aperture", "NaN"], "--aperture"),
        (&["--aperture", "1e30"], "--aperture"),
        (
            &["--aperture", "0.3", "--focus-distance", "0.1"],
            "--aperture",
        ),
        (&["--focus-distance", "0"], "--focus-distance"),
        (&["--focus-distance", "-3"], "--focus-distance"),
        (&["--sampler", "owen"], "--sampler expects"),
    ];
    for (args, says) in cases {
        common::assert_refused(EXE, &out, args, says);
    }
    let ch09 = env!("CARGO_BIN_EXE_ch09_dispersion");
    let run = run_chapter(ch09, &["--aperture", "0.2"]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2));
    assert!(err.contains("arrives in ch10_sampling"), "{err}");
}

#[test]
fn adaptive_sampling_traces_corners_and_splits_only_where_they_differ() {
    // Whitted's scheme on a w × h image, counted: each row traces its pixels' corners, 2 per
    // pixel plus 2 for the row's first; a square whose corners differ splits into four and
    // adds 5 points, down to the deepest level. So a flat image costs exactly 2·(w + 1)·h
    // primary rays at any level; the triangle's edge costs more, and more with each level;
    // and level 0 is the corners alone, the mean of four.
    use whitted::adaptive::Adaptive;
    let (w, h) = (32u32, 24u32);
    let flat = flat_view(Vec3::splat(0.5));
    let edge = with_edge(flat.clone());
    let settings = TraceSettings {
        max_depth: 0,
        shadows: false,
        ..TraceSettings::DEFAULT
    };
    let primaries = |scene: &Scene, max_level: u32| {
        let tracer = Tracer::new(scene, settings);
        let adaptive = Adaptive {
            threshold: 0.1,
            max_level,
        };
        let options = RenderOptions {
            threads: 1,
            pixels: Some(&adaptive),
            ..Default::default()
        };
        let render = compute_image(&camera(scene, w, h), &tracer, &options, |t, r| {
            t.trace_primary(r)
        });
        (render.counts.primary, render.pixels)
    };
    let corners = u64::from(2 * (w + 1) * h);
    for level in [0, 3, 8] {
        assert_eq!(
            primaries(&flat, level).0,
            corners,
            "a flat image at level {level} costs its corners only: a square is split only where \
             its corners differ by more than the threshold (Adaptive's rule)"
        );
    }
    let rays: Vec<u64> = (0..=3).map(|level| primaries(&edge, level).0).collect();
    assert_eq!(rays[0], corners, "level 0: corners only, edge or not");
    assert!(
        rays.windows(2).all(|r| r[1] > r[0]),
        "each level adds rays along the edge: {rays:?}"
    );
    // Each split square adds 5 points; a pixel the edge crosses at level 1 splits once.
    assert_eq!((rays[1] - rays[0]) % 5, 0, "5 points per split: {rays:?}");
    // The edge's pixels move towards their covered fraction as the levels deepen: against
    // 1024 jittered rays per pixel the error falls from level 0 to level 3.
    let reference = render(
        &edge,
        TraceSettings {
            sampling: Sampling {
                sampler: Sampler::Jitter,
                ..Sampling::PINHOLE
            },
            ..settings
        },
        (w, h, 1024),
    );
    let e0 = rmse(&primaries(&edge, 0).1, &reference);
    let e3 = rmse(&primaries(&edge, 3).1, &reference);
    assert!(
        e3 < 0.5 * e0,
        "level 3 should at least halve level 0's error: {e0} → {e3}"
    );
}

#[test]
fn the_tent_filter_blurs_an_edge_as_its_integral_says() {
    // A vertical edge, white to its left, at x = e in pixel units. With the box filter a
    // pixel is the fraction of its own square left of the edge; with the tent, the integral
    // of (1 − |x − c|) over the part of [c − 1, c + 1] left of the edge, c the pixel's
    // centre: T(u) with u = e − c, T(u) = (1 + u)²/2 for −1 ≤ u ≤ 0 and 1 − (1 − u)²/2 for
    // 0 ≤ u ≤ 1 (0 and 1 beyond). 1024 jittered rays per pixel: within 0.01 of both
    // (their variance is at most 1/4 per ray, so the mean's error is about 0.016 at worst
    // per pixel and 0.01 is about 2.5 standard deviations at u = ±0.3).
    use whitted::sampling::Filter;
    let (w, h) = (16u32, 4u32);
    let camera = CameraSettings::look_at(Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO, 90.0);
    // With a 90° field of view at distance 1 the plane z = 0 spans y in [−1, 1] over h
    // pixels: 0.5 units per pixel, and x in [−4, 4] over w. The edge: x = 0.1 units, which
    // is pixel x = 8.2.
    let edge_x = 0.1f32;
    let scene = Scene::new(camera, Vec3::ZERO).with(
        "white half-plane",
        Shape::triangle(
            Vec3::new(edge_x, -50.0, 0.0),
            Vec3::new(edge_x, 50.0, 0.0),
            Vec3::new(-100.0, 0.0, 0.0),
        ),
        Material::lamp(1.0),
    );
    let e = (edge_x + 4.0) / 8.0 * w as f32;
    let tent = |u: f32| match u {
        u if u <= -1.0 => 0.0,
        u if u <= 0.0 => (1.0 + u).powi(2) / 2.0,
        u if u <= 1.0 => 1.0 - (1.0 - u).powi(2) / 2.0,
        _ => 1.0,
    };
    for (filter, expected) in [
        (
            Filter::Box,
            Box::new(|c: f32| (e - (c - 0.5)).clamp(0.0, 1.0)) as Box<dyn Fn(f32) -> f32>,
        ),
        (Filter::Tent, Box::new(move |c: f32| tent(e - c))),
    ] {
        let settings = TraceSettings {
            max_depth: 0,
            shadows: false,
            sampling: Sampling {
                sampler: Sampler::Jitter,
                filter,
                ..Sampling::PINHOLE
            },
            ..TraceSettings::DEFAULT
        };
        let pixels = render(&scene, settings, (w, h, 1024));
        for x in 5..12 {
            let got = pixels[(w + x) as usize].x;
            let want = expected(x as f32 + 0.5);
            assert!(
                (got - want).abs() < 0.01,
                "{} filter, pixel {x}: {got}, the integral says {want}",
                filter.name()
            );
        }
    }
}

#[test]
fn the_fast_halton_is_the_halton_sequence_exactly() {
    // halton_2_3 reverses bits for base 2 and divides by a constant 3: the same sums, so
    // the same numbers to the last bit.
    for k in (0..20_000).chain([u32::MAX - 1, u32::MAX]) {
        assert_eq!(
            whitted::sampling::halton_2_3(k),
            whitted::sampling::halton(k, 2, 3),
            "point {k}"
        );
    }
}

#[test]
fn sobols_direction_numbers_follow_the_recurrence_from_its_polynomial() {
    use whitted::sampling::sobol::sobol;
    // Dimension 0: v_i = 1/2^i, so point k is k's bits mirrored (6 = 110₂ → 0.011₂).
    assert_eq!(sobol(6, 0), 3 << 29);
    // Dimension 1 (Joe and Kuo's s = 1, polynomial x + 1, m_1 = 1): m_i = 2·m_(i−1) ⊕
    // m_(i−1), so m = 1, 3, 5, 15 and v = 1/2, 3/4, 5/8, 15/16. Points 1 to 4: 1/2, 3/4,
    // 1/2 ⊕ 3/4 = 0.10₂ ⊕ 0.11₂ = 0.01₂ = 1/4, and 5/8.
    let unit = |x: u32| f64::from(x) / 2f64.powi(32);
    let d1: Vec<f64> = (1..=4).map(|k| unit(sobol(k, 1))).collect();
    assert_eq!(d1, [0.5, 0.75, 0.25, 0.625]);
    assert_eq!(unit(sobol(8, 1)), 15.0 / 16.0);
    // Dimension 2 (s = 2, x² + x + 1, m = 1, 3): m_3 = 2·m_2 ⊕ 4·m_1 ⊕ m_1 = 6 ⊕ 4 ⊕ 1 = 3,
    // so v_3 = 3/8 and point 4 is 3/8.
    assert_eq!(unit(sobol(4, 2)), 0.375);
}

#[test]
fn sobols_fast_pairs_are_the_plain_points_scrambled() {
    use whitted::sampling::sobol::{PAIRS, nested_scramble, scrambled_pair, sobol};
    // The sampler's table, reversed bits and single reversal must give the plain
    // definition's numbers exactly, past the table's six bits too.
    for p in 0..PAIRS {
        for k in (0..3000).chain([u32::MAX]) {
            let seeds = (k.wrapping_mul(2_654_435_761), 77 + p as u32);
            let plain = (
                nested_scramble(sobol(k, 2 * p), seeds.0),
                nested_scramble(sobol(k, 2 * p + 1), seeds.1),
            );
            assert_eq!(scrambled_pair(k, p, seeds), plain, "pair {p}, point {k}");
        }
    }
}

#[test]
fn the_scramble_keeps_every_half_quarter_and_eighth_together() {
    use whitted::sampling::sobol::nested_scramble;
    // A nested permutation: two numbers that agree in their top b bits (lie in the same
    // box of side 2^(−b)) still agree in them after it, so boxes move onto boxes, whole.
    // And it is a permutation: no two numbers meet (checked on 2^16 of them that differ
    // only in their top 16 bits, where a collision would show).
    let mut h = 0x1234_5678u64;
    let mut next = || {
        h = whitted::random::mix(h);
        h as u32
    };
    for _ in 0..2000 {
        let (x, seed, b) = (next(), next(), next() % 32 + 1);
        let below = (1u32 << (32 - b)) - 1;
        let y = (x & !below) | (next() & below);
        let (sx, sy) = (nested_scramble(x, seed), nested_scramble(y, seed));
        assert_eq!(sx & !below, sy & !below, "x {x:#x}, y {y:#x}, top {b} bits");
    }
    let seed = next();
    let mut seen = std::collections::HashSet::new();
    for top in 0..1u32 << 16 {
        assert!(seen.insert(nested_scramble(top << 16 | 0x5a5a, seed)));
    }
    // Each bit of a scrambled number is 1 about half the time over the seeds: the top bit
    // of the scrambled 0 over 4000 seeds is 1 in 2000 ± √(4000/4) ≈ 32 of them; 1800 to
    // 2200 is six of those either side.
    let ones = (0..4000)
        .filter(|_| nested_scramble(0, next()) >> 31 == 1)
        .count();
    assert!((1800..=2200).contains(&ones), "top bit 1 in {ones} of 4000");
}

#[test]
fn sobol_puts_one_point_in_every_box_of_every_shape() {
    // Dimensions 0 and 1 of Sobol's sequence are a (0, 2)-sequence: its first n = 2^m
    // points put exactly one point in each of the n boxes of size 2^(−a) × 2^(−b) with
    // a + b = m, for every such shape, from m columns to m rows. The nested scramble moves
    // boxes onto boxes, so each pixel's scrambled points keep that. (Halton's first 2^m
    // points stratify x alone this way: y's base is 3.)
    for m in 0..=8u32 {
        let n = 1u32 << m;
        for pixel in [(0, 0), (17, 3), (511, 511)] {
            let points: Vec<DVec2> = (0..n)
                .map(|k| Sampler::Sobol.point(index(pixel, k, n, 5), 0))
                .collect();
            for a in 0..=m {
                let (cols, rows) = (1u32 << a, 1u32 << (m - a));
                let mut boxes = vec![0u32; n as usize];
                for p in &points {
                    let (i, j) = (
                        (p.x * f64::from(cols)) as u32,
                        (p.y * f64::from(rows)) as u32,
                    );
                    boxes[(j * cols + i) as usize] += 1;
                }
                assert!(
                    boxes.iter().all(|&c| c == 1),
                    "{n} points, {cols} × {rows} boxes, pixel {pixel:?}: {boxes:?}"
                );
            }
        }
    }
}

#[test]
fn sobol_stratifies_the_pixel_and_the_lens_together_and_padded_halton_does_not() {
    // The mean of f = [pixel.x + lens.x < 1] over the sample's pixel point and lens point
    // is 1/2, but f is not a sum of a function of each: its interaction (ANOVA) part has
    // variance Var f − Var(1/2 − u) − Var(1/2 − v) = 1/4 − 1/12 − 1/12 = 1/12. Halton
    // stratifies each dimension alone and pairs them by a random shuffle, so that part is
    // sampled like random points: RMSE ≈ √(1/12)/√n, slope −1/2 on log–log axes. Sobol's
    // points are one sequence in both pairs of dimensions, stratified together, and the
    // error on such an edge falls about as n^(−3/4). RMSE over 400 pixels at n = 16 … 256.
    let error = |sampler: Sampler, n: u32| {
        let mut sum2 = 0.0;
        for pixel in 0..400 {
            let hits = (0..n)
                .filter(|&k| {
                    let s = index((pixel, 7), k, n, 2);
                    sampler.point(s, 0).x + sampler.point(s, 1).x < 1.0
                })
                .count();
            sum2 += (hits as f64 / f64::from(n) - 0.5).powi(2);
        }
        (sum2 / 400.0).sqrt()
    };
    let fit = |sampler: Sampler| {
        let points: Vec<(f64, f64)> = [16, 64, 256]
            .iter()
            .map(|&n| (f64::from(n), error(sampler, n)))
            .collect();
        (slope(&points), points)
    };
    let (halton, hp) = fit(Sampler::Halton);
    let (sobol, sp) = fit(Sampler::Sobol);
    eprintln!("halton {halton:.3} {hp:?}\nsobol {sobol:.3} {sp:?}");
    assert!(
        (-0.65..-0.35).contains(&halton),
        "padded Halton: slope {halton:.3}, expected about −1/2 {hp:?}"
    );
    // At n = 16 the random pairing's RMSE is √(1/12)/4 ≈ 0.072. An RMSE over 400 pixels
    // is good to about 1/√(2·400) ≈ 3.5 %, so 0.062 to 0.082 (±14 %) is four of those.
    assert!((0.062..0.082).contains(&hp[0].1), "{hp:?}");
    assert!(
        sobol < -0.65,
        "Sobol: slope {sobol:.3}, expected below −0.65 {sp:?}"
    );
}

// ---------------------------------------------------------------------------------------
// What the library refuses, and what it never does: leave part of a pixel unsampled, or
// give a NaN from a lens.

#[test]
fn grid_and_jitter_cover_every_quarter_of_the_pixel_for_every_n() {
    // Jitter puts one uniform point in each of n cells of area 1/n that tile the pixel, so
    // the expected share of the samples in each quarter of the pixel is exactly 1/4. Over
    // P = 1000 pixels the count in a quarter is a sum of independent Bernoulli variables
    // (one per cell the quarter's edge cuts), of variance at most P·n/4, so the share's
    // standard error is at most 1/(2√(P·n)); the band is six of them. A layout that leaves
    // part of the pixel empty (⌈√n⌉ columns of full rows: at n = 3 the bottom-right quarter
    // got 0 of 3000 samples) is far outside it.
    let pixels = 1000u32;
    for n in 1..=64u32 {
        let mut quarters = [0u32; 4];
        for p in 0..pixels {
            for k in 0..n {
                let s = SampleIndex {
                    pixel: (p % 40, p / 40),
                    k,
                    n,
                    seed: 3,
                };
                let q = Sampler::Jitter.point(s, 0);
                assert!(
                    (0.0..1.0).contains(&q.x) && (0.0..1.0).contains(&q.y),
                    "jitter sample {k} of {n} lies outside the pixel: {q}"
                );
                quarters[usize::from(q.x >= 0.5) + 2 * usize::from(q.y >= 0.5)] += 1;
            }
        }
        let total = f64::from(pixels * n);
        let band = 6.0 / (2.0 * total.sqrt());
        for (i, &c) in quarters.iter().enumerate() {
            let share = f64::from(c) / total;
            assert!(
                (share - 0.25).abs() < band,
                "jitter with n = {n}: the pixel's {} quarter holds {c} of {total} samples \
                 (share {share:.3}, expected 0.25 ± {band:.3}); the n cells must tile the \
                 whole pixel with equal areas",
                ["top-left", "top-right", "bottom-left", "bottom-right"][i]
            );
        }
        // The grid's points are the centres of those cells: n cells of equal area tiling
        // the square have centres whose mean is the square's centre, exactly (to rounding).
        let mean = (0..n)
            .map(|k| {
                let s = SampleIndex {
                    pixel: (0, 0),
                    k,
                    n,
                    seed: 0,
                };
                Sampler::Grid.point(s, 0)
            })
            .sum::<DVec2>()
            / f64::from(n);
        assert!(
            (mean - DVec2::splat(0.5)).length() < 1e-12,
            "grid with n = {n}: the mean of the cell centres is {mean}, not the pixel's centre \
             (0.5, 0.5): the cells do not tile the pixel with equal areas"
        );
    }
}

#[test]
fn the_library_refuses_a_lens_or_settings_it_cannot_trace_with_one_line_each() {
    let lens = |aperture: f32, focus_distance: f32| Lens {
        aperture,
        focus_distance,
    };
    for (l, why) in [
        (lens(f32::INFINITY, 4.0), "an infinite aperture"),
        (
            lens(f32::NAN, 4.0),
            "a NaN aperture (it would be taken for a pinhole)",
        ),
        (
            lens(-0.1, 4.0),
            "a negative aperture (it would be taken for a pinhole)",
        ),
        (
            lens(1e30, 4.0),
            "an aperture of 1e30 (every ray sees the sky)",
        ),
        (lens(8.1, 4.0), "an aperture past twice the focus distance"),
        (lens(0.3, f32::NAN), "a NaN focus distance"),
        (lens(0.3, f32::INFINITY), "an infinite focus distance"),
        (lens(0.3, 0.0), "a focus distance of 0"),
        (
            lens(0.3, -2.0),
            "a negative focus distance (rays would go backwards)",
        ),
    ] {
        let reason = l.check();
        assert!(
            reason.as_ref().is_err_and(|r| !r.contains('\n')),
            "{why}: Lens::check must refuse it with one line, got {reason:?}"
        );
    }
    assert_eq!(lens(0.0, 1.0).check(), Ok(()), "a pinhole");
    assert_eq!(lens(8.0, 4.0).check(), Ok(()), "an aperture of exactly 2F");
    assert!(
        whitted::dispersion::Dispersion::Spectral(0)
            .check()
            .is_err(),
        "spectral dispersion with 0 wavelengths drops the refracted light: refuse it"
    );
    let mut settings = TraceSettings::DEFAULT;
    settings.light_samples = 0;
    assert!(settings.check().is_err(), "0 light samples: refuse it");
    let mut settings = TraceSettings::DEFAULT;
    settings.sampling.lens = lens(f32::INFINITY, 4.0);
    assert!(settings.check().is_err(), "the settings check their lens");
    assert_eq!(TraceSettings::DEFAULT.check(), Ok(()));
}

#[test]
fn no_finite_lens_and_sampler_gives_a_nan_pixel() {
    // Random finite lenses, from 1e-30 to 1e30 in both numbers and either sign, with every
    // sampler, under a sky that fades (where a NaN direction gives a NaN colour rather
    // than the sky's one colour): each is refused by Lens::check or renders finite pixels.
    let mut scene = whitted::scenes::sampling::garden();
    scene.sky = whitted::light::Sky::Fade {
        color: Vec3::new(0.6, 0.7, 0.9),
        up: Vec3::Y,
        power: 2,
    };
    let mut rng = common::Rng(10);
    let mut rendered = 0;
    for trial in 0..60 {
        let any = |rng: &mut common::Rng| {
            let sign = if rng.unit() < 0.2 { -1.0 } else { 1.0 };
            sign * 10f64.powf(rng.range(-30.0, 30.0)) as f32
        };
        let mut settings = TraceSettings::DEFAULT;
        settings.sampling = Sampling {
            sampler: SAMPLERS[trial % SAMPLERS.len()],
            seed: trial as u64,
            lens: Lens {
                aperture: any(&mut rng),
                focus_distance: any(&mut rng),
            },
            ..Sampling::PINHOLE
        };
        if settings.check().is_err() {
            continue;
        }
        rendered += 1;
        let pixels = render(&scene, settings, (8, 6, 3));
        let bad = pixels.iter().filter(|p| !p.is_finite()).count();
        assert_eq!(
            bad,
            0,
            "lens {:?} with {}: {bad} of 48 pixels are not finite; a lens the check accepts \
             must never make a NaN",
            settings.sampling.lens,
            settings.sampling.sampler.name()
        );
    }
    assert!(
        rendered >= 10,
        "only {rendered} of 60 random lenses were accepted"
    );
}

#[test]
fn explain_numbers_every_point_adaptive_sampling_traced() {
    // One source of the current sample: the header of `--explain` counts the primary rays
    // the pixel traced, and each is listed as its own sample, 0, 1, 2, … in the order
    // traced. Pixel (15, 16) of the 32 × 24 garden sits on an edge, so adaptive sampling
    // subdivides it (more than the two right corners a flat pixel traces).
    let (_, _, out) = common::render_chapter(
        EXE,
        "explain_numbers_every_point_adaptive_sampling_traced",
        &[
            "--adaptive",
            "0.05",
            "--width",
            "32",
            "--height",
            "24",
            "--explain",
            "15,16",
        ],
    );
    let header = out
        .lines()
        .find(|l| l.starts_with("pixel (15, 16): "))
        .unwrap_or_else(|| panic!("--explain prints the pixel's header:\n{out}"));
    let count: u32 = header["pixel (15, 16): ".len()..]
        .split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the header says how many samples: {header}"));
    let listed: Vec<u32> = out
        .lines()
        .filter_map(|l| l.strip_prefix("  sample "))
        .map(|k| k.trim().parse().expect("a sample number"))
        .collect();
    assert_eq!(
        listed,
        (0..count).collect::<Vec<_>>(),
        "adaptive sampling: the header counts {count} samples and --explain lists {} primary \
         rays; each point traced is a sample of its own, numbered 0, 1, 2, … in order",
        listed.len()
    );
    assert!(count > 4, "pixel (15, 16) must be subdivided: {header}");
}

#[test]
fn help_names_every_sampler() {
    // The samplers `--sampler` accepts are SAMPLERS; the help must name each (it once
    // lacked sobol), in chapters 10 and 11 alike.
    for exe in [EXE, env!("CARGO_BIN_EXE_ch11_card")] {
        let out = common::run_chapter(exe, &["--help"]);
        let help = String::from_utf8_lossy(&out.stdout);
        let line = help
            .lines()
            .find(|l| l.trim_start().starts_with("--sampler"))
            .unwrap_or_else(|| panic!("{exe} --help has a --sampler line:\n{help}"));
        for s in SAMPLERS {
            assert!(
                line.contains(s.name()),
                "{exe} --help: the --sampler line must name {}: {line}",
                s.name()
            );
        }
    }
}

#[test]
fn a_tiny_ball_of_light_lights_as_the_point_light_at_its_centre() {
    // A ball light of radius 1e-3, sampled 16 times, and a point light of the same colour at
    // its centre light a matte ball alike: each of the 16 samples carries a sixteenth of the
    // light (the ball's points are all within 1e-3 of the centre, 10 units away, so cos θ
    // changes by about 1e-4). A sample that carried all of it would make the ball 16 times
    // as bright.
    let (base, centre) = common::unlit_ball();
    let point = base.clone().with_light(centre, Vec3::ONE);
    let ball = base.with_area_light(Light::Sphere(SphereLight {
        center: centre,
        radius: 1e-3,
        color: Vec3::ONE,
    }));
    let settings = TraceSettings {
        light_samples: 16,
        ..TraceSettings::DEFAULT
    };
    let ray = common::straight_down();
    let lit = |s: &Scene| Tracer::new(s, settings).trace_local(&ray);
    let (p, b) = (lit(&point), lit(&ball));
    assert!(
        (b - p).abs().max_element() < 1e-3 * p.max_element(),
        "a ball light of radius 1e-3 sampled 16 times must light the point as the point light \
         at its centre does: {p}; got {b} (each sample carries 1/16 of the light)"
    );
}
