//! What the lights did at a probe pixel's hits: one note per light point, made where the
//! course functions ask for the points ([`Tracer::light_points`](crate::tracer::Tracer::light_points)),
//! marked by the shadow query, and given its terms by the chapter's lighting model once the
//! pixel is done.

use glam::Vec3;

use super::{RayLog, TraceLog};
use crate::intersection::Hit;
use crate::scene::Scene;

/// What one point of one light did at one hit (chapter 3): noted when the course function
/// asks for the hit's light points ([`Tracer::light_points`](crate::tracer::Tracer::light_points)),
/// marked shadowed when its shadow ray is blocked, and given its terms by the chapter's
/// lighting model ([`Shade`]) when the probe pixel is done.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightNote {
    /// Log index of the ray whose hit was lit.
    pub ray: Option<usize>,
    /// Index of the light in `Scene::lights`.
    pub light: usize,
    /// Which of the light's points (chapter 10's area lights; 0 for a point light).
    pub light_sample: u32,
    /// The light point's position and share of the light's colour.
    pub target: Vec3,
    pub share: Vec3,
    pub point: Vec3,
    /// Unit normal, turned towards the viewer.
    pub normal: Vec3,
    /// Unit vector towards the eye (or the ray's origin).
    pub view: Vec3,
    /// Unit vector towards the light.
    pub to_light: Vec3,
    pub n_dot_l: f32,
    /// The terms the chapter's lighting model gives (see [`Terms`]).
    pub r_dot_v: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
    pub shadowed: bool,
}

/// A light point's terms at a hit, as a chapter's lighting model gives them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Terms {
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// The cosine the highlight is raised from (0 where the model computed none).
    pub r_dot_v: f32,
}

/// A chapter's lighting model as the log reads it: the terms of one noted light point at
/// `hit` (a hit of the ray the note hangs under), with the note's `shadowed` already known.
/// The course function computes the same terms with the same functions; this is how the
/// diagrams and `--explain` get them without a logging call in the course function.
pub type Shade = fn(&Scene, &Hit, &LightNote) -> Terms;

impl RayLog {
    /// Gives every light note its terms, by the chapter's lighting model `shade`: once the
    /// pixel is done, when every note knows whether it was in shadow.
    pub fn shade_notes(&mut self, scene: &Scene, shade: Shade) {
        for note in &mut self.lights {
            let hit = note.ray.and_then(|ray| self.nodes[ray].hit.as_ref());
            if let Some(hit) = hit {
                let terms = shade(scene, hit, note);
                note.diffuse = terms.diffuse;
                note.specular = terms.specular;
                note.r_dot_v = terms.r_dot_v;
            }
        }
    }
}

impl TraceLog {
    /// Notes light point `point` at `hit`, the hit of the ray being worked on, when
    /// logging: the direction to it and `n·l` with the normal facing the ray. Its terms
    /// come when the pixel is done ([`RayLog::shade_notes`]).
    /// `point` is the light point's position and share, and which point of which light it
    /// is (`light`, `sample`).
    pub(crate) fn light_point(
        &mut self,
        hit: &Hit,
        point: (Vec3, Vec3),
        (light, sample): (usize, u32),
    ) {
        let ray = self.path.last().copied();
        let Some(log) = self.rays.as_mut() else {
            return;
        };
        let view = ray.map_or(Vec3::ZERO, |r| -log.nodes[r].ray.dir());
        let normal = hit.facing_normal();
        let (target, share) = point;
        let to_light = (target - hit.point).normalize();
        log.lights.push(LightNote {
            ray,
            light,
            light_sample: sample,
            target,
            share,
            point: hit.point,
            normal,
            view,
            to_light,
            n_dot_l: normal.dot(to_light),
            r_dot_v: 0.0,
            diffuse: Vec3::ZERO,
            specular: Vec3::ZERO,
            shadowed: false,
        });
    }

    /// Marks the first note of the hit being worked on that aims at `target` and is not yet
    /// marked: its shadow ray was blocked.
    pub(super) fn mark_shadowed(&mut self, target: Vec3) {
        let ray = self.path.last().copied();
        let Some(log) = self.rays.as_mut() else {
            return;
        };
        let note = (log.lights.iter_mut().rev())
            .take_while(|n| n.ray == ray)
            .filter(|n| n.target == target && !n.shadowed)
            .last();
        if let Some(note) = note {
            note.shadowed = true;
        }
    }
}
