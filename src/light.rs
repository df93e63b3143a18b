//! What lights the scene: the lights, and the sky a ray sees when it hits nothing.

use glam::Vec3;

/// The closed set of lights. Chapter 10 adds area lights; until then a light is a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    Point(PointLight),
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
    /// Where shadow rays aim and `l` points: the point light's position.
    pub fn position(&self) -> Vec3 {
        match self {
            Light::Point(p) => p.position,
        }
    }

    /// The light's linear RGB intensity.
    pub fn color(&self) -> Vec3 {
        match self {
            Light::Point(p) => p.color,
        }
    }
}

/// What a ray that hits nothing sees. The closed set of skies: one colour everywhere for
/// now; the business card of chapter 11 needs one that depends on the direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sky {
    /// The same linear RGB in every direction.
    Uniform(Vec3),
}

impl Sky {
    /// The linear RGB seen along the unit direction `dir`.
    pub fn color(&self, dir: Vec3) -> Vec3 {
        let _ = dir;
        match self {
            Sky::Uniform(c) => *c,
        }
    }
}

/// Refuses a light the tracer cannot use: a position that is not finite, a colour that is
/// not finite and non-negative.
pub(crate) fn check(light: &Light) -> Result<(), String> {
    let (p, c) = (light.position(), light.color());
    if !p.is_finite() {
        return Err(format!("the position {p} is not finite"));
    }
    if !(c.is_finite() && c.min_element() >= 0.0) {
        return Err(format!("the colour {c} is not finite and non-negative"));
    }
    Ok(())
}
