//! The queries the course functions make, as the tracer makes them: the scene's hits
//! ([`Scene::closest_hit`](crate::scene::Scene::closest_hit),
//! [`Scene::any_hit`](crate::scene::Scene::any_hit)), each ray counted by kind and, for a
//! probe pixel, kept in the ray log; and the points the lights light a hit from
//! ([`LightPoints`]), noted there too. This is where rays are counted and logged, so the
//! course's `trace`, `direct_illumination` and `in_shadow` hold no logging call.

use glam::Vec3;

use crate::intersection::{Hit, Shape};
use crate::light::{LightPoint, LightPoints};
use crate::ray::{Branch, Ray, TRange};
use crate::scene::Scene;
use crate::tally::Tally;
use crate::tracer::Tracer;

/// Shadow rays blocked by the very surface they leave, where that cannot really happen:
/// shadow acne (chapter 4). The summary counts the pixels with at least one.
pub static ACNE: Tally = Tally {
    name: "acne",
    what: "shadow rays blocked by the surface they leave",
    slot: 0,
};

impl Tracer<'_> {
    /// The first hit along `ray` with `t` in `range` (the scene's closest-hit query), the
    /// ray counted as `branch` says (its kind, depth and weight) and, for a probe pixel,
    /// logged under its parent with what it hit.
    #[inline]
    pub fn first_hit(&mut self, ray: &Ray, range: TRange, branch: Branch) -> Option<Hit> {
        let hit = self.scene.closest_hit(ray, range);
        self.log.ray(branch, ray, range, hit.as_ref());
        hit
    }

    /// [`Tracer::first_hit`] with a closest-hit query of the chapter's own (chapter 11's
    /// card counts a sphere only from outside), counted and logged the same way.
    #[inline]
    pub fn first_hit_by(
        &mut self,
        (ray, range, branch): (&Ray, TRange, Branch),
        query: impl FnOnce(&Scene, &Ray, TRange) -> Option<Hit>,
    ) -> Option<Hit> {
        let hit = query(self.scene, ray, range);
        self.log.ray(branch, ray, range, hit.as_ref());
        hit
    }

    /// Whether the depth rule (chapter 5) or the weight rule (chapter 7) stops the ray on
    /// branch `child`, spawned from the ray on `parent`
    /// ([`TraceSettings::stops`](crate::tracer::TraceSettings::stops)); for a probe pixel, a
    /// stopped ray is noted in the ray log with the rule that stopped it.
    #[inline]
    pub fn stopped(&mut self, parent: Branch, child: Branch) -> bool {
        match self.settings.stops(parent.depth, child.weight) {
            Some(rule) => {
                self.log
                    .pruned(parent.depth, child.kind, child.weight, rule);
                true
            }
            None => false,
        }
    }

    /// The first hit of a primary ray (`t > 0`): where chapters 2 to 4's `trace()` starts.
    pub fn primary_hit(&mut self, ray: &Ray) -> Option<Hit> {
        self.first_hit(ray, TRange::FORWARD, Branch::PRIMARY)
    }

    /// Which object, if any, blocks the shadow ray `ray` (hits count in `range`) from `hit`
    /// to the light at `light`, and at what `t`: the scene's any-hit query (the first
    /// blocker found will do), the ray counted and, for a probe pixel, logged under the ray
    /// whose hit it leaves, with the light's note marked shadowed when it is blocked.
    ///
    /// A shadow ray blocked by the very object it starts on is
    /// counted as *acne* ([`ACNE`]) when that cannot really happen: a line
    /// meets a plane (or a triangle) only once, and a ray leaving the *outside* of a sphere (a front-face
    /// hit) cannot meet the sphere again. From the inside of a sphere (a back-face hit,
    /// inside glass) the far wall really can be in the way, so that is not counted.
    #[inline]
    pub fn shadow_blocker(
        &mut self,
        hit: &Hit,
        light: Vec3,
        ray: &Ray,
        range: TRange,
    ) -> Option<(usize, f32)> {
        let blocker = self.scene.any_hit(ray, range);
        // Whether the ray's own surface is in its way, asked of that surface itself: which
        // blocker `any_hit` reports first depends on the order it tries objects in (a
        // BVH's differs from the list's), and the acne count must not.
        // (A ray that heads into its own surface, as a shadow ray from a smooth triangle
        // can, towards a light the shading normal faces and the surface does not, really
        // is blocked by it: not acne.)
        if let Some((blocker, _)) = blocker {
            let own = &self.scene.objects()[hit.object].shape();
            let outward = if hit.front_face {
                hit.geometric
            } else {
                -hit.geometric
            };
            let impossible = ray.dir().dot(outward) > 0.0
                && match own {
                    Shape::Plane(_) | Shape::Triangle(_) => true,
                    Shape::Sphere(_) => hit.front_face,
                };
            let formula = self.scene.sphere_formula;
            // When the blocker found is the surface itself, that is the answer already.
            let self_hit =
                impossible && (blocker == hit.object || own.hit_t(ray, range, formula).is_some());
            ACNE.add(u64::from(self_hit));
        }
        let scene = self.scene;
        self.log
            .shadow_ray((ray, range, light), blocker, |object, t| {
                scene.hit_on(ray, object, t)
            });
        blocker
    }
}

impl<'s> Tracer<'s> {
    /// The points of every light that light `hit`, each with its share of its light
    /// ([`LightPoints`]). None for a surface the lights cannot change (no diffuse term and
    /// no highlight: chapter 9's lamps, which shine by themselves), so it casts no shadow
    /// ray. For a probe pixel, the ray log notes each point here (what `--explain` and the
    /// diagrams show of the lights at a hit).
    pub fn light_points(&mut self, hit: &Hit) -> LightPoints<'s> {
        let m = &self.scene.objects()[hit.object].material;
        let lit = m.diffuse != 0.0 || m.specular != 0.0;
        let lights = if lit { &self.scene.lights[..] } else { &[] };
        let sampling = (self.settings.sampling, self.sample());
        let points = LightPoints::new(lights, sampling, self.settings.light_samples, hit.point);
        if self.log.rays.is_some() {
            for point in points.clone() {
                self.note_light_point(hit, &point);
            }
        }
        points
    }

    /// One point of light `index` placed by `u ∈ [0, 1)²` rather than by the render's
    /// sampler (chapter 11's card draws its own numbers), with the whole of the light's
    /// colour; noted in the ray log like [`Tracer::light_points`]' points.
    pub fn light_point_at(&mut self, hit: &Hit, index: usize, u: glam::DVec2) -> LightPoint {
        let light = self.scene.lights[index];
        let point = LightPoint {
            position: light.point(hit.point, u),
            share: light.color(),
            light: index,
            sample: 0,
        };
        self.note_light_point(hit, &point);
        point
    }

    /// Notes `point` at `hit` in the ray log (a probe pixel's; nothing otherwise).
    #[inline]
    fn note_light_point(&mut self, hit: &Hit, point: &LightPoint) {
        let at = (point.position, point.share);
        self.log.light_point(hit, at, (point.light, point.sample));
    }
}
