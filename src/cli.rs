//! The command line every chapter binary shares.
//!
//! One parser for all chapters, so that every chapter behaves the same. A chapter declares
//! which of the later options it uses ([`Uses`]); an option it does not use is an error
//! that says where that option arrives, never silently ignored. Every error is one line;
//! the binary prints it with a `--help` hint and exits with status 2 before writing anything.

use std::ffi::OsString;
use std::path::PathBuf;

use crate::refraction::Fresnel;
use crate::shadows::{FIXED_T_MIN, OffsetPolicy};

/// The largest image side accepted: 16384 pixels.
pub const MAX_SIDE: u32 = 16_384;
/// The most pixels accepted in one image: 64 Mi (about 8192 × 8192; 1.5 GiB of linear colour).
pub const MAX_PIXELS: u64 = 64 << 20;
/// The most rays per pixel accepted.
pub const MAX_SPP: u32 = 4096;
/// The most worker threads accepted.
pub const MAX_THREADS: usize = 256;
/// The deepest recursion accepted for `--max-depth`.
pub const MAX_DEPTH: u32 = 1000;

/// Which of the options that arrive in later chapters a chapter accepts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Uses {
    /// `--offset`, from chapter 4 on.
    pub offset: bool,
    /// `--fresnel`, from chapter 6 on.
    pub fresnel: bool,
    /// `--max-depth`, from chapter 5 on.
    pub max_depth: bool,
    /// `--min-weight` and `--material-stop`, from chapter 7 on.
    pub min_weight: bool,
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
    /// `--offset`: where spawned rays start; `None` when not given (the default policy).
    pub offset: Option<OffsetPolicy>,
    pub max_depth: Option<u32>,
    pub min_weight: Option<f32>,
    /// `--fresnel exact|schlick`; `None` when not given.
    pub fresnel: Option<Fresnel>,
    /// `--material-stop on|off`; `None` when not given.
    pub material_stop: Option<bool>,
    /// `--scene NAME`, for a chapter with more than one scene; `None` for its default.
    pub scene: Option<String>,
    /// 0 = one per core.
    pub threads: usize,
    pub json: bool,
    pub quiet: bool,
}

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Run(Options),
    Help,
}

/// The help text of a chapter.
pub fn help(chapter: &str, title: &str, uses: Uses, scenes: &[&str]) -> String {
    let mut s = format!(
        "{chapter} — {title}\n\n\
         Usage: cargo run --bin {chapter} -- [OPTIONS]\n\n\
         Options:\n  \
         --width N          image width in pixels (default 640, 1..={MAX_SIDE})\n  \
         --height N         image height in pixels (default 480, 1..={MAX_SIDE})\n  \
         --spp N            rays per pixel (default 1, 1..={MAX_SPP})\n  \
         --out PATH         image, PNG (default out/{chapter}.png)\n  \
         --diagram PATH     ray diagram, PNG (default out/{chapter}-diagram.png)\n  \
         --explain X,Y      print the ray tree of pixel (X,Y) and draw it in the diagram\n"
    );
    if uses.offset {
        s.push_str(
            "  --offset POLICY    where shadow rays start: bound (error bound, default), fixed (t_min 1e-4), none\n",
        );
    }
    if uses.max_depth {
        s.push_str("  --max-depth N      deepest recursion (reflections and refractions)\n");
    }
    if uses.fresnel {
        s.push_str("  --fresnel F        how glass splits reflection and refraction: exact (default), schlick\n");
    }
    if scenes.len() > 1 {
        s.push_str(&format!(
            "  --scene NAME       {} (default {})\n",
            scenes.join(", "),
            scenes[0]
        ));
    }
    if uses.min_weight {
        s.push_str(
            "  --min-weight W     stop a branch when its weight falls below W (0 = never)\n",
        );
        s.push_str("  --material-stop S  on (default): no ray a material gives no weight; off, to compare\n");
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

fn number<T: std::str::FromStr>(name: &str, value: &str, what: &str) -> Result<T, String> {
    value
        .trim()
        .parse::<T>()
        .map_err(|_| format!("{name} expects {what}, got \"{value}\""))
}

fn in_range(name: &str, value: &str, lo: u64, hi: u64) -> Result<u64, String> {
    let what = format!("a whole number from {lo} to {hi}");
    let n: i128 = number(name, value, &what)?;
    if n < i128::from(lo) || n > i128::from(hi) {
        return Err(format!("{name} expects {what}, got {n}"));
    }
    Ok(n as u64)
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

/// Parses the arguments after the program name.
pub fn parse<I>(chapter: &str, uses: Uses, scenes: &[&str], args: I) -> Result<Command, String>
where
    I: IntoIterator<Item = OsString>,
{
    let mut seen: Vec<String> = Vec::new();
    let mut width = 640;
    let mut height = 480;
    let mut spp = 1;
    let mut out = None;
    let mut diagram = None;
    let mut explain_text = None;
    let mut offset = None;
    let mut fresnel = None;
    let mut material_stop = None;
    let mut scene = None;
    let mut max_depth = None;
    let mut min_weight = None;
    let mut threads = 0;
    let mut json = false;
    let mut quiet = false;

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
        let (name, inline) = match arg.split_once('=') {
            Some((n, v)) => (n.to_string(), Some(v.to_string())),
            None => (arg.clone(), None),
        };
        let takes_value = match name.as_str() {
            "--width" | "--height" | "--spp" | "--out" | "--diagram" | "--explain"
            | "--threads" => true,
            "--offset" if uses.offset => true,
            "--fresnel" if uses.fresnel => true,
            "--scene" if scenes.len() > 1 => true,
            "--fresnel" => {
                return Err(format!(
                    "{name} is not used by {chapter}: refraction arrives in ch06_refraction"
                ));
            }
            "--scene" => return Err(format!("{chapter} has one scene only; {name} is not used")),
            "--max-depth" if uses.max_depth => true,
            "--offset" => {
                return Err(format!(
                    "{name} is not used by {chapter}: spawned rays arrive in ch04_shadows"
                ));
            }
            "--min-weight" | "--material-stop" if uses.min_weight => true,
            "--max-depth" => {
                return Err(format!(
                    "{name} is not used by {chapter}: recursion arrives in ch05_reflection"
                ));
            }
            "--min-weight" | "--material-stop" => {
                return Err(format!(
                    "{name} is not used by {chapter}: the stopping rules arrive in ch07_termination"
                ));
            }
            "--json" | "--quiet" => false,
            _ => return Err(format!("unknown option {name}")),
        };
        if seen.contains(&name) {
            return Err(format!("{name} is given twice"));
        }
        seen.push(name.clone());
        if !takes_value {
            if inline.is_some() {
                return Err(format!("{name} takes no value"));
            }
            match name.as_str() {
                "--json" => json = true,
                _ => quiet = true,
            }
            continue;
        }
        let value = match inline {
            Some(v) => v,
            None => args
                .next()
                .ok_or_else(|| format!("{name} needs a value"))?
                .into_string()
                .map_err(|a| format!("the value of {name}, {a:?}, is not valid UTF-8"))?,
        };
        match name.as_str() {
            "--width" => width = in_range(&name, &value, 1, u64::from(MAX_SIDE))? as u32,
            "--height" => height = in_range(&name, &value, 1, u64::from(MAX_SIDE))? as u32,
            "--spp" => spp = in_range(&name, &value, 1, u64::from(MAX_SPP))? as u32,
            "--out" => out = Some(png_path(&name, &value)?),
            "--diagram" => diagram = Some(png_path(&name, &value)?),
            "--explain" => explain_text = Some(value),
            "--threads" => threads = in_range(&name, &value, 0, MAX_THREADS as u64)? as usize,
            "--material-stop" => {
                material_stop = Some(match value.as_str() {
                    "on" => true,
                    "off" => false,
                    _ => {
                        return Err(format!(
                            "--material-stop expects on or off, got \"{value}\""
                        ));
                    }
                })
            }
            "--fresnel" => {
                fresnel = Some(match value.as_str() {
                    "exact" => Fresnel::Exact,
                    "schlick" => Fresnel::Schlick,
                    _ => {
                        return Err(format!(
                            "--fresnel expects exact or schlick, got \"{value}\""
                        ));
                    }
                })
            }
            "--scene" => {
                if !scenes.contains(&value.as_str()) {
                    return Err(format!(
                        "--scene expects one of {}, got \"{value}\"",
                        scenes.join(", ")
                    ));
                }
                scene = Some(value);
            }
            "--offset" => {
                offset = Some(match value.as_str() {
                    "bound" => OffsetPolicy::ErrorBound,
                    "fixed" => OffsetPolicy::FixedTMin(FIXED_T_MIN),
                    "none" => OffsetPolicy::None,
                    _ => {
                        return Err(format!(
                            "--offset expects bound, fixed or none, got \"{value}\""
                        ));
                    }
                })
            }
            "--max-depth" => {
                max_depth = Some(in_range(&name, &value, 0, u64::from(MAX_DEPTH))? as u32)
            }
            _ => {
                let w: f32 = number(&name, &value, "a number from 0 to 1")?;
                if !(0.0..=1.0).contains(&w) {
                    return Err(format!("{name} expects a number from 0 to 1, got {value}"));
                }
                min_weight = Some(w);
            }
        }
    }

    if u64::from(width) * u64::from(height) > MAX_PIXELS {
        return Err(format!(
            "{width}×{height} is {} pixels; at most {MAX_PIXELS} are accepted",
            u64::from(width) * u64::from(height)
        ));
    }
    let explain = match explain_text {
        None => None,
        Some(text) => {
            let bad = || {
                format!(
                    "--explain expects X,Y with 0 ≤ X < {width} and 0 ≤ Y < {height}, got \"{text}\""
                )
            };
            let (x, y) = text.split_once(',').ok_or_else(bad)?;
            let x: u32 = x.trim().parse().map_err(|_| bad())?;
            let y: u32 = y.trim().parse().map_err(|_| bad())?;
            if x >= width || y >= height {
                return Err(bad());
            }
            Some((x, y))
        }
    };
    let default_paths = out.is_none() && diagram.is_none();
    let out = out.unwrap_or_else(|| PathBuf::from(format!("out/{chapter}.png")));
    let diagram = diagram.unwrap_or_else(|| PathBuf::from(format!("out/{chapter}-diagram.png")));
    if out == diagram {
        return Err(format!("--out and --diagram are both {}", out.display()));
    }
    Ok(Command::Run(Options {
        width,
        height,
        spp,
        out,
        diagram,
        default_paths,
        explain,
        offset,
        max_depth,
        min_weight,
        fresnel,
        material_stop,
        scene,
        threads,
        json,
        quiet,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(args: &[&str]) -> Result<Command, String> {
        parse(
            "ch02_intersection",
            Uses::default(),
            &["three_spheres"],
            args.iter().map(OsString::from),
        )
    }

    #[test]
    fn defaults_are_the_documented_ones() {
        let Ok(Command::Run(o)) = run(&[]) else {
            panic!("no arguments must parse")
        };
        assert_eq!((o.width, o.height, o.spp, o.threads), (640, 480, 1, 0));
        assert_eq!(o.out, PathBuf::from("out/ch02_intersection.png"));
        assert_eq!(
            o.diagram,
            PathBuf::from("out/ch02_intersection-diagram.png")
        );
    }

    #[test]
    fn both_value_forms_parse() {
        let Ok(Command::Run(o)) = run(&["--width=320", "--height", "200", "--explain", "3,4"])
        else {
            panic!()
        };
        assert_eq!((o.width, o.height, o.explain), (320, 200, Some((3, 4))));
    }

    #[test]
    fn explain_is_checked_against_the_final_size_whatever_the_order() {
        assert!(run(&["--explain", "100,10", "--width", "100"]).is_err());
        assert!(run(&["--explain", "99,10", "--width", "100"]).is_ok());
    }

    #[test]
    fn every_error_is_one_line() {
        for args in [
            &["--width", "0"][..],
            &["--width", "-3"],
            &["--width", "abc"],
            &["--width", "99999999999999999999999"],
            &["--spp", "0"],
            &["--max-depth", "3"],
            &["--min-weight", "0.1"],
            &["--offset", "none"],
            &["--fresnel", "exact"],
            &["--scene", "other"],
            &["--bogus"],
            &["--json=1"],
            &["--out", "x.jpg"],
            &["--out", "a.png", "--diagram", "a.png"],
            &["--width", "16384", "--height", "16384"],
            &["--width"],
            &["--spp", "2", "--spp", "3"],
            &["stray"],
        ] {
            let e = run(args).expect_err(&format!("{args:?} must be rejected"));
            assert!(!e.contains('\n'), "{args:?}: {e}");
        }
    }
}
