//! What a run reports: the one-line summary on stderr, or with `--json` one JSON object
//! on stdout.

use std::path::Path;

use super::written::Written;
use crate::bvh::{self, Bvh};
use crate::cli::Options;
use crate::query::ACNE;
use crate::raylog;
use crate::render::{PixelRays, Render};
use crate::scene::Scene;

/// Rays per second, or 0 when the render was too quick to time.
fn rays_per_second(render: &Render) -> f64 {
    if render.seconds > 0.0 {
        render.counts.total() as f64 / render.seconds
    } else {
        0.0
    }
}

/// The one-line summary printed on stderr. It names the acne pixels when shadow rays were
/// traced.
pub fn summary_line(chapter: &str, render: &Render, nonfinite: usize) -> String {
    let c = &render.counts;
    let acne = if c.shadow > 0 {
        format!(", {} acne pixels", render.pixels_with(&ACNE))
    } else {
        String::new()
    };
    let per_pixel = match render.spp {
        // A pixel rule whose pixels take as many as they need (adaptive supersampling).
        PixelRays::AsNeeded => format!(
            "adaptive, {:.2} primary rays/pixel",
            c.primary as f64 / (f64::from(render.width) * f64::from(render.height))
        ),
        PixelRays::Each(1) => "1 ray/pixel".to_string(),
        PixelRays::Each(n) => format!("{n} rays/pixel"),
    };
    format!(
        "{chapter}: {}×{}, {per_pixel}, {:.3} s on {} thread{}, rays: {} primary, {} shadow, {} reflection, {} refraction, {} total, {:.2} M rays/s, max depth {}, {} non-finite pixels{acne}",
        render.width,
        render.height,
        render.seconds,
        render.threads,
        if render.threads == 1 { "" } else { "s" },
        c.primary,
        c.shadow,
        c.reflection,
        c.refraction,
        c.total(),
        rays_per_second(render) / 1e6,
        render.max_depth_reached,
        nonfinite,
    )
}

fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn json_list(items: &[String]) -> String {
    items
        .iter()
        .map(|t| json_string(t))
        .collect::<Vec<_>>()
        .join(",")
}

fn json_path(p: &Path) -> String {
    json_string(&p.to_string_lossy())
}

/// Nodes visited and objects tested per ray (every ray makes one search).
fn per_ray(render: &Render) -> (f64, f64) {
    let rays = render.counts.total().max(1) as f64;
    (
        render.total(&bvh::NODES) as f64 / rays,
        render.total(&bvh::TESTS) as f64 / rays,
    )
}

/// What the tree is and what it saved, for the summary line.
pub fn accel_line(bvh: &Bvh, render: &Render) -> String {
    let (nodes, tests) = per_ray(render);
    format!(
        "  bvh {}: {} nodes, depth {}, built in {:.3} s; per ray {nodes:.1} nodes visited, {tests:.1} objects tested",
        bvh.kind.name(),
        bvh.node_count(),
        bvh.depth,
        bvh.build_seconds
    )
}

/// The `accel` member of the JSON summary (empty without a tree).
fn accel_json(bvh: Option<&Bvh>, render: &Render) -> String {
    let Some(bvh) = bvh else {
        return String::new();
    };
    let (nodes, tests) = per_ray(render);
    format!(
        ",\"accel\":{{\"kind\":{},\"nodes\":{},\"depth\":{},\"build_seconds\":{:.6},\"nodes_per_ray\":{nodes:.4},\"tests_per_ray\":{tests:.4}}}",
        json_string(bvh.kind.name()),
        bvh.node_count(),
        bvh.depth,
        bvh.build_seconds
    )
}

/// The summary as one JSON object (the `--json` output).
pub(super) fn summary_json(
    chapter: &str,
    w: &Written,
    options: &Options,
    bvh: Option<&Bvh>,
    own: &str,
) -> String {
    let (render, nonfinite) = (&w.render, w.nonfinite_pixels);
    let c = &render.counts;
    let accel = accel_json(bvh, render);
    format!(
        "{{\"chapter\":{},\"width\":{},\"height\":{},\"spp\":{},\"threads\":{},\"seconds\":{:.6},\
         \"rays\":{{\"primary\":{},\"shadow\":{},\"reflection\":{},\"refraction\":{},\"total\":{}}},\
         \"rays_per_second\":{:.0},\"max_depth_reached\":{},\"image\":{},\"diagram\":{},\"nonfinite_pixels\":{},\"acne_pixels\":{},\"diagram_labels\":{{\"on_marks\":{},\"on_lines\":{},\"cut\":{}}},\"diagram_legend_undrawn\":[{}],\"diagram_unexplained\":[{}]{accel}{own}}}",
        json_string(chapter),
        render.width,
        render.height,
        render.spp.json(),
        render.threads,
        render.seconds,
        c.primary,
        c.shadow,
        c.reflection,
        c.refraction,
        c.total(),
        rays_per_second(render),
        render.max_depth_reached,
        json_path(&options.out),
        json_path(&options.diagram),
        nonfinite,
        render.pixels_with(&ACNE),
        w.labels_on_marks,
        w.labels_on_lines,
        w.texts_cut,
        json_list(&w.legend_undrawn),
        json_list(&w.unexplained),
    )
}

/// Prints what `--explain`, `--json` and the summary line ask for.
pub(super) fn report(chapter: &str, w: &Written, options: &Options, scene: &Scene, own_json: &str) {
    let render = &w.render;
    if options.explain.is_some() {
        if let Some(p) = render.probes.first() {
            let text = raylog::explain(p, scene);
            // Keep stdout pure JSON when --json is given.
            if options.json {
                eprint!("{text}")
            } else {
                print!("{text}")
            }
        }
    }
    if options.json {
        println!(
            "{}",
            summary_json(chapter, w, options, scene.tree(), own_json)
        );
    }
    if !options.quiet {
        eprintln!("{}", summary_line(chapter, render, w.nonfinite_pixels));
        if let Some(bvh) = scene.tree() {
            eprintln!("{}", accel_line(bvh, render));
        }
        eprintln!("  image:   {}", options.out.display());
        eprintln!("  diagram: {}", options.diagram.display());
        for path in &w.heat_maps {
            eprintln!("  heat map: {}", path.display());
        }
        if w.nonfinite_pixels > 0 {
            eprintln!(
                "  warning: {} pixels were NaN or infinite (painted magenta)",
                w.nonfinite_pixels
            );
        }
    }
}
