//! The parser's own unit tests (the binaries' behaviour is tested in `tests/cli.rs`).

use super::*;

fn run(args: &[&str]) -> Result<Command, String> {
    let chapter = ChapterCli {
        name: "ch02_intersection",
        number: 2,
        title: "",
        leaves_out: &[],
        scenes: &["three_spheres"],
        settings: &TraceSettings::DEFAULT,
        frame: super::Frame::VGA,
    };
    parse(&chapter, &mut plain(), args.iter().map(OsString::from))
}

#[test]
fn defaults_are_the_documented_ones() {
    let Ok(Command::Run(o)) = run(&[]) else {
        panic!("no arguments must parse")
    };
    assert_eq!((o.width, o.height, o.spp, o.threads), (640, 480, 1, 0));
    assert_eq!(o.out, PathBuf::from("out/ch02_intersection.png"));
    assert_eq!(
        o.diagram,
        PathBuf::from("out/ch02_intersection-diagram.png")
    );
}

#[test]
fn both_value_forms_parse() {
    let Ok(Command::Run(o)) = run(&["--width=320", "--height", "200", "--explain", "3,4"]) else {
        panic!()
    };
    assert_eq!((o.width, o.height, o.explain), (320, 200, Some((3, 4))));
}

#[test]
fn explain_is_checked_against_the_final_size_whatever_the_order() {
    assert!(run(&["--explain", "100,10", "--width", "100"]).is_err());
    assert!(run(&["--explain", "99,10", "--width", "100"]).is_ok());
}

#[test]
fn every_error_is_one_line() {
    for args in [
        &["--width", "0"][..],
        &["--width", "-3"],
        &["--width", "abc"],
        &["--width", "99999999999999999999999"],
        &["--spp", "0"],
        &["--max-depth", "3"],
        &["--min-weight", "0.1"],
        &["--offset", "none"],
        &["--fresnel", "exact"],
        &["--scene", "other"],
        &["--bogus"],
        &["--json=1"],
        &["--out", "x.jpg"],
        &["--out", "a.png", "--diagram", "a.png"],
        &["--width", "16384", "--height", "16384"],
        &["--width"],
        &["--spp", "2", "--spp", "3"],
        &["stray"],
    ] {
        let e = run(args).expect_err(&format!("{args:?} must be rejected"));
        assert!(!e.contains('\n'), "{args:?}: {e}");
    }
}

#[test]
fn an_option_followed_by_another_option_is_missing_its_value() {
    // `--width --quiet` used to take "--quiet" as the width and say it is not a number; the
    // student forgot the number, and the message should say so.
    let e = run(&["--width", "--quiet"]).expect_err("--width without a number");
    assert!(
        e.contains("--width needs a value"),
        "the message should name the option that lacks its value: {e}"
    );
}

/// Chapter 6's command line as its binary declares it (depth 6, two scenes).
fn ch06() -> ChapterCli<'static> {
    const SETTINGS: TraceSettings = TraceSettings {
        max_depth: 6,
        ..TraceSettings::DEFAULT
    };
    ChapterCli {
        name: "ch06_refraction",
        number: 6,
        title: "refraction",
        // Leaves out --offset, to show that --help then leaves it out too.
        leaves_out: &[Opt::Offset],
        scenes: &["glass", "underwater"],
        settings: &SETTINGS,
        frame: super::Frame::VGA,
    }
}

/// A chapter with nothing of its own but its trace.
fn plain() -> crate::app::Plain {
    crate::app::Plain(|t, r| t.trace_primary(r))
}

#[test]
fn help_shows_each_later_option_with_the_chapters_default() {
    // The defaults come from the chapter's settings, so a chapter that changes its depth
    // shows its own depth, not a global one.
    let chapter = ch06();
    let text = help(&chapter, &plain());
    for line in [
        "--max-depth N      deepest recursion (reflections and refractions) (default 6)",
        "--fresnel F        how glass splits reflection and refraction: exact, schlick (default exact)",
        "--scene NAME       glass, underwater (default glass)",
    ] {
        assert!(
            text.contains(line),
            "--help should have the line {line:?}:\n{text}"
        );
    }
    assert!(
        !text.contains("--offset"),
        "--help must not list an option the chapter does not accept:\n{text}"
    );
}

#[test]
fn a_changed_fresnel_names_the_default_files() {
    // The default image name carries every changed setting by its name, so `--fresnel
    // schlick` must not overwrite the exact render.
    let chapter = ch06();
    let args = ["--fresnel", "schlick"].map(std::ffi::OsString::from);
    let Ok(Command::Run(o)) = parse(&chapter, &mut plain(), args) else {
        panic!("--fresnel schlick should parse");
    };
    assert_eq!(
        o.out,
        std::path::PathBuf::from("out/ch06_refraction-schlick.png")
    );
}
