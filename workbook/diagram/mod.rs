//! Ray diagrams: figures for a slide, drawn with tiny-skia from the rays in a
//! [`RayLog`](crate::raylog::RayLog).
//!
//! Each drawing module holds its [`Diagram`] (which pixels' rays it needs, and how it draws
//! them), which a chapter names; the drawing kit ([`kit`], [`canvas`], [`labels`],
//! [`text`]) knows no chapter.
//!
//! A diagram is a 2-D section of the scene: a plane through the eye spanned by two unit
//! vectors ([`Section`], in the drawing [`kit`]). Every traced ray that lies in that plane is drawn where it really
//! went; objects are drawn as their cut through the plane (a sphere cut by a plane is a
//! circle). The [`Canvas`] maps section coordinates to pixels with one uniform scale, so
//! angles and lengths on the figure are true.
//!
//! - [`camera_fan`]: chapter 1, eye, image plane, pixel grid, a fan of primary rays, the
//!   field of view;
//! - [`cross_section`]: chapter 2, objects cut by the plane of a pixel row, rays with their hit
//!   points labelled with `t`, and misses; chapters 5 and 6, whole ray trees in that cut;
//! - [`vectors`]: chapter 3, N, L, V and R at one hit, with the numbers of each term;
//! - [`shadow_rays`]: chapter 4, the shadow rays of one hit, lit or blocked, with `t_max`;
//! - [`tree`]: chapter 7, one pixel's ray tree, with weights and the branches each rule cut;
//! - [`heatmap`]: chapter 7, a per-pixel count (depth reached, rays traced) as a heat map;
//! - [`bvh_boxes`]: chapter 8, the tree's boxes at the height of the probe's hit;
//! - [`dispersion`]: chapter 9, the probe's ray split by wavelength;
//! - [`samplers`], [`lens`], [`light_samples`]: chapter 10, where each sampler puts the
//!   probe's rays, the lens with a bundle through the pixel, and the area lights as the
//!   probe's hit sees them, with the blocked samples marked.

mod audit;
pub mod bvh_boxes;
pub mod camera_fan;
pub mod canvas;
pub mod card;
mod chain;
pub mod cross_section;
pub mod dispersion;
pub mod heatmap;
mod hit_labels;
pub mod kit;
pub mod labels;
pub mod lens;
pub mod light_samples;
pub mod samplers;
pub mod shadow_rays;
pub mod text;
pub mod tree;
mod tree_nodes;
pub mod vectors;

mod probe;

pub use crate::own::figure::{Diagram, Drawing, Figure, Pixel};
pub use bvh_boxes::BVH_BOXES;
pub use camera_fan::CAMERA_FAN;
pub use canvas::Canvas;
pub use card::{CARD, card_figure};
pub use cross_section::{REFLECTION_PATH, REFRACTION_BUNDLE, ROW_HITS, WHITTED1980, paper_tree};
pub use dispersion::DISPERSION;
pub use kit::*;
pub use probe::{probe_and_ray, probe_hit, probe_only};
pub use samplers::SAMPLING;
pub use shadow_rays::SHADOW_RAYS;
pub use tree::RAY_TREE;
pub use vectors::VECTORS;
