//! What every chapter binary does: read the shared command line, render the chapter's
//! scene with the chapter's stage, write the image and the diagram, and report.

use std::io::IsTerminal;
use std::path::Path;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use crate::camera::Camera;
use crate::cli::{self, Command, Options, Uses};
use crate::diagram;
use crate::output::{self, PngColor};
use crate::raylog;
use crate::render::{PixelStats, Render, RenderOptions};
use crate::scene::Scene;
use crate::stage::{Stage, TraceSettings};

/// A scene a chapter can render: its name for `--scene`, and the function that builds it.
pub type NamedScene = (&'static str, fn() -> Scene);

/// A chapter, as its binary declares it.
#[derive(Clone, Copy, Debug)]
pub struct Chapter {
    /// The binary's name, e.g. `ch02_intersection`.
    pub name: &'static str,
    /// One line for `--help`.
    pub title: &'static str,
    pub stage: Stage,
    /// The chapter's scenes, by name; the first is the default, `--scene NAME` picks another.
    pub scenes: &'static [NamedScene],
    /// The tracer's settings unless the command line changes them.
    pub settings: TraceSettings,
    /// The pixel the diagram and `--explain` show when none is named, as a fraction of the
    /// image's width and height.
    pub probe: (f32, f32),
    pub uses: Uses,
}

impl Chapter {
    /// The default probe pixel for an image of `width × height`.
    pub fn default_probe(&self, width: u32, height: u32) -> (u32, u32) {
        let at = |f: f32, n: u32| ((f * n as f32) as u32).min(n - 1);
        (at(self.probe.0, width), at(self.probe.1, height))
    }
}

/// Runs a chapter binary with the process's arguments.
pub fn main(chapter: &Chapter) -> ExitCode {
    run(chapter, std::env::args_os().skip(1))
}

/// Runs a chapter with the given arguments: 0 done, 1 an output could not be written, 2 bad
/// arguments (nothing written).
pub fn run<I: IntoIterator<Item = std::ffi::OsString>>(chapter: &Chapter, args: I) -> ExitCode {
    let bad_arguments = |reason: String| {
        eprintln!("{}: {reason} (see --help)", chapter.name);
        ExitCode::from(2)
    };
    let scene_names: Vec<&str> = chapter.scenes.iter().map(|(name, _)| *name).collect();
    let options = match cli::parse(chapter.name, chapter.uses, &scene_names, args) {
        Ok(Command::Run(o)) => o,
        Ok(Command::Help) => {
            print!(
                "{}",
                cli::help(chapter.name, chapter.title, chapter.uses, &scene_names)
            );
            return ExitCode::SUCCESS;
        }
        Err(reason) => return bad_arguments(reason),
    };
    if options.default_paths {
        let _ = std::fs::create_dir_all("out");
    }
    for (flag, path) in [("--out", &options.out), ("--diagram", &options.diagram)] {
        if let Err(reason) = output::check_writable(path) {
            return bad_arguments(format!("{flag} {}: {reason}", path.display()));
        }
    }

    let make_scene = options
        .scene
        .as_deref()
        .and_then(|name| chapter.scenes.iter().find(|(n, _)| *n == name))
        .or(chapter.scenes.first())
        .map(|(_, make)| *make);
    let Some(make_scene) = make_scene else {
        eprintln!("{}: the chapter declares no scene", chapter.name);
        return ExitCode::FAILURE;
    };
    let scene = make_scene();
    let camera = match Camera::new(&scene.camera, options.width, options.height) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("{}: the scene's camera is unusable: {e}", chapter.name);
            return ExitCode::FAILURE;
        }
    };
    let probe = options
        .explain
        .unwrap_or_else(|| chapter.default_probe(options.width, options.height));

    let mut render = render_with_progress(chapter, &scene, &camera, &options, probe);

    // Each large buffer is dropped as soon as it is written, so that no two are held at
    // once (peak memory at 1920×1080: docs/performance.md).
    let image = output::to_srgb8(
        render.width,
        render.height,
        &std::mem::take(&mut render.pixels),
    );
    if let Err(e) = output::write_png_atomic(
        &options.out,
        image.width,
        image.height,
        PngColor::Rgb8,
        &image.bytes,
    ) {
        return write_failed(chapter, &options.out, e);
    }
    let nonfinite_pixels = image.nonfinite_pixels;
    drop(image);
    let pixmap = chapter.stage.diagram(&scene, &camera, &render);
    if let Err(e) = diagram::write(&pixmap, &options.diagram) {
        return write_failed(chapter, &options.diagram, e);
    }
    drop(pixmap);
    // Chapter 7: heat maps of the depth reached and the rays traced, beside the image.
    let mut heat_maps = Vec::new();
    if chapter.stage.heat_maps() {
        type Field = fn(&PixelStats) -> u32;
        let depth: Field = |s| s.depth;
        let rays: Field = |s| s.rays;
        for (suffix, field, title, unit) in [
            ("depth", depth, "depth reached per pixel", "bounces"),
            ("rays", rays, "rays traced per pixel (all kinds)", "rays"),
        ] {
            let values: Vec<u32> = render.pixel_stats.iter().map(field).collect();
            let path = beside(&options.out, suffix);
            let map = diagram::heatmap::draw(&values, render.width, render.height, title, unit);
            if let Err(e) = diagram::write(&map, &path) {
                return write_failed(chapter, &path, e);
            }
            heat_maps.push(path);
        }
    }

    if options.explain.is_some() {
        if let Some(p) = render.probes.first() {
            let text = raylog::explain(p, &scene);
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
            summary_json(chapter.name, &render, &options, nonfinite_pixels)
        );
    }
    if !options.quiet {
        eprintln!("{}", summary_line(chapter, &render, nonfinite_pixels));
        eprintln!("  image:   {}", options.out.display());
        eprintln!("  diagram: {}", options.diagram.display());
        for path in &heat_maps {
            eprintln!("  heat map: {}", path.display());
        }
        if nonfinite_pixels > 0 {
            eprintln!(
                "  warning: {} pixels were NaN or infinite (painted magenta)",
                nonfinite_pixels
            );
        }
    }
    ExitCode::SUCCESS
}

/// The one line and the exit status for an output that could not be written.
fn write_failed(chapter: &Chapter, path: &Path, e: std::io::Error) -> ExitCode {
    eprintln!("{}: could not write {}: {e}", chapter.name, path.display());
    ExitCode::FAILURE
}

/// `dir/name-SUFFIX.png` for `dir/name.png`: where a chapter's extra images go.
pub fn beside(image: &Path, suffix: &str) -> std::path::PathBuf {
    let stem = image
        .file_stem()
        .map_or("image".into(), |s| s.to_string_lossy());
    image.with_file_name(format!("{stem}-{suffix}.png"))
}

/// Renders, showing a progress line on a terminal when the render takes over a second.
fn render_with_progress(
    chapter: &Chapter,
    scene: &Scene,
    camera: &Camera,
    options: &Options,
    probe: (u32, u32),
) -> Render {
    let rows_done = AtomicUsize::new(0);
    let finished = AtomicBool::new(false);
    let show = !options.quiet && std::io::stderr().is_terminal();
    let render_options = RenderOptions {
        spp: options.spp,
        threads: options.threads,
        probes: chapter.stage.probes(scene, camera, probe),
        progress: Some(&rows_done),
        pixel_stats: chapter.stage.heat_maps(),
    };
    std::thread::scope(|s| {
        if show {
            s.spawn(|| {
                let start = Instant::now();
                let mut shown = false;
                while !finished.load(Ordering::Relaxed) {
                    std::thread::sleep(Duration::from_millis(100));
                    if start.elapsed() > Duration::from_secs(1) {
                        let done = rows_done.load(Ordering::Relaxed) as f64 / camera.height as f64;
                        eprint!("\r{}: rendering {:>3.0} %", chapter.name, 100.0 * done);
                        shown = true;
                    }
                }
                if shown {
                    eprint!("\r{}\r", " ".repeat(40));
                }
            });
        }
        let mut settings = chapter.settings;
        if let Some(offset) = options.offset {
            settings.offset = offset;
        }
        if let Some(depth) = options.max_depth {
            settings.max_depth = depth;
        }
        if let Some(fresnel) = options.fresnel {
            settings.fresnel = fresnel;
        }
        if let Some(w) = options.min_weight {
            settings.min_weight = w;
        }
        if let Some(on) = options.material_stop {
            settings.material_stop = on;
        }
        let render = chapter
            .stage
            .render(scene, camera, &render_options, &settings);
        finished.store(true, Ordering::Relaxed);
        render
    })
}

/// Rays per second, or 0 when the render was too quick to time.
fn rays_per_second(render: &Render) -> f64 {
    if render.seconds > 0.0 {
        render.counts.total() as f64 / render.seconds
    } else {
        0.0
    }
}

/// The one-line summary printed on stderr.
pub fn summary_line(chapter: &Chapter, render: &Render, nonfinite: usize) -> String {
    let c = &render.counts;
    let acne = if chapter.stage.has_shadows() {
        format!(", {} acne pixels", render.acne_pixels)
    } else {
        String::new()
    };
    let chapter = chapter.name;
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
pub fn summary_json(chapter: &str, render: &Render, options: &Options, nonfinite: usize) -> String {
    let c = &render.counts;
    format!(
        "{{\"chapter\":{},\"width\":{},\"height\":{},\"spp\":{},\"threads\":{},\"seconds\":{:.6},\
         \"rays\":{{\"primary\":{},\"shadow\":{},\"reflection\":{},\"refraction\":{},\"total\":{}}},\
         \"rays_per_second\":{:.0},\"max_depth_reached\":{},\"image\":{},\"diagram\":{},\"nonfinite_pixels\":{},\"acne_pixels\":{}}}",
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
    )
}
