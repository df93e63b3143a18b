//! What an object looks like (chapters 3, 5 and 6): its colour, the Phong weights, how much
//! it mirrors and lets through, and how light splits where a ray meets it.

use glam::Vec3;

use crate::dispersion::{LINE_D, Medium};
use crate::intersection::Hit;
use crate::refraction::{Fresnel, Split, index, interface, split};

/// What an object looks like: its colour, the weights of the Phong terms (chapter 3), how
/// much it mirrors (chapter 5) and lets through (chapter 6). Every term a material does
/// not use is zero, and the tracer skips it: a matte surface spawns no reflected ray, an
/// opaque one no refracted ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Linear RGB, each channel in `[0, 1]`: the colour diffuse and ambient light take on.
    pub color: Vec3,
    /// A checkerboard instead of a plain colour: `color` and the checker's second colour in
    /// squares of its size, in x and z (for floors).
    pub checker: Option<Checker>,
    /// `k_a`, the share of the scene's ambient light the surface returns.
    pub ambient: f32,
    /// `k_d`, the weight of Lambert's diffuse term.
    pub diffuse: f32,
    /// `k_s`, the weight of the highlight; 0 for a matte surface (no highlight is computed).
    pub specular: f32,
    /// The Phong exponent: large for a small, sharp highlight.
    pub shininess: f32,
    /// `k_r`, the colour of the mirror: the weight of the reflected ray (chapter 5). Zero:
    /// no reflected ray is traced. A transparent material's reflection comes from Fresnel
    /// instead and adds to this.
    pub reflectance: Vec3,
    /// `k_t`, the colour filter of light that passes through (chapter 6). Zero: opaque, no
    /// refracted ray is traced.
    pub transmission: Vec3,
    /// Refractive index inside the surface (on the side the outward normal points away
    /// from). Used only when `transmission` is not zero.
    pub ior: f32,
    /// Refractive index outside: air unless the object sits inside another medium (a
    /// bubble in glass has `ior` 1.0 and `outside_ior` 1.5). The tracer keeps no stack of
    /// media: each surface says what is on either side of it.
    pub outside_ior: f32,
    /// Chapter 9: the medium whose index, at each wavelength, replaces `ior` when dispersion
    /// is on; `None` for one index at all wavelengths. `ior` is its index at the d line.
    pub medium: Option<&'static Medium>,
}

/// The second colour of a checkerboard and the size of its squares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checker {
    pub other: Vec3,
    pub size: f32,
}

impl Material {
    /// A dull surface: ambient 0.1, diffuse 0.9, no highlight.
    pub const fn matte(color: Vec3) -> Material {
        Material {
            color,
            checker: None,
            ambient: 0.1,
            diffuse: 0.9,
            specular: 0.0,
            shininess: 1.0,
            reflectance: Vec3::ZERO,
            transmission: Vec3::ZERO,
            ior: 1.0,
            outside_ior: index::AIR,
            medium: None,
        }
    }

    /// A glossy surface with a white highlight: ambient 0.1, diffuse 0.9, specular 0.9,
    /// shininess 200 (the classic defaults whose known answers chapter 3 tests).
    pub const fn plastic(color: Vec3) -> Material {
        Material {
            specular: 0.9,
            shininess: 200.0,
            ..Material::matte(color)
        }
    }

    /// A mirror that reflects `reflectance` of the light (per channel), over a dark base
    /// with a small highlight: ambient 0, diffuse `0.1·(1 − reflectance)`, specular 0.5,
    /// shininess 300.
    pub fn mirror(reflectance: Vec3) -> Material {
        Material {
            color: Vec3::ONE,
            ambient: 0.0,
            diffuse: 0.1 * (1.0 - reflectance.max_element()),
            specular: 0.5,
            shininess: 300.0,
            reflectance,
            ..Material::matte(Vec3::ONE)
        }
    }

    /// A clear dielectric (glass, water, diamond) of index `ior` in air: no colour of its
    /// own, only a highlight (specular 0.5, shininess 300); Fresnel splits the light between
    /// the reflected and the refracted ray.
    pub const fn dielectric(ior: f32) -> Material {
        Material {
            color: Vec3::ZERO,
            ambient: 0.0,
            diffuse: 0.0,
            specular: 0.5,
            shininess: 300.0,
            transmission: Vec3::ONE,
            ior,
            ..Material::matte(Vec3::ZERO)
        }
    }

    /// A clear dielectric of `medium`, whose index depends on the wavelength (chapter 9): as
    /// [`Material::dielectric`] with the medium's index at the d line (587.6 nm), which is
    /// what it refracts with when dispersion is off. A catalogue's index is relative to
    /// the air around the glass ([`crate::dispersion`], "Relative to air"), so the index
    /// outside is 1: air counted again as [`index::AIR`] would divide by air twice.
    pub fn dispersive(medium: &'static Medium) -> Material {
        Material {
            medium: Some(medium),
            outside_ior: index::VACUUM,
            ..Material::dielectric(medium.index(LINE_D))
        }
    }

    /// This material with the index `ior` inside.
    pub const fn with_ior(mut self, ior: f32) -> Material {
        self.ior = ior;
        self
    }

    /// A surface that shines by itself, `brightness` times white (chapter 9's lamps): all
    /// ambient, no diffuse term and no highlight, so the lights do nothing to it and no
    /// shadow ray is cast from it. (The workbook has no emitters; the scene's ambient light,
    /// white, stands in.)
    pub fn lamp(brightness: f32) -> Material {
        Material {
            ambient: brightness,
            diffuse: 0.0,
            ..Material::matte(Vec3::ONE)
        }
    }

    /// This material, checkered with `other` in squares of `size`.
    pub const fn checkered(mut self, other: Vec3, size: f32) -> Material {
        self.checker = Some(Checker { other, size });
        self
    }

    /// The colour at a point: `color`, or the checkerboard's colour there.
    pub fn color_at(&self, p: Vec3) -> Vec3 {
        match self.checker {
            None => self.color,
            Some(c) => {
                let parity = ((p.x / c.size).floor() + (p.z / c.size).floor()).rem_euclid(2.0);
                if parity < 0.5 { self.color } else { c.other }
            }
        }
    }

    /// Refuses, with the reason, what the tracer cannot shade: a colour, weight or exponent
    /// that is negative or not finite, or an index of refraction that is not a positive
    /// finite number.
    pub fn check(&self) -> Result<(), String> {
        let colours = [
            ("colour", self.color),
            ("reflectance", self.reflectance),
            ("transmission", self.transmission),
        ];
        let checker = self.checker.map(|c| ("checker colour", c.other));
        for (what, c) in colours.into_iter().chain(checker) {
            if !(c.is_finite() && c.min_element() >= 0.0) {
                return Err(format!("the {what} {c} is not finite and non-negative"));
            }
        }
        let size = self.checker.map(|c| ("checker size", c.size));
        let numbers = [
            ("ambient weight", self.ambient),
            ("diffuse weight", self.diffuse),
            ("specular weight", self.specular),
            ("shininess", self.shininess),
        ];
        for (what, x) in numbers.into_iter().chain(size) {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("the {what} {x} is not finite and non-negative"));
            }
        }
        if self.checker.is_some_and(|c| !(c.size > 0.0)) {
            return Err("the checker size must be positive".to_string());
        }
        for (what, n) in [("index", self.ior), ("outside index", self.outside_ior)] {
            if !(n > 0.0 && n.is_finite()) {
                return Err(format!(
                    "the {what} of refraction {n} is not a positive number"
                ));
            }
        }
        Ok(())
    }

    /// How light splits where a ray of unit direction `d` meets this material at `hit`
    /// (chapter 6): an opaque material keeps its mirror colour and spawns no refracted ray;
    /// one that lets light through is split by Fresnel, on the side the ray crosses from.
    pub fn split(&self, hit: &Hit, d: Vec3, fresnel: Fresnel, wavelength: Option<f32>) -> Split {
        if self.transmission == Vec3::ZERO {
            return Split::opaque(self.reflectance);
        }
        self.fresnel_split(hit, d, fresnel, wavelength)
    }

    /// Fresnel's split at `hit` whatever the transmission (see [`split`]): which way the
    /// ray crosses, then Snell and Fresnel.
    pub fn fresnel_split(
        &self,
        hit: &Hit,
        d: Vec3,
        fresnel: Fresnel,
        wavelength: Option<f32>,
    ) -> Split {
        let ior = self.ior_at(wavelength);
        let crossing = interface(hit.normal, hit.front_face, ior, self.outside_ior);
        split(self.reflectance, self.transmission, d, crossing, fresnel)
    }

    /// The index for a ray of one `wavelength` (nm; chapter 9): the medium's at that
    /// wavelength where the material has one, else `ior` (for white light, or a material
    /// whose index does not depend on the wavelength).
    #[inline]
    pub fn ior_at(&self, wavelength: Option<f32>) -> f32 {
        match (wavelength, self.medium) {
            (Some(lambda), Some(medium)) => medium.index(lambda),
            _ => self.ior,
        }
    }

    /// This material with another highlight exponent.
    pub const fn with_shininess(mut self, shininess: f32) -> Material {
        self.shininess = shininess;
        self
    }
}
