//! The shared runner: what every chapter binary does once it has named its scenes, its
//! `trace()` and its diagram — read the shared command line, render, write the image and
//! the diagram, and report.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use crate::adaptive::Adaptive;
use crate::camera::Camera;
use crate::cli::{self, ChapterCli, Command, Frame, Opt, Options, SceneArgs, beside};
use crate::diagram::{self, Diagram, Drawing};
use crate::output::{self, PngColor};
use crate::raylog;
use crate::render::{PixelFn, PixelStats, Render, RenderOptions, compute_image};
use crate::scene::Scene;
use crate::tracer::{TraceFn, TraceSettings, Tracer};

mod summary;
use summary::summary_json;
pub use summary::summary_line;

/// A scene a chapter can render: its name for `--scene`, and the function that builds it.
pub type NamedScene = (&'static str, fn() -> Scene);

/// Builds the scene `--scene` names from what else the command line says of it (chapter
/// 8's `--count` and `--mesh`); the reason, when the arguments cannot make a scene.
pub type SceneBuilder = fn(&str, &SceneArgs) -> Result<Scene, String>;

/// What a chapter may ask beyond the usual: its own image size and rays per pixel, a scene
/// built from the command line (chapter 8), and pixels made its own way under
/// `--faithful` (chapter 11).
#[derive(Clone, Copy)]
pub struct Extras {
    pub frame: Frame,
    pub build: Option<SceneBuilder>,
    pub faithful: Option<PixelFn>,
}

impl Extras {
    /// Nothing beyond the usual.
    pub const NONE: Extras = Extras {
        frame: Frame::DEFAULT,
        build: None,
        faithful: None,
    };
}

/// A chapter, as its binary declares it: the shared runner does the rest.
#[derive(Clone, Copy)]
pub struct Chapter {
    /// The binary's name, e.g. `ch02_intersection`.
    pub name: &'static str,
    /// One line for `--help`.
    pub title: &'static str,
    /// The chapter's scenes, by name; the first is the default, `--scene NAME` picks another.
    pub scenes: &'static [NamedScene],
    /// The tracer's settings unless the command line changes them.
    pub settings: TraceSettings,
    /// The options of later chapters that this one accepts (`--offset`, `--max-depth`, …).
    pub options: &'static [Opt],
    /// The pixel the diagram and `--explain` show when none is named, as a fraction of the
    /// image's width and height.
    pub probe: (f32, f32),
    /// Chapter 7: heat maps of depth and rays per pixel beside the image.
    pub heat_maps: bool,
}

impl Chapter {
    /// The default probe pixel for an image of `width × height`.
    pub fn default_probe(&self, width: u32, height: u32) -> (u32, u32) {
        let at = |f: f32, n: u32| ((f * n as f32) as u32).min(n - 1);
        (at(self.probe.0, width), at(self.probe.1, height))
    }

    /// Runs the chapter with the process's arguments: renders with `trace`, draws `diagram`.
    pub fn run(&self, trace: TraceFn, diagram: Diagram) -> ExitCode {
        run(self, trace, diagram, std::env::args_os().skip(1))
    }

    /// As [`Chapter::run`], with the scene made by `build` from its name and the command
    /// line's scene arguments (chapter 8); the chapter's `scenes` name the choices.
    pub fn run_with(&self, trace: TraceFn, diagram: Diagram, build: SceneBuilder) -> ExitCode {
        let extras = Extras {
            build: Some(build),
            ..Extras::NONE
        };
        run_built(self, trace, diagram, extras, std::env::args_os().skip(1))
    }

    /// As [`Chapter::run`], with what `extras` asks beyond the usual.
    pub fn run_extended(&self, trace: TraceFn, diagram: Diagram, extras: Extras) -> ExitCode {
        run_built(self, trace, diagram, extras, std::env::args_os().skip(1))
    }
}

/// Runs a chapter with the given arguments: 0 done, 1 an output could not be written, 2 bad
/// arguments (nothing written).
pub fn run<I: IntoIterator<Item = std::ffi::OsString>>(
    chapter: &Chapter,
    trace: TraceFn,
    diagram: Diagram,
    args: I,
) -> ExitCode {
    run_built(chapter, trace, diagram, Extras::NONE, args)
}

/// [`run`], with what `extras` asks beyond the usual.
pub fn run_built<I: IntoIterator<Item = std::ffi::OsString>>(
    chapter: &Chapter,
    trace: TraceFn,
    diagram: Diagram,
    extras: Extras,
    args: I,
) -> ExitCode {
    let build = extras.build;
    let options = match parse_options(chapter, extras.frame, args) {
        Ok(o) => o,
        Err(code) => return code,
    };
    let (scene, camera) = match build_scene(chapter, &options, build) {
        Ok(built) => built,
        Err(code) => return code,
    };
    let probe = options
        .explain
        .unwrap_or_else(|| chapter.default_probe(options.width, options.height));
    let rows_done = AtomicUsize::new(0);
    let render_options = RenderOptions {
        spp: options.spp,
        threads: options.threads,
        probes: probes(&scene, &camera, probe, diagram),
        progress: Some(&rows_done),
        pixel_stats: chapter.heat_maps || options.settings.bvh.is_some(),
        adaptive: options.adaptive.map(|threshold| Adaptive {
            threshold,
            max_level: options.max_level.unwrap_or(cli::DEFAULT_MAX_LEVEL),
        }),
        own_pixel: extras.faithful.filter(|_| options.faithful),
    };
    let tracer = Tracer::new(&scene, options.settings);
    let show = !options.quiet && std::io::stderr().is_terminal();
    let render = with_progress(chapter.name, camera.height(), &rows_done, show, || {
        compute_image(&camera, &tracer, &render_options, trace)
    });
    let drawing = |render: &Render| {
        (diagram.draw)(&Drawing {
            chapter: chapter.name,
            scene: &scene,
            camera: &camera,
            settings: &options.settings,
            faithful: options.faithful,
            probes: &render.probes,
        })
    };
    match write_outputs(chapter, render, &options, drawing) {
        Ok(written) => {
            report(chapter, &written, &options, &scene);
            ExitCode::SUCCESS
        }
        Err((path, e)) => write_failed(chapter, &path, e),
    }
}

/// Reads the command line: the options to run with, or the exit code to stop with (0 after
/// `--help`, 2 for bad arguments, with the reason printed). Nothing is written but `out/`.
fn parse_options<I: IntoIterator<Item = std::ffi::OsString>>(
    chapter: &Chapter,
    frame: Frame,
    args: I,
) -> Result<Options, ExitCode> {
    let scene_names: Vec<&str> = chapter.scenes.iter().map(|(name, _)| *name).collect();
    let cli = ChapterCli {
        name: chapter.name,
        title: chapter.title,
        accepts: chapter.options,
        scenes: &scene_names,
        settings: &chapter.settings,
        frame,
    };
    let options = match cli::parse(&cli, args) {
        Ok(Command::Run(o)) => o,
        Ok(Command::Help) => {
            print!("{}", cli::help(&cli));
            return Err(ExitCode::SUCCESS);
        }
        Err(reason) => return Err(bad_arguments(chapter, &reason)),
    };
    // The settings' own check (the library's, as the scene's is): the command line set
    // them, so what it refuses is bad arguments.
    if let Err(reason) = options.settings.check() {
        return Err(bad_arguments(chapter, &reason));
    }
    if options.default_paths {
        let _ = std::fs::create_dir_all("out");
    }
    for (flag, path) in [("--out", &options.out), ("--diagram", &options.diagram)] {
        if let Err(reason) = output::check_writable(path) {
            let msg = format!("{flag} {}: {reason}", path.display());
            return Err(bad_arguments(chapter, &msg));
        }
    }
    Ok(options)
}

/// The scene `--scene` names (or the chapter's first) and its camera for the image's size;
/// exit code 1, with the reason printed, when either is unusable.
fn build_scene(
    chapter: &Chapter,
    options: &Options,
    build: Option<SceneBuilder>,
) -> Result<(Scene, Camera), ExitCode> {
    let named = options
        .scene
        .as_deref()
        .and_then(|name| chapter.scenes.iter().find(|(n, _)| *n == name))
        .or(chapter.scenes.first());
    let Some(&(name, make)) = named else {
        eprintln!("{}: the chapter declares no scene", chapter.name);
        return Err(ExitCode::FAILURE);
    };
    let scene = match build {
        None => make(),
        // What the arguments name (an OBJ file) may be missing or malformed: bad input.
        Some(build) => build(name, &options.scene_args).map_err(|e| bad_arguments(chapter, &e))?,
    };
    let scene = match options.settings.bvh {
        Some(kind) => scene.with_bvh(kind),
        None => scene,
    };
    if let Err(reason) = scene.check() {
        eprintln!("{}: the scene is unusable: {reason}", chapter.name);
        return Err(ExitCode::FAILURE);
    }
    match Camera::new(&scene.camera, options.width, options.height) {
        Ok(camera) => Ok((scene, camera)),
        Err(e) => {
            eprintln!("{}: the scene's camera is unusable: {e}", chapter.name);
            Err(ExitCode::FAILURE)
        }
    }
}

/// The one line and exit status 2 for bad arguments.
fn bad_arguments(chapter: &Chapter, reason: &str) -> ExitCode {
    eprintln!("{}: {reason} (see --help)", chapter.name);
    ExitCode::from(2)
}

/// The pixels whose rays are logged: the probe first, then those the diagram asks for.
fn probes(scene: &Scene, camera: &Camera, probe: (u32, u32), diagram: Diagram) -> Vec<(u32, u32)> {
    let mut probes = vec![probe];
    for p in (diagram.pixels)(scene, camera, probe) {
        if !probes.contains(&p) {
            probes.push(p);
        }
    }
    probes
}

/// What a finished run wrote, for the report.
struct Written {
    render: Render,
    nonfinite_pixels: usize,
    /// Labels of the diagram on another label or a dot, and with a line through them.
    labels_on_marks: usize,
    labels_on_lines: usize,
    /// Texts of the diagram that run past its edge.
    texts_cut: usize,
    /// Legend entries naming a style the diagram never drew, and ray-coloured styles drawn
    /// that the legend does not show.
    legend_undrawn: Vec<String>,
    unexplained: Vec<String>,
    heat_maps: Vec<PathBuf>,
}

/// Writes the image, the diagram and (chapter 7) the heat maps. Each large buffer is
/// dropped as soon as it is written, so that no two are held at once (peak memory at
/// 1920×1080: docs/performance.md).
fn write_outputs(
    chapter: &Chapter,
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
    type Field = fn(&PixelStats) -> u32;
    let mut maps: Vec<(&str, Field, &str, &str)> = Vec::new();
    if chapter.heat_maps {
        let depth: Field = |s| s.depth;
        let rays: Field = |s| s.rays;
        for (suffix, field, title, unit) in [
            ("depth", depth, "depth reached per pixel", "bounces"),
            ("rays", rays, "rays traced per pixel (all kinds)", "rays"),
        ] {
            maps.push((suffix, field, title, unit));
        }
    }
    if options.settings.bvh.is_some() {
        let nodes: Field = |s| s.nodes;
        maps.push((
            "nodes",
            nodes,
            "tree nodes visited per pixel (all rays)",
            "nodes",
        ));
    }
    {
        for (suffix, field, title, unit) in maps {
            let values: Vec<u32> = render.pixel_stats.iter().map(field).collect();
            let path = beside(&options.out, suffix);
            let map = diagram::heatmap::draw(&values, render.width, render.height, title, unit);
            diagram::write(&map, &path).map_err(failed(&path))?;
            heat_maps.push(path);
        }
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

/// Prints what `--explain`, `--json` and the summary line ask for.
fn report(chapter: &Chapter, w: &Written, options: &Options, scene: &Scene) {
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
        println!("{}", summary_json(chapter.name, w, options, scene.tree()));
    }
    if !options.quiet {
        eprintln!("{}", summary_line(chapter.name, render, w.nonfinite_pixels));
        if let Some(bvh) = scene.tree() {
            eprintln!("{}", summary::accel_line(bvh, render));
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

/// The one line and the exit status for an output that could not be written.
fn write_failed(chapter: &Chapter, path: &Path, e: std::io::Error) -> ExitCode {
    eprintln!("{}: could not write {}: {e}", chapter.name, path.display());
    ExitCode::FAILURE
}

/// Runs `render`, showing (when `show`) a progress line from the count of `rows_done` of
/// `height` rows once it takes over a second.
fn with_progress(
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
