//! The tracer grows by stages, one per chapter. A chapter binary names its stage; the stage
//! decides which `trace()` renders the image, which pixels are logged, and which diagram is
//! drawn. When a chapter adds a stage, the compiler lists every `match` to extend.

use tiny_skia::Pixmap;

use crate::camera::{self, Camera};
use crate::diagram;
use crate::diagram::section::Labels;
use crate::intersection;
use crate::intersection::{Shape, closest_hit};
use crate::ray::TRange;
use crate::reflection;
use crate::render::{Render, RenderOptions, compute_image};
use crate::scene::{DiagramCut, Scene};
use crate::shading;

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
    /// Chapter 5: the recursive `trace`, mirrors, a fixed depth.
    Reflection,
    /// Chapter 6: `trace` with refraction, total internal reflection and Fresnel.
    Refraction,
    /// Chapter 7: `trace` stopped by depth, material and weight, with heat maps.
    Termination,
}

pub use crate::reflection::TraceSettings;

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
            Stage::Reflection | Stage::Refraction | Stage::Termination => {
                compute_image(camera, options, |ray, ctx| {
                    reflection::trace_primary(scene, ray, settings, ctx)
                })
            }
        }
    }

    /// Does this stage trace shadow rays (so that acne can be counted)?
    pub fn has_shadows(self) -> bool {
        match self {
            Stage::Rays | Stage::Intersection | Stage::Shading => false,
            Stage::Shadows | Stage::Reflection | Stage::Refraction | Stage::Termination => true,
        }
    }

    /// Does this stage write heat maps of depth and rays per pixel beside the image?
    pub fn heat_maps(self) -> bool {
        match self {
            Stage::Termination => true,
            Stage::Rays
            | Stage::Intersection
            | Stage::Shading
            | Stage::Shadows
            | Stage::Reflection
            | Stage::Refraction => false,
        }
    }

    /// The pixels whose rays are logged: the probe first, then those the diagram shows.
    pub fn probes(self, scene: &Scene, camera: &Camera, probe: (u32, u32)) -> Vec<(u32, u32)> {
        let others: Vec<(u32, u32)> = match self {
            Stage::Rays => diagram::camera_fan::fan_rows(camera.height)
                .into_iter()
                .map(|y| (probe.0, y))
                .collect(),
            Stage::Intersection => diagram::section::row_columns(camera.width)
                .into_iter()
                .map(|x| (x, probe.1))
                .collect(),
            // One hit is the whole story: its vectors, its shadow rays, its ray tree.
            Stage::Shading | Stage::Shadows | Stage::Reflection | Stage::Termination => Vec::new(),
            // A bundle: across the object the probe looks at, or down the probe's column.
            Stage::Refraction => bundle(scene, camera, probe),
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
            Stage::Intersection => {
                let y = render.probes.first().map_or(0, |p| p.y);
                let title = format!(
                    "ch02 intersection — the rays of pixel row {y}, in the plane they share"
                );
                diagram::section::draw(scene, camera, &render.probes, Labels::HitDistances, &title)
            }
            Stage::Shading => diagram::vectors::draw(scene, &render.probes),
            Stage::Shadows => diagram::shadow_rays::draw(scene, &render.probes),
            Stage::Reflection => {
                let (x, y) = render.probes.first().map_or((0, 0), |p| (p.x, p.y));
                let title =
                    format!("ch05 reflection — the ray tree of pixel ({x}, {y}), bounce by bounce");
                diagram::section::draw(scene, camera, &render.probes, Labels::Weights, &title)
            }
            Stage::Termination => {
                let (x, y) = render.probes.first().map_or((0, 0), |p| (p.x, p.y));
                diagram::tree::draw(
                    &render.probes,
                    &format!(
                        "ch07 termination — the ray tree of pixel ({x}, {y}), and where it was cut"
                    ),
                )
            }
            Stage::Refraction => {
                let (x, y) = render.probes.first().map_or((0, 0), |p| (p.x, p.y));
                let title = match scene.diagram_cut {
                    DiagramCut::Row => format!(
                        "ch06 refraction — rays of pixel row {y} through what pixel ({x}, {y}) sees"
                    ),
                    DiagramCut::Column => format!(
                        "ch06 refraction — the rays of pixel column {x}, seen from the side"
                    ),
                };
                diagram::section::draw(scene, camera, &render.probes, Labels::Weights, &title)
            }
        }
    }
}

/// Thirteen pixels for a refraction bundle: along the probe's row across the sphere the
/// probe pixel looks at, or, for a scene cut along columns, down the probe's column.
fn bundle(scene: &Scene, camera: &Camera, probe: (u32, u32)) -> Vec<(u32, u32)> {
    let n = 13;
    if scene.diagram_cut == DiagramCut::Column {
        return (0..n)
            .map(|k| {
                (
                    probe.0,
                    ((k as f32 + 0.5) * camera.height as f32 / n as f32) as u32,
                )
            })
            .collect();
    }
    let ray = camera.primary_ray(probe.0, probe.1, 0);
    let sphere = closest_hit(scene, &ray, TRange::FORWARD).and_then(|h| {
        match scene.objects[h.object].shape {
            Shape::Sphere(s) => Some(s),
            Shape::Plane(_) => None,
        }
    });
    let Some(s) = sphere else { return Vec::new() };
    // The sphere's silhouette along the row: where its leftmost and rightmost points land.
    let side = |sign: f32| {
        camera
            .pixel_of(s.center + sign * s.radius * camera.u - camera.position)
            .map(|p| p.0)
    };
    let (Some(x0), Some(x1)) = (side(-1.0), side(1.0)) else {
        return Vec::new();
    };
    let (x0, x1) = (x0.max(0.0), x1.min(camera.width as f32 - 1.0));
    (0..n)
        .map(|k| {
            (
                (x0 + (x1 - x0) * (k as f32 + 0.5) / n as f32) as u32,
                probe.1,
            )
        })
        .collect()
}
