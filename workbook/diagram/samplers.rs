//! Chapter 10's diagram, in three parts, all about the probe pixel:
//!
//! 1. where each sampler puts the pixel's rays: seven squares, one per sampler, each the
//!    pixel with the sampler's first 64 points, and on the sampler the run used the points
//!    of the rays it really traced for that pixel ([`draw`], below);
//! 2. the lens, the plane of focus and a bundle of rays through the pixel ([`super::lens`]);
//! 3. each area light as the pixel's hit sees it, with the points its shadow rays aimed at,
//!    the blocked ones marked ([`super::light_samples`]).

use glam::{DVec2, Vec2};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, Pen, Swatch, THIS_RUN, palette};
use super::probe::probe_only;
use crate::own::figure::{Diagram, Drawing, Figure};
use crate::ray::RayKind;
use crate::sampling::{SAMPLERS, SampleIndex};

/// The whole figure's size: three parts stacked.
pub const SIZE: (u32, u32) = (1500, 1240);
/// Points each sampler's square shows (a sampler's first 64).
const SHOWN: u32 = 64;
/// A square's side, in pixels, where the first one's top-left corner is, and the step.
const SIDE: f32 = 170.0;
const ORIGIN: Vec2 = Vec2::new(40.0, 122.0);
const STEP: f32 = 205.0;
/// Where parts 2 and 3 go: the lens across the figure, the lights below it.
const LENS: Area = (30.0, 380.0, 1470.0, 712.0);
const LIGHTS_TOP: f32 = 790.0;

/// The outline of the sampler the run used, and its traced points, in the colour this
/// figure gives the rays this run traced.
const USED: Pen = Pen::solid(THIS_RUN, 3.0);
const COMPUTED: tiny_skia::Color = palette::rgb(90, 90, 90);

/// Draws the three parts for the probe pixel.
pub fn draw(d: &Drawing, title: &str) -> Figure {
    let mut canvas = Canvas::with_size(SIZE.0, SIZE.1);
    canvas.title(title);
    let (x, y) = d.probe();
    canvas.heading(
        &format!("1 · where each sampler puts pixel ({x}, {y})'s rays"),
        70.0,
    );
    let traced = draw_samplers(&mut canvas, d);
    let mut entries = vec![
        (Swatch::Line(USED), "the sampler this run used".to_string()),
        (
            Swatch::Dot(COMPUTED),
            "a sampler's first 64 points".to_string(),
        ),
        (
            Swatch::Dot(THIS_RUN),
            match traced {
                1 => "where this run's ray for the pixel went".to_string(),
                n => format!("where this run's {n} rays for the pixel went"),
            },
        ),
    ];
    entries.extend(super::lens::draw(&mut canvas, d, LENS));
    entries.extend(super::light_samples::draw(&mut canvas, d, LIGHTS_TOP));
    let entries: Vec<(Swatch, &str)> = entries
        .iter()
        .map(|(s, t)| (s.clone(), t.as_str()))
        .collect();
    canvas.legend(Vec2::new(930.0, LIGHTS_TOP), &entries);
    canvas.into_figure()
}

/// Part 1: the seven squares. Returns how many rays the run traced for the pixel.
fn draw_samplers(canvas: &mut Canvas, d: &Drawing) -> usize {
    let (x, y) = d.probe();
    let used = d.settings.sampling.sampler;
    let traced = traced_points(d);
    for (i, sampler) in SAMPLERS.iter().enumerate() {
        let corner = ORIGIN + Vec2::new(STEP * i as f32, 0.0);
        // The pixel's y grows downwards, as on the screen.
        let at = |p: DVec2| corner + Vec2::new(p.x as f32, p.y as f32) * SIDE;
        let square = [
            at(DVec2::ZERO),
            at(DVec2::X),
            at(DVec2::ONE),
            at(DVec2::Y),
            at(DVec2::ZERO),
        ];
        let pen = if *sampler == used {
            USED
        } else {
            Pen::solid(palette::GREY, 1.5)
        };
        canvas.polyline_px(&square, pen, false);
        let name = if *sampler == used {
            format!("{} (this run)", sampler.name())
        } else {
            sampler.name().to_string()
        };
        let name_at = corner + Vec2::new(0.0, -14.0);
        canvas.reserve(Canvas::text_box(&name, 17.0, name_at, Anchor::Left));
        canvas.text_px(&name, 17.0, name_at, Anchor::Left, palette::BLACK);
        for k in 0..SHOWN {
            let s = SampleIndex {
                pixel: (x, y),
                k,
                n: SHOWN,
                seed: d.settings.sampling.seed,
            };
            canvas.dot_px(at(sampler.point(s, 0)), 2.5, COMPUTED, false);
        }
        if *sampler == used {
            for p in &traced {
                canvas.dot_px(at(*p), 5.0, THIS_RUN, false);
            }
        }
    }
    traced.len()
}

/// Where in the probe pixel each of its primary rays went: the point of the image plane its
/// ray passes (for a lens, the pinhole ray through the point where it crosses the plane of
/// focus, which every lens ray of that pixel point crosses too), minus the pixel's corner.
fn traced_points(d: &Drawing) -> Vec<DVec2> {
    let Some(probe) = d.probes.first() else {
        return Vec::new();
    };
    let lens = d.settings.sampling.lens;
    let (x, y) = (probe.x as f32, probe.y as f32);
    (probe.log.nodes.iter())
        .filter(|n| n.kind == RayKind::Primary)
        .filter_map(|n| {
            let dir = if lens.aperture > 0.0 {
                // The lens ray meets its pixel point's pinhole ray on the plane of focus.
                let focus = d.camera.on_plane_of_focus(&n.ray, lens.focus_distance);
                (focus - d.camera.position()).normalize()
            } else {
                n.ray.dir()
            };
            let (px, py) = d.camera.pixel_of(dir)?;
            Some(DVec2::new(f64::from(px - x), f64::from(py - y)))
        })
        .collect()
}

/// Chapter 10: where each sampler puts the probe pixel's rays (and where this run's went),
/// the lens with a bundle through the pixel, and the lights' samples seen from its hit.
pub const SAMPLING: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — pixel ({x}, {y}): its samples, its lens, its light samples",
            d.heading()
        );
        draw(d, &title)
    },
};
