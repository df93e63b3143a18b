//! What a finished run writes: the image, the diagram and the heat maps (the report of
//! what was written is [`super::summary`]'s), and the progress line meanwhile.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use crate::cli::{Options, beside};
use crate::diagram;
use crate::output::{self, PngColor};
use crate::own::HeatMap;
use crate::render::Render;

/// What a finished run wrote, for the report.
pub(super) struct Written {
    pub(super) render: Render,
    pub(super) nonfinite_pixels: usize,
    /// Labels of the diagram on another label or a dot, and with a line through them.
    pub(super) labels_on_marks: usize,
    pub(super) labels_on_lines: usize,
    /// Texts of the diagram that run past its edge.
    pub(super) texts_cut: usize,
    /// Legend entries naming a style the diagram never drew, and ray-coloured styles drawn
    /// that the legend does not show.
    pub(super) legend_undrawn: Vec<String>,
    pub(super) unexplained: Vec<String>,
    pub(super) heat_maps: Vec<PathBuf>,
}

/// Writes the image, the diagram and the heat maps (the chapter's own `heat_maps`, and the
/// tree nodes visited per pixel when there is a tree). Each large buffer is
/// dropped as soon as it is written, so that no two are held at once (peak memory at
/// 1920×1080: docs/performance.md).
pub(super) fn write_outputs(
    own_maps: &[HeatMap],
    mut render: Render,
    options: &Options,
    draw: impl Fn(&Render) -> diagram::Figure,
) -> Result<Written, (PathBuf, std::io::Error)> {
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |e| (path, e)
    };
    let pixels = std::mem::take(&mut render.pixels);
    let image = output::to_srgb8(render.width, render.height, &pixels);
    drop(pixels);
    output::write_png_atomic(
        &options.out,
        image.width,
        image.height,
        PngColor::Rgb8,
        &image.bytes,
    )
    .map_err(failed(&options.out))?;
    let nonfinite_pixels = image.nonfinite_pixels;
    drop(image);
    let figure = draw(&render);
    diagram::write(&figure.pixmap, &options.diagram).map_err(failed(&options.diagram))?;
    let (labels_on_marks, labels_on_lines) = (figure.labels_on_marks, figure.labels_on_lines);
    let texts_cut = figure.texts_cut;
    let (legend_undrawn, unexplained) = (figure.legend_undrawn, figure.unexplained);
    let mut heat_maps = Vec::new();
    let tree = options
        .settings
        .bvh
        .is_some()
        .then_some(&crate::bvh::NODES_MAP);
    for map in own_maps.iter().chain(tree) {
        let values: Vec<u32> = render.pixel_stats.iter().map(map.field).collect();
        let path = beside(&options.out, map.suffix);
        let (w, h) = (render.width, render.height);
        let picture = diagram::heatmap::draw(&values, w, h, map.title, map.unit);
        diagram::write(&picture, &path).map_err(failed(&path))?;
        heat_maps.push(path);
    }
    Ok(Written {
        render,
        nonfinite_pixels,
        labels_on_marks,
        texts_cut,
        labels_on_lines,
        legend_undrawn,
        unexplained,
        heat_maps,
    })
}

/// The one line and the exit status for an output that could not be written.
pub(super) fn write_failed(chapter: &str, path: &Path, e: std::io::Error) -> ExitCode {
    eprintln!("{chapter}: could not write {}: {e}", path.display());
    ExitCode::FAILURE
}

/// Runs `render`, showing (when `show`) a progress line from the count of `rows_done` of
/// `height` rows once it takes over a second.
pub(super) fn with_progress(
    name: &str,
    height: u32,
    rows_done: &AtomicUsize,
    show: bool,
    render: impl FnOnce() -> Render,
) -> Render {
    let finished = AtomicBool::new(false);
    std::thread::scope(|s| {
        if show {
            s.spawn(|| {
                let start = Instant::now();
                let mut shown = false;
                while !finished.load(Ordering::Relaxed) {
                    std::thread::sleep(Duration::from_millis(100));
                    if start.elapsed() > Duration::from_secs(1) {
                        let done = rows_done.load(Ordering::Relaxed) as f64 / f64::from(height);
                        eprint!("\r{name}: rendering {:>3.0} %", 100.0 * done);
                        shown = true;
                    }
                }
                if shown {
                    eprint!("\r{}\r", " ".repeat(40));
                }
            });
        }
        let render = render();
        finished.store(true, Ordering::Relaxed);
        render
    })
}
