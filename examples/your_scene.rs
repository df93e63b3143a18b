//! Your own scene, with everything a chapter has: the image, the ray diagram, `--explain`,
//! `--json`, and the later chapters' options. Read docs/your_scene.md, then change
//! `my_scene` and run:
//!
//!     cargo run --example your_scene
//!     cargo run --example your_scene -- --explain 320,240 --max-depth 8

use std::process::ExitCode;

use whitted::Vec3;
use whitted::app::SceneFn::Fixed;
use whitted::app::{Chapter, Plain};
use whitted::camera::CameraSettings;
use whitted::cli::Frame;
use whitted::diagram;
use whitted::intersection::Shape;
use whitted::refraction::index;
use whitted::scene::{Material, Scene};
use whitted::tracer::TraceSettings;

// ANCHOR: my_scene
/// A glass ball and a mirror ball on a checkered floor, under one white light.
fn my_scene() -> Scene {
    let eye = Vec3::new(0.0, 1.6, 6.0);
    let camera = CameraSettings::look_at(eye, Vec3::new(0.0, 0.9, 0.0), 45.0);
    let sky = Vec3::new(0.62, 0.74, 0.92);
    let tiles = Material::matte(Vec3::splat(0.8)).checkered(Vec3::new(0.2, 0.3, 0.6), 1.0);
    Scene::new(camera, sky)
        .with("floor", Shape::plane(Vec3::ZERO, Vec3::Y), tiles)
        .with(
            "glass ball",
            Shape::sphere(Vec3::new(-1.1, 1.0, 0.0), 1.0),
            Material::dielectric(index::GLASS),
        )
        .with(
            "mirror ball",
            Shape::sphere(Vec3::new(1.4, 0.8, -1.2), 0.8),
            Material::mirror(Vec3::splat(0.85)),
        )
        .with_light(Vec3::new(-3.0, 6.0, 4.0), Vec3::ONE)
}
// ANCHOR_END: my_scene

// ANCHOR: main
fn main() -> ExitCode {
    let chapter = Chapter {
        name: "your_scene",
        // Chapter 6's options: --offset, --max-depth, --fresnel.
        number: 6,
        title: "a scene of your own",
        scenes: &[("mine", Fixed(my_scene))],
        // Glass needs depth: in, out, and a bounce or two after.
        settings: TraceSettings {
            max_depth: 6,
            ..TraceSettings::DEFAULT
        },
        // The pixel the diagram and --explain show by default (as a fraction of the width
        // and height): one on the glass ball.
        probe: (0.3, 0.55),
        leaves_out: &[],
        frame: Frame::VGA,
        diagram: diagram::REFLECTION_PATH,
        // The whole recursive trace() of chapters 5 and 6.
        own: Plain(|tracer, ray| tracer.trace_primary(ray)),
    };
    chapter.run()
}
// ANCHOR_END: main
