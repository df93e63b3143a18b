//! Chapter 2's diagram: the scene cut by the plane of one pixel row.
//!
//! Every primary ray of a pixel row lies in one plane through the eye (spanned by the
//! camera's right vector `u` and the row's forward direction), so a cut through that plane
//! shows them exactly. Spheres appear as the circles the plane cuts from them, planes as
//! lines. Each traced ray is drawn to its hit point, labelled with its `t`, with the outward
//! normal there; rays that hit nothing run on, dashed, to the edge.

use glam::Vec2;
use tiny_skia::Pixmap;

use super::{Anchor, Area, Canvas, Pen, Section, Swatch, palette, tint};
use crate::camera::Camera;
use crate::intersection::Shape;
use crate::ray::RayKind;
use crate::raylog::PixelLog;
use crate::scene::Scene;

const PLOT: Area = (24.0, 56.0, 860.0, 780.0);

/// The columns of the probe's row whose rays the diagram shows: eleven across the image.
pub fn row_columns(width: u32) -> Vec<u32> {
    (0..11)
        .map(|k| ((k as f32 + 0.5) * width as f32 / 11.0) as u32)
        .collect()
}

/// Draws the section through the probe pixel's row from the logs (`probes[0]` is the probe).
pub fn draw(scene: &Scene, camera: &Camera, probes: &[PixelLog]) -> Pixmap {
    let mut canvas = Canvas::new();
    let Some((probe, probe_ray)) = super::probe_and_ray(probes) else {
        return canvas.into_pixmap();
    };
    canvas.title(&format!(
        "ch02 intersection — the rays of pixel row {}, in the plane they share",
        probe.y
    ));
    let forward = Section::forward_within(probe_ray.dir, camera.u);
    let section = Section {
        origin: camera.position,
        x: camera.u,
        y: forward,
    };

    // Sample 0 of each logged pixel: its primary ray (the others lie off the plane).
    let rays: Vec<_> = probes
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            p.log
                .nodes
                .iter()
                .find(|n| n.kind == RayKind::Primary && n.sample == 0)
                .map(|n| (i, p, n))
        })
        .collect();

    // Bounds: the eye, every hit point, and the cuts of the spheres that were hit.
    let mut min = Vec2::new(-1.0, -0.6);
    let mut max = Vec2::new(1.0, 1.0);
    let mut cuts = Vec::new();
    for (index, object) in scene.objects.iter().enumerate() {
        if let Shape::Sphere(s) = object.shape {
            if let Some((c, r)) = section.cut_sphere(s.center, s.radius) {
                if c.y > 0.0 {
                    min = min.min(c - r);
                    max = max.max(c + r);
                }
                cuts.push((index, c, r));
            }
        }
    }
    for (_, _, n) in &rays {
        if let Some(h) = &n.hit {
            let p = section.project(h.point);
            if p.length() < 50.0 {
                min = min.min(p);
                max = max.max(p);
            }
        }
    }
    let margin = (max - min) * 0.08;
    canvas.set_view(min - margin, max + margin, PLOT);
    let (view_min, view_max) = canvas.view_bounds();
    let reach = (view_max - view_min).length() * 2.0;

    // Objects: sphere cuts as discs, planes as lines.
    for &(index, c, r) in &cuts {
        let object = &scene.objects[index];
        canvas.circle(
            c,
            r,
            Some(tint(object.material.color, 0.6)),
            Some(Pen::solid(tint(object.material.color, 0.0), 2.0)),
        );
    }
    for object in &scene.objects {
        if let Shape::Plane(p) = object.shape {
            if let Some((foot, dir)) = section.cut_plane(p.point, p.normal) {
                canvas.line(
                    foot - dir * reach,
                    foot + dir * reach,
                    Pen::solid(tint(object.material.color, 0.0), 4.0),
                );
            }
        }
    }

    // Object names above their cuts, placed first so that the t labels keep clear of them.
    for &(index, c, r) in &cuts {
        canvas.label(
            &scene.objects[index].name,
            c + Vec2::new(0.0, r),
            &[
                (Vec2::new(0.0, -14.0), Anchor::Center),
                (Vec2::new(0.0, -36.0), Anchor::Center),
            ],
            palette::BLACK,
        );
    }
    canvas.dot(Vec2::ZERO, 7.0, palette::BLACK);
    canvas.label(
        "eye",
        Vec2::ZERO,
        &[
            (Vec2::new(0.0, 20.0), Anchor::Center),
            (Vec2::new(-14.0, 0.0), Anchor::Right),
        ],
        palette::BLACK,
    );

    // The rays: to the hit, or dashed to the edge for a miss.
    let hit_pen = Pen::solid(palette::BLUE, 1.8);
    let miss_pen = Pen::dashed(palette::GREY, 1.8);
    let probe_pen = Pen::solid(palette::VERMILION, 3.0);
    for &(i, _, node) in &rays {
        let o = section.project(node.ray.origin);
        let dir = section.project(node.ray.origin + node.ray.dir) - o;
        match &node.hit {
            Some(h) => canvas.line(
                o,
                section.project(h.point),
                if i == 0 { probe_pen } else { hit_pen },
            ),
            None => canvas.line(
                o,
                o + dir * reach,
                if i == 0 {
                    Pen::dashed(palette::VERMILION, 3.0)
                } else {
                    miss_pen
                },
            ),
        }
    }
    // Keep labels off the hit points.
    for (_, _, node) in &rays {
        if let Some(h) = &node.hit {
            let p = canvas.px(section.project(h.point));
            canvas.reserve((p.x - 6.0, p.y - 6.0, p.x + 6.0, p.y + 6.0));
        }
    }
    // Then normals, hit points and labels on top.
    let normal_len = 55.0 / canvas.scale();
    for &(i, _, node) in &rays {
        let o = section.project(node.ray.origin);
        let dir = (section.project(node.ray.origin + node.ray.dir) - o).normalize_or_zero();
        let side = Vec2::new(dir.y, -dir.x);
        let t_exit = exit_distance(o, dir, view_min, view_max);
        match &node.hit {
            // A hit beyond the figure (the floor far away): its t where the ray leaves it.
            Some(h) if (section.project(h.point) - o).length() > t_exit => {
                let at = o + dir * (t_exit * 0.93);
                let text = format!("t = {:.0} →", h.t);
                canvas.label(
                    &text,
                    at,
                    &[
                        (Vec2::new(14.0, 0.0), Anchor::Left),
                        (Vec2::new(-14.0, 0.0), Anchor::Right),
                    ],
                    palette::BLACK,
                );
            }
            Some(h) => {
                let p = section.project(h.point);
                let n = section.project(h.point + h.normal) - p;
                canvas.arrow(p, p + n * normal_len, Pen::solid(palette::GREEN, 2.0));
                if i == 0 {
                    canvas.label(
                        "N",
                        p + n * normal_len,
                        &[
                            (Vec2::new(10.0, -10.0), Anchor::Left),
                            (Vec2::new(-10.0, -10.0), Anchor::Right),
                        ],
                        palette::GREEN,
                    );
                }
                canvas.dot(p, 4.5, palette::BLACK);
                let text = format!("t = {:.2}", h.t);
                let s = side * 14.0;
                let offsets = [
                    (
                        Vec2::new(s.x, -s.y),
                        if s.x >= 0.0 {
                            Anchor::Left
                        } else {
                            Anchor::Right
                        },
                    ),
                    (
                        Vec2::new(-s.x, s.y),
                        if s.x >= 0.0 {
                            Anchor::Right
                        } else {
                            Anchor::Left
                        },
                    ),
                    (Vec2::new(12.0, 18.0), Anchor::Left),
                    (Vec2::new(-12.0, 18.0), Anchor::Right),
                    (Vec2::new(12.0, -22.0), Anchor::Left),
                    (Vec2::new(-12.0, -22.0), Anchor::Right),
                    (Vec2::new(30.0, 34.0), Anchor::Left),
                    (Vec2::new(-30.0, 34.0), Anchor::Right),
                ];
                canvas.label(&text, p, &offsets, palette::BLACK);
            }
            None => {
                // "miss" where the ray leaves the view, pulled back inside it.
                let at = o + dir * (t_exit * 0.93);
                canvas.label(
                    "miss",
                    at,
                    &[
                        (Vec2::new(0.0, 0.0), Anchor::Center),
                        (Vec2::new(0.0, 22.0), Anchor::Center),
                    ],
                    palette::GREY,
                );
            }
        }
    }
    canvas.scale_bar();
    canvas.frame(PLOT);

    let probe_entry = format!("probe pixel ({}, {})", probe.x, probe.y);
    canvas.legend(
        Vec2::new(878.0, 56.0),
        &[
            (Swatch::Line(hit_pen), "primary ray, to its hit"),
            (Swatch::Line(miss_pen), "primary ray that misses"),
            (Swatch::Line(probe_pen), &probe_entry),
            (Swatch::Dot(palette::BLACK), "hit point, with its t"),
            (
                Swatch::Arrow(Pen::solid(palette::GREEN, 2.0)),
                "outward normal N",
            ),
            (Swatch::Fill(palette::LIGHT_GREY), "object cut by the plane"),
        ],
    );
    canvas.into_pixmap()
}

/// How far along `dir` from `o` the ray leaves the box `min..max` (slab method).
fn exit_distance(o: Vec2, dir: Vec2, min: Vec2, max: Vec2) -> f32 {
    let exit = |o: f32, d: f32, lo: f32, hi: f32| {
        if d > 0.0 {
            (hi - o) / d
        } else if d < 0.0 {
            (lo - o) / d
        } else {
            f32::INFINITY
        }
    };
    exit(o.x, dir.x, min.x, max.x).min(exit(o.y, dir.y, min.y, max.y))
}
