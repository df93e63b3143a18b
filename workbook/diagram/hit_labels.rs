//! The hit points of a cross-section: normals, dots, and the labels that say what each hit
//! was (its `t`, or in a ray tree its weight, angle of incidence and Fresnel reflectance).

use glam::{Vec2, Vec3};

use super::canvas::Canvas;
use super::kit::{Anchor, Pen, Section, palette};
use crate::intersection::Hit;
use crate::ray::RayKind;
use crate::raylog::RayNode;
use crate::refraction;
use crate::scene::Scene;

/// What the labels on the rays say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Labels {
    /// Every primary hit with its `t` and normal (chapter 2).
    HitDistances,
    /// The probe pixel's tree: each bounce's weight (chapters 5 and 6).
    Weights,
    /// The probe pixel's tree in the symbols of Whitted's 1980 paper (chapter 12): `S` and
    /// `T` for the light brought back along `R` and `P`, the constant `k_s` and `k_t` at
    /// glass.
    Paper,
}

/// A logged ray to draw, with the index of its pixel in the probes (0: the probe).
pub(super) type Drawn<'a> = (usize, &'a RayNode);

/// Which kinds of probe-tree label were drawn, so that the legend explains those and no
/// others.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Noted {
    /// `w`: a bounce's weight.
    pub(super) weights: bool,
    /// `θ` and `R`: the angle of incidence and Fresnel's reflectance, at glass or water.
    pub(super) angles: bool,
    /// The paper's symbols: `S` and `T` (with depth and weight), `k_s` and `k_t`.
    pub(super) paper: bool,
}

/// Normals, hit points and labels, on top of the rays; returns which labels were drawn.
pub(super) fn draw_hits(
    canvas: &mut Canvas,
    scene: &Scene,
    section: &Section,
    rays: &[Drawn],
    labels: Labels,
) -> Noted {
    let mut noted = Noted::default();
    let (view_min, view_max) = canvas.view_bounds();
    for &(i, node) in rays {
        let o = section.project(node.ray.origin());
        let dir = (section.project(node.ray.origin() + node.ray.dir()) - o).normalize_or_zero();
        let t_exit = exit_distance(o, dir, view_min, view_max);
        let shown = labels == Labels::HitDistances || i == 0;
        // Where the ray leaves the view, pulled back inside it.
        let edge = o + dir * (t_exit * 0.93);
        match &node.hit {
            // A hit beyond the figure (the floor far away): its t where the ray leaves it.
            Some(h) if (section.project(h.point) - o).length() > t_exit => {
                if shown {
                    let text = format!("t = {:.0} →", h.t);
                    let offsets = [
                        (Vec2::new(14.0, 0.0), Anchor::Left),
                        (Vec2::new(-14.0, 0.0), Anchor::Right),
                    ];
                    canvas.label(&text, edge, &offsets, palette::BLACK);
                }
            }
            Some(h) => {
                let drawn = (i == 0, node, h);
                draw_hit(canvas, scene, section, drawn, (dir, labels), &mut noted);
            }
            None => {
                if shown {
                    let offsets = [
                        (Vec2::new(0.0, 0.0), Anchor::Center),
                        (Vec2::new(0.0, 22.0), Anchor::Center),
                        (Vec2::new(10.0, 0.0), Anchor::Left),
                        (Vec2::new(-10.0, 0.0), Anchor::Right),
                        (Vec2::new(0.0, -22.0), Anchor::Center),
                        (Vec2::new(-30.0, -30.0), Anchor::Center),
                        (Vec2::new(30.0, -30.0), Anchor::Center),
                    ];
                    canvas.label("miss", edge, &offsets, palette::GREY);
                }
            }
        }
    }
    noted
}

/// One hit inside the view: its normal (for primary rays, or every hit in chapter 2), its
/// dot, and its label. `probe_tree` says whether the ray is the probe pixel's.
fn draw_hit(
    canvas: &mut Canvas,
    scene: &Scene,
    section: &Section,
    (probe_tree, node, h): (bool, &RayNode, &Hit),
    (dir, labels): (Vec2, Labels),
    noted: &mut Noted,
) {
    let p = section.project(h.point);
    let show_normal = labels == Labels::HitDistances || probe_tree;
    if show_normal && node.kind == RayKind::Primary || labels == Labels::HitDistances {
        let normal_len = 55.0 / canvas.scale();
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
    let text = match labels {
        Labels::HitDistances => Some(format!("t = {:.2}", h.t)),
        Labels::Weights if probe_tree => weight_label(scene, node, h, noted),
        Labels::Paper if probe_tree => paper_label(scene, node, h, noted),
        Labels::Weights | Labels::Paper => None,
    };
    if let Some(text) = text {
        canvas.label(
            &text,
            p,
            &label_offsets(Vec2::new(dir.y, -dir.x)),
            palette::BLACK,
        );
    }
}

/// In the probe's ray tree: at glass or water, the angle of incidence and what Fresnel made
/// of it; at another bounce, the ray's kind, depth and weight.
fn weight_label(scene: &Scene, node: &RayNode, h: &Hit, noted: &mut Noted) -> Option<String> {
    let m = &scene.objects()[h.object].material;
    if m.transmission != Vec3::ZERO {
        noted.angles = true;
        let (n, eta) = refraction::interface(h.normal, h.front_face, m.ior, m.outside_ior);
        let cos_i = (-n.dot(node.ray.dir())).clamp(0.0, 1.0);
        let theta = cos_i.acos().to_degrees();
        return Some(if refraction::refract(node.ray.dir(), n, eta).is_none() {
            let critical = (1.0 / eta).asin().to_degrees();
            format!("θ {theta:.1}° > θc {critical:.1}°: TIR")
        } else {
            let r = refraction::fresnel_exact(cos_i, eta);
            format!("θ {theta:.1}°: R {r:.2}")
        });
    }
    (node.kind != RayKind::Primary).then(|| {
        noted.weights = true;
        let w = node.weight.max_element();
        format!("{} {}: w {w:.2}", node.kind.name(), node.depth)
    })
}

/// In the probe's ray tree, in the paper's symbols: at glass, the angle of incidence and
/// the paper's constant weights (or, past the critical angle, that `T` has no direction);
/// at another bounce, what the ray brings back (`S` along a reflected ray `R`, `T` along a
/// refracted ray `P`), its depth and its weight.
fn paper_label(scene: &Scene, node: &RayNode, h: &Hit, noted: &mut Noted) -> Option<String> {
    let m = &scene.objects()[h.object].material;
    noted.paper = true;
    if m.transmission != Vec3::ZERO {
        let (n, eta) = refraction::interface(h.normal, h.front_face, m.ior, m.outside_ior);
        let cos_i = (-n.dot(node.ray.dir())).clamp(0.0, 1.0);
        let theta = cos_i.acos().to_degrees();
        let k_t = m.transmission.max_element();
        return Some(if refraction::refract(node.ray.dir(), n, eta).is_none() {
            format!("θ {theta:.1}°: no P, T = 0; k_s {}", m.specular)
        } else {
            format!("θ {theta:.1}°: k_s {}, k_t {k_t}", m.specular)
        });
    }
    let symbol = match node.kind {
        RayKind::Reflection => "S along R",
        RayKind::Refraction => "T along P",
        _ => return None,
    };
    let w = node.weight.max_element();
    Some(format!("{symbol}, depth {}: w {w:.2}", node.depth))
}

/// Where a hit's label may go, in order of preference: to either side of the ray (`side` is
/// the ray's direction turned a right angle), then below, above, and further out.
fn label_offsets(side: Vec2) -> [(Vec2, Anchor); 8] {
    let s = side * 14.0;
    let (right, left) = if s.x >= 0.0 {
        (Anchor::Left, Anchor::Right)
    } else {
        (Anchor::Right, Anchor::Left)
    };
    [
        (Vec2::new(s.x, -s.y), right),
        (Vec2::new(-s.x, s.y), left),
        (Vec2::new(12.0, 18.0), Anchor::Left),
        (Vec2::new(-12.0, 18.0), Anchor::Right),
        (Vec2::new(12.0, -22.0), Anchor::Left),
        (Vec2::new(-12.0, -22.0), Anchor::Right),
        (Vec2::new(30.0, 34.0), Anchor::Left),
        (Vec2::new(-30.0, 34.0), Anchor::Right),
    ]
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
