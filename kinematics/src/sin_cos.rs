//! The sine and cosine of several angles at once, in one SIMD register.
//!
//! Every kernel spends most of its time in `sin_cos`: three libm calls for a
//! scalar matrix, and `wide`'s polynomial for the lanes, whose `f64x4`
//! rounding to integers goes lane by lane through scalar code on every x86
//! target without AVX-512. This module is the one place the crate computes
//! sines and cosines for its kernels: [`packed`] takes the angles of one
//! kernel call (three for a matrix) and evaluates them together, in one
//! `f64x4` for `f64` and one `f32x8` for `f32`, and [`lanes`] does the same
//! for the `WideF64x4`/`WideF32x8` lanes. Any other scalar type goes through
//! its own `simd_sin_cos`. The code is safe Rust on `wide`'s vector types;
//! the type dispatch is a `TypeId` comparison that the compiler folds.
//!
//! # The algorithm (`f64`; `f32` below)
//!
//! 1. **Quadrant.** `t = x·(2/π) + 1.5·2⁵²` rounds `x·2/π` to the nearest
//!    integer `k` in the sum's last place (for |k| < 2⁵¹), so `k = t − 1.5·2⁵²`
//!    is exact and the low two bits of `t`'s representation are `k mod 4`,
//!    two's complement included: no float-to-integer conversion.
//! 2. **Reduction (Cody and Waite).** `r = x − k·π/2` with π/2 split as
//!    `HALF_PI_PARTS` `P1 + P2 + P3`: `P1` and `P2` are π/2 and its
//!    remainder rounded to 33 significant bits, so `k·P1` and `k·P2` are exact
//!    for |k| < 2²⁰, and `x − k·P1` is exact by Sterbenz's lemma.
//!    `(x − k·P1) − k·P2` is computed as a double word `r_hi + r_lo` by
//!    Dekker's Fast2Sum, `r_lo = ((x − k·P1) − r_hi) − k·P2`, and `r_lo`
//!    takes the last `−k·P3`. Fast2Sum is exact when the first term is the
//!    larger, and where it is not the sum itself is exact. For k ≠ 0,
//!    `x − k·P1` is a multiple of 2⁻⁵³ (of 2⁻²⁴ in `f32`, below) and `k·P2`
//!    of 2⁻⁶⁶ (2⁻³³), so a sum below 2⁻¹³ (2⁻⁹) has at most 53 (24)
//!    significant bits and `r_lo` comes out 0; above it
//!    `|x − k·P1| > |k·P2|`, since `|k·P2| < 2⁻¹⁴` (2⁻¹⁰) in the fast path.
//!    `P1 + P2 + P3` is π/2 to 2⁻¹²² (a test checks it against π's
//!    hexadecimal digits), so for |x| ≤ [`FAST_LIMIT`] the reduced argument's
//!    absolute error is below 2⁻¹⁰⁰; the doubles nearest the multiples of
//!    π/2, where `r` is smallest, are among the tested points.
//! 3. **Polynomials on |r| ≤ π/4.** `sin r = r + r³·S(r²)` and
//!    `cos r = 1 − r²/2 + r⁴·C(r²)`, with `S` and `C` the degree-5 minimax
//!    polynomials of Sun's fdlibm (`SIN_COEFFICIENTS`, `COS_COEFFICIENTS`
//!    from `k_sin.c` and `k_cos.c`; error below 2⁻⁵⁸ on the interval),
//!    evaluated by Estrin's scheme, with the corrections summed first so that
//!    the final addition to `r` (or to `1 − r²/2`) is the only large
//!    rounding, and `r_lo` entering at first order, `r_lo·cos r` and
//!    `−r_lo·sin r`.
//! 4. **Quadrant fix-up.** `k mod 4` swaps sine and cosine (bit 0) and sets
//!    the signs (bit 1 of `k`, and bit 1 of `k + 1`, which is bit 1 of `k`
//!    XOR bit 0), as bit operations.
//!
//! Lanes with |x| > [`FAST_LIMIT`], infinite or NaN, are recomputed by the
//! platform's scalar `sin_cos` (libm), so huge arguments get libm's full
//! Payne–Hanek reduction and non-finite ones NaN; subnormal inputs need no
//! special case (`sin x = x`, `cos x = 1`).
//!
//! **`f32`** takes the same four steps in `f32` arithmetic for
//! |x| ≤ [`FAST_LIMIT_F32`]: π/2 split as `HALF_PI_PARTS_F32` (16, 16 and
//! 24 significant bits, exact products for |k| < 2⁸, π/2 to 2⁻⁵⁹), the
//! Taylor polynomial to r⁹ for the sine and Moshier's minimax polynomial
//! to r⁸ for the cosine (Cephes's `cosf.c`), in error below 2⁻²⁸·⁵ and
//! 2⁻³²·⁴ of the value on |r| ≤ π/4 (0.04 ULP of an `f32` at most). Lanes
//! beyond it are widened to `f64` (exactly), reduced as above, evaluated
//! with the same polynomials and rounded once to `f32`.
//! Each lane's result depends on that lane alone, so the scalar kernels and
//! the lanes agree to the bit.
//!
//! # Debug builds
//!
//! At `opt-level = 0` each of `wide`'s operations is a function call, and a
//! `#[inline]` function is compiled in the crate that calls it: one
//! [`sin_cos_f64x4`] took 2.7 µs in a debug build against 25 ns in release,
//! and a body 3-2-1 `base_to_body` 4.3 µs. Where debug assertions are on
//! (the `dev` and `test` profiles), [`packed`] and [`lanes`] therefore
//! evaluate each angle with the `scalar` module's forms: the same operations
//! of the same algorithm on one `f64` or `f32` at a time, with the same choice
//! of fused or separate multiply-adds as `wide`'s for the target, so every
//! result is the same to the bit as the vector form's (a unit test compares
//! the two forms over every path of both widths, and `tests/kernel-bits`
//! compares the kernels of a debug build with a release build's). That brings
//! a debug build's `base_to_body` to about 0.24 µs with no setting asked of
//! the user. The vector functions stay un-inlined in such builds, so that
//! code calling them directly runs them as optimised as this crate was built.

//! # Accuracy
//!
//! `tests/tests/sin_cos.rs` asserts every result within 1 ULP of the exact
//! value (so it is the correctly rounded value or a neighbour; the exact
//! value from `astro-float` at 192 bits) over dense and random points to
//! |x| ≤ 10⁵, the representable neighbours of the multiples of π/2, and
//! subnormal, huge and non-finite inputs; TESTING.md records the measured
//! maxima (0.83 ULP for `f64`, 0.79 for `f32`).

use core::any::Any;

use nalgebra::SimdRealField;
use simba::simd::{AutoF32x8, AutoF64x4, AutoSimd, WideF32x8, WideF64x4};
use wide::bytemuck::cast;
use wide::{f32x8, f64x4, u32x8, u64x4};

mod scalar;

/// Whether [`packed`] and [`lanes`] go one value at a time through
/// `scalar`'s forms (the same bits, see the module docs on debug builds): where debug
/// assertions are on, on the targets whose multiply-add choice `scalar`
/// copies from `wide`.
const ONE_AT_A_TIME: bool = cfg!(all(
    debug_assertions,
    any(target_arch = "x86_64", target_arch = "aarch64")
));

/// Beyond this |x| a lane is computed by the scalar libm `sin_cos`: `k·P1`
/// and `k·P2` stay exact for |k| < 2²⁰.
pub const FAST_LIMIT: f64 = 1.0e6;

const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: adding it rounds to an integer held in the low mantissa bits.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// π/2 as `P1 + P2 + P3`: π/2 rounded to 33 significant bits, the
/// remainder rounded to 33, and the next remainder rounded to 53 (their sum
/// is π/2 to 2⁻¹²²).
pub(crate) const HALF_PI_PARTS: [f64; 3] = [
    f64::from_bits(0x3FF9_21FB_5440_0000),
    f64::from_bits(0x3DD0_B461_1A60_0000),
    f64::from_bits(0x3BA3_198A_2E03_7073),
];

/// fdlibm's `k_sin.c`: sin r ≈ r + r³(S1 + r²S2 + … + r¹⁰S6) on |r| ≤ π/4, as
/// the bit patterns fdlibm prints beside its decimals (−1.66666666666666324348e-01,
/// …; `tests/tests/sin_cos.rs` checks that both spell the same doubles).
pub(crate) const SIN_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0xBFC5_5555_5555_5549),
    f64::from_bits(0x3F81_1111_1110_F8A6),
    f64::from_bits(0xBF2A_01A0_19C1_61D5),
    f64::from_bits(0x3EC7_1DE3_57B1_FE7D),
    f64::from_bits(0xBE5A_E5E6_8A2B_9CEB),
    f64::from_bits(0x3DE5_D93A_5ACF_D57C),
];
/// fdlibm's `k_cos.c`: cos r ≈ 1 − r²/2 + r⁴(C1 + r²C2 + … + r¹⁰C6).
pub(crate) const COS_COEFFICIENTS: [f64; 6] = [
    f64::from_bits(0x3FA5_5555_5555_554C),
    f64::from_bits(0xBF56_C16C_16C1_5177),
    f64::from_bits(0x3EFA_01A0_19CB_1590),
    f64::from_bits(0xBE92_7E4F_809C_52AD),
    f64::from_bits(0x3E21_EE9E_BDB4_B1C4),
    f64::from_bits(0xBDA8_FAE9_BE88_38D4),
];
const S: [f64; 6] = SIN_COEFFICIENTS;
const C: [f64; 6] = COS_COEFFICIENTS;
/// The `f32` results' sine, the Taylor polynomial sin r ≈ r + r³(−1/3! +
/// r²/5! − r⁴/7! + r⁶/9!): on |r| ≤ π/4 the first omitted term, r¹¹/11!, is
/// below 2⁻²⁸·⁵ of the value, and with the coefficients rounded to `f32` the
/// error measures 2⁻²⁹·⁰.
const S32: [f64; 4] = [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362_880.0];
/// The `f32` results' cosine, cos r ≈ 1 − r²/2 + r⁴(C1 + r²C2 + r⁴C3) with
/// Moshier's minimax coefficients from Cephes's `cosf.c` (as `wide`'s):
/// error measured below 2⁻³²·⁴ of the value at 10⁶ evenly spaced points of
/// 0 < r ≤ π/4, with the coefficients in `f64` (the widened path) or rounded
/// to `f32`; one term shorter than the Taylor polynomial it replaced.
const C32: [f64; 3] = [
    4.166_664_568_298_827e-2,
    -1.388_731_625_493_765e-3,
    2.443_315_711_809_948e-5,
];

/// Steps 1 and 2 at one width: the reduced argument `r_hi + r_lo` and the
/// integer vector whose low two bits are `k mod 4`, from the rounder, 2/π
/// and the three parts of π/2.
macro_rules! reduce {
    ($name:ident, $v:ty, $u:ty, $frac_2_pi:expr, $rounder:expr, $parts:expr) => {
        #[inline(always)]
        fn $name(x: $v) -> ($v, $v, $u) {
            let [p1, p2, p3] = $parts;
            let t = x.mul_add(<$v>::splat($frac_2_pi), <$v>::splat($rounder));
            let k = t - <$v>::splat($rounder);
            let quadrant = cast::<$v, $u>(t);
            let t1 = k.mul_neg_add(<$v>::splat(p1), x);
            let w = k * <$v>::splat(p2);
            let hi = t1 - w;
            let lo = k.mul_neg_add(<$v>::splat(p3), (t1 - hi) - w);
            (hi, lo, quadrant)
        }
    };
}
reduce!(reduce, f64x4, u64x4, FRAC_2_PI, ROUNDER, HALF_PI_PARTS);
reduce!(
    reduce_f32,
    f32x8,
    u32x8,
    core::f32::consts::FRAC_2_PI,
    ROUNDER_F32,
    HALF_PI_PARTS_F32
);

/// `c[0] + c[1]·z + … + c[5]·z⁵` (up to six coefficients) by Estrin's
/// scheme, `(p0 + z²·p2) + z⁴·p4` with the pairs `pi = c[i] + c[i+1]·z`
/// (fused where the target has FMA): a dependent chain of three steps
/// rather than one per coefficient, since a scalar kernel waits on it.
macro_rules! estrin {
    ($name:ident, $v:ty, $t:ty) => {
        #[inline(always)]
        fn $name(z: $v, c: &[f64]) -> $v {
            let k = |i: usize| <$v>::splat(c[i] as $t);
            let pair = |i: usize| match c.get(i + 1) {
                Some(_) => k(i + 1).mul_add(z, k(i)),
                None => k(i),
            };
            let z2 = z * z;
            match c.len() {
                1 | 2 => pair(0),
                3 | 4 => z2.mul_add(pair(2), pair(0)),
                _ => (z2 * z2).mul_add(pair(4), z2.mul_add(pair(2), pair(0))),
            }
        }
    };
}
estrin!(estrin, f64x4, f64);
estrin!(estrin_f32, f32x8, f32);

/// Step 4 at one width: puts the sine and cosine of the reduced argument
/// in their quadrant; `$sign` shifts bit 1 of `k` onto the sign bit.
macro_rules! unfold {
    ($name:ident, $v:ty, $u:ty, $sign:literal) => {
        #[inline(always)]
        fn $name(s: $v, c: $v, quadrant: $u) -> ($v, $v) {
            let one = <$u>::splat(1);
            // All ones where k is odd: 0 − (k & 1), not a comparison, which
            // `wide` does lane by lane through memory for 64-bit integers
            // without SSE4.1.
            let swap = cast::<$u, $v>(<$u>::splat(0) - (quadrant & one));
            let sin = swap.select(c, s);
            let cos = swap.select(s, c);
            let sin_sign = (quadrant & <$u>::splat(2)) << $sign;
            // Bit 1 of k + 1 is bit 1 of k XOR bit 0 of k.
            let cos_sign = cast::<$u, $v>(sin_sign ^ (quadrant << ($sign + 1)));
            let sin_sign = cast::<$u, $v>(sin_sign);
            (sin ^ sin_sign, cos ^ cos_sign)
        }
    };
}
unfold!(unfold, f64x4, u64x4, 62);
unfold!(unfold_f32, f32x8, u32x8, 30);

/// The lanes outside the fast path, recomputed by the scalar libm.
#[inline(never)]
#[cold]
fn fix_slow_lanes(x: f64x4, sin: &mut f64x4, cos: &mut f64x4) {
    let xs = x.to_array();
    let (mut s, mut c) = (sin.to_array(), cos.to_array());
    for i in 0..4 {
        if xs[i].is_nan() || xs[i].abs() > FAST_LIMIT {
            (s[i], c[i]) = <f64 as nalgebra::ComplexField>::sin_cos(xs[i]);
        }
    }
    (*sin, *cos) = (f64x4::from(s), f64x4::from(c));
}

#[inline(always)]
fn outside_fast_path(x: f64x4) -> bool {
    // `!(|x| <= limit)` so that NaN counts as outside.
    let inside = f64x4::splat(FAST_LIMIT).simd_ge(x.abs());
    inside.to_bitmask() != 0b1111
}

/// The sine and cosine of four `f64`s, each within 1 ULP of the exact value.
///
/// Not inlined where debug assertions are on (see the module docs on debug
/// builds), so that it runs as optimised as this crate was built.
#[cfg_attr(debug_assertions, inline(never))]
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn sin_cos_f64x4(x: f64x4) -> (f64x4, f64x4) {
    let (r, lo, quadrant) = reduce(x);
    let z = r * r;
    let v = z * r;
    let half = f64x4::splat(0.5);
    // sin(r + r_lo) ≈ r + v·(S1 + z·p) + r_lo·(1 − z/2), the correction summed
    // before the one large addition (a shorter chain than fdlibm's order);
    // cos as fdlibm: w + (((1 − w) − z/2) + (z²·q − r·r_lo)), w = 1 − z/2.
    let p = estrin(z, &S[1..]);
    let hz = half * z;
    // Subtracted rather than added (the same bits, since rounding is
    // symmetric), so that sin(±0) = ±0: the term is +0 there, and
    // −0 − +0 = −0 where −0 + +0 would be +0.
    let s = r - v.mul_neg_add(z.mul_add(p, f64x4::splat(S[0])), hz.mul_sub(lo, lo));
    let q = estrin(z, &C);
    let one = f64x4::splat(1.0);
    let w1 = one - hz;
    let c = w1 + (((one - w1) - hz) + (z * z).mul_sub(q, r * lo));
    let (mut sin, mut cos) = unfold(s, c, quadrant);
    if outside_fast_path(x) {
        fix_slow_lanes(x, &mut sin, &mut cos);
    }
    (sin, cos)
}

/// The `f32` path on four widened lanes: the same reduction, the short
/// polynomials, not yet rounded.
#[inline(always)]
fn sin_cos_f64x4_for_f32(x: f64x4) -> (f64x4, f64x4) {
    let (r, lo, quadrant) = reduce(x);
    let r = r + lo;
    let z = r * r;
    let s = (r * z).mul_add(estrin(z, &S32), r);
    let c = (z * z).mul_add(
        estrin(z, &C32),
        f64x4::splat(0.5).mul_neg_add(z, f64x4::splat(1.0)),
    );
    let (mut sin, mut cos) = unfold(s, c, quadrant);
    if outside_fast_path(x) {
        fix_slow_lanes(x, &mut sin, &mut cos);
    }
    (sin, cos)
}

/// Beyond this |x| an `f32` lane takes the widened `f64` path: `k·P1` and
/// `k·P2` of `HALF_PI_PARTS_F32` stay exact for |k| < 2⁸.
pub const FAST_LIMIT_F32: f32 = 256.0;
/// 1.5·2²³, the `f32` rounder.
const ROUNDER_F32: f32 = 12_582_912.0;
/// π/2 as three `f32`s: π/2 rounded to 16 significant bits, the remainder
/// rounded to 16, and the next remainder to 24 (their sum is π/2 to 2⁻⁵⁹).
pub(crate) const HALF_PI_PARTS_F32: [f32; 3] = [
    f32::from_bits(0x3FC9_1000),
    f32::from_bits(0xB695_7700),
    f32::from_bits(0xAE74_B9EE),
];

/// The sine and cosine of eight `f32`s, each within 1 ULP of the exact
/// value: in `f32` arithmetic for |x| ≤ [`FAST_LIMIT_F32`], and through the
/// widened `f64` path for the lanes beyond it (see the module docs). Not
/// inlined where debug assertions are on, as [`sin_cos_f64x4`].
#[cfg_attr(debug_assertions, inline(never))]
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn sin_cos_f32x8(x: f32x8) -> (f32x8, f32x8) {
    let (r, lo, quadrant) = reduce_f32(x);
    let half = f32x8::splat(0.5);
    let one = f32x8::splat(1.0);
    let z = r * r;
    let v = z * r;
    let p = estrin_f32(z, &S32[1..]);
    let hz = half * z;
    // As in the f64 path, with the low word's terms entering last, which
    // shortens the chain after the reduction.
    let s = r - v.mul_neg_add(
        z.mul_add(p, f32x8::splat(S32[0] as f32)),
        hz.mul_sub(lo, lo),
    );
    // sin(±0) = ±0: unlike the f64 path's, the reduction gives r = +0 at
    // x = −0, since P2 is negative (−0 − −0 = +0).
    let s = x.simd_eq(f32x8::splat(0.0)).select(x, s);
    let q = estrin_f32(z, &C32);
    let w1 = one - hz;
    let c = w1 + (((one - w1) - hz) + (z * z).mul_sub(q, r * lo));
    let (sin, cos) = unfold_f32(s, c, quadrant);
    // Lane by lane, so that a value's result never depends on its neighbours.
    let inside = f32x8::splat(FAST_LIMIT_F32).simd_ge(x.abs());
    if inside.to_bitmask() == 0xFF {
        return (sin, cos);
    }
    let (wide_sin, wide_cos) = sin_cos_f32x8_widened(x);
    (inside.select(sin, wide_sin), inside.select(cos, wide_cos))
}

/// The widened path: each half in `f64`, rounded once to `f32`.
#[inline(never)]
fn sin_cos_f32x8_widened(x: f32x8) -> (f32x8, f32x8) {
    let a = x.to_array();
    let lo = f64x4::from([a[0].into(), a[1].into(), a[2].into(), a[3].into()]);
    let hi = f64x4::from([a[4].into(), a[5].into(), a[6].into(), a[7].into()]);
    let (s0, c0) = sin_cos_f64x4_for_f32(lo);
    let (s1, c1) = sin_cos_f64x4_for_f32(hi);
    let narrow = |a: f64x4, b: f64x4| {
        let (a, b) = (a.to_array(), b.to_array());
        f32x8::from(core::array::from_fn(|i| {
            if i < 4 { a[i] as f32 } else { b[i - 4] as f32 }
        }))
    };
    (narrow(s0, s1), narrow(c0, c1))
}

/// `x` padded with zeros to four lanes, set in registers. Built from an
/// array instead, the vector was stored to the stack as scalars and loaded
/// back whole, which the processor cannot forward: the stall was a fifth of
/// a scalar kernel's time.
#[inline(always)]
fn pack_f64<const N: usize>(x: &[f64; N]) -> f64x4 {
    let at = |i: usize| x.get(i).copied().unwrap_or(0.0);
    #[cfg(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "avx"
    ))]
    let v = cast(safe_arch::set_reversed_m256d(at(0), at(1), at(2), at(3)));
    #[cfg(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2",
        not(target_feature = "avx")
    ))]
    let v = cast([
        safe_arch::set_reversed_m128d(at(0), at(1)),
        safe_arch::set_reversed_m128d(at(2), at(3)),
    ]);
    #[cfg(not(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    )))]
    let v = f64x4::from(core::array::from_fn(at));
    v
}

/// [`pack_f64`] for eight `f32` lanes.
#[inline(always)]
fn pack_f32<const N: usize>(x: &[f32; N]) -> f32x8 {
    let at = |i: usize| x.get(i).copied().unwrap_or(0.0);
    #[cfg(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "avx"
    ))]
    let v = cast(safe_arch::set_reversed_m256(
        at(0),
        at(1),
        at(2),
        at(3),
        at(4),
        at(5),
        at(6),
        at(7),
    ));
    #[cfg(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2",
        not(target_feature = "avx")
    ))]
    let v = cast([
        safe_arch::set_reversed_m128(at(0), at(1), at(2), at(3)),
        safe_arch::set_reversed_m128(at(4), at(5), at(6), at(7)),
    ]);
    #[cfg(not(all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    )))]
    let v = f32x8::from(core::array::from_fn(at));
    v
}

/// The sine and cosine of each of `N` angles, evaluated together: one SIMD
/// call for `f64` (N ≤ 4) and `f32` (N ≤ 8), one [`lanes`] call per angle
/// for the lane types, `simd_sin_cos` per angle for any other type.
///
/// The generated kernels call this with the angles they need.
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn packed<T: SimdRealField + Copy, const N: usize>(x: [T; N]) -> [(T, T); N] {
    let any: &dyn Any = &x;
    if N <= 4
        && let Some(x) = any.downcast_ref::<[f64; N]>()
    {
        let out: [(f64, f64); N] = if ONE_AT_A_TIME {
            // A `while` loop: unoptimised, every step of an iterator or a
            // range is a call.
            let mut out = [(0.0, 0.0); N];
            let mut i = 0;
            while i < N {
                out[i] = scalar::sin_cos_f64(x[i]);
                i += 1;
            }
            out
        } else {
            let (s, c) = sin_cos_f64x4(pack_f64(x));
            let (s, c) = (s.to_array(), c.to_array());
            core::array::from_fn(|i| (s[i], c[i]))
        };
        if let Some(out) = (&out as &dyn Any).downcast_ref::<[(T, T); N]>() {
            return *out;
        }
    }
    if N <= 8
        && let Some(x) = any.downcast_ref::<[f32; N]>()
    {
        let out: [(f32, f32); N] = if ONE_AT_A_TIME {
            // A `while` loop: unoptimised, every step of an iterator or a
            // range is a call.
            let mut out = [(0.0, 0.0); N];
            let mut i = 0;
            while i < N {
                out[i] = scalar::sin_cos_f32(x[i]);
                i += 1;
            }
            out
        } else {
            let (s, c) = sin_cos_f32x8(pack_f32(x));
            let (s, c) = (s.to_array(), c.to_array());
            core::array::from_fn(|i| (s[i], c[i]))
        };
        if let Some(out) = (&out as &dyn Any).downcast_ref::<[(T, T); N]>() {
            return *out;
        }
    }
    // A loop, not `x.map(lanes)`, whose closure the compiler left out of
    // line: outside the batches' AVX2 functions, and so unvectorised.
    let mut out = [(x[0], x[0]); N];
    for i in 0..N {
        out[i] = lanes(x[i]);
    }
    out
}

/// The lanes of the run-time AVX2 batches (`crate::batch`'s `Lanes::Auto`,
/// plain arrays that the compiler vectorises inside their
/// `#[target_feature]` entry points, where `wide`'s types keep the SSE2 code
/// they were compiled with) at one width: `scalar`'s fast path on every lane,
/// without a branch, then the lanes outside it one at a time, so that each
/// lane gives the vector form's bits. The input by reference and the slow
/// lanes' function by value: either way round kept the arrays in memory,
/// written in pieces and read back whole, which the processor cannot
/// forward. Loops, not `array::from_fn` or `map`, whose closures the
/// compiler left out of line, outside the AVX2 code.
macro_rules! auto_lanes {
    ($(#[$doc:meta])* $name:ident, $slow:ident, $t:ty, $n:literal, $fast:path, $outside:path, $one:path) => {
        $(#[$doc])*
        #[inline(always)]
        fn $name(x: &[$t; $n]) -> ([$t; $n], [$t; $n]) {
            let (mut s, mut c) = ([0.0; $n], [0.0; $n]);
            // `|`, not `||`: one vector comparison, no branch a lane.
            let mut slow = false;
            for i in 0..$n {
                let (sin, cos) = $fast(x[i]);
                s[i] = sin;
                c[i] = cos;
                slow |= $outside(x[i]);
            }
            if slow {
                (s, c) = $slow(*x, s, c);
            }
            (s, c)
        }

        /// The lanes outside the fast path, again one at a time.
        #[cold]
        #[inline(never)]
        fn $slow(x: [$t; $n], mut s: [$t; $n], mut c: [$t; $n]) -> ([$t; $n], [$t; $n]) {
            for i in 0..$n {
                if $outside(x[i]) {
                    (s[i], c[i]) = $one(x[i]);
                }
            }
            (s, c)
        }
    };
}
auto_lanes!(
    /// Four `f64` lanes, [`sin_cos_f64x4`]'s bits.
    sin_cos_auto_f64,
    fix_slow_auto_lanes,
    f64,
    4,
    scalar::fast_f64,
    scalar::outside,
    scalar::sin_cos_f64
);
auto_lanes!(
    /// Eight `f32` lanes, [`sin_cos_f32x8`]'s bits.
    sin_cos_auto_f32,
    fix_slow_auto_lanes_f32,
    f32,
    8,
    scalar::fast_f32,
    scalar::outside_f32,
    scalar::widened_f32
);

/// The sine and cosine of one value: this module's polynomial for `f64`,
/// `f32`, [`WideF64x4`], [`WideF32x8`] and the run-time AVX2 batches'
/// `AutoF64x4` and `AutoF32x8`, the type's own `simd_sin_cos` otherwise.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn lanes<T: SimdRealField + Copy>(x: T) -> (T, T) {
    let any: &dyn Any = &x;
    if let Some(x) = any.downcast_ref::<WideF64x4>() {
        let (s, c) = if ONE_AT_A_TIME {
            let x = x.0.to_array().map(scalar::sin_cos_f64);
            (x.map(|x| x.0).into(), x.map(|x| x.1).into())
        } else {
            sin_cos_f64x4(x.0)
        };
        if let Some(&out) = (&(WideF64x4(s), WideF64x4(c)) as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    if let Some(x) = any.downcast_ref::<WideF32x8>() {
        let (s, c) = if ONE_AT_A_TIME {
            let x = x.0.to_array().map(scalar::sin_cos_f32);
            (x.map(|x| x.0).into(), x.map(|x| x.1).into())
        } else {
            sin_cos_f32x8(x.0)
        };
        if let Some(&out) = (&(WideF32x8(s), WideF32x8(c)) as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    if let Some(x) = any.downcast_ref::<AutoF64x4>() {
        let (s, c) = if ONE_AT_A_TIME {
            let x = x.0.map(scalar::sin_cos_f64);
            (x.map(|x| x.0), x.map(|x| x.1))
        } else {
            sin_cos_auto_f64(&x.0)
        };
        if let Some(&out) = (&(AutoSimd(s), AutoSimd(c)) as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    if let Some(x) = any.downcast_ref::<AutoF32x8>() {
        let (s, c) = if ONE_AT_A_TIME {
            let x = x.0.map(scalar::sin_cos_f32);
            (x.map(|x| x.0), x.map(|x| x.1))
        } else {
            sin_cos_auto_f32(&x.0)
        };
        if let Some(&out) = (&(AutoSimd(s), AutoSimd(c)) as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    if let Some(&x) = any.downcast_ref::<f64>() {
        let out = if ONE_AT_A_TIME {
            scalar::sin_cos_f64(x)
        } else {
            let (s, c) = sin_cos_f64x4(f64x4::splat(x));
            (s.to_array()[0], c.to_array()[0])
        };
        if let Some(&out) = (&out as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    if let Some(&x) = any.downcast_ref::<f32>() {
        let out = if ONE_AT_A_TIME {
            scalar::sin_cos_f32(x)
        } else {
            let (s, c) = sin_cos_f32x8(f32x8::splat(x));
            (s.to_array()[0], c.to_array()[0])
        };
        if let Some(&out) = (&out as &dyn Any).downcast_ref::<(T, T)>() {
            return out;
        }
    }
    x.simd_sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;

    #[test]
    fn the_reduction_constants_split_half_pi() {
        // π·2¹²⁴ rounded down, from π's hexadecimal digits 3.243F6A88 85A308D3 …
        let half_pi_2_125: u128 = 0x3243_f6a8_885a_308d_3131_98a2_e037_0734;
        let exact = |x: f64| {
            // x = m·2^e with m a 53-bit integer; as an integer count of 2⁻¹²⁵.
            let bits = x.to_bits();
            let e = ((bits >> 52) & 0x7ff) as i32 - 1075;
            let m = (bits & ((1 << 52) - 1)) | (1 << 52);
            assert!(e + 125 >= 0, "{x:e} has bits below 2^-125");
            (m as u128) << (e + 125)
        };
        let p = HALF_PI_PARTS;
        let sum = exact(p[0]) + exact(p[1]) + exact(p[2]);
        assert!(
            half_pi_2_125.abs_diff(sum) <= 8,
            "P1 + P2 + P3 is π/2 to 2⁻¹²²"
        );
        for part in &p[..2] {
            let m = part.to_bits() & ((1 << 52) - 1) | (1 << 52);
            assert!(
                53 - m.trailing_zeros() <= 33,
                "{part:e} has at most 33 significant bits"
            );
        }
        let q = HALF_PI_PARTS_F32.map(f64::from);
        assert!(q[1] < 0.0 && q[2] < 0.0, "the f32 remainders are negative");
        let sum = exact(q[0]) as i128 - exact(-q[1]) as i128 - exact(-q[2]) as i128;
        assert!(
            half_pi_2_125.abs_diff(sum as u128) < 1 << 66,
            "the f32 parts are π/2 to 2⁻⁵⁹"
        );
        for part in &q[..2] {
            let m = part.abs().to_bits() & ((1 << 52) - 1) | (1 << 52);
            assert!(
                53 - m.trailing_zeros() <= 16,
                "{part:e} has at most 16 significant bits"
            );
        }
    }

    /// Inputs for the two forms: every path of both widths (the fast path,
    /// the multiples of π/2 and their neighbours, the widened `f32` path, libm
    /// beyond the limit, signed zeros, subnormals, infinities and NaN), and a
    /// spread of random magnitudes.
    fn inputs() -> Vec<f64> {
        let mut x = vec![0.0, -0.0, f64::MIN_POSITIVE / 8.0, 1e-300, f64::INFINITY];
        x.extend([
            f64::NAN,
            f64::MAX,
            256.0,
            256.5,
            FAST_LIMIT,
            1.0e6 + 0.5,
            3.0e9,
        ]);
        for k in -2000..=2000 {
            let m = f64::from(k) * core::f64::consts::FRAC_PI_2;
            x.extend([m, m.next_up(), m.next_down()]);
            x.push(f64::from(k) * 0.0123);
        }
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let unit = (state >> 11) as f64 / (1u64 << 53) as f64;
            x.push((unit - 0.5) * 10f64.powf(f64::from((state % 17) as u32) - 8.0));
        }
        x.extend(x.clone().iter().map(|v| -v));
        x
    }

    #[test]
    fn the_one_at_a_time_forms_give_the_lanes_bits() {
        let x = inputs();
        for chunk in x.chunks_exact(4) {
            let chunk: &[f64; 4] = chunk.try_into().unwrap();
            let (s, c) = sin_cos_f64x4(f64x4::from(*chunk));
            let (s, c) = (s.to_array(), c.to_array());
            let (auto_s, auto_c) = sin_cos_auto_f64(chunk);
            for (i, &v) in chunk.iter().enumerate() {
                let (ss, cc) = scalar::sin_cos_f64(v);
                assert_eq!(ss.to_bits(), s[i].to_bits(), "sin {v:e}");
                assert_eq!(cc.to_bits(), c[i].to_bits(), "cos {v:e}");
                assert_eq!(
                    auto_s[i].to_bits(),
                    s[i].to_bits(),
                    "AVX2 batches' sin {v:e}"
                );
                assert_eq!(
                    auto_c[i].to_bits(),
                    c[i].to_bits(),
                    "AVX2 batches' cos {v:e}"
                );
            }
        }
        let x: Vec<f32> = x.iter().map(|&v| v as f32).collect();
        for chunk in x.chunks_exact(8) {
            let chunk: &[f32; 8] = chunk.try_into().unwrap();
            let (s, c) = sin_cos_f32x8(f32x8::from(*chunk));
            let (s, c) = (s.to_array(), c.to_array());
            let (auto_s, auto_c) = sin_cos_auto_f32(chunk);
            for (i, &v) in chunk.iter().enumerate() {
                let (ss, cc) = scalar::sin_cos_f32(v);
                assert_eq!(ss.to_bits(), s[i].to_bits(), "sin {v:e}");
                assert_eq!(cc.to_bits(), c[i].to_bits(), "cos {v:e}");
                assert_eq!(
                    auto_s[i].to_bits(),
                    s[i].to_bits(),
                    "AVX2 batches' sin {v:e}"
                );
                assert_eq!(
                    auto_c[i].to_bits(),
                    c[i].to_bits(),
                    "AVX2 batches' cos {v:e}"
                );
            }
        }
    }

    #[test]
    fn the_polynomials_are_fdlibms() {
        // fdlibm's decimals for k_sin.c's S1..S6 and k_cos.c's C1..C6.
        let sin = [
            "-1.66666666666666324348e-01",
            "8.33333333332248946124e-03",
            "-1.98412698298579493134e-04",
            "2.75573137070700676789e-06",
            "-2.50507602534068634195e-08",
            "1.58969099521155010221e-10",
        ];
        let cos = [
            "4.16666666666666019037e-02",
            "-1.38888888888741095749e-03",
            "2.48015872894767294178e-05",
            "-2.75573143513906633035e-07",
            "2.08757232129817482790e-09",
            "-1.13596475577881948265e-11",
        ];
        for (bits, decimal) in SIN_COEFFICIENTS
            .iter()
            .zip(sin)
            .chain(COS_COEFFICIENTS.iter().zip(cos))
        {
            assert_eq!(*bits, decimal.parse::<f64>().unwrap(), "{decimal}");
        }
    }
}
