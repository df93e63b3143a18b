//! Chapter 1 — the camera and its primary rays.
//!
//! Rays are followed *backwards*, from the eye into the scene. The camera is given as the
//! course gives it: resolution, vertical field of view, position, direction and up.
//!
//! ## The basis
//! From the view direction `d` and the up hint `up`:
//!
//! ```text
//! w = d / |d|            forward
//! u = (w × up) / |w × up|  right
//! v = u × w              true up (unit, since u ⟂ w)
//! ```
//!
//! `up` need not be perpendicular to `d`, only not parallel to it: when `|w × up|` vanishes
//! there is no "right", and [`Camera::new`] returns [`CameraError::UpParallelToDirection`]
//! instead of a camera full of NaN.
//!
//! ## The image plane
//! The image plane sits at distance 1 in front of the eye. With vertical field of view `φ`,
//! its half height is `h = tan(φ/2)` and its half width is `h · width / height`, so pixels are
//! square for every aspect ratio. A point given in *continuous pixel coordinates* `(x, y)`,
//! `x ∈ [0, width]`, `y ∈ [0, height]` (row 0 at the top), maps to
//!
//! ```text
//! s = (2x / width − 1) · h · width/height      (right of centre)
//! t = (1 − 2y / height) · h                      (above centre)
//! ray direction = normalize(w + s·u + t·v)
//! ```
//!
//! Pixel `(i, j)` has its centre at `(i + ½, j + ½)`. With more than one ray per pixel, sample
//! `k` sits at `(i, j) + offset(k)`, where [`sample_offset`] is a fixed low-discrepancy sequence
//! whose sample 0 is the centre: the same pixel and sample index always give the same ray.

use glam::{DVec2, Vec3};

use crate::ray::{Ray, unit};

/// Where the camera is and where it looks. Image size comes separately (it is a command-line
/// option, the rest belongs to the scene).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSettings {
    /// The eye.
    pub position: Vec3,
    /// The view direction; need not be unit length, must not be zero.
    pub direction: Vec3,
    /// Which way is up; need not be perpendicular to `direction`, must not be parallel to it.
    pub up: Vec3,
    /// Vertical field of view in degrees, in the open interval (0, 180).
    pub vfov_degrees: f32,
}

impl CameraSettings {
    /// A camera at `position` looking at `target`, with `+y` up.
    pub fn look_at(position: Vec3, target: Vec3, vfov_degrees: f32) -> CameraSettings {
        CameraSettings {
            position,
            direction: target - position,
            up: Vec3::Y,
            vfov_degrees,
        }
    }
}

/// Why a camera could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraError {
    /// The eye's position is not finite.
    BadPosition,
    /// The view direction is zero or not finite.
    BadDirection,
    /// `up` is zero, not finite, or parallel to the view direction: there is no "right".
    UpParallelToDirection,
    /// The field of view is not in the open interval (0°, 180°).
    BadFieldOfView,
    /// Width or height is zero.
    EmptyImage,
}

impl std::fmt::Display for CameraError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            CameraError::BadPosition => "the camera's position is not finite",
            CameraError::BadDirection => "the view direction is zero or not finite",
            CameraError::UpParallelToDirection => {
                "the up vector is zero or parallel to the view direction, so the camera has no right-hand side"
            }
            CameraError::BadFieldOfView => "the vertical field of view must be between 0 and 180 degrees",
            CameraError::EmptyImage => "the image must be at least 1×1 pixel",
        })
    }
}

impl std::error::Error for CameraError {}

/// A camera ready to spawn primary rays for an image of `width × height` pixels. Its
/// fields are private: the basis is orthonormal and `half_width` is `half_height` times
/// the image's aspect, as [`Camera::new`] made them, and a changed field would undo that
/// (a new `width` with the old aspect stretches the picture). Make a new camera instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    position: Vec3,
    /// Forward (unit).
    w: Vec3,
    /// Right (unit).
    u: Vec3,
    /// Up (unit, perpendicular to `u` and `w`).
    v: Vec3,
    /// Half height of the image plane at distance 1: `tan(vfov / 2)`.
    half_height: f32,
    /// Half width of the image plane at distance 1: `half_height · width / height`.
    half_width: f32,
    width: u32,
    height: u32,
    vfov_degrees: f32,
}

impl Camera {
    /// Where the eye is.
    pub fn position(&self) -> Vec3 {
        self.position
    }
    /// Forward (unit).
    pub fn w(&self) -> Vec3 {
        self.w
    }
    /// Right (unit).
    pub fn u(&self) -> Vec3 {
        self.u
    }
    /// Up (unit, perpendicular to `u` and `w`).
    pub fn v(&self) -> Vec3 {
        self.v
    }
    /// Half height of the image plane at distance 1: `tan(vfov / 2)`.
    pub fn half_height(&self) -> f32 {
        self.half_height
    }
    /// Half width of the image plane at distance 1: `half_height · width / height`.
    pub fn half_width(&self) -> f32 {
        self.half_width
    }
    /// The image's width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// The image's height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// The vertical field of view, in degrees.
    pub fn vfov_degrees(&self) -> f32 {
        self.vfov_degrees
    }
}

/// How far `w × up` may shrink (relative to `|up|`) before `up` counts as parallel: below
/// about 1e-6 the right vector is mostly rounding noise.
const PARALLEL_TOLERANCE: f32 = 1e-6;

// ANCHOR: basis
/// The camera's basis from its view `direction` and its `up` hint: `w` forward, `u` to the
/// right and `v` the true up, all unit length and at right angles (`u = w × up`, `v = u ×
/// w`); refused when the direction has none, or `up` has none or runs along it.
pub fn basis(direction: Vec3, up: Vec3) -> Result<(Vec3, Vec3, Vec3), CameraError> {
    // Forward, right and true up, from the view direction and the up hint (each made
    // unit length, or refused when it has no direction).
    let w = unit(direction).ok_or(CameraError::BadDirection)?;
    let up = unit(up).ok_or(CameraError::UpParallelToDirection)?;
    let right = w.cross(up);
    if !(right.length() > PARALLEL_TOLERANCE) {
        return Err(CameraError::UpParallelToDirection);
    }
    let u = right.normalize();
    let v = u.cross(w);
    Ok((w, u, v))
}
// ANCHOR_END: basis

// ANCHOR: half_extent
/// Half the width and half the height of the image plane at distance 1 from the eye, for
/// a vertical field of view of `vfov_degrees` and a `width × height` image of square
/// pixels: `tan(φ/2)` and that times `width / height`.
pub fn half_extent(vfov_degrees: f32, width: u32, height: u32) -> (f32, f32) {
    // tan(φ/2) in f64, then rounded: an f32 `tan` of a constant can be folded at compile
    // time in release one ulp away from the run-time result in debug, and move pixels.
    let half_height = (f64::from(vfov_degrees).to_radians() / 2.0).tan() as f32;
    let half_width = half_height * width as f32 / height as f32;
    (half_width, half_height)
}
// ANCHOR_END: half_extent

impl Camera {
    /// Builds the camera basis, or says why it cannot.
    pub fn new(settings: &CameraSettings, width: u32, height: u32) -> Result<Camera, CameraError> {
        if width == 0 || height == 0 {
            return Err(CameraError::EmptyImage);
        }
        let fov = settings.vfov_degrees;
        if !(fov > 0.0 && fov < 180.0) {
            return Err(CameraError::BadFieldOfView);
        }
        if !settings.position.is_finite() {
            return Err(CameraError::BadPosition);
        }
        let (w, u, v) = basis(settings.direction, settings.up)?;
        let (half_width, half_height) = half_extent(fov, width, height);
        Ok(Camera {
            position: settings.position,
            w,
            u,
            v,
            half_height,
            half_width,
            width,
            height,
            vfov_degrees: fov,
        })
    }

    // ANCHOR: ray_at
    /// The primary ray through the point `(x, y)` of the image, in continuous pixel
    /// coordinates: `x ∈ [0, width]` from the left, `y ∈ [0, height]` from the top. The centre
    /// of pixel `(i, j)` is `(i + 0.5, j + 0.5)`.
    pub fn ray_at(&self, x: f32, y: f32) -> Ray {
        // Where the point lies on the image plane at distance 1, in units of u and v.
        let s = (2.0 * x / self.width as f32 - 1.0) * self.half_width;
        let t = (1.0 - 2.0 * y / self.height as f32) * self.half_height;
        // From the eye through that point.
        // w + s·u + t·v is never shorter than 1 (u, v ⟂ w) and is finite for a valid camera,
        // so it normalises directly.
        Ray::from_unit(
            self.position,
            (self.w + s * self.u + t * self.v).normalize(),
        )
    }
    // ANCHOR_END: ray_at

    /// The primary ray of sample `sample` of pixel `(i, j)` (see [`sample_offset`]).
    pub fn primary_ray(&self, i: u32, j: u32, sample: u32) -> Ray {
        let o = sample_offset(sample);
        self.ray_at(i as f32 + o.x as f32, j as f32 + o.y as f32)
    }

    /// Where `ray`, leaving the plane through the eye across the view (a pinhole ray, or a
    /// thin lens's ray from a point of the lens), meets the plane `distance` along the view
    /// direction: at `t = distance / (d·w)`. Every ray of one pixel point through a lens
    /// focused at `distance` meets its pinhole ray there (chapter 10).
    pub fn on_plane_of_focus(&self, ray: &Ray, distance: f32) -> Vec3 {
        ray.at(distance / ray.dir().dot(self.w))
    }

    /// Where a direction from the eye pierces the image plane, in continuous pixel
    /// coordinates (the inverse of [`Camera::ray_at`]); `None` if it points backwards or along
    /// the plane. The diagrams use it to draw where each traced sample went.
    pub fn pixel_of(&self, dir: Vec3) -> Option<(f32, f32)> {
        let forward = dir.dot(self.w);
        if !(forward > 0.0) {
            return None;
        }
        let p = dir / forward;
        let s = p.dot(self.u) / self.half_width;
        let t = p.dot(self.v) / self.half_height;
        Some((
            (s + 1.0) * 0.5 * self.width as f32,
            (1.0 - t) * 0.5 * self.height as f32,
        ))
    }
}

// ANCHOR: sample_offset
/// The sub-pixel position of sample `k`, in `[0, 1)²`.
///
/// The R2 sequence (Roberts 2018), `frac(½ + k·(1/g, 1/g²))` with `g` the plastic number
/// (the real root of `g³ = g + 1`): sample 0 is the pixel centre, and any first `n` samples
/// are spread over the pixel with low discrepancy (no large gaps or clumps, though not on a
/// grid). It depends on `k` alone, so renders are reproducible.
pub fn sample_offset(k: u32) -> DVec2 {
    const G: f64 = 1.324_717_957_244_746;
    let a = DVec2::new(1.0 / G, 1.0 / (G * G));
    (DVec2::splat(0.5) + f64::from(k) * a).fract()
}
// ANCHOR_END: sample_offset

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_zero_is_the_pixel_centre() {
        assert_eq!(
            sample_offset(0),
            DVec2::splat(0.5),
            "sample 0 of every pixel is its centre, (0.5, 0.5)"
        );
    }

    #[test]
    fn pixel_of_inverts_ray_at() {
        let cam = Camera::new(
            &CameraSettings::look_at(Vec3::new(1.0, 2.0, 3.0), Vec3::ZERO, 60.0),
            64,
            48,
        )
        .unwrap();
        // The image's y runs down, the camera's v up: the top row looks above the view.
        let (top, bottom) = (cam.ray_at(32.0, 0.0).dir(), cam.ray_at(32.0, 48.0).dir());
        assert!(
            top.dot(cam.v()) > 0.0 && bottom.dot(cam.v()) < 0.0,
            "the ray through the top of the image must point up (along v) and the one through \
             the bottom down: y runs down the image and up in the world (Camera::ray_at's \
             1 − 2y/height)"
        );
        for &(x, y) in &[(0.0, 0.0), (64.0, 48.0), (10.25, 40.5), (32.0, 24.0)] {
            let (px, py) = cam.pixel_of(cam.ray_at(x, y).dir()).unwrap();
            assert!(
                (px - x).abs() < 1e-3 && (py - y).abs() < 1e-3,
                "pixel_of must undo ray_at: the ray through ({x}, {y}) pierces the image at \
                 ({px:.6}, {py:.6})"
            );
        }
    }

    #[test]
    fn a_direction_along_the_image_plane_pierces_no_pixel() {
        // d·w = 0 exactly: the direction never reaches the plane at distance 1 (dividing by
        // d·w would give ±∞ or NaN coordinates), and one pointing back meets it behind the eye.
        let cam = Camera::new(&CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 60.0), 64, 48)
            .expect("a valid camera");
        assert_eq!(cam.pixel_of(Vec3::X), None, "along the plane: no pixel");
        assert_eq!(cam.pixel_of(Vec3::Z), None, "backwards: no pixel");
    }

    #[test]
    fn an_image_with_no_pixels_in_either_direction_is_refused() {
        // Either side zero is an empty image, not only both: a 0×48 image has no rays to trace
        // and its aspect ratio width/height would be 0 or ∞.
        let settings = CameraSettings::look_at(Vec3::ZERO, -Vec3::Z, 60.0);
        for (w, h) in [(0, 48), (64, 0), (0, 0)] {
            assert_eq!(
                Camera::new(&settings, w, h),
                Err(CameraError::EmptyImage),
                "a {w}×{h} image must be refused"
            );
        }
    }
}
