//! Chapter 7's diagram: one pixel's ray tree, drawn as a tree.
//!
//! Depth runs down the page, one row per level; each traced ray is a node, coloured by
//! kind and labelled with its weight (the largest channel of the product of the `k`s from the
//! eye). A ray the stopping rules cut off is drawn as a dashed stub: ending in a red cross
//! when its weight was too small, in a grey bar when it would have been too deep.

use glam::Vec2;
use tiny_skia::{Color, Pixmap};

use super::{Anchor, Area, Canvas, LABEL_SIZE, Pen, Swatch, palette};
use crate::ray::RayKind;
use crate::raylog::{PixelLog, Pruned};

const PLOT: Area = (30.0, 84.0, 1170.0, 650.0);

/// A weight with enough digits to tell it from the threshold it is compared with.
fn weight_label(w: f32) -> String {
    if w >= 0.1 {
        format!("{w:.2}")
    } else {
        format!("{w:.2e}")
    }
}

fn color_of(kind: RayKind) -> Color {
    match kind {
        RayKind::Primary => palette::VERMILION,
        RayKind::Reflection => palette::PURPLE,
        RayKind::Refraction => palette::SKY_BLUE,
        RayKind::Shadow => palette::GREEN,
    }
}

/// One drawn item: a traced ray, or a pruned one.
#[derive(Clone, Copy)]
enum Item {
    Ray(usize),
    Pruned(usize),
}

pub fn draw(probes: &[PixelLog], title: &str) -> Pixmap {
    let mut canvas = Canvas::new();
    canvas.title(title);
    let Some(probe) = probes.first() else {
        return canvas.into_pixmap();
    };
    let log = &probe.log;
    // Sample 0's tree, without shadow rays (they end every branch).
    let children = |parent: usize| -> Vec<Item> {
        let rays = log
            .nodes
            .iter()
            .enumerate()
            .filter(|(_, n)| n.parent == Some(parent) && n.kind != RayKind::Shadow)
            .map(|(i, _)| Item::Ray(i));
        let pruned = log
            .pruned
            .iter()
            .enumerate()
            .filter(|(_, p)| p.parent == Some(parent))
            .map(|(i, _)| Item::Pruned(i));
        rays.chain(pruned).collect()
    };
    let Some(root) = log
        .nodes
        .iter()
        .position(|n| n.parent.is_none() && n.sample == 0)
    else {
        return canvas.into_pixmap();
    };
    // Lay out: leaves left to right in depth-first order, a parent over its children.
    let mut place: Vec<(Item, Option<usize>, u32, f32)> = Vec::new(); // item, parent slot, depth, x
    let mut next_leaf = 0.0f32;
    fn layout(
        item: Item,
        parent_slot: Option<usize>,
        depth: u32,
        children: &dyn Fn(usize) -> Vec<Item>,
        place: &mut Vec<(Item, Option<usize>, u32, f32)>,
        next_leaf: &mut f32,
    ) -> f32 {
        let slot = place.len();
        place.push((item, parent_slot, depth, 0.0));
        let kids = match item {
            Item::Ray(i) => children(i),
            Item::Pruned(_) => Vec::new(),
        };
        let x = if kids.is_empty() {
            *next_leaf += 1.0;
            *next_leaf - 1.0
        } else {
            let xs: Vec<f32> = kids
                .iter()
                .map(|&k| layout(k, Some(slot), depth + 1, children, place, next_leaf))
                .collect();
            xs.iter().sum::<f32>() / xs.len() as f32
        };
        place[slot].3 = x;
        x
    }
    layout(
        Item::Ray(root),
        None,
        0,
        &children,
        &mut place,
        &mut next_leaf,
    );
    let leaves = next_leaf.max(1.0);
    let depth = place.iter().map(|p| p.2).max().unwrap_or(0).max(1);
    let (x_step, y_step) = ((PLOT.2 - PLOT.0) / leaves, (PLOT.3 - PLOT.1) / depth as f32);
    let at = |x: f32, d: u32| Vec2::new(PLOT.0 + (x + 0.5) * x_step, PLOT.1 + d as f32 * y_step);
    let label_all = place.len() <= 48 || x_step >= 44.0;

    let (mut traced, mut by_weight, mut by_depth) = (0, 0, 0);
    for &(item, parent, d, x) in &place {
        let p = at(x, d);
        if let Some(slot) = parent {
            let q = at(place[slot].3, place[slot].2);
            let pen = match item {
                Item::Ray(i) => Pen::solid(color_of(log.nodes[i].kind), 2.0),
                Item::Pruned(i) => Pen::dashed(color_of(log.pruned[i].kind), 1.5),
            };
            canvas.polyline_px(&[q, p], pen, false);
        }
    }
    for &(item, _, d, x) in &place {
        let p = at(x, d);
        match item {
            Item::Ray(i) => {
                traced += 1;
                let n = &log.nodes[i];
                canvas.dot_px(p, 5.0, color_of(n.kind), false);
                if label_all || d <= 2 {
                    canvas.text_px(
                        &weight_label(n.weight.max_element()),
                        13.0,
                        p + Vec2::new(9.0, 0.0),
                        Anchor::Left,
                        palette::BLACK,
                    );
                }
            }
            Item::Pruned(i) => {
                let pr = &log.pruned[i];
                let k = 5.0;
                match pr.reason {
                    Pruned::Weight => {
                        by_weight += 1;
                        let pen = Pen::solid(palette::VERMILION, 2.5);
                        canvas.polyline_px(&[p - Vec2::splat(k), p + Vec2::splat(k)], pen, false);
                        canvas.polyline_px(
                            &[p + Vec2::new(-k, k), p + Vec2::new(k, -k)],
                            pen,
                            false,
                        );
                    }
                    Pruned::Depth => {
                        by_depth += 1;
                        canvas.polyline_px(
                            &[p - Vec2::new(k + 2.0, 0.0), p + Vec2::new(k + 2.0, 0.0)],
                            Pen::solid(palette::GREY, 3.0),
                            false,
                        );
                    }
                }
                if label_all {
                    canvas.text_px(
                        &weight_label(pr.weight.max_element()),
                        12.0,
                        p + Vec2::new(9.0, 0.0),
                        Anchor::Left,
                        palette::GREY,
                    );
                }
            }
        }
    }
    canvas.text_px(
        &format!("pixel ({}, {}): {traced} rays traced (shadow rays not shown); {by_weight} cut by the weight rule, {by_depth} by the depth limit", probe.x, probe.y),
        LABEL_SIZE,
        Vec2::new(30.0, 58.0),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.text_px(
        "depth ↓ (one row per level); labels: weight, the largest channel",
        15.0,
        Vec2::new(30.0, 672.0),
        Anchor::Left,
        palette::GREY,
    );
    canvas.legend(
        Vec2::new(30.0, 690.0),
        &[
            (Swatch::Dot(palette::VERMILION), "primary ray"),
            (Swatch::Dot(palette::PURPLE), "reflected ray"),
            (Swatch::Dot(palette::SKY_BLUE), "refracted ray"),
        ],
    );
    canvas.legend(
        Vec2::new(420.0, 690.0),
        &[
            (
                Swatch::Line(Pen::dashed(palette::PURPLE, 1.5)),
                "not traced: …",
            ),
            (
                Swatch::Line(Pen::solid(palette::VERMILION, 2.5)),
                "× weight below min weight",
            ),
            (
                Swatch::Line(Pen::solid(palette::GREY, 3.0)),
                "— max depth reached",
            ),
        ],
    );
    canvas.into_pixmap()
}
