//! Rays `r(t) = o + t·d` and the open interval of `t` in which a hit counts.

use glam::Vec3;

/// A ray `r(t) = origin + t·dir`.
///
/// `dir` has unit length and both are finite: the intersection routines rely on it (the
/// stable sphere test sets `a = d·d = 1`). The fields are private, so a ray is built only
/// by [`Ray::new`], which checks and normalises, or by [`Ray::from_unit`], for a direction
/// the tracer already knows to be unit length (a reflection, a refraction).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    origin: Vec3,
    /// Unit direction.
    dir: Vec3,
}

/// Why a ray or a shape could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GeometryError {
    /// A point (a ray's origin, a sphere's centre, a point on a plane) is not finite.
    PointNotFinite,
    /// A direction (a ray's, a plane's normal) is zero, too small to normalise accurately
    /// (below `f32::MIN_POSITIVE` in every component), or not finite.
    BadDirection,
    /// A sphere's radius is not a positive finite number, or its square over- or underflows.
    BadRadius(f32),
    /// A sphere's radius is below the spacing of `f32` numbers at its centre, so that its
    /// surface cannot be told from its centre.
    RadiusBelowSpacing { radius: f32, spacing: f32 },
    /// A range of `t` with a NaN end or nothing inside (`min ≥ max`).
    BadRange { min: f32, max: f32 },
    /// A triangle's corners are on one line (or one point): it has no area and no normal.
    NoArea,
    /// A triangle's corners are finite but an edge between them is not: `f32` cannot hold
    /// the difference of two corners (near ±3.4e38).
    EdgeTooLong,
}

impl std::fmt::Display for GeometryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GeometryError::PointNotFinite => write!(f, "a point is not finite"),
            GeometryError::BadDirection => write!(
                f,
                "a direction is zero, too small to normalise, or not finite"
            ),
            GeometryError::BadRadius(r) => write!(
                f,
                "the radius {r} is not a positive number whose square f32 can hold (1.1e-19 to 1.8e19)"
            ),
            GeometryError::NoArea => write!(f, "the triangle's corners are on one line"),
            GeometryError::BadRange { min, max } => write!(
                f,
                "the range ({min}, {max}) of t has a NaN end or nothing in it"
            ),
            GeometryError::EdgeTooLong => write!(
                f,
                "an edge of the triangle is longer than f32 can hold (about 3.4e38)"
            ),
            GeometryError::RadiusBelowSpacing { radius, spacing } => write!(
                f,
                "the radius {radius} is below the spacing of f32 numbers at the centre ({spacing}): \
                 move the sphere nearer the origin or make it larger"
            ),
        }
    }
}

impl std::error::Error for GeometryError {}

/// `v` scaled to unit length, or `None` when it has no direction: zero, every component
/// below `f32::MIN_POSITIVE` (too few bits left to normalise accurately), or not finite.
///
/// Where `|v|²` would overflow (a finite `v` longer than about 1.8e19) or underflow (shorter
/// than about 1e-19), `v` is first divided by its largest component: unscaled, both give a
/// zero or NaN direction, or one that is not of unit length.
pub fn unit(v: Vec3) -> Option<Vec3> {
    if !v.is_finite() {
        return None;
    }
    // The usual case, |v|² a normal f32: plain normalisation (so that ordinary directions
    // come out bit for bit as `normalize` gives them).
    let length_squared = v.length_squared();
    if (f32::MIN_POSITIVE..f32::INFINITY).contains(&length_squared) {
        return Some(v.normalize());
    }
    let largest = v.abs().max_element();
    if !(largest >= f32::MIN_POSITIVE && largest.is_finite()) {
        return None;
    }
    let scaled = v / largest;
    Some(scaled / scaled.length())
}

impl Ray {
    /// A ray from `origin` along `direction`, normalised here ([`unit()`]); refused when the
    /// origin is not finite or the direction has none.
    pub fn new(origin: Vec3, direction: Vec3) -> Result<Ray, GeometryError> {
        if !origin.is_finite() {
            return Err(GeometryError::PointNotFinite);
        }
        let dir = unit(direction).ok_or(GeometryError::BadDirection)?;
        Ok(Ray { origin, dir })
    }

    /// A ray from `origin` along `dir`, which the caller knows to be of unit length (to
    /// rounding): a direction the tracer computed from unit vectors, or one [`unit()`]
    /// returned. Debug builds check it; [`Ray::new`] is the checked way.
    #[inline]
    pub fn from_unit(origin: Vec3, dir: Vec3) -> Ray {
        // A NaN, infinite or zero direction (what arithmetic on bad input gives) is let
        // through: every routine must answer it with no hit, never a NaN one. A finite one
        // of another length is a mistake of the caller's.
        let degenerate = !dir.is_finite() || dir == Vec3::ZERO;
        debug_assert!(
            degenerate || (dir.length_squared() - 1.0).abs() < 1e-3,
            "Ray::from_unit: the direction {dir} is not of unit length"
        );
        Ray { origin, dir }
    }

    /// Where the ray starts.
    #[inline]
    pub fn origin(&self) -> Vec3 {
        self.origin
    }

    /// The ray's unit direction.
    #[inline]
    pub fn dir(&self) -> Vec3 {
        self.dir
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
/// never inside, and `t = ±∞` is never inside either when `max` is `f32::INFINITY`. Neither
/// end is NaN: the fields are private, and [`TRange::new`] refuses a NaN end and a range
/// with nothing in it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TRange {
    min: f32,
    max: f32,
}

impl TRange {
    /// `(0, ∞)`: everything in front of the ray's origin. Primary rays use this.
    pub const FORWARD: TRange = TRange {
        min: 0.0,
        max: f32::INFINITY,
    };

    /// The range `(min, max)`; refused when an end is NaN or `min ≥ max` (nothing inside).
    pub fn new(min: f32, max: f32) -> Result<TRange, GeometryError> {
        if min < max {
            Ok(TRange { min, max })
        } else {
            Err(GeometryError::BadRange { min, max })
        }
    }

    /// `(min, max)` for ends the tracer computed, which may meet or cross (a shadow ray to
    /// a light closer than its `t_min`: nothing counts). Debug builds check that neither
    /// is NaN.
    #[inline]
    pub(crate) fn between(min: f32, max: f32) -> TRange {
        debug_assert!(!(min.is_nan() || max.is_nan()), "a NaN end: ({min}, {max})");
        TRange { min, max }
    }

    /// Every `t` the parameter can hold, `(f32::MIN, ∞)` (a triangle's surface point at a
    /// `t` found before).
    pub const ALL: TRange = TRange {
        min: f32::MIN,
        max: f32::INFINITY,
    };

    /// The lower end: hits count only beyond it.
    #[inline]
    pub fn min(&self) -> f32 {
        self.min
    }

    /// The upper end: hits count only short of it.
    #[inline]
    pub fn max(&self) -> f32 {
        self.max
    }

    /// The same range, ending at `t` where that is nearer: after a hit at `t`, only nearer
    /// hits can beat it.
    #[inline]
    pub fn until(self, t: f32) -> TRange {
        TRange {
            max: self.max.min(t),
            ..self
        }
    }

    /// The same range, starting at `t` where that is farther.
    #[inline]
    pub fn after(self, t: f32) -> TRange {
        TRange {
            min: self.min.max(t),
            ..self
        }
    }

    /// Is `t` strictly inside `(min, max)`? `NaN` is not.
    pub fn surrounds(&self, t: f32) -> bool {
        t > self.min && t < self.max
    }
}

/// Where a ray sits in the ray tree: why it was traced, how deep, and its weight (the
/// product of the `k`s from the eye to here, what it can still add to the pixel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Branch {
    pub kind: RayKind,
    pub depth: u32,
    pub weight: Vec3,
    /// Chapter 9: the one wavelength (nm) the ray carries since it was split by a surface
    /// whose index depends on the wavelength; `None` for white light.
    pub wavelength: Option<f32>,
}

impl Branch {
    /// A primary ray: depth 0, weight 1.
    pub const PRIMARY: Branch = Branch {
        kind: RayKind::Primary,
        depth: 0,
        weight: Vec3::ONE,
        wavelength: None,
    };

    /// The branch of a ray of `kind` spawned from this one with the factor `k`.
    pub fn child(self, kind: RayKind, k: Vec3) -> Branch {
        Branch {
            kind,
            depth: self.depth + 1,
            weight: self.weight * k,
            wavelength: self.wavelength,
        }
    }

    /// This branch, carrying the single wavelength `lambda` nm (chapter 9).
    pub fn with_wavelength(self, lambda: f32) -> Branch {
        Branch {
            wavelength: Some(lambda),
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_is_never_inside_a_range() {
        assert!(
            !TRange::FORWARD.surrounds(f32::NAN),
            "a NaN t is never a hit"
        );
        assert!(
            !TRange::FORWARD.surrounds(f32::INFINITY),
            "the range is open at ∞: t = ∞ is no hit"
        );
        assert!(!TRange::FORWARD.surrounds(0.0), "the range is open at 0");
        assert!(
            TRange::FORWARD.surrounds(f32::MIN_POSITIVE),
            "the smallest positive t is inside the forward range"
        );
    }

    #[test]
    fn ray_new_normalises_the_direction() {
        let r = Ray::new(Vec3::ZERO, Vec3::new(0.0, 3.0, 4.0)).unwrap();
        assert!(
            (r.dir.length() - 1.0).abs() < 1e-7,
            "Ray::new must make (0, 3, 4) unit length, got |d| = {}",
            r.dir.length()
        );
        assert_eq!(
            r.at(5.0),
            Vec3::new(0.0, 3.0, 4.0),
            "with |(0, 3, 4)| = 5, the point at t = 5 is (0, 3, 4)"
        );
    }

    #[test]
    fn directions_of_any_finite_length_normalise_to_unit_length() {
        // Unscaled, |d|² overflows to ∞ above about 1.8e19 (and normalize gives a zero
        // vector), and underflows below about 1e-19 (giving a length off by 2.6e-6 at 1e-20,
        // and NaN at 1e-23). Scaled by the largest component first, every length from
        // f32::MIN_POSITIVE to f32::MAX gives a unit vector: within 2 ulps of 1 (the few
        // roundings of the scaled length and the division).
        for exponent in -37..=38 {
            let d = Vec3::new(0.0, -0.6, -0.8) * 10f32.powi(exponent);
            let r = Ray::new(Vec3::new(0.1, 0.2, 0.3), d)
                .unwrap_or_else(|e| panic!("length 1e{exponent} is a direction: {e}"));
            assert!(
                (r.dir.length() - 1.0).abs() <= 2.0 * f32::EPSILON,
                "length 1e{exponent}: |dir| = {}",
                r.dir.length()
            );
            assert!(
                (r.dir - Vec3::new(0.0, -0.6, -0.8)).abs().max_element() < 1e-6,
                "length 1e{exponent}: the direction must stay (0, −0.6, −0.8), got {}",
                r.dir
            );
        }
    }

    #[test]
    fn rays_without_a_direction_or_origin_are_refused() {
        for d in [
            Vec3::ZERO,
            Vec3::splat(1e-40),
            Vec3::new(f32::NAN, 0.0, 1.0),
            Vec3::new(f32::INFINITY, 0.0, 0.0),
        ] {
            assert_eq!(
                Ray::new(Vec3::ZERO, d),
                Err(GeometryError::BadDirection),
                "direction {d} has no usable direction"
            );
        }
        assert_eq!(
            Ray::new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::X),
            Err(GeometryError::PointNotFinite),
            "a ray from a NaN origin must be refused"
        );
    }
}
