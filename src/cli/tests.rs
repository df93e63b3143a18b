//! The parser's own unit tests (the binaries' behaviour is tested in `tests/cli.rs`).

use super::*;

fn run(args: &[&str]) -> Result<Command, String> {
    let chapter = ChapterCli {
        name: "ch02_intersection",
        title: "",
        accepts: &[],
        scenes: &["three_spheres"],
        settings: &TraceSettings::DEFAULT,
    };
    parse(&chapter, args.iter().map(OsString::from))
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
