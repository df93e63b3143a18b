//! A probe pixel's ray tree as text: what `--explain X,Y` prints, and what the snapshot
//! tests keep.

use std::fmt::Write as _;

use glam::Vec3;

use super::{LightNote, PixelLog, Pruned};
use crate::ray::RayKind;
use crate::scene::Scene;

/// A number with 4 decimals, `-0.0000` written as `0.0000`, so that text snapshots change
/// only when something real changes.
pub fn num(x: f32) -> String {
    let s = format!("{x:.4}");
    if s == "-0.0000" {
        "0.0000".to_string()
    } else {
        s
    }
}

/// A vector as `(x, y, z)` with [`num`].
pub fn vec3(v: Vec3) -> String {
    format!("({}, {}, {})", num(v.x), num(v.y), num(v.z))
}

/// The ray tree of a probe pixel as text: what `--explain X,Y` prints and what the snapshot
/// tests keep.
pub fn explain(pixel: &PixelLog, scene: &Scene) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "pixel ({}, {}): {} sample{}, colour (linear RGB) {}",
        pixel.x,
        pixel.y,
        pixel.samples,
        if pixel.samples == 1 { "" } else { "s" },
        vec3(pixel.color)
    );
    let keys = pixel.log.keys();
    for (index, node) in pixel.log.nodes.iter().enumerate() {
        let indent = "  ".repeat(node.depth as usize + 1);
        if node.parent.is_none() {
            let _ = writeln!(out, "{indent}sample {}", node.sample);
        }
        let weight = match node.kind {
            RayKind::Reflection | RayKind::Refraction => format!(", weight {}", vec3(node.weight)),
            RayKind::Primary | RayKind::Shadow => String::new(),
        };
        let _ = writeln!(
            out,
            "{indent}{} {} ray from {} dir {}, t in ({}, {}){weight}",
            keys[index],
            node.kind.name(),
            vec3(node.ray.origin()),
            vec3(node.ray.dir()),
            num(node.range.min()),
            num(node.range.max()),
        );
        match &node.hit {
            Some(h) => {
                let _ = writeln!(
                    out,
                    "{indent}   hit \"{}\" at t = {}, point {}, normal {}, {} face",
                    scene.objects()[h.object].name,
                    num(h.t),
                    vec3(h.point),
                    vec3(h.normal),
                    if h.front_face { "front" } else { "back" }
                );
            }
            None => {
                let _ = writeln!(out, "{indent}   miss");
            }
        }
        for note in pixel.log.pruned.iter().filter(|n| n.parent == Some(index)) {
            let _ = writeln!(
                out,
                "{indent}   {} ray not traced: {} (weight {})",
                note.kind.name(),
                match note.reason {
                    Pruned::Depth => "max depth reached",
                    Pruned::Weight => "weight below min weight",
                },
                vec3(note.weight)
            );
        }
        for note in pixel.log.lights_at(index) {
            let _ = writeln!(out, "{indent}   {}", light_line(note, scene));
        }
    }
    out
}

/// What one light did at a hit, as `explain` prints it.
fn light_line(note: &LightNote, scene: &Scene) -> String {
    let light = scene.lights.get(note.light);
    let what = if note.n_dot_l <= 0.0 {
        "behind the surface, adds nothing".to_string()
    } else if note.shadowed {
        "in shadow, adds nothing".to_string()
    } else {
        format!(
            "r·v = {}, diffuse {}, specular {}",
            num(note.r_dot_v),
            vec3(note.diffuse),
            vec3(note.specular)
        )
    };
    format!(
        "light {} at {}: n·l = {}, {what}",
        note.light,
        light.map_or("?".into(), |l| vec3(l.position())),
        num(note.n_dot_l),
    )
}
