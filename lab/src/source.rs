//! Finding a function's body in a Rust file, and the body a blank puts there.
//!
//! The lab reads the workbook's own files, whose style it knows: a function is found by
//! `fn NAME` followed by `(` or `<`, its body is the first `{` after that at the signature's
//! top level, to the `}` that closes it. Braces inside strings, characters and comments do
//! not count.

use crate::blanks::Blank;

/// Where a function's body lies in a file's text (byte offsets of its `{` and one past its
/// `}`), the indentation of its `fn` line, and its parameters as expressions.
#[derive(Debug)]
pub struct Body {
    pub start: usize,
    pub end: usize,
    pub indent: String,
    pub params: Vec<String>,
}

/// The marker every blank's `todo!` starts with: how the lab and the tests tell a blank.
pub const MARKER: &str = "lab: chapter ";

/// The body of function `name` in `text`: exactly one `fn name` must stand there, or, for
/// `Type::name`, the first `fn name` after `impl Type`.
pub fn find(text: &str, name: &str) -> Result<Body, String> {
    let code = code_mask(text);
    let (after, name) = match name.split_once("::") {
        Some((ty, name)) => {
            let at = text
                .match_indices(&format!("impl {ty} "))
                .map(|(i, _)| i)
                .find(|&i| code[i])
                .ok_or(format!("no impl {ty}"))?;
            (at, name)
        }
        None => (0, name),
    };
    let needle = format!("fn {name}");
    let starts: Vec<usize> = text
        .match_indices(&needle)
        .map(|(i, _)| i)
        .filter(|&i| i >= after && code[i])
        .filter(|&i| i == 0 || !is_ident(text.as_bytes()[i - 1]))
        .filter(|&i| {
            let rest = text[i + needle.len()..].trim_start();
            rest.starts_with('(') || rest.starts_with('<')
        })
        .collect();
    let at = match starts.as_slice() {
        [at] => *at,
        [at, ..] if after > 0 => *at,
        _ => return Err(format!("{} functions named {name}, not one", starts.len())),
    };
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let indent: String = text[line_start..]
        .chars()
        .take_while(|c| *c == ' ')
        .collect();
    // The signature: from `fn` to the body's `{` at the top level of its brackets.
    let bytes = text.as_bytes();
    let (mut depth, mut i) = (0i32, at);
    while i < bytes.len() {
        if code[i] {
            match bytes[i] {
                b'(' | b'[' => depth += 1,
                b')' | b']' => depth -= 1,
                b'{' if depth == 0 => break,
                b';' if depth == 0 => return Err(format!("fn {name} has no body")),
                _ => {}
            }
        }
        i += 1;
    }
    let start = i;
    let end = matching(text, &code, start).ok_or(format!("fn {name}: its body never closes"))?;
    let params = text[at..start]
        .find('(')
        .and_then(|p| close_of(text, &code, at + p))
        .map(|(p, q)| parameters(&text[p + 1..q]))
        .unwrap_or_default();
    Ok(Body {
        start,
        end,
        indent,
        params,
    })
}

/// The blank that stands for `blank`'s body: a `todo!` that says what to write and where
/// to read, after a line that uses the parameters (so that they raise no warning).
pub fn blank_body(blank: &Blank, body: &Body) -> String {
    let inner = format!("{}    ", body.indent);
    let uses = match body.params.as_slice() {
        [] => String::new(),
        [one] => format!("{inner}let _ = {one};\n"),
        many => format!("{inner}let _ = ({});\n", many.join(", ")),
    };
    let message = format!(
        "{MARKER}{}, `{}`: write {} ({}, \\\"{}\\\"; `cargo lab hint {}`)",
        blank.chapter,
        blank.name,
        blank.what,
        blank.page(),
        blank.section.replace('"', "'"),
        blank.name
    );
    format!(
        "{{\n{inner}// The lab: write this function's body ({}, \"{}\").\n{uses}{inner}todo!(\"{message}\")\n{}}}",
        blank.page(),
        blank.section,
        body.indent
    )
}

/// Whether a body is a blank the lab put there.
pub fn is_blank(body_text: &str) -> bool {
    body_text.contains(&format!("todo!(\"{MARKER}"))
}

/// The parameters of a parameter list, as expressions (`self` left out, `mut` dropped).
fn parameters(list: &str) -> Vec<String> {
    split_top(list)
        .into_iter()
        .filter_map(|p| {
            let pattern = p.split_once(':').map_or(p.as_str(), |(a, _)| a).trim();
            let pattern = pattern.trim_start_matches("mut ").trim();
            let is_self = pattern.trim_start_matches('&').trim_start_matches("mut ") == "self";
            (!pattern.is_empty() && !is_self && pattern != "_").then(|| pattern.to_string())
        })
        .collect()
}

/// `list` split at its top-level commas (`(a, b): (T, U), c: V` is two parts). Colons
/// inside a part's type do not matter: only the first one splits pattern from type.
fn split_top(list: &str) -> Vec<String> {
    let (mut parts, mut cur, mut depth) = (Vec::new(), String::new(), 0i32);
    let mut previous = ' ';
    for c in list.chars() {
        match c {
            '(' | '[' | '<' | '{' => depth += 1,
            // The `>` of `->` (in `impl Fn(A) -> B`) closes nothing.
            '>' if previous == '-' => {}
            ')' | ']' | '>' | '}' => depth -= 1,
            _ => {}
        }
        previous = c;
        if c == ',' && depth == 0 {
            parts.push(std::mem::take(&mut cur));
        } else {
            cur.push(c);
        }
    }
    if !cur.trim().is_empty() {
        parts.push(cur);
    }
    parts
}

/// The `)` that closes the `(` at `open`, with `open`.
fn close_of(text: &str, code: &[bool], open: usize) -> Option<(usize, usize)> {
    closing(text, code, open, (b'(', b')')).map(|end| (open, end - 1))
}

/// One past the `}` that closes the `{` at `open`.
fn matching(text: &str, code: &[bool], open: usize) -> Option<usize> {
    closing(text, code, open, (b'{', b'}'))
}

/// One past the bracket `close` that closes the `open` bracket at `at`, counting only code.
fn closing(text: &str, code: &[bool], at: usize, (open, close): (u8, u8)) -> Option<usize> {
    let mut depth = 0;
    for (i, &b) in text.as_bytes().iter().enumerate().skip(at) {
        if !code[i] {
            continue;
        }
        if b == open {
            depth += 1;
        } else if b == close {
            depth -= 1;
            if depth == 0 {
                return Some(i + 1);
            }
        }
    }
    None
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// For each byte of `text`, whether it is code (not inside a comment, a string or a
/// character literal).
fn code_mask(text: &str) -> Vec<bool> {
    let b = text.as_bytes();
    let mut mask = vec![true; b.len()];
    let mut i = 0;
    let blank = |mask: &mut Vec<bool>, from: usize, to: usize| {
        for m in &mut mask[from..to.min(b.len())] {
            *m = false;
        }
    };
    while i < b.len() {
        let rest = &b[i..];
        if rest.starts_with(b"//") {
            let end = text[i..].find('\n').map_or(b.len(), |e| i + e);
            blank(&mut mask, i, end);
            i = end;
        } else if rest.starts_with(b"/*") {
            let end = text[i + 2..].find("*/").map_or(b.len(), |e| i + 2 + e + 2);
            blank(&mut mask, i, end);
            i = end;
        } else if rest.starts_with(b"r#") || rest.starts_with(b"r\"") {
            let hashes = rest[1..].iter().take_while(|&&c| c == b'#').count();
            let close = format!("\"{}", "#".repeat(hashes));
            let from = i + 1 + hashes + 1;
            let end = text[from..]
                .find(&close)
                .map_or(b.len(), |e| from + e + close.len());
            blank(&mut mask, i, end);
            i = end;
        } else if b[i] == b'"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != b'"' {
                j += if b[j] == b'\\' { 2 } else { 1 };
            }
            blank(&mut mask, i, j + 1);
            i = j + 1;
        } else if b[i] == b'\'' {
            // A character literal ('x', '\n', '\u{..}'), or a lifetime ('a), which is code.
            let end = if b.get(i + 1) == Some(&b'\\') {
                text[i + 2..].find('\'').map(|e| i + 2 + e + 1)
            } else {
                let c = text[i + 1..].chars().next().map_or(1, char::len_utf8);
                (b.get(i + 1 + c) == Some(&b'\'')).then_some(i + 1 + c + 1)
            };
            match end {
                Some(end) => {
                    blank(&mut mask, i, end);
                    i = end;
                }
                None => i += 1,
            }
        } else {
            i += 1;
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_body_is_found_past_braces_in_strings_chars_and_comments() {
        let text = "impl A {\n    /// {doc}\n    pub fn f<'a>(x: &'a str, (p, q): (u8, u8)) -> u8 {\n        let s = \"}\"; // }\n        let c = '}';\n        { 1 }\n    }\n    fn g() {}\n}\n";
        let body = find(text, "f").expect("one f");
        assert_eq!(&text[body.start..body.start + 1], "{");
        assert!(
            text[..body.end].ends_with("{ 1 }\n    }"),
            "{}",
            &text[..body.end]
        );
        assert_eq!(body.indent, "    ");
        assert_eq!(body.params, ["x", "(p, q)"]);
        assert!(find(text, "h").is_err(), "no h");
        let two = "impl A {\n    fn f() { 1 }\n}\nimpl B {\n    fn f() { 2 }\n}\n";
        assert!(find(two, "f").is_err(), "two f: which one?");
        let b = find(two, "B::f").expect("B's f");
        assert_eq!(&two[b.start..b.end], "{ 2 }");
    }

    #[test]
    fn self_and_mut_are_left_out_of_the_parameters() {
        let text = "fn f(&mut self, mut a: u8, _: u8) {}";
        assert_eq!(find(text, "f").expect("f").params, ["a"]);
        let closure = "fn g(at: &mut impl FnMut(f32, f32) -> u8, (x, y): (f32, f32), n: u8) {}";
        assert_eq!(find(closure, "g").expect("g").params, ["at", "(x, y)", "n"]);
    }
}
