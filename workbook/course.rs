//! The course: its chapters in order, each with its binary's name, its idea, and the
//! options it brings. This is the one list of chapters: the command line's "arrives in"
//! messages and which shared options a chapter accepts come from it, `tests/cli.rs` takes
//! its list of binaries from it, and a test holds `Cargo.toml`'s `[[bin]]` entries to it.
//!
//! A new chapter adds its entry here, with the options it brings (its own and any shared
//! one that arrives with it); its program, its test file and its page are the rest.

/// One chapter of the course.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CourseChapter {
    /// 1 for the first chapter.
    pub number: u32,
    /// The binary's name, `chNN_name`.
    pub name: &'static str,
    /// The idea that brings its options, as the "arrives in" messages name it.
    pub idea: &'static str,
    /// The options that arrive with it: those the shell shares with later chapters
    /// ([`crate::cli::LATER`]) and the chapter's own.
    pub brings: &'static [&'static str],
}

/// Every chapter, in order: chapter `n` is `CHAPTERS[n - 1]`.
pub const CHAPTERS: [CourseChapter; 12] = [
    chapter(1, "ch01_rays", "the camera", &[]),
    chapter(2, "ch02_intersection", "intersection", &[]),
    chapter(3, "ch03_shading", "shading", &[]),
    chapter(4, "ch04_shadows", "spawned rays", &["--offset"]),
    chapter(5, "ch05_reflection", "recursion", &["--max-depth"]),
    chapter(6, "ch06_refraction", "refraction", &["--fresnel"]),
    chapter(
        7,
        "ch07_termination",
        "the stopping rules",
        &["--min-weight", "--material-stop"],
    ),
    chapter(
        8,
        "ch08_acceleration",
        "a spatial data structure",
        &["--bvh", "--count", "--mesh"],
    ),
    chapter(
        9,
        "ch09_dispersion",
        "dispersion",
        &["--dispersion", "--wavelengths", "--material"],
    ),
    chapter(
        10,
        "ch10_sampling",
        "sampling",
        &[
            "--sampler",
            "--seed",
            "--light-samples",
            "--aperture",
            "--focus-distance",
            "--filter",
            "--adaptive",
            "--max-level",
        ],
    ),
    chapter(11, "ch11_card", "the business card", &["--faithful"]),
    chapter(12, "ch12_whitted1980", "Whitted's 1980 model", &["--model"]),
];

const fn chapter(
    number: u32,
    name: &'static str,
    idea: &'static str,
    brings: &'static [&'static str],
) -> CourseChapter {
    CourseChapter {
        number,
        name,
        idea,
        brings,
    }
}

/// The chapter that brings option `flag`, if any chapter does.
pub fn bringing(flag: &str) -> Option<&'static CourseChapter> {
    CHAPTERS.iter().find(|c| c.brings.contains(&flag))
}
