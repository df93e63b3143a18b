//! Chapter 1: the camera and its primary rays.
//!
//! Known answers from the geometry of a pinhole camera with its image plane at distance 1
//! (see `src/camera.rs`), snapshots of probe pixels' rays, and the image and diagram against
//! the committed references in `docs/images/`.

mod common;

use common::render_chapter;
use whitted::Vec3;
use whitted::camera::{Camera, CameraError, CameraSettings, sample_offset};

const EXE: &str = env!("CARGO_BIN_EXE_ch01_rays");

fn camera(fov: f32, width: u32, height: u32) -> Camera {
    let settings =
        CameraSettings::look_at(Vec3::new(1.0, 2.0, 3.0), Vec3::new(-2.0, 0.5, -4.0), fov);
    Camera::new(&settings, width, height).expect("a valid camera")
}

fn angle_degrees(a: Vec3, b: Vec3) -> f64 {
    let (a, b) = (a.as_dvec3().normalize(), b.as_dvec3().normalize());
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

#[test]
fn the_lab_is_under_way_only_after_cargo_lab_start() {
    // During the lab (docs/lab.md) some course functions are blanks, and src/lib.rs holds
    // the line `cargo lab start` adds. This says so first, before any chapter's failure,
    // written straight to the terminal (past the test harness's capture of print!).
    let blanks = common::lab_blanks();
    let lib = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/lib.rs"))
        .expect("src/lib.rs");
    let started = lib.contains("the lab is under way");
    if let Some((chapter, name, file)) = blanks.first() {
        use std::io::Write;
        let line = format!(
            "\nThe lab is under way: chapter {chapter} is next, and its first blank is `{name}` \
             in {file} ({} blanks left). `cargo lab` runs that chapter's tests and says what to \
             write; `cargo lab reset` ends the lab.\n\n",
            blanks.len()
        );
        let _ = std::io::stderr().write_all(line.as_bytes());
    }
    assert!(
        blanks.is_empty() || started,
        "{} course functions are lab blanks (the first: `{}` in {}), but src/lib.rs lacks the \
         line `cargo lab start` adds: run `cargo lab start` to go on with the lab, or \
         `cargo lab reset` to put the reference back (docs/lab.md)",
        blanks.len(),
        blanks[0].1,
        blanks[0].2
    );
}

#[test]
fn the_centre_ray_points_along_the_view_direction() {
    // The centre of the image is the point s = t = 0 of the image plane, so its ray is w.
    // With an odd size that is the centre of pixel (50, 50); tolerance: a few f32 roundings
    // of a unit vector, 1e-6.
    let cam = camera(45.0, 101, 101);
    let d = cam.primary_ray(50, 50, 0).dir();
    assert!(
        (d - cam.w()).length() < 1e-6,
        "centre ray {d} should equal the view direction {}",
        cam.w()
    );
    // Any size: the continuous point (width/2, height/2).
    let cam = camera(60.0, 640, 480);
    let d = cam.ray_at(320.0, 240.0).dir();
    assert!(
        (d - cam.w()).length() < 1e-6,
        "centre ray {d} should equal the view direction {}",
        cam.w()
    );
}

#[test]
fn the_ray_through_the_middle_of_the_top_edge_makes_half_the_vertical_fov() {
    // The middle of the top edge is the image-plane point (s, t) = (0, tan(φ/2)) at distance
    // 1, so the ray makes atan(tan(φ/2)) = φ/2 with w. Tolerance 2e-5°: the f32 direction
    // is good to about 1e-7 rad.
    for fov in [1.0f32, 10.0, 45.0, 90.0, 120.0, 170.0] {
        let cam = camera(fov, 320, 200);
        let d = cam.ray_at(160.0, 0.0).dir();
        let angle = angle_degrees(d, cam.w());
        assert!(
            (angle - f64::from(fov) / 2.0).abs() < 2e-5,
            "vfov {fov}°: the top-edge ray makes {angle}° with the view direction, expected {}°",
            fov / 2.0
        );
        // Rows are numbered from the top: the top edge is above the centre.
        assert!(d.dot(cam.v()) > 0.0, "row 0 must be the top of the image");
    }
}

#[test]
fn pixels_are_square_for_any_aspect_ratio() {
    // On the image plane at distance 1 a pixel is 2·tan(φ/2)/height tall and
    // 2·tan(φ/2)·(width/height)/width = 2·tan(φ/2)/height wide: the same. Measured between
    // neighbouring pixel centres, relative tolerance 1e-4 (differences of f32 points ~1).
    for (width, height) in [(200, 125), (125, 200), (640, 480), (7, 300)] {
        let cam = camera(50.0, width, height);
        let on_plane = |i, j| {
            let d = cam.primary_ray(i, j, 0).dir();
            d / d.dot(cam.w())
        };
        let (i, j) = (width / 3, height / 3);
        let across = (on_plane(i + 1, j) - on_plane(i, j)).length();
        let down = (on_plane(i, j + 1) - on_plane(i, j)).length();
        let expected = 2.0 * (25.0f32).to_radians().tan() / height as f32;
        assert!(
            (down / expected - 1.0).abs() < 1e-4,
            "{width}×{height}: a pixel is {down} tall on the image plane; it should be \
             {expected} = 2·tan(fov/2)/height for the 50° field of view (the image plane at \
             distance 1 is 2·tan(fov/2) high: is the field of view halved, in radians?)"
        );
        assert!(
            (across / down - 1.0).abs() < 1e-4,
            "{width}×{height}: a pixel is {across} wide and {down} tall on the image plane: \
             pixels must be square, so the image plane's half width is its half height times \
             the aspect width/height (camera::half_extent)"
        );
        // And so the horizontal field of view is 2·atan(aspect · tan(φ/2)).
        let hfov = angle_degrees(
            cam.ray_at(0.0, height as f32 / 2.0).dir(),
            cam.ray_at(width as f32, height as f32 / 2.0).dir(),
        );
        let aspect = f64::from(width) / f64::from(height);
        let expected = 2.0 * (aspect * 25f64.to_radians().tan()).atan().to_degrees();
        assert!(
            (hfov - expected).abs() < 1e-3,
            "{width}×{height}: horizontal FOV {hfov}°, expected {expected}°"
        );
    }
}

#[test]
fn up_parallel_to_the_direction_is_an_error_not_a_nan_camera() {
    let looking = |direction: Vec3, up: Vec3, fov: f32| {
        Camera::new(
            &CameraSettings {
                position: Vec3::ZERO,
                direction,
                up,
                vfov_degrees: fov,
            },
            64,
            48,
        )
    };
    assert_eq!(
        looking(Vec3::Y, Vec3::Y, 45.0),
        Err(CameraError::UpParallelToDirection),
        "up parallel to the view direction leaves no right-hand side: Camera::new must refuse it (check the |w × up| test in the basis)"
    );
    assert_eq!(
        looking(-Vec3::Y * 3.0, Vec3::Y, 45.0),
        Err(CameraError::UpParallelToDirection),
        "up anti-parallel to the view direction is just as parallel: Camera::new must refuse it"
    );
    assert_eq!(
        looking(Vec3::new(1.0, 0.0, 0.0), Vec3::ZERO, 45.0),
        Err(CameraError::UpParallelToDirection),
        "a zero up vector has no direction: Camera::new must refuse it"
    );
    assert_eq!(
        looking(Vec3::ZERO, Vec3::Y, 45.0),
        Err(CameraError::BadDirection),
        "a zero view direction has no direction: Camera::new must refuse it"
    );
    assert_eq!(
        looking(Vec3::new(f32::NAN, 0.0, 1.0), Vec3::Y, 45.0),
        Err(CameraError::BadDirection),
        "a NaN view direction must be refused, not turned into a NaN basis"
    );
    for fov in [0.0, 180.0, -10.0, f32::NAN, f32::INFINITY] {
        assert_eq!(
            looking(-Vec3::Z, Vec3::Y, fov),
            Err(CameraError::BadFieldOfView),
            "vfov {fov}"
        );
    }
    // Nearly parallel but not quite (1°) is a valid, finite camera.
    let tilted = Vec3::new(0.0, 1.0, 1f32.to_radians().tan());
    let cam = looking(tilted, Vec3::Y, 45.0).expect("1° off vertical is fine");
    assert!(
        cam.u().is_finite() && cam.v().is_finite() && (cam.u().length() - 1.0).abs() < 1e-6,
        "the camera basis must be unit vectors; did the basis stop normalising u = w × up?"
    );
}

#[test]
fn the_camera_basis_is_orthonormal_and_u_v_minus_w_is_right_handed() {
    // u = w × up, v = u × w: unit, perpendicular, and u × v = −w. So (u, v, w) with w
    // forward is left-handed, and (u, v, −w) — right, up, towards the eye — is right-handed,
    // like the world's (x, y, z) for a camera looking down −z. Tolerance 1e-6.
    let mut rng = common::Rng(1);
    for _ in 0..1000 {
        let d = rng.unit_vector().as_vec3();
        if d.cross(Vec3::Y).length() < 1e-3 {
            continue;
        }
        let cam = Camera::new(
            &CameraSettings {
                position: Vec3::ZERO,
                direction: d,
                up: Vec3::Y,
                vfov_degrees: 40.0,
            },
            8,
            8,
        )
        .unwrap();
        for (name, value) in [
            ("|u|", cam.u().length()),
            ("|v|", cam.v().length()),
            ("|w|", cam.w().length()),
        ] {
            assert!(
                (value - 1.0).abs() < 1e-6,
                "{name} = {value} for direction {d}"
            );
        }
        assert!(
            cam.u().dot(cam.v()).abs() < 1e-6
                && cam.u().dot(cam.w()).abs() < 1e-6
                && cam.v().dot(cam.w()).abs() < 1e-6,
            "u, v and w must be perpendicular: v = u × w, in that order"
        );
        assert!(
            (cam.u().cross(cam.v()) + cam.w()).length() < 1e-5,
            "u × v should be −w"
        );
        assert!(
            cam.v().dot(Vec3::Y) > 0.0,
            "v (the camera's true up) leans away from the up hint: with u = w × up and \
             v = u × w it leans the way up points, and swapping the operands of a cross \
             product flips its result — docs/ch01_rays.md, \"The camera, as the course gives \
             it\""
        );
    }
}

#[test]
fn every_primary_ray_is_unit_length_and_finite() {
    let cam = camera(90.0, 37, 23);
    for j in 0..23 {
        for i in 0..37 {
            for k in 0..4 {
                let r = cam.primary_ray(i, j, k);
                assert!(
                    r.dir().is_finite() && (r.dir().length() - 1.0).abs() < 1e-6,
                    "pixel ({i},{j}) sample {k}: {:?}",
                    r.dir()
                );
                assert_eq!(
                    r.origin(),
                    cam.position(),
                    "every primary ray starts at the eye (Camera::ray_at sets origin = position)"
                );
            }
        }
    }
}

#[test]
fn sub_pixel_samples_start_at_the_centre_and_cover_the_pixel_evenly() {
    assert_eq!(
        sample_offset(0).to_array(),
        [0.5, 0.5],
        "sample 0 must be the pixel centre"
    );
    // The R2 sequence is low-discrepancy: for n = 4 … 256 each quadrant of the pixel holds
    // n/4 samples, give or take one. (Independent random samples would typically be off by
    // √n / 2 · √3/2 ≈ 7 at n = 256.)
    for n in [4u32, 16, 64, 256] {
        let mut quadrants = [0i64; 4];
        for k in 0..n {
            let o = sample_offset(k);
            assert!(
                (0.0..1.0).contains(&o.x) && (0.0..1.0).contains(&o.y),
                "sample {k} = {o} leaves the pixel"
            );
            quadrants[usize::from(o.x >= 0.5) + 2 * usize::from(o.y >= 0.5)] += 1;
        }
        let spread = quadrants
            .iter()
            .map(|&q| (q - i64::from(n) / 4).abs())
            .max()
            .unwrap();
        assert!(
            spread <= 1,
            "{n} samples fall {quadrants:?} into the four quadrants"
        );
    }
}

#[test]
fn probe_pixel_rays_are_as_reviewed() {
    // The ray tree of three probe pixels, as `--explain` prints it. Reviewed by hand: the
    // camera is at (0, 1, 6) looking along −z (u = +x, v = +y) with a 45° vertical FOV at
    // 640×480, so h = tan 22.5° = 0.41421 and the half width is 4/3 of it, 0.55228.
    // - (320, 240) looks almost straight down −z; it lies on the 0° grid lines, so its colour
    //   is 0.35 · (d + 1)/2 = (0.175, 0.175, 0);
    // - (0, 0): s = −(1 − 1/640)·0.55228 = −0.55142, t = (1 − 1/480)·0.41421 = 0.41335, and
    //   (−0.55142, 0.41335, −1) / 1.21447 = (−0.4540, 0.3404, −0.8234); colour (d + 1)/2;
    // - the 4 samples of (639, 479) differ only in the fourth decimal (a pixel is 0.0017 wide).
    let mut text = String::new();
    for args in [
        &["--explain", "320,240"][..],
        &["--explain", "0,0"],
        &["--explain", "639,479", "--spp", "4"],
    ] {
        let (_, _, stdout) = render_chapter(EXE, "ch01_probe_rays", args);
        text.push_str(&format!("$ ch01_rays {}\n{stdout}\n", args.join(" ")));
    }
    crate::reviewed_snapshot!("ch01_probe_rays", text);
}
