//! The speed-against-error report: its quick mode runs, covers every knob, draws its plots,
//! and the binary writes whole files and refuses bad arguments.

/// An empty folder of this test's own under the target directory.
fn scratch_dir(test: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the test's scratch folder");
    dir
}
use whitted_tools::measure::report::{Size, run};

#[test]
fn the_quick_report_covers_every_knob() {
    let report = run(Size::QUICK);
    for section in [
        "## Termination: depth against weight",
        "### facing mirrors",
        "### inside a mirrored sphere (closed)",
        "### nested glass",
        "## Rays per pixel",
        "## Ray–sphere: stable against textbook",
        "## Where spawned rays start",
        "## Fresnel: exact against Schlick",
        "## A tree of boxes (chapter 8)",
        "## Dispersion: rgb against a spectrum (chapter 9)",
        "## Sampling: samplers and adaptive supersampling (chapter 10)",
        "## f32 against f64",
        "## What each chapter uses, and why",
    ] {
        assert!(
            report.markdown.contains(section),
            "the report lacks {section:?}"
        );
    }
    // A tree must change no pixel: every row of the chapter 8 table ends in 0.
    let trees = report
        .markdown
        .split("## A tree of boxes (chapter 8)")
        .nth(1)
        .and_then(|t| t.split("\n## ").next())
        .expect("the chapter 8 section");
    let rows: Vec<&str> = trees.lines().filter(|l| l.starts_with("| 3")).collect();
    assert_eq!(rows.len(), 6, "two counts × three trees: {trees}");
    for row in rows {
        assert!(row.ends_with("| 0 |"), "a tree changed pixels: {row}");
    }
    // One plot per termination scene, one for rays per pixel, one for dispersion, one for
    // the samplers, each a real picture.
    assert_eq!(
        report.figures.len(),
        6,
        "the report draws six plots: three termination scenes, rays per pixel, dispersion, \
         samplers"
    );
    for (name, pixmap) in &report.figures {
        assert!(
            report.markdown.contains(&format!("images/{name}")),
            "{name} is not shown in the report"
        );
        let ink = pixmap.pixels().iter().filter(|p| p.red() < 128).count();
        assert!(ink > 1000, "{name} is nearly blank");
    }
    // Every table has its Pareto front marked, and no error is NaN.
    assert!(
        report.markdown.contains('★'),
        "the report marks its Pareto fronts with ★"
    );
    assert!(
        !report.markdown.contains("NaN"),
        "no figure in the report may be NaN"
    );
}

#[test]
fn the_report_binary_writes_its_files_and_refuses_bad_arguments() {
    let exe = env!("CARGO_BIN_EXE_report");
    let dir = scratch_dir("report_binary");
    let out = dir.join("speed.md");
    let run = std::process::Command::new(exe)
        .args(["--quick", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(
        std::fs::read_to_string(&out)
            .unwrap()
            .starts_with("# Speed against error")
    );
    assert!(
        dir.join("images/report-spp.png").is_file(),
        "the report writes its plots into images/ beside the page"
    );
    for bad in [&["--frobnicate"][..], &["--out", "x.txt"], &["--out"]] {
        let run = std::process::Command::new(exe).args(bad).output().unwrap();
        assert_eq!(run.status.code(), Some(2), "{bad:?}");
        assert_eq!(
            String::from_utf8_lossy(&run.stderr).lines().count(),
            1,
            "{bad:?}: one line"
        );
    }
}
