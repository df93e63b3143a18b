//! The rays the tracer really traced.
//!
//! Every ray the tracer follows passes through [`TraceLog::ray`], which counts it by
//! kind for the summary and, for the few *probe* pixels a diagram or `--explain` asks about,
//! keeps a copy in a [`RayLog`]. The diagrams draw only from these logs, never from rays
//! recomputed in the drawing code, so a diagram shows what the tracer did, bugs included.

use glam::Vec3;

use crate::intersection::Hit;
use crate::ray::{Branch, Ray, RayKind, TRange};

mod explain;
mod lights;
pub use explain::{explain, num, vec3};
pub use lights::{LightNote, Shade, Terms};

/// How many rays of each kind were traced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounts {
    pub primary: u64,
    pub shadow: u64,
    pub reflection: u64,
    pub refraction: u64,
}

impl RayCounts {
    pub fn total(&self) -> u64 {
        self.primary + self.shadow + self.reflection + self.refraction
    }

    pub fn add(&mut self, other: &RayCounts) {
        self.primary += other.primary;
        self.shadow += other.shadow;
        self.reflection += other.reflection;
        self.refraction += other.refraction;
    }

    fn count(&mut self, kind: RayKind) {
        match kind {
            RayKind::Primary => self.primary += 1,
            RayKind::Shadow => self.shadow += 1,
            RayKind::Reflection => self.reflection += 1,
            RayKind::Refraction => self.refraction += 1,
        }
    }
}

/// One traced ray, as the log keeps it.
#[derive(Clone, Debug, PartialEq)]
pub struct RayNode {
    /// Which sample of the pixel this ray belongs to.
    pub sample: u32,
    /// Index of the ray that spawned this one (in [`RayLog::nodes`]); `None` for a primary ray.
    pub parent: Option<usize>,
    /// 0 for a primary ray, parent's depth + 1 otherwise.
    pub depth: u32,
    pub kind: RayKind,
    pub ray: Ray,
    pub range: TRange,
    /// What it hit, or `None` for a miss.
    pub hit: Option<Hit>,
    /// How much this ray can add to the pixel: the product of the reflectances and
    /// transmissions on its path from the eye (1 for a primary or shadow ray).
    pub weight: Vec3,
    /// Chapter 9: the one wavelength (nm) it carries, since a surface whose index depends
    /// on the wavelength split it from white light; `None` for white light. A shadow ray
    /// carries its parent's.
    pub wavelength: Option<f32>,
}

/// Why a ray that could have been spawned was not (chapter 7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pruned {
    /// It would have been deeper than `max_depth`.
    Depth,
    /// Its weight was below `min_weight`.
    Weight,
}

/// A ray `trace` did not spawn, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrunedNote {
    /// Log index of the ray whose hit would have spawned it.
    pub parent: Option<usize>,
    pub kind: RayKind,
    /// The weight it would have had.
    pub weight: Vec3,
    pub reason: Pruned,
}

/// The rays of one pixel, in the order they were traced, what the lights did at their hits,
/// and the rays the stopping rules cut off.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RayLog {
    pub nodes: Vec<RayNode>,
    pub lights: Vec<LightNote>,
    pub pruned: Vec<PrunedNote>,
}

impl RayLog {
    /// Each ray's place in its tree, as `--explain` names it: `P` for the primary ray, and
    /// then one letter per bounce — `R` reflected, `T` refracted (transmitted), `S0`, `S1`
    /// the shadow ray to light 0, 1 — so `P.R.T` is the refracted ray at the hit of the
    /// primary ray's reflection. A key depends only on the path to the ray, not on how many
    /// rays were traced before it, so one changed ray changes only its own subtree's lines.
    pub fn keys(&self) -> Vec<String> {
        let mut keys: Vec<String> = Vec::with_capacity(self.nodes.len());
        // The lights each ray's hit cast shadow rays to, in order: those in front of it.
        let mut shadow_lights: Vec<std::collections::VecDeque<(usize, u32)>> =
            vec![Default::default(); self.nodes.len()];
        for note in &self.lights {
            if let Some(ray) = note.ray.filter(|_| note.n_dot_l > 0.0) {
                shadow_lights[ray].push_back((note.light, note.light_sample));
            }
        }
        for node in &self.nodes {
            let key = match node.parent {
                None => "P".to_string(),
                Some(parent) => {
                    // The ray where white light split into wavelengths: `T[611.5nm]`.
                    let split = node
                        .wavelength
                        .filter(|_| self.nodes[parent].wavelength.is_none());
                    let step = match node.kind {
                        RayKind::Reflection => "R".to_string(),
                        RayKind::Refraction => match split {
                            Some(lambda) => format!("T[{lambda:.1}nm]"),
                            None => "T".to_string(),
                        },
                        RayKind::Shadow => match shadow_lights[parent].pop_front() {
                            Some((light, 0)) => format!("S{light}"),
                            // Point m of an area light (chapter 10).
                            Some((light, m)) => format!("S{light}#{m}"),
                            None => "S".to_string(),
                        },
                        RayKind::Primary => "P".to_string(),
                    };
                    format!("{}.{step}", keys[parent])
                }
            };
            keys.push(key);
        }
        keys
    }

    /// What the lights did, point by point, at the hit of logged ray `ray`.
    pub fn lights_at(&self, ray: usize) -> impl Iterator<Item = &LightNote> {
        self.lights.iter().filter(move |n| n.ray == Some(ray))
    }
}

/// What a [`Tracer`](crate::tracer::Tracer) keeps besides the picture: the rays it traced,
/// counted by kind, the deepest recursion, and — for a probe pixel
/// only — every ray in a [`RayLog`].
///
/// The course's functions never pass log indices around: the log knows which ray's hit is
/// being worked on from the depth of the rays it records (the ray at depth `d` is the parent
/// of the next ray at depth `d + 1`), so a shadow ray, a light note or a pruned ray hangs
/// under the right node by itself. When not logging, that bookkeeping is skipped.
#[derive(Clone, Debug, Default)]
pub struct TraceLog {
    pub counts: RayCounts,
    /// The deepest reflection or refraction level reached (0: primary rays only). Shadow
    /// rays do not count: they end the tree, they do not recurse.
    pub max_depth_reached: u32,
    /// The sample being traced (set with the tracer's, by [`crate::tracer::Tracer::set_sample`]).
    pub(crate) sample: u32,
    /// `Some` only while a probe pixel is traced.
    pub rays: Option<RayLog>,
    /// While logging: the log index of the latest ray recorded at each depth, the path from
    /// the eye to the ray whose hit is being worked on.
    path: Vec<usize>,
}

impl TraceLog {
    /// A log that counts but keeps no rays.
    pub fn counting() -> TraceLog {
        TraceLog::default()
    }

    /// A log that counts and keeps every ray.
    pub fn logging() -> TraceLog {
        TraceLog {
            rays: Some(RayLog::default()),
            ..TraceLog::default()
        }
    }

    /// Notes that `ray`, on `branch` (its kind, its recursion depth — 0 for a primary ray —,
    /// what it can add to the pixel, its wavelength), was traced and what it hit: counts it
    /// and, when logging, keeps it under its parent, the ray one level up.
    #[inline]
    pub fn ray(&mut self, branch: Branch, ray: &Ray, range: TRange, hit: Option<&Hit>) {
        self.counts.count(branch.kind);
        if branch.kind != RayKind::Shadow {
            self.max_depth_reached = self.max_depth_reached.max(branch.depth);
        }
        if self.rays.is_some() {
            self.keep(branch, ray, range, hit);
        }
    }

    /// The part of [`TraceLog::ray`] only a probe pixel's log runs: the ray kept under its
    /// parent. Out of line, so that counting, which every ray does, stays small enough to
    /// inline.
    #[inline(never)]
    fn keep(&mut self, branch: Branch, ray: &Ray, range: TRange, hit: Option<&Hit>) {
        let Branch {
            kind,
            depth,
            weight,
            wavelength,
        } = branch;
        let Some(log) = self.rays.as_mut() else {
            return;
        };
        let depth = if kind == RayKind::Shadow {
            self.path.len() as u32
        } else {
            depth
        };
        let parent = depth
            .checked_sub(1)
            .and_then(|d| self.path.get(d as usize).copied());
        let wavelength = match (kind, parent) {
            (RayKind::Shadow, Some(parent)) => log.nodes[parent].wavelength,
            _ => wavelength,
        };
        log.nodes.push(RayNode {
            sample: self.sample,
            parent,
            depth,
            kind,
            ray: *ray,
            range,
            hit: hit.copied(),
            weight,
            wavelength,
        });
        if kind != RayKind::Shadow {
            self.path.truncate(depth as usize);
            self.path.push(log.nodes.len() - 1);
        }
    }

    /// Notes a shadow ray towards `target` and what blocked it (`blocker`: the object and
    /// its `t`); it hangs under the ray whose hit it leaves, and a blocked one marks the
    /// light note of `target` at that hit shadowed. `hit_on` builds the blocker's full hit,
    /// and is called only when logging.
    #[inline]
    pub fn shadow_ray(
        &mut self,
        (ray, range, target): (&Ray, TRange, Vec3),
        blocker: Option<(usize, f32)>,
        hit_on: impl FnOnce(usize, f32) -> Hit,
    ) {
        let hit = match (&self.rays, blocker) {
            (Some(_), Some((object, t))) => Some(hit_on(object, t)),
            _ => None,
        };
        if hit.is_some() {
            self.mark_shadowed(target);
        }
        let branch = Branch {
            kind: RayKind::Shadow,
            ..Branch::PRIMARY
        };
        self.ray(branch, ray, range, hit.as_ref());
    }

    /// The log index of the ray at `depth` on the current path (when logging).
    fn at_depth(&self, depth: u32) -> Option<usize> {
        self.path.get(depth as usize).copied()
    }

    /// Notes a ray that the stopping rules cut off, spawned at the hit of the ray at
    /// `depth` (when logging).
    #[inline]
    pub fn pruned(&mut self, depth: u32, kind: RayKind, weight: Vec3, reason: Pruned) {
        let parent = self.at_depth(depth);
        if let Some(log) = self.rays.as_mut() {
            log.pruned.push(PrunedNote {
                parent,
                kind,
                weight,
                reason,
            });
        }
    }

    /// Adds what another log counted (not its rays).
    #[inline]
    pub fn add_counts(&mut self, other: &TraceLog) {
        self.counts.add(&other.counts);
        self.max_depth_reached = self.max_depth_reached.max(other.max_depth_reached);
    }
}

/// A probe pixel's log together with what it came to.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelLog {
    pub x: u32,
    pub y: u32,
    pub samples: u32,
    /// The pixel's linear colour (the mean of its samples).
    pub color: Vec3,
    pub log: RayLog,
}
