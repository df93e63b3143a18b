//! The command line every chapter binary shares: bad input gets a one-line reason and exit
//! status 2 (1 for a write failure), never a panic and never a file; the summary and its
//! JSON form; output independent of the number of threads.

mod common;

use std::path::Path;
use std::sync::LazyLock;

use common::{run_chapter, run_into, scratch_dir};
use whitted::app::{Chapter, Own};

// The chapters' programs, read as library data: each `chapter()` is what its binary runs,
// so the tests can ask a chapter how it reads a command line without starting a process.
#[allow(dead_code)]
#[path = "../chapters/ch01_rays.rs"]
mod ch01;
#[allow(dead_code)]
#[path = "../chapters/ch02_intersection.rs"]
mod ch02;
#[allow(dead_code)]
#[path = "../chapters/ch03_shading.rs"]
mod ch03;
#[allow(dead_code)]
#[path = "../chapters/ch04_shadows.rs"]
mod ch04;
#[allow(dead_code)]
#[path = "../chapters/ch05_reflection.rs"]
mod ch05;
#[allow(dead_code)]
#[path = "../chapters/ch06_refraction.rs"]
mod ch06;
#[allow(dead_code)]
#[path = "../chapters/ch07_termination.rs"]
mod ch07;
#[allow(dead_code)]
#[path = "../chapters/ch08_acceleration.rs"]
mod ch08;
#[allow(dead_code)]
#[path = "../chapters/ch09_dispersion.rs"]
mod ch09;
#[allow(dead_code)]
#[path = "../chapters/ch10_sampling.rs"]
mod ch10;
#[allow(dead_code)]
#[path = "../chapters/ch11_card.rs"]
mod ch11;
#[allow(dead_code)]
#[path = "../chapters/ch12_whitted1980.rs"]
mod ch12;

/// The chapters' binaries, in the course's order (`whitted::course::CHAPTERS`): cargo
/// builds them all into one folder, the one chapter 1's is in.
static CHAPTERS: LazyLock<Vec<&'static str>> = LazyLock::new(|| {
    let folder = Path::new(env!("CARGO_BIN_EXE_ch01_rays")).with_file_name("");
    (whitted::course::CHAPTERS.iter())
        .map(|c| {
            let exe = folder.join(format!("{}{}", c.name, std::env::consts::EXE_SUFFIX));
            &*Box::leak(exe.to_string_lossy().into_owned().into_boxed_str())
        })
        .collect()
});

/// The options every chapter takes (`--scene` where it has several scenes).
const COMMON: [&str; 11] = [
    "--width",
    "--height",
    "--spp",
    "--out",
    "--diagram",
    "--explain",
    "--scene",
    "--threads",
    "--json",
    "--quiet",
    "--help",
];

/// Runs with outputs in `dir` plus `args`; returns (status, stdout, stderr).
fn run_in(exe: &str, dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let run = run_into(exe, dir, args);
    (
        run.status.code(),
        String::from_utf8_lossy(&run.stdout).into(),
        String::from_utf8_lossy(&run.stderr).into(),
    )
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn bad_arguments_get_one_line_exit_2_and_no_file() {
    let cases: &[&[&str]] = &[
        &["--width", "0"],
        &["--height", "0"],
        &["--width", "-640"],
        &["--width", "wide"],
        &["--height", "4.5"],
        &["--width", "100000"],
        &["--width", "16384", "--height", "16384"],
        &["--spp", "0"],
        &["--spp", "many"],
        &["--explain", "640,10", "--width", "640"],
        &["--explain", "10,480", "--height", "480"],
        &["--explain", "10"],
        &["--explain", "-1,5"],
        &["--threads", "-1"],
        &["--frobnicate"],
        &["--max-depth", "-1"],
        &["--max-depth", "5000"],
        &["--min-weight", "2"],
        &["--json=yes"],
        &["--offset", "sideways"],
        &["--scene", "nowhere"],
        &["--fresnel", "guess"],
        &["--width"],
        &["--spp", "2", "--spp", "2"],
        &["picture.png"],
    ];
    for &exe in CHAPTERS.iter() {
        for args in cases {
            let dir = scratch_dir("bad_arguments");
            let (code, stdout, stderr) = run_in(exe, &dir, args);
            assert_eq!(code, Some(2), "{args:?} should exit 2; stderr: {stderr}");
            assert_eq!(
                stderr.lines().count(),
                1,
                "{args:?}: expected a one-line reason, got:\n{stderr}"
            );
            assert!(
                stderr.contains("--help"),
                "{args:?}: the reason should point at --help: {stderr}"
            );
            assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
            assert!(stdout.is_empty(), "{args:?} printed on stdout: {stdout}");
            assert!(
                files_in(&dir).is_empty(),
                "{args:?} left files behind: {:?}",
                files_in(&dir)
            );
        }
    }
}

/// Every later option, the chapter it arrives in and the last chapter that takes it.
const LATER_OPTIONS: [(&[&str], usize, usize); 18] = [
    (&["--offset", "bound"], 4, 12),
    (&["--max-depth", "3"], 5, 12),
    (&["--fresnel", "exact"], 6, 10),
    (&["--min-weight", "0.01"], 7, 12),
    (&["--material-stop", "off"], 7, 10),
    (&["--bvh", "midpoint"], 8, 12),
    (&["--count", "5"], 8, 8),
    (&["--dispersion", "rgb"], 9, 9),
    (&["--wavelengths", "4"], 9, 9),
    (&["--material", "bk7"], 9, 9),
    (&["--sampler", "jitter"], 10, 11),
    (&["--seed", "3"], 10, 11),
    (&["--light-samples", "2"], 10, 10),
    (&["--aperture", "0.1"], 10, 11),
    (&["--focus-distance", "4"], 10, 11),
    (&["--filter", "tent"], 10, 10),
    (&["--faithful"], 11, 11),
    (&["--model", "workbook"], 12, 12),
];

/// `chapter` (number `n`) takes each later option from the chapter it arrives in to the
/// last that uses it, refuses it elsewhere with a line saying where it arrives, and takes
/// `--scene underwater` in chapter 6 only.
fn check_later_options<O: Own>(n: usize, chapter: Chapter<O>) {
    let parse = |args: &[&str]| chapter.parse(args.iter().map(std::ffi::OsString::from));
    for (args, arrives, until) in LATER_OPTIONS {
        match parse(args) {
            Ok(_) if (arrives..=until).contains(&n) => {}
            Err(reason) if (arrives..=until).contains(&n) => {
                panic!("ch{n:02} should accept {args:?}: {reason}")
            }
            Ok(_) => panic!("ch{n:02} should refuse {args:?}: it is not used there"),
            Err(reason) => assert!(
                reason.contains("is not used by") && !reason.contains('\n'),
                "ch{n:02} refuses {args:?} with {reason:?}: it should say where it arrives"
            ),
        }
    }
    let underwater = parse(&["--scene", "underwater"]);
    assert_eq!(underwater.is_ok(), n == 6, "ch{n:02} --scene underwater");
}

#[test]
fn an_option_a_chapter_does_not_use_is_rejected_not_ignored() {
    // --offset arrives in chapter 4, --max-depth in 5, --fresnel in 6, --min-weight in 7,
    // --bvh and --count in 8, --dispersion, --wavelengths and --material in 9, the sampling
    // options in 10, --faithful in 11, --model in 12; before that each is an error naming
    // where it arrives. --count belongs to chapter 8's field of spheres only, the
    // dispersion options to chapter 9's glass, and chapter 11's card has no glass, no area
    // light to sample many times and no filter; chapters refuse what they leave out,
    // saying so. --scene only where a chapter has more than one scene (chapter 6). Each
    // chapter's own declaration (its `chapter()`) is asked in-process; one refusal per
    // chapter is run end to end: exit status 2, one line, no file.
    check_later_options(1, ch01::chapter());
    check_later_options(2, ch02::chapter());
    check_later_options(3, ch03::chapter());
    check_later_options(4, ch04::chapter());
    check_later_options(5, ch05::chapter());
    check_later_options(6, ch06::chapter());
    check_later_options(7, ch07::chapter());
    check_later_options(8, ch08::chapter());
    check_later_options(9, ch09::chapter());
    check_later_options(10, ch10::chapter());
    check_later_options(11, ch11::chapter());
    check_later_options(12, ch12::chapter());
    for (k, exe) in CHAPTERS.iter().enumerate() {
        // An option the chapter does not take: the next chapter's, or chapter 11's for 12.
        let refused = if k == 11 {
            &["--faithful"][..]
        } else {
            &["--model", "paper"]
        };
        let dir = scratch_dir("unused_option");
        let (code, _, stderr) = run_in(exe, &dir, &[&["--quiet"][..], refused].concat());
        assert_eq!(code, Some(2), "ch{:02} should reject {refused:?}", k + 1);
        assert!(
            stderr.contains("is not used by") && stderr.lines().count() == 1,
            "{stderr}"
        );
        assert!(
            files_in(&dir).is_empty(),
            "a rejected option must leave no file behind"
        );
    }
}

#[test]
fn an_output_folder_that_is_missing_or_unwritable_is_an_argument_error() {
    // /proc/self is a folder nobody can create files in, not even root (tests may run as
    // root, for whom file permissions are no obstacle).
    for &exe in CHAPTERS.iter() {
        for (case, expected) in [
            ("missing", "does not exist"),
            ("unwritable", "cannot write"),
        ] {
            let dir = scratch_dir(&format!("{case}_folder"));
            let target = match case {
                "missing" => dir.join("no/such/folder/image.png"),
                _ => "/proc/self/image.png".into(),
            };
            let run = run_chapter(
                exe,
                &[
                    "--out",
                    target.to_str().unwrap(),
                    "--diagram",
                    dir.join("d.png").to_str().unwrap(),
                ],
            );
            let stderr = String::from_utf8_lossy(&run.stderr);
            assert_eq!(run.status.code(), Some(2), "{case} folder: {stderr}");
            assert!(
                stderr.contains(expected) && stderr.lines().count() == 1,
                "{case} folder: {stderr}"
            );
            assert!(
                files_in(&dir).is_empty(),
                "{case} folder: left behind {:?}",
                files_in(&dir)
            );
        }
    }
}

#[test]
fn help_lists_the_options_this_chapter_uses_and_exits_0() {
    for &exe in CHAPTERS.iter() {
        let run = run_chapter(exe, &["--help"]);
        let text = String::from_utf8_lossy(&run.stdout);
        assert_eq!(run.status.code(), Some(0), "--help must succeed (exit 0)");
        for option in COMMON.iter().filter(|o| !["--scene", "--help"].contains(o)) {
            assert!(
                text.contains(option),
                "--help should list {option}:\n{text}"
            );
        }
        let chapter: u32 = exe
            .rsplit("ch")
            .next()
            .and_then(|s| s.get(..2))
            .and_then(|s| s.parse().ok())
            .expect("chNN in the name");
        // A shared option is not listed before the chapter that brings it, and is listed
        // by that chapter (whether a later one leaves it out is its own: chapter 11's card
        // has no glass, so no --fresnel, which tests/ch11_card.rs checks).
        for flag in ["--offset", "--max-depth", "--fresnel", "--min-weight"] {
            let arrives = whitted::course::bringing(flag)
                .expect("a shared option")
                .number;
            if chapter <= arrives {
                assert_eq!(
                    text.contains(flag),
                    chapter == arrives,
                    "{exe}: {flag} arrives in chapter {arrives}: listed there, not before"
                );
            }
        }
    }
}

/// The value of `"key":` in a flat JSON object, as text (enough for these checks).
fn json_field<'a>(json: &'a str, key: &str) -> &'a str {
    let start = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("no \"{key}\" in {json}"))
        + key.len()
        + 3;
    let rest = &json[start..];
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    &rest[..end]
}

#[test]
fn json_summary_counts_one_primary_ray_per_sample() {
    // 64 × 48 pixels × 3 samples = 9216 primary rays, and nothing else in chapters 1–3.
    for exe in &CHAPTERS[..3] {
        let dir = scratch_dir("json_summary");
        let (code, stdout, stderr) = run_in(
            exe,
            &dir,
            &[
                "--width", "64", "--height", "48", "--spp", "3", "--json", "--quiet",
            ],
        );
        assert_eq!(code, Some(0), "{stderr}");
        assert!(
            stderr.is_empty(),
            "--quiet should keep stderr empty: {stderr}"
        );
        let json = stdout.trim();
        assert_eq!(
            json.lines().count(),
            1,
            "one JSON object on one line: {json}"
        );
        for (key, want) in [
            ("width", "64"),
            ("height", "48"),
            ("spp", "3"),
            ("primary", "9216"),
            ("shadow", "0"),
            ("reflection", "0"),
            ("refraction", "0"),
            ("total", "9216"),
            ("max_depth_reached", "0"),
            ("nonfinite_pixels", "0"),
            // The diagram's label checks (the labels test reads them in-process).
            ("on_marks", "0"),
            ("cut", "0"),
            ("diagram_legend_undrawn", "[]"),
        ] {
            assert_eq!(json_field(json, key), want, "{key} in {json}");
        }
        for key in ["chapter", "seconds", "image", "diagram", "on_lines"] {
            json_field(json, key);
        }
        assert_eq!(
            files_in(&dir),
            ["diagram.png", "image.png"],
            "exactly the two outputs, no temporary files"
        );
    }
}

#[test]
fn json_summary_adds_shadow_rays_from_chapter_4() {
    // Still 9216 primary rays; shadow rays come on top (at most one per light per sample,
    // two lights here), and the total is their sum.
    let dir = scratch_dir("json_summary_shadows");
    let (code, stdout, stderr) = run_in(
        CHAPTERS[3],
        &dir,
        &[
            "--width", "64", "--height", "48", "--spp", "3", "--json", "--quiet",
        ],
    );
    assert_eq!(code, Some(0), "{stderr}");
    let json = stdout.trim();
    let field = |k: &str| {
        json_field(json, k)
            .parse::<u64>()
            .unwrap_or_else(|_| panic!("{k} in {json}"))
    };
    assert_eq!(
        field("primary"),
        9216,
        "one primary ray per pixel and sample: 96×96 pixels"
    );
    let shadow = field("shadow");
    assert!(
        shadow > 0 && shadow <= 2 * 9216,
        "shadow rays {shadow}: between 1 and 2 per primary ray"
    );
    assert_eq!(
        field("total"),
        9216 + shadow,
        "the total is primary plus shadow rays in chapter 4"
    );
    assert_eq!(
        (
            field("reflection"),
            field("refraction"),
            field("acne_pixels"),
            field("max_depth_reached")
        ),
        (0, 0, 0, 0),
        "chapter 4 traces no reflected or refracted rays"
    );
}

#[test]
fn the_summary_line_names_size_rays_and_speed() {
    let dir = scratch_dir("summary_line");
    let (code, _, stderr) = run_in(CHAPTERS[1], &dir, &["--width", "32", "--height", "24"]);
    assert_eq!(code, Some(0), "a small render must succeed");
    let line = stderr.lines().next().unwrap_or_default();
    for part in [
        "32×24",
        "1 ray/pixel",
        "768 primary",
        "768 total",
        "M rays/s",
        "0 non-finite",
    ] {
        assert!(line.contains(part), "summary line lacks {part:?}: {line}");
    }
    assert!(
        stderr.contains("image.png") && stderr.contains("diagram.png"),
        "it should say where the files are: {stderr}"
    );
}

/// `chapter`'s render at 97×61, 2 rays per pixel, is the same on 1, 2, 3 threads and one
/// per core: every pixel's bits, the ray counts, and the probe pixels' logs (what the
/// diagram is drawn from).
fn check_threads<O: Own>(n: usize, chapter: Chapter<O>) {
    let render = |threads: &str| {
        let args = [
            "--width",
            "97",
            "--height",
            "61",
            "--spp",
            "2",
            "--threads",
            threads,
        ];
        let r = (chapter.render(args.map(std::ffi::OsString::from)))
            .unwrap_or_else(|e| panic!("ch{n:02} renders: {e}"))
            .render;
        let bits: Vec<[u32; 3]> = r
            .pixels
            .iter()
            .map(|p| p.to_array().map(f32::to_bits))
            .collect();
        (bits, format!("{:?}", r.counts), format!("{:?}", r.probes))
    };
    let one = render("1");
    for threads in ["2", "3", "0"] {
        let other = render(threads);
        assert!(
            one.0 == other.0,
            "ch{n:02}: the pixels differ between --threads 1 and {threads}"
        );
        assert_eq!(
            one.1, other.1,
            "ch{n:02}: the ray counts differ between --threads 1 and {threads}"
        );
        assert!(
            one.2 == other.2,
            "ch{n:02}: the probe pixels' rays differ between --threads 1 and {threads}"
        );
    }
}

#[test]
fn output_bytes_do_not_depend_on_the_number_of_threads() {
    // In-process, as each chapter's binary renders (its own `chapter()`); the images the
    // binaries write are compared with the references in tests/pictures.rs.
    check_threads(1, ch01::chapter());
    check_threads(2, ch02::chapter());
    check_threads(3, ch03::chapter());
    check_threads(4, ch04::chapter());
    check_threads(5, ch05::chapter());
    check_threads(6, ch06::chapter());
    check_threads(7, ch07::chapter());
    check_threads(8, ch08::chapter());
    check_threads(9, ch09::chapter());
    check_threads(10, ch10::chapter());
    check_threads(11, ch11::chapter());
    check_threads(12, ch12::chapter());
}

#[test]
fn default_names_carry_the_scene_and_the_settings_and_the_diagram_follows_the_image() {
    // Two runs with other settings must not write over each other's pictures: the default
    // name carries the scene (when not the first) and every setting the command line
    // changed, and the diagram goes beside the image unless --diagram names it.
    let dir = scratch_dir("default_names");
    let run = |exe: &str, args: &[&str]| {
        let out = std::process::Command::new(exe)
            .args(["--width", "8", "--height", "6", "--quiet"])
            .args(args)
            .current_dir(&dir)
            .output()
            .expect("run the chapter");
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(CHAPTERS[5], &[]);
    run(CHAPTERS[5], &["--scene", "underwater"]);
    run(CHAPTERS[3], &["--offset", "none", "--spp", "2"]);
    run(CHAPTERS[4], &["--max-depth", "3"]); // the chapter's own default: no suffix
    // Chapter 12: the model, and the offset only where it is not the model's own. A
    // chapter's own options (the model) are named after the shared settings.
    run(CHAPTERS[11], &["--model", "workbook"]);
    run(CHAPTERS[11], &["--model", "workbook", "--offset", "fixed"]);
    assert_eq!(
        files_in(&dir.join("out")),
        [
            "ch04_shadows-offset-none-spp-2-diagram.png",
            "ch04_shadows-offset-none-spp-2.png",
            "ch05_reflection-diagram.png",
            "ch05_reflection.png",
            "ch06_refraction-diagram.png",
            "ch06_refraction-underwater-diagram.png",
            "ch06_refraction-underwater.png",
            "ch06_refraction.png",
            "ch12_whitted1980-offset-fixed-workbook-diagram.png",
            "ch12_whitted1980-offset-fixed-workbook.png",
            "ch12_whitted1980-workbook-diagram.png",
            "ch12_whitted1980-workbook.png",
        ],
        "the default names should follow the scene and the settings"
    );
    std::fs::create_dir_all(dir.join("mine")).unwrap();
    run(CHAPTERS[1], &["--out", "mine/picture.png"]);
    assert_eq!(
        files_in(&dir.join("mine")),
        ["picture-diagram.png", "picture.png"],
        "without --diagram, the diagram goes beside --out"
    );
}

#[test]
fn the_your_scene_example_runs_with_the_full_command_line() {
    // docs/your_scene.md promises that `cargo run --example your_scene` works like a
    // chapter. `cargo test` builds the examples beside the test binaries, in
    // target/<profile>/examples.
    let exe = std::env::current_exe()
        .expect("the test binary's path")
        .parent()
        .and_then(Path::parent)
        .map(|profile| profile.join("examples").join("your_scene"))
        .expect("target/<profile>/examples");
    if !exe.exists() {
        // A filtered run (`cargo test --test cli`) does not build the examples: build it.
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let built = std::process::Command::new(cargo)
            .args(["build", "--example", "your_scene"])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("run cargo build --example your_scene");
        assert!(built.success(), "cargo build --example your_scene failed");
    }
    let dir = scratch_dir("your_scene");
    let (code, stdout, stderr) = run_in(
        exe.to_str().unwrap(),
        &dir,
        &[
            "--width",
            "64",
            "--height",
            "48",
            "--explain",
            "19,26",
            "--quiet",
        ],
    );
    assert_eq!(code, Some(0), "the example should run: {stderr}");
    // What the page shows holds only while the scene is the page's (changing it is the
    // page's exercise).
    let pages = common::your_scene_is_the_pages();
    if !pages {
        eprintln!(
            "your_scene: my_scene is yours now (it differs from docs/your_scene.md's), so its \
             pictures and ray tree are not compared with the page's"
        );
    }
    assert!(
        !pages || stdout.contains("hit \"glass ball\""),
        "--explain of pixel (19, 26) should follow the ray into the glass ball:\n{stdout}"
    );
    assert_eq!(
        files_in(&dir),
        ["diagram.png", "image.png"],
        "the example writes its image and diagram where --out and --diagram say"
    );
    // At its default size, the pictures docs/your_scene.md shows are what it makes.
    let full = scratch_dir("your_scene_full");
    let (code, _, stderr) = run_in(exe.to_str().unwrap(), &full, &["--quiet"]);
    assert_eq!(
        code,
        Some(0),
        "the example should run at its default size: {stderr}"
    );
    for (file, reference) in [
        ("image.png", "your_scene"),
        ("diagram.png", "your_scene-diagram"),
    ] {
        if pages {
            common::assert_matches_reference(&full.join(file), reference, common::IMAGE_TOLERANCE);
        }
    }
}

/// How a test asks one chapter for its diagram (`figure_of` with that chapter).
type Draw = fn(&[&str]) -> whitted::diagram::Figure;

/// A chapter's diagram for a command line, drawn in-process (`Chapter::figure`).
fn figure_of<O: Own>(chapter: Chapter<O>, args: &[&str]) -> whitted::diagram::Figure {
    let args = args.iter().map(std::ffi::OsString::from);
    chapter
        .figure(args)
        .unwrap_or_else(|e| panic!("{}: {e}", chapter.name))
}

#[test]
fn the_diagram_drawn_from_the_probe_rows_alone_is_the_binarys() {
    // `Chapter::figure` traces only the rows that hold a probe pixel. That gives the full
    // run's diagram only if rows are independent (each row's pixel rule starts afresh): here
    // the binary's diagram and the in-process one must be the same bytes, for chapter 12's
    // adaptive supersampling (whose rule remembers the corners of the pixel to its left) and
    // chapter 7's tree of rays.
    let runs: [(&str, usize, Draw, &[&str]); 2] = [
        (
            "ch12_whitted1980 --adaptive 0.05",
            11,
            |a| figure_of(ch12::chapter(), a),
            &["--adaptive", "0.05"],
        ),
        (
            "ch07_termination --scene nested_glass",
            6,
            |a| figure_of(ch07::chapter(), a),
            &["--scene", "nested_glass"],
        ),
    ];
    let small = ["--width", "320", "--height", "240"];
    for (name, k, draw, args) in runs {
        let args = &[&small[..], args].concat();
        let dir = scratch_dir(&format!("probe_rows_{k}"));
        let (code, _, stderr) = run_in(CHAPTERS[k], &dir, args);
        assert_eq!(code, Some(0), "{name}: {stderr}");
        let figure = draw(args);
        let binary = image::open(dir.join("diagram.png")).expect("the binary's diagram");
        assert!(
            binary.to_rgb8().into_raw() == whitted::diagram::rgb_bytes(&figure.pixmap),
            "{name}: the diagram drawn from the probe rows alone differs from the full run's: \
             probe_rows_only traced other rows than the probes', or a row's rays depend on \
             another row's (src/render/ must keep rows independent)"
        );
    }
}

#[test]
fn diagram_labels_never_sit_on_each_other_or_on_a_dot() {
    // Labels are placed when a diagram is finished, clear of every label, reserved area,
    // dot and line drawn (docs: workbook/diagram/labels.rs). A label on another label or on a dot
    // is unreadable, so there must be none; a line through a label is drawn under its white
    // halo and allowed, but counted, and the counts are a snapshot so a change shows. And
    // every legend entry names something the diagram drew (its colour and dash).
    //
    // Each diagram is the one the binary draws for that command line, at the chapter's
    // default size: `Chapter::figure` traces only the rows holding the probe pixels, which
    // give the same probe rays as the whole image (rows are independent), so the 23
    // diagrams cost well under a second each instead of a render each.
    let runs: [(&str, Draw, &[&str]); 23] = [
        ("ch01_rays", |a| figure_of(ch01::chapter(), a), &[]),
        ("ch02_intersection", |a| figure_of(ch02::chapter(), a), &[]),
        ("ch03_shading", |a| figure_of(ch03::chapter(), a), &[]),
        ("ch04_shadows", |a| figure_of(ch04::chapter(), a), &[]),
        ("ch05_reflection", |a| figure_of(ch05::chapter(), a), &[]),
        ("ch06_refraction", |a| figure_of(ch06::chapter(), a), &[]),
        (
            "ch06_refraction --scene underwater",
            |a| figure_of(ch06::chapter(), a),
            &["--scene", "underwater"],
        ),
        ("ch07_termination", |a| figure_of(ch07::chapter(), a), &[]),
        (
            "ch07_termination --scene closed",
            |a| figure_of(ch07::chapter(), a),
            &["--scene", "closed"],
        ),
        ("ch08_acceleration", |a| figure_of(ch08::chapter(), a), &[]),
        (
            "ch08_acceleration --scene mesh",
            |a| figure_of(ch08::chapter(), a),
            &["--scene", "mesh"],
        ),
        (
            "ch07_termination --scene nested_glass",
            |a| figure_of(ch07::chapter(), a),
            &["--scene", "nested_glass"],
        ),
        ("ch09_dispersion", |a| figure_of(ch09::chapter(), a), &[]),
        (
            "ch09_dispersion --dispersion off",
            |a| figure_of(ch09::chapter(), a),
            &["--dispersion", "off"],
        ),
        // More wavelengths than the table has rows for: it must still fit the figure.
        (
            "ch09_dispersion --wavelengths 32",
            |a| figure_of(ch09::chapter(), a),
            &["--wavelengths", "32"],
        ),
        (
            "ch09_dispersion --wavelengths 1024",
            |a| figure_of(ch09::chapter(), a),
            // At 80 pixels a row: 1024 rays per pixel through the prism cost 2.7 s for the
            // default's 640-pixel probe row, and the table is what this run checks.
            &["--width", "80", "--height", "60", "--wavelengths", "1024"],
        ),
        (
            "ch09_dispersion --scene ball",
            |a| figure_of(ch09::chapter(), a),
            &["--scene", "ball"],
        ),
        ("ch10_sampling", |a| figure_of(ch10::chapter(), a), &[]),
        (
            "ch10_sampling --spp 4 --aperture 0.3",
            |a| figure_of(ch10::chapter(), a),
            &["--spp", "4", "--aperture", "0.3"],
        ),
        ("ch11_card", |a| figure_of(ch11::chapter(), a), &[]),
        (
            "ch11_card --faithful",
            |a| figure_of(ch11::chapter(), a),
            &["--faithful"],
        ),
        ("ch12_whitted1980", |a| figure_of(ch12::chapter(), a), &[]),
        (
            "ch12_whitted1980 --model workbook",
            |a| figure_of(ch12::chapter(), a),
            &["--model", "workbook"],
        ),
    ];
    let mut table = String::from("run: labels with a line through them\n");
    let mut styles = String::from("run: ray-coloured styles drawn but not in the legend\n");
    // Drawn side by side (rayon keeps their order), each on one thread, checked in order.
    use rayon::prelude::*;
    let figures: Vec<_> = (runs.par_iter())
        .map(|&(_, draw, args)| draw(&[&["--threads", "1"][..], args].concat()))
        .collect();
    for ((name, _, _), figure) in runs.iter().zip(figures) {
        assert_eq!(
            figure.labels_on_marks, 0,
            "{name}: a diagram label sits on another label or a dot; the label placement in \
             workbook/diagram/labels.rs found no clear spot among the offsets its caller gave"
        );
        assert_eq!(
            figure.texts_cut, 0,
            "{name}: a text of the diagram runs past its edge (a table longer than the figure?): \
             what is cut off cannot be read, and nothing says it is missing"
        );
        table.push_str(&format!("{name}: {}\n", figure.labels_on_lines));
        assert!(
            figure.legend_undrawn.is_empty(),
            "{name}: the diagram's legend explains styles it never drew: {:?}",
            figure.legend_undrawn
        );
        let unexplained: Vec<String> = figure
            .unexplained
            .iter()
            .map(|s| format!("{s:?}"))
            .collect();
        styles.push_str(&format!("{name}: [{}]\n", unexplained.join(",")));
    }
    crate::reviewed_snapshot!("diagram_labels_on_lines", table);
    // The other way round, ray-coloured styles drawn that the legend does not show: each
    // reviewed, and each is labelled where it is drawn instead (ch01: the field-of-view arc
    // and the probe's pixel centre; ch03: light 1's L1 and R1; ch07: the tree's edges,
    // drawn in the colour of the node they lead to, whose dot the legend shows, and dashed
    // where the × entry says the branch was cut). A new one shows here.
    crate::reviewed_snapshot!("diagram_styles_not_in_the_legend", styles);
}

#[test]
fn the_course_list_names_each_chapter_and_where_each_option_arrives() {
    // whitted::course::CHAPTERS is the one list of chapters. Each binary's --help lists the
    // options it takes; the list must say where every one that is not common to all
    // arrives (for the "arrives in" messages): in the first chapter that takes it
    // (adaptive sampling arrives in chapter 10; chapter 12 takes it too). And it names
    // nothing that no chapter takes.
    let taken: Vec<(u32, Vec<String>)> = (whitted::course::CHAPTERS.iter())
        .zip(CHAPTERS.iter())
        .map(|(entry, exe)| {
            let (code, help, _) = run_in(exe, &scratch_dir("course-help"), &["--help"]);
            assert_eq!(code, Some(0), "{} --help", entry.name);
            let flags = (help.lines())
                .filter_map(|l| l.trim_start().strip_prefix("--"))
                .map(|l| format!("--{}", l.split_whitespace().next().unwrap_or("")))
                .filter(|f| !COMMON.contains(&f.as_str()))
                .collect();
            (entry.number, flags)
        })
        .collect();
    for (number, flags) in &taken {
        for flag in flags {
            let first = taken.iter().find(|(_, f)| f.contains(flag)).map(|c| c.0);
            let listed = whitted::course::bringing(flag).map(|c| c.number);
            assert_eq!(
                listed, first,
                "chapter {number} takes {flag}: whitted::course::CHAPTERS says it arrives in \
                 chapter {listed:?}, but the first chapter that takes it is {first:?}"
            );
        }
    }
    for entry in &whitted::course::CHAPTERS {
        for flag in entry.brings {
            assert!(
                taken.iter().any(|(_, f)| f.iter().any(|g| g == flag)),
                "whitted::course::CHAPTERS says chapter {} brings {flag}, which no chapter takes",
                entry.number
            );
        }
    }
}

#[test]
fn each_chapter_program_is_its_entry_in_the_course_list() {
    // The programs tests/cli.rs reads as library data are the course's chapters, in order.
    let programs = [
        (ch01::chapter().number, ch01::chapter().name),
        (ch02::chapter().number, ch02::chapter().name),
        (ch03::chapter().number, ch03::chapter().name),
        (ch04::chapter().number, ch04::chapter().name),
        (ch05::chapter().number, ch05::chapter().name),
        (ch06::chapter().number, ch06::chapter().name),
        (ch07::chapter().number, ch07::chapter().name),
        (ch08::chapter().number, ch08::chapter().name),
        (ch09::chapter().number, ch09::chapter().name),
        (ch10::chapter().number, ch10::chapter().name),
        (ch11::chapter().number, ch11::chapter().name),
        (ch12::chapter().number, ch12::chapter().name),
    ];
    for ((number, name), entry) in programs.iter().zip(&whitted::course::CHAPTERS) {
        assert_eq!(
            (*number, *name),
            (entry.number, entry.name),
            "chapter {} of whitted::course::CHAPTERS is {}, but its program says it is \
             chapter {number}, {name}",
            entry.number,
            entry.name
        );
    }
}

#[test]
fn cargo_toml_builds_one_binary_per_chapter_of_the_course() {
    // Cargo.toml's [[bin]] entries, in order, are the course's chapters: name and program.
    let toml = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
        .expect("Cargo.toml");
    let bins: Vec<(String, String)> = toml
        .split("[[bin]]")
        .skip(1)
        .map(|entry| {
            let value = |key: &str| {
                (entry.lines())
                    .find_map(|l| l.trim().strip_prefix(key))
                    .and_then(|v| v.trim().strip_prefix('='))
                    .map(|v| v.trim().trim_matches('"').to_string())
                    .unwrap_or_default()
            };
            (value("name"), value("path"))
        })
        .collect();
    let course: Vec<(String, String)> = (whitted::course::CHAPTERS.iter())
        .map(|c| (c.name.to_string(), format!("chapters/{}.rs", c.name)))
        .collect();
    assert_eq!(
        bins, course,
        "Cargo.toml's [[bin]] entries must be the chapters of whitted::course::CHAPTERS, in \
         order, each built from chapters/NAME.rs"
    );
}
