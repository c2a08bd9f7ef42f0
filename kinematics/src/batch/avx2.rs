//! The batches' AVX2 entry points, chosen at run time on x86-64 builds
//! whose target lacks AVX2 (the default `x86-64` target among them).
//!
//! `wide`'s vector types choose their SSE2 or AVX code where `wide` itself
//! is compiled, so wrapping the usual lanes in a `#[target_feature]`
//! function changes nothing (measured: no faster). These entry points run
//! the same generated kernels on simba's `AutoSimd` arrays instead
//! ([`Lanes::Auto`]): every operation is a plain loop over the lanes, which
//! the compiler vectorises with the AVX2 instructions the function enables.
//! The sines and cosines are `crate::sin_cos`'s one-lane forms on every lane,
//! vectorised the same way.
//!
//! No multiply-add is fused here: the default target's `wide` rounds its
//! multiply-adds twice, and so do these paths, so a batch gives the scalar
//! kernel's results bit for bit whichever path runs (`tests/tests/batch.rs`
//! runs on both: by default, and with [`DISABLE`] set).
//!
//! The slice forms gather and scatter with this module's own AVX2 shuffles
//! (`x86.rs`'s work on `wide`'s SSE2 types); the `_columns` forms need
//! neither. Builds with debug assertions never come here unless
//! `KINEMATICS_DEBUG_LANES=1`: their batches loop over single calls.

use core::arch::x86_64::{
    __m256, __m256d, _mm256_permute2f128_pd, _mm256_permute2f128_ps, _mm256_set_m128,
    _mm256_set_m128d, _mm256_setzero_pd, _mm256_setzero_ps, _mm256_shuffle_pd, _mm256_shuffle_ps,
    _mm256_unpackhi_pd, _mm256_unpackhi_ps, _mm256_unpacklo_pd, _mm256_unpacklo_ps,
};
use std::sync::atomic::{AtomicU8, Ordering};

use simba::simd::AutoSimd;

use nalgebra::Vector3;

use super::{AutoLanes, Lanes};
use crate::Singularity;
use kinematics_spec::Spec;

/// The environment variable that, when set (to anything) before the first
/// batch runs, keeps every batch on the SSE2 lanes: for measuring them, or
/// for testing them on a machine with AVX2.
pub(crate) const DISABLE: &str = "KINEMATICS_NO_AVX2";

/// The proof that the processor has AVX2: the entry points take it, which
/// makes them safe to call. Only [`available`] makes one.
#[derive(Clone, Copy)]
pub(crate) struct Avx2(());

/// An [`Avx2`] where the AVX2 entry points should run: the processor has
/// AVX2 and [`DISABLE`] is not set. Decided once (0 undecided, 1 no, 2 yes).
#[inline]
pub(crate) fn available() -> Option<Avx2> {
    static STATE: AtomicU8 = AtomicU8::new(0);
    let yes = match STATE.load(Ordering::Relaxed) {
        0 => {
            let yes =
                std::arch::is_x86_feature_detected!("avx2") && std::env::var_os(DISABLE).is_none();
            STATE.store(if yes { 2 } else { 1 }, Ordering::Relaxed);
            yes
        }
        state => state == 2,
    };
    yes.then_some(Avx2(()))
}

/// The lanes of elements `start..start + LANES` of each input.
#[inline(always)]
fn gather<T: Lanes, const K: usize>(
    avx2: Avx2,
    inputs: &[&[Vector3<T>]; K],
    start: usize,
) -> [Vector3<T::Auto>; K] {
    let lanes = |k: usize| T::avx2_split3(avx2, &inputs[k][start..]);
    let mut out = [lanes(0); K];
    for (k, o) in out.iter_mut().enumerate().skip(1) {
        *o = lanes(k);
    }
    out
}

/// Writes lane `l` of `v` to `out[l]`, for the `LANES` elements of `out`.
#[inline(always)]
fn scatter<T: Lanes, O: AutoLanes<T>>(avx2: Avx2, v: &O::Auto, out: &mut [O]) {
    O::parts(v, |offset, rows| {
        T::avx2_transpose(avx2, rows, |i, first, entries| {
            out[i].part_mut(offset)[first..first + entries.len()].copy_from_slice(entries);
        });
    });
}

/// The lanes of elements `start..start + LANES` of column-wise vectors.
#[inline(always)]
fn load<T: Lanes, const K: usize>(inputs: &[[&[T]; 3]; K], start: usize) -> [Vector3<T::Auto>; K] {
    // Not `Vector3::from_fn` or `array::map`, whose closures the compiler
    // left out of line (outside this AVX2 code), nor `copy_from_slice`, which
    // went through the stack in pieces, loaded back whole: a store-forwarding
    // stall that was a fifth of an `f32` call.
    let lanes = |k: usize| {
        let [x, y, z] = inputs[k];
        Vector3::new(
            T::auto_load(&x[start..]),
            T::auto_load(&y[start..]),
            T::auto_load(&z[start..]),
        )
    };
    let mut out = [lanes(0); K];
    for (k, o) in out.iter_mut().enumerate().skip(1) {
        *o = lanes(k);
    }
    out
}

/// [`super::run`] for the generated kernels, AVX2 enabled.
///
/// # Panics
/// If an input slice and `out` differ in length.
#[target_feature(enable = "avx2")]
fn run_avx2<T: Lanes, O: AutoLanes<T>, const K: usize>(
    avx2: Avx2,
    inputs: [&[Vector3<T>]; K],
    out: &mut [O],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> O::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) {
    super::check_lengths(&inputs, out.len());
    let n = <T as Lanes>::LANES;
    let full = out.len() / n * n;
    for (c, chunk) in out[..full].chunks_exact_mut(n).enumerate() {
        scatter::<T, O>(avx2, &auto(&gather(avx2, &inputs, c * n)), chunk);
    }
    for (i, o) in out.iter_mut().enumerate().skip(full) {
        *o = scalar(&super::element(&inputs, i));
    }
}

/// [`super::run_checked`], AVX2 enabled.
///
/// # Errors
/// As [`super::run_checked`].
///
/// # Panics
/// If an input slice and `out` differ in length.
#[target_feature(enable = "avx2")]
fn run_checked_avx2<T: Lanes, const K: usize>(
    avx2: Avx2,
    inputs: [&[Vector3<T>]; K],
    out: &mut [Vector3<T>],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity> {
    super::check_lengths(&inputs, out.len());
    let n = <T as Lanes>::LANES;
    let full = out.len() / n * n;
    for (c, chunk) in out[..full].chunks_exact_mut(n).enumerate() {
        let (values, factors) = auto(&gather(avx2, &inputs, c * n));
        super::check_factors(factors, spec)?;
        scatter::<T, Vector3<T>>(avx2, &values, chunk);
    }
    for (i, o) in out.iter_mut().enumerate().skip(full) {
        *o = scalar(&super::element(&inputs, i))?;
    }
    Ok(())
}

/// [`super::run_columns`], AVX2 enabled.
///
/// # Panics
/// If the columns differ in length.
#[target_feature(enable = "avx2")]
fn run_columns_avx2<
    T: Lanes,
    O: AutoLanes<T> + super::Columns<T>,
    const K: usize,
    const M: usize,
>(
    inputs: [[&[T]; 3]; K],
    mut out: [&mut [T]; M],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> <O as AutoLanes<T>>::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) {
    let len = super::column_length(&inputs, &out);
    let n = <T as Lanes>::LANES;
    let full = len / n * n;
    for start in (0..full).step_by(n) {
        let v = auto(&load(&inputs, start));
        for (k, column) in out.iter_mut().enumerate() {
            T::auto_store(<O as AutoLanes<T>>::column(&v, k), &mut column[start..]);
        }
    }
    for i in full..len {
        let o = scalar(&super::row(&inputs, i));
        for (k, column) in out.iter_mut().enumerate() {
            column[i] = o.entry(k);
        }
    }
}

/// [`super::run_columns_checked`], AVX2 enabled.
///
/// # Errors
/// As [`super::run_columns_checked`].
///
/// # Panics
/// If the columns differ in length.
#[target_feature(enable = "avx2")]
fn run_columns_checked_avx2<T: Lanes, const K: usize>(
    inputs: [[&[T]; 3]; K],
    mut out: [&mut [T]; 3],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity> {
    let len = super::column_length(&inputs, &out);
    let n = <T as Lanes>::LANES;
    let full = len / n * n;
    for start in (0..full).step_by(n) {
        let (v, factors) = auto(&load(&inputs, start));
        super::check_factors(factors, spec)?;
        for (k, column) in out.iter_mut().enumerate() {
            T::auto_store(v[k], &mut column[start..]);
        }
    }
    for i in full..len {
        let o = scalar(&super::row(&inputs, i))?;
        for (k, column) in out.iter_mut().enumerate() {
            column[i] = o[k];
        }
    }
    Ok(())
}

// The safe entry points: each calls its `#[target_feature]` form, sound
// because an `Avx2` exists only where the processor has AVX2. These are the
// crate's only `unsafe` blocks (it is otherwise `deny(unsafe_code)`).

/// [`run_avx2`], safe.
#[inline]
#[allow(unsafe_code)]
pub(crate) fn run<T: Lanes, O: AutoLanes<T>, const K: usize>(
    avx2: Avx2,
    inputs: [&[Vector3<T>]; K],
    out: &mut [O],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> O::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) {
    // SAFETY: an `Avx2` exists only where the processor has AVX2.
    unsafe { run_avx2(avx2, inputs, out, auto, scalar) }
}

/// [`run_checked_avx2`], safe.
///
/// # Errors
/// As [`super::run_checked`].
#[inline]
#[allow(unsafe_code)]
pub(crate) fn run_checked<T: Lanes, const K: usize>(
    avx2: Avx2,
    inputs: [&[Vector3<T>]; K],
    out: &mut [Vector3<T>],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity> {
    // SAFETY: as in `run`.
    unsafe { run_checked_avx2(avx2, inputs, out, auto, scalar, spec) }
}

/// [`run_columns_avx2`], safe.
#[inline]
#[allow(unsafe_code)]
pub(crate) fn run_columns<T, O, const K: usize, const M: usize>(
    _: Avx2,
    inputs: [[&[T]; 3]; K],
    out: [&mut [T]; M],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> <O as AutoLanes<T>>::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) where
    T: Lanes,
    O: AutoLanes<T> + super::Columns<T>,
{
    // SAFETY: as in `run`.
    unsafe { run_columns_avx2::<T, O, K, M>(inputs, out, auto, scalar) }
}

/// [`run_columns_checked_avx2`], safe.
///
/// # Errors
/// As [`super::run_columns_checked`].
#[inline]
#[allow(unsafe_code)]
pub(crate) fn run_columns_checked<T: Lanes, const K: usize>(
    _: Avx2,
    inputs: [[&[T]; 3]; K],
    out: [&mut [T]; 3],
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity> {
    // SAFETY: as in `run`.
    unsafe { run_columns_checked_avx2(inputs, out, auto, scalar, spec) }
}

/// The `shufps` control word whose result is `[a[i], a[j], b[k], b[l]]`
/// in each 128-bit lane.
const fn pick(i: i32, j: i32, k: i32, l: i32) -> i32 {
    i | j << 2 | k << 4 | l << 6
}

/// Eight 3-vectors as the lanes of their `x`, `y` and `z`: `x86.rs`'s
/// `split3_f32` on 256 bits (vectors 0–3 in the low 128-bit lane of each
/// load, 4–7 in the high one, five `vshufps`), built whole in registers: an
/// `AutoSimd` filled one scalar at a time was stored in pieces and loaded
/// back whole, which the processor cannot forward.
#[target_feature(enable = "avx2")]
#[inline]
fn split3_f32_avx2(v: &[Vector3<f32>]) -> Vector3<AutoSimd<[f32; 8]>> {
    let v: &[f32] = bytemuck::cast_slice(&v[..8]);
    let quads = v.as_chunks::<4>().0;
    let load = |q: usize| -> __m256 {
        _mm256_set_m128(bytemuck::cast(quads[q + 3]), bytemuck::cast(quads[q]))
    };
    let (a, b, c) = (load(0), load(1), load(2));
    let xy = _mm256_shuffle_ps::<{ pick(2, 3, 1, 2) }>(b, c); // x2 y2 x3 y3
    let yz = _mm256_shuffle_ps::<{ pick(1, 2, 0, 1) }>(a, b); // y0 z0 y1 z1
    let lanes = |v: __m256| AutoSimd(bytemuck::cast::<__m256, [f32; 8]>(v));
    Vector3::new(
        lanes(_mm256_shuffle_ps::<{ pick(0, 3, 0, 2) }>(a, xy)),
        lanes(_mm256_shuffle_ps::<{ pick(0, 2, 1, 3) }>(yz, xy)),
        lanes(_mm256_shuffle_ps::<{ pick(1, 3, 0, 3) }>(yz, c)),
    )
}

/// Four 3-vectors as the lanes of their `x`, `y` and `z`: `x86.rs`'s
/// `split3_f64` on 256 bits, one `vshufpd` a component.
#[target_feature(enable = "avx2")]
#[inline]
fn split3_f64_avx2(v: &[Vector3<f64>]) -> Vector3<AutoSimd<[f64; 4]>> {
    let v: &[f64] = bytemuck::cast_slice(&v[..4]);
    let pairs = v.as_chunks::<2>().0;
    let load = |p: usize| -> __m256d {
        _mm256_set_m128d(bytemuck::cast(pairs[p + 3]), bytemuck::cast(pairs[p]))
    };
    let (a, b, c) = (load(0), load(1), load(2));
    let lanes = |v: __m256d| AutoSimd(bytemuck::cast::<__m256d, [f64; 4]>(v));
    Vector3::new(
        lanes(_mm256_shuffle_pd::<0b1010>(a, b)),
        lanes(_mm256_shuffle_pd::<0b0101>(a, c)),
        lanes(_mm256_shuffle_pd::<0b1010>(b, c)),
    )
}

/// From lane-major to element-major for eight `f32` lanes, as
/// [`Lanes::transpose`]: 8×8 transposes of blocks of eight rows (a last
/// block of fewer padded with zeros, which are not passed on), unpacks,
/// shuffles and 128-bit permutes.
#[target_feature(enable = "avx2")]
#[inline]
fn transpose_f32_avx2(rows: &[AutoSimd<[f32; 8]>], mut f: impl FnMut(usize, usize, &[f32])) {
    if let [x, y, z] = rows {
        // 3-vectors: `x86.rs`'s `merge3_f32` on 256 bits, seven shuffles
        // where the 8×8 transpose of three rows takes twenty-four.
        let [x, y, z]: [__m256; 3] = [
            bytemuck::cast(x.0),
            bytemuck::cast(y.0),
            bytemuck::cast(z.0),
        ];
        let xy = _mm256_unpackhi_ps(x, y); // x2 y2 x3 y3
        let yz = _mm256_unpacklo_ps(y, z); // y0 z0 y1 z1
        let xxyz = _mm256_shuffle_ps::<{ pick(0, 1, 0, 1) }>(x, yz); // x0 x1 y0 z0
        let zzxy = _mm256_shuffle_ps::<{ pick(2, 3, 2, 3) }>(z, xy); // z2 z3 x3 y3
        let quads: [[f32; 8]; 3] = [
            bytemuck::cast(_mm256_shuffle_ps::<{ pick(0, 2, 3, 1) }>(xxyz, xxyz)),
            bytemuck::cast(_mm256_shuffle_ps::<{ pick(2, 3, 0, 1) }>(yz, xy)),
            bytemuck::cast(_mm256_shuffle_ps::<{ pick(0, 2, 3, 1) }>(zzxy, zzxy)),
        ];
        // Elements 0–3 in the low 128-bit lanes, one after another; 4–7 in
        // the high ones.
        let mut scalars = [0.0; 24];
        for (q, quad) in quads.iter().enumerate() {
            scalars[4 * q..4 * q + 4].copy_from_slice(&quad[..4]);
            scalars[12 + 4 * q..16 + 4 * q].copy_from_slice(&quad[4..]);
        }
        for (i, element) in scalars.chunks_exact(3).enumerate() {
            f(i, 0, element);
        }
        return;
    }
    for (b, block) in rows.chunks(8).enumerate() {
        let mut r = [_mm256_setzero_ps(); 8];
        for (r, row) in r.iter_mut().zip(block) {
            *r = bytemuck::cast(row.0);
        }
        let t = [
            _mm256_unpacklo_ps(r[0], r[1]),
            _mm256_unpackhi_ps(r[0], r[1]),
            _mm256_unpacklo_ps(r[2], r[3]),
            _mm256_unpackhi_ps(r[2], r[3]),
            _mm256_unpacklo_ps(r[4], r[5]),
            _mm256_unpackhi_ps(r[4], r[5]),
            _mm256_unpacklo_ps(r[6], r[7]),
            _mm256_unpackhi_ps(r[6], r[7]),
        ];
        // Element j of each 128-bit lane: rows 0–3 in `u[j]`, 4–7 in `u[j + 4]`.
        const LOW: i32 = pick(0, 1, 0, 1);
        const HIGH: i32 = pick(2, 3, 2, 3);
        let u = [
            _mm256_shuffle_ps::<LOW>(t[0], t[2]),
            _mm256_shuffle_ps::<HIGH>(t[0], t[2]),
            _mm256_shuffle_ps::<LOW>(t[1], t[3]),
            _mm256_shuffle_ps::<HIGH>(t[1], t[3]),
            _mm256_shuffle_ps::<LOW>(t[4], t[6]),
            _mm256_shuffle_ps::<HIGH>(t[4], t[6]),
            _mm256_shuffle_ps::<LOW>(t[5], t[7]),
            _mm256_shuffle_ps::<HIGH>(t[5], t[7]),
        ];
        for j in 0..4 {
            let first: [f32; 8] = bytemuck::cast(_mm256_permute2f128_ps::<0x20>(u[j], u[j + 4]));
            let second: [f32; 8] = bytemuck::cast(_mm256_permute2f128_ps::<0x31>(u[j], u[j + 4]));
            f(j, 8 * b, &first[..block.len()]);
            f(j + 4, 8 * b, &second[..block.len()]);
        }
    }
}

/// [`transpose_f32_avx2`] for four `f64` lanes, in 4×4 blocks.
#[target_feature(enable = "avx2")]
#[inline]
fn transpose_f64_avx2(rows: &[AutoSimd<[f64; 4]>], mut f: impl FnMut(usize, usize, &[f64])) {
    if let [x, y, z] = rows {
        // 3-vectors: `x86.rs`'s `merge3_f64` on 256 bits, one unpack or
        // `vshufpd` a pair.
        let [x, y, z]: [__m256d; 3] = [
            bytemuck::cast(x.0),
            bytemuck::cast(y.0),
            bytemuck::cast(z.0),
        ];
        let pairs: [[f64; 4]; 3] = [
            bytemuck::cast(_mm256_unpacklo_pd(x, y)),
            bytemuck::cast(_mm256_shuffle_pd::<0b1010>(z, x)),
            bytemuck::cast(_mm256_unpackhi_pd(y, z)),
        ];
        let mut scalars = [0.0; 12];
        for (p, pair) in pairs.iter().enumerate() {
            scalars[2 * p..2 * p + 2].copy_from_slice(&pair[..2]);
            scalars[6 + 2 * p..8 + 2 * p].copy_from_slice(&pair[2..]);
        }
        for (i, element) in scalars.chunks_exact(3).enumerate() {
            f(i, 0, element);
        }
        return;
    }
    for (b, block) in rows.chunks(4).enumerate() {
        let mut r = [_mm256_setzero_pd(); 4];
        for (r, row) in r.iter_mut().zip(block) {
            *r = bytemuck::cast(row.0);
        }
        let t = [
            _mm256_unpacklo_pd(r[0], r[1]),
            _mm256_unpackhi_pd(r[0], r[1]),
            _mm256_unpacklo_pd(r[2], r[3]),
            _mm256_unpackhi_pd(r[2], r[3]),
        ];
        for j in 0..2 {
            let first: [f64; 4] = bytemuck::cast(_mm256_permute2f128_pd::<0x20>(t[j], t[j + 2]));
            let second: [f64; 4] = bytemuck::cast(_mm256_permute2f128_pd::<0x31>(t[j], t[j + 2]));
            f(j, 4 * b, &first[..block.len()]);
            f(j + 2, 4 * b, &second[..block.len()]);
        }
    }
}

/// A safe form of a `#[target_feature]` shuffle, taking the proof.
macro_rules! safe {
    ($(#[$doc:meta])* $name:ident => $avx2:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?) => {
        $(#[$doc])*
        #[inline(always)]
        #[allow(unsafe_code)]
        pub(super) fn $name(_: Avx2, $($arg: $ty),*) $(-> $ret)? {
            // SAFETY: an `Avx2` exists only where the processor has AVX2.
            unsafe { $avx2($($arg),*) }
        }
    };
}
safe!(
    /// [`split3_f32_avx2`], safe.
    split3_f32 => split3_f32_avx2(v: &[Vector3<f32>]) -> Vector3<AutoSimd<[f32; 8]>>
);
safe!(
    /// [`split3_f64_avx2`], safe.
    split3_f64 => split3_f64_avx2(v: &[Vector3<f64>]) -> Vector3<AutoSimd<[f64; 4]>>
);
safe!(
    /// [`transpose_f32_avx2`], safe.
    transpose_f32 => transpose_f32_avx2(rows: &[AutoSimd<[f32; 8]>], f: impl FnMut(usize, usize, &[f32]))
);
safe!(
    /// [`transpose_f64_avx2`], safe.
    transpose_f64 => transpose_f64_avx2(rows: &[AutoSimd<[f64; 4]>], f: impl FnMut(usize, usize, &[f64]))
);

/// The shuffles against the portable paths they replace, on this machine if
/// it has AVX2 (`tests/tests/batch.rs` checks the whole batches, on both
/// paths).
#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;
    use nalgebra::SimdValue;

    fn numbered<T: Lanes>(n: usize) -> Vec<Vector3<T>> {
        (0..n)
            .map(|e| Vector3::from_fn(|i, _| nalgebra::convert((10 * e + i) as f64)))
            .collect()
    }

    fn split3_takes_lane_l_from_element_l<T: Lanes + PartialEq>(avx2: Avx2) {
        let v = numbered::<T>(<T as Lanes>::LANES);
        let lanes = T::avx2_split3(avx2, &v);
        for c in 0..3 {
            for (l, x) in v.iter().enumerate() {
                assert!(lanes[c].extract(l) == x[c], "component {c} of {l}");
            }
        }
    }

    fn transpose_passes_every_entry_once<T: Lanes + PartialEq>(avx2: Avx2, rows: usize) {
        let n = <T as Lanes>::LANES;
        let lanes: Vec<T::Auto> = (0..rows)
            .map(|k| {
                let lanes: Vec<T> = (0..n)
                    .map(|l| nalgebra::convert((100 * l + k) as f64))
                    .collect();
                T::auto_load(&lanes)
            })
            .collect();
        let mut seen = Vec::from_iter((0..n).map(|_| Vec::from_iter((0..rows).map(|_| None))));
        T::avx2_transpose(avx2, &lanes, |i, first, entries| {
            for (k, x) in entries.iter().enumerate() {
                assert!(
                    seen[i][first + k].is_none(),
                    "entry {} of {i} twice",
                    first + k
                );
                seen[i][first + k] = Some(*x);
            }
        });
        for (i, element) in seen.iter().enumerate() {
            for (k, x) in element.iter().enumerate() {
                let expected: T = nalgebra::convert((100 * i + k) as f64);
                assert!(*x == Some(expected), "entry {k} of {i}, {rows} rows");
            }
        }
    }

    #[test]
    fn the_shuffles_agree_with_the_portable_paths() {
        let Some(avx2) = available() else {
            // `available` is false only without AVX2 or with `DISABLE` set,
            // where nothing reaches these shuffles.
            return;
        };
        split3_takes_lane_l_from_element_l::<f32>(avx2);
        split3_takes_lane_l_from_element_l::<f64>(avx2);
        for rows in [1, 3, 4, 5, 8, 9, 12, 27] {
            transpose_passes_every_entry_once::<f32>(avx2, rows);
            transpose_passes_every_entry_once::<f64>(avx2, rows);
        }
    }
}
