//! Rays `r(t) = o + t·d` and the open interval of `t` in which a hit counts.

use glam::Vec3;

/// A ray `r(t) = origin + t·dir`.
///
/// `dir` must have unit length: the intersection routines rely on it (the stable sphere
/// test sets `a = d·d = 1`). Build rays with [`Ray::new`], which normalises, when the
/// direction is not already unit length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
}

impl Ray {
    /// A ray from `origin` along `direction`, normalised here. A zero or non-finite direction
    /// gives a non-finite `dir`, which every intersection routine reports as a miss.
    pub fn new(origin: Vec3, direction: Vec3) -> Ray {
        Ray {
            origin,
            dir: direction.normalize(),
        }
    }

    /// The point `o + t·d`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + t * self.dir
    }
}

/// Why a ray was traced. The summary counts rays by kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RayKind {
    /// From the eye through a pixel.
    Primary,
    /// From a surface point towards a light (chapter 4).
    Shadow,
    /// Mirror reflection (chapter 5).
    Reflection,
    /// Refraction into or out of a transparent solid (chapter 6).
    Refraction,
}

impl RayKind {
    pub fn name(self) -> &'static str {
        match self {
            RayKind::Primary => "primary",
            RayKind::Shadow => "shadow",
            RayKind::Reflection => "reflection",
            RayKind::Refraction => "refraction",
        }
    }
}

/// The open interval `(min, max)` of ray parameters in which a hit counts.
///
/// Both ends are excluded. The test is written `t > min && t < max`, so a `NaN` parameter is
/// never inside, and `t = ±∞` is never inside either when `max` is `f32::INFINITY`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TRange {
    pub min: f32,
    pub max: f32,
}

impl TRange {
    /// `(0, ∞)`: everything in front of the ray's origin. Primary rays use this.
    pub const FORWARD: TRange = TRange {
        min: 0.0,
        max: f32::INFINITY,
    };

    pub fn new(min: f32, max: f32) -> TRange {
        TRange { min, max }
    }

    /// Is `t` strictly inside `(min, max)`? `NaN` is not.
    pub fn surrounds(&self, t: f32) -> bool {
        t > self.min && t < self.max
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_is_never_inside_a_range() {
        assert!(!TRange::FORWARD.surrounds(f32::NAN));
        assert!(!TRange::FORWARD.surrounds(f32::INFINITY));
        assert!(!TRange::FORWARD.surrounds(0.0), "the range is open at 0");
        assert!(TRange::FORWARD.surrounds(f32::MIN_POSITIVE));
    }

    #[test]
    fn ray_new_normalises_the_direction() {
        let r = Ray::new(Vec3::ZERO, Vec3::new(0.0, 3.0, 4.0));
        assert!((r.dir.length() - 1.0).abs() < 1e-7);
        assert_eq!(r.at(5.0), Vec3::new(0.0, 3.0, 4.0));
    }
}
