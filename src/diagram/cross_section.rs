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

use glam::Vec2;
use tiny_skia::{Color, Pixmap};

use super::{Anchor, Area, Canvas, Drawing, Pen, Section, Swatch, palette, tint};
use crate::camera::Camera;
use crate::intersection::Shape;
use crate::ray::{RayKind, TRange};
use crate::raylog::RayNode;
use crate::scene::{DiagramCut, Scene};

const PLOT: Area = (24.0, 56.0, 860.0, 780.0);

/// In a ray-tree diagram, rays of smaller weight (Fresnel's few per cent off glass) are not
/// drawn: they would bury the paths that matter.
pub const MIN_DRAWN_WEIGHT: f32 = 0.1;

/// What the labels on the rays say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Labels {
    /// Every primary hit with its `t` and normal (chapter 2).
    HitDistances,
    /// The probe pixel's tree: each bounce's weight (chapters 5 and 6).
    Weights,
}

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
pub fn draw(d: &Drawing, labels: Labels, title: &str) -> Pixmap {
    let (scene, camera, probes) = (d.scene, d.camera, d.probes);
    let mut canvas = Canvas::new();
    let Some((probe, probe_ray)) = super::probe_and_ray(probes) else {
        return canvas.into_pixmap();
    };
    canvas.title(title);
    let section = match scene.diagram_cut {
        DiagramCut::Row => Section {
            origin: camera.position,
            x: camera.u,
            y: Section::forward_within(probe_ray.dir, camera.u),
        },
        DiagramCut::Column => {
            // The plane of the column, drawn with the world's up (+y) upwards when it lies in
            // the plane (a camera without roll), so that a level surface looks level.
            let forward = Section::forward_within(probe_ray.dir, camera.v);
            let normal = forward.cross(camera.v).normalize();
            let up = glam::Vec3::Y - glam::Vec3::Y.dot(normal) * normal;
            let y = if up.length() > 1e-3 {
                up.normalize()
            } else {
                camera.v
            };
            let x = y.cross(normal);
            let x = if x.dot(forward) < 0.0 { -x } else { x };
            Section {
                origin: camera.position,
                x,
                y,
            }
        }
    };

    // Sample 0 of each logged pixel: its rays, shadow rays aside (they leave the plane); in
    // a ray tree, only the rays that still carry weight (the main paths, and TIR).
    let rays: Vec<(usize, &RayNode)> = probes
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
        .collect();

    // Bounds: the eye, every hit point, and the cuts of the spheres in front.
    let mut min = Vec2::new(-1.0, -0.6);
    let mut max = Vec2::new(1.0, 1.0);
    let mut cuts = Vec::new();
    for (index, object) in scene.objects.iter().enumerate() {
        if let Shape::Sphere(s) = object.shape {
            if let Some((c, r)) = section.cut_sphere(s.center, s.radius) {
                if c.dot(section.project(camera.position + camera.w)) > 0.0 {
                    min = min.min(c - r);
                    max = max.max(c + r);
                }
                cuts.push((index, c, r));
            }
        }
    }
    // In a ray tree, stay near what the probe looks at: within three times its first hit.
    let near = match labels {
        Labels::HitDistances => 30.0,
        Labels::Weights => probes[0].log.nodes[0]
            .hit
            .map_or(30.0, |h| 3.0 * (h.point - camera.position).length()),
    };
    for (_, n) in &rays {
        if let Some(h) = &n.hit {
            let p = section.project(h.point);
            if p.length() < near {
                min = min.min(p);
                max = max.max(p);
            }
        }
    }
    let margin = (max - min) * 0.08;
    canvas.set_view(min - margin, max + margin, PLOT);
    let (view_min, view_max) = canvas.view_bounds();
    let reach = (view_max - view_min).length() * 2.0;

    // Objects: sphere cuts as discs, planes as lines. Clear ones lightly, mirrors darker.
    let look = |index: usize| {
        let m = &scene.objects[index].material;
        if m.transmission != glam::Vec3::ZERO {
            (Color::from_rgba8(200, 230, 245, 255), palette::SKY_BLUE)
        } else if m.reflectance != glam::Vec3::ZERO {
            (Color::from_rgba8(215, 215, 225, 255), palette::GREY)
        } else {
            (tint(m.color, 0.6), tint(m.color, 0.0))
        }
    };
    for &(index, c, r) in &cuts {
        let (fill, line) = look(index);
        canvas.circle(c, r, Some(fill), Some(Pen::solid(line, 2.0)));
    }
    for (index, object) in scene.objects.iter().enumerate() {
        if let Shape::Plane(p) = object.shape {
            if let Some((foot, dir)) = section.cut_plane(p.point, p.normal) {
                canvas.line(
                    foot - dir * reach,
                    foot + dir * reach,
                    Pen::solid(look(index).1, 4.0),
                );
                let along = 0.35 * (view_max - view_min).length();
                for at in [foot + dir * along, foot - dir * along, foot] {
                    if at.cmpge(view_min).all() && at.cmple(view_max).all() {
                        canvas.label(
                            &object.name,
                            at,
                            &[
                                (Vec2::new(12.0, -14.0), Anchor::Left),
                                (Vec2::new(-12.0, -14.0), Anchor::Right),
                            ],
                            palette::GREY,
                        );
                        break;
                    }
                }
            }
        }
    }
    // Object names above their cuts, placed first so that the ray labels keep clear of them.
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
    for &(i, node) in &rays {
        let o = section.project(node.ray.origin);
        let dir = section.project(node.ray.origin + node.ray.dir) - o;
        let pen = pen_for(node.kind, i == 0, node.hit.is_none());
        match &node.hit {
            Some(h) => canvas.line(o, section.project(h.point), pen),
            None => canvas.line(o, o + dir * reach, pen),
        }
    }
    // Keep labels off the hit points.
    for (_, node) in &rays {
        if let Some(h) = &node.hit {
            let p = canvas.px(section.project(h.point));
            canvas.reserve((p.x - 6.0, p.y - 6.0, p.x + 6.0, p.y + 6.0));
        }
    }
    // Then normals, hit points and labels on top.
    let normal_len = 55.0 / canvas.scale();
    for &(i, node) in &rays {
        let o = section.project(node.ray.origin);
        let dir = (section.project(node.ray.origin + node.ray.dir) - o).normalize_or_zero();
        let side = Vec2::new(dir.y, -dir.x);
        let t_exit = exit_distance(o, dir, view_min, view_max);
        let probe_tree = i == 0;
        match &node.hit {
            // A hit beyond the figure (the floor far away): its t where the ray leaves it.
            Some(h) if (section.project(h.point) - o).length() > t_exit => {
                if labels == Labels::HitDistances || probe_tree {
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
            }
            Some(h) => {
                let p = section.project(h.point);
                let show_normal = labels == Labels::HitDistances || probe_tree;
                if show_normal && node.kind == RayKind::Primary || labels == Labels::HitDistances {
                    let n = section.project(h.point + h.normal) - p;
                    canvas.arrow(p, p + n * normal_len, Pen::solid(palette::GREEN, 2.0));
                    if probe_tree && node.kind == RayKind::Primary {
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
                }
                canvas.dot(p, 4.5, palette::BLACK);
                let m = &scene.objects[h.object].material;
                let text = match labels {
                    Labels::HitDistances => Some(format!("t = {:.2}", h.t)),
                    // At glass or water: the angle of incidence, and what Fresnel made of it.
                    Labels::Weights if probe_tree && m.transmission != glam::Vec3::ZERO => {
                        let (n, eta) = crate::refraction::interface(
                            h.normal,
                            h.front_face,
                            m.ior,
                            m.outside_ior,
                        );
                        let cos_i = (-n.dot(node.ray.dir)).clamp(0.0, 1.0);
                        let theta = cos_i.acos().to_degrees();
                        Some(
                            if crate::refraction::refract(node.ray.dir, n, eta).is_none() {
                                format!(
                                    "θ {theta:.1}° > θc {:.1}°: TIR",
                                    (1.0 / eta).asin().to_degrees()
                                )
                            } else {
                                format!(
                                    "θ {theta:.1}°: R {:.2}",
                                    crate::refraction::fresnel_exact(cos_i, eta)
                                )
                            },
                        )
                    }
                    Labels::Weights if probe_tree && node.kind != RayKind::Primary => {
                        Some(format!(
                            "{} {}: w {:.2}",
                            node.kind.name(),
                            node.depth,
                            node.weight.max_element()
                        ))
                    }
                    Labels::Weights => None,
                };
                if let Some(text) = text {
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
            }
            None => {
                if labels == Labels::HitDistances || probe_tree {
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
    }
    canvas.scale_bar();
    canvas.frame(PLOT);

    let probe_entry = format!("probe pixel ({}, {})", probe.x, probe.y);
    let mut legend = vec![
        (
            Swatch::Line(pen_for(RayKind::Primary, false, false)),
            "primary ray, to its hit".to_string(),
        ),
        (
            Swatch::Line(pen_for(RayKind::Primary, false, true)),
            "primary ray that misses".to_string(),
        ),
        (
            Swatch::Line(pen_for(RayKind::Primary, true, false)),
            probe_entry,
        ),
    ];
    for (kind, text) in [
        (RayKind::Reflection, "reflected ray"),
        (RayKind::Refraction, "refracted ray"),
    ] {
        if rays.iter().any(|(_, n)| n.kind == kind) {
            legend.push((Swatch::Line(pen_for(kind, false, false)), text.to_string()));
        }
    }
    legend.push((
        Swatch::Dot(palette::BLACK),
        if labels == Labels::HitDistances {
            "hit point, with its t"
        } else {
            "hit point"
        }
        .to_string(),
    ));
    legend.push((
        Swatch::Arrow(Pen::solid(palette::GREEN, 2.0)),
        "outward normal N".to_string(),
    ));
    legend.push((
        Swatch::Fill(palette::LIGHT_GREY),
        "object cut by the plane".to_string(),
    ));
    if labels == Labels::Weights {
        legend.push((
            Swatch::Line(Pen::solid(palette::WHITE, 0.1)),
            "w: weight of the bounce".to_string(),
        ));
        if rays.iter().any(|(_, n)| n.kind == RayKind::Refraction) {
            legend.push((
                Swatch::Line(Pen::solid(palette::WHITE, 0.1)),
                "θ: angle of incidence".to_string(),
            ));
            legend.push((
                Swatch::Line(Pen::solid(palette::WHITE, 0.1)),
                format!("weight < {MIN_DRAWN_WEIGHT}: not drawn"),
            ));
        }
    }
    let entries: Vec<(Swatch, &str)> = legend
        .iter()
        .map(|(s, t)| (s.clone(), t.as_str()))
        .collect();
    canvas.legend(Vec2::new(878.0, 56.0), &entries);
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

/// Thirteen pixels for a refraction bundle: along the probe's row across the sphere the
/// probe pixel looks at, or, for a scene cut along columns, down the probe's column.
pub fn bundle(scene: &Scene, camera: &Camera, probe: (u32, u32)) -> Vec<(u32, u32)> {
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
    let sphere = scene.closest_hit(&ray, TRange::FORWARD).and_then(|h| {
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
