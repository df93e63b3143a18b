//! The docs quote the real code. A fenced block preceded by
//! `<!-- quote: src/file.rs:name -->` must equal the lines between `// ANCHOR: name` and
//! `// ANCHOR_END: name` in that file, so that a page can never drift from the code it
//! explains (the Rust Book keeps its listings honest the same way). Every image a page
//! shows must exist.

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The lines of `file` between the anchor markers `name`, without the markers, with the
/// common indentation removed.
fn anchored(file: &str, name: &str) -> Option<String> {
    let text = std::fs::read_to_string(Path::new(ROOT).join(file)).ok()?;
    let start = format!("// ANCHOR: {name}");
    let end = format!("// ANCHOR_END: {name}");
    let lines: Vec<&str> = text
        .lines()
        .skip_while(|l| l.trim() != start)
        .skip(1)
        .take_while(|l| l.trim() != end)
        .collect();
    if lines.is_empty() {
        return None;
    }
    let indent = lines
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.len() - l.trim_start().len())
        .min()
        .unwrap_or(0);
    Some(
        lines
            .iter()
            .map(|l| l.get(indent..).unwrap_or("").trim_end())
            .collect::<Vec<_>>()
            .join("\n"),
    )
}

/// Whether `cargo lab start` has put the lab's line in `src/lib.rs` (docs/lab.md).
fn lab_under_way() -> bool {
    std::fs::read_to_string(Path::new(ROOT).join("src/lib.rs"))
        .is_ok_and(|lib| lib.contains("the lab is under way"))
}

fn pages() -> Vec<(String, String)> {
    let mut pages: Vec<(String, String)> = std::fs::read_dir(Path::new(ROOT).join("docs"))
        .expect("docs/ exists")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "md"))
        .map(|e| {
            (
                format!("docs/{}", e.file_name().to_string_lossy()),
                std::fs::read_to_string(e.path()).unwrap(),
            )
        })
        .collect();
    pages.push((
        "README.md".into(),
        std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap(),
    ));
    pages
}

#[test]
fn quoted_code_matches_the_source() {
    let mut quotes = 0;
    for (page, text) in pages() {
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let Some(spec) = line
                .trim()
                .strip_prefix("<!-- quote: ")
                .and_then(|s| s.strip_suffix(" -->"))
            else {
                continue;
            };
            let (file, name) = spec
                .rsplit_once(':')
                .unwrap_or_else(|| panic!("{page}:{}: bad quote marker {line}", i + 1));
            let code = anchored(file, name)
                .unwrap_or_else(|| panic!("{page}:{}: {file} has no anchor `{name}`", i + 1));
            assert!(
                lines.get(i + 1).is_some_and(|l| l.starts_with("```")),
                "{page}:{}: a code block must follow the quote marker",
                i + 1
            );
            // The reader is told where the listing comes from, on the line above it.
            let label = format!("*`{file}`, `{name}`:*");
            assert!(
                i > 0 && lines[i - 1] == label,
                "{page}:{}: the line above a quoted listing names its source: {label}",
                i + 1
            );
            // A quote is library code out of its file (no `use` lines): mdBook must not try
            // to compile or run it.
            assert_eq!(
                lines[i + 1],
                "```rust,ignore",
                "{page}:{}: a quoted listing is fenced ```rust,ignore, so that `mdbook test` \
                 does not try to compile it on its own",
                i + 1
            );
            let quoted: Vec<&str> = lines[i + 2..]
                .iter()
                .take_while(|l| !l.starts_with("```"))
                .copied()
                .collect();
            // Your own scene is yours to change: the page quotes the one it started as.
            if spec == "examples/your_scene.rs:my_scene" && quoted.join("\n") != code {
                assert!(
                    std::env::var_os("CI").is_none(),
                    "{page}: in the repository, examples/your_scene.rs's my_scene must be the \
                     one the page quotes"
                );
                eprintln!("{page}: my_scene is yours now; the page quotes the one it started as");
                quotes += 1;
                continue;
            }
            // During the lab (docs/lab.md) the course's functions are the student's own:
            // the pages quote the reference, which `cargo lab solution` prints.
            if lab_under_way() && quoted.join("\n") != code {
                eprintln!(
                    "{page}: the lab is under way, and {file}:{name} is yours; the page quotes \
                     the reference (`cargo lab solution`)"
                );
                quotes += 1;
                continue;
            }
            assert_eq!(
                quoted.join("\n"),
                code,
                "{page}:{} quotes {file}:{name}, but the code has changed since. If you are changing \
                 that code for an exercise, this is expected and nothing else is wrong: run \
                 `cargo test --no-fail-fast` to see every other test. Otherwise copy the code \
                 between `// ANCHOR: {name}` and `// ANCHOR_END: {name}` into the page (and check \
                 the text around it still holds).",
                i + 1
            );
            quotes += 1;
        }
    }
    assert!(
        quotes >= 6,
        "expected the chapter pages to quote the code; found {quotes} quotes"
    );
}

#[test]
fn every_image_a_page_shows_exists() {
    for (page, text) in pages() {
        let dir = Path::new(ROOT).join(&page).parent().unwrap().to_path_buf();
        for part in text.split("](").skip(1) {
            let target = part.split(')').next().unwrap_or("");
            if target.ends_with(".png") && !target.starts_with("http") {
                assert!(
                    dir.join(target).is_file(),
                    "{page} shows {target}, which does not exist"
                );
            }
        }
    }
}

/// mdBook reads `book.toml`'s `additional-css` paths from the book's root (where
/// `book.toml` is), not from `src = "docs"`; a path written from `docs/` fails `mdbook build`
/// with "failed to open … for hashing". Every such file must exist from the root.
#[test]
fn the_books_extra_files_exist_where_mdbook_looks() {
    let book = std::fs::read_to_string(Path::new(ROOT).join("book.toml")).unwrap();
    let mut checked = 0;
    for line in book
        .lines()
        .filter(|l| l.trim_start().starts_with("additional-"))
    {
        for path in line.split('"').skip(1).step_by(2) {
            assert!(
                Path::new(ROOT).join(path).is_file(),
                "book.toml names {path}, which is not a file from the book's root"
            );
            checked += 1;
        }
    }
    assert!(
        checked > 0,
        "book.toml names no additional-css: this test checks nothing"
    );
}

/// Every figure on a page (an image on a line of its own, not a table's thumbnail) opens
/// full size on click and carries a visible caption: the line
/// `[![ALT](images/F.png)](images/F.png)\` followed by `*ALT*`.
#[test]
fn every_figure_opens_full_size_and_has_a_caption() {
    let mut figures = 0;
    for (page, text) in pages() {
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if !line.contains("![") || line.starts_with('|') || line.starts_with("<!--") {
                continue;
            }
            let (alt, rest) = line
                .strip_prefix("[![")
                .and_then(|l| l.split_once("]("))
                .unwrap_or_else(|| panic!("{page}:{}: a figure not wrapped in a link", i + 1));
            let target = rest.split(')').next().unwrap();
            assert_eq!(
                *line,
                format!("[![{alt}]({target})]({target})\\"),
                "{page}:{}: a figure links to itself, with a line break after it",
                i + 1
            );
            assert_eq!(
                lines.get(i + 1).copied(),
                Some(format!("*{alt}*").as_str()),
                "{page}:{}: a figure's caption (its alt text, in italics) follows it",
                i + 1
            );
            figures += 1;
        }
    }
    assert!(
        figures >= 30,
        "only {figures} figures found: the test reads the wrong files"
    );
}
