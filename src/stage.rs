//! The tracer grows by stages, one per chapter. A chapter binary names its stage; the stage
//! decides which `trace()` renders the image, which pixels are logged, and which diagram is
//! drawn. When a chapter adds a stage, the compiler lists every `match` to extend.

use tiny_skia::Pixmap;

use crate::camera::{self, Camera};
use crate::diagram;
use crate::intersection;
use crate::render::{Render, RenderOptions, compute_image};
use crate::scene::Scene;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Chapter 1: primary rays only; the image shows their directions.
    Rays,
    /// Chapter 2: the first hit; the image shows which object and how it faces the eye.
    Intersection,
}

impl Stage {
    /// Renders `scene` with this stage's `trace()`.
    pub fn render(self, scene: &Scene, camera: &Camera, options: &RenderOptions) -> Render {
        match self {
            Stage::Rays => compute_image(camera, options, camera::trace_direction),
            Stage::Intersection => compute_image(camera, options, |ray, ctx| {
                intersection::trace_first_hit(scene, ray, ctx)
            }),
        }
    }

    /// The pixels whose rays are logged: the probe first, then those the diagram shows.
    pub fn probes(self, camera: &Camera, probe: (u32, u32)) -> Vec<(u32, u32)> {
        let others: Vec<(u32, u32)> = match self {
            Stage::Rays => diagram::camera_fan::fan_rows(camera.height)
                .into_iter()
                .map(|y| (probe.0, y))
                .collect(),
            Stage::Intersection => diagram::section::row_columns(camera.width)
                .into_iter()
                .map(|x| (x, probe.1))
                .collect(),
        };
        let mut probes = vec![probe];
        for p in others {
            if !probes.contains(&p) {
                probes.push(p);
            }
        }
        probes
    }

    /// Draws the diagram from the probes' logs (the probe pixel first).
    pub fn diagram(self, scene: &Scene, camera: &Camera, render: &Render) -> Pixmap {
        match self {
            Stage::Rays => diagram::camera_fan::draw(camera, &render.probes),
            Stage::Intersection => diagram::section::draw(scene, camera, &render.probes),
        }
    }
}
