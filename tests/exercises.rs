//! The pages' exercises, carried out: each "Try this" step that changes the code is applied
//! to a scratch copy of the workbook, built and run there, and what the page says will
//! happen is checked — the test that fails, the message it gives, the figure it prints.
//!
//! Each exercise builds the workbook again (about 10–20 s here), so carrying them out is
//! left out of a plain `cargo test`, which a student runs after every edit; CI runs it:
//!
//!     cargo test --test exercises -- --ignored --test-threads 1
//!
//! What a plain `cargo test` does check, in a few milliseconds, is the inventory: every
//! numbered step under every page's "Try this" is either carried out here or listed in
//! [`NOT_CARRIED_OUT`] with the reason, and every change below still names code that exists.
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
    /// `cargo test --test TEST` fails, and these are the only tests that fail.
    FailsOnly(&'static str, &'static [&'static str]),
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

/// A scratch copy of the workbook's sources, with `file` changed. Every exercise uses the
/// same folder: Cargo then sees one package whose sources changed a little, and rebuilds
/// incrementally, where a folder per exercise was a new package each time, rebuilt from
/// scratch (8 of CI's 11 minutes with 18 exercises).
/// A fresh copy of the workbook to change, in the one scratch folder.
fn scratch_workbook() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("exercises")
        .join("workbook");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the scratch copy's folder");
    for entry in [
        "Cargo.toml",
        "Cargo.lock",
        ".cargo",
        "src",
        "workbook",
        "chapters",
        "tests",
        "examples",
        "benches",
        "assets",
        "docs",
        "lab",
        // A workspace member: Cargo loads its manifest, though the workbook's own
        // `cargo test` builds none of it.
        "tools",
    ] {
        copy(&Path::new(ROOT).join(entry), &dir.join(entry));
    }
    dir
}

fn scratch_copy(name: &str, file: &str, from: &str, to: &str) -> PathBuf {
    let dir = scratch_workbook();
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
        // No debug info in the scratch builds: linking the twelve chapter binaries and the
        // tests after each change took 6.6 s with it and 2.9 s without (a touched
        // `src/lib.rs`, `cargo test --test ch12_whitted1980 --no-run`), and no exercise
        // reads a backtrace.
        .env("CARGO_PROFILE_DEV_DEBUG", "0")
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
        Outcome::Fails(test, wanted) | Outcome::FailsOnly(test, wanted) => {
            (cargo(&dir, &["test", "--test", test]), false, wanted)
        }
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
    if let Outcome::FailsOnly(_, only) = e.outcome {
        let failed: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix("test ")?.strip_suffix(" ... FAILED"))
            .collect();
        assert_eq!(
            failed, only,
            "{name}: docs/{} says only these tests fail; these did:\n{text}",
            e.page
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The guard in `Scene::any_hit` that chapter 4's fourth exercise replaces.
const ANY_HIT_BODY: &str = "        self.objects.iter().enumerate().find_map(|(object, o)| {
            o.shape
                .hit_t(ray, range, self.sphere_formula)
                .map(|t| (object, t))
        })";

/// Every exercise that changes the code and promises an outcome.
fn exercises() -> Vec<Exercise> {
    vec![
        Exercise {
            page: "ch01_rays.md",
            number: 1,
            file: "src/scenes/mod.rs",
            from: "Vec3::new(0.0, 1.0, 6.0), Vec3::new(0.0, 1.0, 0.0), 45.0)",
            to: "Vec3::new(0.0, 1.0, 6.0), Vec3::new(0.0, 1.0, 0.0), 90.0)",
            outcome: Outcome::Fails(
                "pictures",
                &[
                    "ch01_image_and_diagram_match_the_references",
                    "(changed pixels in red)",
                ],
            ),
        },
        Exercise {
            page: "ch01_rays.md",
            number: 2,
            file: "src/camera.rs",
            from: "(DVec2::splat(0.5) + f64::from(k) * a).fract()",
            to: "(DVec2::ZERO + f64::from(k) * a).fract()",
            outcome: Outcome::Fails(
                "ch01_rays",
                &[
                    "the_centre_ray_points_along_the_view_direction",
                    "sub_pixel_samples_start_at_the_centre_and_cover_the_pixel_evenly",
                ],
            ),
        },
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
            number: 1,
            file: "src/scene.rs",
            from: "                range = range.until(t);\n",
            to: "",
            // Only the order test fails: the chapter's image does not change.
            outcome: Outcome::FailsOnly(
                "ch02_intersection",
                &["the_closest_hit_wins_whatever_the_order_of_the_objects"],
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
            page: "ch03_shading.md",
            number: 2,
            file: "src/shading.rs",
            from: "let in_front = n_dot_l > 0.0;",
            to: "let in_front = true;",
            outcome: Outcome::Fails(
                "ch03_shading",
                &["the_classic_known_answers", "light behind the surface"],
            ),
        },
        Exercise {
            page: "ch03_shading.md",
            number: 3,
            file: "src/shading.rs",
            from: "m.specular * r_dot_v.powf(m.shininess) * light",
            to: "m.specular * r_dot_v.powf(m.shininess) * light * albedo",
            outcome: Outcome::Fails(
                "ch03_shading",
                &["the_highlight_has_the_lights_colour_and_diffuse_light_the_surfaces"],
            ),
        },
        Exercise {
            page: "ch03_shading.md",
            number: 4,
            file: "src/shading.rs",
            from: "let n = hit.facing_normal();",
            to: "let n = hit.normal;",
            outcome: Outcome::Passes("ch03_shading"),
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
            page: "ch04_shadows.md",
            number: 4,
            file: "src/scene.rs",
            from: ANY_HIT_BODY,
            to: "        self.closest_hit(ray, range).map(|h| (h.object, h.t))",
            outcome: Outcome::Passes("ch04_shadows"),
        },
        Exercise {
            page: "ch04_shadows.md",
            number: 5,
            file: "src/offset.rs",
            from: "    let d = n.abs().dot(hit.error);",
            to: "    let d = n.abs().dot(hit.error).max(1.0 / 65536.0);",
            outcome: Outcome::Fails(
                "ch04_shadows",
                &[
                    "spawned_rays_never_hit_their_own_surface_and_never_leak_at_any_scale",
                    "radius 0.001, centre 0 away: 0 self-hits, 0 re-hits, 4000 leaks of 4000",
                ],
            ),
        },
        Exercise {
            page: "ch05_reflection.md",
            number: 2,
            file: "src/reflection.rs",
            from: "let reflected = reflect(-ray.dir(), hit.facing_normal());",
            to: "let reflected = reflect(-ray.dir(), hit.normal);",
            outcome: Outcome::Passes("ch05_reflection"),
        },
        Exercise {
            page: "ch05_reflection.md",
            number: 4,
            file: "src/tracer.rs",
            from: "if self.too_deep(depth) {\n            Some(Pruned::Depth)\n        } else if",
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
        Exercise {
            page: "ch06_refraction.md",
            number: 2,
            file: "src/refraction.rs",
            from: "(-outward, inside_ior / outside_ior)",
            to: "(-outward, outside_ior / inside_ior)",
            outcome: Outcome::Fails(
                "ch06_refraction",
                &[
                    "a_slab_shifts_a_ray_sideways_and_sends_it_on_parallel",
                    "a_bubble_in_glass_bends_light_as_its_four_interfaces_say",
                ],
            ),
        },
        Exercise {
            page: "ch08_acceleration.md",
            number: 2,
            file: "src/bvh/mod.rs",
            from: "                        stack[top] = far;\n                        top += 1;\n",
            to: "                        let _ = far;\n",
            outcome: Outcome::Fails(
                "ch08_acceleration",
                &["the_tree_finds_the_same_object_and_t_as_testing_every_object"],
            ),
        },
        Exercise {
            page: "ch09_dispersion.md",
            number: 2,
            file: "src/material.rs",
            from: "(Some(lambda), Some(medium)) => medium.index(lambda),",
            to: "(Some(lambda), Some(_)) => self.ior + 0.0 * lambda,",
            outcome: Outcome::Fails(
                "ch09_dispersion",
                &["the_chapters_prism_bends_each_wavelength_as_snells_law_says"],
            ),
        },
        Exercise {
            page: "ch09_dispersion.md",
            number: 3,
            file: "src/dispersive.rs",
            from: "let k_t = band.weight * split.k_t;",
            to: "let k_t = split.k_t;",
            outcome: Outcome::Fails(
                "ch09_dispersion",
                &["spectral_light_through_glass_of_one_index_is_the_image_with_dispersion_off"],
            ),
        },
        Exercise {
            page: "ch10_lens.md",
            number: 1,
            file: "src/sampling/mod.rs",
            from: "let origin = camera.position() + d.x as f32 * camera.u() + d.y as f32 * camera.v();",
            to: "let origin = camera.position() + 0.0 * (d.x as f32 * camera.u() + d.y as f32 * camera.v());",
            outcome: Outcome::Fails(
                "ch10_sampling",
                &["a_point_off_the_plane_of_focus_blurs_into_the_thin_lens_circle_of_confusion"],
            ),
        },
        Exercise {
            page: "ch10_sampling.md",
            number: 2,
            file: "src/sampling/mod.rs",
            from: "(Sampler::Halton, _) => rotate(halton_2_3(shuffle(s, dim)), s, dim),",
            to: "(Sampler::Halton, _) => rotate(halton(s.k, 17, 19), s, dim),",
            outcome: Outcome::Fails(
                "ch10_sampling",
                &["the_lens_and_light_dimensions_spread_their_points_over_the_square"],
            ),
        },
        Exercise {
            page: "ch11_card.md",
            number: 2,
            file: "src/card.rs",
            from: "let inside_sphere = !hit.front_face && sphere;",
            to: "let inside_sphere = false;",
            outcome: Outcome::Fails("ch11_card", &["the_cards_rays_by_kind_are_the_cards"]),
        },
        Exercise {
            page: "ch12_whitted1980.md",
            number: 1,
            file: "src/whitted1980.rs",
            from: "let highlight = half_way_highlight(n, l, v, exponent);",
            to: "let highlight = reflect(l, n).dot(v).max(0.0).powf(exponent);",
            outcome: Outcome::Fails(
                "ch12_whitted1980",
                &["at_a_lit_point_the_paper_sums_its_terms_with_the_half_way_highlight"],
            ),
        },
    ]
}

/// The "Try this" steps no test carries out, and why: each asks a question or sends the
/// student to a command whose figures another test already holds to the page.
const NOT_CARRIED_OUT: &[(&str, u32, &str)] = &[
    (
        "ch01_rays.md",
        4,
        "a hand calculation; tests/ch01_rays.rs shows the arithmetic",
    ),
    (
        "ch02_intersection.md",
        3,
        "a change whose effect the page defers to chapter 4",
    ),
    (
        "ch02_intersection.md",
        4,
        "the report's far-sphere figures (tests/report.rs)",
    ),
    (
        "ch03_shading.md",
        1,
        "a question about the highlight's size",
    ),
    (
        "ch04_shadows.md",
        1,
        "command-line runs; tests/ch04_shadows.rs holds the acne counts",
    ),
    (
        "ch04_shadows.md",
        2,
        "an open question about the ulp's share of the margin",
    ),
    ("ch05_reflection.md", 1, "command-line runs to compare"),
    ("ch05_reflection.md", 3, "a question about ray counts"),
    ("ch06_refraction.md", 3, "command-line runs to compare"),
    (
        "ch06_refraction.md",
        4,
        "a question about the inverted image",
    ),
    ("ch07_termination.md", 1, "command-line runs to compare"),
    ("ch07_termination.md", 2, "a question about ray counts"),
    (
        "ch07_termination.md",
        3,
        "a question about which reflections disappear",
    ),
    ("ch07_termination.md", 4, "a question about cost"),
    ("ch08_acceleration.md", 1, "command-line runs to compare"),
    ("ch09_dispersion.md", 1, "command-line runs to compare"),
    ("ch10_sampling.md", 1, "command-line runs to compare"),
    ("ch11_card.md", 1, "two command-line runs to compare by eye"),
    (
        "ch12_whitted1980.md",
        2,
        "command-line runs to compare, and a question",
    ),
    ("your_scene.md", 1, "open-ended play with one's own scene"),
    ("your_scene.md", 2, "open-ended play with one's own scene"),
    ("your_scene.md", 3, "open-ended play with one's own scene"),
    ("your_scene.md", 4, "open-ended play with one's own scene"),
];

/// The numbers of the steps under a page's "## Try this" heading.
fn steps(page: &str) -> Vec<u32> {
    let text = std::fs::read_to_string(Path::new(ROOT).join("docs").join(page))
        .unwrap_or_else(|e| panic!("docs/{page}: {e}"));
    let Some((_, after)) = text.split_once("## Try this") else {
        return Vec::new();
    };
    let section = after.split("\n## ").next().unwrap_or("");
    section
        .lines()
        .filter_map(|line| line.split_once(". ").and_then(|(n, _)| n.parse().ok()))
        .collect()
}

/// Runs in a plain `cargo test` (it builds nothing): every step on every page is either
/// carried out below or listed with its reason, and every change an exercise makes still
/// names code that exists, exactly once.
#[test]
fn every_exercise_on_every_page_is_accounted_for_and_names_code_that_exists() {
    let exercises = exercises();
    let docs = std::fs::read_dir(Path::new(ROOT).join("docs")).expect("read docs/");
    let mut pages: Vec<String> = docs
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|name| name.ends_with(".md"))
        .collect();
    pages.sort();
    let mut missing = Vec::new();
    for page in &pages {
        for n in steps(page) {
            let carried = exercises.iter().any(|e| e.page == page && e.number == n);
            let listed = NOT_CARRIED_OUT.iter().any(|&(p, k, _)| p == page && k == n);
            if carried == listed {
                missing.push(format!(
                    "docs/{page} step {n}: {}",
                    if carried {
                        "both carried out and listed as not carried out"
                    } else {
                        "neither carried out nor listed in NOT_CARRIED_OUT with a reason"
                    }
                ));
            }
        }
    }
    for e in &exercises {
        let text = std::fs::read_to_string(Path::new(ROOT).join(e.file)).unwrap();
        if text.matches(e.from).count() != 1 {
            missing.push(format!(
                "docs/{} step {}: the exercise changes `{}` in {}, which must occur there \
                 exactly once; if the code changed, bring the page and this test up to date",
                e.page, e.number, e.from, e.file
            ));
        }
        if !steps(e.page).contains(&e.number) {
            missing.push(format!("docs/{} has no step {}", e.page, e.number));
        }
    }
    // The README says how many steps are carried out; it must say today's numbers.
    let mut carried: Vec<(&str, u32)> = exercises.iter().map(|e| (e.page, e.number)).collect();
    carried.sort();
    carried.dedup();
    let total: usize = pages.iter().map(|page| steps(page).len()).sum();
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let readme = readme.split_whitespace().collect::<Vec<_>>().join(" ");
    let claim = format!(
        "`tests/exercises.rs`, {} of the {total} steps",
        carried.len()
    );
    if !readme.contains(&claim) {
        missing.push(format!(
            "README.md must say \"{claim}\" (the count of steps carried out, of all the pages' steps)"
        ));
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

#[test]
#[ignore = "builds the workbook once per exercise: cargo test --test exercises -- --ignored"]
fn the_exercises_do_what_their_pages_say() {
    for e in &exercises() {
        carry_out(e);
    }
}

/// The chapters the lab covers, with their test files, as `lab/src/blanks.rs` lists them.
fn lab_chapters() -> Vec<(u32, String)> {
    let table = std::fs::read_to_string(Path::new(ROOT).join("lab/src/blanks.rs"))
        .expect("lab/src/blanks.rs");
    let mut chapters: Vec<(u32, String)> = Vec::new();
    // Each entry of BLANKS opens with `Blank {` (so do the struct and its impl, which
    // hold no `chapter: N,` line).
    for entry in table
        .split("Blank {")
        .filter(|e| e.contains("        chapter: "))
    {
        let field = |key: &str| {
            entry
                .lines()
                .find_map(|l| l.trim().strip_prefix(key))
                .map(|v| v.trim().trim_end_matches(',').trim_matches('"').to_string())
                .unwrap_or_default()
        };
        let chapter: u32 = field("chapter:").parse().expect("a chapter number");
        if chapters.last().map(|c| c.0) != Some(chapter) {
            chapters.push((chapter, field("test:")));
        }
    }
    chapters
}

#[test]
#[ignore = "builds the workbook once per chapter of the lab: cargo test --test exercises -- --ignored"]
fn in_the_lab_chapter_n_needs_only_chapters_1_to_n_and_fails_first_at_its_blank() {
    // docs/lab.md: with chapters N and on blank (`cargo lab start N`), chapters 1 to N - 1
    // pass their tests, and chapter N's tests fail first at one of its own blanks, whose
    // message names chapter N. `cargo lab reset` then gives back the workbook as it was.
    let chapters = lab_chapters();
    let last = chapters.last().map_or(0, |c| c.0);
    for n in 1..=last + 1 {
        let dir = scratch_workbook();
        let lab = |args: &[&str]| {
            cargo(
                &dir,
                &[&["run", "--quiet", "-p", "whitted-lab", "--"], args].concat(),
            )
        };
        if n <= last {
            let start = lab(&["start", &n.to_string()]);
            assert!(
                start.status.success(),
                "cargo lab start {n}: {}",
                String::from_utf8_lossy(&start.stderr)
            );
        }
        let before: Vec<&str> = (chapters.iter())
            .filter(|(c, _)| *c < n)
            .flat_map(|(_, t)| ["--test", t.as_str()])
            .collect();
        if !before.is_empty() {
            let run = cargo(&dir, &[&["test", "--quiet"], before.as_slice()].concat());
            assert!(
                run.status.success(),
                "with chapters {n}-{last} blank, chapters 1-{} must pass:\n{}",
                n - 1,
                String::from_utf8_lossy(&run.stdout)
            );
        }
        if let Some((_, test)) = chapters.iter().find(|(c, _)| *c == n) {
            let run = cargo(&dir, &["test", "--quiet", "--test", test]);
            let out = String::from_utf8_lossy(&run.stdout);
            // The first failure's message: from the first "panicked at" to the backtrace
            // (a chapter binary's failure carries the binary's own message in it).
            let first = out.find("panicked at").map(|at| {
                (out[at..].lines().skip(1))
                    .take_while(|l| !l.starts_with("stack backtrace") && !l.starts_with("note: "))
                    .collect::<Vec<_>>()
                    .join(" ")
            });
            assert!(
                !run.status.success(),
                "chapter {n}'s tests must fail while its functions are blank"
            );
            let first = first.unwrap_or_default();
            assert!(
                first.contains(&format!("lab: chapter {n},")),
                "with chapter {n} blank, its tests' first failure must be one of its blanks, got: {first}"
            );
            let before = match n {
                1 => "no chapter before it".to_string(),
                _ => format!("chapters 1-{} pass", n - 1),
            };
            println!("lab, chapter {n}: {before}; its first failure: {first}");
            let reset = lab(&["reset"]);
            assert!(
                reset.status.success(),
                "cargo lab reset: {}",
                String::from_utf8_lossy(&reset.stderr)
            );
            let changed = changed_files(&dir);
            assert!(
                changed.is_empty(),
                "after cargo lab reset, these differ from the workbook's: {changed:?}"
            );
        }
    }
}

/// The files of `src/` in the scratch copy that differ from the workbook's.
fn changed_files(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, rel: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(root.join(rel))
            .into_iter()
            .flatten()
            .flatten()
        {
            let rel = rel.join(entry.file_name());
            if entry.path().is_dir() {
                walk(root, &rel, out);
            } else {
                out.push(rel);
            }
        }
    }
    let mut files = Vec::new();
    walk(dir, Path::new("src"), &mut files);
    files
        .into_iter()
        .filter(|rel| {
            std::fs::read(dir.join(rel)).ok() != std::fs::read(Path::new(ROOT).join(rel)).ok()
        })
        .map(|rel| rel.display().to_string())
        .collect()
}
