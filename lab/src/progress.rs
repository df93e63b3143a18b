//! `cargo lab` and `cargo lab watch`: each chapter's progress, and the first failure of the
//! first chapter not done.

use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, SystemTime};

use crate::blanks::{self, BLANKS, Blank};
use crate::{Lab, State};

impl Lab {
    /// Prints every chapter's progress, runs the tests of the first chapter not done and
    /// prints its first failure; returns the files to watch.
    pub(crate) fn status(&self) -> Result<Vec<PathBuf>, String> {
        if !self.state_dir().join("reference").is_dir() {
            println!(
                "The lab is not under way: every function is the reference. `cargo lab start` \
                 blanks the course's functions of chapters 1-{} for you to write (docs/lab.md).",
                BLANKS.last().map_or(1, |b| b.chapter)
            );
            return Ok(self.watched());
        }
        let mut next: Option<(u32, &str)> = None;
        println!("The lab, chapter by chapter:");
        for (chapter, test) in blanks::chapters() {
            let mine: Vec<&Blank> = BLANKS.iter().filter(|b| b.chapter == chapter).collect();
            let states: Vec<State> = mine
                .iter()
                .map(|b| self.state(b))
                .collect::<Result<_, _>>()?;
            let blank = states.iter().filter(|s| **s == State::Blank).count();
            let words = if blank == mine.len() {
                "not started".to_string()
            } else if blank > 0 {
                format!(
                    "in progress: {} of {} functions written",
                    mine.len() - blank,
                    mine.len()
                )
            } else if self.passed(chapter) {
                "done".to_string()
            } else if next.is_none() {
                // Written: done once its tests pass, which the first such chapter finds out.
                next = Some((chapter, test));
                "written: its tests run below".to_string()
            } else {
                "written".to_string()
            };
            if blank > 0 && next.is_none() {
                next = Some((chapter, test));
            }
            println!("  {chapter:>2}  {test:<20} {words}");
        }
        let Some((chapter, test)) = next else {
            println!("\nEvery function is written. `cargo lab reset` puts the reference back.");
            return Ok(self.watched());
        };
        self.run_chapter(chapter, test)?;
        Ok(self.watched())
    }

    /// Runs chapter `chapter`'s tests and says what to do next; moves on to the next
    /// chapter while they pass.
    fn run_chapter(&self, chapter: u32, test: &str) -> Result<(), String> {
        let start = SystemTime::now();
        let out = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .current_dir(&self.root)
            .args(["test", "--quiet", "--test", test])
            .env("WHITTED_LAB", "1")
            .output()
            .map_err(|e| format!("cargo test: {e}"))?;
        let seconds = start.elapsed().map_or(0.0, |d| d.as_secs_f64());
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        let next_fn = BLANKS
            .iter()
            .find(|b| b.chapter == chapter && self.state(b) == Ok(State::Blank));
        if out.status.success() {
            self.record_pass(chapter);
            println!(
                "\nChapter {chapter}: `cargo test --test {test}` passes ({seconds:.1} s). Chapter {chapter} is done."
            );
            let later =
                (blanks::chapters().into_iter()).find(|(c, _)| *c > chapter && !self.passed(*c));
            if let Some((c, t)) = later {
                return self.run_chapter(c, t);
            }
            return Ok(());
        }
        println!(
            "\nNext: chapter {chapter}. `cargo test --test {test}` ({seconds:.1} s) fails first with:"
        );
        println!("{}", indent(&first_failure(&text), "  | "));
        match next_fn {
            Some(b) => println!(
                "\nWrite next: `{}` in {} — {}.\nRead {}, \"{}\".  Stuck? `cargo lab hint {}`",
                b.name,
                b.file,
                b.what,
                b.page(),
                b.section,
                b.name
            ),
            None => {
                // Every function of the chapter is written: which one is wrong is the
                // failure's to say, not the lab's to guess.
                let mine: Vec<String> = (BLANKS.iter())
                    .filter(|b| b.chapter == chapter)
                    .map(|b| format!("`{}` ({})", b.name, b.file))
                    .collect();
                let page = BLANKS
                    .iter()
                    .find(|b| b.chapter == chapter)
                    .map(Blank::page);
                println!(
                    "\nYour functions of chapter {chapter}: {}. The failure above says which idea broke; \
                     the chapter's page is {}. `cargo lab hint NAME` for a function, \
                     `cargo lab restore NAME` to put the reference back in one.",
                    mine.join(", "),
                    page.unwrap_or_default()
                );
            }
        }
        Ok(())
    }

    /// A fingerprint of the functions of chapters 1 to `chapter` as they are now: a chapter
    /// whose tests passed stays done while it does not change.
    fn fingerprint(&self, chapter: u32) -> Option<u64> {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for b in BLANKS.iter().filter(|b| b.chapter <= chapter) {
            self.body(b).ok()?.hash(&mut h);
        }
        Some(h.finish())
    }

    fn done_file(&self, chapter: u32) -> PathBuf {
        self.state_dir().join("done").join(chapter.to_string())
    }

    /// Whether chapter `chapter`'s tests passed with its functions (and the earlier
    /// chapters') as they are now.
    fn passed(&self, chapter: u32) -> bool {
        let Some(now) = self.fingerprint(chapter) else {
            return false;
        };
        std::fs::read_to_string(self.done_file(chapter)).is_ok_and(|f| f.trim() == now.to_string())
    }

    fn record_pass(&self, chapter: u32) {
        if let Some(now) = self.fingerprint(chapter) {
            let path = self.done_file(chapter);
            if let Some(dir) = path.parent() {
                let _ = std::fs::create_dir_all(dir);
            }
            let _ = std::fs::write(path, now.to_string());
        }
    }

    /// The files whose saving `watch` waits for: every file that holds a blank.
    fn watched(&self) -> Vec<PathBuf> {
        let mut files: Vec<PathBuf> = BLANKS.iter().map(|b| self.root.join(b.file)).collect();
        files.sort();
        files.dedup();
        files
    }

    pub(crate) fn watch(&self) -> Result<(), String> {
        loop {
            let files = self.status()?;
            let seen = stamps(&files);
            println!("\n(watching src/ for your next save; Ctrl-C to stop)");
            while stamps(&files) == seen {
                std::thread::sleep(Duration::from_millis(400));
            }
            println!("\n──────────────────────────────────────────────\n");
        }
    }
}

fn stamps(files: &[PathBuf]) -> Vec<Option<SystemTime>> {
    files
        .iter()
        .map(|f| std::fs::metadata(f).and_then(|m| m.modified()).ok())
        .collect()
}

/// The first failure in a `cargo test` output: the first failing test's name and panic
/// message, or, when the build failed, its first error.
fn first_failure(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    if let Some(at) = lines.iter().position(|l| l.contains("panicked at")) {
        let header = lines[..at].iter().rposition(|l| l.starts_with("---- "));
        let from = header.unwrap_or(at);
        return lines[from..]
            .iter()
            .enumerate()
            .take_while(|(k, l)| {
                *k == 0
                    || !(l.starts_with("stack backtrace")
                        || l.starts_with("note: ")
                        || l.starts_with("---- "))
            })
            .map(|(_, l)| *l)
            .take(14)
            .collect::<Vec<_>>()
            .join("\n");
    }
    if let Some(at) = lines
        .iter()
        .position(|l| l.starts_with("error[") || l.starts_with("error: could not compile"))
    {
        return lines[at..]
            .iter()
            .take(14)
            .copied()
            .collect::<Vec<_>>()
            .join("\n");
    }
    let tail = lines.len().saturating_sub(8);
    lines[tail..].join("\n")
}

fn indent(text: &str, prefix: &str) -> String {
    text.lines()
        .map(|l| format!("{prefix}{l}"))
        .collect::<Vec<_>>()
        .join("\n")
}
