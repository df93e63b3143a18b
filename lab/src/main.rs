//! `cargo lab`: write the ray tracer yourself, chapter by chapter (docs/lab.md).
//!
//!     cargo lab start [N]      blank every course function of chapters N–12 (N = 1)
//!     cargo lab                each chapter's progress; the next chapter's first failure
//!     cargo lab watch          the same, again on every save
//!     cargo lab hint [FN]      a hint for FN (the next function to write)
//!     cargo lab solution FN    the reference body of FN
//!     cargo lab restore FN|N   the reference back in FN, or in all of chapter N
//!     cargo lab reset          the reference everywhere; the lab is over
//!
//! What a student wrote is never lost: before the lab replaces a body that differs from
//! the reference, it saves it under `.lab/saved/`. The reference bodies are kept under
//! `.lab/reference/` from the first `start` on.

mod blanks;
mod progress;
mod source;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use blanks::{BLANKS, Blank};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let lab = Lab::new();
    let done = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] => lab.status().map(|_| ()),
        ["start"] => lab.start(1),
        ["start", n] => chapter_number(n).and_then(|n| lab.start(n)),
        ["watch"] => lab.watch(),
        ["hint"] => lab.hint(None),
        ["hint", name] => lab.hint(Some(name)),
        ["solution", name] => lab.solution(name),
        ["restore", what] => lab.restore(what),
        ["reset"] => lab.reset(),
        ["help" | "-h" | "--help"] => {
            println!("{}", USAGE);
            Ok(())
        }
        _ => Err(format!(
            "unknown command: cargo lab {}\n{USAGE}",
            args.join(" ")
        )),
    };
    match done {
        Ok(()) => ExitCode::SUCCESS,
        Err(reason) => {
            eprintln!("cargo lab: {reason}");
            ExitCode::from(2)
        }
    }
}

const USAGE: &str = "Usage:
  cargo lab start [N]      blank every course function of chapters N-12 (N = 1)
  cargo lab                each chapter's progress, and the next chapter's first failure
  cargo lab watch          the same, again on every save (Ctrl-C to stop)
  cargo lab hint [FN]      a hint for FN (the next function to write)
  cargo lab solution FN    the reference body of FN
  cargo lab restore FN|N   the reference back in FN, or in all of chapter N
  cargo lab reset          the reference everywhere: the lab is over
See docs/lab.md.";

fn chapter_number(n: &str) -> Result<u32, String> {
    let last = BLANKS.last().map_or(1, |b| b.chapter);
    match n.parse::<u32>() {
        Ok(n) if (1..=last).contains(&n) => Ok(n),
        _ => Err(format!(
            "a chapter is a number from 1 to {last}, got \"{n}\""
        )),
    }
}

/// The crate root, and the line the lab adds to it while it is under way.
const LIB: &str = "src/lib.rs";
const QUIET: &str = "#![allow(unused_imports, unused_mut, dead_code)] // the lab is under way: a blank leaves these unused";

/// The workbook the lab works on, and its state folder.
struct Lab {
    root: PathBuf,
}

/// Where each function stands.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum State {
    Blank,
    /// Written by the student: differs from the reference.
    Written,
    /// The reference.
    Reference,
}

impl Lab {
    fn new() -> Lab {
        // lab/ is a member of the workbook's workspace: the workbook is its parent.
        let root = Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Lab { root }
    }

    fn state_dir(&self) -> PathBuf {
        self.root.join(".lab")
    }

    /// The reference body of `b`, as kept at the first `start`.
    fn kept_reference(&self, b: &Blank) -> Option<String> {
        std::fs::read_to_string(self.state_dir().join("reference").join(id(b))).ok()
    }

    fn read(&self, file: &str) -> Result<String, String> {
        std::fs::read_to_string(self.root.join(file)).map_err(|e| format!("{file}: {e}"))
    }

    fn write(&self, file: &str, text: &str) -> Result<(), String> {
        std::fs::write(self.root.join(file), text).map_err(|e| format!("{file}: {e}"))
    }

    /// `b`'s body as it is now.
    fn body(&self, b: &Blank) -> Result<String, String> {
        let text = self.read(b.file)?;
        let body = source::find(&text, b.name).map_err(|e| format!("{}: {e}", b.file))?;
        Ok(text[body.start..body.end].to_string())
    }

    /// The reference body of `b`: kept since the first `start`, or (before it) the body the
    /// repository has at HEAD, or else the body as it is now.
    fn reference(&self, b: &Blank) -> Result<String, String> {
        if let Some(kept) = self.kept_reference(b) {
            return Ok(kept);
        }
        if let Some(text) = self.at_head(b.file) {
            if let Ok(body) = source::find(&text, b.name) {
                return Ok(text[body.start..body.end].to_string());
            }
        }
        self.body(b)
    }

    /// `file` as the repository's HEAD has it, when git can say and the workbook is the
    /// repository's top (a copy inside another repository is not).
    fn at_head(&self, file: &str) -> Option<String> {
        let top = Command::new("git")
            .arg("-C")
            .arg(&self.root)
            .args(["rev-parse", "--show-toplevel"])
            .output()
            .ok()?;
        let top = PathBuf::from(String::from_utf8_lossy(&top.stdout).trim());
        let same = |a: &Path, b: &Path| a.canonicalize().ok() == b.canonicalize().ok();
        if !same(&top, &self.root) {
            return None;
        }
        let out = Command::new("git")
            .arg("-C")
            .arg(&self.root)
            .args(["show", &format!("HEAD:{file}")])
            .output()
            .ok()?;
        out.status
            .success()
            .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
    }

    fn state(&self, b: &Blank) -> Result<State, String> {
        let body = self.body(b)?;
        Ok(if source::is_blank(&body) {
            State::Blank
        } else if body == self.reference(b)? {
            State::Reference
        } else {
            State::Written
        })
    }

    /// Puts `new` in place of `b`'s body, first saving what is there when the student wrote
    /// it (it is neither a blank nor the reference).
    fn replace(&self, b: &Blank, new: impl FnOnce(&source::Body) -> String) -> Result<(), String> {
        let text = self.read(b.file)?;
        let body = source::find(&text, b.name).map_err(|e| format!("{}: {e}", b.file))?;
        let now = &text[body.start..body.end];
        if !source::is_blank(now) && now != self.reference(b)? {
            let saved = self.save_students(b, now)?;
            println!("  saved your {} to {}", b.name, saved.display());
        }
        let new = new(&body);
        let text = format!("{}{new}{}", &text[..body.start], &text[body.end..]);
        self.write(b.file, &text)
    }

    /// Keeps a student's body of `b` under `.lab/saved/`, numbered so that none replaces
    /// another; returns where.
    fn save_students(&self, b: &Blank, body: &str) -> Result<PathBuf, String> {
        let dir = self.state_dir().join("saved");
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = (1..)
            .map(|k| dir.join(format!("{}.{k}", id(b))))
            .find(|p| !p.exists())
            .expect("a free name");
        std::fs::write(&path, body).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    }

    fn start(&self, from: u32) -> Result<(), String> {
        // Keep every reference first, so that none is lost whatever happens next.
        let dir = self.state_dir().join("reference");
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for b in BLANKS {
            let path = dir.join(id(b));
            if !path.exists() {
                let reference = self.reference(b)?;
                if source::is_blank(&reference) {
                    return Err(format!(
                        "{}'s reference is a blank (in {} at HEAD too): run `git checkout {}` to get the reference back, then start again",
                        b.name, b.file, b.file
                    ));
                }
                std::fs::write(&path, reference).map_err(|e| format!("{}: {e}", path.display()))?;
            }
        }
        self.quiet_unused(true)?;
        let mut blanked = 0;
        for b in BLANKS.iter().filter(|b| b.chapter >= from) {
            if self.state(b)? != State::Blank {
                self.replace(b, |body| source::blank_body(b, body))?;
                blanked += 1;
            }
        }
        println!(
            "The lab is under way: {blanked} functions of chapters {from}–{} are blank.",
            BLANKS.last().map_or(from, |b| b.chapter)
        );
        println!("Run `cargo lab` to see what to write first (docs/lab.md says how it goes).");
        Ok(())
    }

    /// Adds (or, when the lab is over, removes) the line at the top of `src/lib.rs` that
    /// keeps the compiler quiet about imports and helpers a blank leaves unused until the
    /// student writes the function.
    fn quiet_unused(&self, on: bool) -> Result<(), String> {
        let text = self.read(LIB)?;
        let has = text.contains(QUIET);
        let text = match (on, has) {
            (true, false) => match text.find("\n#![") {
                Some(at) => format!("{}\n{QUIET}{}", &text[..at], &text[at..]),
                None => format!("{QUIET}\n{text}"),
            },
            (false, true) => text.replacen(&format!("{QUIET}\n"), "", 1),
            _ => return Ok(()),
        };
        self.write(LIB, &text)
    }

    fn restore(&self, what: &str) -> Result<(), String> {
        let chosen: Vec<&Blank> = match what.parse::<u32>() {
            Ok(n) => {
                let n = chapter_number(&n.to_string())?;
                BLANKS.iter().filter(|b| b.chapter == n).collect()
            }
            Err(_) => vec![named(what)?],
        };
        for b in chosen {
            let reference = self.reference(b)?;
            self.replace(b, |_| reference)?;
            println!("  {} ({}): the reference is back", b.name, b.file);
        }
        Ok(())
    }

    fn reset(&self) -> Result<(), String> {
        for b in BLANKS {
            if self.state(b)? != State::Reference {
                let reference = self.reference(b)?;
                self.replace(b, |_| reference)?;
            }
        }
        self.quiet_unused(false)?;
        // The references kept are the repository's: without them the lab is not under way.
        let _ = std::fs::remove_dir_all(self.state_dir().join("reference"));
        println!("Every function is the reference again; what you wrote is in .lab/saved/.");
        Ok(())
    }

    fn solution(&self, name: &str) -> Result<(), String> {
        let b = named(name)?;
        println!(
            "// {} in {} (chapter {}), the reference:\n{}",
            b.name,
            b.file,
            b.chapter,
            self.reference(b)?
        );
        Ok(())
    }

    fn hint(&self, name: Option<&str>) -> Result<(), String> {
        let b = match name {
            Some(name) => named(name)?,
            None => match self.next_blank()? {
                Some(b) => b,
                None => return Err("nothing is blank: no hint to give".into()),
            },
        };
        println!(
            "{} ({}, chapter {}): {}.\n\nHint: {}\n\nRead {}, \"{}\".",
            b.name,
            b.file,
            b.chapter,
            b.what,
            b.hint,
            b.page(),
            b.section
        );
        Ok(())
    }

    /// The first function still blank.
    fn next_blank(&self) -> Result<Option<&'static Blank>, String> {
        for b in BLANKS {
            if self.state(b)? == State::Blank {
                return Ok(Some(b));
            }
        }
        Ok(None)
    }
}

/// The blank of function `name` (`Formula::index` may be asked for as `index`, when no
/// other blank has that name).
fn named(name: &str) -> Result<&'static Blank, String> {
    let last = |b: &Blank| b.name.rsplit("::").next() == Some(name);
    let found: Vec<&Blank> = BLANKS.iter().filter(|b| b.name == name).collect();
    let found = match found.as_slice() {
        [] => BLANKS.iter().filter(|b| last(b)).collect(),
        _ => found,
    };
    match found.as_slice() {
        [one] => Ok(one),
        _ => {
            let names: Vec<&str> = BLANKS.iter().map(|b| b.name).collect();
            Err(format!(
                "no one lab function is named {name}; they are: {}",
                names.join(", ")
            ))
        }
    }
}

/// Where a blank's reference is kept: `src-shading.rs-direct_illumination`.
fn id(b: &Blank) -> String {
    format!("{}-{}", b.file.replace('/', "-"), b.name.replace("::", "."))
}
