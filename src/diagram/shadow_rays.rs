//! Chapter 4's diagram: the shadow rays of the probe pixel's hit.
//!
//! The plane through the hit point and (up to) two lights holds those shadow rays exactly.
//! Each is drawn from its origin to its light: green where nothing is in the way, red up to
//! the object that blocks it and dashed beyond. `t_max` is marked at each light, and the
//! objects appear as the plane cuts them.

use glam::Vec2;
use tiny_skia::Pixmap;

use super::vectors::light_color;
use super::{Anchor, Area, Canvas, LABEL_SIZE, Pen, Section, Swatch, palette, tint};
use crate::intersection::Shape;
use crate::ray::RayKind;
use crate::raylog::PixelLog;
use crate::scene::Scene;

const PLOT: Area = (24.0, 56.0, 800.0, 780.0);

pub fn draw(scene: &Scene, probes: &[PixelLog]) -> Pixmap {
    let mut canvas = Canvas::new();
    let title = |p: &PixelLog| {
        format!(
            "ch04 shadows — the shadow rays where pixel ({}, {}) hits",
            p.x, p.y
        )
    };
    let Some((probe, _, hit)) = super::probe_hit(&mut canvas, probes, title) else {
        return canvas.into_pixmap();
    };
    let shadow: Vec<_> = probe
        .log
        .nodes
        .iter()
        .filter(|n| n.kind == RayKind::Shadow && n.parent == Some(0))
        .collect();
    let notes: Vec<_> = probe.log.lights_at(0).collect();

    // The plane: through the hit and the first two shadow rays (or the normal).
    let n = hit.facing_normal();
    let x = shadow
        .first()
        .map_or_else(|| n.any_orthonormal_vector(), |s| s.ray.dir);
    let second = shadow
        .get(1)
        .map(|s| s.ray.dir)
        .filter(|d| (*d - d.dot(x) * x).length() > 1e-3);
    let toward = second.unwrap_or(n);
    let y = {
        let y = toward - toward.dot(x) * x;
        if y.length() > 1e-4 {
            y.normalize()
        } else {
            x.any_orthonormal_vector()
        }
    };
    let section = Section {
        origin: hit.point,
        x,
        y,
    };

    // Bounds: the hit, the lights it cast rays to, the blockers.
    let mut min = Vec2::splat(-0.5);
    let mut max = Vec2::splat(0.5);
    for s in &shadow {
        let end = section.project(s.ray.at(s.range.max));
        min = min.min(end);
        max = max.max(end);
    }
    let margin = (max - min) * 0.15 + Vec2::splat(0.4);
    canvas.set_view(min - margin, max + margin, PLOT);
    let (view_min, view_max) = canvas.view_bounds();
    let reach = (view_max - view_min).length() * 2.0;

    for object in &scene.objects {
        let color = object.material.color;
        match object.shape {
            Shape::Sphere(s) => {
                if let Some((c, r)) = section.cut_sphere(s.center, s.radius) {
                    canvas.circle(
                        c,
                        r,
                        Some(tint(color, 0.6)),
                        Some(Pen::solid(tint(color, 0.0), 2.0)),
                    );
                    canvas.label(
                        &object.name,
                        c + Vec2::new(0.0, r),
                        &[
                            (Vec2::new(0.0, -14.0), Anchor::Center),
                            (Vec2::new(0.0, 14.0), Anchor::Center),
                        ],
                        palette::BLACK,
                    );
                }
            }
            Shape::Plane(p) => {
                if let Some((foot, dir)) = section.cut_plane(p.point, p.normal) {
                    canvas.line(
                        foot - dir * reach,
                        foot + dir * reach,
                        Pen::solid(tint(color, 0.0), 4.0),
                    );
                    // Named well away from the hit point, which may lie on this very plane.
                    let along = 0.3 * (view_max - view_min).length();
                    for at in [foot + dir * along, foot - dir * along] {
                        if at.cmpge(view_min).all() && at.cmple(view_max).all() {
                            canvas.label(
                                &object.name,
                                at,
                                &[
                                    (Vec2::new(12.0, 0.0), Anchor::Left),
                                    (Vec2::new(-12.0, 0.0), Anchor::Right),
                                ],
                                palette::GREY,
                            );
                            break;
                        }
                    }
                }
            }
        }
    }

    // The normal and the hit point.
    let normal_end = section.project(hit.point + n * (70.0 / canvas.scale()));
    canvas.arrow(Vec2::ZERO, normal_end, Pen::solid(palette::GREEN, 2.0));
    canvas.label(
        "N",
        normal_end,
        &[
            (Vec2::new(10.0, -10.0), Anchor::Left),
            (Vec2::new(-10.0, -10.0), Anchor::Right),
            (Vec2::new(10.0, 10.0), Anchor::Left),
        ],
        palette::GREEN,
    );
    canvas.dot(Vec2::ZERO, 6.0, palette::BLACK);
    canvas.label(
        &format!("hit of pixel ({}, {})", probe.x, probe.y),
        Vec2::ZERO,
        &[
            (Vec2::new(-10.0, 22.0), Anchor::Right),
            (Vec2::new(0.0, 22.0), Anchor::Center),
            (Vec2::new(-14.0, 0.0), Anchor::Right),
            (Vec2::new(0.0, -22.0), Anchor::Center),
        ],
        palette::BLACK,
    );
    // The shadow rays.
    let lit_pen = Pen::solid(palette::GREEN, 3.0);
    let blocked_pen = Pen::solid(palette::VERMILION, 3.0);
    let beyond_pen = Pen::dashed(palette::GREY, 2.0);
    for s in &shadow {
        let o = section.project(s.ray.origin);
        let end = section.project(s.ray.at(s.range.max));
        let light = scene.lights.iter().position(|l| {
            (l.position() - s.ray.at(s.range.max)).length() < 1e-2 * (1.0 + l.position().length())
        });
        match &s.hit {
            None => canvas.line(o, end, lit_pen),
            Some(b) => {
                let at = section.project(b.point);
                canvas.line(o, at, blocked_pen);
                canvas.line(at, end, beyond_pen);
                let k = 7.0 / canvas.scale();
                canvas.line(
                    at - Vec2::splat(k),
                    at + Vec2::splat(k),
                    Pen::solid(palette::BLACK, 3.0),
                );
                canvas.line(
                    at + Vec2::new(-k, k),
                    at + Vec2::new(k, -k),
                    Pen::solid(palette::BLACK, 3.0),
                );
                canvas.label(
                    &format!(
                        "blocked by {} at t = {:.3}",
                        scene.objects[b.object].name, b.t
                    ),
                    at,
                    &[
                        (Vec2::new(14.0, -16.0), Anchor::Left),
                        (Vec2::new(-14.0, -16.0), Anchor::Right),
                        (Vec2::new(14.0, 18.0), Anchor::Left),
                    ],
                    palette::VERMILION,
                );
            }
        }
        let color = light.map_or(palette::ORANGE, light_color);
        canvas.dot(end, 11.0, color);
        let name = light.map_or("light".to_string(), |i| format!("light {i}"));
        canvas.label(
            &format!("{name}: t_max = {:.3}", s.range.max),
            end,
            &[
                (Vec2::new(0.0, -26.0), Anchor::Center),
                (Vec2::new(8.0, -26.0), Anchor::Right),
                (Vec2::new(-8.0, -26.0), Anchor::Left),
                (Vec2::new(0.0, 26.0), Anchor::Center),
                (Vec2::new(8.0, 26.0), Anchor::Right),
                (Vec2::new(-8.0, 26.0), Anchor::Left),
                (Vec2::new(18.0, 0.0), Anchor::Left),
                (Vec2::new(-18.0, 0.0), Anchor::Right),
            ],
            palette::BLACK,
        );
    }
    canvas.scale_bar();
    canvas.frame(PLOT);

    // What each light came to.
    let x0 = PLOT.2 + 20.0;
    canvas.text_px(
        &format!("{}, t = {:.3}", scene.objects[hit.object].name, hit.t),
        LABEL_SIZE,
        Vec2::new(x0, 300.0),
        Anchor::Left,
        palette::BLACK,
    );
    for (i, note) in notes.iter().enumerate() {
        let text = if note.n_dot_l <= 0.0 {
            format!("light {}: behind, no ray", note.light)
        } else if note.shadowed {
            format!("light {}: in shadow", note.light)
        } else {
            format!("light {}: lit, n·l = {:.3}", note.light, note.n_dot_l)
        };
        canvas.text_px(
            &text,
            LABEL_SIZE,
            Vec2::new(x0, 330.0 + 26.0 * i as f32),
            Anchor::Left,
            light_color(note.light),
        );
    }
    let offset = shadow
        .first()
        .map_or(0.0, |s| (s.ray.origin - hit.point).length());
    canvas.text_px(
        &format!("ray origin moved {offset:.1e}"),
        15.0,
        Vec2::new(x0, 350.0 + 26.0 * notes.len() as f32),
        Anchor::Left,
        palette::GREY,
    );
    canvas.text_px(
        "off the hit point",
        15.0,
        Vec2::new(x0, 370.0 + 26.0 * notes.len() as f32),
        Anchor::Left,
        palette::GREY,
    );
    canvas.legend(
        Vec2::new(x0, 60.0),
        &[
            (Swatch::Line(lit_pen), "shadow ray, clear"),
            (Swatch::Line(blocked_pen), "shadow ray, blocked"),
            (Swatch::Line(beyond_pen), "past the blocker"),
            (Swatch::Dot(palette::ORANGE), "light, at t_max"),
            (Swatch::Arrow(Pen::solid(palette::GREEN, 2.0)), "normal N"),
        ],
    );
    canvas.into_pixmap()
}
