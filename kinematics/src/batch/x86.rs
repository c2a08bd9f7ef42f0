//! In-register transposes between elements and lanes on x86, for the
//! plain-slice batches: gathering eight `Vector3<f32>` into three lanes (or
//! scattering nine lanes into eight matrices) one scalar at a time costs as
//! much as the kernel, because the compiler moves each scalar through its
//! own insert or extract. SSE2 (which every x86_64 has) shuffles whole
//! registers instead; `safe_arch` wraps the intrinsics safely, so this crate
//! keeps `unsafe` out.
//!
//! Gathering: eight `Vector3<f32>` (four `Vector3<f64>`) are 24 (12)
//! consecutive scalars, three or six loads and five (three) shuffles a
//! 128-bit lane; with AVX each 256-bit load fills both lanes, so one pass
//! does all eight (four). 3×3 matrices go through 4×4 (2×2) transposes, a
//! block of entries at a time. Scattering: 3-vectors by the inverse
//! shuffles, other outputs by 4×4 (2×2) transposes on the 128-bit halves
//! without AVX and `wide`'s own 8×8 (4×4) transposes with it (4×4 blocks on
//! 256 bits, with half the shuffles for nine rows, measured the same within
//! this machine's noise, 7.5–12.8 ms against 8.2–9.3 ms for body 3-2-1
//! `base_to_body_batch` of 2^20 f32 elements, so the shorter code stays).
//!
//! No `core::array::from_fn` or array `map` on these paths: their closures
//! can stay out of line, which for a gathered matrix meant a call and a
//! `memcpy` per chunk.
//!
//! `tests/tests/batch.rs` pins every slice batch to its scalar kernel bit
//! for bit, which these permutations must keep; run it with `RUSTFLAGS="-C
//! target-cpu=native"` too, for the AVX forms.

use bytemuck::cast;
#[cfg(target_feature = "avx")]
use safe_arch::{
    load_unaligned_hi_lo_m256, load_unaligned_hi_lo_m256d, m256, m256d, shuffle_m256,
    shuffle_m256d, unpack_hi_m256, unpack_hi_m256d, unpack_lo_m256, unpack_lo_m256d,
};
#[cfg(not(target_feature = "avx"))]
use safe_arch::{
    m128, m128d, shuffle_abi_f32_all_m128, shuffle_abi_f64_all_m128d, unpack_high_m128,
    unpack_high_m128d, unpack_low_m128, unpack_low_m128d,
};
use simba::simd::{WideF32x8, WideF64x4};
use wide::{f32x8, f64x4};

/// The `shufps` control word whose result is `[a[i], a[j], b[k], b[l]]`
/// (in each 128-bit lane).
const fn pick(i: i32, j: i32, k: i32, l: i32) -> i32 {
    i | j << 2 | k << 4 | l << 6
}

/// `[x, y, z]` from three registers whose every 128-bit lane holds four
/// 3-vectors one after another, `x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3`:
/// five `shufps` (`vshufps`, lane by lane, on 256 bits).
macro_rules! split3_f32 {
    ($shuffle:ident, $a:expr, $b:expr, $c:expr) => {{
        let (a, b, c) = ($a, $b, $c);
        let xy = $shuffle::<{ pick(2, 3, 1, 2) }>(b, c); // x2 y2 x3 y3
        let yz = $shuffle::<{ pick(1, 2, 0, 1) }>(a, b); // y0 z0 y1 z1
        [
            $shuffle::<{ pick(0, 3, 0, 2) }>(a, xy),
            $shuffle::<{ pick(0, 2, 1, 3) }>(yz, xy),
            $shuffle::<{ pick(1, 3, 0, 3) }>(yz, c),
        ]
    }};
}

/// Eight 3-vectors stored one after another (`v` holds 24 scalars) as the
/// lanes of their `x`, `y` and `z`. With AVX each load fills the two 128-bit
/// lanes with vectors 0–3 and 4–7, so one pass of shuffles does both.
#[inline(always)]
pub(super) fn split3_f32(v: &[f32]) -> [f32x8; 3] {
    let quads = v[..24].as_chunks::<4>().0;
    #[cfg(target_feature = "avx")]
    {
        let load = |q: usize| load_unaligned_hi_lo_m256(&quads[q + 3], &quads[q]);
        let [x, y, z] = split3_f32!(shuffle_m256, load(0), load(1), load(2));
        [cast(x), cast(y), cast(z)]
    }
    #[cfg(not(target_feature = "avx"))]
    {
        let load = |q: usize| m128::from_array(quads[q]);
        let lo = split3_f32!(shuffle_abi_f32_all_m128, load(0), load(1), load(2));
        let hi = split3_f32!(shuffle_abi_f32_all_m128, load(3), load(4), load(5));
        [
            cast([lo[0], hi[0]]),
            cast([lo[1], hi[1]]),
            cast([lo[2], hi[2]]),
        ]
    }
}

/// Four 3-vectors stored one after another (`v` holds 12 scalars) as the
/// lanes of their `x`, `y` and `z`: the pairs `x0 y0 | z0 x1 | y1 z1` give
/// `[x0 x1]`, `[y0 y1]`, `[z0 z1]` by one `shufpd` each (with AVX, vectors
/// 0–1 and 2–3 in the two 128-bit lanes at once).
#[inline(always)]
pub(super) fn split3_f64(v: &[f64]) -> [f64x4; 3] {
    let pairs = v[..12].as_chunks::<2>().0;
    #[cfg(target_feature = "avx")]
    {
        let load = |p: usize| load_unaligned_hi_lo_m256d(&pairs[p + 3], &pairs[p]);
        let (a, b, c) = (load(0), load(1), load(2));
        [
            cast(shuffle_m256d::<0b1010>(a, b)),
            cast(shuffle_m256d::<0b0101>(a, c)),
            cast(shuffle_m256d::<0b1010>(b, c)),
        ]
    }
    #[cfg(not(target_feature = "avx"))]
    {
        let half = |p: usize| {
            let load = |p: usize| m128d::from_array(pairs[p]);
            let (a, b, c) = (load(p), load(p + 1), load(p + 2));
            [
                shuffle_abi_f64_all_m128d::<0b10>(a, b), // a0 b1
                shuffle_abi_f64_all_m128d::<0b01>(a, c), // a1 c0
                shuffle_abi_f64_all_m128d::<0b10>(b, c), // b0 c1
            ]
        };
        let (lo, hi) = (half(0), half(3));
        [
            cast([lo[0], hi[0]]),
            cast([lo[1], hi[1]]),
            cast([lo[2], hi[2]]),
        ]
    }
}

/// The inverse of [`split3_f32!`]: `[x, y, z]`, four elements a 128-bit
/// lane, as `x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3` in each lane: two
/// unpacks and five shuffles.
macro_rules! merge3_f32 {
    ($unpack_low:ident, $unpack_high:ident, $shuffle:ident, $x:expr, $y:expr, $z:expr) => {{
        let (x, y, z) = ($x, $y, $z);
        let xy = $unpack_high(x, y); // x2 y2 x3 y3
        let yz = $unpack_low(y, z); // y0 z0 y1 z1
        let xxyz = $shuffle::<{ pick(0, 1, 0, 1) }>(x, yz); // x0 x1 y0 z0
        let zzxy = $shuffle::<{ pick(2, 3, 2, 3) }>(z, xy); // z2 z3 x3 y3
        [
            $shuffle::<{ pick(0, 2, 3, 1) }>(xxyz, xxyz),
            $shuffle::<{ pick(2, 3, 0, 1) }>(yz, xy),
            $shuffle::<{ pick(0, 2, 3, 1) }>(zzxy, zzxy),
        ]
    }};
}

/// Eight elements' `x`, `y`, `z` lanes written as eight 3-vectors one after
/// another (`out` holds 24 scalars).
#[inline(always)]
pub(super) fn merge3_f32(v: [f32x8; 3], out: &mut [f32]) {
    let out = out[..24].as_chunks_mut::<4>().0;
    #[cfg(target_feature = "avx")]
    {
        let [x, y, z]: [m256; 3] = [cast(v[0]), cast(v[1]), cast(v[2])];
        for (q, quads) in merge3_f32!(unpack_lo_m256, unpack_hi_m256, shuffle_m256, x, y, z)
            .into_iter()
            .enumerate()
        {
            let scalars = quads.to_array();
            out[q].copy_from_slice(&scalars[..4]);
            out[q + 3].copy_from_slice(&scalars[4..]);
        }
    }
    #[cfg(not(target_feature = "avx"))]
    {
        let [x, y, z]: [[m128; 2]; 3] = [cast(v[0]), cast(v[1]), cast(v[2])];
        for h in 0..2 {
            let quads = merge3_f32!(
                unpack_low_m128,
                unpack_high_m128,
                shuffle_abi_f32_all_m128,
                x[h],
                y[h],
                z[h]
            );
            for (q, quad) in quads.into_iter().enumerate() {
                out[3 * h + q] = quad.to_array();
            }
        }
    }
}

/// Four elements' `x`, `y`, `z` lanes written as four 3-vectors one after
/// another (`out` holds 12 scalars): per 128-bit lane `[x0 y0]`, `[z0 x1]`,
/// `[y1 z1]` by one unpack or `shufpd` each.
#[inline(always)]
pub(super) fn merge3_f64(v: [f64x4; 3], out: &mut [f64]) {
    let out = out[..12].as_chunks_mut::<2>().0;
    #[cfg(target_feature = "avx")]
    {
        let [x, y, z]: [m256d; 3] = [cast(v[0]), cast(v[1]), cast(v[2])];
        let pairs = [
            unpack_lo_m256d(x, y),
            shuffle_m256d::<0b1010>(z, x),
            unpack_hi_m256d(y, z),
        ];
        for (p, lanes) in pairs.into_iter().enumerate() {
            let scalars = lanes.to_array();
            out[p].copy_from_slice(&scalars[..2]);
            out[p + 3].copy_from_slice(&scalars[2..]);
        }
    }
    #[cfg(not(target_feature = "avx"))]
    {
        let [x, y, z]: [[m128d; 2]; 3] = [cast(v[0]), cast(v[1]), cast(v[2])];
        for h in 0..2 {
            let pairs = [
                unpack_low_m128d(x[h], y[h]),
                shuffle_abi_f64_all_m128d::<0b10>(z[h], x[h]),
                unpack_high_m128d(y[h], z[h]),
            ];
            for (p, pair) in pairs.into_iter().enumerate() {
                out[3 * h + p] = pair.to_array();
            }
        }
    }
}

/// The 4×4 transposes of four registers' 128-bit lanes, `[a, b, c, d]` to
/// `[a0 b0 c0 d0]`, `[a1 …]`, `[a2 …]`, `[a3 …]`: unpacks, then shuffles.
macro_rules! transpose4 {
    ($unpack_low:ident, $unpack_high:ident, $shuffle:ident, $q:expr) => {{
        let [a, b, c, d] = $q;
        let ab_low = $unpack_low(a, b); // a0 b0 a1 b1
        let cd_low = $unpack_low(c, d); // c0 d0 c1 d1
        let ab_high = $unpack_high(a, b); // a2 b2 a3 b3
        let cd_high = $unpack_high(c, d); // c2 d2 c3 d3
        [
            $shuffle::<{ pick(0, 1, 0, 1) }>(ab_low, cd_low),
            $shuffle::<{ pick(2, 3, 2, 3) }>(ab_low, cd_low),
            $shuffle::<{ pick(0, 1, 0, 1) }>(ab_high, cd_high),
            $shuffle::<{ pick(2, 3, 2, 3) }>(ab_high, cd_high),
        ]
    }};
}

/// Entry `k` of eight (`f32`) or four (`f64`) elements of `N` consecutive
/// scalars each (`v` holds them one after another) as row `k`: blocks of
/// four (two) entries by 4×4 (2×2) transposes, a last entry or three by
/// scalars (a block's load would read past the last element). Written out
/// without `core::array::from_fn`, whose closures the compiler may leave out
/// of line.
#[inline(always)]
pub(super) fn gather_rows_f32<const N: usize>(v: &[f32]) -> [WideF32x8; N] {
    let v = &v[..8 * N];
    let quad = |e: usize, k: usize| -> &[f32; 4] {
        v[e * N + k..e * N + k + 4]
            .try_into()
            .expect("in the elements")
    };
    let mut rows = [WideF32x8(f32x8::ZERO); N];
    let full = N / 4 * 4;
    for k in (0..full).step_by(4) {
        #[cfg(target_feature = "avx")]
        {
            let load = |e: usize| load_unaligned_hi_lo_m256(quad(e + 4, k), quad(e, k));
            let columns = transpose4!(
                unpack_lo_m256,
                unpack_hi_m256,
                shuffle_m256,
                [load(0), load(1), load(2), load(3)]
            );
            for (row, column) in rows[k..k + 4].iter_mut().zip(columns) {
                *row = WideF32x8(cast(column));
            }
        }
        #[cfg(not(target_feature = "avx"))]
        {
            let load = |e: usize| m128::from_array(*quad(e, k));
            let low = transpose4([load(0), load(1), load(2), load(3)]);
            let high = transpose4([load(4), load(5), load(6), load(7)]);
            for (j, row) in rows[k..k + 4].iter_mut().enumerate() {
                *row = WideF32x8(cast([low[j], high[j]]));
            }
        }
    }
    for (k, row) in rows.iter_mut().enumerate().skip(full) {
        let s = |e: usize| v[e * N + k];
        *row = WideF32x8(f32x8::from([
            s(0),
            s(1),
            s(2),
            s(3),
            s(4),
            s(5),
            s(6),
            s(7),
        ]));
    }
    rows
}

/// [`gather_rows_f32`] for four `f64` elements, in blocks of two entries:
/// one unpack each way.
#[inline(always)]
pub(super) fn gather_rows_f64<const N: usize>(v: &[f64]) -> [WideF64x4; N] {
    let v = &v[..4 * N];
    let pair = |e: usize, k: usize| -> &[f64; 2] {
        v[e * N + k..e * N + k + 2]
            .try_into()
            .expect("in the elements")
    };
    let mut rows = [WideF64x4(f64x4::ZERO); N];
    let full = N / 2 * 2;
    for k in (0..full).step_by(2) {
        #[cfg(target_feature = "avx")]
        {
            // Elements 0 and 2, 1 and 3, entries k and k + 1 of each.
            let a = load_unaligned_hi_lo_m256d(pair(2, k), pair(0, k));
            let b = load_unaligned_hi_lo_m256d(pair(3, k), pair(1, k));
            rows[k] = WideF64x4(cast(unpack_lo_m256d(a, b)));
            rows[k + 1] = WideF64x4(cast(unpack_hi_m256d(a, b)));
        }
        #[cfg(not(target_feature = "avx"))]
        {
            let load = |e: usize| m128d::from_array(*pair(e, k));
            let (a, b, c, d) = (load(0), load(1), load(2), load(3));
            rows[k] = WideF64x4(cast([unpack_low_m128d(a, b), unpack_low_m128d(c, d)]));
            rows[k + 1] = WideF64x4(cast([unpack_high_m128d(a, b), unpack_high_m128d(c, d)]));
        }
    }
    for (k, row) in rows.iter_mut().enumerate().skip(full) {
        let s = |e: usize| v[e * N + k];
        *row = WideF64x4(f64x4::from([s(0), s(1), s(2), s(3)]));
    }
    rows
}

/// [`transpose4!`] of four `m128`.
#[cfg(not(target_feature = "avx"))]
#[inline(always)]
fn transpose4(q: [m128; 4]) -> [m128; 4] {
    transpose4!(
        unpack_low_m128,
        unpack_high_m128,
        shuffle_abi_f32_all_m128,
        q
    )
}

/// With AVX, blocks of as many rows as lanes through `wide`'s in-register
/// transposes (a last block of fewer rows padded with zeros, which are not
/// passed on).
#[cfg(target_feature = "avx")]
macro_rules! square_blocks {
    ($name:ident, $simd:ty, $wide:ident, $t:ty, $n:literal) => {
        #[doc = concat!("[`Lanes::transpose`](super::Lanes::transpose) for `", stringify!($wide), "` rows.")]
        #[inline(always)]
        pub(super) fn $name(rows: &[$simd], mut f: impl FnMut(usize, usize, &[$t])) {
            for (b, block) in rows.chunks($n).enumerate() {
                let mut square = [$wide::splat(0.0); $n];
                for (s, row) in square.iter_mut().zip(block) {
                    *s = row.0;
                }
                for (i, column) in $wide::transpose(square).iter().enumerate() {
                    f(i, $n * b, &column.to_array()[..block.len()]);
                }
            }
        }
    };
}

#[cfg(target_feature = "avx")]
square_blocks!(transpose_f32, WideF32x8, f32x8, f32, 8);
#[cfg(target_feature = "avx")]
square_blocks!(transpose_f64, WideF64x4, f64x4, f64, 4);

/// [`Lanes::transpose`](super::Lanes::transpose) for `f32x8` rows without
/// AVX: a 4×4 transpose per block of four rows and 128-bit half (a last
/// block of fewer rows padded with zeros, which are not passed on).
#[cfg(not(target_feature = "avx"))]
#[inline(always)]
pub(super) fn transpose_f32(rows: &[WideF32x8], mut f: impl FnMut(usize, usize, &[f32])) {
    for (b, block) in rows.chunks(4).enumerate() {
        let mut halves = [[m128::default(); 4]; 2];
        for (r, row) in block.iter().enumerate() {
            let [low, high]: [m128; 2] = cast(row.0);
            halves[0][r] = low;
            halves[1][r] = high;
        }
        for (h, q) in halves.into_iter().enumerate() {
            for (j, column) in transpose4(q).into_iter().enumerate() {
                f(4 * h + j, 4 * b, &column.to_array()[..block.len()]);
            }
        }
    }
}

/// [`Lanes::transpose`](super::Lanes::transpose) for `f64x4` rows: without
/// AVX in 2×2 blocks of each 128-bit half (one unpack each way).
#[cfg(not(target_feature = "avx"))]
#[inline(always)]
pub(super) fn transpose_f64(rows: &[WideF64x4], mut f: impl FnMut(usize, usize, &[f64])) {
    for (b, block) in rows.chunks(2).enumerate() {
        let first: [m128d; 2] = cast(block[0].0);
        let second: [m128d; 2] = block.get(1).map_or([m128d::default(); 2], |r| cast(r.0));
        for h in 0..2 {
            let low = unpack_low_m128d(first[h], second[h]);
            let high = unpack_high_m128d(first[h], second[h]);
            f(2 * h, 2 * b, &low.to_array()[..block.len()]);
            f(2 * h + 1, 2 * b, &high.to_array()[..block.len()]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::{vec, vec::Vec};

    /// Scalars numbered by their place in memory: entry `k` of element `e`
    /// (of `n` entries) is `e * n + k`.
    fn iota<T: From<u16>>(len: usize) -> Vec<T> {
        (0..len as u16).map(T::from).collect()
    }

    #[test]
    fn split3_takes_every_third_scalar() {
        let v: Vec<f32> = iota(24);
        for (c, lanes) in split3_f32(&v).iter().enumerate() {
            let expected: [f32; 8] = core::array::from_fn(|e| (3 * e + c) as f32);
            assert_eq!(lanes.to_array(), expected, "component {c}");
        }
        let v: Vec<f64> = iota(12);
        for (c, lanes) in split3_f64(&v).iter().enumerate() {
            let expected: [f64; 4] = core::array::from_fn(|e| (3 * e + c) as f64);
            assert_eq!(lanes.to_array(), expected, "component {c}");
        }
    }

    #[test]
    fn merge3_undoes_split3() {
        let v: Vec<f32> = iota(24);
        let mut out = vec![0.0f32; 24];
        merge3_f32(split3_f32(&v), &mut out);
        assert_eq!(out, v);
        let v: Vec<f64> = iota(12);
        let mut out = vec![0.0f64; 12];
        merge3_f64(split3_f64(&v), &mut out);
        assert_eq!(out, v);
    }

    /// Row `k` holds entry `k` of every element, for entry counts with and
    /// without a partial block.
    macro_rules! check_gather {
        ($($n:literal),*) => {$(
            let v: Vec<f32> = iota(8 * $n);
            for (k, row) in gather_rows_f32::<$n>(&v).iter().enumerate() {
                let expected: [f32; 8] = core::array::from_fn(|e| (e * $n + k) as f32);
                assert_eq!(row.0.to_array(), expected, "{} entries, row {k}", $n);
            }
            let v: Vec<f64> = iota(4 * $n);
            for (k, row) in gather_rows_f64::<$n>(&v).iter().enumerate() {
                let expected: [f64; 4] = core::array::from_fn(|e| (e * $n + k) as f64);
                assert_eq!(row.0.to_array(), expected, "{} entries, row {k}", $n);
            }
        )*};
    }

    #[test]
    fn gathers_put_entry_k_of_every_element_in_row_k() {
        check_gather!(1, 2, 3, 4, 5, 8, 9);
    }

    /// Every entry of every element is passed once, at its place: rows of
    /// `k * lanes + e` for any number of rows, whole blocks or not.
    macro_rules! check_transpose {
        ($transpose:ident, $simd:ident, $wide:ident, $t:ty, $lanes:literal) => {
            for n in 1..=27 {
                let rows: Vec<$simd> = (0..n)
                    .map(|k| {
                        $simd($wide::from(core::array::from_fn(|e| {
                            ($lanes * k + e) as $t
                        })))
                    })
                    .collect();
                let mut seen = vec![0; $lanes * n];
                $transpose(&rows, |e, first, entries| {
                    for (k, x) in (first..).zip(entries) {
                        assert_eq!(
                            *x,
                            ($lanes * k + e) as $t,
                            "{n} rows, element {e}, entry {k}"
                        );
                        seen[$lanes * k + e] += 1;
                    }
                });
                assert!(seen.iter().all(|&s| s == 1), "{n} rows: {seen:?}");
            }
        };
    }

    #[test]
    fn transposes_pass_every_entry_once_in_place() {
        check_transpose!(transpose_f32, WideF32x8, f32x8, f32, 8);
        check_transpose!(transpose_f64, WideF64x4, f64x4, f64, 4);
    }
}
