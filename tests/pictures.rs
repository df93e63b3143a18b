//! Every chapter's reference images, in one file that `cargo test` runs after every
//! chapter's own tests. Cargo runs the test files one by one in the order of their names
//! (`ch01_rays` … `ch12_whitted1980`, `cli`, `docs`, `exercises`, then this one), and stops
//! at the first file that fails: so a change that breaks an idea fails first in the
//! chapter's known-answer tests, whose message names the idea, and only then here, where a
//! picture can only say that it changed. A picture that differs while a chapter's own test
//! fails follows from that failure: mend that first, and bless nothing.
//!
//! The images are compared pixel by pixel with the committed `docs/images/*.png` (the ones
//! the pages show), within the tolerance `tests/common/mod.rs` explains.

mod common;

use common::{IMAGE_TOLERANCE, References, render_chapter};
use whitted::cli::beside;

const CH01: &str = env!("CARGO_BIN_EXE_ch01_rays");
const CH02: &str = env!("CARGO_BIN_EXE_ch02_intersection");
const CH03: &str = env!("CARGO_BIN_EXE_ch03_shading");
const CH04: &str = env!("CARGO_BIN_EXE_ch04_shadows");
const CH05: &str = env!("CARGO_BIN_EXE_ch05_reflection");
const CH06: &str = env!("CARGO_BIN_EXE_ch06_refraction");
const CH07: &str = env!("CARGO_BIN_EXE_ch07_termination");
const CH08: &str = env!("CARGO_BIN_EXE_ch08_acceleration");
const CH09: &str = env!("CARGO_BIN_EXE_ch09_dispersion");
const CH10: &str = env!("CARGO_BIN_EXE_ch10_sampling");
const CH11: &str = env!("CARGO_BIN_EXE_ch11_card");
const CH12: &str = env!("CARGO_BIN_EXE_ch12_whitted1980");

#[test]
fn ch01_image_and_diagram_match_the_references() {
    // The default run of the chapter, exactly as `cargo run --bin ch01_rays` makes it.
    let (out, diagram, _) = render_chapter(CH01, "ch01_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch01_rays", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch01_rays-diagram", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch02_image_and_diagram_match_the_references() {
    let (out, diagram, _) = render_chapter(CH02, "ch02_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch02_intersection", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch02_intersection-diagram", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch03_image_and_diagram_match_the_references() {
    let (out, diagram, _) = render_chapter(CH03, "ch03_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch03_shading", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch03_shading-diagram", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch04_images_and_diagram_match_the_references() {
    let (out, diagram, _) = render_chapter(CH04, "ch04_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch04_shadows", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch04_shadows-diagram", IMAGE_TOLERANCE);
    let (naive, _, _) = render_chapter(CH04, "ch04_images_naive", &["--offset", "none"]);
    refs.check(&naive, "ch04_shadows-naive", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch05_image_and_diagram_match_the_references() {
    let (out, diagram, _) = render_chapter(CH05, "ch05_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch05_reflection", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch05_reflection-diagram", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch06_images_and_diagrams_match_the_references() {
    let (out, diagram, _) = render_chapter(CH06, "ch06_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch06_refraction", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch06_refraction-diagram", IMAGE_TOLERANCE);
    let (out, diagram, _) =
        render_chapter(CH06, "ch06_images_underwater", &["--scene", "underwater"]);
    refs.check(&out, "ch06_refraction-underwater", IMAGE_TOLERANCE);
    refs.check(
        &diagram,
        "ch06_refraction-underwater-diagram",
        IMAGE_TOLERANCE,
    );
    refs.finish();
}

#[test]
fn ch07_images_diagrams_and_heat_maps_match_the_references() {
    let (out, diagram, _) = render_chapter(CH07, "ch07_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch07_termination", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch07_termination-diagram", IMAGE_TOLERANCE);
    refs.check(
        &beside(&out, "depth"),
        "ch07_termination-depth",
        IMAGE_TOLERANCE,
    );
    refs.check(
        &beside(&out, "rays"),
        "ch07_termination-rays",
        IMAGE_TOLERANCE,
    );
    refs.finish();
}

#[test]
fn ch07_closed_and_nested_glass_images_match_the_references() {
    let mut refs = References::default();
    // The other two scenes at 320×240, as the page shows them (each of their rays costs as
    // much as the corridor's: 2.7 s and 0.9 s of a test run at 640×480).
    for scene in ["closed", "nested_glass"] {
        let args = ["--scene", scene, "--width", "320", "--height", "240"];
        let (out, diagram, _) = render_chapter(CH07, &format!("ch07_images_{scene}"), &args);
        refs.check(&out, &format!("ch07_termination-{scene}"), IMAGE_TOLERANCE);
        refs.check(
            &beside(&out, "rays"),
            &format!("ch07_termination-{scene}-rays"),
            IMAGE_TOLERANCE,
        );
        // The closed scene's probe tree is the corridor's chain again; nested glass branches.
        if scene == "nested_glass" {
            refs.check(
                &diagram,
                "ch07_termination-nested_glass-diagram",
                IMAGE_TOLERANCE,
            );
        }
    }
    refs.finish();
}

#[test]
fn ch08_image_diagram_and_heat_map_match_the_references() {
    let (out, diagram, _) = render_chapter(CH08, "ch08_images", &[]);
    let mut refs = References::default();
    refs.check(&out, "ch08_acceleration", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch08_acceleration-diagram", IMAGE_TOLERANCE);
    let nodes = out.with_file_name("image-nodes.png");
    refs.check(&nodes, "ch08_acceleration-nodes", IMAGE_TOLERANCE);
    let (out, _, _) = render_chapter(CH08, "ch08_images_mesh", &["--scene", "mesh"]);
    refs.check(&out, "ch08_acceleration-mesh", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch09_images_and_diagram_match_the_references() {
    // At 320×240 (the default 640×480 takes seconds per mode on two cores).
    let small = ["--width", "320", "--height", "240"];
    let mut refs = References::default();
    let (out, diagram, _) = render_chapter(CH09, "ch09_images", &small);
    refs.check(&out, "ch09_dispersion", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch09_dispersion-diagram", IMAGE_TOLERANCE);
    let rgb = [&small[..], &["--dispersion", "rgb"]].concat();
    let (out, diagram, _) = render_chapter(CH09, "ch09_images_rgb", &rgb);
    refs.check(&out, "ch09_dispersion-rgb", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch09_dispersion-rgb-diagram", IMAGE_TOLERANCE);
    let ball = [&small[..], &["--scene", "ball"]].concat();
    let (out, _, _) = render_chapter(CH09, "ch09_images_ball", &ball);
    refs.check(&out, "ch09_dispersion-ball", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch10_images_and_diagram_match_the_references() {
    // At 320×240: the default (one ray per pixel, 16 points of each area light), and 16 rays
    // per pixel through a lens of aperture 0.3 focused on the middle sphere, each ray lit
    // from one point of each light (docs/ch10_lens.md: as good as 16 points per ray, for
    // a tenth of the time).
    let small = ["--width", "320", "--height", "240"];
    let mut refs = References::default();
    let (out, diagram, _) = render_chapter(CH10, "ch10_images", &small);
    refs.check(&out, "ch10_sampling", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch10_sampling-diagram", IMAGE_TOLERANCE);
    let lens = [
        &small[..],
        &["--spp", "16", "--aperture", "0.3", "--light-samples", "1"],
    ]
    .concat();
    let (out, _, _) = render_chapter(CH10, "ch10_images_lens", &lens);
    refs.check(&out, "ch10_sampling-lens", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch11_images_and_diagram_match_the_references() {
    // At 256×256 with 16 rays per pixel: the default, its diagram, and --faithful.
    let small = ["--width", "256", "--height", "256", "--spp", "16"];
    let mut refs = References::default();
    let (out, diagram, _) = render_chapter(CH11, "ch11_images", &small);
    refs.check(&out, "ch11_card", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch11_card-diagram", IMAGE_TOLERANCE);
    let faithful = [&small[..], &["--faithful"]].concat();
    let (out, _, _) = render_chapter(CH11, "ch11_images_faithful", &faithful);
    refs.check(&out, "ch11_card-faithful", IMAGE_TOLERANCE);
    refs.finish();
}

#[test]
fn ch12_images_and_diagrams_match_the_references() {
    // At 320×240: the paper's model with its diagram, and the workbook's.
    let small = ["--width", "320", "--height", "240"];
    let mut refs = References::default();
    let (out, diagram, json) =
        render_chapter(CH12, "ch12_images", &[&small[..], &["--json"]].concat());
    assert!(
        json.contains("\"model\":\"paper\""),
        "the summary names the model: {json}"
    );
    refs.check(&out, "ch12_whitted1980", IMAGE_TOLERANCE);
    refs.check(&diagram, "ch12_whitted1980-diagram", IMAGE_TOLERANCE);
    let workbook = [&small[..], &["--model", "workbook"]].concat();
    let (out, diagram, _) = render_chapter(CH12, "ch12_images_workbook", &workbook);
    refs.check(&out, "ch12_whitted1980-workbook", IMAGE_TOLERANCE);
    refs.check(
        &diagram,
        "ch12_whitted1980-workbook-diagram",
        IMAGE_TOLERANCE,
    );
    refs.finish();
}
