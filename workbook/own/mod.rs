//! What a chapter brings of its own: the one interface between a chapter and the shared
//! runner ([`crate::app`]). It names no chapter, and imports neither the runner nor the
//! command line, so a chapter's module can implement it without an import circle.
//!
//! The runner does what every chapter does (read the shared command line, build the scene,
//! render, write the image and the diagram, report). A chapter declares its name, scenes,
//! settings and diagram in a [`Chapter`](crate::app::Chapter), and everything else of its own
//! through one value of a type that implements [`Own`]: its `trace()`, its own options,
//! how its pixels are made when not as the mean of their rays, its extra pictures, its own
//! way of drawing the diagram. Every method has a default that adds nothing, so a chapter
//! whose only own part is its `trace()` uses [`Plain`].

use glam::Vec3;

pub mod adaptive;
pub mod figure;
pub mod sampling;

use crate::ray::Ray;
use crate::render::PixelRule;
use crate::scene::Scene;
pub use crate::tally::HeatMap;
use crate::tracer::{TraceSettings, Tracer};
pub use figure::{Diagram, Drawing, Figure};

/// What a chapter brings of its own. `Clone` and `Sync`: the chapter's value is copied
/// once for the run, read its options into, and shared by the rendering threads.
pub trait Own: Clone + Sync + Sized + 'static {
    /// The chapter's `trace()` for a primary ray.
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3;

    /// The chapter's lighting model as the ray log reads it (how `--explain` and the
    /// diagrams get each light's terms): Phong's unless the chapter lights its own way.
    fn shade(&self) -> crate::raylog::Shade {
        crate::shading::phong_terms
    }

    /// The chapter's own command-line options, in the order `--help` lists them (after the
    /// shared ones).
    fn flags() -> &'static [OwnFlag<Self>] {
        &[]
    }

    /// The checks that need every option read, the chapter's own and the shared ones; the
    /// chapter may change the run's settings here (chapter 12's model starts its spawned
    /// rays its own way). `run` holds the settings, the rays per pixel asked for and the
    /// scene's name; `given` says whether a flag was on the command line. A refusal is one
    /// line.
    fn finish(&mut self, run: Run, given: &dyn Fn(&str) -> bool) -> Result<(), String> {
        let _ = (run, given);
        Ok(())
    }

    /// The settings the chapter runs with under its own options and none of the shared
    /// ones: what the default file names compare the run's settings with.
    fn baseline(&self, settings: TraceSettings) -> TraceSettings {
        settings
    }

    /// What the default file names carry of the chapter's own options (`count-100`),
    /// after the shared settings' parts.
    fn name_parts(&self) -> Vec<String> {
        Vec::new()
    }

    /// How the chapter's pixels are made, when not as the mean of `spp` rays.
    fn pixels(&self) -> Option<&dyn PixelRule> {
        None
    }

    /// Heat maps the chapter writes beside its image.
    fn heat_maps(&self) -> &'static [HeatMap] {
        &[]
    }

    /// Members the chapter adds to the `--json` summary, each as `,"name":value` (chapter
    /// 9's dispersion mode, chapter 12's model).
    fn json(&self) -> String {
        String::new()
    }

    /// The diagram, drawn by `diagram` unless the chapter draws it its own way.
    fn draw(&self, d: &Drawing, diagram: &Diagram) -> Figure {
        (diagram.draw)(d)
    }
}

/// What [`Own::finish`] sees of the run: its settings (which it may change), the rays per
/// pixel asked for, and the scene's name.
pub struct Run<'a> {
    pub settings: &'a mut TraceSettings,
    pub spp: u32,
    pub scene: &'a str,
}

/// One of a chapter's own options: the flag, its value's placeholder (empty for a flag
/// that takes none), one line for `--help`, its default as `--help` shows it, and what it
/// sets in the chapter's value.
pub struct OwnFlag<O> {
    pub flag: &'static str,
    pub value: &'static str,
    pub help: &'static str,
    pub default: fn(&O) -> String,
    /// Reads the value (`""` for a flag that takes none) into the chapter's value.
    pub set: fn(&mut O, &str) -> Result<(), String>,
}

/// How a chapter makes one of its scenes: a fixed scene, or one built from the chapter's
/// own options (chapter 8's `--count`, chapter 9's `--material`), which may refuse them.
pub enum SceneFn<O> {
    Fixed(fn() -> Scene),
    FromOptions(fn(&O) -> Result<Scene, String>),
}

impl<O> SceneFn<O> {
    pub fn make(&self, own: &O) -> Result<Scene, String> {
        match self {
            SceneFn::Fixed(make) => Ok(make()),
            SceneFn::FromOptions(make) => make(own),
        }
    }
}

/// A chapter whose only own part is its `trace()`.
#[derive(Clone, Copy)]
pub struct Plain(pub fn(&mut Tracer, &Ray) -> Vec3);

impl Own for Plain {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        (self.0)(tracer, ray)
    }
}

/// `value` read as a `T`, or the one-line reason naming the flag `name` and `what` it
/// expects.
pub fn number<T: std::str::FromStr>(name: &str, value: &str, what: &str) -> Result<T, String> {
    value
        .trim()
        .parse::<T>()
        .map_err(|_| format!("{name} expects {what}, got \"{value}\""))
}

/// `value` as a whole number from `lo` to `hi`, or the reason.
pub fn in_range(name: &str, value: &str, lo: u64, hi: u64) -> Result<u64, String> {
    let what = format!("a whole number from {lo} to {hi}");
    let n: i128 = number(name, value, &what)?;
    if n < i128::from(lo) || n > i128::from(hi) {
        return Err(format!("{name} expects {what}, got {n}"));
    }
    Ok(n as u64)
}

/// One of the words `choices` lists, as the value it stands for.
pub fn choice<T: Copy>(name: &str, value: &str, choices: &[(&str, T)]) -> Result<T, String> {
    choices
        .iter()
        .find(|(word, _)| *word == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let words: Vec<&str> = choices.iter().map(|(w, _)| *w).collect();
            format!(
                "{name} expects {}, got \"{value}\"",
                match words.split_last() {
                    Some((last, [])) => last.to_string(),
                    Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
                    None => String::new(),
                }
            )
        })
}
