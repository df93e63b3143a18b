//! Sobol's sequence, scrambled the way Owen scrambles it: the `sobol` sampler.
//!
//! Sobol's point `k` in dimension `j` is built bit by bit: each set bit `i` of `k` adds (in
//! binary, without carry: XOR) one fixed binary fraction, the *direction number* `v[j][i]`.
//! Dimension 0's are `1/2, 1/4, 1/8, …`, so its points are `k`'s bits mirrored, the base-2
//! radical inverse, as in Halton's first dimension. The other dimensions' come from a
//! primitive polynomial over the two-element field and a few starting numbers (Joe and Kuo,
//! "Constructing Sobol sequences with better two-dimensional projections", SIAM J. Sci.
//! Comput. 30, 2008, whose first dimensions are written out below). What that buys: any
//! `2^m` consecutive points from a multiple of `2^m` are a net, stratified at once in the
//! first dimensions together, not only pair by pair. In dimensions 0 and 1 each box of a
//! grid of `2^a × 2^b` boxes with `a + b = m` (every shape of area `2^(−m)`, from a row of
//! strips to a column of them) holds exactly one of the first `2^m` points.
//!
//! The same points in every pixel would make the same pattern of error in every pixel, so
//! each pixel's are scrambled, dimension by dimension, by a *nested* permutation (Owen's
//! scrambling): whether bit `i` of a coordinate flips depends only on the bits above it
//! (the halves, quarters, eighths… the point is in). Such a permutation moves whole boxes of
//! every size onto whole boxes, so the net stays a net, while each point is uniformly
//! distributed over the square: the estimate is unbiased. [`nested_scramble`] is a cheap
//! hash with that property (Laine and Karras's, with Burley's constants; Burley,
//! "Practical hash-based Owen scrambling", JCGT 9(4), 2020).

/// The dimensions whose direction numbers the table holds: four pairs, `2 + j` for `j` in
/// 0..2 after the pixel (pair 0) and the lens (pair 1). Who asks for pairs 2 and 3 is the
/// chapter's trace: chapter 10's area lights take pair `2 + index`, the lights 0 and 1 at
/// every bounce ([`crate::tracer::Tracer::light_points`]); chapter 11's card takes pair
/// `2 + depth`, its one light at the first two hits. A pair past these (a third light, or
/// the card's light three or more bounces deep) reuses dimensions 0 and 1 with its own
/// scramble and its own order of the points.
pub const DIMENSIONS: usize = 8;

/// Joe and Kuo's `(s, a, m)` for dimensions 1 to 7: the degree `s` of the primitive
/// polynomial, its inner coefficients `a` as bits, and its `s` starting numbers `m`
/// (odd, `m_i < 2^i`).
const JOE_KUO: [(u32, u32, [u32; 5]); DIMENSIONS - 1] = [
    (1, 0, [1, 0, 0, 0, 0]),
    (2, 1, [1, 3, 0, 0, 0]),
    (3, 1, [1, 3, 1, 0, 0]),
    (3, 2, [1, 1, 1, 0, 0]),
    (4, 1, [1, 1, 3, 3, 0]),
    (4, 4, [1, 3, 5, 13, 0]),
    (5, 2, [1, 1, 5, 5, 17]),
];

/// The direction numbers, as 32-bit fractions: `V[j][i]` is `v[j][i+1] · 2^32`.
static V: [[u32; 32]; DIMENSIONS] = directions();

/// Sobol's recurrence: for the polynomial `x^s + a_1 x^(s−1) + … + a_(s−1) x + 1`,
/// `m_i = 2 a_1 m_(i−1) ⊕ 4 a_2 m_(i−2) ⊕ … ⊕ 2^s m_(i−s) ⊕ m_(i−s)`, and `v_i = m_i / 2^i`.
const fn directions() -> [[u32; 32]; DIMENSIONS] {
    let mut v = [[0u32; 32]; DIMENSIONS];
    let mut i = 0;
    while i < 32 {
        v[0][i] = 1 << (31 - i);
        i += 1;
    }
    let mut j = 1;
    while j < DIMENSIONS {
        let (s, a, m) = JOE_KUO[j - 1];
        let s = s as usize;
        // m_i as a 32-bit fraction: m_i << (32 − i) for i = 1..=32 (index i − 1).
        let mut i = 0;
        while i < 32 {
            v[j][i] = if i < s {
                m[i] << (31 - i)
            } else {
                // In fractions: v_i = ⊕_k a_k v_(i−k) ⊕ v_(i−s) ⊕ v_(i−s) / 2^s.
                let mut x = v[j][i - s] ^ (v[j][i - s] >> s);
                let mut k = 1;
                while k < s {
                    if (a >> (s - 1 - k)) & 1 == 1 {
                        x ^= v[j][i - k];
                    }
                    k += 1;
                }
                x
            };
            i += 1;
        }
        j += 1;
    }
    v
}

/// The pairs of dimensions the sampler takes together: `2p` and `2p + 1`.
pub const PAIRS: usize = DIMENSIONS / 2;

/// The direction numbers of each pair, both in one word with their bits reversed, the form
/// [`scrambled_pair`] works in: `WORDS[p][i]` holds `v[2p][i]` reversed in its high half
/// and `v[2p + 1][i]` reversed in its low half.
static WORDS: [[u64; 32]; PAIRS] = pair_words();

/// Each pair's points for the six low bits of `k` (`k mod 64`), XORed in advance.
static LOW: [[u64; 64]; PAIRS] = low_points();

const fn pair_words() -> [[u64; 32]; PAIRS] {
    let mut w = [[0u64; 32]; PAIRS];
    let mut p = 0;
    while p < PAIRS {
        let mut i = 0;
        while i < 32 {
            let (x, y) = (V[2 * p][i].reverse_bits(), V[2 * p + 1][i].reverse_bits());
            w[p][i] = (x as u64) << 32 | y as u64;
            i += 1;
        }
        p += 1;
    }
    w
}

const fn low_points() -> [[u64; 64]; PAIRS] {
    let words = pair_words();
    let mut t = [[0u64; 64]; PAIRS];
    let mut p = 0;
    while p < PAIRS {
        let mut k: usize = 1;
        while k < 64 {
            // k's lowest set bit, and the point of k without it, made already.
            let i = k.trailing_zeros() as usize;
            t[p][k] = t[p][k & (k - 1)] ^ words[p][i];
            k += 1;
        }
        p += 1;
    }
    t
}

/// Sobol's point `k` in dimension `j < DIMENSIONS`, as a 32-bit fraction: the XOR of the
/// direction numbers of `k`'s set bits. The plain form, for the tests; the sampler uses
/// [`scrambled_pair`].
pub fn sobol(k: u32, j: usize) -> u32 {
    (0..32)
        .filter(|i| k >> i & 1 == 1)
        .fold(0, |x, i| x ^ V[j][i])
}

/// Dimensions `2p` and `2p + 1` of Sobol's point `k`, each scrambled by its own seed with
/// [`nested_scramble`], as 32-bit fractions: the same numbers as
/// `nested_scramble(sobol(k, 2p), seeds.0)` and its twin, made faster. It works with the
/// bits reversed throughout (the XOR of reversed numbers is the reversed XOR), both
/// dimensions in one word, and turns them back once, at the end; `k`'s six low bits come
/// from a table (the card asks for some 47 million points at 512×512, at most 64 samples
/// to a pixel: a pixel and a lens point for each of its 16.8 million samples, and a light
/// point for each of its 13.1 million shadow rays).
#[inline]
pub fn scrambled_pair(k: u32, p: usize, seeds: (u32, u32)) -> (u32, u32) {
    let mut xy = LOW[p][(k & 63) as usize];
    let mut high = k >> 6;
    while high != 0 {
        xy ^= WORDS[p][6 + high.trailing_zeros() as usize];
        high &= high - 1;
    }
    let x = permute_reversed((xy >> 32) as u32, seeds.0);
    let y = permute_reversed(xy as u32, seeds.1);
    // Reversing the 64 bits reverses each half and swaps them.
    let yx = (u64::from(x) << 32 | u64::from(y)).reverse_bits();
    (yx as u32, (yx >> 32) as u32)
}

/// A nested permutation of the 32-bit fractions, drawn by `seed`: bit `i` (counting from
/// the top, the half the number is in) is flipped or not by a function of the seed and of
/// the bits above it only.
pub fn nested_scramble(x: u32, seed: u32) -> u32 {
    permute_reversed(x.reverse_bits(), seed).reverse_bits()
}

/// [`nested_scramble`] on the reversed bits, where "above" has become "below": both an
/// addition and `x ^= x·c` for an even `c` change a bit by the bits below it alone (a carry
/// runs upwards; an even `c` shifts every product term up by at least one place).
#[inline]
fn permute_reversed(mut x: u32, seed: u32) -> u32 {
    x = x.wrapping_add(seed);
    x ^= x.wrapping_mul(0x6c50_b47c);
    x ^= x.wrapping_mul(0xb82f_1e52);
    x ^= x.wrapping_mul(0xc7af_e638);
    x ^= x.wrapping_mul(0x8d22_f6e6);
    x
}

/// A 32-bit fraction as a number in `[0, 1)`.
#[inline]
pub fn fraction(x: u32) -> f64 {
    f64::from(x) * (1.0 / (1u64 << 32) as f64)
}
