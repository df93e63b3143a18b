//! `cargo run --release -p whitted-tools --bin report` — measures speed against error across the workbook
//! and writes `docs/speed-vs-error.md` with its plots in `docs/images/`.
//!
//!     cargo run --release -p whitted-tools --bin report              # about six minutes on 2 cores
//!     cargo run --release -p whitted-tools --bin report -- --quick   # seconds; what the tests run
//!     cargo run --release -p whitted-tools --bin report -- --out /tmp/report.md

use std::path::PathBuf;
use std::process::ExitCode;

use whitted_tools::measure::report::{Size, run};

fn main() -> ExitCode {
    let mut size = Size::FULL;
    let mut out = PathBuf::from("docs/speed-vs-error.md");
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--quick" => size = Size::QUICK,
            "--out" => match args.next() {
                Some(p) if p.ends_with(".md") => out = PathBuf::from(p),
                _ => {
                    eprintln!("report: --out needs a file name ending in .md (see --help)");
                    return ExitCode::from(2);
                }
            },
            "-h" | "--help" => {
                println!(
                    "Usage: cargo run --release -p whitted-tools --bin report -- [--quick] [--out PATH.md]\n\nWrites the speed-against-error report (default docs/speed-vs-error.md) and its plots\nin an images/ folder beside it. --quick: a small run in seconds."
                );
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("report: unknown argument \"{other}\" (see --help)");
                return ExitCode::from(2);
            }
        }
    }
    let dir = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map_or(PathBuf::from("."), PathBuf::from);
    let images = dir.join("images");
    if !dir.is_dir() || std::fs::create_dir_all(&images).is_err() {
        eprintln!("report: cannot write into {} (see --help)", dir.display());
        return ExitCode::from(2);
    }
    let report = run(size);
    for (name, pixmap) in &report.figures {
        if let Err(e) = whitted::diagram::write(pixmap, &images.join(name)) {
            eprintln!(
                "report: could not write {}: {e}",
                images.join(name).display()
            );
            return ExitCode::FAILURE;
        }
    }
    let tmp = out.with_extension("md.tmp");
    if let Err(e) = std::fs::write(&tmp, &report.markdown).and_then(|_| std::fs::rename(&tmp, &out))
    {
        let _ = std::fs::remove_file(&tmp);
        eprintln!("report: could not write {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    eprintln!(
        "report: wrote {} and {} plots in {}",
        out.display(),
        report.figures.len(),
        images.display()
    );
    ExitCode::SUCCESS
}
