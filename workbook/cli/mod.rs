//! The command line every chapter binary shares.
//!
//! One parser for all chapters, so that every chapter behaves the same. A chapter accepts
//! the shared options that have arrived by it ([`LATER`], one table for all; the chapter
//! each arrives in is the course's list, [`crate::course::CHAPTERS`]), except those
//! it leaves out, and its own ([`OwnFlag`](crate::own::OwnFlag), from its [`Own`] part); one it does not accept
//! is an error that says where that option arrives, never silently ignored. Every error is
//! one line; the binary prints it with a `--help` hint and exits with status 2 before
//! writing anything.

use std::ffi::OsString;
use std::path::PathBuf;

mod flags;
mod later;
mod paths;

pub use crate::own::sampling::MAX_LIGHT_SAMPLES;
use flags::{Flag, apply, flag_of};
pub use later::{LATER, Later, Opt};
pub use paths::beside;
use paths::name_suffix;

use crate::own::{Own, Run};
pub use crate::own::{choice, in_range, number};
use crate::tracer::TraceSettings;

/// The largest image side accepted: 16384 pixels.
pub const MAX_SIDE: u32 = 16_384;
/// The most pixels accepted in one image: 64 Mi (about 8192 × 8192; 1.5 GiB of linear colour).
pub const MAX_PIXELS: u64 = 64 << 20;
/// The most rays per pixel accepted.
pub const MAX_SPP: u32 = 4096;
/// The most worker threads accepted.
pub const MAX_THREADS: usize = 256;
/// The deepest recursion accepted for `--max-depth`.
pub use crate::tracer::MAX_DEPTH;

/// What the parser needs to know of a chapter: its name and number, the shared options it
/// leaves out, its scenes (the first is the default) and its settings (for the defaults
/// `--help` shows).
#[derive(Clone, Copy, Debug)]
pub struct ChapterCli<'a> {
    pub name: &'a str,
    /// The chapter's number: the shared options that arrived by it are its own to accept.
    pub number: u32,
    pub title: &'a str,
    pub leaves_out: &'a [Opt],
    pub scenes: &'a [&'a str],
    pub settings: &'a TraceSettings,
    /// The image size and rays per pixel unless `--width`, `--height`, `--spp` say.
    pub frame: Frame,
}

/// A chapter's default image: `width × height` pixels, `spp` rays each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub spp: u32,
}

impl Frame {
    /// 640×480, one ray per pixel.
    pub const VGA: Frame = Frame {
        width: 640,
        height: 480,
        spp: 1,
    };
}

/// The parsed options of a chapter run.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    pub width: u32,
    pub height: u32,
    pub spp: u32,
    pub out: PathBuf,
    pub diagram: PathBuf,
    /// `true` when `out` and `diagram` are the defaults under `out/` (that folder is
    /// created if missing; a folder the user names must exist).
    pub default_paths: bool,
    pub explain: Option<(u32, u32)>,
    /// The chapter's settings with what `--offset`, `--max-depth`, `--fresnel`,
    /// `--min-weight` and `--material-stop` change.
    pub settings: TraceSettings,
    /// `--scene NAME`, for a chapter with more than one scene; `None` for its default.
    pub scene: Option<String>,
    /// 0 = one per core.
    pub threads: usize,
    pub json: bool,
    pub quiet: bool,
}

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq)]
// Parsed once per run and taken apart at once: its size does not matter.
#[allow(clippy::large_enum_variant)]
pub enum Command {
    Run(Options),
    Help,
}

/// The help text of a chapter whose own part is `own`.
pub fn help<O: Own>(chapter: &ChapterCli, own: &O) -> String {
    let name = chapter.name;
    let mut s = format!(
        "{name} — {}\n\n\
         Usage: cargo run --bin {name} -- [OPTIONS]\n\n\
         Options:\n  \
         --width N          image width in pixels (default {}, 1..={MAX_SIDE})\n  \
         --height N         image height in pixels (default {}, 1..={MAX_SIDE})\n  \
         --spp N            rays per pixel (default {}, 1..={MAX_SPP})\n  \
         --out PATH         image, PNG (default out/{name}.png, plus the scene and any\n                     \
         setting changed: out/{name}-spp-4.png)\n  \
         --diagram PATH     ray diagram, PNG (default beside the image: …-diagram.png)\n  \
         --explain X,Y      print the ray tree of pixel (X,Y) and draw it in the diagram\n",
        chapter.title, chapter.frame.width, chapter.frame.height, chapter.frame.spp,
    );
    let mut line = |flag: &str, value: &str, help: &str, default: String| {
        let flag = format!("{flag} {value}");
        let flag = flag.trim_end();
        s.push_str(&format!("  {flag:<18} {help} (default {default})\n"));
    };
    for later in LATER.iter().filter(|l| chapter.accepts(l)) {
        let default = later.default_in(chapter.settings);
        line(later.flag, later.value, later.help, default);
    }
    for f in O::flags() {
        line(f.flag, f.value, f.help, (f.default)(own));
    }
    if chapter.scenes.len() > 1 {
        s.push_str(&format!(
            "  --scene NAME       {} (default {})\n",
            chapter.scenes.join(", "),
            chapter.scenes[0]
        ));
    }
    s.push_str(
        "  --threads N        worker threads, 0 = one per core (default 0)\n  \
         --json             print the summary as one JSON object on stdout\n  \
         --quiet            nothing on stderr but errors (no progress, no summary)\n  \
         -h, --help         this text\n\n\
         Exit status: 0 done, 1 an output could not be written, 2 bad arguments.\n",
    );
    s
}

impl ChapterCli<'_> {
    /// Whether the chapter accepts the shared option `later`: it has arrived by this
    /// chapter, and the chapter does not leave it out.
    pub fn accepts(&self, later: &Later) -> bool {
        let arrives = crate::course::bringing(later.flag).map_or(1, |c| c.number);
        arrives <= self.number && !self.leaves_out.contains(&later.opt)
    }
}

fn png_path(name: &str, value: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(value);
    let is_png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(format!(
            "{name} expects a file name ending in .png, got \"{value}\""
        ));
    }
    Ok(path)
}

/// The pixel `--explain X,Y` names, checked against the final image size.
fn explain_pixel(text: &str, width: u32, height: u32) -> Result<(u32, u32), String> {
    let bad = || {
        format!("--explain expects X,Y with 0 ≤ X < {width} and 0 ≤ Y < {height}, got \"{text}\"")
    };
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    let x: u32 = x.trim().parse().map_err(|_| bad())?;
    let y: u32 = y.trim().parse().map_err(|_| bad())?;
    if x >= width || y >= height {
        return Err(bad());
    }
    Ok((x, y))
}

/// Parses the arguments after the program name, the chapter's own options into `own`.
pub fn parse<O: Own, I>(chapter: &ChapterCli, own: &mut O, args: I) -> Result<Command, String>
where
    I: IntoIterator<Item = OsString>,
{
    let name = chapter.name;
    let mut o = Options {
        width: chapter.frame.width,
        height: chapter.frame.height,
        spp: chapter.frame.spp,
        out: PathBuf::from(format!("out/{name}.png")),
        diagram: PathBuf::new(),
        default_paths: true,
        explain: None,
        settings: *chapter.settings,
        scene: None,
        threads: 0,
        json: false,
        quiet: false,
    };
    let (mut seen, mut explain) = (Vec::<String>::new(), None);
    let mut args = args.into_iter();
    while let Some(arg) = args.next() {
        let arg = arg
            .into_string()
            .map_err(|a| format!("argument {a:?} is not valid UTF-8"))?;
        if arg == "-h" || arg == "--help" {
            return Ok(Command::Help);
        }
        if !arg.starts_with("--") {
            return Err(format!(
                "unexpected argument \"{arg}\" (options start with --)"
            ));
        }
        let (flag, inline) = match arg.split_once('=') {
            Some((n, v)) => (n.to_string(), Some(v.to_string())),
            None => (arg.clone(), None),
        };
        let kind = flag_of::<O>(chapter, &flag)?;
        if seen.contains(&flag) {
            return Err(format!("{flag} is given twice"));
        }
        seen.push(flag.clone());
        let value = match inline {
            Some(_) if !kind.takes_value() => return Err(format!("{flag} takes no value")),
            None if !kind.takes_value() => String::new(),
            Some(v) => v,
            None => match args.next().map(OsString::into_string) {
                // No value: the end of the line, or the next option.
                None => return Err(format!("{flag} needs a value")),
                Some(Ok(v)) if v.starts_with("--") => {
                    return Err(format!("{flag} needs a value (got the option {v})"));
                }
                Some(Ok(v)) => v,
                Some(Err(a)) => {
                    return Err(format!("the value of {flag}, {a:?}, is not valid UTF-8"));
                }
            },
        };
        match kind {
            Flag::Common(c) => apply(&mut o, &mut explain, chapter, (c, &flag), value)?,
            Flag::Shared(opt) => later::apply(&mut o.settings, opt, &flag, &value)?,
            Flag::Own(f) => (f.set)(own, &value)?,
        }
    }
    finish(o, own, explain, &seen, chapter)
}

/// The checks that need every option: the image size, `--explain` within it, the two
/// output files apart; and the default file names, which follow the settings (the image
/// under `out/`, the diagram beside the image unless `--diagram` names it).
fn finish<O: Own>(
    mut o: Options,
    own: &mut O,
    explain: Option<String>,
    seen: &[String],
    chapter: &ChapterCli,
) -> Result<Command, String> {
    let pixels = u64::from(o.width) * u64::from(o.height);
    if pixels > MAX_PIXELS {
        return Err(format!(
            "{}×{} is {pixels} pixels; at most {MAX_PIXELS} are accepted",
            o.width, o.height
        ));
    }
    o.explain = explain
        .map(|t| explain_pixel(&t, o.width, o.height))
        .transpose()?;
    let given = |flag: &str| seen.iter().any(|f| f == flag);
    let scene = o.scene.clone();
    let scene = scene.as_deref().or(chapter.scenes.first().copied());
    let run = Run {
        settings: &mut o.settings,
        spp: o.spp,
        scene: scene.unwrap_or_default(),
    };
    own.finish(run, &given)?;
    o.default_paths = !given("--out");
    if !given("--out") {
        o.out = PathBuf::from(format!(
            "out/{}{}.png",
            chapter.name,
            name_suffix(&o, chapter, own)
        ));
    }
    if !given("--diagram") {
        o.diagram = beside(&o.out, "diagram");
    }
    if o.out == o.diagram {
        return Err(format!("--out and --diagram are both {}", o.out.display()));
    }
    Ok(Command::Run(o))
}

#[cfg(test)]
mod tests;
