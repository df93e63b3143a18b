//! The report's chapter 8 section: what a tree of boxes saves as the scene grows, and the
//! error it costs (none: the tree must give the list's answer).

use std::fmt::Write as _;

use super::rows::{RECURSIVE, Size, sample};
use whitted::bvh::BvhKind;
use whitted::scenes;
use whitted::tracer::TraceSettings;

/// Chapter 8: the spheres scene at a few sizes, with no tree, the midpoint tree and the SAH
/// tree. Returns the SAH tree's speed-up over testing every sphere at the largest size.
pub(super) fn trees(md: &mut String, size: Size) -> f64 {
    let _ = writeln!(md, "## A tree of boxes (chapter 8)\n");
    let _ = writeln!(
        md,
        "Chapter 8's field of spheres with a few counts, searched without a tree and through \
         each tree. The list is the reference: a tree must change no pixel, so its error is \
         the count of pixels that differ, and it must be 0. Nodes and objects tested are per \
         ray. `cargo run --release -p whitted-tools --example bvh_scaling` runs the full sweep, to 10⁶ spheres \
         ([Chapter 8](ch08_acceleration.md)).\n"
    );
    let _ = writeln!(
        md,
        "| spheres | tree | ms | nodes/ray | tests/ray | pixels that differ |"
    );
    let _ = writeln!(md, "|---:|---|---:|---:|---:|---:|");
    let counts: &[u32] = if size.quick {
        &[30, 300]
    } else {
        &[100, 1000, 10_000]
    };
    let mut speedup = 0.0;
    for &n in counts {
        let scene = scenes::spheres(n);
        let at = |kind| {
            let settings = TraceSettings {
                max_depth: 6,
                bvh: Some(kind),
                ..TraceSettings::DEFAULT
            };
            sample(RECURSIVE, &scene.clone().with_bvh(kind), &settings, 1, size)
        };
        let none = at(BvhKind::None);
        for (kind, s) in [
            (BvhKind::None, None),
            (BvhKind::Midpoint, Some(at(BvhKind::Midpoint))),
            (BvhKind::Sah, Some(at(BvhKind::Sah))),
        ] {
            let s = s.as_ref().unwrap_or(&none);
            let differ = (s.image.bytes.chunks(3).zip(none.image.bytes.chunks(3)))
                .filter(|(a, b)| a != b)
                .count();
            if kind == BvhKind::Sah {
                speedup = none.seconds / s.seconds;
            }
            let _ = writeln!(
                md,
                "| {n} | {} | {:.1} | {:.1} | {:.1} | {differ} |",
                kind.name(),
                s.seconds * 1e3,
                s.nodes_per_ray,
                s.tests_per_ray
            );
        }
    }
    let _ = writeln!(md);
    speedup
}
