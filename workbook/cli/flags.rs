//! Which option a flag is (a common one, a shared one, a chapter's own), and what the
//! common ones set.

use super::{
    ChapterCli, LATER, MAX_SIDE, MAX_SPP, MAX_THREADS, Opt, Options, choice, in_range, png_path,
};
use crate::course;
use crate::own::{Own, OwnFlag};

/// The options every chapter takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Common {
    Width,
    Height,
    Spp,
    Out,
    Diagram,
    Explain,
    Threads,
    Scene,
    Json,
    Quiet,
}

/// The common options' flags.
const COMMON: [(&str, Common); 10] = [
    ("--width", Common::Width),
    ("--height", Common::Height),
    ("--spp", Common::Spp),
    ("--out", Common::Out),
    ("--diagram", Common::Diagram),
    ("--explain", Common::Explain),
    ("--threads", Common::Threads),
    ("--scene", Common::Scene),
    ("--json", Common::Json),
    ("--quiet", Common::Quiet),
];

/// An option a chapter accepts: a common one, a shared one that has arrived, or one of the
/// chapter's own.
pub(super) enum Flag<O: 'static> {
    Common(Common),
    Shared(Opt),
    Own(&'static OwnFlag<O>),
}

impl<O> Flag<O> {
    pub(super) fn takes_value(&self) -> bool {
        match self {
            Flag::Common(c) => !matches!(c, Common::Json | Common::Quiet),
            Flag::Shared(_) => true,
            // A flag with no placeholder for a value (`--faithful`) takes none.
            Flag::Own(f) => !f.value.is_empty(),
        }
    }
}

/// The option `name` as the chapter accepts it; an error when it does not.
pub(super) fn flag_of<O: Own>(chapter: &ChapterCli, name: &str) -> Result<Flag<O>, String> {
    if let Some(&(_, c)) = COMMON.iter().find(|(f, _)| *f == name) {
        if c == Common::Scene && chapter.scenes.len() < 2 {
            return Err(format!(
                "{} has one scene only; {name} is not used",
                chapter.name
            ));
        }
        return Ok(Flag::Common(c));
    }
    if let Some(own) = O::flags().iter().find(|f| f.flag == name) {
        return Ok(Flag::Own(own));
    }
    if let Some(later) = LATER.iter().find(|l| l.flag == name) {
        if chapter.accepts(later) {
            return Ok(Flag::Shared(later.opt));
        }
    }
    let Some(there) = course::bringing(name) else {
        return Err(format!("unknown option {name}"));
    };
    let (arrives, idea) = (there.number, there.idea);
    // A later chapter that leaves it out (chapter 9 has no field of spheres to count,
    // chapter 11's card no glass).
    let left_out = match chapter.number > arrives {
        true => ", and this chapter leaves it out",
        false => "",
    };
    Err(format!(
        "{name} is not used by {}: {idea} arrives in {}{left_out}",
        chapter.name, there.name
    ))
}

/// Sets what the common option `c` (given as `name`, with `value`) asks for in `o`;
/// `explain` keeps `--explain`'s text until the image size is known.
pub(super) fn apply(
    o: &mut Options,
    explain: &mut Option<String>,
    chapter: &ChapterCli,
    (c, name): (Common, &str),
    value: String,
) -> Result<(), String> {
    let side = |v: &str| in_range(name, v, 1, u64::from(MAX_SIDE)).map(|n| n as u32);
    match c {
        Common::Width => o.width = side(&value)?,
        Common::Height => o.height = side(&value)?,
        Common::Spp => o.spp = in_range(name, &value, 1, u64::from(MAX_SPP))? as u32,
        Common::Out => o.out = png_path(name, &value)?,
        Common::Diagram => o.diagram = png_path(name, &value)?,
        Common::Explain => *explain = Some(value),
        Common::Threads => o.threads = in_range(name, &value, 0, MAX_THREADS as u64)? as usize,
        Common::Scene => {
            let scenes: Vec<(&str, &str)> = chapter.scenes.iter().map(|&n| (n, n)).collect();
            o.scene = Some(choice(name, &value, &scenes)?.to_string())
        }
        Common::Json => o.json = true,
        Common::Quiet => o.quiet = true,
    }
    Ok(())
}
