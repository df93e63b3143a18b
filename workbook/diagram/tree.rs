//! Chapter 7's diagram: one pixel's ray tree, drawn as a tree.
//!
//! Depth runs down the page, one row per level; each traced ray is a node, coloured by
//! kind and labelled with its weight (the largest channel of the product of the `k`s from the
//! eye). A ray the stopping rules cut off is drawn as a dashed stub: ending in a red cross
//! when its weight was too small, in a grey bar when it would have been too deep. A tree
//! that is one long chain (a ray between mirrors) is drawn as its weight against its depth
//! instead, with the threshold and the cut.

use glam::Vec2;

use super::canvas::Canvas;
use super::kit::{Anchor, LABEL_SIZE, Pen, Swatch, palette};
use super::probe::probe_only;
use super::tree_nodes::{Counts, Item, PLOT, Placed, color_of, draw_node};
use crate::own::figure::{Diagram, Figure};
use crate::ray::RayKind;
use crate::raylog::{PixelLog, RayLog};

/// Draws the probe pixel's ray tree (sample 0), with `title`; `min_weight` is the weight
/// rule's threshold (0: no rule).
pub fn draw(probes: &[PixelLog], title: &str, min_weight: f32) -> Figure {
    let mut canvas = Canvas::new();
    canvas.title(title);
    let Some(probe) = probes.first() else {
        return canvas.into_figure();
    };
    let log = &probe.log;
    let Some(root) = log
        .nodes
        .iter()
        .position(|n| n.parent.is_none() && n.sample == 0)
    else {
        return canvas.into_figure();
    };
    let (place, leaves) = lay_out(log, root);
    let kinds: Vec<RayKind> = (place.iter())
        .filter_map(|p| match p.0 {
            Item::Ray(i) => Some(log.nodes[i].kind),
            Item::Pruned(_) => None,
        })
        .collect();
    // A chain of more than a dozen bounces (one leaf) reads better as a plot.
    if leaves <= 1.0 && place.len() > 12 {
        let counts = super::chain::draw(&mut canvas, log, &place, min_weight);
        let note = "one ray bouncing on: its weight (the largest channel) after each bounce";
        draw_key(&mut canvas, probe, counts, &kinds, note);
        return canvas.into_figure();
    }
    let depth = place.iter().map(|p| p.2).max().unwrap_or(0).max(1);
    let (x_step, y_step) = ((PLOT.2 - PLOT.0) / leaves, (PLOT.3 - PLOT.1) / depth as f32);
    let at = |x: f32, d: u32| Vec2::new(PLOT.0 + (x + 0.5) * x_step, PLOT.1 + d as f32 * y_step);
    let label_all = place.len() <= 48 || x_step >= 44.0;
    for &(item, parent, d, x) in &place {
        if let Some(slot) = parent {
            let q = at(place[slot].3, place[slot].2);
            let pen = match item {
                Item::Ray(i) => Pen::solid(color_of(log.nodes[i].kind), 2.0),
                Item::Pruned(i) => Pen::dashed(color_of(log.pruned[i].kind), 1.5),
            };
            canvas.polyline_px(&[q, at(x, d)], pen, false);
        }
    }
    let mut counts = Counts::default();
    for &(item, _, d, x) in &place {
        draw_node(
            &mut canvas,
            log,
            item,
            at(x, d),
            label_all || d <= 2,
            label_all,
            &mut counts,
        );
    }
    let note = "depth ↓ (one row per level); labels: weight, the largest channel";
    draw_key(&mut canvas, probe, counts, &kinds, note);
    canvas.into_figure()
}

/// The tree laid out: leaves left to right in depth-first order, a parent over its
/// children; and the number of leaves. Sample 0's tree, without shadow rays (they end every
/// branch).
fn lay_out(log: &RayLog, root: usize) -> (Vec<Placed>, f32) {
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
    fn layout(
        item: Item,
        parent_slot: Option<usize>,
        depth: u32,
        children: &dyn Fn(usize) -> Vec<Item>,
        place: &mut Vec<Placed>,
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
    let (mut place, mut next_leaf) = (Vec::new(), 0.0f32);
    let root = Item::Ray(root);
    layout(root, None, 0, &children, &mut place, &mut next_leaf);
    (place, next_leaf.max(1.0))
}

/// The counts above the tree, and the key below it.
fn draw_key(canvas: &mut Canvas, probe: &PixelLog, c: Counts, kinds: &[RayKind], note: &str) {
    canvas.text_px(
        &format!(
            "pixel ({}, {}): {} rays traced (shadow rays not shown); {} cut by the weight rule, {} by the depth limit",
            probe.x, probe.y, c.traced, c.by_weight, c.by_depth
        ),
        LABEL_SIZE,
        Vec2::new(30.0, 58.0),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.text_px(
        note,
        15.0,
        Vec2::new(30.0, 672.0),
        Anchor::Left,
        palette::GREY,
    );
    // Only what the figure shows.
    let mut rays: Vec<(Swatch, &str)> = Vec::new();
    for (kind, name) in [
        (RayKind::Primary, "primary ray"),
        (RayKind::Reflection, "reflected ray"),
        (RayKind::Refraction, "refracted ray"),
    ] {
        if kinds.contains(&kind) {
            rays.push((Swatch::Dot(color_of(kind)), name));
        }
    }
    canvas.legend(Vec2::new(30.0, 690.0), &rays);
    let mut cuts: Vec<(Swatch, &str)> = Vec::new();
    if c.by_weight > 0 {
        let cross = Swatch::Line(Pen::solid(palette::VERMILION, 2.5));
        cuts.push((cross, "× not traced: weight below min weight"));
    }
    if c.by_depth > 0 {
        let bar = Swatch::Line(Pen::solid(palette::GREY, 3.0));
        cuts.push((bar, "— not traced: max depth reached"));
    }
    if !cuts.is_empty() {
        canvas.legend(Vec2::new(420.0, 690.0), &cuts);
    }
}

/// Chapter 7: the probe's whole ray tree, with each node's weight and where it was cut.
pub const RAY_TREE: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — the ray tree of pixel ({x}, {y}), and where it was cut",
            d.heading()
        );
        draw(d.probes, &title, d.settings.min_weight)
    },
};
