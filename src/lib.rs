//! # whitted — a workbook that builds a Whitted-style ray tracer one idea at a time
//!
//! Each chapter of the workbook (`chapters/chNN_name.rs`, `docs/chNN_name.md`) adds one idea
//! to this one library. The functions carry the course's names — [`render::compute_image`],
//! [`Tracer::trace`](tracer::Tracer::trace),
//! [`Tracer::direct_illumination`](tracer::Tracer::direct_illumination),
//! [`Tracer::in_shadow`](tracer::Tracer::in_shadow), [`shading::reflect`],
//! [`refraction::refract`] — so the course's pseudo-code can be found in them line for line,
//! with the robustness the course leaves out added and explained. They take what the
//! course's pseudo-code takes: the scene, the settings and the ray log travel in the
//! [`Tracer`](tracer::Tracer) they are methods of.
//!
//! ## Conventions (stated once, here)
//! - **Space**: right-handed, `+y` is up. Units are arbitrary ("scene units").
//! - **Camera**: looks along its `direction`; `+x` of the image is the camera's right, rows are
//!   numbered from the top (row 0 is the top of the image), columns from the left.
//!   The field of view is vertical and given in **degrees**; everything inside works in radians.
//! - **Rays**: `r(t) = o + t·d` with `d` of unit length ([`ray::Ray`]). A hit counts only for
//!   `t` strictly inside the open interval `(t_min, t_max)` ([`ray::TRange`]); the closest
//!   such hit wins.
//! - **Normals**: [`intersection::Hit::normal`] is the shape's *outward* unit normal, whatever
//!   side the ray came from; [`intersection::Hit::front_face`] says whether the ray hit the
//!   outside (`d·n < 0`). On a smooth triangle (chapter 8) `normal` is interpolated for
//!   shading and [`intersection::Hit::geometric`] is the surface's own.
//! - **Colour**: linear RGB in `f32` inside; converted to sRGB only when a PNG is written
//!   ([`output`]). A pixel that is not finite is counted and painted magenta, never written
//!   as a silent black.
//! - **Determinism**: the same arguments give the same bytes, whatever the number of threads.
//!   Sub-pixel sample positions come from the pixel and sample index only ([`camera`]).
//!
//! ## The course's modules, chapter by chapter
//! | module | idea | chapter |
//! |---|---|---|
//! | [`camera`] | camera basis, field of view, primary rays through pixel centres | ch01 |
//! | [`ray`] | `r(t) = o + t·d`, the interval in which hits count, the kinds of ray | ch01 |
//! | [`intersection`] | ray–sphere and ray–plane, front/back face, error bounds; boxes and watertight triangles (ch08) | ch02 |
//! | [`scene`] | objects, materials, lights, sky; the closest hit and any hit | ch02 |
//! | [`shading`] | `direct_illumination`: ambient + Phong diffuse and specular per light | ch03 |
//! | [`shadows`] | `in_shadow`, and what counts as shadow acne | ch04 |
//! | [`offset`] | where a ray spawned from a surface starts | ch04 |
//! | [`reflection`] | the recursive `trace`: reflected and refracted rays, weights, depth | ch05 |
//! | [`refraction`] | `refract` (Snell), total internal reflection, Fresnel, the index table | ch06 |
//! | [`tracer`] | the [`Tracer`](tracer::Tracer) that carries scene, settings and log; the stopping rules | ch01–ch07 |
//! | [`bvh`] | a tree of boxes over the objects: SAH and midpoint builds, closest- and any-hit search | ch08 |
//! | [`mesh`] | triangle meshes: icosphere, torus, heightfield, OBJ files, smooth normals | ch08 |
//! | [`dispersion`] | an index per wavelength (Cauchy, Sellmeier), rgb and spectral bands, CIE colour | ch09 |
//! | [`dispersive`] | chapter 9's `trace()`: white light split by wavelength at dispersive glass | ch09 |
//! | [`sampling`] | samplers (centre, grid, jitter, random, R2, Halton), a thin lens; area lights in [`light`]; [`adaptive`], Whitted's adaptive supersampling | ch10 |
//! | [`card`] | Kensler's business card: its shading on the workbook's parts, and `--faithful` | ch11 |
//! | [`whitted1980`] | Whitted's 1980 illumination model, term by term, beside the workbook's `trace` | ch12 |
//! | [`render`] | `compute_image`: one or more rays per pixel, in parallel | all |
//! | [`scenes`] | the chapters' scenes | all |
//!
//! ## The workbook's machinery (in `workbook/`, beside `src/`)
//! | module | what |
//! |---|---|
//! | [`raylog`] | the rays the tracer really traced, for `--explain` and the diagrams |
//! | [`diagram`] | ray diagrams drawn with tiny-skia from a [`raylog::RayLog`] |
//! | [`output`] | linear → sRGB, PNG written whole or not at all |
//! | [`metrics`] | RMSE, PSNR and largest error of an image against a reference |
//! | [`app`], [`cli`] | the runner and the command line every chapter binary shares |
//! | [`own`] | what a chapter brings of its own to the runner: its `trace()`, options, pixels, pictures |
//! | [`course`] | the one list of the course's chapters, with the options each brings |
//! | [`tally`] | figures counted where they happen (acne, tree nodes), per pixel and in all |
//!
//! In `src/` beside the course's modules: [`query`], the calls through which the course
//! functions ask the scene and the lights (each ray counted and logged there), and
//! [`random`], the hash behind every "random" choice, the square-to-disk map, and glibc's
//! `rand()` (ch11).
//!
//! The measuring tools (timing renders, the speed-against-error report and its plots, the
//! research benches) are the `whitted-tools` crate in `tools/`, a workspace member that a
//! student's `cargo build` and `cargo test` never compile.
//!
//! `docs/architecture.md` follows one ray through these modules.

// `!(x > 0.0)` is written on purpose throughout: unlike `x <= 0.0` it is true for NaN, so a
// NaN fails the check instead of slipping through it (docs/numerics.md, "NaN and
// infinity"). Clippy's lint against negated float comparisons says the opposite.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod adaptive;
pub mod bvh;
pub mod camera;
pub mod card;
pub mod dispersion;
pub mod dispersive;
pub mod intersection;
pub mod light;
pub mod material;
pub mod mesh;
pub mod offset;
pub mod query;
pub mod random;
pub mod ray;
pub mod reflection;
pub mod refraction;
pub mod render;
pub mod sampling;
pub mod scene;
pub mod scenes;
pub mod shading;
pub mod shadows;
pub mod tracer;
pub mod whitted1980;

// The workbook's machinery, which the course does not teach, lives beside src/ in
// workbook/ (one crate still, so one build for `cargo run` and `cargo test`): src/ is the
// ray tracer a student reads and writes.
#[path = "../workbook/app/mod.rs"]
pub mod app;
#[path = "../workbook/cli/mod.rs"]
pub mod cli;
#[path = "../workbook/course.rs"]
pub mod course;
#[path = "../workbook/diagram/mod.rs"]
pub mod diagram;
#[path = "../workbook/metrics.rs"]
pub mod metrics;
#[path = "../workbook/output.rs"]
pub mod output;
#[path = "../workbook/own/mod.rs"]
pub mod own;
#[path = "../workbook/raylog/mod.rs"]
pub mod raylog;
#[path = "../workbook/tally.rs"]
pub mod tally;

pub use glam::Vec3;
