//! Whole renders of every chapter's default scene: rays per second by kind, on one thread and
//! on all cores, and the image's error against the chapter's reference image (the one the
//! docs show and the tests compare with). It runs the chapter binaries themselves, so it
//! measures exactly what `cargo run --bin chNN_…` does.
//!
//!     cargo bench --bench chapters                 # release binaries, 5 runs each
//!     WHITTED_BIN_DIR=target/debug cargo bench --bench chapters   # the debug build, as typed
//!
//! Times are the median of the runs of the render alone (the `seconds` of `--json`).

use std::path::{Path, PathBuf};
use std::process::Command;

use whitted::metrics::image_error;
use whitted::output::Rgb8;

const CHAPTERS: [(&str, &str); 7] = [
    ("ch01_rays", env!("CARGO_BIN_EXE_ch01_rays")),
    ("ch02_intersection", env!("CARGO_BIN_EXE_ch02_intersection")),
    ("ch03_shading", env!("CARGO_BIN_EXE_ch03_shading")),
    ("ch04_shadows", env!("CARGO_BIN_EXE_ch04_shadows")),
    ("ch05_reflection", env!("CARGO_BIN_EXE_ch05_reflection")),
    ("ch06_refraction", env!("CARGO_BIN_EXE_ch06_refraction")),
    ("ch07_termination", env!("CARGO_BIN_EXE_ch07_termination")),
];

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

fn main() {
    let runs: usize = std::env::var("WHITTED_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let bin_dir = std::env::var_os("WHITTED_BIN_DIR").map(PathBuf::from);
    let dir = std::env::temp_dir().join(format!("whitted-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let (out, diagram) = (dir.join("image.png"), dir.join("diagram.png"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!(
        "| chapter | threads | ms | M rays/s | primary | shadow | reflection | refraction | RMSE vs reference | max |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (name, exe) in CHAPTERS {
        let exe = bin_dir
            .as_ref()
            .map_or_else(|| PathBuf::from(exe), |d| d.join(name));
        for threads in ["1", "0"] {
            let mut samples = Vec::new();
            for _ in 0..runs.max(1) {
                let run = Command::new(&exe)
                    .args(["--json", "--quiet", "--threads", threads, "--out"])
                    .arg(&out)
                    .arg("--diagram")
                    .arg(&diagram)
                    .output()
                    .expect("run the chapter");
                assert!(
                    run.status.success(),
                    "{name}: {}",
                    String::from_utf8_lossy(&run.stderr)
                );
                samples.push(String::from_utf8_lossy(&run.stdout).into_owned());
            }
            samples.sort_by(|a, b| field(a, "seconds").total_cmp(&field(b, "seconds")));
            let json = &samples[samples.len() / 2];
            let seconds = field(json, "seconds");
            let per_second = |key: &str| field(json, key) / seconds / 1e6;
            let error = match (
                load(&out),
                load(&root.join("docs/images").join(format!("{name}.png"))),
            ) {
                (Some(a), Some(b)) => image_error(&a, &b)
                    .map_or("—".to_string(), |e| format!("{:.2} | {}", e.rmse, e.max)),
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
