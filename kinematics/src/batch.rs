//! Many orientations at once: the generated closed forms run on SIMD lanes,
//! with a vectorised `sin_cos`, which is where the time of a scalar kernel
//! goes.
//!
//! Two layouts:
//!
//! - **Lanes (AoSoA), the fast one.** Every straight-arithmetic method of a
//!   sequence is generic over `SimdRealField`, so a `Vector3<WideF32x8>` of
//!   angles is eight orientations and `base_to_body` of it is eight matrices,
//!   with no gathering or scattering. Keep your state as slices of
//!   `Vector3<WideF32x8>` (or `WideF64x4`) and call the methods directly.
//! - **Plain slices (AoS), the convenient one.** The `*_batch` methods of
//!   [`RotationSequence`](crate::RotationSequence) take `&[Vector3<f32>]` (or
//!   `f64`) and write `&mut [Matrix3<f32>]`: they gather each chunk of 8 (or
//!   4) inputs into lanes, run the same kernel, and scatter the results; the
//!   remainder runs the scalar kernel. On x86 the gathering and scattering
//!   are in-register shuffles (`batch/x86.rs`); elsewhere they move one
//!   scalar at a time.
//! - **Columns (SoA), for data kept one slice per component.** The
//!   `*_columns` methods take each input vector as three slices (`[&θ1,
//!   &θ2, &θ3]`) and write each output entry to its own slice (matrices
//!   row-major `r11, r12, …, r33`, the Euler parameters scalar first, the
//!   Jacobians one matrix after the other): a chunk of lanes is a plain load
//!   or store per component, with no transposing.
//!
//! **Run-time AVX2.** On x86-64 a build for the default target compiles the
//! lanes for SSE2 (`wide` chooses its code when it is compiled). Where the
//! processor has AVX2, the `*_batch` and `*_columns` forms of the generated
//! kernels run AVX2 entry points instead (`batch/avx2.rs`): the same kernels
//! on simba's `AutoSimd` arrays, vectorised inside `#[target_feature]`
//! functions. They fuse no multiply-add, as the default target's lanes
//! fuse none, so either path gives the scalar kernel's bits; a native build
//! (`-C target-cpu=native`) fuses them and is faster still. Setting the
//! environment variable `KINEMATICS_NO_AVX2` before the first batch keeps
//! the SSE2 lanes. The extraction batches, the lanes types used directly and
//! the `chain!` batches run the SSE2 lanes.
//!
//! The lanes and the scalar kernels compute their sines and cosines with
//! the crate's own SIMD polynomial ([`crate::sin_cos`], within 1 ULP of the
//! exact values), lane by lane, then the same arithmetic: a batch of a
//! closed form gives the scalar kernel's results bit for bit. The extraction
//! batches use a SIMD `atan2` of their own and agree with the scalar
//! extraction within a few ULPs, not bit for bit (`tests/tests/batch.rs`).
//!
//! ```
//! use kinematics::batch::WideF32x8;
//! use kinematics::nalgebra::{Matrix3, SimdValue, Vector3};
//! use kinematics::{RotationSequence, sequences::Body321};
//!
//! // Plain slices.
//! let angles: Vec<Vector3<f32>> = (0..100).map(|i| Vector3::new(0.01 * i as f32, 0.2, -0.3)).collect();
//! let mut out = vec![Matrix3::zeros(); angles.len()];
//! Body321.base_to_body_batch(&angles, &mut out);
//! assert!((out[42] - Body321.base_to_body(&angles[42])).abs().max() < 1e-6);
//!
//! // Columns: one slice per angle in, one per entry of [R] out (row-major).
//! let (yaw, pitch, roll): (Vec<f32>, Vec<f32>, Vec<f32>) =
//!     (angles.iter().map(|a| a[0]).collect(), vec![0.2; 100], vec![-0.3; 100]);
//! let mut r = vec![vec![0.0f32; 100]; 9];
//! let [r11, r12, r13, r21, r22, r23, r31, r32, r33] = &mut r[..] else { unreachable!() };
//! Body321.base_to_body_columns([&yaw, &pitch, &roll], [r11, r12, r13, r21, r22, r23, r31, r32, r33]);
//! assert!((r[2][42] - out[42][(0, 2)]).abs() < 1e-6); // r13 = −sin θ2
//!
//! // Lanes: eight orientations in one call.
//! let lanes = Vector3::new(WideF32x8::splat(0.1), WideF32x8::splat(0.2), WideF32x8::splat(-0.3));
//! let m = Body321.base_to_body(&lanes);
//! assert!((m[(0, 2)].0.to_array()[5] + 0.2f32.sin()).abs() < 1e-6);
//! ```

use nalgebra::{
    Matrix3, RealField, Rotation3, SMatrix, SVector, SimdBool, SimdRealField, UnitQuaternion,
    Vector3,
};
pub use simba::simd::{WideF32x8, WideF64x4};

use crate::{Singularity, singularity_threshold};
use kinematics_spec::Spec;

/// The sealing of [`Lanes`]: only this crate implements it.
mod sealed {
    /// Implemented for `f32` and `f64` alone.
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A scalar type with a SIMD lane type: `f32` runs 8 lanes
/// ([`WideF32x8`]), `f64` 4 ([`WideF64x4`]).
///
/// Sealed: `f32` and `f64` are its only implementations, so its methods,
/// the plumbing of the batch forms (hidden from these docs), may change
/// without breaking code that names `T: Lanes`.
pub trait Lanes: RealField + Copy + sealed::Sealed {
    /// The lane type.
    type Simd: SimdRealField<Element = Self> + Copy;
    /// The lanes of the run-time AVX2 batches: simba's `AutoSimd` array of
    /// `LANES` scalars (`batch/avx2.rs`).
    #[doc(hidden)]
    type Auto: SimdRealField<Element = Self> + Copy;
    /// How many scalars one lane value holds.
    const LANES: usize;
    /// The [`Auto`](Self::Auto) lanes of `xs[0..LANES]`.
    #[doc(hidden)]
    fn auto_load(xs: &[Self]) -> Self::Auto;
    /// Writes the [`Auto`](Self::Auto) lanes `v` to `out[0..LANES]`.
    #[doc(hidden)]
    fn auto_store(v: Self::Auto, out: &mut [Self]);
    /// The [`Auto`](Self::Auto) lanes of the `LANES` vectors `v[0..LANES]`,
    /// by AVX2 shuffles.
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
    #[doc(hidden)]
    #[allow(private_interfaces, reason = "sealed: only this crate calls it")]
    fn avx2_split3(avx2: avx2::Avx2, v: &[Vector3<Self>]) -> Vector3<Self::Auto>;
    /// [`transpose`](Self::transpose) of [`Auto`](Self::Auto) rows, by AVX2
    /// shuffles.
    #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
    #[doc(hidden)]
    #[allow(private_interfaces, reason = "sealed: only this crate calls it")]
    fn avx2_transpose(avx2: avx2::Avx2, rows: &[Self::Auto], f: impl FnMut(usize, usize, &[Self]));
    /// The lane value of `LANES` scalars, `f(0)` to `f(LANES − 1)`.
    #[doc(hidden)]
    fn gather(f: impl FnMut(usize) -> Self) -> Self::Simd;
    /// Calls `f(i, lane i)` for every lane of `v`, unpacking it once.
    #[doc(hidden)]
    fn spread(v: Self::Simd, f: impl FnMut(usize, Self));
    /// `atan2(y, x)` of each lane, with the `wide` crate's vectorised
    /// rational approximation (after Agner Fog's vector class library) rather
    /// than one libm call per lane; `tests/tests/batch.rs` bounds its error.
    #[doc(hidden)]
    fn lanes_atan2(y: Self::Simd, x: Self::Simd) -> Self::Simd;
    /// The lanes of the `LANES` vectors or matrices `xs`, `xs[l]` in lane
    /// `l`.
    #[doc(hidden)]
    #[inline]
    fn gather_matrices<const R: usize, const C: usize>(
        xs: &[SMatrix<Self, R, C>],
    ) -> SMatrix<Self::Simd, R, C> {
        entrywise(xs)
    }
    /// Writes lane `l` of `m` to `out[l]`, for the `LANES` vectors or
    /// matrices of `out`.
    #[doc(hidden)]
    #[inline]
    fn scatter_matrices<const R: usize, const C: usize>(
        m: &SMatrix<Self::Simd, R, C>,
        out: &mut [SMatrix<Self, R, C>],
    ) {
        by_transpose(m, out);
    }
    /// The lanes of the `LANES` rotations `xs`, `xs[l]` in lane `l`:
    /// [`gather_matrices`](Self::gather_matrices) of their matrices.
    #[doc(hidden)]
    #[inline]
    fn gather_rotations(xs: &[Rotation3<Self>]) -> Rotation3<Self::Simd> {
        Rotation3::from_matrix_unchecked(entrywise_rotations(xs))
    }
    /// The lane value of `xs[0..LANES]`.
    #[doc(hidden)]
    fn load(xs: &[Self]) -> Self::Simd;
    /// Writes the lanes of `v` to `out[0..LANES]`.
    #[doc(hidden)]
    fn store(v: Self::Simd, out: &mut [Self]);
    /// From lane-major to element-major: with `rows[k]` holding entry `k` of
    /// `LANES` elements, calls `f(i, first, entries)` with the consecutive
    /// entries `first, first + 1, …` of element `i`, until every entry of
    /// every element was given once.
    #[doc(hidden)]
    #[inline]
    fn transpose(rows: &[Self::Simd], f: impl FnMut(usize, usize, &[Self])) {
        lane_by_lane::<Self>(rows, f);
    }
}

/// [`Lanes::transpose`] one scalar at a time (where no target-specific form
/// exists).
#[inline]
fn lane_by_lane<T: Lanes>(rows: &[T::Simd], mut f: impl FnMut(usize, usize, &[T])) {
    for (k, row) in rows.iter().enumerate() {
        T::spread(*row, |i, x| f(i, k, &[x]));
    }
}

/// [`Lanes::scatter_matrices`] through [`Lanes::transpose`].
#[inline]
fn by_transpose<T: Lanes, const R: usize, const C: usize>(
    m: &SMatrix<T::Simd, R, C>,
    out: &mut [SMatrix<T, R, C>],
) {
    T::transpose(m.as_slice(), |i, first, entries| {
        out[i].as_mut_slice()[first..first + entries.len()].copy_from_slice(entries);
    });
}

/// [`Lanes::gather_matrices`] entry by entry, each entry's lanes one by one.
#[inline]
fn entrywise<T: Lanes, const R: usize, const C: usize>(
    xs: &[SMatrix<T, R, C>],
) -> SMatrix<T::Simd, R, C> {
    SMatrix::from_fn(|i, j| T::gather(|l| xs[l][(i, j)]))
}

/// [`Lanes::gather_rotations`] entry by entry, as [`entrywise`].
#[inline]
fn entrywise_rotations<T: Lanes>(xs: &[Rotation3<T>]) -> Matrix3<T::Simd> {
    Matrix3::from_fn(|i, j| T::gather(|l| xs[l][(i, j)]))
}

#[cfg(all(
    any(target_arch = "x86", target_arch = "x86_64"),
    target_feature = "sse2"
))]
mod x86;

#[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
mod avx2;

macro_rules! lanes {
    ($t:ty, $simd:ident, $n:literal, $split:ident, $merge:ident, $gather:ident, $transpose:ident) => {
        impl Lanes for $t {
            #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
            #[inline(always)]
            #[allow(private_interfaces, reason = "sealed: only this crate calls it")]
            fn avx2_split3(avx2: avx2::Avx2, v: &[Vector3<$t>]) -> Vector3<Self::Auto> {
                avx2::$split(avx2, v)
            }
            #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
            #[inline(always)]
            #[allow(private_interfaces, reason = "sealed: only this crate calls it")]
            fn avx2_transpose(
                avx2: avx2::Avx2,
                rows: &[Self::Auto],
                f: impl FnMut(usize, usize, &[$t]),
            ) {
                avx2::$transpose(avx2, rows, f)
            }
            type Simd = $simd;
            type Auto = simba::simd::AutoSimd<[$t; $n]>;
            const LANES: usize = $n;
            /// One array copy, which the AVX2 columns load as one register.
            #[inline(always)]
            fn auto_load(xs: &[$t]) -> Self::Auto {
                let lanes: [$t; $n] = xs[..$n].try_into().expect("LANES scalars");
                simba::simd::AutoSimd(lanes)
            }
            #[inline(always)]
            fn auto_store(v: Self::Auto, out: &mut [$t]) {
                out[..$n].copy_from_slice(&v.0);
            }
            #[inline]
            fn gather(f: impl FnMut(usize) -> $t) -> $simd {
                <$simd>::from(core::array::from_fn::<$t, $n, _>(f))
            }
            #[inline]
            fn spread(v: $simd, mut f: impl FnMut(usize, $t)) {
                let lanes: [$t; $n] = v.into();
                for (i, x) in lanes.into_iter().enumerate() {
                    f(i, x);
                }
            }
            #[inline]
            fn lanes_atan2(y: $simd, x: $simd) -> $simd {
                $simd(y.0.atan2(x.0))
            }
            /// Vectors and 3×3 matrices by in-register shuffles
            /// (`src/batch/x86.rs`), other matrices entry by entry.
            #[cfg(all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ))]
            #[inline]
            fn gather_matrices<const R: usize, const C: usize>(
                xs: &[SMatrix<$t, R, C>],
            ) -> SMatrix<$simd, R, C> {
                let v = bytemuck::cast_slice(&xs[..$n]);
                if R * C == 3 {
                    let v = x86::$split(v);
                    SMatrix::from_fn(|i, j| $simd(v[i + R * j]))
                } else if R * C == 9 {
                    let rows = x86::$gather::<9>(v);
                    SMatrix::from_fn(|i, j| rows[i + R * j])
                } else {
                    entrywise(xs)
                }
            }
            /// As 3×3 matrices (`src/batch/x86.rs`).
            #[cfg(all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ))]
            #[inline]
            fn gather_rotations(xs: &[Rotation3<$t>]) -> Rotation3<$simd> {
                let rows = x86::$gather::<9>(bytemuck::cast_slice(&xs[..$n]));
                Rotation3::from_matrix_unchecked(Matrix3::from_fn(|i, j| rows[i + 3 * j]))
            }
            /// Vectors by in-register shuffles (`src/batch/x86.rs`), other
            /// matrices by [`Lanes::transpose`].
            #[cfg(all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ))]
            #[inline]
            fn scatter_matrices<const R: usize, const C: usize>(
                m: &SMatrix<$simd, R, C>,
                out: &mut [SMatrix<$t, R, C>],
            ) {
                if R * C == 3 {
                    let v = m.as_slice();
                    x86::$merge(
                        [v[0].0, v[1].0, v[2].0],
                        bytemuck::cast_slice_mut(&mut out[..$n]),
                    );
                } else {
                    by_transpose(m, out);
                }
            }
            #[inline]
            fn load(xs: &[$t]) -> $simd {
                let mut lanes = [0.0; $n];
                lanes.copy_from_slice(&xs[..$n]);
                <$simd>::from(lanes)
            }
            #[inline]
            fn store(v: $simd, out: &mut [$t]) {
                let lanes: [$t; $n] = v.into();
                out[..$n].copy_from_slice(&lanes);
            }
            /// Blocks of rows by in-register transposes (`src/batch/x86.rs`).
            #[cfg(all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "sse2"
            ))]
            #[inline]
            fn transpose(rows: &[$simd], f: impl FnMut(usize, usize, &[$t])) {
                x86::$transpose(rows, f)
            }
        }
    };
}

/// An input whose lane form is gathered from `LANES` elements.
pub(crate) trait Gather: Sized + Copy {
    /// The scalar type of the lanes.
    type Scalar: Lanes;
    /// The same input over lanes.
    type Simd: Copy;
    /// The lane value whose lane `i` is `xs[i]`, for `xs.len()` = `LANES`.
    fn gather(xs: &[Self]) -> Self::Simd;
}

/// Vectors and matrices alike, entry by entry.
impl<T: Lanes, const R: usize, const C: usize> Gather for SMatrix<T, R, C> {
    type Scalar = T;
    type Simd = SMatrix<T::Simd, R, C>;
    #[inline]
    fn gather(xs: &[Self]) -> Self::Simd {
        T::gather_matrices(xs)
    }
}

/// A quaternion's components `(x, y, z, w)`, component by component.
impl<T: Lanes> Gather for nalgebra::UnitQuaternion<T> {
    type Scalar = T;
    type Simd = nalgebra::Vector4<T::Simd>;
    #[inline]
    fn gather(xs: &[Self]) -> Self::Simd {
        nalgebra::Vector4::from_fn(|k, _| T::gather(|l| xs[l].quaternion().coords[k]))
    }
}

impl<T: Lanes> Gather for Rotation3<T> {
    type Scalar = T;
    type Simd = Rotation3<T::Simd>;
    #[inline]
    fn gather(xs: &[Self]) -> Self::Simd {
        T::gather_rotations(xs)
    }
}

lanes!(
    f32,
    WideF32x8,
    8,
    split3_f32,
    merge3_f32,
    gather_rows_f32,
    transpose_f32
);
lanes!(
    f64,
    WideF64x4,
    4,
    split3_f64,
    merge3_f64,
    gather_rows_f64,
    transpose_f64
);

/// An output whose lane form can be written out element by element.
pub(crate) trait Scatter<T: Lanes>: Sized {
    /// The same output over lanes.
    type Simd;
    /// Writes lane `i` of `v` to `out[i]`, for `out.len()` = `LANES`.
    fn scatter(v: &Self::Simd, out: &mut [Self]);
}

/// Vectors and matrices alike, entry by entry in storage order.
impl<T: Lanes, const R: usize, const C: usize> Scatter<T> for SMatrix<T, R, C> {
    type Simd = SMatrix<T::Simd, R, C>;
    #[inline]
    fn scatter(m: &SMatrix<T::Simd, R, C>, out: &mut [Self]) {
        T::scatter_matrices(m, out);
    }
}

impl<T: Lanes> Scatter<T> for Rotation3<T> {
    type Simd = Rotation3<T::Simd>;
    #[inline]
    fn scatter(r: &Rotation3<T::Simd>, out: &mut [Self]) {
        T::transpose(r.matrix().as_slice(), |i, first, entries| {
            let m = out[i].matrix_mut_unchecked().as_mut_slice();
            m[first..first + entries.len()].copy_from_slice(entries);
        });
    }
}

impl<T: Lanes> Scatter<T> for UnitQuaternion<T> {
    type Simd = UnitQuaternion<T::Simd>;
    #[inline]
    fn scatter(q: &UnitQuaternion<T::Simd>, out: &mut [Self]) {
        T::transpose(q.coords.as_slice(), |i, first, entries| {
            let c = out[i].as_mut_unchecked().coords.as_mut_slice();
            c[first..first + entries.len()].copy_from_slice(entries);
        });
    }
}

impl<T: Lanes> Scatter<T> for [Matrix3<T>; 3] {
    type Simd = [Matrix3<T::Simd>; 3];
    #[inline]
    fn scatter(m: &[Matrix3<T::Simd>; 3], out: &mut [Self]) {
        for (j, m) in m.iter().enumerate() {
            T::transpose(m.as_slice(), |i, first, entries| {
                out[i][j].as_mut_slice()[first..first + entries.len()].copy_from_slice(entries);
            });
        }
    }
}

/// An output written as columns: entry `k` of every element to column `k`.
pub(crate) trait Columns<T: Lanes>: Sized {
    /// The same output over lanes.
    type Simd;
    /// How many entries (columns) it has.
    const N: usize;
    /// Entry `k`: row-major for matrices, scalar first for quaternions.
    fn entry(&self, k: usize) -> T;
    /// Entry `k` of each lane.
    fn lane_entry(v: &Self::Simd, k: usize) -> T::Simd;
}

impl<T: Lanes, const R: usize, const C: usize> Columns<T> for SMatrix<T, R, C> {
    type Simd = SMatrix<T::Simd, R, C>;
    const N: usize = R * C;
    #[inline]
    fn entry(&self, k: usize) -> T {
        self[(k / C, k % C)]
    }
    #[inline]
    fn lane_entry(v: &Self::Simd, k: usize) -> T::Simd {
        v[(k / C, k % C)]
    }
}

impl<T: Lanes> Columns<T> for Rotation3<T> {
    type Simd = Rotation3<T::Simd>;
    const N: usize = 9;
    #[inline]
    fn entry(&self, k: usize) -> T {
        self.matrix()[(k / 3, k % 3)]
    }
    #[inline]
    fn lane_entry(v: &Self::Simd, k: usize) -> T::Simd {
        v.matrix()[(k / 3, k % 3)]
    }
}

impl<T: Lanes> Columns<T> for UnitQuaternion<T> {
    type Simd = UnitQuaternion<T::Simd>;
    const N: usize = 4;
    #[inline]
    fn entry(&self, k: usize) -> T {
        self.coords[(k + 3) % 4]
    }
    #[inline]
    fn lane_entry(v: &Self::Simd, k: usize) -> T::Simd {
        v.coords[(k + 3) % 4]
    }
}

impl<T: Lanes> Columns<T> for [Matrix3<T>; 3] {
    type Simd = [Matrix3<T::Simd>; 3];
    const N: usize = 27;
    #[inline]
    fn entry(&self, k: usize) -> T {
        self[k / 9][((k % 9) / 3, k % 3)]
    }
    #[inline]
    fn lane_entry(v: &Self::Simd, k: usize) -> T::Simd {
        v[k / 9][((k % 9) / 3, k % 3)]
    }
}

/// An output of a generated kernel over the [`Lanes::Auto`] lanes of the
/// run-time AVX2 entry points (`batch/avx2.rs`).
#[cfg_attr(
    not(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2"))),
    allow(dead_code, reason = "the AVX2 entry points alone read it")
)]
pub(crate) trait AutoLanes<T: Lanes>: Sized {
    /// The same output over lanes.
    type Auto;
    /// Calls `f(offset, entries)` for each part of `v` whose entries are
    /// contiguous, with its first entry's place in storage order.
    fn parts(v: &Self::Auto, f: impl FnMut(usize, &[T::Auto]));
    /// The entries of `self` from `offset` (a part's) in storage order.
    fn part_mut(&mut self, offset: usize) -> &mut [T];
    /// Entry `k` in [`Columns`]' order: row-major for matrices, the scalar
    /// first for quaternions.
    fn column(v: &Self::Auto, k: usize) -> T::Auto;
}

impl<T: Lanes, const R: usize, const C: usize> AutoLanes<T> for SMatrix<T, R, C> {
    type Auto = SMatrix<T::Auto, R, C>;
    #[inline(always)]
    fn parts(v: &Self::Auto, mut f: impl FnMut(usize, &[T::Auto])) {
        f(0, v.as_slice());
    }
    #[inline(always)]
    fn part_mut(&mut self, offset: usize) -> &mut [T] {
        &mut self.as_mut_slice()[offset..]
    }
    #[inline(always)]
    fn column(v: &Self::Auto, k: usize) -> T::Auto {
        v[(k / C, k % C)]
    }
}

impl<T: Lanes> AutoLanes<T> for Rotation3<T> {
    type Auto = Rotation3<T::Auto>;
    #[inline(always)]
    fn parts(v: &Self::Auto, mut f: impl FnMut(usize, &[T::Auto])) {
        f(0, v.matrix().as_slice());
    }
    #[inline(always)]
    fn part_mut(&mut self, offset: usize) -> &mut [T] {
        &mut self.matrix_mut_unchecked().as_mut_slice()[offset..]
    }
    #[inline(always)]
    fn column(v: &Self::Auto, k: usize) -> T::Auto {
        v.matrix()[(k / 3, k % 3)]
    }
}

impl<T: Lanes> AutoLanes<T> for UnitQuaternion<T> {
    type Auto = UnitQuaternion<T::Auto>;
    #[inline(always)]
    fn parts(v: &Self::Auto, mut f: impl FnMut(usize, &[T::Auto])) {
        f(0, v.coords.as_slice());
    }
    #[inline(always)]
    fn part_mut(&mut self, offset: usize) -> &mut [T] {
        &mut self.as_mut_unchecked().coords.as_mut_slice()[offset..]
    }
    #[inline(always)]
    fn column(v: &Self::Auto, k: usize) -> T::Auto {
        v.coords[(k + 3) % 4]
    }
}

impl<T: Lanes> AutoLanes<T> for [Matrix3<T>; 3] {
    type Auto = [Matrix3<T::Auto>; 3];
    #[inline(always)]
    fn parts(v: &Self::Auto, mut f: impl FnMut(usize, &[T::Auto])) {
        for (j, m) in v.iter().enumerate() {
            f(9 * j, m.as_slice());
        }
    }
    #[inline(always)]
    fn part_mut(&mut self, offset: usize) -> &mut [T] {
        self[offset / 9].as_mut_slice()
    }
    #[inline(always)]
    fn column(v: &Self::Auto, k: usize) -> T::Auto {
        v[k / 9][((k % 9) / 3, k % 3)]
    }
}

/// Panics unless every column, in and out, has the same length; returns it.
fn column_length<T, const K: usize, const M: usize>(
    inputs: &[[&[T]; 3]; K],
    out: &[&mut [T]; M],
) -> usize {
    let n = out.first().map_or(0, |c| c.len());
    let same = inputs.iter().flatten().all(|c| c.len() == n) && out.iter().all(|c| c.len() == n);
    assert!(same, "every column, in and out, must have the same length");
    n
}

/// Element `i` of column-wise vectors.
#[inline]
fn row<T: Copy, const K: usize>(inputs: &[[&[T]; 3]; K], i: usize) -> [Vector3<T>; K] {
    let v = |k: usize| Vector3::new(inputs[k][0][i], inputs[k][1][i], inputs[k][2][i]);
    let mut out = [v(0); K];
    let mut k = 1;
    while k < K {
        out[k] = v(k);
        k += 1;
    }
    out
}

/// Element `i` of each input slice. `while` loops here and in the loops
/// over single elements, not `core::array::from_fn` or iterator adaptors:
/// a debug build runs every element of the closed-form batches through them
/// ([`on_lanes`]), compiled unoptimised in the calling crate, where each
/// adaptor step is a call.
#[inline]
pub(crate) fn element<I: Copy, const K: usize>(inputs: &[&[I]; K], i: usize) -> [I; K] {
    let mut out = [inputs[0][i]; K];
    let mut k = 1;
    while k < K {
        out[k] = inputs[k][i];
        k += 1;
    }
    out
}

/// The lanes of elements `start..start + LANES` of column-wise vectors: one
/// contiguous load per component.
#[inline]
fn lanes_of<T: Lanes, const K: usize>(
    inputs: &[[&[T]; 3]; K],
    start: usize,
) -> [Vector3<T::Simd>; K] {
    core::array::from_fn(|k| Vector3::from_fn(|c, _| T::load(&inputs[k][c][start..])))
}

/// [`run`] over columns: inputs three slices a vector, outputs one slice an
/// entry ([`Columns`]).
///
/// # Panics
/// If the columns differ in length.
#[inline]
pub(crate) fn run_columns<T, O, const K: usize, const M: usize>(
    inputs: [[&[T]; 3]; K],
    mut out: [&mut [T]; M],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> O::Simd,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) where
    T: Lanes,
    O: Columns<T>,
{
    const { assert!(M == O::N, "one output column per entry") };
    let len = column_length(&inputs, &out);
    let n = <T as Lanes>::LANES;
    let full = lanes_end(len, n);
    for start in (0..full).step_by(n) {
        let v = simd(&lanes_of(&inputs, start));
        for (k, column) in out.iter_mut().enumerate() {
            T::store(O::lane_entry(&v, k), &mut column[start..]);
        }
    }
    let mut i = full;
    while i < len {
        let o = scalar(&row(&inputs, i));
        let mut k = 0;
        while k < M {
            out[k][i] = o.entry(k);
            k += 1;
        }
        i += 1;
    }
}

/// The environment variable that makes a build with debug assertions run
/// the closed-form batches on lanes: set to `1` before the first batch (this
/// repository's `.cargo/config.toml` sets it for its tests).
#[cfg(feature = "std")]
const DEBUG_LANES: &str = "KINEMATICS_DEBUG_LANES";

/// Whether the closed-form batches (the generated kernels', bit for bit
/// the scalar kernels') run on lanes: always where debug assertions are off.
/// Where they are on (`cargo run`, `cargo test`), each lane operation is a
/// call compiled in the calling crate, unoptimised even when the
/// dependencies are optimised, since the batches are generic: 5–9× slower
/// than a loop of single calls, which give the same bits. There they loop
/// over the single calls, unless [`DEBUG_LANES`] is `1`. Decided once (0
/// undecided, 1 no, 2 yes).
#[inline]
fn on_lanes() -> bool {
    if !cfg!(debug_assertions) {
        return true;
    }
    #[cfg(feature = "std")]
    {
        use core::sync::atomic::{AtomicU8, Ordering};
        static STATE: AtomicU8 = AtomicU8::new(0);
        match STATE.load(Ordering::Relaxed) {
            0 => {
                let yes = std::env::var_os(DEBUG_LANES).is_some_and(|v| v == "1");
                STATE.store(if yes { 2 } else { 1 }, Ordering::Relaxed);
                yes
            }
            state => state == 2,
        }
    }
    #[cfg(not(feature = "std"))]
    false
}

/// Where the chunks of lanes end and the elements one at a time begin, for
/// `len` elements of `n` lanes: the last whole chunk, or `0` where
/// [`on_lanes`] is false.
#[inline]
fn lanes_end(len: usize, n: usize) -> usize {
    if on_lanes() { len / n * n } else { 0 }
}

/// The singularity of the first lane whose singular factor is below the
/// threshold, as the scalar method would report it: one vector comparison,
/// the lanes looked at one by one only when it finds one. For the lanes
/// `S` of either path, [`Lanes::Simd`] or [`Lanes::Auto`].
#[inline(always)]
fn check_factors<T: Lanes, S: SimdRealField<Element = T> + Copy>(
    factors: S,
    spec: Spec,
) -> Result<(), Singularity> {
    let threshold = singularity_threshold::<T>();
    if !factors.simd_abs().simd_lt(S::splat(threshold)).any() {
        return Ok(());
    }
    first_singular(factors, threshold, spec)
}

/// [`check_factors`]' cold path.
#[cold]
#[inline(never)]
fn first_singular<T: Lanes, S: SimdRealField<Element = T> + Copy>(
    factors: S,
    threshold: T,
    spec: Spec,
) -> Result<(), Singularity> {
    match (0..S::LANES)
        .map(|l| factors.extract(l))
        .find(|f| f.abs() < threshold)
    {
        Some(f) => Err(Singularity::new(spec, f)),
        None => Ok(()),
    }
}

/// [`run_checked`] over columns.
///
/// # Panics
/// If the columns differ in length.
#[inline]
pub(crate) fn run_columns_checked<T, const K: usize>(
    inputs: [[&[T]; 3]; K],
    mut out: [&mut [T]; 3],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> (Vector3<T::Simd>, T::Simd),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity>
where
    T: Lanes,
{
    let len = column_length(&inputs, &out);
    let n = <T as Lanes>::LANES;
    let full = lanes_end(len, n);
    for start in (0..full).step_by(n) {
        let (v, factors) = simd(&lanes_of(&inputs, start));
        check_factors(factors, spec)?;
        for (k, column) in out.iter_mut().enumerate() {
            T::store(v[k], &mut column[start..]);
        }
    }
    let mut i = full;
    while i < len {
        let o = scalar(&row(&inputs, i))?;
        let mut k = 0;
        while k < 3 {
            out[k][i] = o[k];
            k += 1;
        }
        i += 1;
    }
    Ok(())
}

/// The lanes of the `LANES` elements from `start` of each input. A loop
/// rather than `core::array::from_fn`, whose closure the compiler left out
/// of line for matrix inputs, returning each gathered matrix through a
/// `memcpy` (body 3-2-1 `angles_from_base_to_body_batch`).
#[inline]
fn gather<I: Gather, const K: usize>(inputs: &[&[I]; K], start: usize) -> [I::Simd; K] {
    const { assert!(K > 0, "at least one input") };
    let n = <I::Scalar as Lanes>::LANES;
    let lanes = |k: usize| I::gather(&inputs[k][start..start + n]);
    let mut out = [lanes(0); K];
    for (k, o) in out.iter_mut().enumerate().skip(1) {
        *o = lanes(k);
    }
    out
}

/// Panics unless every input slice has `n` elements.
fn check_lengths<I, const K: usize>(inputs: &[&[I]; K], n: usize) {
    for input in inputs {
        assert_eq!(
            input.len(),
            n,
            "every input slice must be as long as the output"
        );
    }
}

/// Runs `simd` on each full chunk of lanes of the `K` input slices and
/// `scalar` on the rest, writing `out`. `exact`: the two give the same bits
/// (a closed form, not an extraction), so a build with debug assertions may
/// run `scalar` on every element ([`on_lanes`]).
///
/// # Panics
/// If an input slice and `out` differ in length.
#[inline]
pub(crate) fn run<I, O, const K: usize>(
    inputs: [&[I]; K],
    out: &mut [O],
    simd: impl Fn(&[I::Simd; K]) -> O::Simd,
    scalar: impl Fn(&[I; K]) -> O,
    exact: bool,
) where
    I: Gather,
    O: Scatter<I::Scalar>,
{
    check_lengths(&inputs, out.len());
    let n = <I::Scalar as Lanes>::LANES;
    let full = if exact {
        lanes_end(out.len(), n)
    } else {
        out.len() / n * n
    };
    for (c, chunk) in out[..full].chunks_exact_mut(n).enumerate() {
        O::scatter(&simd(&gather(&inputs, c * n)), chunk);
    }
    let mut i = full;
    while i < out.len() {
        out[i] = scalar(&element(&inputs, i));
        i += 1;
    }
}

/// [`run`] for vectors in and matrices out: the batch forms of the types
/// `chain!` generates. Plumbing, re-exported hidden.
///
/// # Panics
/// If an input slice and `out` differ in length.
#[doc(hidden)]
#[inline]
pub fn matrices<T, const N: usize, const R: usize, const C: usize, const K: usize>(
    inputs: [&[SVector<T, N>]; K],
    out: &mut [SMatrix<T, R, C>],
    simd: impl Fn(&[SVector<T::Simd, N>; K]) -> SMatrix<T::Simd, R, C>,
    scalar: impl Fn(&[SVector<T, N>; K]) -> SMatrix<T, R, C>,
) where
    T: Lanes,
{
    check_lengths(&inputs, out.len());
    let n = <T as Lanes>::LANES;
    let full = lanes_end(out.len(), n);
    for (c, chunk) in out[..full].chunks_exact_mut(n).enumerate() {
        let lanes: [SVector<T::Simd, N>; K] = core::array::from_fn(|k| {
            SVector::from_fn(|i, _| T::gather(|l| inputs[k][c * n + l][i]))
        });
        let m = simd(&lanes);
        for (e, entry) in m.as_slice().iter().enumerate() {
            T::spread(*entry, |l, x| chunk[l].as_mut_slice()[e] = x);
        }
    }
    let mut i = full;
    while i < out.len() {
        out[i] = scalar(&element(&inputs, i));
        i += 1;
    }
}

/// The columns form of [`matrices`]: each input vector as `N` slices (one
/// per joint), each output entry as its own slice, row-major (`out[i * C +
/// j]` holds entry (i, j)), so that a chunk of lanes is one load or store per
/// component. Plumbing of the `chain!` types, re-exported hidden.
///
/// # Panics
/// If the slices differ in length.
#[doc(hidden)]
#[inline]
pub fn matrix_columns<
    T,
    const N: usize,
    const R: usize,
    const C: usize,
    const K: usize,
    const M: usize,
>(
    inputs: [[&[T]; N]; K],
    mut out: [&mut [T]; M],
    simd: impl Fn(&[SVector<T::Simd, N>; K]) -> SMatrix<T::Simd, R, C>,
    scalar: impl Fn(&[SVector<T, N>; K]) -> SMatrix<T, R, C>,
) where
    T: Lanes,
{
    const { assert!(M == R * C, "one output column per entry") };
    let len = out.first().map_or(0, |c| c.len());
    let same =
        inputs.iter().flatten().all(|c| c.len() == len) && out.iter().all(|c| c.len() == len);
    assert!(same, "every column, in and out, must have the same length");
    let n = <T as Lanes>::LANES;
    let full = lanes_end(len, n);
    for start in (0..full).step_by(n) {
        let lanes: [SVector<T::Simd, N>; K] =
            core::array::from_fn(|k| SVector::from_fn(|i, _| T::load(&inputs[k][i][start..])));
        let m = simd(&lanes);
        for (e, column) in out.iter_mut().enumerate() {
            T::store(m[(e / C, e % C)], &mut column[start..]);
        }
    }
    for i in full..len {
        let x: [SVector<T, N>; K] =
            core::array::from_fn(|k| SVector::from_fn(|j, _| inputs[k][j][i]));
        let m = scalar(&x);
        for (e, column) in out.iter_mut().enumerate() {
            column[i] = m[(e / C, e % C)];
        }
    }
}

/// [`run`] for a rate map: `simd` gives the outputs and the singular factor
/// of each lane, `scalar` the checked result. Stops at the first element whose
/// factor is below the threshold, as the scalar method would.
///
/// # Panics
/// If an input slice and `out` differ in length.
#[inline]
pub(crate) fn run_checked<T, const K: usize>(
    inputs: [&[Vector3<T>]; K],
    out: &mut [Vector3<T>],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> (Vector3<T::Simd>, T::Simd),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity>
where
    T: Lanes,
{
    check_lengths(&inputs, out.len());
    let n = <T as Lanes>::LANES;
    let full = lanes_end(out.len(), n);
    for (c, chunk) in out[..full].chunks_exact_mut(n).enumerate() {
        let (values, factors) = simd(&gather(&inputs, c * n));
        check_factors(factors, spec)?;
        Vector3::<T>::scatter(&values, chunk);
    }
    let mut i = full;
    while i < out.len() {
        out[i] = scalar(&element(&inputs, i))?;
        i += 1;
    }
    Ok(())
}

/// `$avx2`, an `avx2` entry point given the proof as `$a`, where the
/// build's target lacks AVX2 and the processor has it; `$sse2` otherwise,
/// which leaves the `$auto` kernel unused.
macro_rules! dispatch {
    (|$a:ident| $avx2:expr, $sse2:expr, $auto:ident) => {{
        #[cfg(all(feature = "std", target_arch = "x86_64", not(target_feature = "avx2")))]
        if let Some($a) = avx2::available().filter(|_| on_lanes()) {
            return $avx2;
        }
        let _ = &$auto;
        $sse2
    }};
}

/// [`run`] for a generated kernel, with its [`Lanes::Auto`] form `auto`
/// for the run-time AVX2 entry point where the build's target lacks AVX2
/// and the processor has it (`batch/avx2.rs`; the same bits either way).
///
/// # Panics
/// If an input slice and `out` differ in length.
#[inline]
pub(crate) fn kernel<T, O, const K: usize>(
    inputs: [&[Vector3<T>]; K],
    out: &mut [O],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> O::Simd,
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> <O as AutoLanes<T>>::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) where
    T: Lanes,
    O: Scatter<T> + AutoLanes<T>,
{
    dispatch!(
        |avx2| avx2::run(avx2, inputs, out, auto, scalar),
        run(inputs, out, simd, scalar, true),
        auto
    );
}

/// [`run_checked`] with the AVX2 entry point, as [`kernel`].
///
/// # Panics
/// If an input slice and `out` differ in length.
#[inline]
pub(crate) fn kernel_checked<T, const K: usize>(
    inputs: [&[Vector3<T>]; K],
    out: &mut [Vector3<T>],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> (Vector3<T::Simd>, T::Simd),
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity>
where
    T: Lanes,
{
    dispatch!(
        |avx2| avx2::run_checked(avx2, inputs, out, auto, scalar, spec),
        run_checked(inputs, out, simd, scalar, spec),
        auto
    )
}

/// [`run_columns`] with the AVX2 entry point, as [`kernel`].
///
/// # Panics
/// If the columns differ in length.
#[inline]
pub(crate) fn kernel_columns<T, O, const K: usize, const M: usize>(
    inputs: [[&[T]; 3]; K],
    out: [&mut [T]; M],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> <O as Columns<T>>::Simd,
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> <O as AutoLanes<T>>::Auto,
    scalar: impl Fn(&[Vector3<T>; K]) -> O,
) where
    T: Lanes,
    O: Columns<T> + AutoLanes<T>,
{
    dispatch!(
        |avx2| avx2::run_columns::<T, O, K, M>(avx2, inputs, out, auto, scalar),
        run_columns::<T, O, K, M>(inputs, out, simd, scalar),
        auto
    );
}

/// [`run_columns_checked`] with the AVX2 entry point, as [`kernel`].
///
/// # Panics
/// If the columns differ in length.
#[inline]
pub(crate) fn kernel_columns_checked<T, const K: usize>(
    inputs: [[&[T]; 3]; K],
    out: [&mut [T]; 3],
    simd: impl Fn(&[Vector3<T::Simd>; K]) -> (Vector3<T::Simd>, T::Simd),
    auto: impl Fn(&[Vector3<T::Auto>; K]) -> (Vector3<T::Auto>, T::Auto),
    scalar: impl Fn(&[Vector3<T>; K]) -> Result<Vector3<T>, Singularity>,
    spec: Spec,
) -> Result<(), Singularity>
where
    T: Lanes,
{
    dispatch!(
        |avx2| avx2::run_columns_checked(avx2, inputs, out, auto, scalar, spec),
        run_columns_checked(inputs, out, simd, scalar, spec),
        auto
    )
}

/// The portable paths, which on x86 the shuffles of `batch/x86.rs` replace,
/// checked against them (and so run by this machine's tests too).
#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    fn numbered<T: Lanes, const R: usize, const C: usize>() -> Vec<SMatrix<T, R, C>> {
        (0..<T as Lanes>::LANES)
            .map(|e| SMatrix::from_fn(|i, j| nalgebra::convert((100 * e + 10 * i + j) as f64)))
            .collect()
    }

    fn portable_paths_agree<T: Lanes + PartialEq, const R: usize, const C: usize>() {
        let xs = numbered::<T, R, C>();
        let lanes = entrywise(&xs);
        assert!(T::gather_matrices(&xs) == lanes, "gather {R}×{C}");
        for (k, row) in lanes.as_slice().iter().enumerate() {
            T::spread(*row, |e, x| {
                assert!(x == xs[e].as_slice()[k], "entry {k} of {e}")
            });
        }
        let mut out = Vec::from_iter(xs.iter().map(|_| SMatrix::<T, R, C>::zeros()));
        T::scatter_matrices(&lanes, &mut out);
        assert!(out == xs, "scatter {R}×{C}");
        let mut seen = Vec::new();
        lane_by_lane::<T>(lanes.as_slice(), |e, first, entries| {
            seen.push((e, first, entries.to_vec()));
        });
        let mut by_lanes = Vec::from_iter(xs.iter().map(|_| SMatrix::<T, R, C>::zeros()));
        for (e, first, entries) in seen {
            by_lanes[e].as_mut_slice()[first..first + entries.len()].copy_from_slice(&entries);
        }
        assert!(by_lanes == xs, "lane by lane {R}×{C}");
    }

    #[test]
    fn portable_gathers_and_scatters_agree_with_the_target_ones() {
        portable_paths_agree::<f32, 3, 1>();
        portable_paths_agree::<f32, 3, 3>();
        portable_paths_agree::<f32, 4, 1>();
        portable_paths_agree::<f32, 2, 2>();
        portable_paths_agree::<f64, 3, 1>();
        portable_paths_agree::<f64, 3, 3>();
        portable_paths_agree::<f64, 4, 1>();
        portable_paths_agree::<f64, 2, 2>();
        rotations_gather_as_matrices::<f32>();
        rotations_gather_as_matrices::<f64>();
    }

    fn rotations_gather_as_matrices<T: Lanes + PartialEq>() {
        let xs = Vec::from_iter(
            numbered::<T, 3, 3>()
                .into_iter()
                .map(Rotation3::from_matrix_unchecked),
        );
        let lanes = entrywise_rotations(&xs);
        assert!(
            *T::gather_rotations(&xs).matrix() == lanes,
            "gather rotations"
        );
        for (k, row) in lanes.as_slice().iter().enumerate() {
            T::spread(*row, |e, x| {
                assert!(x == xs[e].matrix().as_slice()[k], "entry {k} of {e}")
            });
        }
    }
}
