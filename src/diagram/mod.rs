//! Ray diagrams: figures for a slide, drawn with tiny-skia from the rays in a
//! [`RayLog`](crate::raylog::RayLog).
//!
//! A diagram is a 2-D section of the scene: a plane through the eye spanned by two unit
//! vectors ([`Section`], in the drawing [`kit`]). Every traced ray that lies in that plane is drawn where it really
//! went; objects are drawn as their cut through the plane (a sphere cut by a plane is a
//! circle). The [`Canvas`] maps section coordinates to pixels with one uniform scale, so
//! angles and lengths on the figure are true.
//!
//! - [`camera_fan`]: chapter 1, eye, image plane, pixel grid, a fan of primary rays, the
//!   field of view;
//! - [`cross_section`]: chapter 2, objects cut by the plane of a pixel row, rays with their hit
//!   points labelled with `t`, and misses; chapters 5 and 6, whole ray trees in that cut;
//! - [`vectors`]: chapter 3, N, L, V and R at one hit, with the numbers of each term;
//! - [`shadow_rays`]: chapter 4, the shadow rays of one hit, lit or blocked, with `t_max`;
//! - [`tree`]: chapter 7, one pixel's ray tree, with weights and the branches each rule cut;
//! - [`heatmap`]: chapter 7, a per-pixel count (depth reached, rays traced) as a heat map;
//! - [`bvh_boxes`]: chapter 8, the tree's boxes at the height of the probe's hit;
//! - [`dispersion`]: chapter 9, the probe's ray split by wavelength;
//! - [`samplers`], [`lens`], [`light_samples`]: chapter 10, where each sampler puts the
//!   probe's rays, the lens with a bundle through the pixel, and the area lights as the
//!   probe's hit sees them, with the blocked samples marked.

mod audit;
pub mod bvh_boxes;
pub mod camera_fan;
pub mod canvas;
pub mod card;
mod chain;
pub mod cross_section;
pub mod dispersion;
pub mod heatmap;
mod hit_labels;
pub mod kit;
pub mod labels;
pub mod lens;
pub mod light_samples;
pub mod samplers;
pub mod shadow_rays;
pub mod text;
pub mod tree;
mod tree_nodes;
pub mod vectors;

use glam::{Vec2, Vec3};
use tiny_skia::{Color, Pixmap};

use crate::camera::Camera;
use crate::intersection::Hit;
use crate::output::{PngColor, write_png_atomic};
use crate::ray::Ray;
use crate::raylog::{PixelLog, RayNode};
use crate::scene::Scene;

pub use crate::own::figure::{Diagram, Drawing, Figure, Pixel};
pub use canvas::Canvas;
pub use kit::*;

/// No pixel but the probe.
fn probe_only(_: &Scene, _: &Camera, _: (u32, u32)) -> Vec<(u32, u32)> {
    Vec::new()
}

/// Chapter 1: the fan of primary rays down the probe's column.
pub const CAMERA_FAN: Diagram = Diagram {
    pixels: |_, camera, probe| {
        camera_fan::fan_rows(camera.height())
            .into_iter()
            .map(|y| (probe.0, y))
            .collect()
    },
    draw: |d| camera_fan::draw(d.camera, d.probes),
};

/// Chapter 2: the rays of the probe's row, in the plane they share, with their `t`.
pub const ROW_HITS: Diagram = Diagram {
    pixels: |_, camera, probe| {
        cross_section::row_columns(camera.width())
            .into_iter()
            .map(|x| (x, probe.1))
            .collect()
    },
    draw: |d| {
        let title = format!(
            "{} — the rays of pixel row {}, in the plane they share",
            d.heading(),
            d.probe().1
        );
        cross_section::draw(d, cross_section::Labels::HitDistances, false, &title)
    },
};

/// Chapter 3: N, L, V and R at the probe's hit.
pub const VECTORS: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| vectors::draw(d.scene, d.probes),
};

/// Chapter 4: the shadow rays of the probe's hit, lit or blocked.
pub const SHADOW_RAYS: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| shadow_rays::draw(d.scene, d.probes),
};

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
        bvh_boxes::draw(d.scene, d.probes, &title)
    },
};

/// Chapter 5: the probe's ray tree in the plane of its row, bounce by bounce.
pub const REFLECTION_PATH: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — the ray tree of pixel ({x}, {y}), bounce by bounce",
            d.heading()
        );
        cross_section::draw(d, cross_section::Labels::Weights, true, &title)
    },
};

/// Chapter 6: a bundle of rays through what the probe sees (or down its column).
pub const REFRACTION_BUNDLE: Diagram = Diagram {
    pixels: cross_section::bundle,
    draw: |d| {
        let (x, y) = d.probe();
        let title = match d.scene.diagram_cut {
            crate::scene::DiagramCut::Row => format!(
                "{} — rays of pixel row {y} through what pixel ({x}, {y}) sees",
                d.heading()
            ),
            crate::scene::DiagramCut::Column => format!(
                "{} — the rays of pixel column {x}, seen from the side",
                d.heading()
            ),
        };
        cross_section::draw(d, cross_section::Labels::Weights, false, &title)
    },
};

/// Chapter 7: the probe's whole ray tree, with each node's weight and where it was cut.
/// Chapter 9: the probe pixel's ray split by wavelength, with each wavelength's deviation.
pub const DISPERSION: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — pixel ({x}, {y})'s ray, split by wavelength",
            d.heading()
        );
        dispersion::draw(d, &title)
    },
};

/// Chapter 10: where each sampler puts the probe pixel's rays (and where this run's went),
/// the lens with a bundle through the pixel, and the lights' samples seen from its hit.
pub const SAMPLING: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — pixel ({x}, {y}): its samples, its lens, its light samples",
            d.heading()
        );
        samplers::draw(d, &title)
    },
};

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
    card::draw(d, faithful, &title)
}

/// Chapter 12: the probe's ray tree in the plane of its row, labelled in the paper's
/// symbols (`S`, `T`, `R`, `P`, `L_j`, `k_s`, `k_t`) under `--model paper`, with chapter
/// 6's weights and Fresnel's `R` under `--model workbook`.
pub const WHITTED1980: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| paper_tree(d, true),
};

/// [`WHITTED1980`]'s ray tree, in the paper's symbols when `paper`, else with chapter 6's
/// weights.
pub fn paper_tree(d: &Drawing, paper: bool) -> Figure {
    let (x, y) = d.probe();
    let (labels, how) = match paper {
        true => (cross_section::Labels::Paper, "in the paper's symbols"),
        false => (cross_section::Labels::Weights, "with Fresnel's split"),
    };
    let title = format!("{} — the ray tree of pixel ({x}, {y}), {how}", d.heading());
    cross_section::draw(d, labels, true, &title)
}

pub const RAY_TREE: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — the ray tree of pixel ({x}, {y}), and where it was cut",
            d.heading()
        );
        tree::draw(d.probes, &title, d.settings.min_weight)
    },
};

/// A number with no trailing zeros: 0.5, 2, 0.001.
pub fn trim_number(x: f32) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// The probe pixel (`probes[0]`) and its first ray, which every diagram is built around;
/// `None` if nothing was logged.
pub fn probe_and_ray(probes: &[PixelLog]) -> Option<(&PixelLog, Ray)> {
    let probe = probes.first()?;
    Some((probe, probe.log.nodes.first()?.ray))
}

/// For the diagrams about one hit: titles the canvas and returns the probe pixel, its
/// primary ray and that ray's hit. `None` when there is nothing to draw; when the ray hit
/// nothing, the canvas says so and how to pick another pixel.
pub fn probe_hit<'a>(
    canvas: &mut Canvas,
    probes: &'a [PixelLog],
    title: impl Fn(&PixelLog) -> String,
) -> Option<(&'a PixelLog, &'a RayNode, Hit)> {
    let probe = probes.first()?;
    let primary = probe.log.nodes.first()?;
    canvas.title(&title(probe));
    let Some(hit) = primary.hit else {
        canvas.text_px(
            "This pixel's ray hits nothing; choose another with --explain X,Y.",
            LABEL_SIZE,
            Vec2::new(40.0, 120.0),
            Anchor::Left,
            palette::BLACK,
        );
        return None;
    };
    Some((probe, primary, hit))
}

/// A colour for an object in a diagram: its material colour, lightened, as tiny-skia wants it.
pub fn tint(linear: Vec3, lighten: f32) -> Color {
    let c = linear.clamp(Vec3::ZERO, Vec3::ONE);
    let srgb = |x: f32| crate::output::linear_to_srgb(x) * (1.0 - lighten) + lighten;
    Color::from_rgba(srgb(c.x), srgb(c.y), srgb(c.z), 1.0).unwrap_or(palette::GREY)
}

/// Writes a diagram as an RGB PNG, whole or not at all (its background is opaque white).
pub fn write(pixmap: &Pixmap, path: &std::path::Path) -> std::io::Result<()> {
    write_png_atomic(
        path,
        pixmap.width(),
        pixmap.height(),
        PngColor::Rgb8,
        &rgb_bytes(pixmap),
    )
}

/// The diagram as RGB bytes (for the image tests).
pub fn rgb_bytes(pixmap: &Pixmap) -> Vec<u8> {
    pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue()]
        })
        .collect()
}
