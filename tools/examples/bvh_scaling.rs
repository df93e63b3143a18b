//! Chapter 8's scaling: time per ray, nodes visited and objects tested per ray, and build
//! time, against the number of spheres, for no tree, the midpoint tree and the SAH tree.
//! Prints a Markdown table and draws `docs/images/ch08_scaling.png` and
//! `docs/images/ch08_build.png` (log–log). Up to 16 spheres no tree is built (`src/bvh/mod.rs`),
//! so there every kind tests every sphere.
//!
//!     cargo run --release -p whitted-tools --example bvh_scaling
//!
//! The `spheres` scene at 160×120, one ray per pixel, on one thread. Every setting of a
//! count is rendered once per round, for 5 rounds, so that a slow spell of a shared machine
//! falls on all of them alike; times are the medians. `none` stops at 10⁴ spheres (10⁵
//! would take about 25 s a render).

use whitted::bvh::BvhKind;
use whitted::render::Trace;
use whitted::scenes;
use whitted::tracer::TraceSettings;
use whitted_tools::measure::plot::{COLORS, Plot, Series, draw};
use whitted_tools::measure::{measure, median};

const SIZE: (u32, u32, u32) = (160, 120, 1);
const ROUNDS: usize = 5;
const TRACE: Trace<'static> = &|t, ray| t.trace_primary(ray);
const COUNTS: [u32; 9] = [10, 30, 100, 300, 1_000, 3_000, 10_000, 100_000, 1_000_000];

fn main() {
    let kinds = [BvhKind::None, BvhKind::Midpoint, BvhKind::Sah];
    let mut series: Vec<Series> = kinds
        .iter()
        .zip(COLORS)
        .map(|(k, color)| Series {
            name: format!("--bvh {}", k.name()),
            points: Vec::new(),
            color,
        })
        .collect();
    let mut build = series.clone();
    println!("| spheres | kind | ns/ray | nodes/ray | tests/ray | build (ms) | tree nodes |");
    println!("|---:|---|---:|---:|---:|---:|---:|");
    for n in COUNTS {
        let base = scenes::spheres(n);
        for (k, kind) in kinds.iter().enumerate() {
            if *kind == BvhKind::None && n > 10_000 {
                continue;
            }
            // The tree's own build time (the scene's copy is not part of it).
            let scene = base.clone().with_bvh(*kind);
            let tree = scene.tree().expect("with_bvh builds one");
            let (build_s, nodes) = (tree.build_seconds, tree.node_count());
            let settings = TraceSettings {
                max_depth: 6,
                bvh: Some(*kind),
                ..TraceSettings::DEFAULT
            };
            let mut times = Vec::new();
            let mut last = None;
            for _ in 0..ROUNDS {
                let sample = measure(TRACE, &scene, &settings, SIZE, 1);
                times.push(sample.seconds);
                last = Some(sample);
            }
            let sample = last.expect("at least one round");
            let rays = sample.rays_per_pixel * f64::from(SIZE.0 * SIZE.1);
            let ns = median(&mut times) / rays * 1e9;
            println!(
                "| {n} | {} | {ns:.0} | {:.1} | {:.1} | {:.2} | {nodes} |",
                kind.name(),
                sample.nodes_per_ray,
                sample.tests_per_ray,
                build_s * 1e3
            );
            series[k].points.push((f64::from(n), ns));
            if nodes > 0 {
                build[k].points.push((f64::from(n), build_s * 1e3));
            }
        }
    }
    let plot = Plot {
        title: "ch08: time per ray against the number of spheres".into(),
        x_label: "spheres".into(),
        y_label: "ns per ray (one thread)".into(),
        x_log: true,
        y_log: true,
        series,
        pareto: false,
    };
    let path = std::path::Path::new("docs/images/ch08_scaling.png");
    whitted::diagram::write(&draw(&plot), path).expect("write docs/images/ch08_scaling.png");
    build.remove(0);
    let plot = Plot {
        title: "ch08: time to build the tree".into(),
        x_label: "spheres".into(),
        y_label: "build time (ms)".into(),
        x_log: true,
        y_log: true,
        series: build,
        pareto: false,
    };
    let path = std::path::Path::new("docs/images/ch08_build.png");
    whitted::diagram::write(&draw(&plot), path).expect("write docs/images/ch08_build.png");
}
