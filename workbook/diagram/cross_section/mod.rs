//! The scene cut along one pixel row (or column), with the rays that were traced in it:
//! chapter 2's diagram, and chapters 5 and 6's ray trees.
//!
//! Every primary ray of a pixel row lies in one plane through the eye (spanned by the
//! camera's right vector `u` and the row's forward direction), so a cut through that plane
//! shows them exactly; likewise a pixel column with the camera's `v`. A reflected or
//! refracted ray stays in that plane when the surface normal lies in it (a mirror
//! perpendicular to the plane, a sphere whose centre is in it, a level water surface seen
//! along a column); otherwise it is drawn projected. Spheres appear as the circles the plane
//! cuts from them, planes as lines. Each traced ray is drawn to its hit point; rays that hit
//! nothing run on, dashed, to the edge.

use glam::{Vec2, Vec3};
use tiny_skia::Color;

use super::canvas::Canvas;
use super::hit_labels;
use super::kit::{Anchor, Area, Pen, Section, palette, tint};
use crate::camera::Camera;
use crate::intersection::Shape;
use crate::own::figure::{Drawing, Figure};
use crate::ray::{RayKind, TRange};
use crate::raylog::PixelLog;
use crate::scene::{DiagramCut, Scene};
pub use hit_labels::Labels;
use hit_labels::{Drawn, Noted};

mod diagrams;
mod legend;
pub use diagrams::{REFLECTION_PATH, REFRACTION_BUNDLE, ROW_HITS, WHITTED1980, paper_tree};
use legend::legend;

const PLOT: Area = (24.0, 56.0, 860.0, 780.0);

/// In a ray-tree diagram, rays of smaller weight (Fresnel's few per cent off glass) are not
/// drawn: they would bury the paths that matter.
pub const MIN_DRAWN_WEIGHT: f32 = 0.1;

/// The columns of the probe's row whose rays the diagram shows: eleven across the image.
pub fn row_columns(width: u32) -> Vec<u32> {
    (0..11)
        .map(|k| ((k as f32 + 0.5) * width as f32 / 11.0) as u32)
        .collect()
}

fn pen_for(kind: RayKind, probe: bool, miss: bool) -> Pen {
    let color = match (kind, probe) {
        (RayKind::Primary, true) => palette::VERMILION,
        (RayKind::Primary, false) => palette::BLUE,
        (RayKind::Reflection, _) => palette::PURPLE,
        (RayKind::Refraction, _) => palette::SKY_BLUE,
        (RayKind::Shadow, _) => palette::GREEN,
    };
    let width = if probe { 3.0 } else { 1.8 };
    match (miss, kind) {
        (true, RayKind::Primary) if !probe => Pen::dashed(palette::GREY, width),
        (true, _) => Pen::dashed(color, width),
        (false, _) => Pen::solid(color, width),
    }
}

/// Draws the cut through the probe pixel's row or column (`probes[0]` is the probe).
pub fn draw(d: &Drawing, labels: Labels, shadow_rays: bool, title: &str) -> Figure {
    let mut canvas = Canvas::new();
    let Some((probe, probe_ray)) = super::probe::probe_and_ray(d.probes) else {
        return canvas.into_figure();
    };
    canvas.title(title);
    let section = section_plane(d.scene.diagram_cut, d.camera, probe_ray.dir());
    let rays = drawn_rays(d.probes, labels);
    let cuts = sphere_cuts(d.scene, &section);
    frame_view(&mut canvas, d, &section, &cuts, &rays, labels);
    draw_objects(&mut canvas, d.scene, &section, &cuts);
    draw_rays(&mut canvas, &section, &rays);
    // The probe's shadow rays, in chapter 5's ray tree: the tree `--explain` prints has
    // them, so the picture shows them too.
    let shadows = match shadow_rays {
        true => draw_shadow_rays(&mut canvas, d.scene, &section, probe),
        false => (false, false),
    };
    let noted = hit_labels::draw_hits(&mut canvas, d.scene, &section, &rays, labels);
    canvas.scale_bar();
    canvas.frame(PLOT);
    legend(&mut canvas, probe, &rays, (labels, noted, shadows));
    canvas.into_figure()
}

/// A shadow ray that reaches its light, and one that something blocks.
const SHADOW_CLEAR: Pen = Pen::dashed(palette::GREEN, 1.5);
const SHADOW_BLOCKED: Pen = Pen::solid(palette::GREY, 1.5);

/// The probe's shadow rays from the hits drawn (sample 0; from a ray too weak to be drawn,
/// none), projected into the plane (they mostly leave it): to the light when it is clear,
/// to the blocker's hit point, marked, when not. Returns whether any clear and any blocked
/// ray was drawn.
fn draw_shadow_rays(
    canvas: &mut Canvas,
    scene: &Scene,
    section: &Section,
    probe: &PixelLog,
) -> (bool, bool) {
    let (mut clear, mut blocked) = (false, false);
    let nodes = &probe.log.nodes;
    let drawn = |i: usize| nodes[i].weight.max_element() >= MIN_DRAWN_WEIGHT;
    let shadow = (nodes.iter())
        .filter(|n| n.sample == 0 && n.kind == RayKind::Shadow)
        .filter(|n| n.parent.is_some_and(drawn));
    for node in shadow {
        let o = section.project(node.ray.origin());
        let light = section.project(node.ray.at(node.range.max()));
        match &node.hit {
            None => {
                canvas.line(o, light, SHADOW_CLEAR);
                clear = true;
            }
            Some(h) => {
                let at = section.project(h.point);
                canvas.line(o, at, SHADOW_BLOCKED);
                canvas.dot(at, 4.0, palette::VERMILION);
                blocked = true;
            }
        }
    }
    // Where the lights are, as the plane sees them (each shadow ray ends at its light).
    for (k, light) in scene.lights.iter().enumerate() {
        let light = section.project(light.position());
        let around = [
            (Vec2::new(10.0, -10.0), Anchor::Left),
            (Vec2::new(-10.0, -10.0), Anchor::Right),
            (Vec2::new(10.0, 12.0), Anchor::Left),
            (Vec2::new(-10.0, 12.0), Anchor::Right),
            (Vec2::new(0.0, -16.0), Anchor::Center),
            (Vec2::new(0.0, 18.0), Anchor::Center),
        ];
        canvas.dot(light, 6.0, palette::ORANGE);
        canvas.label(&format!("light {k}"), light, &around, palette::BLACK);
    }
    (clear, blocked)
}

/// The plane of the cut: through the eye, along the camera's right and the probe ray's
/// forward (a row), or along its up (a column).
fn section_plane(cut: DiagramCut, camera: &Camera, probe_dir: Vec3) -> Section {
    match cut {
        DiagramCut::Row => Section {
            origin: camera.position(),
            x: camera.u(),
            y: Section::forward_within(probe_dir, camera.u()),
        },
        DiagramCut::Column => {
            // The plane of the column, drawn with the world's up (+y) upwards when it lies in
            // the plane (a camera without roll), so that a level surface looks level.
            let forward = Section::forward_within(probe_dir, camera.v());
            let normal = forward.cross(camera.v()).normalize();
            let up = Vec3::Y - Vec3::Y.dot(normal) * normal;
            let y = if up.length() > 1e-3 {
                up.normalize()
            } else {
                camera.v()
            };
            let x = y.cross(normal);
            let x = if x.dot(forward) < 0.0 { -x } else { x };
            Section {
                origin: camera.position(),
                x,
                y,
            }
        }
    }
}

/// Sample 0 of each logged pixel: its rays, shadow rays aside (they leave the plane); in a
/// ray tree, only the rays that still carry weight (the main paths, and TIR).
fn drawn_rays(probes: &[PixelLog], labels: Labels) -> Vec<Drawn<'_>> {
    probes
        .iter()
        .enumerate()
        .flat_map(|(i, p)| {
            p.log
                .nodes
                .iter()
                .filter(|n| n.sample == 0 && n.kind != RayKind::Shadow)
                .map(move |n| (i, n))
        })
        .filter(|(_, n)| {
            labels == Labels::HitDistances || n.weight.max_element() >= MIN_DRAWN_WEIGHT
        })
        .collect()
}

/// The spheres the plane cuts: object index, centre and radius of the cut.
fn sphere_cuts(scene: &Scene, section: &Section) -> Vec<(usize, Vec2, f32)> {
    let mut cuts = Vec::new();
    for (index, object) in scene.objects().iter().enumerate() {
        match object.shape() {
            Shape::Sphere(s) => {
                if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                    cuts.push((index, c, r));
                }
            }
            Shape::Plane(_) | Shape::Triangle(_) => {}
        }
    }
    cuts
}

/// Sets the view: the eye, the cuts of the spheres in front, and every hit point near what
/// the probe looks at (within three times its first hit, for a bundle of pixels' trees;
/// all of them for one pixel's tree).
fn frame_view(
    canvas: &mut Canvas,
    d: &Drawing,
    section: &Section,
    cuts: &[(usize, Vec2, f32)],
    rays: &[Drawn],
    labels: Labels,
) {
    let camera = d.camera;
    let (mut min, mut max) = (Vec2::new(-1.0, -0.6), Vec2::new(1.0, 1.0));
    let ahead = section.project(camera.position() + camera.w());
    for &(_, c, r) in cuts.iter().filter(|(_, c, _)| c.dot(ahead) > 0.0) {
        min = min.min(c - r);
        max = max.max(c + r);
    }
    let near = match labels {
        Labels::HitDistances => 30.0,
        // One pixel's tree (chapter 5): all of it, every bounce in the frame.
        Labels::Weights | Labels::Paper if d.probes.len() == 1 => f32::INFINITY,
        Labels::Weights | Labels::Paper => d.probes[0].log.nodes[0]
            .hit
            .map_or(30.0, |h| 3.0 * (h.point - camera.position()).length()),
    };
    for h in rays.iter().filter_map(|(_, n)| n.hit.as_ref()) {
        let p = section.project(h.point);
        if p.length() < near {
            min = min.min(p);
            max = max.max(p);
        }
    }
    let margin = (max - min) * 0.08;
    canvas.set_view(min - margin, max + margin, PLOT);
}

/// How far a line must run to cross the whole view.
fn reach(canvas: &Canvas) -> f32 {
    let (view_min, view_max) = canvas.view_bounds();
    (view_max - view_min).length() * 2.0
}

/// Fill and outline of an object: clear ones lightly, mirrors darker, others their colour.
fn look(scene: &Scene, index: usize) -> (Color, Color) {
    let m = &scene.objects()[index].material;
    if m.transmission != Vec3::ZERO {
        (Color::from_rgba8(200, 230, 245, 255), palette::SKY_BLUE)
    } else if m.reflectance != Vec3::ZERO {
        (Color::from_rgba8(215, 215, 225, 255), palette::GREY)
    } else {
        (tint(m.color, 0.6), tint(m.color, 0.0))
    }
}

/// Objects: sphere cuts as discs, planes as lines, with their names; the eye.
fn draw_objects(
    canvas: &mut Canvas,
    scene: &Scene,
    section: &Section,
    cuts: &[(usize, Vec2, f32)],
) {
    for &(index, c, r) in cuts {
        let (fill, line) = look(scene, index);
        canvas.circle(c, r, Some(fill), Some(Pen::solid(line, 2.0)));
    }
    for (index, object) in scene.objects().iter().enumerate() {
        match object.shape() {
            Shape::Plane(p) => {
                if let Some((foot, dir)) = section.cut_plane(p.point(), p.normal()) {
                    draw_plane(canvas, &object.name, foot, dir, look(scene, index).1);
                }
            }
            Shape::Triangle(t) => {
                if let Some((a, b)) = section.cut_triangle(t.corners()) {
                    canvas.line(a, b, Pen::solid(look(scene, index).1, 2.0));
                }
            }
            Shape::Sphere(_) => {}
        }
    }
    // Object names above their cuts, placed first so that the ray labels keep clear of them.
    for &(index, c, r) in cuts {
        canvas.label(
            &scene.objects()[index].name,
            c + Vec2::new(0.0, r),
            &[
                (Vec2::new(0.0, -14.0), Anchor::Center),
                (Vec2::new(0.0, -36.0), Anchor::Center),
                (Vec2::new(-14.0, -8.0), Anchor::Right),
                (Vec2::new(14.0, -8.0), Anchor::Left),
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
}

/// A plane's cut, the line through `foot` along `dir`, named where the name fits the view.
fn draw_plane(canvas: &mut Canvas, name: &str, foot: Vec2, dir: Vec2, color: Color) {
    let reach = reach(canvas);
    let (view_min, view_max) = canvas.view_bounds();
    canvas.line(
        foot - dir * reach,
        foot + dir * reach,
        Pen::solid(color, 4.0),
    );
    let along = 0.35 * (view_max - view_min).length();
    let inside = |at: &Vec2| at.cmpge(view_min).all() && at.cmple(view_max).all();
    if let Some(at) = [foot + dir * along, foot - dir * along, foot]
        .into_iter()
        .find(inside)
    {
        canvas.label(
            name,
            at,
            &[
                (Vec2::new(12.0, -14.0), Anchor::Left),
                (Vec2::new(-12.0, -14.0), Anchor::Right),
            ],
            palette::GREY,
        );
    }
}

/// The rays: to the hit, or dashed to the edge for a miss; then the hit points are kept
/// clear of labels.
fn draw_rays(canvas: &mut Canvas, section: &Section, rays: &[Drawn]) {
    let reach = reach(canvas);
    for &(i, node) in rays {
        let o = section.project(node.ray.origin());
        let dir = section.project(node.ray.origin() + node.ray.dir()) - o;
        let pen = pen_for(node.kind, i == 0, node.hit.is_none());
        match &node.hit {
            Some(h) => canvas.line(o, section.project(h.point), pen),
            None => canvas.line(o, o + dir * reach, pen),
        }
    }
    for h in rays.iter().filter_map(|(_, n)| n.hit.as_ref()) {
        let p = canvas.px(section.project(h.point));
        canvas.reserve((p.x - 6.0, p.y - 6.0, p.x + 6.0, p.y + 6.0));
    }
}

/// Thirteen pixels for a refraction bundle: along the probe's row across the sphere the
/// probe pixel looks at, or, for a scene cut along columns, down the probe's column.
pub fn bundle(scene: &Scene, camera: &Camera, probe: (u32, u32)) -> Vec<(u32, u32)> {
    let n = 13;
    if scene.diagram_cut == DiagramCut::Column {
        return (0..n)
            .map(|k| {
                (
                    probe.0,
                    ((k as f32 + 0.5) * camera.height() as f32 / n as f32) as u32,
                )
            })
            .collect();
    }
    let ray = camera.primary_ray(probe.0, probe.1, 0);
    let sphere = scene.closest_hit(&ray, TRange::FORWARD).and_then(|h| {
        match scene.objects()[h.object].shape() {
            Shape::Sphere(s) => Some(s),
            Shape::Plane(_) | Shape::Triangle(_) => None,
        }
    });
    let Some(s) = sphere else { return Vec::new() };
    // The sphere's silhouette along the row: where its leftmost and rightmost points land.
    let side = |sign: f32| {
        camera
            .pixel_of(s.center() + sign * s.radius() * camera.u() - camera.position())
            .map(|p| p.0)
    };
    let (Some(x0), Some(x1)) = (side(-1.0), side(1.0)) else {
        return Vec::new();
    };
    let (x0, x1) = (x0.max(0.0), x1.min(camera.width() as f32 - 1.0));
    (0..n)
        .map(|k| {
            (
                (x0 + (x1 - x0) * (k as f32 + 0.5) / n as f32) as u32,
                probe.1,
            )
        })
        .collect()
}
