//! The cross-section's legend: the styles of ray drawn, the lights and shadow rays, and what
//! the labels mean, each entry only where the diagram drew it.

use glam::Vec2;

use super::{Drawn, Labels, MIN_DRAWN_WEIGHT, Noted, SHADOW_BLOCKED, SHADOW_CLEAR, pen_for};
use crate::diagram::canvas::Canvas;
use crate::diagram::kit::{Pen, Swatch, palette};
use crate::ray::RayKind;
use crate::raylog::PixelLog;

/// The legend: the styles drawn, and what the labels mean.
pub(super) fn legend(
    canvas: &mut Canvas,
    probe: &PixelLog,
    rays: &[Drawn],
    (labels, noted, (clear, blocked)): (Labels, Noted, (bool, bool)),
) {
    let mut legend = ray_entries(probe, rays, labels);
    let paper = labels == Labels::Paper;
    let hit_text = match labels {
        Labels::HitDistances => "hit point, with its t",
        Labels::Weights | Labels::Paper => "hit point",
    };
    if clear || blocked {
        legend.push((
            Swatch::Dot(palette::ORANGE),
            "light (projected)".to_string(),
        ));
    }
    if clear {
        let text = match paper {
            true => "shadow ray along L_j",
            false => "shadow ray to a light",
        };
        legend.push((Swatch::Line(SHADOW_CLEAR), text.to_string()));
    }
    if blocked {
        let text = "shadow ray, blocked";
        legend.push((Swatch::Line(SHADOW_BLOCKED), text.to_string()));
    }
    legend.push((Swatch::Dot(palette::BLACK), hit_text.to_string()));
    let normal = Swatch::Arrow(Pen::solid(palette::GREEN, 2.0));
    legend.push((normal, "outward normal N".to_string()));
    let cut = Swatch::Fill(palette::LIGHT_GREY);
    legend.push((cut, "object cut by the plane".to_string()));
    let refracted = rays.iter().any(|(_, n)| n.kind == RayKind::Refraction);
    legend.extend(label_entries(labels, noted, refracted));
    let entries: Vec<(Swatch, &str)> = legend
        .iter()
        .map(|(s, t)| (s.clone(), t.as_str()))
        .collect();
    canvas.legend(Vec2::new(878.0, 56.0), &entries);
}

/// The rays' entries: the other pixels' primary rays (to a hit, or missing), the probe's,
/// the reflected and refracted rays drawn, and the dashed style of a ray meeting nothing.
fn ray_entries(probe: &PixelLog, rays: &[Drawn], labels: Labels) -> Vec<(Swatch, String)> {
    let line = |kind, probe, miss| Swatch::Line(pen_for(kind, probe, miss));
    // The other pixels' primary rays, as drawn: to a hit, or missing everything.
    let other_primary = |miss: bool| {
        (rays.iter()).any(|(i, n)| *i != 0 && n.kind == RayKind::Primary && n.hit.is_none() == miss)
    };
    let mut legend = Vec::new();
    for (miss, text) in [
        (false, "primary ray, to its hit"),
        (true, "primary ray that misses"),
    ] {
        if other_primary(miss) {
            legend.push((line(RayKind::Primary, false, miss), text.to_string()));
        }
    }
    legend.push((
        line(RayKind::Primary, true, false),
        format!("probe pixel ({}, {})", probe.x, probe.y),
    ));
    let drawn = |kind| rays.iter().any(|(_, n)| n.kind == kind);
    let (reflected, refracted) = match labels == Labels::Paper {
        true => ("reflected ray, along R", "refracted ray, along P"),
        false => ("reflected ray", "refracted ray"),
    };
    for (kind, text) in [
        (RayKind::Reflection, reflected),
        (RayKind::Refraction, refracted),
    ] {
        if drawn(kind) {
            legend.push((line(kind, false, false), text.to_string()));
        }
    }
    // A reflected or refracted ray that meets nothing is drawn dashed in its own colour:
    // the swatch shows the first such ray's.
    let missing = (rays.iter()).find(|(_, n)| n.kind != RayKind::Primary && n.hit.is_none());
    if let Some((i, n)) = missing {
        let dashed = Swatch::Line(pen_for(n.kind, *i == 0, true));
        legend.push((dashed, "dashed: meets nothing".to_string()));
    }
    legend
}

/// What the labels beside the rays mean, for the labels this diagram wrote.
fn label_entries(labels: Labels, noted: Noted, refracted: bool) -> Vec<(Swatch, String)> {
    let note = || Swatch::Line(Pen::solid(palette::WHITE, 0.1));
    let mut legend = Vec::new();
    if noted.weights {
        legend.push((note(), "w: weight of the bounce".to_string()));
    }
    if noted.angles {
        legend.push((note(), "θ: angle of incidence".to_string()));
        legend.push((note(), "R: Fresnel reflectance".to_string()));
    }
    if noted.paper {
        legend.push((note(), "S, T: light along R, P".to_string()));
        legend.push((note(), "k_s, k_t: constants".to_string()));
        legend.push((note(), "w: weight from the eye".to_string()));
    }
    if labels != Labels::HitDistances && refracted {
        legend.push((note(), format!("weight < {MIN_DRAWN_WEIGHT}: not drawn")));
    }
    legend
}
