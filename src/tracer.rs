//! The tracer: the scene, the knobs, and the log, carried together so that the course's
//! functions take only what the course's pseudo-code takes.
//!
//! `trace(ray, depth)`, `directIllumination(hit)`, `inShadow(hit, light)`: in the course
//! these read the scene from the surrounding program. Here they are methods of a [`Tracer`],
//! which holds the [`Scene`], the [`TraceSettings`] and the [`TraceLog`] in which every ray
//! is counted (and, for a probe pixel, kept for the diagrams). They are defined in the
//! chapter's module that teaches each one:
//!
//! | method | module | chapter |
//! |---|---|---|
//! | [`Tracer::trace_direction`] | here | ch01 |
//! | [`Tracer::trace_first_hit`] | here | ch02 |
//! | [`Tracer::direct_illumination`], [`Tracer::trace_local`] | [`crate::shading`] | ch03, ch04 |
//! | [`Tracer::in_shadow`] | [`crate::shadows`] | ch04 |
//! | [`Tracer::trace`] | [`crate::reflection`] | ch05–ch07 |
//!
//! A tracer is cheap to make (a reference and a few numbers): the render loop makes one for
//! each row, and one that logs every ray for each probe pixel.

use glam::Vec3;

use crate::bvh::BvhKind;
use crate::offset::OffsetPolicy;
pub use crate::ray::Branch;
use crate::ray::{Ray, TRange};
use crate::raylog::{Pruned, Shade, TraceLog};
use crate::refraction::Fresnel;
use crate::sampling::{SampleIndex, Sampling};
use crate::scene::Scene;

/// The scene, the knobs, and the log: everything the course's functions need besides their
/// own arguments.
#[derive(Clone, Debug)]
pub struct Tracer<'s> {
    pub scene: &'s Scene,
    pub settings: TraceSettings,
    pub log: TraceLog,
    /// The chapter's lighting model as the ray log reads it: how a probe pixel's light
    /// notes get their terms ([`Shade`]). The runner sets the chapter's
    /// ([`Own::shade`](crate::own::Own::shade): Phong's unless the chapter lights its own
    /// way); `None` leaves the terms at zero.
    pub shade: Option<Shade>,
    /// Which sample of which pixel is being traced: what chapter 10's area lights draw
    /// their points from, and what the log numbers each primary ray by. Private: only
    /// [`Tracer::set_sample`] changes it, and it changes both, so the two cannot disagree.
    sample: SampleIndex,
}

/// The deepest recursion a tracer is ever asked for (`--max-depth` accepts up to it); a
/// chapter whose tracer has no limit (chapter 11's card) uses it as its depth.
pub const MAX_DEPTH: u32 = 1000;

impl<'s> Tracer<'s> {
    /// A tracer that counts its rays but keeps none.
    pub fn new(scene: &'s Scene, settings: TraceSettings) -> Tracer<'s> {
        Tracer {
            scene,
            settings,
            log: TraceLog::counting(),
            shade: None,
            sample: SampleIndex::FIRST,
        }
    }

    /// A tracer that keeps every ray it traces (for `--explain` and the diagrams).
    pub fn logging(scene: &'s Scene, settings: TraceSettings) -> Tracer<'s> {
        Tracer {
            scene,
            settings,
            log: TraceLog::logging(),
            shade: None,
            sample: SampleIndex::FIRST,
        }
    }

    /// Which sample of which pixel is being traced.
    pub fn sample(&self) -> SampleIndex {
        self.sample
    }

    /// Starts sample `s`: what every pixel loop (the plain mean, adaptive supersampling,
    /// the card's own pixel) calls before it traces a primary ray.
    pub fn set_sample(&mut self, s: SampleIndex) {
        self.sample = s;
        self.log.sample = s.k;
    }

    /// The same scene and settings with a fresh log, logging or not.
    pub fn fresh(&self, logging: bool) -> Tracer<'s> {
        let mut fresh = if logging {
            Tracer::logging(self.scene, self.settings)
        } else {
            Tracer::new(self.scene, self.settings)
        };
        fresh.shade = self.shade;
        fresh
    }

    /// The rays this tracer kept (a logging tracer's), their light notes given their terms
    /// by the chapter's lighting model; `None` for a tracer that only counts.
    pub fn take_rays(&mut self) -> Option<crate::raylog::RayLog> {
        let mut rays = self.log.rays.take()?;
        if let Some(shade) = self.shade {
            rays.shade_notes(self.scene, shade);
        }
        Some(rays)
    }

    // ANCHOR: trace_direction
    /// Chapter 1's `trace()`: there is nothing to hit yet, so a ray's colour is its
    /// direction, `(d + 1) / 2` per channel, with a darker line every 10° of elevation and
    /// of azimuth (the angle around `+y`, 0 along `−z`) so that the perspective shows.
    pub fn trace_direction(&mut self, ray: &Ray) -> Vec3 {
        self.log.ray(Branch::PRIMARY, ray, TRange::FORWARD, None);
        let d = ray.dir();
        let color = (d + Vec3::ONE) * 0.5;
        let elevation = d.y.clamp(-1.0, 1.0).asin().to_degrees();
        let azimuth = d.x.atan2(-d.z).to_degrees();
        let on_line =
            |angle: f32| (angle - (angle / 10.0).round() * 10.0).abs() < GRID_LINE_HALF_WIDTH;
        if on_line(elevation) || on_line(azimuth) {
            color * 0.35
        } else {
            color
        }
    }
    // ANCHOR_END: trace_direction

    // ANCHOR: trace_first_hit
    /// Chapter 2's `trace()`: follow a primary ray to its first hit and show *which object*
    /// it hit and *how the surface faces the eye*: the object's colour, darkened by the
    /// cosine between the normal and the ray (`|n·d|`, 1 where the surface faces the eye, 0
    /// at the silhouette). A ray that hits nothing gets the sky.
    pub fn trace_first_hit(&mut self, ray: &Ray) -> Vec3 {
        match self.primary_hit(ray) {
            Some(hit) => {
                let facing = ray.dir().dot(hit.normal).abs();
                self.scene.objects()[hit.object].material.color * (0.25 + 0.75 * facing)
            }
            None => self.scene.sky.color(ray.dir()),
        }
    }
    // ANCHOR_END: trace_first_hit
}

/// Half the width of chapter 1's 10° grid lines, in degrees (about one pixel at 640×480).
const GRID_LINE_HALF_WIDTH: f32 = 0.1;

/// The knobs of the tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    /// Where rays spawned from a surface start (chapter 4); the error bound by default.
    pub offset: OffsetPolicy,
    /// Shadow rays: off in chapter 3, on from chapter 4 (the default).
    pub shadows: bool,
    /// The deepest ray: 0 traces primary rays only, `N` allows `N` bounces (chapter 5).
    pub max_depth: u32,
    /// How reflected and refracted light are split at glass (chapter 6).
    pub fresnel: Fresnel,
    /// Stop a branch when its weight (largest channel) falls below this; 0 = never
    /// (chapter 7).
    pub min_weight: f32,
    /// Spawn no ray a material gives no weight to. Always on, except in chapter 7, which
    /// turns it off to measure what it saves.
    pub material_stop: bool,
    /// Chapter 8: the tree the scene's objects are put in before rendering; `None` puts
    /// them in none and tests every object (chapters 1–7).
    pub bvh: Option<BvhKind>,
    /// Chapter 10: where primary rays go (sampler, seed, lens; R2 through a pinhole
    /// before), and how many points of each area light a hit is lit from.
    pub sampling: Sampling,
    pub light_samples: u32,
}

impl TraceSettings {
    /// Error-bound offsets, shadows, depth 3 (the course's "often enough"), exact Fresnel,
    /// no weight rule.
    pub const DEFAULT: TraceSettings = TraceSettings {
        offset: OffsetPolicy::ErrorBound,
        shadows: true,
        max_depth: 3,
        fresnel: Fresnel::Exact,
        min_weight: 0.0,
        material_stop: true,
        bvh: None,
        sampling: Sampling::PINHOLE,
        light_samples: 1,
    };

    // ANCHOR: stops
    /// The depth rule (chapter 5) and the weight rule (chapter 7) for a ray that would have
    /// `weight` and be spawned from a ray at `depth`: `Some(rule)` when one of them stops
    /// it. A weight limit of 0 turns the weight rule off (chapters 5 and 6 run without it).
    pub fn stops(&self, depth: u32, weight: Vec3) -> Option<Pruned> {
        if self.too_deep(depth) {
            Some(Pruned::Depth)
        } else if self.min_weight > 0.0 && self.too_light(weight) {
            Some(Pruned::Weight)
        } else {
            None
        }
    }

    /// Chapter 5's fixed depth: a ray spawned from a ray at `depth` would be deeper than
    /// `max_depth` allows (the primary ray is depth 0, so depth N allows N bounces).
    pub fn too_deep(&self, depth: u32) -> bool {
        depth >= self.max_depth
    }

    /// Chapter 7's weight rule: a ray of `weight` (the product of the `k`s from the eye)
    /// can change the pixel too little to be worth tracing — its largest channel is below
    /// `min_weight`.
    pub fn too_light(&self, weight: Vec3) -> bool {
        weight.max_element() < self.min_weight
    }
    // ANCHOR_END: stops

    /// Whether the tracer can run with these settings, which are public fields and may
    /// have been set to anything: a lens it can trace ([`crate::sampling::Lens::check`]), at
    /// least one point per area light, a weight limit from 0 to 1, a depth of at most [`MAX_DEPTH`].
    /// The reasons, one line, when not. The chapter runner checks here, beside
    /// [`Scene::check`](crate::scene::Scene::check), and the command line only reports what
    /// this says.
    pub fn check(&self) -> Result<(), String> {
        let mut reasons = Vec::new();
        if let Err(e) = self.sampling.lens.check() {
            reasons.push(e);
        }
        if self.light_samples == 0 {
            reasons.push("0 light samples: an area light needs at least one point".into());
        }
        if !(0.0..=1.0).contains(&self.min_weight) {
            reasons.push(format!(
                "the weight limit {} is not a number from 0 to 1",
                self.min_weight
            ));
        }
        if self.max_depth > MAX_DEPTH {
            reasons.push(format!(
                "the depth {} is past the deepest the tracer allows, {MAX_DEPTH}",
                self.max_depth
            ));
        }
        if reasons.is_empty() {
            Ok(())
        } else {
            Err(reasons.join("; "))
        }
    }
}

impl Default for TraceSettings {
    fn default() -> Self {
        TraceSettings::DEFAULT
    }
}
