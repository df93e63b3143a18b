//! Whole renders of every chapter's default scene: rays per second by kind, on one thread and
//! on all cores, and the image's error against the chapter's reference image (the one the
//! docs show and the tests compare with). It runs the chapter binaries themselves, so it
//! measures exactly what `cargo run --bin chNN_…` does.
//!
//!     cargo bench --bench chapters                 # release binaries, 5 runs each
//!     WHITTED_BIN_DIR=target/debug cargo bench --bench chapters   # the debug build, as typed
//!     WHITTED_BENCH_SIZE=1024x768 cargo bench --bench chapters    # the target size
//!
//! Times are the median of the runs of the render alone (the `seconds` of `--json`).
//!
//! **Old against new.** On a shared machine two runs of one binary can differ by a third, so
//! a change is judged by running the old and the new build in turn, on one thread:
//!
//!     cargo build --release && mkdir -p /tmp/old && cp target/release/ch0* /tmp/old/
//!     # … make the change …
//!     WHITTED_BASELINE_DIR=/tmp/old WHITTED_BENCH_SIZE=1024x768 WHITTED_BENCH_RUNS=9 \
//!         cargo bench --bench chapters
//!
//! prints, per chapter, the median and the minimum time of each, their ratios (above 1: the
//! new build is faster), and whether the new image is byte for byte the old one (else its
//! RMSE and largest difference against it).

use std::path::{Path, PathBuf};
use std::process::Command;

use whitted::metrics::image_error;
use whitted::output::Rgb8;

/// Chapters 1–7 of the course's list (`whitted::course::CHAPTERS`), each with its binary:
/// cargo builds them all into the folder chapter 1's is in.
fn chapters() -> Vec<(&'static str, PathBuf)> {
    let folder = Path::new(env!("CARGO_BIN_EXE_ch01_rays")).with_file_name("");
    (whitted::course::CHAPTERS[..7].iter())
        .map(|c| {
            let exe = format!("{}{}", c.name, std::env::consts::EXE_SUFFIX);
            (c.name, folder.join(exe))
        })
        .collect()
}

fn field(json: &str, key: &str) -> f64 {
    let start = json
        .find(&format!("\"{key}\":"))
        .map(|i| i + key.len() + 3)
        .unwrap_or(json.len());
    let rest = &json[start..];
    rest[..rest.find([',', '}']).unwrap_or(rest.len())]
        .trim()
        .parse()
        .unwrap_or(f64::NAN)
}

fn load(path: &Path) -> Option<Rgb8> {
    let img = image::open(path).ok()?.to_rgb8();
    Some(Rgb8 {
        width: img.width(),
        height: img.height(),
        bytes: img.into_raw(),
        nonfinite_pixels: 0,
    })
}

/// Runs `exe` once with `args` (plus `--json --quiet` and the output paths) and returns its
/// JSON summary.
fn run(exe: &Path, args: &[String], out: &Path, diagram: &Path) -> String {
    let run = Command::new(exe)
        .args(["--json", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(out)
        .arg("--diagram")
        .arg(diagram)
        .output()
        .expect("run the chapter");
    assert!(
        run.status.success(),
        "{}: {}",
        exe.display(),
        String::from_utf8_lossy(&run.stderr)
    );
    String::from_utf8_lossy(&run.stdout).into_owned()
}

fn main() {
    let runs: usize = std::env::var("WHITTED_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5)
        .max(1);
    let bin_dir = std::env::var_os("WHITTED_BIN_DIR").map(PathBuf::from);
    let size: Vec<String> = match std::env::var("WHITTED_BENCH_SIZE") {
        Ok(s) => {
            let (w, h) = s
                .split_once('x')
                .expect("WHITTED_BENCH_SIZE is WIDTHxHEIGHT, e.g. 1024x768");
            ["--width", w, "--height", h].map(String::from).to_vec()
        }
        Err(_) => Vec::new(),
    };
    let dir = std::env::temp_dir().join(format!("whitted-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let (out, diagram) = (dir.join("image.png"), dir.join("diagram.png"));
    if let Some(old_dir) = std::env::var_os("WHITTED_BASELINE_DIR").map(PathBuf::from) {
        compare(&old_dir, bin_dir.as_deref(), &size, runs, &dir);
        let _ = std::fs::remove_dir_all(&dir);
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!(
        "| chapter | threads | ms | M rays/s | primary | shadow | reflection | refraction | RMSE vs reference | max |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (name, exe) in chapters() {
        let exe = bin_dir
            .as_ref()
            .map_or_else(|| exe.clone(), |d| d.join(name));
        for threads in ["1", "0"] {
            let mut args = vec!["--threads".to_string(), threads.to_string()];
            args.extend_from_slice(&size);
            let mut samples: Vec<String> = (0..runs)
                .map(|_| run(&exe, &args, &out, &diagram))
                .collect();
            samples.sort_by(|a, b| field(a, "seconds").total_cmp(&field(b, "seconds")));
            let json = &samples[samples.len() / 2];
            let seconds = field(json, "seconds");
            let per_second = |key: &str| field(json, key) / seconds / 1e6;
            let error = match (
                load(&out),
                load(&root.join("docs/images").join(format!("{name}.png"))),
            ) {
                (Some(a), Some(b)) => image_error(&a, &b).map_or("— | —".to_string(), |e| {
                    format!("{:.2} | {}", e.rmse, e.max)
                }),
                _ => "— | —".into(),
            };
            println!(
                "| {name} | {} | {:.1} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {error} |",
                field(json, "threads"),
                seconds * 1e3,
                per_second("total"),
                per_second("primary"),
                per_second("shadow"),
                per_second("reflection"),
                per_second("refraction"),
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The old build (in `old_dir`) against the new one, run in turn on one thread.
fn compare(old_dir: &Path, new_dir: Option<&Path>, size: &[String], runs: usize, dir: &Path) {
    println!(
        "| chapter | old ms (median / min) | new ms (median / min) | speed-up (median / min) | new M rays/s (min) | image against the old |"
    );
    println!("|---|---:|---:|---:|---:|---|");
    let mut args = vec!["--threads".to_string(), "1".to_string()];
    args.extend_from_slice(size);
    for (name, exe) in chapters() {
        let new = new_dir.map_or_else(|| exe.clone(), |d| d.join(name));
        let old = old_dir.join(name);
        let (old_out, new_out) = (dir.join("old.png"), dir.join("new.png"));
        let diagram = dir.join("diagram.png");
        let (mut old_s, mut new_s, mut rays) = (Vec::new(), Vec::new(), 0.0);
        for _ in 0..runs {
            old_s.push(field(&run(&old, &args, &old_out, &diagram), "seconds"));
            let json = run(&new, &args, &new_out, &diagram);
            new_s.push(field(&json, "seconds"));
            rays = field(&json, "total");
        }
        let (old_min, new_min) = (
            old_s.iter().copied().fold(f64::INFINITY, f64::min),
            new_s.iter().copied().fold(f64::INFINITY, f64::min),
        );
        let (old_med, new_med) = (median(&mut old_s), median(&mut new_s));
        let image = match (load(&old_out), load(&new_out)) {
            (Some(a), Some(b)) if a.bytes == b.bytes => "identical".to_string(),
            (Some(a), Some(b)) => image_error(&b, &a).map_or("another size".into(), |e| {
                format!("differs: RMSE {:.3}, max {}", e.rmse, e.max)
            }),
            _ => "unreadable".into(),
        };
        println!(
            "| {name} | {:.1} / {:.1} | {:.1} / {:.1} | {:.3}× / {:.3}× | {:.2} | {image} |",
            old_med * 1e3,
            old_min * 1e3,
            new_med * 1e3,
            new_min * 1e3,
            old_med / new_med,
            old_min / new_min,
            rays / new_min / 1e6,
        );
    }
}

/// The middle value (the upper of the two middle ones for an even count); NaN for none.
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(f64::NAN)
}
