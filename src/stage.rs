//! The tracer grows by stages, one per chapter. A chapter binary names its stage; the stage
//! decides which `trace()` renders the image, which pixels are logged, and which diagram is
//! drawn. When a chapter adds a stage, the compiler lists every `match` to extend.

use tiny_skia::Pixmap;

use crate::camera::{self, Camera};
use crate::diagram;
use crate::intersection;
use crate::render::{Render, RenderOptions, compute_image};
use crate::scene::Scene;
use crate::shading;
use crate::shadows::OffsetPolicy;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Chapter 1: primary rays only; the image shows their directions.
    Rays,
    /// Chapter 2: the first hit; the image shows which object and how it faces the eye.
    Intersection,
    /// Chapter 3: the first hit lit by `direct_illumination`, no shadows.
    Shading,
    /// Chapter 4: as chapter 3, with a shadow ray to every light in front of the surface.
    Shadows,
}

/// The knobs of the tracer that a command line can turn, with the chapters' defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    /// Where rays spawned from a surface start (chapter 4 on); `ErrorBound` by default.
    pub offset: OffsetPolicy,
}

impl Default for TraceSettings {
    fn default() -> Self {
        TraceSettings {
            offset: OffsetPolicy::ErrorBound,
        }
    }
}

impl Stage {
    /// Renders `scene` with this stage's `trace()`.
    pub fn render(
        self,
        scene: &Scene,
        camera: &Camera,
        options: &RenderOptions,
        settings: &TraceSettings,
    ) -> Render {
        match self {
            Stage::Rays => compute_image(camera, options, camera::trace_direction),
            Stage::Intersection => compute_image(camera, options, |ray, ctx| {
                intersection::trace_first_hit(scene, ray, ctx)
            }),
            Stage::Shading => compute_image(camera, options, |ray, ctx| {
                shading::trace_local(scene, ray, None, ctx)
            }),
            Stage::Shadows => compute_image(camera, options, |ray, ctx| {
                shading::trace_local(scene, ray, Some(settings.offset), ctx)
            }),
        }
    }

    /// Does this stage trace shadow rays (so that acne can be counted)?
    pub fn has_shadows(self) -> bool {
        match self {
            Stage::Rays | Stage::Intersection | Stage::Shading => false,
            Stage::Shadows => true,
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
            // One hit is the whole story: its vectors, or its shadow rays.
            Stage::Shading | Stage::Shadows => Vec::new(),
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
            Stage::Shading => diagram::vectors::draw(scene, &render.probes),
            Stage::Shadows => diagram::shadow_rays::draw(scene, &render.probes),
        }
    }
}
