//! The Halton sequence: the radical inverse of the sample's index in one base per dimension
//! (chapter 10's `halton` sampler takes bases 2 and 3).

use glam::DVec2;

/// The radical inverse of `k` in base `b`: `k`'s digits in base `b`, mirrored about the
/// point (k = 6 = 110₂ → 0.011₂ = 0.375).
pub fn radical_inverse(mut k: u32, b: u32) -> f64 {
    let (mut x, mut scale) = (0.0, 1.0 / f64::from(b));
    while k > 0 {
        x += f64::from(k % b) * scale;
        k /= b;
        scale /= f64::from(b);
    }
    x
}

/// Point `k` of the Halton sequence in bases `b1` and `b2`.
pub fn halton(k: u32, b1: u32, b2: u32) -> DVec2 {
    DVec2::new(radical_inverse(k, b1), radical_inverse(k, b2))
}

/// [`halton`]`(k, 2, 3)`, the same numbers, made faster: in base 2 the mirrored digits are
/// `k`'s bits reversed, and base 3 known in advance lets the compiler divide by 3 with a
/// multiplication (a division by a number known only at run time costs tens of cycles, and
/// chapter 11's card asks for some 50 million points).
pub fn halton_2_3(k: u32) -> DVec2 {
    let x = f64::from(k.reverse_bits()) / (1u64 << 32) as f64;
    let (mut k3, mut y, mut scale) = (k, 0.0, 1.0 / 3.0);
    while k3 > 0 {
        y += f64::from(k3 % 3) * scale;
        k3 /= 3;
        scale /= 3.0;
    }
    DVec2::new(x, y)
}
