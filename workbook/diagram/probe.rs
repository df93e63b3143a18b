//! The probe pixel every diagram is built around: its first ray, and the hit of a diagram
//! about one hit.

use glam::Vec2;

use super::canvas::Canvas;
use super::kit::{Anchor, LABEL_SIZE, palette};
use crate::camera::Camera;
use crate::intersection::Hit;
use crate::ray::Ray;
use crate::raylog::{PixelLog, RayNode};
use crate::scene::Scene;

/// The probe pixel (`probes[0]`) and its first ray, which every diagram is built around;
/// `None` if nothing was logged.
pub fn probe_and_ray(probes: &[PixelLog]) -> Option<(&PixelLog, Ray)> {
    let probe = probes.first()?;
    Some((probe, probe.log.nodes.first()?.ray))
}

/// For the diagrams about one hit: titles the canvas and returns the probe pixel, its
/// primary ray and that ray's hit. `None` when there is nothing to draw; when the ray hit
/// nothing, the canvas says so and how to pick another pixel.
pub fn probe_hit<'a>(
    canvas: &mut Canvas,
    probes: &'a [PixelLog],
    title: impl Fn(&PixelLog) -> String,
) -> Option<(&'a PixelLog, &'a RayNode, Hit)> {
    let probe = probes.first()?;
    let primary = probe.log.nodes.first()?;
    canvas.title(&title(probe));
    let Some(hit) = primary.hit else {
        canvas.text_px(
            "This pixel's ray hits nothing; choose another with --explain X,Y.",
            LABEL_SIZE,
            Vec2::new(40.0, 120.0),
            Anchor::Left,
            palette::BLACK,
        );
        return None;
    };
    Some((probe, primary, hit))
}

/// No pixel but the probe.
pub fn probe_only(_: &Scene, _: &Camera, _: (u32, u32)) -> Vec<(u32, u32)> {
    Vec::new()
}
