//! What a run reports: the one-line summary on stderr, or with `--json` one JSON object
//! on stdout.

use std::path::Path;

use super::Written;
use crate::cli::Options;
use crate::render::Render;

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
        format!(", {} acne pixels", render.acne_pixels)
    } else {
        String::new()
    };
    format!(
        "{chapter}: {}×{}, {} ray{}/pixel, {:.3} s on {} thread{}, rays: {} primary, {} shadow, {} reflection, {} refraction, {} total, {:.2} M rays/s, max depth {}, {} non-finite pixels{acne}",
        render.width,
        render.height,
        render.spp,
        if render.spp == 1 { "" } else { "s" },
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

fn json_path(p: &Path) -> String {
    json_string(&p.to_string_lossy())
}

/// The summary as one JSON object (the `--json` output).
pub(super) fn summary_json(chapter: &str, w: &Written, options: &Options) -> String {
    let (render, nonfinite) = (&w.render, w.nonfinite_pixels);
    let c = &render.counts;
    format!(
        "{{\"chapter\":{},\"width\":{},\"height\":{},\"spp\":{},\"threads\":{},\"seconds\":{:.6},\
         \"rays\":{{\"primary\":{},\"shadow\":{},\"reflection\":{},\"refraction\":{},\"total\":{}}},\
         \"rays_per_second\":{:.0},\"max_depth_reached\":{},\"image\":{},\"diagram\":{},\"nonfinite_pixels\":{},\"acne_pixels\":{},\"diagram_labels\":{{\"on_marks\":{},\"on_lines\":{}}}}}",
        json_string(chapter),
        render.width,
        render.height,
        render.spp,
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
        render.acne_pixels,
        w.labels_on_marks,
        w.labels_on_lines,
    )
}
