//! The pages' exercises, carried out: each "Try this" step that changes the code is applied
//! to a scratch copy of the workbook, built and run there, and what the page says will
//! happen is checked — the test that fails, the message it gives, the figure it prints.
//!
//! Each exercise builds the workbook again (about 20 s here), so these tests are left out of
//! a plain `cargo test`, which a student runs after every edit; CI runs them:
//!
//!     cargo test --test exercises -- --ignored --test-threads 1
//!
//! An exercise names the code it changes word for word. When that code changes, the test
//! fails until the page and the exercise are brought up to date with it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// What the page says will happen.
enum Outcome {
    /// `cargo test --test TEST` fails, and its output says each of these.
    Fails(&'static str, &'static [&'static str]),
    /// `cargo test --test TEST` still passes.
    Passes(&'static str),
    /// `cargo run --bin BIN -- ARGS` succeeds, and its output says each of these.
    /// (Several exercises may change the code in the same way and check other runs.)
    Prints(
        &'static str,
        &'static [&'static str],
        &'static [&'static str],
    ),
}

/// The guard in `refract` that chapter 6's first exercise deletes.
const TIR_GUARD: &str = "    if !(k >= 0.0) {\n        return None; // total internal reflection (or NaN input)\n    }\n";

/// One exercise: the page and its number, the file it changes, the code it replaces (which
/// must occur exactly once) and what it puts there, and what happens.
struct Exercise {
    page: &'static str,
    number: u32,
    file: &'static str,
    from: &'static str,
    to: &'static str,
    outcome: Outcome,
}

/// A scratch copy of the workbook's sources, with `file` changed.
fn scratch_copy(name: &str, file: &str, from: &str, to: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("exercises")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the scratch copy's folder");
    for entry in [
        "Cargo.toml",
        "Cargo.lock",
        "src",
        "chapters",
        "tests",
        "examples",
        "benches",
        "assets",
        "docs",
    ] {
        copy(&Path::new(ROOT).join(entry), &dir.join(entry));
    }
    let path = dir.join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert_eq!(
        text.matches(from).count(),
        1,
        "{name}: the exercise changes `{from}` in {file}, which must occur there exactly once. \
         If the code changed, bring the page's exercise and this test up to date with it."
    );
    std::fs::write(&path, text.replacen(from, to, 1)).expect("write the changed file");
    dir
}

fn copy(from: &Path, to: &Path) {
    if from.is_dir() {
        std::fs::create_dir_all(to).expect("create a scratch folder");
        for entry in std::fs::read_dir(from).expect("read a folder") {
            let entry = entry.expect("a folder entry");
            copy(&entry.path(), &to.join(entry.file_name()));
        }
    } else {
        std::fs::copy(from, to).unwrap_or_else(|e| panic!("copy {}: {e}", from.display()));
    }
}

/// `cargo ARGS` in `dir`, building into one target folder that all exercises share (so the
/// dependencies are built once).
fn cargo(dir: &Path, args: &[&str]) -> Output {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("exercises-target");
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .env_remove("CARGO_TARGET_TMPDIR")
        .output()
        .expect("run cargo")
}

fn carry_out(e: &Exercise) {
    let name = format!("{}-{}", e.page.trim_end_matches(".md"), e.number);
    let page = std::fs::read_to_string(Path::new(ROOT).join("docs").join(e.page)).unwrap();
    assert!(
        page.contains(&format!("{}. ", e.number)) && page.contains("## Try this"),
        "{name}: the page has no exercise {}",
        e.number
    );
    let dir = scratch_copy(&name, e.file, e.from, e.to);
    let (output, expect_success, wanted): (Output, bool, &[&str]) = match e.outcome {
        Outcome::Fails(test, wanted) => (cargo(&dir, &["test", "--test", test]), false, wanted),
        Outcome::Passes(test) => (cargo(&dir, &["test", "--test", test]), true, &[]),
        Outcome::Prints(bin, args, wanted) => {
            let mut all = vec!["run", "--bin", bin, "--"];
            all.extend_from_slice(args);
            (cargo(&dir, &all), true, wanted)
        }
    };
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(
        output.status.success(),
        expect_success,
        "{name}: docs/{} says the run {} after the change, but it {}:\n{text}",
        e.page,
        if expect_success { "succeeds" } else { "fails" },
        if output.status.success() {
            "succeeded"
        } else {
            "failed"
        }
    );
    for want in wanted {
        assert!(
            text.contains(want),
            "{name}: docs/{} says the output shows {want:?}; it does not:\n{text}",
            e.page
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "builds the workbook once per exercise: cargo test --test exercises -- --ignored"]
fn the_exercises_do_what_their_pages_say() {
    let exercises = [
        Exercise {
            page: "ch01_rays.md",
            number: 3,
            file: "src/camera.rs",
            from: "let right = w.cross(up);",
            to: "let right = up.cross(w);",
            outcome: Outcome::Fails(
                "ch01_rays",
                &["the_camera_basis_is_orthonormal_and_u_v_minus_w_is_right_handed"],
            ),
        },
        Exercise {
            page: "ch02_intersection.md",
            number: 2,
            file: "src/scene.rs",
            from: "sphere_formula: SphereFormula::default(),",
            to: "sphere_formula: SphereFormula::Textbook,",
            outcome: Outcome::Passes("ch02_intersection"),
        },
        Exercise {
            page: "ch04_shadows.md",
            number: 3,
            file: "src/offset.rs",
            from: "pub const SHADOW_T_MAX_FRACTION: f32 = 1.0 - 1e-4;",
            to: "pub const SHADOW_T_MAX_FRACTION: f32 = 1.0;",
            outcome: Outcome::Fails(
                "ch04_shadows",
                &[
                    "a_light_exactly_on_a_surface_is_not_hidden_by_it",
                    "455 of 2000 floor points hidden from a light on the ball's surface",
                ],
            ),
        },
        Exercise {
            page: "ch05_reflection.md",
            number: 2,
            file: "src/reflection.rs",
            from: "let reflected = reflect(-ray.dir, hit.facing_normal());",
            to: "let reflected = reflect(-ray.dir, hit.normal);",
            outcome: Outcome::Passes("ch05_reflection"),
        },
        Exercise {
            page: "ch05_reflection.md",
            number: 4,
            file: "src/tracer.rs",
            from: "if depth >= self.max_depth {\n            Some(Pruned::Depth)\n        } else if",
            to: "if",
            outcome: Outcome::Fails("ch05_reflection", &["has overflowed its stack"]),
        },
        Exercise {
            page: "ch06_refraction.md",
            number: 1,
            file: "src/refraction.rs",
            from: TIR_GUARD,
            to: "",
            outcome: Outcome::Prints(
                "ch06_refraction",
                &["--scene", "underwater"],
                &["151844 non-finite pixels"],
            ),
        },
        Exercise {
            page: "ch06_refraction.md",
            number: 1,
            file: "src/refraction.rs",
            from: TIR_GUARD,
            to: "",
            // The glass scene: a ball never reflects totally, so nothing turns magenta.
            outcome: Outcome::Prints("ch06_refraction", &[], &["0 non-finite pixels"]),
        },
    ];
    for e in &exercises {
        carry_out(e);
    }
}
