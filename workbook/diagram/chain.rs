//! Chapter 7's diagram for a tree that is one long chain (a ray between mirrors, bouncing
//! until a rule stops it): drawn as what it is, its weight against its depth, on a log
//! scale, with the threshold dashed and the cut marked.

use glam::Vec2;

use super::canvas::Canvas;
use super::kit::{Anchor, Pen, palette};
use super::tree_nodes::{Counts, Item, PLOT, Placed, draw_node, weight_label};
use crate::raylog::{Pruned, RayLog};

/// The plot's scales: depth from 0 to `last` across, weight from 1 down to `10^-decades`.
struct Axes {
    last: u32,
    decades: f32,
    /// The vertical axis's x and the horizontal axis's y.
    x0: f32,
    y1: f32,
}

impl Axes {
    /// The point for a ray at `depth` with weight `w`.
    fn at(&self, depth: u32, w: f32) -> Vec2 {
        let x = PLOT.0 + 60.0 + (PLOT.2 - PLOT.0 - 90.0) * depth as f32 / self.last as f32;
        let y = PLOT.1 + 20.0 + (PLOT.3 - PLOT.1 - 40.0) * (-w.max(1e-12).log10() / self.decades);
        Vec2::new(x, y)
    }
}

/// An item's weight: the largest channel of the product of the `k`s from the eye.
fn weight(log: &RayLog, item: Item) -> f32 {
    match item {
        Item::Ray(i) => log.nodes[i].weight.max_element(),
        Item::Pruned(i) => log.pruned[i].weight.max_element(),
    }
}

/// Draws the chain laid out in `place`; `min_weight` is the weight rule's threshold (0: no
/// rule). Returns what was drawn, for the key.
pub(super) fn draw(canvas: &mut Canvas, log: &RayLog, place: &[Placed], min_weight: f32) -> Counts {
    let lowest = place
        .iter()
        .map(|p| weight(log, p.0))
        .chain((min_weight > 0.0).then_some(min_weight))
        .fold(1.0f32, f32::min)
        .max(1e-12);
    let axes = Axes {
        last: place.iter().map(|p| p.2).max().unwrap_or(1).max(1),
        decades: (-lowest.log10()).ceil().max(1.0),
        x0: PLOT.0 + 50.0,
        y1: PLOT.3 - 10.0,
    };
    draw_axes(canvas, &axes);
    if min_weight > 0.0 {
        draw_threshold(canvas, &axes, min_weight);
    }
    draw_points(canvas, log, place, &axes)
}

/// The two axes, the grid at each decade of weight, and the depth ticks.
fn draw_axes(canvas: &mut Canvas, axes: &Axes) {
    let (x0, y1) = (axes.x0, axes.y1);
    let corner = [
        Vec2::new(x0, PLOT.1),
        Vec2::new(x0, y1),
        Vec2::new(PLOT.2, y1),
    ];
    canvas.polyline_px(&corner, Pen::solid(palette::BLACK, 1.5), false);
    for k in 0..=axes.decades as i32 {
        let y = axes.at(0, 10f32.powi(-k)).y;
        let grid = [Vec2::new(x0, y), Vec2::new(PLOT.2, y)];
        canvas.polyline_px(&grid, Pen::solid(palette::LIGHT_GREY, 0.8), false);
        let text = if k == 0 {
            "1".to_string()
        } else {
            format!("1e-{k}")
        };
        let at = Vec2::new(x0 - 6.0, y);
        canvas.text_px(&text, 14.0, at, Anchor::Right, palette::BLACK);
    }
    for d in (0..=axes.last).step_by(5) {
        let at = Vec2::new(axes.at(d, 1.0).x, y1 + 14.0);
        canvas.text_px(&d.to_string(), 14.0, at, Anchor::Center, palette::BLACK);
    }
    let at = Vec2::new(PLOT.2, y1 + 34.0);
    canvas.text_px("depth (bounces) →", 15.0, at, Anchor::Right, palette::GREY);
    let at = Vec2::new(x0, PLOT.1 - 12.0);
    canvas.text_px("weight (log)", 15.0, at, Anchor::Left, palette::GREY);
}

/// The weight rule's threshold, dashed across the plot.
fn draw_threshold(canvas: &mut Canvas, axes: &Axes, min_weight: f32) {
    let y = axes.at(0, min_weight).y;
    let line = [Vec2::new(axes.x0, y), Vec2::new(PLOT.2, y)];
    canvas.polyline_px(&line, Pen::dashed(palette::GREY, 1.5), false);
    let text = format!("min weight {min_weight}");
    let at = Vec2::new(axes.x0 + 8.0, y - 12.0);
    canvas.text_px(&text, 15.0, at, Anchor::Left, palette::GREY);
}

/// The traced rays joined by a line, each ray's mark, the cut ray's reason, and the weights
/// of the first ray and the last one traced.
fn draw_points(canvas: &mut Canvas, log: &RayLog, place: &[Placed], axes: &Axes) -> Counts {
    let mut counts = Counts::default();
    let points: Vec<Vec2> = place
        .iter()
        .map(|p| axes.at(p.2, weight(log, p.0)))
        .collect();
    let traced: Vec<Vec2> = (place.iter().zip(&points))
        .filter(|(p, _)| matches!(p.0, Item::Ray(_)))
        .map(|(_, &q)| q)
        .collect();
    canvas.polyline_px(&traced, Pen::solid(palette::PURPLE, 1.5), false);
    for (p, &q) in place.iter().zip(&points) {
        draw_node(canvas, log, p.0, q, false, false, &mut counts);
        if let Item::Pruned(i) = p.0 {
            let why = match log.pruned[i].reason {
                Pruned::Weight => "weight rule",
                Pruned::Depth => "depth limit",
            };
            let w = weight_label(weight(log, p.0));
            let text = format!("depth {}: weight {w} — not traced ({why})", p.2);
            let at = q + Vec2::new(-12.0, 22.0);
            canvas.text_px(&text, 15.0, at, Anchor::Right, palette::VERMILION);
        }
    }
    for (k, (p, &q)) in place.iter().zip(&points).enumerate() {
        if k == 0 || k + 2 == place.len() {
            let text = weight_label(weight(log, p.0));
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
