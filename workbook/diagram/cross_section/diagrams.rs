//! The cross sections' diagrams as the chapters name them: chapter 2's row of hits,
//! chapter 5's reflection path, chapter 6's bundle, chapter 12's tree in the paper's
//! symbols.

use super::{Labels, bundle, draw, row_columns};
use crate::diagram::probe::probe_only;
use crate::own::figure::{Diagram, Drawing, Figure};

/// Chapter 2: the rays of the probe's row, in the plane they share, with their `t`.
pub const ROW_HITS: Diagram = Diagram {
    pixels: |_, camera, probe| {
        row_columns(camera.width())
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
        draw(d, Labels::HitDistances, false, &title)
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
        draw(d, Labels::Weights, true, &title)
    },
};

/// Chapter 6: a bundle of rays through what the probe sees (or down its column).
pub const REFRACTION_BUNDLE: Diagram = Diagram {
    pixels: bundle,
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
        draw(d, Labels::Weights, false, &title)
    },
};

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
        true => (Labels::Paper, "in the paper's symbols"),
        false => (Labels::Weights, "with Fresnel's split"),
    };
    let title = format!("{} — the ray tree of pixel ({x}, {y}), {how}", d.heading());
    draw(d, labels, true, &title)
}
