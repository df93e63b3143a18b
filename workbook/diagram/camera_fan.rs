//! Chapter 1's diagram: the camera seen from the side.
//!
//! Left: the plane of one pixel column (it holds every primary ray of that column exactly),
//! with the eye, the image plane at distance 1 and its row boundaries, a fan of the traced
//! primary rays, and the vertical field of view. Right: the image plane around the probe
//! pixel, with the pixel grid and where each of its samples pierced it.

use glam::Vec2;

use super::canvas::Canvas;
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Section, Swatch, palette};
use crate::camera::Camera;
use crate::own::figure::{Diagram, Figure};
use crate::ray::RayKind;
use crate::raylog::PixelLog;

/// Where the two panels go on the canvas.
const SIDE_VIEW: Area = (30.0, 60.0, 790.0, 780.0);
const ZOOM: Area = (840.0, 380.0, 1160.0, 700.0);

/// The rows of a pixel column whose rays the fan shows: nine, evenly spread, none at the
/// very edge (where a ray would hide the edge of the field of view).
pub fn fan_rows(height: u32) -> Vec<u32> {
    (0..9)
        .map(|k| ((k as f32 + 0.5) * height as f32 / 9.0) as u32)
        .collect()
}

/// Draws the diagram from the logs of the probe pixel (`probes[0]`) and of the fan.
pub fn draw(camera: &Camera, probes: &[PixelLog]) -> Figure {
    let mut canvas = Canvas::new();
    let Some((probe, probe_ray)) = super::probe::probe_and_ray(probes) else {
        return canvas.into_figure();
    };
    canvas.title(&format!(
        "ch01 rays — the primary rays of pixel column {}, seen from the side",
        probe.x
    ));
    // The plane of the column: forward within it, and the camera's up.
    let forward = Section::forward_within(probe_ray.dir(), camera.v());
    let section = Section {
        origin: camera.position(),
        x: forward,
        y: camera.v(),
    };
    // Where the image plane (distance 1 along w) lies in this plane, and its half height.
    let plane = ImagePlane {
        x: 1.0 / forward.dot(camera.w()),
        h: camera.half_height(),
    };
    let reach = 1.45 * plane.x;
    let height = 1.18 * plane.h.max(0.3 * plane.x);
    canvas.set_view(
        Vec2::new(-0.12 * plane.x, -height),
        Vec2::new(reach * 1.04, height),
        SIDE_VIEW,
    );
    draw_field_of_view(&mut canvas, plane, reach);
    draw_image_plane(&mut canvas, plane, camera.height());
    for (i, pixel) in probes.iter().enumerate() {
        draw_fan_ray(&mut canvas, &section, plane, pixel, i == 0);
    }
    draw_eye_and_axes(&mut canvas, camera, &section);
    canvas.scale_bar();
    canvas.frame(SIDE_VIEW);
    draw_zoom(&mut canvas, camera, probe);
    draw_legend(&mut canvas);
    canvas.into_figure()
}

/// The image plane as the side view sees it: at `x` along the view, half height `h`.
#[derive(Clone, Copy)]
struct ImagePlane {
    x: f32,
    h: f32,
}

/// Field of view: the lines from the eye through the top and bottom edges of the image,
/// and the angle between them.
fn draw_field_of_view(canvas: &mut Canvas, plane: ImagePlane, reach: f32) {
    let (top, bottom) = (Vec2::new(plane.x, plane.h), Vec2::new(plane.x, -plane.h));
    let edge = Pen::dashed(palette::GREY, 1.5);
    canvas.line(Vec2::ZERO, top * (reach / plane.x), edge);
    canvas.line(Vec2::ZERO, bottom * (reach / plane.x), edge);
    let half_angle = (plane.h / plane.x).atan();
    let arc = Pen::solid(palette::ORANGE, 2.5);
    canvas.arc(Vec2::ZERO, 95.0, -half_angle, half_angle, arc);
    let fov_here = 2.0 * half_angle.to_degrees();
    // Above the top edge of the field of view, clear of the fan.
    let above = Vec2::new(20.0, -(20.0 + 200.0 * half_angle.tan()).max(60.0));
    canvas.label(
        &format!("vertical FOV {fov_here:.1}°"),
        Vec2::ZERO,
        &[(above, Anchor::Left)],
        palette::ORANGE,
    );
}

/// The image plane with its row boundaries (every one, or every k-th if they crowd).
fn draw_image_plane(canvas: &mut Canvas, plane: ImagePlane, rows: u32) {
    let (top, bottom) = (Vec2::new(plane.x, plane.h), Vec2::new(plane.x, -plane.h));
    canvas.line(bottom, top, Pen::solid(palette::BLACK, 3.0));
    let spacing = 2.0 * plane.h / rows as f32 * canvas.scale();
    let every = [1, 2, 5, 10, 20, 40, 50, 100, 200, 500, 1000]
        .into_iter()
        .find(|&k| spacing * k as f32 >= 6.0)
        .unwrap_or(rows.max(1));
    for k in (0..=rows).step_by(every as usize) {
        let y = plane.h * (1.0 - 2.0 * k as f32 / rows as f32);
        let p = canvas.px(Vec2::new(plane.x, y));
        let tick = [p - Vec2::new(7.0, 0.0), p + Vec2::new(7.0, 0.0)];
        canvas.polyline_px(&tick, Pen::solid(palette::BLACK, 1.5), true);
    }
    let grid_note = if every == 1 {
        "ticks: pixel row boundaries".to_string()
    } else {
        format!("ticks: every {every}th row boundary")
    };
    let above = [
        (Vec2::new(0.0, -22.0), Anchor::Center),
        (Vec2::new(14.0, 12.0), Anchor::Left),
    ];
    canvas.label("image plane", top, &above, palette::BLACK);
    let below = [(Vec2::new(0.0, 22.0), Anchor::Center)];
    canvas.label(&grid_note, bottom, &below, palette::GREY);
}

/// One traced primary ray of the column (sample 0), to beyond the image plane, with the
/// point where it pierces the plane and its row.
fn draw_fan_ray(
    canvas: &mut Canvas,
    section: &Section,
    plane: ImagePlane,
    pixel: &PixelLog,
    probe: bool,
) {
    let Some(node) = pixel.log.nodes.iter().find(|n| n.kind == RayKind::Primary) else {
        return;
    };
    let reach = 1.45 * plane.x;
    let dir = section.project(node.ray.origin() + node.ray.dir());
    let pen = if probe {
        Pen::solid(palette::VERMILION, 3.0)
    } else {
        Pen::solid(palette::BLUE, 1.8)
    };
    canvas.arrow(Vec2::ZERO, dir * (reach / dir.x), pen);
    let pierce = dir * (plane.x / dir.x);
    canvas.dot(pierce, 4.0, pen.color);
    let text = if probe {
        format!("probe: row {}", pixel.y)
    } else {
        format!("row {}", pixel.y)
    };
    let beside = [
        (Vec2::new(24.0, -12.0), Anchor::Left),
        (Vec2::new(24.0, 12.0), Anchor::Left),
        (Vec2::new(-24.0, -12.0), Anchor::Right),
    ];
    canvas.label(&text, pierce, &beside, pen.color);
}

/// The eye, and the camera's axes w (forward) and v (up) in an inset, as this plane sees
/// them.
fn draw_eye_and_axes(canvas: &mut Canvas, camera: &Camera, section: &Section) {
    canvas.dot(Vec2::ZERO, 7.0, palette::BLACK);
    let beside = [
        (Vec2::new(-12.0, 0.0), Anchor::Right),
        (Vec2::new(0.0, 20.0), Anchor::Center),
    ];
    canvas.label("eye", Vec2::ZERO, &beside, palette::BLACK);
    let inset = Vec2::new(SIDE_VIEW.0 + 40.0, SIDE_VIEW.3 - 40.0);
    let axes = Pen::solid(palette::GREEN, 2.5);
    let w = section.project(camera.position() + camera.w());
    canvas.arrow_px(inset, inset + Vec2::new(w.x, -w.y) * 70.0, axes, false);
    canvas.arrow_px(inset, inset + Vec2::new(0.0, -70.0), axes, false);
    for (text, at) in [
        ("w (forward)", inset + Vec2::new(78.0, 0.0)),
        ("v (up)", inset + Vec2::new(8.0, -82.0)),
    ] {
        canvas.text_px(text, LABEL_SIZE, at, Anchor::Left, palette::GREEN);
    }
    canvas.reserve((
        inset.x - 10.0,
        inset.y - 95.0,
        inset.x + 200.0,
        inset.y + 10.0,
    ));
}

/// The legend, top right.
fn draw_legend(canvas: &mut Canvas) {
    canvas.legend(
        Vec2::new(830.0, 60.0),
        &[
            (
                Swatch::Arrow(Pen::solid(palette::BLUE, 1.8)),
                "primary ray (pixel centre)",
            ),
            (
                Swatch::Arrow(Pen::solid(palette::VERMILION, 3.0)),
                "the probe pixel's ray",
            ),
            (
                Swatch::Line(Pen::solid(palette::BLACK, 3.0)),
                "image plane, distance 1",
            ),
            (
                Swatch::Line(Pen::dashed(palette::GREY, 1.5)),
                "edge of the field of view",
            ),
            (
                Swatch::Arrow(Pen::solid(palette::GREEN, 2.5)),
                "camera axes w, v",
            ),
            (Swatch::Dot(palette::BLUE), "pixel centre on image plane"),
        ],
    );
}

/// The image plane around the probe pixel, in pixel units, with its samples.
fn draw_zoom(canvas: &mut Canvas, camera: &Camera, probe: &PixelLog) {
    let (x, y) = (probe.x as f32, probe.y as f32);
    // Pixel coordinates have y down; the view has y up, so draw at (x, −y).
    let at = |px: f32, py: f32| Vec2::new(px, -py);
    canvas.set_view(at(x - 1.0, y + 2.0), at(x + 2.0, y - 1.0), ZOOM);
    for k in 0..=3 {
        let pen = Pen::solid(palette::GREY, 1.0);
        let k = k as f32;
        canvas.line(at(x - 1.0 + k, y - 1.0), at(x - 1.0 + k, y + 2.0), pen);
        canvas.line(at(x - 1.0, y - 1.0 + k), at(x + 2.0, y - 1.0 + k), pen);
    }
    canvas.line(
        at(x, y),
        at(x + 1.0, y),
        Pen::solid(palette::VERMILION, 2.5),
    );
    canvas.line(
        at(x, y + 1.0),
        at(x + 1.0, y + 1.0),
        Pen::solid(palette::VERMILION, 2.5),
    );
    canvas.line(
        at(x, y),
        at(x, y + 1.0),
        Pen::solid(palette::VERMILION, 2.5),
    );
    canvas.line(
        at(x + 1.0, y),
        at(x + 1.0, y + 1.0),
        Pen::solid(palette::VERMILION, 2.5),
    );
    canvas.frame(ZOOM);
    let heading = format!("image plane at pixel ({}, {})", probe.x, probe.y);
    canvas.text_px(
        &heading,
        LABEL_SIZE,
        Vec2::new(ZOOM.0, ZOOM.1 - 40.0),
        Anchor::Left,
        palette::BLACK,
    );
    let note = format!(
        "dots: its {} sample ray{}",
        probe.samples,
        if probe.samples == 1 { "" } else { "s" }
    );
    canvas.text_px(
        &note,
        LABEL_SIZE,
        Vec2::new(ZOOM.0, ZOOM.1 - 16.0),
        Anchor::Left,
        palette::BLACK,
    );
    for node in probe
        .log
        .nodes
        .iter()
        .filter(|n| n.kind == RayKind::Primary)
    {
        if let Some((px, py)) = camera.pixel_of(node.ray.dir()) {
            canvas.dot(at(px, py), 4.5, palette::VERMILION);
            if probe.samples <= 16 {
                canvas.label(
                    &node.sample.to_string(),
                    at(px, py),
                    &[
                        (Vec2::new(9.0, -9.0), Anchor::Left),
                        (Vec2::new(-9.0, 9.0), Anchor::Right),
                    ],
                    palette::BLACK,
                );
            }
        }
    }
}

/// Chapter 1: the fan of primary rays down the probe's column.
pub const CAMERA_FAN: Diagram = Diagram {
    pixels: |_, camera, probe| {
        fan_rows(camera.height())
            .into_iter()
            .map(|y| (probe.0, y))
            .collect()
    },
    draw: |d| draw(d.camera, d.probes),
};
