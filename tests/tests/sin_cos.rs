//! The crate's SIMD `sin_cos` (`kinematics::sin_cos`) against the exact
//! sine and cosine: `astro-float` at 192 bits for `f64`, and for `f32` the
//! platform's `f64` libm, whose error (< 1 ULP of an `f64`) is below 2⁻²⁸
//! ULP of an `f32`. Every result must be within 1 ULP of the exact value
//! (so it is the correctly rounded value or a neighbour), over random points,
//! a dense grid to |x| ≤ 10⁵, the doubles nearest the multiples of π/2, and
//! subnormal, huge and non-finite inputs; and the lanes, the packed scalar
//! form and the kernels' entry points must give the same bits.
//!
//! `KINEMATICS_SIN_COS_POINTS` scales the number of points (default 1; the
//! figures in TESTING.md were taken with a larger value in release mode).

use astro_float_num::{BigFloat, Consts, RoundingMode, Sign};
use kinematics::batch::{WideF32x8, WideF64x4};
use kinematics::sin_cos::{
    FAST_LIMIT, FAST_LIMIT_F32, lanes, packed, sin_cos_f32x8, sin_cos_f64x4,
};
use wide::{f32x8, f64x4};

const PRECISION: usize = 192;

fn scale() -> usize {
    std::env::var("KINEMATICS_SIN_COS_POINTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

struct Xorshift(u64);
impl Xorshift {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `v` as an `f64`, to the precision of its top word (enough for an error
/// measured in ULPs).
fn approx(v: &BigFloat) -> f64 {
    if v.is_zero() {
        return 0.0;
    }
    let (words, _, sign, exponent, _) = v.as_raw_parts().expect("a finite value");
    let top = *words.last().expect("a mantissa") as f64;
    let magnitude = top * 2f64.powi(exponent - 64);
    if sign == Sign::Neg {
        -magnitude
    } else {
        magnitude
    }
}

/// The distance of `ours` from `exact` in ULPs of the exact value's binade,
/// for a format with `digits` significand bits.
fn ulps(ours: f64, exact: &BigFloat, digits: i32) -> f64 {
    let diff = BigFloat::from_f64(ours, PRECISION).sub(exact, PRECISION, RoundingMode::ToEven);
    let e = approx(exact).abs();
    let binade = e.log2().floor() as i32;
    // Below the smallest normal the ULP is the subnormal spacing.
    let ulp = 2f64.powi(binade.max(if digits == 53 { -1022 } else { -126 }) - (digits - 1));
    approx(&diff).abs() / ulp
}

/// The largest error of `sin_cos_f64x4` over `xs`, checking every lane.
fn worst_f64(xs: &[f64], cc: &mut Consts) -> (f64, f64) {
    let mut worst = (0.0f64, f64::NAN);
    for chunk in xs.chunks(4) {
        let lanes = core::array::from_fn(|i| chunk.get(i).copied().unwrap_or(0.0));
        let (s, c) = sin_cos_f64x4(f64x4::from(lanes));
        let (s, c) = (s.to_array(), c.to_array());
        for (i, &x) in chunk.iter().enumerate() {
            let big = BigFloat::from_f64(x, PRECISION);
            let es = big.sin(PRECISION, RoundingMode::ToEven, cc);
            let ec = big.cos(PRECISION, RoundingMode::ToEven, cc);
            let e = ulps(s[i], &es, 53).max(ulps(c[i], &ec, 53));
            assert!(
                e <= 1.0,
                "sin_cos({x:e}) = ({:e}, {:e}): {e} ULP",
                s[i],
                c[i]
            );
            if e > worst.0 {
                worst = (e, x);
            }
        }
    }
    worst
}

/// The doubles nearest `k·π/2` and their neighbours, where the reduced
/// argument is smallest and the reduction must be exact to many bits.
fn near_multiples_of_half_pi(ks: impl Iterator<Item = i64>) -> Vec<f64> {
    ks.flat_map(|k| {
        let x = k as f64 * core::f64::consts::FRAC_PI_2;
        [x.next_down(), x, x.next_up()]
    })
    .collect()
}

#[test]
fn f64_within_one_ulp_of_the_exact_value() {
    let mut cc = Consts::new().expect("constants");
    let n = 1500 * scale();
    let mut rng = Xorshift(0x2545_f491_4f6c_dd1d);
    let mut xs: Vec<f64> = (0..n).map(|_| (rng.unit() * 2.0 - 1.0) * 7.0).collect();
    // Log-uniform magnitudes from 1e-310 (subnormal) to 1e5, both signs.
    xs.extend((0..n).map(|_| {
        let m = 10f64.powf(-310.0 + rng.unit() * 315.0);
        if rng.unit() < 0.5 { -m } else { m }
    }));
    // A grid over [-1e5, 1e5].
    xs.extend((0..n).map(|i| -1e5 + 2e5 * (i as f64 + 0.5) / n as f64));
    // Across the end of the fast path, where libm takes over.
    xs.extend([
        FAST_LIMIT,
        FAST_LIMIT.next_up(),
        -FAST_LIMIT,
        1e7,
        -3e9,
        1e22,
        1e300,
        f64::MAX,
    ]);
    xs.extend([
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e-8,
        core::f64::consts::FRAC_PI_4,
    ]);
    let (worst, at) = worst_f64(&xs, &mut cc);
    println!("f64 random, log-uniform, grid: worst {worst:.3} ULP at {at:e}");
    let step = (63_662 / (300 * scale())).max(1) as i64;
    let near = near_multiples_of_half_pi((1..=63_662).step_by(step as usize).chain([-1, -2, -3]));
    let (worst, at) = worst_f64(&near, &mut cc);
    println!("f64 near k·π/2: worst {worst:.3} ULP at {at:e}");
}

#[test]
fn signed_zeros_keep_their_sign() {
    let (s, c) = sin_cos_f64x4(f64x4::from([-0.0, 0.0, -0.0, 0.0]));
    let bits = |v: [f64; 4]| v.map(f64::to_bits);
    assert_eq!(bits(s.to_array()), bits([-0.0, 0.0, -0.0, 0.0]));
    assert_eq!(c.to_array(), [1.0; 4]);
    let (s, c) = sin_cos_f32x8(f32x8::from([-0.0, 0.0, -0.0, 0.0, -0.0, 0.0, -0.0, 0.0]));
    assert!(
        s.to_array()
            .iter()
            .enumerate()
            .all(|(i, v)| v.is_sign_negative() == (i % 2 == 0) && *v == 0.0)
    );
    assert_eq!(c.to_array(), [1.0; 8]);
}

#[test]
fn f64_non_finite_inputs_give_nan() {
    for x in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        let (s, c) = sin_cos_f64x4(f64x4::from([x, 1.0, x, -2.0]));
        let (s, c) = (s.to_array(), c.to_array());
        assert!(
            s[0].is_nan() && c[0].is_nan() && s[2].is_nan() && c[2].is_nan(),
            "{x}"
        );
        assert_eq!((s[1], c[1]), 1f64.sin_cos(), "a finite lane beside {x}");
    }
}

/// The largest error of `sin_cos_f32x8` over `xs` against the `f64` libm.
fn worst_f32(xs: &[f32]) -> (f64, f32) {
    let mut worst = (0.0f64, f32::NAN);
    for chunk in xs.chunks(8) {
        let lanes = core::array::from_fn(|i| chunk.get(i).copied().unwrap_or(0.0));
        let (s, c) = sin_cos_f32x8(f32x8::from(lanes));
        let (s, c) = (s.to_array(), c.to_array());
        for (i, &x) in chunk.iter().enumerate() {
            let (es, ec) = f64::from(x).sin_cos();
            let ulp = |e: f64| 2f64.powi((e.abs().log2().floor() as i32).max(-126) - 23);
            let e = ((f64::from(s[i]) - es).abs() / ulp(es))
                .max((f64::from(c[i]) - ec).abs() / ulp(ec));
            assert!(
                e <= 1.0,
                "sin_cos({x:e}f32) = ({:e}, {:e}): {e} ULP",
                s[i],
                c[i]
            );
            if e > worst.0 {
                worst = (e, x);
            }
        }
    }
    worst
}

#[test]
fn f32_within_one_ulp_of_the_exact_value() {
    let n = 200_000 * scale();
    let mut rng = Xorshift(0x9e37_79b9_7f4a_7c15);
    let mut xs: Vec<f32> = (0..n)
        .map(|_| ((rng.unit() * 2.0 - 1.0) * 7.0) as f32)
        .collect();
    // Every 2^k-th bit pattern from 0 up to 1e5, both signs: the fast path,
    // its end and the widened path beyond.
    let top = 1e5f32.to_bits();
    let stride = (top as usize / n).max(1);
    xs.extend(
        (0..top)
            .step_by(stride)
            .flat_map(|b| [f32::from_bits(b), -f32::from_bits(b)]),
    );
    xs.extend([
        FAST_LIMIT_F32,
        FAST_LIMIT_F32.next_up(),
        1e6,
        3e9,
        f32::MAX,
        1e-45,
        f32::MIN_POSITIVE,
    ]);
    let (worst, at) = worst_f32(&xs);
    println!("f32 random and dense: worst {worst:.3} ULP at {at:e}");
    let near: Vec<f32> = (1..=63_662)
        .flat_map(|k| {
            let x = (k as f64 * core::f64::consts::FRAC_PI_2) as f32;
            [x.next_down(), x, x.next_up()]
        })
        .collect();
    let (worst, at) = worst_f32(&near);
    println!("f32 near k·π/2: worst {worst:.3} ULP at {at:e}");
    for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        let (s, c) = sin_cos_f32x8(f32x8::splat(x));
        assert!(
            s.to_array().iter().chain(&c.to_array()).all(|v| v.is_nan()),
            "{x}"
        );
    }
}

#[test]
fn every_entry_point_gives_the_same_bits() {
    let mut rng = Xorshift(7);
    for _ in 0..2000 {
        let x: [f64; 4] = core::array::from_fn(|_| (rng.unit() * 2.0 - 1.0) * 20.0);
        let (s, c) = sin_cos_f64x4(f64x4::from(x));
        let (s, c) = (s.to_array(), c.to_array());
        let three = packed([x[0], x[1], x[2]]);
        let four = packed(x);
        let (ls, lc) = lanes(WideF64x4(f64x4::from(x)));
        for i in 0..3 {
            assert_eq!(three[i], (s[i], c[i]));
            assert_eq!(four[i + 1], (s[i + 1], c[i + 1]));
            assert_eq!(lanes(x[i]), (s[i], c[i]));
        }
        assert_eq!((ls.0.to_array(), lc.0.to_array()), (s, c));
        let y: [f32; 8] =
            core::array::from_fn(|i| x[i % 4] as f32 * if i < 4 { 1.0 } else { -1.5 });
        let (s, c) = sin_cos_f32x8(f32x8::from(y));
        let (s, c) = (s.to_array(), c.to_array());
        let (ls, lc) = lanes(WideF32x8(f32x8::from(y)));
        assert_eq!((ls.0.to_array(), lc.0.to_array()), (s, c));
        assert_eq!(packed([y[5], y[6]]), [(s[5], c[5]), (s[6], c[6])]);
        let eight = packed(y);
        assert!((0..8).all(|i| eight[i] == (s[i], c[i])), "{y:?}");
        assert_eq!(lanes(y[7]), (s[7], c[7]));
    }
}
