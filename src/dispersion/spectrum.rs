//! Colour from a spectrum: the CIE 1931 2° colour-matching functions, XYZ, linear sRGB, and
//! the weights that turn one wavelength's ray into its share of a pixel's colour.
//!
//! The eye's response to light of wavelength λ is three numbers, the colour-matching
//! functions `x̄(λ)`, `ȳ(λ)`, `z̄(λ)` of the CIE 1931 standard observer (2° field). A
//! spectrum `S(λ)` has the colour `X = ∫ S x̄ dλ`, `Y = ∫ S ȳ dλ`, `Z = ∫ S z̄ dλ`, and linear
//! sRGB is a fixed 3×3 matrix away from XYZ ([`XYZ_TO_SRGB`]).
//!
//! The workbook's scenes are RGB: lights and surfaces have RGB colours, and only the index
//! of refraction depends on the wavelength. A ray of one wavelength therefore comes back with
//! an RGB colour, and the pixel is the sum, over the wavelengths traced, of that colour times
//! the wavelength's RGB *weight*: the band of the spectrum it stands for, turned into sRGB
//! ([`band_weight`]). The weights are balanced so that the whole visible range, 380–780 nm,
//! sums to RGB white `(1, 1, 1)`: light that every wavelength sees alike comes back the colour
//! it has with dispersion off. (An equal-energy spectrum is not quite sRGB's white, D65;
//! the balance is a per-channel scale, listed by [`balance`].)

use glam::Vec3;

/// The first and last wavelengths of the table, in nanometres.
pub const VISIBLE: (f32, f32) = (380.0, 780.0);
/// The table's step, in nanometres.
const STEP: f64 = 5.0;

/// The CIE 1931 2° standard observer's colour-matching functions `[x̄, ȳ, z̄]` from 380 to
/// 780 nm in steps of 5 nm, as tabulated by the CIE (CIE 15:2004, table T.4; the same
/// values are published by the Colour & Vision Research Laboratory, cvrl.org). `ȳ` is the
/// photopic luminous efficiency, 1 at 555 nm.
// The CIE's printed digits, kept as printed (f32 rounds a few of them in the last place).
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const CIE_1931: [[f32; 3]; 81] = [
    [0.001368, 0.000039, 0.006450], // 380
    [0.002236, 0.000064, 0.010550], // 385
    [0.004243, 0.000120, 0.020050], // 390
    [0.007650, 0.000217, 0.036210], // 395
    [0.014310, 0.000396, 0.067850], // 400
    [0.023190, 0.000640, 0.110200], // 405
    [0.043510, 0.001210, 0.207400], // 410
    [0.077630, 0.002180, 0.371300], // 415
    [0.134380, 0.004000, 0.645600], // 420
    [0.214770, 0.007300, 1.039050], // 425
    [0.283900, 0.011600, 1.385600], // 430
    [0.328500, 0.016840, 1.622960], // 435
    [0.348280, 0.023000, 1.747060], // 440
    [0.348060, 0.029800, 1.782600], // 445
    [0.336200, 0.038000, 1.772110], // 450
    [0.318700, 0.048000, 1.744100], // 455
    [0.290800, 0.060000, 1.669200], // 460
    [0.251100, 0.073900, 1.528100], // 465
    [0.195360, 0.090980, 1.287640], // 470
    [0.142100, 0.112600, 1.041900], // 475
    [0.095640, 0.139020, 0.812950], // 480
    [0.057950, 0.169300, 0.616200], // 485
    [0.032010, 0.208020, 0.465180], // 490
    [0.014700, 0.258600, 0.353300], // 495
    [0.004900, 0.323000, 0.272000], // 500
    [0.002400, 0.407300, 0.212300], // 505
    [0.009300, 0.503000, 0.158200], // 510
    [0.029100, 0.608200, 0.111700], // 515
    [0.063270, 0.710000, 0.078250], // 520
    [0.109600, 0.793200, 0.057250], // 525
    [0.165500, 0.862000, 0.042160], // 530
    [0.225750, 0.914850, 0.029840], // 535
    [0.290400, 0.954000, 0.020300], // 540
    [0.359700, 0.980300, 0.013400], // 545
    [0.433450, 0.994950, 0.008750], // 550
    [0.512050, 1.000000, 0.005750], // 555
    [0.594500, 0.995000, 0.003900], // 560
    [0.678400, 0.978600, 0.002750], // 565
    [0.762100, 0.952000, 0.002100], // 570
    [0.842500, 0.915400, 0.001800], // 575
    [0.916300, 0.870000, 0.001650], // 580
    [0.978600, 0.816300, 0.001400], // 585
    [1.026300, 0.757000, 0.001100], // 590
    [1.056700, 0.694900, 0.001000], // 595
    [1.062200, 0.631000, 0.000800], // 600
    [1.045600, 0.566800, 0.000600], // 605
    [1.002600, 0.503000, 0.000340], // 610
    [0.938400, 0.441200, 0.000240], // 615
    [0.854450, 0.381000, 0.000190], // 620
    [0.751400, 0.321000, 0.000100], // 625
    [0.642400, 0.265000, 0.000050], // 630
    [0.541900, 0.217000, 0.000030], // 635
    [0.447900, 0.175000, 0.000020], // 640
    [0.360800, 0.138200, 0.000010], // 645
    [0.283500, 0.107000, 0.000000], // 650
    [0.218700, 0.081600, 0.000000], // 655
    [0.164900, 0.061000, 0.000000], // 660
    [0.121200, 0.044580, 0.000000], // 665
    [0.087400, 0.032000, 0.000000], // 670
    [0.063600, 0.023200, 0.000000], // 675
    [0.046770, 0.017000, 0.000000], // 680
    [0.032900, 0.011920, 0.000000], // 685
    [0.022700, 0.008210, 0.000000], // 690
    [0.015840, 0.005723, 0.000000], // 695
    [0.011359, 0.004102, 0.000000], // 700
    [0.008111, 0.002929, 0.000000], // 705
    [0.005790, 0.002091, 0.000000], // 710
    [0.004109, 0.001484, 0.000000], // 715
    [0.002899, 0.001047, 0.000000], // 720
    [0.002049, 0.000740, 0.000000], // 725
    [0.001440, 0.000520, 0.000000], // 730
    [0.001000, 0.000361, 0.000000], // 735
    [0.000690, 0.000249, 0.000000], // 740
    [0.000476, 0.000172, 0.000000], // 745
    [0.000332, 0.000120, 0.000000], // 750
    [0.000235, 0.000085, 0.000000], // 755
    [0.000166, 0.000060, 0.000000], // 760
    [0.000117, 0.000042, 0.000000], // 765
    [0.000083, 0.000030, 0.000000], // 770
    [0.000059, 0.000021, 0.000000], // 775
    [0.000042, 0.000015, 0.000000], // 780
];

/// Linear sRGB from CIE XYZ (IEC 61966-2-1, the sRGB standard; D65 white).
pub const XYZ_TO_SRGB: [[f32; 3]; 3] = [
    [3.2406, -1.5372, -0.4986],
    [-0.9689, 1.8758, 0.0415],
    [0.0557, -0.2040, 1.0570],
];

/// `M·v` for a row-major 3×3 matrix.
pub fn mat_mul(m: &[[f32; 3]; 3], v: Vec3) -> Vec3 {
    let row = |r: [f32; 3]| r[0] * v.x + r[1] * v.y + r[2] * v.z;
    Vec3::new(row(m[0]), row(m[1]), row(m[2]))
}

/// The colour-matching functions at `lambda` nm, `(x̄, ȳ, z̄)`, interpolated linearly between
/// the table's rows; 0 outside 380–780 nm.
pub fn cmf(lambda: f32) -> Vec3 {
    let s = (f64::from(lambda) - f64::from(VISIBLE.0)) / STEP;
    if !(0.0..=80.0).contains(&s) {
        return Vec3::ZERO;
    }
    let k = (s.floor() as usize).min(79);
    let t = (s - k as f64) as f32;
    Vec3::from(CIE_1931[k]).lerp(Vec3::from(CIE_1931[k + 1]), t)
}

/// `∫ cmf dλ` from 380 nm to `lambda` (the integral of the linear interpolation, exact), in
/// XYZ, with `∫ ȳ` over the whole range normalised to 1.
pub fn cumulative_xyz(lambda: f32) -> Vec3 {
    let s = ((f64::from(lambda) - f64::from(VISIBLE.0)) / STEP).clamp(0.0, 80.0);
    let k = (s.floor() as usize).min(79);
    let t = s - k as f64;
    let (a, b) = (CIE_1931[k], CIE_1931[k + 1]);
    let mut out = [0.0f32; 3];
    for c in 0..3 {
        let (a, b) = (f64::from(a[c]), f64::from(b[c]));
        let within = (a * t + 0.5 * (b - a) * t * t) * STEP;
        out[c] = ((CUMULATIVE[k][c] + within) / CUMULATIVE[80][1]) as f32;
    }
    Vec3::from(out)
}

/// `∫ cmf dλ` from 380 nm to each row of the table, by trapezoids (exact for the linear
/// interpolation): `CUMULATIVE[80][1]`, `∫ ȳ` over 380–780 nm, is 106.857 nm.
const CUMULATIVE: [[f64; 3]; 81] = {
    let mut sum = [[0.0f64; 3]; 81];
    let mut i = 1;
    while i < 81 {
        let mut c = 0;
        while c < 3 {
            let (a, b) = (CIE_1931[i - 1][c] as f64, CIE_1931[i][c] as f64);
            sum[i][c] = sum[i - 1][c] + 0.5 * (a + b) * STEP;
            c += 1;
        }
        i += 1;
    }
    sum
};

/// The linear sRGB of an equal-energy spectrum over 380–780 nm with luminance `Y = 1`
/// (about `(1.205, 0.948, 0.909)`): what [`band_weight`] divides by, channel by channel, so
/// that the whole range comes to white.
pub fn balance() -> Vec3 {
    *BALANCE
}

/// [`balance`], worked out once: [`band_weight`] divides by it, and is called twice per band
/// at every dispersive hit.
static BALANCE: std::sync::LazyLock<Vec3> =
    std::sync::LazyLock::new(|| mat_mul(&XYZ_TO_SRGB, cumulative_xyz(VISIBLE.1)));

/// The RGB weight of the band of wavelengths `[from, to]` nm: its share of an equal-energy
/// spectrum's colour in linear sRGB, balanced so that the bands of a partition of 380–780 nm
/// sum to `(1, 1, 1)`. A channel can be negative: no mix of sRGB's primaries matches a pure
/// spectral colour, and the negative parts are cancelled by the neighbouring bands.
pub fn band_weight(from: f32, to: f32) -> Vec3 {
    let xyz = cumulative_xyz(to) - cumulative_xyz(from);
    mat_mul(&XYZ_TO_SRGB, xyz) / balance()
}

/// A colour to draw light of `lambda` nm with: its sRGB colour with the channels sRGB
/// cannot show (negative ones) cut to 0, and the brightest channel scaled to 1 (for
/// diagrams). Cutting, not desaturating towards white: adding white to lift a negative
/// green at 650 nm lifted blue too, and drew the red end pink.
pub fn display_color(lambda: f32) -> Vec3 {
    let rgb = (mat_mul(&XYZ_TO_SRGB, cmf(lambda)) / balance()).max(Vec3::ZERO);
    let max = rgb.max_element();
    if max > 0.0 { rgb / max } else { Vec3::ONE }
}

#[cfg(test)]
mod tests {
    use super::display_color;

    #[test]
    fn the_red_end_is_drawn_red_and_the_violet_end_blue_violet() {
        // At 650 nm the colour-matching functions give x̄ = 0.2835, ȳ = 0.1070, z̄ = 0:
        // linear sRGB ≈ (0.754, −0.075, −0.006), a red that sRGB cannot show because of its
        // negative green. Cutting the negative channels leaves red alone; desaturating
        // towards white (adding 0.075 to every channel) would give blue 0.07 of red, which
        // sRGB's curve shows as a pink (blue at 0.3 of full scale).
        let red = display_color(650.0);
        assert!(
            red.x == 1.0 && red.y < 0.02 && red.z < 0.02,
            "650 nm is drawn as {red}: it should be red, not pink (no blue, no green)"
        );
        let violet = display_color(420.0);
        assert!(
            violet.z == 1.0 && violet.y < 0.05 && violet.x < 0.6,
            "420 nm is drawn as {violet}: it should be blue-violet"
        );
        let green = display_color(530.0);
        assert!(
            green.y == 1.0 && green.z < 0.5,
            "530 nm is drawn as {green}: it should be green"
        );
    }
}
