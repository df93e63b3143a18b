//! What lights the scene: the lights, the points each lights a hit from, and the sky a ray
//! sees when it hits nothing.
//!
//! A light answers for itself: [`Tracer::light_points`](crate::tracer::Tracer::light_points) gives the points of every light
//! that light a hit, each with its share of its light's colour (a point light: its one
//! point and its whole colour; an area light, chapter 10: its samples, each with
//! `colour / samples`). So the course's `direct_illumination` loops over points and knows
//! no kind of light. The same call is where the ray log notes what each point did at a
//! probe pixel's hit, so no course function holds a logging call.

use glam::Vec3;

use crate::sampling::{SampleIndex, Sampling};

/// The closed set of lights: a point, and from chapter 10 two area lights, a ball and a
/// rectangle, which light a hit from many points and so cast soft shadows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    Point(PointLight),
    Sphere(SphereLight),
    Rect(RectLight),
}

/// A glowing ball of `radius` around `center` (chapter 10). It is not an object: rays do not
/// hit it, only shadow rays aim at it. Radius 0 is a point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereLight {
    pub center: Vec3,
    pub radius: f32,
    pub color: Vec3,
}

/// A glowing rectangle (chapter 10): the corner `corner` and the two edges `u`, `v` from it,
/// lit on both sides. Zero edges make it a point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RectLight {
    pub corner: Vec3,
    pub u: Vec3,
    pub v: Vec3,
    pub color: Vec3,
}

/// A point light: it shines equally in all directions, with no fall-off with distance (as
/// the course's model has it), in the colour and intensity `color`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    pub position: Vec3,
    /// Linear RGB intensity; may exceed 1.
    pub color: Vec3,
}

impl Light {
    /// Where shadow rays aim and `l` points for a point light; an area light's centre.
    pub fn position(&self) -> Vec3 {
        match self {
            Light::Point(p) => p.position,
            Light::Sphere(s) => s.center,
            Light::Rect(r) => r.corner + 0.5 * (r.u + r.v),
        }
    }

    /// The light's linear RGB intensity (an area light's in all: each of its points gives
    /// its share).
    pub fn color(&self) -> Vec3 {
        match self {
            Light::Point(p) => p.color,
            Light::Sphere(s) => s.color,
            Light::Rect(r) => r.color,
        }
    }

    /// Whether the light has an area to sample: a ball of radius 0 or a rectangle with a
    /// zero edge is a point.
    pub fn has_area(&self) -> bool {
        match self {
            Light::Point(_) => false,
            Light::Sphere(s) => s.radius > 0.0,
            Light::Rect(r) => r.u.cross(r.v) != Vec3::ZERO,
        }
    }

    // ANCHOR: light_point
    /// The point of the light that sample `u ∈ [0, 1)²` stands for, seen from `from`: on a
    /// ball, a point of the disk through its centre, of its radius, facing `from`, spread
    /// evenly over that disk (an approximation of the ball's outline as `from` sees it: at
    /// distance D the ball subtends asin(R/D), the disk atan(R/D), 30° against 26.6° at
    /// D = 2R, within 1 % beyond D = 7R); on a rectangle, `corner + u.x·u + u.y·v`.
    pub fn point(&self, from: Vec3, u: glam::DVec2) -> Vec3 {
        match self {
            Light::Point(p) => p.position,
            Light::Sphere(s) => {
                let axis = (s.center - from).normalize_or(Vec3::Y);
                let (a, b) = axis.any_orthonormal_pair();
                let d = crate::random::concentric_disk(u) * f64::from(s.radius);
                s.center + d.x as f32 * a + d.y as f32 * b
            }
            Light::Rect(r) => r.corner + u.x as f32 * r.u + u.y as f32 * r.v,
        }
    }
    // ANCHOR_END: light_point
}

/// One point a hit is lit from: where it is, how much light it sends (its share of its
/// light's colour), and which point of which light it is (for the ray log and `--explain`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightPoint {
    /// Where shadow rays aim, and `l` points.
    pub position: Vec3,
    /// Linear RGB: the light's colour, divided among its points.
    pub share: Vec3,
    /// The light's index in `Scene::lights`.
    pub light: usize,
    /// Which of the light's points (0 for a point light).
    pub sample: u32,
}

/// The points of every light of a scene that light one hit, light by light: what
/// [`Tracer::light_points`](crate::tracer::Tracer::light_points) returns. It borrows the scene only, so the loop over it may
/// call the tracer (`in_shadow`).
#[derive(Clone, Debug)]
pub struct LightPoints<'s> {
    lights: &'s [Light],
    sampling: Sampling,
    sample: SampleIndex,
    light_samples: u32,
    from: Vec3,
    /// The light and the point of it that come next.
    light: usize,
    point: u32,
}

impl<'s> LightPoints<'s> {
    /// The points of `lights` that light the point `from`: `light_samples` points of each
    /// area light, placed by `sampling` for `sample` of its pixel; one of each point light.
    pub fn new(
        lights: &'s [Light],
        (sampling, sample): (Sampling, SampleIndex),
        light_samples: u32,
        from: Vec3,
    ) -> LightPoints<'s> {
        LightPoints {
            lights,
            sampling,
            sample,
            light_samples,
            from,
            light: 0,
            point: 0,
        }
    }
}

impl Iterator for LightPoints<'_> {
    type Item = LightPoint;

    #[inline]
    fn next(&mut self) -> Option<LightPoint> {
        loop {
            let light = self.lights.get(self.light)?;
            let samples = points_of(light, self.light_samples);
            if self.point < samples {
                let sample = self.point;
                self.point += 1;
                return Some(self.point_of(light, sample, samples));
            }
            (self.light, self.point) = (self.light + 1, 0);
        }
    }
}

impl LightPoints<'_> {
    /// Point `sample` of `samples` of the current light: a point light's position and its
    /// whole colour; an area light's point placed by the render's sampler, with its share.
    #[inline]
    fn point_of(&self, light: &Light, sample: u32, samples: u32) -> LightPoint {
        let (position, share) = match light {
            Light::Point(p) => (p.position, p.color),
            _ => (
                self.area_point(light, sample, samples),
                light.color() / samples as f32,
            ),
        };
        LightPoint {
            position,
            share,
            light: self.light,
            sample,
        }
    }

    // ANCHOR: area_point
    /// Point `sample` of `samples` of an area light, seen from the hit (kept out of line:
    /// point lights, all of chapters 3–9's, never call it): placed by the render's sampler,
    /// in the dimension of that light, among the `n × samples` points of the pixel's `n`
    /// samples (so the light's points are spread over the pixel's rays too).
    #[inline(never)]
    fn area_point(&self, light: &Light, sample: u32, samples: u32) -> Vec3 {
        if samples == 1 && !light.has_area() {
            return light.position();
        }
        let s = SampleIndex {
            k: self.sample.k * samples + sample,
            n: self.sample.n * samples,
            ..self.sample
        };
        let u = self.sampling.sampler.point(s, 2 + self.light as u32);
        light.point(self.from, u)
    }
    // ANCHOR_END: area_point
}

/// How many points of `light` a hit is lit from: `light_samples` for an area light, one
/// for a point light (or an area light of no area, which is a point).
pub fn points_of(light: &Light, light_samples: u32) -> u32 {
    if light.has_area() {
        light_samples.max(1)
    } else {
        1
    }
}

/// What a ray that hits nothing sees. The closed set of skies: one colour everywhere, and
/// the business card's (chapter 11), which fades from the horizon up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sky {
    /// The same linear RGB in every direction.
    Uniform(Vec3),
    /// `color · (1 − d·up)^power`: `color` at the horizon, fading to black straight up.
    Fade { color: Vec3, up: Vec3, power: i32 },
}

impl Sky {
    /// The linear RGB seen along the unit direction `dir`.
    pub fn color(&self, dir: Vec3) -> Vec3 {
        match self {
            Sky::Uniform(c) => *c,
            Sky::Fade { color, up, power } => *color * (1.0 - dir.dot(*up)).powi(*power),
        }
    }
}

/// Refuses a light the tracer cannot use: a position, radius or edge that is not finite, a
/// negative radius, a colour that is not finite and non-negative.
pub(crate) fn check(light: &Light) -> Result<(), String> {
    let (p, c) = (light.position(), light.color());
    if !p.is_finite() {
        return Err(format!("the position {p} is not finite"));
    }
    match light {
        Light::Sphere(s) if !(s.radius >= 0.0 && s.radius.is_finite()) => {
            return Err(format!(
                "the radius {} is not finite and non-negative",
                s.radius
            ));
        }
        Light::Rect(r) if !(r.u.is_finite() && r.v.is_finite()) => {
            return Err("an edge is not finite".to_string());
        }
        _ => {}
    }
    if !(c.is_finite() && c.min_element() >= 0.0) {
        return Err(format!("the colour {c} is not finite and non-negative"));
    }
    Ok(())
}
