//! Helpers shared by the chapter tests: running a chapter binary, comparing an image with
//! its committed reference, and a small deterministic random number generator.
#![allow(dead_code)] // each test file uses a different part

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs a chapter binary (built by Cargo for the integration tests) with `args`.
pub fn run_chapter(exe: &str, args: &[&str]) -> Output {
    Command::new(exe)
        .args(args)
        .env_remove("CLICOLOR_FORCE")
        .output()
        .unwrap_or_else(|e| panic!("could not start {exe}: {e}"))
}

/// Runs a chapter quietly with its image and diagram written into a fresh scratch folder,
/// plus `args`; checks that it succeeded. Returns (image path, diagram path, stdout).
pub fn render_chapter(exe: &str, test: &str, args: &[&str]) -> (PathBuf, PathBuf, String) {
    let dir = scratch_dir(test);
    let mut all = vec!["--quiet"];
    all.extend_from_slice(args);
    let run = run_into(exe, &dir, &all);
    assert!(
        run.status.success(),
        "{exe} {args:?} failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    (
        dir.join("image.png"),
        dir.join("diagram.png"),
        String::from_utf8_lossy(&run.stdout).into_owned(),
    )
}

/// Runs a chapter with `--out DIR/image.png --diagram DIR/diagram.png` and then `args`.
pub fn run_into(exe: &str, dir: &Path, args: &[&str]) -> Output {
    let (out, diagram) = (dir.join("image.png"), dir.join("diagram.png"));
    let mut all = vec![
        "--out",
        out.to_str().unwrap(),
        "--diagram",
        diagram.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    run_chapter(exe, &all)
}

/// Runs `exe` with `args` (the image sent to `out`) and checks that it refuses them as the
/// workbook's contract says: exit status 2, one line on stderr that says `says`, and no
/// file written.
pub fn assert_refused(exe: &str, out: &Path, args: &[&str], says: &str) {
    let all = [&["--out", out.to_str().unwrap()][..], args].concat();
    let run = run_chapter(exe, &all);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(
        run.status.code(),
        Some(2),
        "{args:?} must be refused: {err}"
    );
    assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
    assert!(
        err.contains(says),
        "{args:?}: the reason should say {says:?}: {err}"
    );
    assert!(!out.exists(), "{args:?}: nothing may be written");
}

/// A fresh, empty folder for one test's output files.
pub fn scratch_dir(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the test's scratch folder");
    dir
}

/// How far an image may drift from its reference before the test fails, and why.
///
/// Default (docs/numerics.md, "Comparing images with a tolerance"): each channel within 2
/// of 255 everywhere, except at most 0.1 % of pixels.
/// - ±2 levels: a one-ulp difference in `powf`, `tan`, `asin` between platforms' maths
///   libraries, or an f32 constant folded at compile time, moves a colour by far less than
///   one 8-bit level, but can round it to the neighbouring level.
/// - 0.1 % outliers: a ray that grazes a silhouette can flip from hit to miss under the same
///   one-ulp change and change a pixel completely; a few such pixels in an image are
///   expected, not thousands (docs/numerics.md, "Comparing images with a tolerance").
///
/// A real change to the tracer — a different formula, a moved object, a wrong normal —
/// changes thousands of pixels by far more, and fails.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    pub per_channel: u8,
    pub outlier_fraction: f64,
}

pub const IMAGE_TOLERANCE: Tolerance = Tolerance {
    per_channel: 2,
    outlier_fraction: 0.001,
};

fn reference_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/images")
        .join(format!("{name}.png"))
}

fn failure_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("image-diffs");
    let _ = std::fs::create_dir_all(&dir);
    dir
}

/// Compares the PNG at `actual` with `docs/images/<name>.png`, pixel by pixel, within
/// `tol`. On failure it writes `<name>-actual.png` and `<name>-diff.png` (changed pixels in
/// red over a faded reference) and says where they are.
///
/// With `WHITTED_BLESS=1` it copies `actual` over the reference instead: do that only after
/// looking at the new image and the diff, and say in the commit why it changed.
pub fn assert_matches_reference(actual: &Path, name: &str, tol: Tolerance) {
    if let Err(failure) = compare_with_reference(actual, name, tol) {
        panic!("{failure}");
    }
}

/// Several images compared with their references, all of them, before the test fails: so
/// that a change shows every picture it touched, not just the first. `check` each, then
/// `finish`, which fails with every difference found.
#[derive(Default)]
pub struct References {
    failures: Vec<String>,
}

impl References {
    pub fn check(&mut self, actual: &Path, name: &str, tol: Tolerance) {
        if let Err(failure) = compare_with_reference(actual, name, tol) {
            self.failures.push(failure);
        }
    }

    pub fn finish(self) {
        if !self.failures.is_empty() {
            panic!(
                "{} of the images differ from their references. First: did a chapter's own \
                 test fail too? (`cargo test` stops at the first file that fails, and runs \
                 this one after every chapter's; `cargo test --no-fail-fast` lists every \
                 failure.) If one did, mend that first: these pictures follow from it, and \
                 blessing them would hide it.\n\n{}",
                self.failures.len(),
                self.failures.join("\n\n")
            );
        }
    }
}

/// [`assert_matches_reference`]'s comparison: `Err` with the message (and the diff image
/// written) when `actual` is not within `tol` of the reference.
fn compare_with_reference(actual: &Path, name: &str, tol: Tolerance) -> Result<(), String> {
    let reference = reference_path(name);
    if std::env::var_os("WHITTED_BLESS").is_some_and(|v| v == "1") {
        std::fs::copy(actual, &reference).expect("bless: copy the new image over the reference");
        eprintln!("blessed {}", reference.display());
        return Ok(());
    }
    let got = image::open(actual)
        .unwrap_or_else(|e| panic!("cannot read the image under test {}: {e}", actual.display()))
        .to_rgb8();
    let want = match image::open(&reference) {
        Ok(i) => i.to_rgb8(),
        Err(e) => panic!(
            "no reference image {} ({e}). If this is a new chapter, look at {} and, if it is \
             right, run `WHITTED_BLESS=1 cargo test` to make it the reference.",
            reference.display(),
            actual.display()
        ),
    };
    if got.dimensions() != want.dimensions() {
        return Err(format!(
            "{name}: the image is {:?} but the reference {} is {:?}",
            got.dimensions(),
            reference.display(),
            want.dimensions()
        ));
    }
    let mut diff = image::RgbImage::new(got.width(), got.height());
    let (mut outliers, mut worst) = (0usize, 0u8);
    for (x, y, g) in got.enumerate_pixels() {
        let w = want.get_pixel(x, y);
        let d = (0..3).map(|c| g[c].abs_diff(w[c])).max().unwrap_or(0);
        worst = worst.max(d);
        let faded = |c: u8| 255 - (255 - c) / 4;
        diff.put_pixel(x, y, image::Rgb([faded(w[0]), faded(w[1]), faded(w[2])]));
        if d > tol.per_channel {
            outliers += 1;
            diff.put_pixel(x, y, image::Rgb([255, 0, 0]));
        }
    }
    let allowed = (tol.outlier_fraction * (got.width() * got.height()) as f64) as usize;
    if outliers > allowed {
        let dir = failure_dir();
        let (actual_copy, diff_path) = (
            dir.join(format!("{name}-actual.png")),
            dir.join(format!("{name}-diff.png")),
        );
        let _ = std::fs::copy(actual, &actual_copy);
        let _ = diff.save(&diff_path);
        return Err(format!(
            "{name}: {outliers} pixels differ from the reference by more than {} levels \
             (at most {allowed} may; the largest difference is {worst}).\n  reference: {}\n  \
             this run:  {}\n  diff:      {} (changed pixels in red)\nIf every chapter's own \
             test passes and the change is intended, look at both, then run \
             `WHITTED_BLESS=1 cargo test` and say in the commit why the picture changed.",
            tol.per_channel,
            reference.display(),
            actual_copy.display(),
            diff_path.display()
        ));
    }
    Ok(())
}

/// SplitMix64: a tiny, fixed-seed generator, so property tests see the same cases on every
/// run and every machine.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A uniformly distributed unit vector.
    pub fn unit_vector(&mut self) -> glam::DVec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, std::f64::consts::TAU);
        let s = (1.0 - z * z).sqrt();
        glam::DVec3::new(s * phi.cos(), s * phi.sin(), z)
    }
}

/// Two mirrors facing each other, at z = 0 and z = 10, seen along −z from between them.
/// Each returns the constant `a` (its ambient term; no lights, no diffuse) and reflects `ρ`:
/// the closed-form scene of chapters 5 and 7.
pub fn facing_mirrors(a: f32, rho: f32) -> whitted::scene::Scene {
    use whitted::Vec3;
    use whitted::intersection::Shape;
    use whitted::scene::{Material, Scene};
    let m = Material {
        ambient: a,
        diffuse: 0.0,
        specular: 0.0,
        reflectance: Vec3::splat(rho),
        ..Material::matte(Vec3::ONE)
    };
    Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 45.0),
        Vec3::ZERO,
    )
    .with("near", Shape::plane(Vec3::ZERO, Vec3::Z), m)
    .with("far", Shape::plane(Vec3::new(0.0, 0.0, 10.0), -Vec3::Z), m)
}

/// A matte unit ball at the origin (k_r = k_t = 0), seen from z = 5: the surface that gives
/// a reflected or refracted ray nothing (chapters 5 and 7).
pub fn matte_ball() -> whitted::scene::Scene {
    use whitted::Vec3;
    use whitted::intersection::Shape;
    use whitted::scene::{Material, Scene};
    Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 45.0),
        Vec3::ZERO,
    )
    .with(
        "ball",
        Shape::sphere(Vec3::ZERO, 1.0),
        Material::matte(Vec3::ONE),
    )
}

/// Traces one primary ray through `scene` with `settings`, as `compute_image` would (the
/// recursive `trace` of chapters 5–7): its colour, and the log that counted its rays
/// (keeping them too when `keep` is true).
pub fn trace_ray(
    scene: &whitted::scene::Scene,
    ray: &whitted::ray::Ray,
    settings: whitted::tracer::TraceSettings,
    keep: bool,
) -> (whitted::Vec3, whitted::raylog::TraceLog) {
    let mut tracer = whitted::tracer::Tracer::new(scene, settings).fresh(keep);
    let color = tracer.trace_primary(ray);
    (color, tracer.log)
}

/// Whether `examples/your_scene.rs`'s `my_scene` is still the one docs/your_scene.md quotes
/// and shows. Changing it is the page's exercise: then the page's pictures and its ray
/// tree are not the example's to match, and the tests that hold the example to them say so
/// and skip that part. In CI (`CI` set) a difference is a failure instead: there the
/// example must be the page's.
pub fn your_scene_is_the_pages() -> bool {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let source = std::fs::read_to_string(root.join("examples/your_scene.rs")).unwrap_or_default();
    let page = std::fs::read_to_string(root.join("docs/your_scene.md")).unwrap_or_default();
    let between = |text: &str, start: &str, end: &str| -> Vec<String> {
        text.lines()
            .skip_while(|l| l.trim() != start)
            .skip(1)
            .take_while(|l| l.trim() != end)
            .map(|l| l.trim().to_string())
            .collect()
    };
    let code = between(&source, "// ANCHOR: my_scene", "// ANCHOR_END: my_scene");
    let quoted = between(
        &page,
        "<!-- quote: examples/your_scene.rs:my_scene -->",
        "```",
    );
    // The quote's first line is its fence.
    let same = quoted.get(1..).is_some_and(|q| q == code.as_slice());
    if !same && std::env::var_os("CI").is_some() {
        panic!(
            "examples/your_scene.rs's my_scene differs from the one docs/your_scene.md quotes: \
             in the repository they must be the same (the page shows its pictures)"
        );
    }
    same
}

/// A matte white unit ball at the origin (diffuse 0.9, no highlight) with no ambient light
/// and no lights yet, seen from straight above; and the point 10 units from its top,
/// (0, 1, 0), at 60° from the normal there, where a test puts its light (n·l = cos 60°).
/// The ray of [`straight_down`] hits the top.
pub fn unlit_ball() -> (whitted::scene::Scene, whitted::Vec3) {
    use whitted::Vec3;
    let towards = Vec3::new(60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0);
    let mut scene = whitted::scene::Scene::new(
        whitted::camera::CameraSettings::look_at(Vec3::new(0.0, 5.0, 0.01), Vec3::ZERO, 45.0),
        Vec3::ZERO,
    )
    .with(
        "ball",
        whitted::intersection::Shape::sphere(Vec3::ZERO, 1.0),
        whitted::scene::Material::matte(Vec3::ONE),
    );
    scene.ambient = Vec3::ZERO;
    (scene, Vec3::Y + 10.0 * towards)
}

/// The ray from (0, 5, 0) straight down onto the top of [`unlit_ball`]'s ball.
pub fn straight_down() -> whitted::ray::Ray {
    whitted::ray::Ray::new(whitted::Vec3::new(0.0, 5.0, 0.0), whitted::Vec3::NEG_Y).expect("a ray")
}

/// `insta::assert_snapshot!(name, value)` for a snapshot whose content was reviewed, with
/// [`before_snapshot`]'s words first when it changed.
#[macro_export]
macro_rules! reviewed_snapshot {
    ($name:literal, $value:expr) => {{
        let reviewed = $value;
        $crate::common::before_snapshot($name, &reviewed);
        insta::assert_snapshot!($name, reviewed);
    }};
}

/// Says in words what a changed reviewed snapshot means, before insta prints the
/// difference and how to accept it ([`reviewed_snapshot!`] calls it).
/// A snapshot holds what a chapter prints (a probe's ray tree, a table of errors); it
/// changes when the code does, rightly or not, and only the chapter's known-answer tests
/// can say which. So when one of them failed too, that failure is the one to read, and
/// accepting the snapshot would hide the mistake.
pub fn before_snapshot(name: &str, new: &str) {
    let file = format!("{}__{name}.snap", env!("CARGO_CRATE_NAME"));
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(&file);
    let Ok(old) = std::fs::read_to_string(&path) else {
        return; // a new snapshot: insta says so itself
    };
    // The reviewed text follows the header between the two `---` lines.
    let body = old
        .strip_prefix("---\n")
        .and_then(|rest| rest.split_once("\n---\n"))
        .map_or(old.as_str(), |(_, body)| body);
    if body.trim_end() != new.trim_end() {
        eprintln!(
            "The reviewed snapshot `{name}` (tests/snapshots/{file}) changed: the difference \
             follows. If another test of this chapter failed as well, read that one first: it \
             names the idea that broke, this difference follows from it, and accepting the \
             snapshot would hide the mistake. Accept it (`cargo insta review`, or rename the \
             .snap.new file over it) only when every other test passes and the change is \
             what you meant.\n"
        );
    }
}

/// The lab's blanks in `src/` (docs/lab.md): each one's chapter, function and file, in
/// chapter order. Empty when the lab is not under way.
#[allow(dead_code)]
pub fn lab_blanks() -> Vec<(u32, String, String)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(&root.join("src"), &mut files);
    let mut blanks = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        for (at, _) in text.match_indices("todo!(\"lab: chapter ") {
            let rest = &text[at + "todo!(\"lab: chapter ".len()..];
            let chapter = rest.split(',').next().and_then(|n| n.parse().ok());
            let name = rest.split('`').nth(1).unwrap_or("?").to_string();
            let shown = file
                .strip_prefix(root)
                .unwrap_or(&file)
                .display()
                .to_string();
            if let Some(chapter) = chapter {
                blanks.push((chapter, name, shown));
            }
        }
    }
    blanks.sort();
    blanks
}
