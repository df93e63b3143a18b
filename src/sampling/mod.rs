//! Chapter 10 — sampling: where in a pixel (and on a lens, and on a light) each ray goes.
//!
//! One ray through the centre of each pixel samples the image at one point per pixel, and an
//! edge between two colours comes out as a staircase (aliasing). More rays per pixel,
//! averaged, estimate the pixel's mean colour instead; how they are placed decides how fast
//! that estimate converges. A **sampler** gives sample `k` of `n` in pixel `(i, j)` a point
//! of the unit square `[0, 1)²`, in as many independent *dimensions* as the ray needs: the
//! position in the pixel (dimension 0), the point on the lens (1, chapter 10's thin lens),
//! the point on an area light (2 and on).
//!
//! | sampler | points | error on an edge, against `n` |
//! |---|---|---|
//! | `center` | the pixel centre, every time | does not fall: one point, `n` times |
//! | `grid` | the centres of `n` cells of equal area that tile the pixel (an `m × m` grid for `n = m²`; rows of `⌊n/r⌋` or `⌈n/r⌉` cells, `r = round(√n)`, otherwise) | about `n^(−3/4)` on an edge at an angle, but the same in every pixel: an edge at a cell's angle aliases |
//! | `jitter` | one random point in each grid cell | about `n^(−3/4)` on an edge |
//! | `random` | independent random points | `n^(−1/2)` |
//! | `r2` | Roberts' R2 low-discrepancy sequence ([`crate::camera::sample_offset`], chapter 1's), the same in every pixel | about `n^(−3/4)` on an edge (measured −0.80) |
//! | `halton` | the Halton sequence in bases 2 and 3, shifted by a random offset per pixel (Cranley–Patterson rotation) | about `n^(−3/4)` on an edge (measured −0.74) |
//! | `sobol` | Sobol's sequence, its first eight dimensions (four pairs) taken together, each scrambled per pixel by a nested (Owen) permutation ([`sobol`]) | about `n^(−3/4)` on an edge (measured −0.72), and also where the pixel, lens and light meet in one edge, which the padded samplers do not stratify jointly |
//!
//! No placement of `n` points does better than about `n^(−3/4)` on an edge at an arbitrary
//! angle: Beck's theorem bounds the discrepancy of any `n` points with respect to
//! half-planes from below by a constant times `n^(−3/4)` (J. Beck and W. W. L. Chen,
//! *Irregularities of Distribution*, 1987). The `1/n` (up to logarithms) that the
//! low-discrepancy sequences reach holds for boxes aligned with the axes, not for an edge
//! at an angle; chapter 10's test measures slopes of −0.72 to −0.80 for all four.
//!
//! Every point is a function of the pixel, the sample index, the dimension and the seed
//! (`--seed`) only, through a hash ([`hash`]): the same command gives the same image,
//! whatever the number of threads, and another seed gives another, equally good, one.
//! Dimensions past 0 use the same sequence for `r2` and `halton` (R2, or Halton in bases 2
//! and 3), but each dimension deals the `n` points out to the samples in its own order, a
//! permutation drawn per pixel from the hash ([`shuffle`]), so that where a ray falls in the
//! pixel does not decide where it falls on the lens or a light; the other samplers take
//! those dimensions from the hash. That stratifies each dimension alone, and pairs them at
//! random: a pixel whose colour depends on where the ray left the lens *and* where its
//! shadow ray aimed at the light (a blurred soft shadow) gets no more from them, on that
//! joint part, than from random points. `sobol` takes its first four dimensions (eight
//! coordinates) from one sequence, sample `k` for sample `k`, so they are stratified
//! together too. (Halton in higher bases instead, a common first choice, puts its first
//! points on a line: in bases 17 and 19, point `k < 17` is `(k/17, k/19)`. Chapter 10's
//! diagram showed sixteen light samples doing exactly that.)

use glam::DVec2;

mod halton;
pub mod sobol;

pub use halton::{halton, halton_2_3, radical_inverse};

pub use crate::random::{concentric_disk, mix, unit};

use crate::camera::Camera;
use crate::ray::Ray;

/// Where samples go (`--sampler`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Sampler {
    Center,
    Grid,
    Jitter,
    Random,
    /// Chapter 1's sequence, and the default: every chapter before 10 uses it.
    #[default]
    R2,
    Halton,
    Sobol,
}

/// Every sampler, in the order `--help` lists them.
pub const SAMPLERS: [Sampler; 7] = [
    Sampler::Center,
    Sampler::Grid,
    Sampler::Jitter,
    Sampler::Random,
    Sampler::R2,
    Sampler::Halton,
    Sampler::Sobol,
];

/// Which sample of which pixel: what a sampler's points depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SampleIndex {
    /// The pixel, `(column, row)`.
    pub pixel: (u32, u32),
    /// Sample `k` of `n` (`n ≥ 1`).
    pub k: u32,
    pub n: u32,
    /// `--seed`.
    pub seed: u64,
}

impl SampleIndex {
    /// Sample 0 of 1 of pixel (0, 0), seed 0: a tracer's before the render loop sets it.
    pub const FIRST: SampleIndex = SampleIndex {
        pixel: (0, 0),
        k: 0,
        n: 1,
        seed: 0,
    };
}

impl Sampler {
    pub fn name(self) -> &'static str {
        match self {
            Sampler::Center => "center",
            Sampler::Grid => "grid",
            Sampler::Jitter => "jitter",
            Sampler::Random => "random",
            Sampler::R2 => "r2",
            Sampler::Halton => "halton",
            Sampler::Sobol => "sobol",
        }
    }

    // ANCHOR: point
    /// The point in `[0, 1)²` of sample `s.k` of `s.n` in dimension `dim` (0: where in the
    /// pixel; 1: where on the lens; 2 and on: where on a light).
    #[inline]
    pub fn point(self, s: SampleIndex, dim: u32) -> DVec2 {
        let random = || pair(hash(s, dim, 0));
        match (self, dim) {
            (Sampler::Center, 0) => DVec2::splat(0.5),
            (Sampler::Grid, 0) => {
                let (corner, size) = grid_cell(s.k, s.n);
                corner + size * 0.5
            }
            (Sampler::Jitter, 0) => {
                let (corner, size) = grid_cell(s.k, s.n);
                corner + size * random()
            }
            (Sampler::R2, 0) => crate::camera::sample_offset(s.k),
            (Sampler::Halton, 0) => rotate(halton_2_3(s.k), s, dim),
            (Sampler::R2, _) => rotate(crate::camera::sample_offset(shuffle(s, dim)), s, dim),
            (Sampler::Halton, _) => rotate(halton_2_3(shuffle(s, dim)), s, dim),
            (Sampler::Sobol, _) => owen_sobol(s, dim),
            _ => random(),
        }
    }
    // ANCHOR_END: point
}

// ANCHOR: shuffle
/// Which of the pixel's `n` points sample `s.k` takes in dimension `dim`: `s.k`'s image under
/// a permutation of `0..n` drawn from the pixel, the dimension and the seed. The map below
/// is a bijection of the `b`-bit numbers (`2^b ≥ n`): each step (xor with a constant,
/// multiply by an odd number, xor with a right shift of itself) can be undone. Applied again
/// and again from `s.k` until the result is below `n` ("cycle walking"), it permutes `0..n`:
/// the walk stays on `s.k`'s cycle, which returns to `s.k`, so it meets a number below `n`,
/// and two samples never meet the same one.
pub fn shuffle(s: SampleIndex, dim: u32) -> u32 {
    if s.n <= 1 || s.k >= s.n {
        return s.k;
    }
    let bits = 32 - (s.n - 1).leading_zeros();
    let mask = (1u64 << bits) - 1;
    let key = hash(SampleIndex { k: 0, ..s }, dim, 4);
    let rounds = [(mix(key), bits / 2 + 1), (mix(key ^ 1), bits / 3 + 1)];
    let mut x = u64::from(s.k);
    loop {
        for (word, shift) in rounds {
            x ^= word & mask;
            x = x.wrapping_mul(word >> 32 | 1) & mask;
            x ^= x >> shift;
        }
        if x < u64::from(s.n) {
            return x as u32;
        }
    }
}
// ANCHOR_END: shuffle

/// The `sobol` sampler's point: dimensions `2·dim` and `2·dim + 1` of Sobol's sequence,
/// each scrambled by the pixel's own nested permutation, while the table lasts; past it,
/// dimensions 0 and 1, with the samples dealt out in the dimension's own order.
fn owen_sobol(s: SampleIndex, dim: u32) -> DVec2 {
    // The pixel's own two seeds for the pair: two rounds of the hash where [`hash`] takes
    // four (the seed and the dimension in one word, then the pixel), since this sampler
    // asks for a key with every point.
    let key = mix(pixel_word(s) ^ mix(s.seed ^ (u64::from(dim) << 32 | 5)));
    let (p, k) = match dim as usize {
        p if p < sobol::PAIRS => (p, s.k),
        _ => (0, shuffle(s, dim)),
    };
    let (x, y) = sobol::scrambled_pair(k, p, ((key >> 32) as u32, key as u32));
    DVec2::new(sobol::fraction(x), sobol::fraction(y))
}

/// Sample `k`'s cell of the grid of `n` cells of equal area that tile the pixel: its lower
/// corner and its size. The grid has `r = round(√n)` rows; `n = r·q + e` cells are dealt
/// `q` to each of the first `r − e` rows and `q + 1` to each of the last `e`, and a row of
/// `c` cells is `c/n` high, so that every cell is `1/c` wide and `c/n` high: area `1/n`.
/// For `n = m²` it is the `m × m` grid. (A grid of `⌈√n⌉` columns and `⌈n/⌈√n⌉⌉` full rows
/// leaves cells empty when `n` is not a square: at `n = 3`, the pixel's bottom-right
/// quarter got no sample at all.)
fn grid_cell(k: u32, n: u32) -> (DVec2, DVec2) {
    let n = n.max(1);
    let k = k % n;
    let rows = (f64::from(n).sqrt().round() as u32).clamp(1, n);
    let (q, e) = (n / rows, n % rows);
    let short = (rows - e) * q; // samples in the rows of q cells
    let (start, cells) = if k < short {
        (k / q * q, q)
    } else {
        (short + (k - short) / (q + 1) * (q + 1), q + 1)
    };
    let corner = DVec2::new(
        f64::from(k - start) / f64::from(cells),
        f64::from(start) / f64::from(n),
    );
    let size = DVec2::new(1.0 / f64::from(cells), f64::from(cells) / f64::from(n));
    (corner, size)
}

/// `p` shifted by the pixel's own random offset, modulo 1 (a Cranley–Patterson rotation):
/// the same well-spread pattern in every pixel, but not at the same place.
fn rotate(p: DVec2, s: SampleIndex, dim: u32) -> DVec2 {
    let pixel_only = SampleIndex { k: 0, n: 0, ..s };
    (p + pair(hash(pixel_only, dim, 2))).fract()
}

/// Two numbers in `[0, 1)` from one hash: its high and its low 32 bits.
pub fn pair(h: u64) -> DVec2 {
    let scale = 1.0 / (1u64 << 32) as f64;
    DVec2::new((h >> 32) as f64 * scale, (h & 0xFFFF_FFFF) as f64 * scale)
}

/// A 64-bit hash of the sample, the dimension and one more number: SplitMix64's finaliser
/// over each in turn (the pixel's two coordinates in one word, the sample's `k` and `n` in
/// another, the dimension and the lane in a third), so every input bit changes about half
/// of the output bits.
pub fn hash(s: SampleIndex, dim: u32, lane: u32) -> u64 {
    let words = [
        pixel_word(s),
        u64::from(s.k) << 32 | u64::from(s.n),
        s.seed,
        u64::from(dim) << 32 | u64::from(lane),
    ];
    words.iter().fold(0x5EED_0FC0_FFEE, |h, &w| mix(h ^ w))
}

/// The pixel's two coordinates in one word, as the hashes take them.
fn pixel_word(s: SampleIndex) -> u64 {
    u64::from(s.pixel.0) << 32 | u64::from(s.pixel.1)
}

/// How the primary rays of a render are placed: the sampler, its seed, and the lens
/// (chapter 10). [`Sampling::PINHOLE`] is what chapters 1–9 use: R2 offsets through a
/// pinhole, exactly [`Camera::primary_ray`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    pub sampler: Sampler,
    pub seed: u64,
    pub lens: Lens,
    /// How the pixel's samples are weighted into its colour (`--filter`).
    pub filter: Filter,
}

/// The reconstruction filter: how much each sample counts towards its pixel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Filter {
    /// Every sample in the pixel's own square counts alike: the pixel is the plain mean.
    #[default]
    Box,
    /// Samples spread over the 2 × 2-pixel square around the pixel's centre, weighted by
    /// `(1 − |dx|)(1 − |dy|)` with `dx`, `dy` their offsets from the centre in pixels: a
    /// smoother picture, at the price of a little blur, since each pixel also sees its
    /// neighbours.
    Tent,
}

impl Filter {
    pub fn name(self) -> &'static str {
        match self {
            Filter::Box => "box",
            Filter::Tent => "tent",
        }
    }
}

/// A thin lens: its `aperture` (the diameter of the opening, in scene units; 0 is a
/// pinhole) and the distance along the view direction at which it is in focus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lens {
    pub aperture: f32,
    pub focus_distance: f32,
}

impl Lens {
    /// A pinhole: everything in focus.
    pub const PINHOLE: Lens = Lens {
        aperture: 0.0,
        focus_distance: 1.0,
    };

    /// Whether the tracer can use this lens: a focus distance that is a finite positive
    /// number, and an aperture from 0 (a pinhole) to twice the focus distance. The upper
    /// bound is geometry: the rays from the rim of an opening of diameter `A` to the point
    /// in focus at distance `F` make a cone of half-angle `atan(A / 2F)`, 45° at `A = 2F`;
    /// wider than that the "thin lens" is a wide-angle lens no camera has (in air a lens'
    /// f-number is at least 0.5), and as `A` grows the rays start so far from the camera
    /// that `f32` cannot place them (at `--aperture 1e30` every ray sees the sky). The
    /// reason, one line, when not.
    pub fn check(&self) -> Result<(), String> {
        let (a, f) = (self.aperture, self.focus_distance);
        if !(f.is_finite() && f > 0.0) {
            return Err(format!(
                "the lens' focus distance {f} is not a finite positive number"
            ));
        }
        if !(a.is_finite() && a >= 0.0) {
            return Err(format!(
                "the lens' aperture {a} is not a finite number of 0 or more"
            ));
        }
        if a > 2.0 * f {
            return Err(format!(
                "the lens' aperture {a} is wider than twice its focus distance {f} \
                 (a cone of rays wider than 90° to the point in focus)"
            ));
        }
        Ok(())
    }
}

impl Default for Sampling {
    fn default() -> Self {
        Sampling::PINHOLE
    }
}

impl Sampling {
    /// R2 sub-pixel offsets through a pinhole: chapters 1–9.
    pub const PINHOLE: Sampling = Sampling {
        sampler: Sampler::R2,
        seed: 0,
        lens: Lens::PINHOLE,
        filter: Filter::Box,
    };

    // ANCHOR: primary_ray
    /// The primary ray of sample `k` of `n` of pixel `(i, j)`: through the point the sampler
    /// gives in the pixel and, with a lens, from the point it gives on the lens towards
    /// where the pinhole ray meets the plane of focus.
    #[inline]
    pub fn primary_ray(&self, camera: &Camera, (i, j): (u32, u32), k: u32, n: u32) -> Ray {
        self.weighted_ray(camera, (i, j), k, n).0
    }

    /// [`Sampling::primary_ray`] and the weight the filter gives its sample (1 for the box).
    #[inline]
    pub fn weighted_ray(&self, camera: &Camera, (i, j): (u32, u32), k: u32, n: u32) -> (Ray, f32) {
        // Chapters 1–9: R2 through a pinhole, box filter: chapter 1's ray.
        let plain = self.sampler == Sampler::R2 && self.filter == Filter::Box;
        if plain && !(self.lens.aperture > 0.0) {
            return (camera.primary_ray(i, j, k), 1.0);
        }
        let s = SampleIndex {
            pixel: (i, j),
            k,
            n,
            seed: self.seed,
        };
        let o = self.sampler.point(s, 0);
        // The tent spreads the pixel's samples over the 2 × 2 square around its centre.
        let (o, weight) = match self.filter {
            Filter::Box => (o, 1.0),
            Filter::Tent => {
                let p = 2.0 * o - DVec2::splat(0.5);
                let d = (p - DVec2::splat(0.5)).abs();
                (p, ((1.0 - d.x) * (1.0 - d.y)) as f32)
            }
        };
        let pinhole = camera.ray_at(i as f32 + o.x as f32, j as f32 + o.y as f32);
        if !(self.lens.aperture > 0.0) {
            return (pinhole, weight);
        }
        (
            self.lens
                .lens_ray(camera, &pinhole, self.sampler.point(s, 1)),
            weight,
        )
    }
    // ANCHOR_END: primary_ray
}

impl Lens {
    // ANCHOR: lens_ray
    /// The thin lens's ray for the pinhole ray `pinhole` and the lens sample `u ∈ [0, 1)²`:
    /// from the point of the lens disk (diameter `aperture`, across the view at the eye)
    /// that `u` stands for, to where the pinhole ray crosses the plane of focus.
    pub fn lens_ray(&self, camera: &Camera, pinhole: &Ray, u: DVec2) -> Ray {
        // Every ray of this pixel point meets the pinhole ray where it crosses the plane of
        // focus, at distance F along the view direction w.
        let focus = camera.on_plane_of_focus(pinhole, self.focus_distance);
        let d = concentric_disk(u) * f64::from(self.aperture / 2.0);
        let origin = camera.position() + d.x as f32 * camera.u() + d.y as f32 * camera.v();
        // A lens point that rounds onto the point in focus (a focus distance below the
        // spacing of f32 at the camera) has no direction to it: that ray is the pinhole's.
        Ray::new(origin, focus - origin).unwrap_or(*pinhole)
    }
    // ANCHOR_END: lens_ray
}
