//! Chapter 11's diagram: the probe pixel's rays, as the card makes them. Left, the lens
//! seen from the front, with the point each of the pixel's rays left it from; middle, the
//! light seen from above, with the point each hit aimed its shadow ray at (lit or blocked)
//! and the outline of each sphere in the way as the first hit sees it; right, the first
//! sample's rays.

use glam::{Vec2, Vec3};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Swatch, palette, trim_number};
use super::probe::probe_only;
use crate::intersection::Shape;
use crate::light::{Light, RectLight};
use crate::own::figure::{Diagram, Drawing, Figure};
use crate::ray::RayKind;
use crate::raylog::RayLog;
use crate::scene::Scene;
use crate::scenes::card::LENS_SIDE;

const LENS: Area = (40.0, 120.0, 380.0, 460.0);
const LIGHT: Area = (430.0, 120.0, 770.0, 460.0);
const TREE_X: f32 = 810.0;

const LENS_POINT: tiny_skia::Color = palette::BLUE;
const LIT: tiny_skia::Color = palette::GREEN;
const BLOCKED: tiny_skia::Color = palette::VERMILION;
const OUTLINE: Pen = Pen::solid(palette::BLACK, 2.0);
/// A sphere's outline on the light, as the first hit sees it.
const SILHOUETTE: Pen = Pen::dashed(palette::rgb(90, 90, 90), 1.5);

/// Draws the three parts for the probe pixel.
pub fn draw(d: &Drawing, faithful: bool, title: &str) -> Figure {
    let mut canvas = Canvas::new();
    canvas.title(title);
    let Some(probe) = d.probes.first() else {
        return canvas.into_figure();
    };
    let log = &probe.log;
    let rays = lens(&mut canvas, d, faithful, log);
    if let Some(Light::Rect(light)) = d.scene.lights.first() {
        light_points(&mut canvas, light, log, d.scene);
    }
    tree(&mut canvas, d, log);
    legend(&mut canvas, log, rays);
    canvas.into_figure()
}

/// The lens, from the front (u to the right, v up, in scene units from the eye), with the
/// point each of the pixel's rays left it from; returns how many rays that is.
fn lens(canvas: &mut Canvas, d: &Drawing, faithful: bool, log: &RayLog) -> usize {
    let primaries: Vec<Vec2> = (log.nodes.iter())
        .filter(|n| n.kind == RayKind::Primary)
        .map(|n| {
            let o = n.ray.origin() - d.camera.position();
            Vec2::new(o.dot(d.camera.u()), o.dot(d.camera.v()))
        })
        .collect();
    let half = (d.settings.sampling.lens.aperture.max(LENS_SIDE) / 2.0) * 1.25;
    canvas.set_view(Vec2::splat(-half), Vec2::splat(half), LENS);
    if faithful {
        let h = LENS_SIDE / 2.0;
        let square = [
            Vec2::new(-h, -h),
            Vec2::new(h, -h),
            Vec2::new(h, h),
            Vec2::new(-h, h),
            Vec2::new(-h, -h),
        ];
        for pair in square.windows(2) {
            canvas.line(pair[0], pair[1], OUTLINE);
        }
    } else {
        let r = d.settings.sampling.lens.aperture / 2.0;
        canvas.circle(Vec2::ZERO, r, None, Some(OUTLINE));
    }
    for p in &primaries {
        canvas.dot(*p, 4.0, LENS_POINT);
    }
    canvas.frame(LENS);
    let lens_name = if faithful {
        format!("the card's square lens, {} wide", trim_number(LENS_SIDE))
    } else {
        format!(
            "a round lens, {} across",
            trim_number(d.settings.sampling.lens.aperture)
        )
    };
    caption(canvas, &lens_name, LENS);
    primaries.len()
}

/// The light, from above: where each hit's shadow ray aimed, lit or blocked.
fn light_points(canvas: &mut Canvas, light: &RectLight, log: &RayLog, scene: &Scene) {
    let (lo, hi) = (light.corner, light.corner + light.u + light.v);
    let pad = Vec2::splat(0.15);
    let (lo2, hi2) = (Vec2::new(lo.x, lo.y), Vec2::new(hi.x, hi.y));
    canvas.set_view(lo2 - pad, hi2 + pad, LIGHT);
    let corners = [
        lo2,
        Vec2::new(hi2.x, lo2.y),
        hi2,
        Vec2::new(lo2.x, hi2.y),
        lo2,
    ];
    canvas.polygon(&corners[..4], palette::rgb(255, 222, 120));
    for pair in corners.windows(2) {
        canvas.line(pair[0], pair[1], OUTLINE);
    }
    if let Some(first) = log.lights.first() {
        silhouettes(
            canvas,
            scene,
            first.point,
            light.corner.z,
            (lo2 - pad, hi2 + pad),
        );
    }
    for note in log.lights.iter().filter(|n| n.n_dot_l >= 0.0) {
        let l = note.to_light;
        let t = (light.corner.z - note.point.z) / l.z;
        let at = note.point + t * l;
        let color = if note.shadowed { BLOCKED } else { LIT };
        canvas.dot(Vec2::new(at.x, at.y), 4.0, color);
    }
    canvas.frame(LIGHT);
    caption(canvas, "the light: 1 × 1, at height 16", LIGHT);
    let aimed: Vec<_> = log.lights.iter().filter(|n| n.n_dot_l >= 0.0).collect();
    let lit = aimed.iter().filter(|n| !n.shadowed).count();
    let text = format!("{lit} of the {} points lit", aimed.len());
    let at = Vec2::new(LIGHT.0, LIGHT.3 + 20.0);
    canvas.text_px(&text, LABEL_SIZE, at, Anchor::Left, palette::BLACK);
}

/// The outline on the light's plane (height `z`) of each sphere that stands between the
/// point `p` and the view `lo..hi` of that plane: where the cone from `p` that grazes the
/// sphere meets the plane. A shadow ray from `p` is blocked inside it; the hits of the
/// pixel's other samples lie a little apart from `p` (the lens), so their points straddle
/// it a little.
fn silhouettes(canvas: &mut Canvas, scene: &Scene, p: Vec3, z: f32, (lo, hi): (Vec2, Vec2)) {
    for object in scene.objects() {
        let Shape::Sphere(s) = object.shape() else {
            continue;
        };
        let to = s.center() - p;
        let (dist, r) = (to.length(), s.radius());
        if !(dist > r) || to.z <= 0.0 {
            continue; // p inside the sphere, or the sphere below it
        }
        let axis = to / dist;
        let (u, v) = axis.any_orthonormal_pair();
        let sin = r / dist;
        let cos = (1.0 - sin * sin).sqrt();
        let ring: Vec<Option<Vec2>> = (0..=96)
            .map(|k| {
                let phi = std::f32::consts::TAU * k as f32 / 96.0;
                let d = cos * axis + sin * (phi.cos() * u + phi.sin() * v);
                (d.z > 1e-6).then(|| {
                    let q = p + d * ((z - p.z) / d.z);
                    Vec2::new(q.x, q.y)
                })
            })
            .collect();
        let inside = |q: &Vec2| q.cmpge(lo).all() && q.cmple(hi).all();
        if !ring.iter().flatten().any(inside) {
            continue;
        }
        for pair in ring.windows(2) {
            if let [Some(a), Some(b)] = pair {
                if inside(a) && inside(b) {
                    canvas.line(*a, *b, SILHOUETTE);
                }
            }
        }
    }
}

/// The first sample's rays, as text, ray by ray.
fn tree(canvas: &mut Canvas, d: &Drawing, log: &RayLog) {
    let keys = log.keys();
    canvas.text_px(
        "sample 0's rays:",
        LABEL_SIZE,
        Vec2::new(TREE_X, 130.0),
        Anchor::Left,
        palette::BLACK,
    );
    let mut y = 160.0;
    for (node, key) in log.nodes.iter().zip(&keys).filter(|(n, _)| n.sample == 0) {
        let what = match (&node.hit, node.kind) {
            (None, RayKind::Shadow) => "reaches the light".to_string(),
            (Some(_), RayKind::Shadow) => "blocked".to_string(),
            (None, _) => "the sky".to_string(),
            (Some(h), _) => format!("{}, t = {:.2}", d.scene.objects()[h.object].name, h.t),
        };
        if y < 760.0 {
            canvas.text_px(
                &format!("{key}: {what}"),
                15.0,
                Vec2::new(TREE_X, y),
                Anchor::Left,
                palette::BLACK,
            );
        }
        y += 22.0;
    }
}

/// The legend: the lens points, and the lit and blocked light points where any were drawn.
fn legend(canvas: &mut Canvas, log: &RayLog, rays: usize) {
    let drew_silhouette = canvas.has_drawn(&Swatch::Line(SILHOUETTE));
    let entries = [
        (
            Swatch::Dot(LENS_POINT),
            format!("where the pixel's {rays} rays left the lens"),
        ),
        (
            Swatch::Dot(LIT),
            "a hit's point of the light: lit".to_string(),
        ),
        (
            Swatch::Dot(BLOCKED),
            "a hit's point of the light: in shadow".to_string(),
        ),
        (
            Swatch::Line(SILHOUETTE),
            "a sphere's outline, seen from the first hit".to_string(),
        ),
    ];
    let drawn: Vec<(Swatch, &str)> = entries
        .iter()
        .filter(|(s, _)| match s {
            Swatch::Dot(c) if *c == BLOCKED => log.lights.iter().any(|n| n.shadowed),
            Swatch::Dot(c) if *c == LIT => {
                log.lights.iter().any(|n| !n.shadowed && n.n_dot_l >= 0.0)
            }
            Swatch::Line(_) => drew_silhouette,
            _ => true,
        })
        .map(|(s, t)| (s.clone(), t.as_str()))
        .collect();
    canvas.legend(Vec2::new(40.0, 560.0), &drawn);
}

/// A caption over a panel.
fn caption(canvas: &mut Canvas, text: &str, area: Area) {
    let at = Vec2::new(area.0, area.1 - 16.0);
    canvas.text_px(text, LABEL_SIZE, at, Anchor::Left, palette::BLACK);
}

/// Chapter 11: the probe pixel's lens points, its hits' light points, its first ray tree.
pub const CARD: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| card_figure(d, false),
};

/// [`CARD`], with the square lens of the card's own pixels when `faithful`.
pub fn card_figure(d: &Drawing, faithful: bool) -> Figure {
    let (x, y) = d.probe();
    let title = format!(
        "{} — pixel ({x}, {y}): its lens points, its light points, its rays",
        d.heading()
    );
    draw(d, faithful, &title)
}
