//! The same `sin_cos`, one value at a time, for builds with debug assertions.
//!
//! At `opt-level = 0` every operation on `wide`'s vectors is a function call:
//! the four-lane [`sin_cos_f64x4`](super::sin_cos_f64x4) took 2.7 µs there,
//! and a body 3-2-1 `base_to_body` 4.3 µs, where plain `f64` arithmetic is
//! one instruction an operation even unoptimised. Where debug assertions are
//! on (the `dev` and `test` profiles, which is where a user first runs the
//! crate and where a simulation's test suite runs), [`super::packed`] and
//! [`super::lanes`] therefore call these functions instead, one angle at a
//! time.
//!
//! Each function is the lane code of the module above written for one lane:
//! the same operations on the same constants in the same order, so every
//! result is the same to the bit as the SIMD form's, in every profile
//! (`tests/tests/debug_bits.rs` compares a debug build's results with a
//! release build's). The one choice a lane makes implicitly is whether a
//! multiply-add is fused: `wide` fuses it where the target has FMA (x86) or
//! NEON (aarch64) and rounds the product and the sum separately otherwise,
//! and [`FUSED`] makes the same choice from the same target features. The
//! bit operations of the quadrant fix-up act on `to_bits` as the vector
//! code's casts do.

use super::{
    C32, COS_COEFFICIENTS as C, FAST_LIMIT, FAST_LIMIT_F32, FRAC_2_PI, HALF_PI_PARTS,
    HALF_PI_PARTS_F32, ROUNDER, ROUNDER_F32, S32, SIN_COEFFICIENTS as S,
};

/// Whether `wide`'s `mul_add`, `mul_sub` and `mul_neg_add` round once (FMA
/// on x86, NEON on aarch64) or twice, for both widths.
const FUSED: bool = cfg!(any(
    target_feature = "fma",
    all(target_arch = "aarch64", target_feature = "neon")
));

/// Multiply-add as a vector lane does it.
/// (`ComplexField::mul_add` is `f64::mul_add` with `std` and libm's `fma`
/// without.)
macro_rules! fused {
    ($t:ty) => {
        /// `a·b + c`.
        #[inline(always)]
        pub(super) fn mul_add(a: $t, b: $t, c: $t) -> $t {
            if FUSED {
                <$t as ComplexField>::mul_add(a, b, c)
            } else {
                a * b + c
            }
        }
        /// `a·b − c`.
        #[inline(always)]
        pub(super) fn mul_sub(a: $t, b: $t, c: $t) -> $t {
            if FUSED {
                <$t as ComplexField>::mul_add(a, b, -c)
            } else {
                a * b - c
            }
        }
        /// `c − a·b`.
        #[inline(always)]
        pub(super) fn mul_neg_add(a: $t, b: $t, c: $t) -> $t {
            if FUSED {
                <$t as ComplexField>::mul_add(-a, b, c)
            } else {
                c - a * b
            }
        }
    };
}

mod f64_ops {
    use super::FUSED;
    use nalgebra::ComplexField;
    fused!(f64);
}
mod f32_ops {
    use super::FUSED;
    use nalgebra::ComplexField;
    fused!(f32);
}
use f32_ops as o32;
use f64_ops as o64;

/// Steps 1 and 2: `r_hi`, `r_lo` and the rounder's bits (low two: k mod 4).
#[inline(always)]
fn reduce(x: f64) -> (f64, f64, u64) {
    let [p1, p2, p3] = [P1, P2, P3];
    let t = o64::mul_add(x, FRAC_2_PI, ROUNDER);
    let k = t - ROUNDER;
    let t1 = o64::mul_neg_add(k, p1, x);
    let w = k * p2;
    let hi = t1 - w;
    let lo = o64::mul_neg_add(k, p3, (t1 - hi) - w);
    (hi, lo, t.to_bits())
}

/// [`reduce`] in `f32`.
#[inline(always)]
fn reduce_f32(x: f32) -> (f32, f32, u32) {
    let [p1, p2, p3] = [P1_F32, P2_F32, P3_F32];
    let t = o32::mul_add(x, core::f32::consts::FRAC_2_PI, ROUNDER_F32);
    let k = t - ROUNDER_F32;
    let t1 = o32::mul_neg_add(k, p1, x);
    let w = k * p2;
    let hi = t1 - w;
    let lo = o32::mul_neg_add(k, p3, (t1 - hi) - w);
    (hi, lo, t.to_bits())
}

// Single constants, not elements of the arrays: unoptimised, indexing a
// constant array first copies all of it.
/// π/2's parts, as single constants.
const P1: f64 = HALF_PI_PARTS[0];
const P2: f64 = HALF_PI_PARTS[1];
const P3: f64 = HALF_PI_PARTS[2];
const P1_F32: f32 = HALF_PI_PARTS_F32[0];
const P2_F32: f32 = HALF_PI_PARTS_F32[1];
const P3_F32: f32 = HALF_PI_PARTS_F32[2];
const S0: f64 = S[0];
const S0_F32: f32 = S32[0] as f32;
/// The sine's coefficients after the first, `S1` (`f64`) and `−1/3!`
/// (`f32`), which the kernels add separately.
const SIN_TAIL: [f64; 5] = [S[1], S[2], S[3], S[4], S[5]];
/// The `f32` sine's.
const SIN32_TAIL: [f64; 3] = [S32[1], S32[2], S32[3]];

/// Estrin's scheme as the vector `estrin`, `(p0 + z²·p2) + z⁴·p4` with
/// `pi = c[i] + c[i+1]·z`, written out for each length the kernels use (no
/// closure, slice or array copy, which cost calls of their own unoptimised): three
/// coefficients, `p2 = c[2]`.
#[inline(always)]
fn estrin3(z: f64, c: &[f64; 3]) -> f64 {
    o64::mul_add(z * z, c[2], o64::mul_add(c[1], z, c[0]))
}

/// Four coefficients.
#[inline(always)]
fn estrin4(z: f64, c: &[f64; 4]) -> f64 {
    o64::mul_add(
        z * z,
        o64::mul_add(c[3], z, c[2]),
        o64::mul_add(c[1], z, c[0]),
    )
}

/// Five coefficients, `p4 = c[4]`.
#[inline(always)]
fn estrin5(z: f64, c: &[f64; 5]) -> f64 {
    let z2 = z * z;
    let low = o64::mul_add(z2, o64::mul_add(c[3], z, c[2]), o64::mul_add(c[1], z, c[0]));
    o64::mul_add(z2 * z2, c[4], low)
}

/// Six coefficients.
#[inline(always)]
fn estrin6(z: f64, c: &[f64; 6]) -> f64 {
    let z2 = z * z;
    let low = o64::mul_add(z2, o64::mul_add(c[3], z, c[2]), o64::mul_add(c[1], z, c[0]));
    o64::mul_add(z2 * z2, o64::mul_add(c[5], z, c[4]), low)
}

/// [`estrin3`] in `f32`, the coefficients rounded to `f32` as the vector
/// form's `splat(c[i] as f32)`.
#[inline(always)]
fn estrin3_f32(z: f32, c: &[f64; 3]) -> f32 {
    o32::mul_add(
        z * z,
        c[2] as f32,
        o32::mul_add(c[1] as f32, z, c[0] as f32),
    )
}

/// Step 4 for `f64`: swap on bit 0 of k, signs from bits 1 of k and k + 1.
#[inline(always)]
fn unfold(s: f64, c: f64, quadrant: u64) -> (f64, f64) {
    let (sin, cos) = if quadrant & 1 == 0 { (s, c) } else { (c, s) };
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = sin_sign ^ (quadrant << 63);
    (
        f64::from_bits(sin.to_bits() ^ sin_sign),
        f64::from_bits(cos.to_bits() ^ cos_sign),
    )
}

/// Step 4 for `f32`.
#[inline(always)]
fn unfold_f32(s: f32, c: f32, quadrant: u32) -> (f32, f32) {
    let (sin, cos) = if quadrant & 1 == 0 { (s, c) } else { (c, s) };
    let sin_sign = (quadrant & 2) << 30;
    let cos_sign = sin_sign ^ (quadrant << 31);
    (
        f32::from_bits(sin.to_bits() ^ sin_sign),
        f32::from_bits(cos.to_bits() ^ cos_sign),
    )
}

/// The lanes outside the fast path (|x| above the limit, or NaN), by libm.
#[inline(always)]
pub(super) fn outside(x: f64) -> bool {
    x.is_nan() || x.abs() > FAST_LIMIT
}

/// One lane of [`sin_cos_f64x4`](super::sin_cos_f64x4).
#[cfg_attr(debug_assertions, inline(never))]
#[must_use]
pub fn sin_cos_f64(x: f64) -> (f64, f64) {
    if outside(x) {
        return <f64 as nalgebra::ComplexField>::sin_cos(x);
    }
    fast_f64(x)
}

/// [`sin_cos_f64`] inside the fast path, without a branch: the run-time
/// AVX2 batches evaluate it on every lane at once and recompute the lanes
/// [`outside`] it.
#[inline(always)]
pub(super) fn fast_f64(x: f64) -> (f64, f64) {
    let (r, lo, quadrant) = reduce(x);
    let z = r * r;
    let v = z * r;
    let p = estrin5(z, &SIN_TAIL);
    let hz = 0.5 * z;
    let s = r - o64::mul_neg_add(v, o64::mul_add(z, p, S0), o64::mul_sub(hz, lo, lo));
    let q = estrin6(z, &C);
    let w1 = 1.0 - hz;
    let c = w1 + (((1.0 - w1) - hz) + o64::mul_sub(z * z, q, r * lo));
    unfold(s, c, quadrant)
}

/// One lane of the widened `f32` path: the reduction in `f64`, the short
/// polynomials, not yet rounded.
#[inline(always)]
fn sin_cos_f64_for_f32(x: f64) -> (f64, f64) {
    if outside(x) {
        return <f64 as nalgebra::ComplexField>::sin_cos(x);
    }
    let (r, lo, quadrant) = reduce(x);
    let r = r + lo;
    let z = r * r;
    let s = o64::mul_add(r * z, estrin4(z, &S32), r);
    let c = o64::mul_add(z * z, estrin3(z, &C32), o64::mul_neg_add(0.5, z, 1.0));
    unfold(s, c, quadrant)
}

/// One lane of [`sin_cos_f32x8`](super::sin_cos_f32x8).
#[cfg_attr(debug_assertions, inline(never))]
#[must_use]
pub fn sin_cos_f32(x: f32) -> (f32, f32) {
    if outside_f32(x) {
        return widened_f32(x);
    }
    fast_f32(x)
}

/// The `f32` lanes outside the fast path: NaN takes the widened path, as in
/// the lanes.
#[inline(always)]
pub(super) fn outside_f32(x: f32) -> bool {
    x.is_nan() || x.abs() > FAST_LIMIT_F32
}

/// The widened path, rounded once to `f32`.
#[inline(always)]
pub(super) fn widened_f32(x: f32) -> (f32, f32) {
    let (s, c) = sin_cos_f64_for_f32(x.into());
    (s as f32, c as f32)
}

/// [`sin_cos_f32`] inside the fast path, without a branch, as [`fast_f64`].
#[inline(always)]
pub(super) fn fast_f32(x: f32) -> (f32, f32) {
    let (r, lo, quadrant) = reduce_f32(x);
    let z = r * r;
    let v = z * r;
    let p = estrin3_f32(z, &SIN32_TAIL);
    let hz = 0.5 * z;
    let s = r - o32::mul_neg_add(v, o32::mul_add(z, p, S0_F32), o32::mul_sub(hz, lo, lo));
    let s = if x == 0.0 { x } else { s };
    let q = estrin3_f32(z, &C32);
    let w1 = 1.0 - hz;
    let c = w1 + (((1.0 - w1) - hz) + o32::mul_sub(z * z, q, r * lo));
    unfold_f32(s, c, quadrant)
}
