//! Chapter 7's diagram: one pixel's ray tree, drawn as a tree.
//!
//! Depth runs down the page, one row per level; each traced ray is a node, coloured by
//! kind and labelled with its weight (the largest channel of the product of the `k`s from the
//! eye). A ray the stopping rules cut off is drawn as a dashed stub: ending in a red cross
//! when its weight was too small, in a grey bar when it would have been too deep. A tree
//! that is one long chain (a ray between mirrors) is drawn as its weight against its depth
//! instead, with the threshold and the cut.

use glam::Vec2;
use tiny_skia::Color;

use super::{Anchor, Area, Canvas, Figure, LABEL_SIZE, Pen, Swatch, palette};
use crate::ray::RayKind;
use crate::raylog::{PixelLog, Pruned, RayLog};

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

/// A laid-out item: what it is, the slot of its parent in the layout, its depth, and its
/// column (in leaves from the left).
type Placed = (Item, Option<usize>, u32, f32);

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
        let counts = draw_chain(&mut canvas, log, &place, min_weight);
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

/// How many rays were traced, and how many each rule cut.
#[derive(Clone, Copy, Default)]
struct Counts {
    traced: u32,
    by_weight: u32,
    by_depth: u32,
}

/// One node at `p`: a traced ray's dot with its weight (when `label`), or a pruned ray's
/// mark — a red cross for the weight rule, a grey bar for the depth limit — with the weight
/// it would have had (when `label_pruned`).
fn draw_node(
    canvas: &mut Canvas,
    log: &RayLog,
    item: Item,
    p: Vec2,
    label: bool,
    label_pruned: bool,
    counts: &mut Counts,
) {
    match item {
        Item::Ray(i) => {
            counts.traced += 1;
            let n = &log.nodes[i];
            canvas.dot_px(p, 5.0, color_of(n.kind), false);
            if label {
                let text = weight_label(n.weight.max_element());
                let at = p + Vec2::new(9.0, 0.0);
                canvas.text_px(&text, 13.0, at, Anchor::Left, palette::BLACK);
            }
        }
        Item::Pruned(i) => {
            let pr = &log.pruned[i];
            let k = 5.0;
            match pr.reason {
                Pruned::Weight => {
                    counts.by_weight += 1;
                    let pen = Pen::solid(palette::VERMILION, 2.5);
                    canvas.polyline_px(&[p - Vec2::splat(k), p + Vec2::splat(k)], pen, false);
                    canvas.polyline_px(&[p + Vec2::new(-k, k), p + Vec2::new(k, -k)], pen, false);
                }
                Pruned::Depth => {
                    counts.by_depth += 1;
                    let bar = [p - Vec2::new(k + 2.0, 0.0), p + Vec2::new(k + 2.0, 0.0)];
                    canvas.polyline_px(&bar, Pen::solid(palette::GREY, 3.0), false);
                }
            }
            if label_pruned {
                let text = weight_label(pr.weight.max_element());
                let at = p + Vec2::new(9.0, 0.0);
                canvas.text_px(&text, 12.0, at, Anchor::Left, palette::GREY);
            }
        }
    }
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

/// A long chain (a ray between mirrors, bouncing until a rule stops it) is drawn as what it
/// is, its weight against its depth: log scale, the threshold dashed, the cut marked.
fn draw_chain(canvas: &mut Canvas, log: &RayLog, place: &[Placed], min_weight: f32) -> Counts {
    let mut counts = Counts::default();
    let weight = |item: Item| match item {
        Item::Ray(i) => log.nodes[i].weight.max_element(),
        Item::Pruned(i) => log.pruned[i].weight.max_element(),
    };
    let last = place.iter().map(|p| p.2).max().unwrap_or(1).max(1);
    let lowest = place
        .iter()
        .map(|p| weight(p.0))
        .chain((min_weight > 0.0).then_some(min_weight))
        .fold(1.0f32, f32::min)
        .max(1e-12);
    let decades = (-lowest.log10()).ceil().max(1.0);
    let at = |depth: u32, w: f32| {
        let x = PLOT.0 + 60.0 + (PLOT.2 - PLOT.0 - 90.0) * depth as f32 / last as f32;
        let y = PLOT.1 + 20.0 + (PLOT.3 - PLOT.1 - 40.0) * (-w.max(1e-12).log10() / decades);
        Vec2::new(x, y)
    };
    let axis = Pen::solid(palette::BLACK, 1.5);
    let (x0, y1) = (PLOT.0 + 50.0, PLOT.3 - 10.0);
    canvas.polyline_px(
        &[
            Vec2::new(x0, PLOT.1),
            Vec2::new(x0, y1),
            Vec2::new(PLOT.2, y1),
        ],
        axis,
        false,
    );
    for k in 0..=decades as i32 {
        let y = at(0, 10f32.powi(-k)).y;
        let grid = [Vec2::new(x0, y), Vec2::new(PLOT.2, y)];
        canvas.polyline_px(&grid, Pen::solid(palette::LIGHT_GREY, 0.8), false);
        let text = if k == 0 {
            "1".to_string()
        } else {
            format!("1e-{k}")
        };
        canvas.text_px(
            &text,
            14.0,
            Vec2::new(x0 - 6.0, y),
            Anchor::Right,
            palette::BLACK,
        );
    }
    for d in (0..=last).step_by(5) {
        let x = at(d, 1.0).x;
        canvas.text_px(
            &d.to_string(),
            14.0,
            Vec2::new(x, y1 + 14.0),
            Anchor::Center,
            palette::BLACK,
        );
    }
    canvas.text_px(
        "depth (bounces) →",
        15.0,
        Vec2::new(PLOT.2, y1 + 34.0),
        Anchor::Right,
        palette::GREY,
    );
    canvas.text_px(
        "weight (log)",
        15.0,
        Vec2::new(x0, PLOT.1 - 12.0),
        Anchor::Left,
        palette::GREY,
    );
    if min_weight > 0.0 {
        let y = at(0, min_weight).y;
        let line = [Vec2::new(x0, y), Vec2::new(PLOT.2, y)];
        canvas.polyline_px(&line, Pen::dashed(palette::GREY, 1.5), false);
        let text = format!("min weight {min_weight}");
        canvas.text_px(
            &text,
            15.0,
            Vec2::new(x0 + 8.0, y - 12.0),
            Anchor::Left,
            palette::GREY,
        );
    }
    let points: Vec<Vec2> = place.iter().map(|p| at(p.2, weight(p.0))).collect();
    let traced: Vec<Vec2> = (place.iter().zip(&points))
        .filter(|(p, _)| matches!(p.0, Item::Ray(_)))
        .map(|(_, &q)| q)
        .collect();
    canvas.polyline_px(&traced, Pen::solid(palette::PURPLE, 1.5), false);
    for (p, &q) in place.iter().zip(&points) {
        draw_node(canvas, log, p.0, q, false, false, &mut counts);
        if let Item::Pruned(i) = p.0 {
            let pr = &log.pruned[i];
            let why = match pr.reason {
                Pruned::Weight => "weight rule",
                Pruned::Depth => "depth limit",
            };
            let text = format!(
                "depth {}: weight {} — not traced ({why})",
                p.2,
                weight_label(weight(p.0))
            );
            canvas.text_px(
                &text,
                15.0,
                q + Vec2::new(-12.0, 22.0),
                Anchor::Right,
                palette::VERMILION,
            );
        }
    }
    for (k, (p, &q)) in place.iter().zip(&points).enumerate() {
        if k == 0 || k + 2 == place.len() {
            let text = weight_label(weight(p.0));
            canvas.text_px(
                &text,
                13.0,
                q + Vec2::new(9.0, -12.0),
                Anchor::Left,
                palette::BLACK,
            );
        }
    }
    counts
}
