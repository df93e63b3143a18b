//! What lights the scene: the lights, and the sky a ray sees when it hits nothing.

use glam::Vec3;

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
