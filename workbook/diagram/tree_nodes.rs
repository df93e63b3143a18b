//! What chapter 7's two drawings of a ray tree share, the tree and the chain plot
//! ([`super::tree`]): the items laid out, what was counted, and one node's mark.

use glam::Vec2;
use tiny_skia::Color;

use super::canvas::Canvas;
use super::kit::{Anchor, Area, Pen, palette};
use crate::ray::RayKind;
use crate::raylog::{Pruned, RayLog};

/// Where the tree sits on the canvas.
pub(super) const PLOT: Area = (30.0, 84.0, 1170.0, 650.0);

/// A weight with enough digits to tell it from the threshold it is compared with.
pub(super) fn weight_label(w: f32) -> String {
    if w >= 0.1 {
        format!("{w:.2}")
    } else {
        format!("{w:.2e}")
    }
}

/// The colour of a ray of `kind`, in the tree and in its key.
pub(super) fn color_of(kind: RayKind) -> Color {
    match kind {
        RayKind::Primary => palette::VERMILION,
        RayKind::Reflection => palette::PURPLE,
        RayKind::Refraction => palette::SKY_BLUE,
        RayKind::Shadow => palette::GREEN,
    }
}

/// One drawn item: a traced ray, or a pruned one.
#[derive(Clone, Copy)]
pub(super) enum Item {
    Ray(usize),
    Pruned(usize),
}

/// A laid-out item: what it is, the slot of its parent in the layout, its depth, and its
/// column (in leaves from the left).
pub(super) type Placed = (Item, Option<usize>, u32, f32);

/// How many rays were traced, and how many each rule cut.
#[derive(Clone, Copy, Default)]
pub(super) struct Counts {
    pub(super) traced: u32,
    pub(super) by_weight: u32,
    pub(super) by_depth: u32,
}

/// One node at `p`: a traced ray's dot with its weight (when `label`), or a pruned ray's
/// mark — a red cross for the weight rule, a grey bar for the depth limit — with the weight
/// it would have had (when `label_pruned`).
pub(super) fn draw_node(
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
