//! Chapter 9 — dispersion: an index of refraction that depends on the wavelength.
//!
//! Chapter 6 gave each transparent material one index `η`. Real glass bends blue light more
//! than red: `η` falls as the wavelength `λ` grows, and white light entering a prism leaves it
//! as a fan of colours. The course: "the refraction index varies with wavelength, but we
//! often only use one index for all three colour channels, RGB. Or use 3 slightly
//! different".
//!
//! ## The index as a function of the wavelength
//!
//! Two formulas fit measured indices, with `λ` in micrometres ([`Formula`]):
//!
//! ```text
//! Cauchy:     η(λ) = A + B/λ²
//! Sellmeier:  η(λ)² = 1 + Σᵢ Bᵢ λ² / (λ² − Cᵢ)
//! ```
//!
//! Cauchy's two terms are a good fit across the visible range for most glasses; Sellmeier's
//! are what glass makers publish (each term is an absorption band: in the ultraviolet for
//! `C₁`, `C₂`, in the infrared for `C₃`). [`MEDIA`] lists the named materials with their
//! published coefficients and sources.
//!
//! How much a glass disperses is summed up by its **Abbe number**
//!
//! ```text
//! V_d = (η_d − 1) / (η_F − η_C)
//! ```
//!
//! with `η` at three of Fraunhofer's lines ([`LINE_D`], [`LINE_F`], [`LINE_C`]): large for
//! crown glass (BK7: 64), small for flint (SF11: 25.7). The ratio of the two, 2.5, is not
//! how much farther SF11 spreads the colours: `V_d` divides by `η_d − 1` too, and SF11 also
//! bends more. The spread itself, `η_F − η_C`, is 0.03056 against 0.00805, 3.8 times BK7's,
//! and a thin prism fans F and C out by `(η_F − η_C)·A`, 3.8 times as wide.
//!
//! ## Relative to air
//!
//! Every index in [`MEDIA`] is the index *relative to air*, as glass catalogues give it:
//! SCHOTT's data sheets state their Sellmeier indices for air at 20 °C and normal pressure,
//! and the other sources measured against air too. Snell's law needs only the ratio of the
//! two sides' indices, and for glass in air that ratio *is* the catalogue's number. So a
//! [`Material::dispersive`](crate::material::Material::dispersive) has an index of 1 outside
//! it, not [`AIR`](crate::refraction::index::AIR) = 1.0003 as chapter 6's materials do:
//! dividing a catalogue index by 1.0003 again would count the air twice (SF11's minimum
//! deviation in a 60° prism would read 66.27° where the catalogue's index gives 66.34°).
//!
//! ## Three ways to trace it ([`Dispersion`])
//!
//! - `off`: one index, `η_d`, as in chapter 6;
//! - `rgb`: each colour channel refracts with its own index, at the wavelength that channel
//!   stands for ([`RGB_WAVELENGTHS`]);
//! - `spectral`: `N` wavelengths over 380–780 nm, one in each of `N` equal bands, each turned
//!   into colour with the CIE 1931 colour-matching functions ([`spectrum`]).
//!
//! In both `rgb` and `spectral` a ray is white until it first meets a surface whose index
//! depends on the wavelength. There its reflected ray stays white (reflection does not
//! depend on the index's wavelength, only its strength does, a little), and its refracted
//! light splits into one ray per wavelength, each weighted by the RGB colour of its band
//! ([`Band`]). From then on each of those rays keeps its wavelength: it refracts with that
//! wavelength's index at every surface it meets, and does not split again. The ray tree grows
//! ×3 (or ×N) at the first dispersive surface, and only there. Chapter 9's `trace()`
//! ([`crate::dispersive::trace_white`], chapter 6's with that one case more) does the split
//! in [`crate::dispersive::trace_dispersed`]; chapter 6's own `trace()` is unchanged.

use glam::Vec3;

pub mod spectrum;

/// Fraunhofer's lines used to state indices and the Abbe number, in nanometres: helium's
/// yellow d line, hydrogen's blue F and red C lines.
pub const LINE_D: f32 = 587.5618;
pub const LINE_F: f32 = 486.1327;
pub const LINE_C: f32 = 656.2725;

// ANCHOR: formula
/// How a material's index depends on the wavelength, `λ` in micrometres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Formula {
    /// `η(λ) = A + B/λ²` (`b` in μm²).
    Cauchy { a: f64, b: f64 },
    /// `η(λ)² = 1 + Σ Bᵢλ²/(λ² − Cᵢ)`, up to four terms (`c` in μm²; unused terms 0).
    Sellmeier { b: [f64; 4], c: [f64; 4] },
}

impl Formula {
    /// The index at `lambda` nanometres.
    pub fn index(&self, lambda: f32) -> f32 {
        let um = f64::from(lambda) / 1000.0;
        let l2 = um * um;
        match *self {
            Formula::Cauchy { a, b } => (a + b / l2) as f32,
            Formula::Sellmeier { b, c } => {
                let sum: f64 = (0..4).map(|i| b[i] * l2 / (l2 - c[i])).sum();
                (1.0 + sum).sqrt() as f32
            }
        }
    }
}
// ANCHOR_END: formula

/// A named transparent material whose index depends on the wavelength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Medium {
    /// Its name for `--material`.
    pub name: &'static str,
    /// What it is, for the page and `--help`.
    pub title: &'static str,
    pub formula: Formula,
}

impl Medium {
    /// The index at `lambda` nanometres.
    pub fn index(&self, lambda: f32) -> f32 {
        self.formula.index(lambda)
    }

    /// The Abbe number `V_d = (η_d − 1)/(η_F − η_C)`.
    pub fn abbe(&self) -> f32 {
        (self.index(LINE_D) - 1.0) / (self.index(LINE_F) - self.index(LINE_C))
    }
}

/// Schott N-BK7, the common borosilicate crown glass. Sellmeier coefficients from the
/// SCHOTT optical glass data sheet for N-BK7 (catalogue: η_d = 1.51680, V_d = 64.17).
pub const BK7: Medium = Medium {
    name: "bk7",
    title: "N-BK7 crown glass (Schott)",
    formula: Formula::Sellmeier {
        b: [1.039_612_12, 0.231_792_344, 1.010_469_45, 0.0],
        c: [0.006_000_698_67, 0.020_017_914_4, 103.560_653, 0.0],
    },
};

/// BK7 by Cauchy's two terms, `A = 1.5046`, `B = 0.00420 μm²`: the fit tabulated in the
/// "Cauchy's equation" article of the English Wikipedia: within 1.1e-4 of the Sellmeier
/// formula from 400 to 700 nm (largest at 700 nm), 5.9e-5 at 380 nm and 3.2e-4 at 780 nm
/// (tests/ch09_dispersion.rs).
pub const BK7_CAUCHY: Medium = Medium {
    name: "bk7-cauchy",
    title: "BK7 by Cauchy's two-term fit",
    formula: Formula::Cauchy {
        a: 1.5046,
        b: 0.004_20,
    },
};

/// Schott SF11, a dense flint glass. Sellmeier coefficients from the SCHOTT data sheet for
/// SF11 (catalogue: η_d = 1.78472, V_d = 25.68).
pub const SF11: Medium = Medium {
    name: "sf11",
    title: "SF11 dense flint glass (Schott)",
    formula: Formula::Sellmeier {
        b: [1.737_596_95, 0.313_747_346, 1.898_781_01, 0.0],
        c: [0.013_188_707, 0.062_306_814_2, 155.236_29, 0.0],
    },
};

/// Fused silica at 20 °C: I. H. Malitson, "Interspecimen comparison of the refractive
/// index of fused silica", J. Opt. Soc. Am. 55, 1205–1208 (1965) (η_d = 1.45846,
/// V_d = 67.8).
pub const FUSED_SILICA: Medium = Medium {
    name: "fused-silica",
    title: "fused silica (Malitson 1965)",
    formula: Formula::Sellmeier {
        b: [0.696_166_3, 0.407_942_6, 0.897_479_4, 0.0],
        c: [
            0.068_404_3 * 0.068_404_3,
            0.116_241_4 * 0.116_241_4,
            9.896_161 * 9.896_161,
            0.0,
        ],
    },
};

/// Diamond: F. Peter, Z. Physik 15, 358–368 (1923), as given in M. J. Weber, *Handbook of
/// Optical Materials* (CRC, 2003), valid from 0.225 μm (η_D = 2.417).
pub const DIAMOND: Medium = Medium {
    name: "diamond",
    title: "diamond (Peter 1923)",
    formula: Formula::Sellmeier {
        b: [0.3306, 4.3356, 0.0, 0.0],
        c: [0.1750 * 0.1750, 0.1060 * 0.1060, 0.0, 0.0],
    },
};

/// Distilled water at 20 °C: M. Daimon and A. Masumura, "Measurement of the refractive
/// index of distilled water from the near-infrared region to the ultraviolet region",
/// Appl. Opt. 46, 3811–3820 (2007), four-term fit (η_d = 1.3334, V_d = 55.76).
pub const WATER: Medium = Medium {
    name: "water",
    title: "water at 20 °C (Daimon and Masumura 2007)",
    formula: Formula::Sellmeier {
        b: [
            0.568_402_756_5,
            0.172_617_739_1,
            0.020_861_895_78,
            0.113_074_868_8,
        ],
        c: [
            0.005_101_829_712,
            0.018_211_539_36,
            0.026_207_222_93,
            10.697_927_21,
        ],
    },
};

/// The materials `--material` names, the default first.
pub const MEDIA: [&Medium; 6] = [&SF11, &BK7, &BK7_CAUCHY, &FUSED_SILICA, &DIAMOND, &WATER];

/// The medium called `name`, or the reason (with the names there are).
pub fn medium(name: &str) -> Result<&'static Medium, String> {
    MEDIA
        .iter()
        .copied()
        .find(|m| m.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = MEDIA.iter().map(|m| m.name).collect();
            format!(
                "--material expects one of {}, got \"{name}\"",
                names.join(", ")
            )
        })
}

// ANCHOR: dispersion
/// How the tracer treats an index that depends on the wavelength (`--dispersion`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Dispersion {
    /// One index for all light, `η_d` (chapters 6–8).
    #[default]
    Off,
    /// Three rays, one per colour channel, at [`RGB_WAVELENGTHS`].
    Rgb,
    /// `N` wavelengths, one in each of `N` equal bands of 380–780 nm.
    Spectral(u32),
}
// ANCHOR_END: dispersion

/// How many wavelengths `--dispersion spectral` traces when neither the chapter nor
/// `--wavelengths` says.
pub const DEFAULT_WAVELENGTHS: u32 = 16;

/// The most wavelengths `--wavelengths` accepts.
pub const MAX_WAVELENGTHS: u32 = 1024;

/// The wavelengths the red, green and blue channels refract at in `rgb` mode: the dominant
/// wavelengths of sRGB's three primaries seen against its white, D65 (where the line from
/// the white point through each primary meets the spectrum locus on the CIE chromaticity
/// diagram; tests/ch09_dispersion.rs finds them from the colour-matching functions).
pub const RGB_WAVELENGTHS: [f32; 3] = [611.5, 549.1, 464.3];

/// One wavelength a ray is split into, and the RGB weight of the light it stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    pub wavelength: f32,
    pub weight: Vec3,
}

impl Dispersion {
    /// Its name for `--dispersion`.
    pub fn name(self) -> &'static str {
        match self {
            Dispersion::Off => "off",
            Dispersion::Rgb => "rgb",
            Dispersion::Spectral(_) => "spectral",
        }
    }

    /// Whether the tracer can split by this mode: a number of wavelengths from 1 to
    /// [`MAX_WAVELENGTHS`] (0 would drop the refracted light). The reason, one line, when not.
    pub fn check(self) -> Result<(), String> {
        match self {
            Dispersion::Spectral(n) if !(1..=MAX_WAVELENGTHS).contains(&n) => Err(format!(
                "spectral dispersion with {n} wavelengths: it takes 1 to {MAX_WAVELENGTHS}"
            )),
            _ => Ok(()),
        }
    }

    /// How many rays one refracted ray becomes at the first dispersive surface.
    pub fn rays(self) -> u32 {
        match self {
            Dispersion::Off => 1,
            Dispersion::Rgb => 3,
            Dispersion::Spectral(n) => n,
        }
    }

    // ANCHOR: band
    /// Band `i` of [`rays`](Dispersion::rays): in `rgb` mode channel `i`'s wavelength and
    /// that channel alone; in `spectral` mode a wavelength in the `i`-th of `N` equal bands
    /// of 380–780 nm, at the fraction `u ∈ [0, 1)` across it, weighted by the whole band's
    /// colour ([`spectrum::band_weight`]). The weights of all the bands sum to `(1, 1, 1)`.
    pub fn band(self, i: u32, u: f32) -> Band {
        match self {
            Dispersion::Off => Band {
                wavelength: LINE_D,
                weight: Vec3::ONE,
            },
            Dispersion::Rgb => Band {
                wavelength: RGB_WAVELENGTHS[i as usize],
                weight: Vec3::AXES[i as usize],
            },
            Dispersion::Spectral(n) => {
                let (lo, hi) = spectrum::VISIBLE;
                let width = (hi - lo) / n as f32;
                let from = lo + i as f32 * width;
                Band {
                    wavelength: from + u * width,
                    weight: spectrum::band_weight(from, from + width),
                }
            }
        }
    }
    // ANCHOR_END: band
}

/// Where in its band each wavelength sits for the ray `ray` (sample `sample`), in `[0, 1)`:
/// a hash of the ray's bits, so that neighbouring pixels place their wavelengths differently
/// (noise instead of bands of colour) and every run places them alike, whatever the threads.
pub fn jitter(ray: &crate::ray::Ray, sample: u32) -> f32 {
    let bits = [ray.origin(), ray.dir()]
        .iter()
        .flat_map(|v| v.to_array())
        .fold(u64::from(sample), |h, x| {
            crate::random::mix(h ^ u64::from(x.to_bits()))
        });
    (crate::random::mix(bits) >> 40) as f32 / (1u64 << 24) as f32
}
