//! The shared runner: what every chapter binary does once it has named its scenes, its
//! `trace()` and its diagram — read the shared command line, render, write the image and
//! the diagram, and report.

use std::io::IsTerminal;
use std::process::ExitCode;
use std::sync::atomic::AtomicUsize;

use crate::camera::Camera;
use crate::cli::{self, ChapterCli, Command, Frame, Opt, Options};
use crate::diagram::{Diagram, Drawing, Figure};
use crate::output;
use crate::render::{Render, RenderOptions, compute_image};
use crate::scene::Scene;
use crate::tracer::{TraceSettings, Tracer};

mod summary;
mod written;
pub use crate::own::{HeatMap, Own, OwnFlag, Plain, SceneFn};
use summary::report;
pub use summary::summary_line;
use written::{with_progress, write_failed, write_outputs};

/// A scene a chapter can render: its name for `--scene`, and how it is made.
pub type NamedScene<O> = (&'static str, SceneFn<O>);

/// A chapter, as its binary declares it: the shared runner does the rest. What is the
/// chapter's own beyond these declarations (its `trace()`, its own options, its own pixels,
/// heat maps or way of drawing) is in `own` ([`Own`]).
#[derive(Clone)]
pub struct Chapter<O: Own> {
    /// The binary's name, e.g. `ch02_intersection`.
    pub name: &'static str,
    /// The chapter's number: it accepts the shared options that arrived by it.
    pub number: u32,
    /// One line for `--help`.
    pub title: &'static str,
    /// The chapter's scenes, by name; the first is the default, `--scene NAME` picks another.
    pub scenes: &'static [NamedScene<O>],
    /// The tracer's settings unless the command line changes them.
    pub settings: TraceSettings,
    /// The shared options that arrived by this chapter and that it does not use (chapter
    /// 11's card has no glass, so no `--fresnel`).
    pub leaves_out: &'static [Opt],
    /// The pixel the diagram and `--explain` show when none is named, as a fraction of the
    /// image's width and height.
    pub probe: (f32, f32),
    /// The image size and rays per pixel unless the command line says.
    pub frame: Frame,
    /// The ray diagram.
    pub diagram: Diagram,
    /// What the chapter brings of its own.
    pub own: O,
}

impl<O: Own> Chapter<O> {
    /// The default probe pixel for an image of `width × height`.
    pub fn default_probe(&self, width: u32, height: u32) -> (u32, u32) {
        let at = |f: f32, n: u32| ((f * n as f32) as u32).min(n - 1);
        (at(self.probe.0, width), at(self.probe.1, height))
    }

    /// Runs the chapter with the process's arguments.
    pub fn run(&self) -> ExitCode {
        run(self, std::env::args_os().skip(1))
    }
}

/// Runs a chapter with the given arguments: 0 done, 1 an output could not be written, 2 bad
/// arguments (nothing written).
pub fn run<O: Own, I: IntoIterator<Item = std::ffi::OsString>>(
    chapter: &Chapter<O>,
    args: I,
) -> ExitCode {
    let mut own = chapter.own.clone();
    let options = match parse_options(chapter, &mut own, args) {
        Ok(o) => o,
        Err(code) => return code,
    };
    let (scene, camera) = match build_scene(chapter, &own, &options) {
        Ok(built) => built,
        Err(Refused::Arguments(reason)) => return bad_arguments(chapter.name, &reason),
        Err(Refused::Scene(reason)) => {
            eprintln!("{}: {reason}", chapter.name);
            return ExitCode::FAILURE;
        }
    };
    let rows_done = AtomicUsize::new(0);
    let show = !options.quiet && std::io::stderr().is_terminal();
    let render = with_progress(chapter.name, camera.height(), &rows_done, show, || {
        let progress = Some(&rows_done);
        render(chapter, &own, &options, (&scene, &camera), progress, false)
    });
    let drawing = |render: &Render| draw(chapter, &own, &options, (&scene, &camera), render);
    match write_outputs(own.heat_maps(), render, &options, drawing) {
        Ok(written) => {
            report(chapter.name, &written, &options, &scene, &own.json());
            ExitCode::SUCCESS
        }
        Err((path, e)) => write_failed(chapter.name, &path, e),
    }
}

impl<O: Own> Chapter<O> {
    /// The command line as this chapter reads it, writing nothing: the options and the
    /// chapter's own part to run with (`Ok(None)` for `--help`), or the one-line reason it
    /// is refused (the runner prints it and exits with status 2).
    pub fn parse<I>(&self, args: I) -> Result<Option<(Options, O)>, String>
    where
        I: IntoIterator<Item = std::ffi::OsString>,
    {
        let mut own = self.own.clone();
        match cli::parse(&self.cli(&self.scene_names()), &mut own, args)? {
            Command::Help => Ok(None),
            // The settings' own check (the library's, as the scene's is): the command line
            // set them, so what it refuses is bad arguments.
            Command::Run(options) => match options.settings.check() {
                Ok(()) => Ok(Some((options, own))),
                Err(reason) => Err(reason),
            },
        }
    }

    /// The chapter's `--help` text.
    pub fn help(&self) -> String {
        cli::help(&self.cli(&self.scene_names()), &self.own)
    }

    fn scene_names(&self) -> Vec<&'static str> {
        self.scenes.iter().map(|(name, _)| *name).collect()
    }

    /// What the command line needs to know of the chapter.
    fn cli<'a>(&'a self, scenes: &'a [&'a str]) -> ChapterCli<'a> {
        ChapterCli {
            name: self.name,
            number: self.number,
            title: self.title,
            leaves_out: self.leaves_out,
            scenes,
            settings: &self.settings,
            frame: self.frame,
        }
    }
}

/// Renders the chapter's image with the probe pixels' logs, as its binary does.
fn render<O: Own>(
    chapter: &Chapter<O>,
    own: &O,
    options: &Options,
    (scene, camera): (&Scene, &Camera),
    progress: Option<&AtomicUsize>,
    probe_rows_only: bool,
) -> Render {
    let probe = options
        .explain
        .unwrap_or_else(|| chapter.default_probe(options.width, options.height));
    let render_options = RenderOptions {
        spp: options.spp,
        threads: options.threads,
        probes: probes(scene, camera, probe, chapter.diagram),
        progress,
        pixel_stats: !own.heat_maps().is_empty() || options.settings.bvh.is_some(),
        pixels: own.pixels(),
        probe_rows_only,
    };
    let mut tracer = Tracer::new(scene, options.settings);
    tracer.shade = Some(own.shade());
    compute_image(
        camera,
        &tracer,
        &render_options,
        |t: &mut Tracer, r: &crate::ray::Ray| own.trace(t, r),
    )
}

/// A chapter's render as its binary makes it, before anything is written.
pub struct Rendered {
    pub scene: Scene,
    pub camera: Camera,
    /// The image, what it cost, and the logs of the probe pixels the diagram is drawn from.
    pub render: Render,
}

impl<O: Own> Chapter<O> {
    /// Renders the chapter as its binary would with `args`, in-process and writing nothing
    /// (no image, no diagram, no progress line); the one-line reason when the arguments or
    /// the scene are refused.
    pub fn render<I>(&self, args: I) -> Result<Rendered, String>
    where
        I: IntoIterator<Item = std::ffi::OsString>,
    {
        let (options, own, (scene, camera)) = self.built(args)?;
        let render = render(self, &own, &options, (&scene, &camera), None, false);
        Ok(Rendered {
            scene,
            camera,
            render,
        })
    }

    /// The ray diagram as the binary would draw it with `args`, in-process and writing
    /// nothing. Only the rows holding the probe pixels are traced (the image is not
    /// needed), so it costs a small part of a run; the one-line reason when refused.
    pub fn figure<I>(&self, args: I) -> Result<Figure, String>
    where
        I: IntoIterator<Item = std::ffi::OsString>,
    {
        let (options, own, (scene, camera)) = self.built(args)?;
        let render = render(self, &own, &options, (&scene, &camera), None, true);
        Ok(draw(self, &own, &options, (&scene, &camera), &render))
    }

    /// The options, the own part, the scene and its camera for `args`, as the binary would
    /// build them (writing nothing), or the one-line reason they are refused.
    fn built<I>(&self, args: I) -> Result<Built<O>, String>
    where
        I: IntoIterator<Item = std::ffi::OsString>,
    {
        let (options, own) = self.parse(args)?.ok_or("--help renders nothing")?;
        let built = build_scene(self, &own, &options).map_err(|r| match r {
            Refused::Arguments(reason) | Refused::Scene(reason) => reason,
        })?;
        Ok((options, own, built))
    }
}

/// The chapter's diagram of a render's probe pixels.
fn draw<O: Own>(
    chapter: &Chapter<O>,
    own: &O,
    options: &Options,
    (scene, camera): (&Scene, &Camera),
    render: &Render,
) -> Figure {
    own.draw(
        &Drawing {
            chapter: chapter.name,
            scene,
            camera,
            settings: &options.settings,
            probes: &render.probes,
        },
        &chapter.diagram,
    )
}

/// What [`Chapter::built`] gives: the options, the chapter's own part, the scene and its
/// camera.
type Built<O> = (Options, O, (Scene, Camera));

/// Why a scene could not be built: arguments it refused (exit status 2), or a scene or
/// camera that is unusable (status 1).
enum Refused {
    Arguments(String),
    Scene(String),
}

/// Reads the command line: the options to run with, or the exit code to stop with (0 after
/// `--help`, 2 for bad arguments, with the reason printed). Nothing is written but `out/`.
fn parse_options<O: Own, I: IntoIterator<Item = std::ffi::OsString>>(
    chapter: &Chapter<O>,
    own: &mut O,
    args: I,
) -> Result<Options, ExitCode> {
    let options = match chapter.parse(args) {
        Ok(Some((options, parsed))) => {
            *own = parsed;
            options
        }
        Ok(None) => {
            print!("{}", chapter.help());
            return Err(ExitCode::SUCCESS);
        }
        Err(reason) => return Err(bad_arguments(chapter.name, &reason)),
    };
    if options.default_paths {
        let _ = std::fs::create_dir_all("out");
    }
    for (flag, path) in [("--out", &options.out), ("--diagram", &options.diagram)] {
        if let Err(reason) = output::check_writable(path) {
            let msg = format!("{flag} {}: {reason}", path.display());
            return Err(bad_arguments(chapter.name, &msg));
        }
    }
    Ok(options)
}

/// The scene `--scene` names (or the chapter's first) and its camera for the image's size,
/// or why not.
fn build_scene<O: Own>(
    chapter: &Chapter<O>,
    own: &O,
    options: &Options,
) -> Result<(Scene, Camera), Refused> {
    let named = options
        .scene
        .as_deref()
        .and_then(|name| chapter.scenes.iter().find(|(n, _)| *n == name))
        .or(chapter.scenes.first());
    let Some((_, make)) = named else {
        return Err(Refused::Scene("the chapter declares no scene".into()));
    };
    // What the chapter's own options name (an OBJ file) may be missing or malformed: bad
    // input.
    let scene = make.make(own).map_err(Refused::Arguments)?;
    let scene = match options.settings.bvh {
        Some(kind) => scene.with_bvh(kind),
        None => scene,
    };
    if let Err(reason) = scene.check() {
        return Err(Refused::Scene(format!("the scene is unusable: {reason}")));
    }
    match Camera::new(&scene.camera, options.width, options.height) {
        Ok(camera) => Ok((scene, camera)),
        Err(e) => Err(Refused::Scene(format!(
            "the scene's camera is unusable: {e}"
        ))),
    }
}

/// The one line and exit status 2 for bad arguments.
fn bad_arguments(chapter: &str, reason: &str) -> ExitCode {
    eprintln!("{chapter}: {reason} (see --help)");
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
