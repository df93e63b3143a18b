//! Chapter 4's diagram: the shadow rays of the probe pixel's hit.
//!
//! The plane through the hit point and (up to) two lights holds those shadow rays exactly.
//! Each is drawn from its origin to its light: green where nothing is in the way, red up to
//! the object that blocks it and dashed beyond. `t_max` is marked at each light, and the
//! objects appear as the plane cuts them.

use glam::Vec2;

use super::canvas::Canvas;
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Section, Swatch, palette, tint};
use super::probe::probe_only;
use super::vectors::light_color;
use crate::intersection::Hit;
use crate::intersection::Shape;
use crate::own::figure::{Diagram, Figure};
use crate::ray::RayKind;
use crate::raylog::{LightNote, PixelLog, RayNode};
use crate::scene::{Object, Scene};

const PLOT: Area = (24.0, 56.0, 800.0, 780.0);

const LIT: Pen = Pen::solid(palette::GREEN, 3.0);
const BLOCKED: Pen = Pen::solid(palette::VERMILION, 3.0);
const BEYOND: Pen = Pen::dashed(palette::GREY, 2.0);

/// Draws the shadow rays of the probe's hit, clear or blocked, with each one's `t_max`.
pub fn draw(scene: &Scene, probes: &[PixelLog]) -> Figure {
    let mut canvas = Canvas::new();
    let title = |p: &PixelLog| {
        format!(
            "ch04 shadows — the shadow rays where pixel ({}, {}) hits",
            p.x, p.y
        )
    };
    let Some((probe, _, hit)) = super::probe::probe_hit(&mut canvas, probes, title) else {
        return canvas.into_figure();
    };
    let shadow: Vec<_> = probe
        .log
        .nodes
        .iter()
        .filter(|n| n.kind == RayKind::Shadow && n.parent == Some(0))
        .collect();
    let section = section_plane(&hit, &shadow);
    // Bounds: the hit, the lights it cast rays to, the blockers.
    let (mut min, mut max) = (Vec2::splat(-0.5), Vec2::splat(0.5));
    for s in &shadow {
        let end = section.project(s.ray.at(s.range.max()));
        min = min.min(end);
        max = max.max(end);
    }
    let margin = (max - min) * 0.15 + Vec2::splat(0.4);
    canvas.set_view(min - margin, max + margin, PLOT);
    for object in scene.objects() {
        draw_object(&mut canvas, object, &section);
    }
    draw_hit_point(&mut canvas, &section, &hit, probe);
    for s in &shadow {
        draw_shadow_ray(&mut canvas, scene, &section, s);
    }
    canvas.scale_bar();
    canvas.frame(PLOT);
    let notes: Vec<_> = probe.log.lights_at(0).collect();
    let offset = shadow
        .first()
        .map_or(0.0, |s| (s.ray.origin() - hit.point).length());
    draw_summary(&mut canvas, scene, &hit, &notes, offset);
    canvas.into_figure()
}

/// The plane: through the hit and the first two shadow rays (or the normal).
fn section_plane(hit: &Hit, shadow: &[&RayNode]) -> Section {
    let n = hit.facing_normal();
    let x = shadow
        .first()
        .map_or_else(|| n.any_orthonormal_vector(), |s| s.ray.dir());
    let second = shadow
        .get(1)
        .map(|s| s.ray.dir())
        .filter(|d| (*d - d.dot(x) * x).length() > 1e-3);
    let toward = second.unwrap_or(n);
    let y = toward - toward.dot(x) * x;
    let y = if y.length() > 1e-4 {
        y.normalize()
    } else {
        x.any_orthonormal_vector()
    };
    Section {
        origin: hit.point,
        x,
        y,
    }
}

/// An object's cut by the plane, with its name: a sphere as a disc, a plane as a line named
/// well away from the hit point (which may lie on this very plane).
fn draw_object(canvas: &mut Canvas, object: &Object, section: &Section) {
    let color = object.material.color;
    let (view_min, view_max) = canvas.view_bounds();
    match object.shape() {
        Shape::Sphere(s) => {
            if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                let outline = Pen::solid(tint(color, 0.0), 2.0);
                canvas.circle(c, r, Some(tint(color, 0.6)), Some(outline));
                let around = [
                    (Vec2::new(0.0, -14.0), Anchor::Center),
                    (Vec2::new(0.0, 14.0), Anchor::Center),
                ];
                canvas.label(&object.name, c + Vec2::new(0.0, r), &around, palette::BLACK);
            }
        }
        Shape::Plane(p) => {
            if let Some((foot, dir)) = section.cut_plane(p.point(), p.normal()) {
                let reach = (view_max - view_min).length() * 2.0;
                let pen = Pen::solid(tint(color, 0.0), 4.0);
                canvas.line(foot - dir * reach, foot + dir * reach, pen);
                let along = 0.3 * (view_max - view_min).length();
                let inside = |at: &Vec2| at.cmpge(view_min).all() && at.cmple(view_max).all();
                let at = [foot + dir * along, foot - dir * along]
                    .into_iter()
                    .find(inside);
                if let Some(at) = at {
                    let beside = [
                        (Vec2::new(12.0, 0.0), Anchor::Left),
                        (Vec2::new(-12.0, 0.0), Anchor::Right),
                    ];
                    canvas.label(&object.name, at, &beside, palette::GREY);
                }
            }
        }
        Shape::Triangle(t) => {
            if let Some((a, b)) = section.cut_triangle(t.corners()) {
                canvas.line(a, b, Pen::solid(tint(color, 0.0), 2.0));
            }
        }
    }
}

/// The normal and the hit point, named after its pixel.
fn draw_hit_point(canvas: &mut Canvas, section: &Section, hit: &Hit, probe: &PixelLog) {
    let normal_end = section.project(hit.point + hit.facing_normal() * (70.0 / canvas.scale()));
    canvas.arrow(Vec2::ZERO, normal_end, Pen::solid(palette::GREEN, 2.0));
    let around_n = [
        (Vec2::new(10.0, -10.0), Anchor::Left),
        (Vec2::new(-10.0, -10.0), Anchor::Right),
        (Vec2::new(10.0, 10.0), Anchor::Left),
    ];
    canvas.label("N", normal_end, &around_n, palette::GREEN);
    canvas.dot(Vec2::ZERO, 6.0, palette::BLACK);
    let around = [
        (Vec2::new(-10.0, 22.0), Anchor::Right),
        (Vec2::new(0.0, 22.0), Anchor::Center),
        (Vec2::new(-14.0, 0.0), Anchor::Right),
        (Vec2::new(0.0, -22.0), Anchor::Center),
    ];
    let text = format!("hit of pixel ({}, {})", probe.x, probe.y);
    canvas.label(&text, Vec2::ZERO, &around, palette::BLACK);
}

/// One shadow ray: clear to its light, or blocked (a cross at the blocker, named with its
/// `t`, and dashed beyond it); the light at its end, with `t_max`.
fn draw_shadow_ray(canvas: &mut Canvas, scene: &Scene, section: &Section, s: &RayNode) {
    let o = section.project(s.ray.origin());
    let target = s.ray.at(s.range.max());
    let end = section.project(target);
    let light = scene
        .lights
        .iter()
        .position(|l| (l.position() - target).length() < 1e-2 * (1.0 + l.position().length()));
    match &s.hit {
        None => canvas.line(o, end, LIT),
        Some(b) => {
            let at = section.project(b.point);
            canvas.line(o, at, BLOCKED);
            canvas.line(at, end, BEYOND);
            let k = 7.0 / canvas.scale();
            let cross = Pen::solid(palette::BLACK, 3.0);
            canvas.line(at - Vec2::splat(k), at + Vec2::splat(k), cross);
            canvas.line(at + Vec2::new(-k, k), at + Vec2::new(k, -k), cross);
            let text = format!(
                "blocked by {} at t = {:.3}",
                scene.objects()[b.object].name,
                b.t
            );
            let around = [
                (Vec2::new(14.0, -16.0), Anchor::Left),
                (Vec2::new(-14.0, -16.0), Anchor::Right),
                (Vec2::new(14.0, 18.0), Anchor::Left),
            ];
            canvas.label(&text, at, &around, palette::VERMILION);
        }
    }
    canvas.dot(end, 11.0, light.map_or(palette::ORANGE, light_color));
    let name = light.map_or("light".to_string(), |i| format!("light {i}"));
    canvas.label(
        &format!("{name}: t_max = {:.3}", s.range.max()),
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

/// Right of the figure: what each light came to, how far the ray origin moved, the legend.
fn draw_summary(canvas: &mut Canvas, scene: &Scene, hit: &Hit, notes: &[&LightNote], offset: f32) {
    let x0 = PLOT.2 + 20.0;
    let heading = format!("{}, t = {:.3}", scene.objects()[hit.object].name, hit.t);
    canvas.text_px(
        &heading,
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
        let at = Vec2::new(x0, 330.0 + 26.0 * i as f32);
        canvas.text_px(&text, LABEL_SIZE, at, Anchor::Left, light_color(note.light));
    }
    let y = 350.0 + 26.0 * notes.len() as f32;
    for (text, y) in [
        (format!("ray origin moved {offset:.1e}"), y),
        ("off the hit point".to_string(), y + 20.0),
    ] {
        canvas.text_px(&text, 15.0, Vec2::new(x0, y), Anchor::Left, palette::GREY);
    }
    // One dot per light, in its own colour (as drawn).
    let lights: Vec<String> = (notes.iter())
        .map(|n| format!("light {}, at t_max", n.light))
        .collect();
    let mut entries = vec![
        (Swatch::Line(LIT), "shadow ray, clear"),
        (Swatch::Line(BLOCKED), "shadow ray, blocked"),
        (Swatch::Line(BEYOND), "past the blocker"),
    ];
    for (note, text) in notes.iter().zip(&lights) {
        entries.push((Swatch::Dot(light_color(note.light)), text.as_str()));
    }
    entries.push((Swatch::Arrow(Pen::solid(palette::GREEN, 2.0)), "normal N"));
    canvas.legend(Vec2::new(x0, 60.0), &entries);
}

/// Chapter 4: the shadow rays of the probe's hit, lit or blocked.
pub const SHADOW_RAYS: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| draw(d.scene, d.probes),
};
