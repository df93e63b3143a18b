//! Chapter 8's diagram: the tree's boxes, seen from above, cut by the horizontal plane
//! through the probe pixel's hit, and the boxes the probe ray entered on its way there.
//!
//! An axis-aligned box cut by a horizontal plane is a rectangle in x and z, so the picture
//! is exact: every box that reaches the plane's height is drawn, its outline darker the
//! nearer it is to the root; the objects appear as the plane cuts them. The probe ray is
//! drawn as seen from above (its shadow on the plane), from the eye to its hit.

use glam::{Vec2, Vec3};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Section, Swatch, palette, tint};
use super::probe::probe_only;
use crate::bvh::Bvh;
use crate::intersection::{Aabb, Shape};
use crate::own::figure::{Diagram, Figure};
use crate::ray::TRange;
use crate::raylog::PixelLog;
use crate::scene::Scene;

const PLOT: Area = (24.0, 56.0, 800.0, 780.0);
const RAY: Pen = Pen::solid(palette::BLACK, 2.5);
const ENTERED: Pen = Pen::solid(palette::VERMILION, 2.5);

/// A box's outline at tree depth `depth` of `max`: dark blue at the root, paler below.
fn depth_pen(depth: u32, max: u32) -> Pen {
    let f = depth as f32 / max.max(1) as f32;
    let c = tint(Vec3::new(0.0, 0.12, 0.40), 0.05 + 0.55 * f);
    Pen::solid(c, 2.5 - 1.5 * f)
}

/// The rectangle a horizontal section shows of a box, in section coordinates (x, −z).
fn rect(section: &Section, b: &Aabb) -> [Vec2; 4] {
    let y = section.origin.y;
    [
        Vec3::new(b.min.x, y, b.min.z),
        Vec3::new(b.max.x, y, b.min.z),
        Vec3::new(b.max.x, y, b.max.z),
        Vec3::new(b.min.x, y, b.max.z),
    ]
    .map(|p| section.project(p))
}

fn outline(canvas: &mut Canvas, corners: [Vec2; 4], pen: Pen) {
    for i in 0..4 {
        canvas.line(corners[i], corners[(i + 1) % 4], pen);
    }
}

/// Draws the tree's boxes at the probe hit's height and the boxes the probe ray entered.
pub fn draw(scene: &Scene, probes: &[PixelLog], title: &str) -> Figure {
    let mut canvas = Canvas::new();
    let Some((_, primary, hit)) =
        super::probe::probe_hit(&mut canvas, probes, |_| title.to_string())
    else {
        return canvas.into_figure();
    };
    let Some(bvh) = scene.tree() else {
        canvas.text_px(
            "No tree: every object is tested (--bvh none).",
            LABEL_SIZE,
            Vec2::new(40.0, 120.0),
            Anchor::Left,
            palette::BLACK,
        );
        return canvas.into_figure();
    };
    let height = hit.point.y.max(1e-3);
    let section = Section {
        origin: Vec3::new(0.0, height, 0.0),
        x: Vec3::X,
        y: Vec3::NEG_Z,
    };
    let cut: Vec<_> = (bvh.boxes().into_iter())
        .filter(|(b, ..)| b.min.y <= height && height <= b.max.y)
        .collect();
    let (min, max) = view(&section, &cut, primary.ray.origin(), hit.point);
    canvas.set_view(min, max, PLOT);
    let hidden = draw_cut(&mut canvas, &section, &cut);
    draw_objects(&mut canvas, scene, &section);
    let entered = bvh.boxes_entered(&primary.ray, TRange::between(primary.range.min(), hit.t));
    // What the probe's search cost, counted as the render counts it.
    let before = crate::bvh::thread_counts();
    let _ = bvh.closest(
        scene.objects(),
        &primary.ray,
        primary.range,
        scene.sphere_formula,
    );
    let after = crate::bvh::thread_counts();
    let cost = (after.0 - before.0, after.1 - before.1);
    for (b, ..) in &entered {
        if b.min.y <= height && height <= b.max.y {
            outline(&mut canvas, rect(&section, b), ENTERED);
        }
    }
    let (eye, at) = (
        section.project(primary.ray.origin()),
        section.project(hit.point),
    );
    // The object hit, outlined, and the ray stopped short of it so that its arrowhead does
    // not cover the small disc it points at.
    if let Shape::Sphere(s) = scene.objects()[hit.object].shape() {
        if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
            canvas.circle(c, r, None, Some(Pen::solid(palette::BLACK, 1.5)));
        }
    }
    let (from, to) = (canvas.px(eye), canvas.px(at));
    let short = to - (to - from).normalize_or_zero() * 10.0;
    canvas.arrow_px(from, short, RAY, true);
    canvas.dot(at, 3.0, palette::BLACK);
    canvas.frame(PLOT);
    canvas.scale_bar();
    side_panel(
        &mut canvas,
        scene,
        bvh,
        (cut.len(), hidden, entered.len(), height),
        cost,
    );
    canvas.into_figure()
}

/// Outlines the boxes the section cuts, deepest last, each in its depth's pen; returns how
/// many were too small to draw. Boxes under 4 pixels across would only blur together (and
/// with 10⁵ objects, drawing them all took a second): they are counted but not drawn.
fn draw_cut(canvas: &mut Canvas, section: &Section, cut: &[(Aabb, u32, bool)]) -> usize {
    let deepest = cut.iter().map(|c| c.1).max().unwrap_or(0);
    let scale = canvas.scale();
    let big = |b: &Aabb| (b.max.x - b.min.x).min(b.max.z - b.min.z) * scale >= 4.0;
    let mut hidden = 0;
    for (b, depth, _) in cut.iter().rev() {
        if big(b) {
            outline(canvas, rect(section, b), depth_pen(*depth, deepest));
        } else {
            hidden += 1;
        }
    }
    hidden
}

/// The view: every box drawn, the eye and the hit, with a margin.
fn view(section: &Section, cut: &[(Aabb, u32, bool)], eye: Vec3, hit: Vec3) -> (Vec2, Vec2) {
    let (mut min, mut max) = (section.project(hit), section.project(hit));
    for (b, ..) in cut {
        for c in rect(section, b) {
            min = min.min(c);
            max = max.max(c);
        }
    }
    let e = section.project(eye);
    let (min, max) = (min.min(e), max.max(e));
    let margin = (max - min) * 0.05 + Vec2::splat(0.2);
    (min - margin, max + margin)
}

/// The objects as the plane cuts them: spheres as discs, triangles as segments.
fn draw_objects(canvas: &mut Canvas, scene: &Scene, section: &Section) {
    for object in scene.objects() {
        let color = object
            .material
            .color
            .max(Vec3::splat(0.3) * object.material.transmission);
        match object.shape() {
            Shape::Sphere(s) => {
                if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                    canvas.circle(c, r, Some(tint(color, 0.45)), None);
                }
            }
            Shape::Triangle(t) => {
                if let Some((a, b)) = section.cut_triangle(t.corners()) {
                    canvas.line(a, b, Pen::solid(tint(color, 0.2), 2.0));
                }
            }
            Shape::Plane(_) => {}
        }
    }
}

/// The legend and the counts.
fn side_panel(
    canvas: &mut Canvas,
    scene: &Scene,
    bvh: &Bvh,
    (cut, hidden, entered, height): (usize, usize, usize, f32),
    (visited, tested): (u64, u64),
) {
    let hidden = match hidden {
        0 => String::new(),
        n => format!("({n} under 4 px not drawn)"),
    };
    let lines = [
        format!(
            "{} tree, {} objects",
            bvh.kind.name(),
            scene.objects().len()
        ),
        format!("{} nodes, {} levels", bvh.node_count(), bvh.depth + 1),
        format!("cut at y = {height:.3}, the hit's"),
        format!("height: {cut} boxes reach it"),
        hidden,
        "the probe ray's search:".to_string(),
        format!("  entered {entered} boxes before the hit"),
        format!("  visited {visited} nodes"),
        format!("  tested {tested} objects"),
        format!("  (a list tests all {})", scene.objects().len()),
    ];
    for (i, line) in lines.iter().enumerate() {
        let at = Vec2::new(830.0, 90.0 + 26.0 * i as f32);
        canvas.text_px(line, LABEL_SIZE, at, Anchor::Left, palette::BLACK);
    }
    let entries = [
        (Swatch::Line(depth_pen(0, 1)), "box near the root"),
        (Swatch::Line(depth_pen(1, 1)), "box deep in the tree"),
        (Swatch::Line(ENTERED), "box the probe ray entered"),
        (Swatch::Arrow(RAY), "probe ray, seen from above"),
        (Swatch::Dot(palette::BLACK), "its hit"),
    ];
    canvas.legend(Vec2::new(830.0, 380.0), &entries);
}

/// Chapter 8: the tree's boxes at the height of the probe's hit, seen from above, and the
/// boxes the probe ray entered.
pub const BVH_BOXES: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — the tree's boxes at the height where pixel ({x}, {y}) hits",
            d.heading()
        );
        draw(d.scene, d.probes, &title)
    },
};
