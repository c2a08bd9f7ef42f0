//! The trait every generated sequence type implements, for code generic over
//! the sequence.

use crate::batch::Lanes;
use crate::{Frame, NotARotation, Orientation, SingularFactor, Singularity};
use alloc::vec::Vec;
use nalgebra::{Isometry3, Matrix3, RealField, Rotation3, UnitQuaternion, Vector3};

/// The batched extractions' rows with a NaN or infinite entry, again by the
/// scalar method: the lanes choose their branches by masks, in which NaN
/// compares unlike the scalar code's `if`s, so such rows would otherwise
/// give finite angles where the single call gives NaN.
fn non_finite_rows<'a, I: 'a, T: RealField + Copy, E: Iterator<Item = &'a T>>(
    inputs: &'a [I],
    out: &mut [Vector3<T>],
    entries: impl Fn(&'a I) -> E,
    scalar: impl Fn(&I) -> Vector3<T>,
) {
    for (x, o) in inputs.iter().zip(out) {
        if !entries(x).all(|e| e.is_finite()) {
            *o = scalar(x);
        }
    }
}

/// A `*_batch` method: the kernel over plain slices, in SIMD lanes.
macro_rules! batch {
    ($(#[$doc:meta])* $name:ident => $kernel:ident($($arg:ident),+) -> $out:ty) => {
        $(#[$doc])*
        ///
        /// # Panics
        /// If an input slice and `out` differ in length.
        fn $name<T: Lanes>(&self, $($arg: &[Vector3<T>],)+ out: &mut [$out]) {
            crate::batch::kernel(
                [$($arg),+],
                out,
                |[$($arg),+]| self.$kernel($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
            )
        }
    };
}

/// A `*_batch` method of a rate map: the lanes form over plain slices,
/// stopping at the first singular element.
macro_rules! checked_batch {
    ($(#[$doc:meta])* $name:ident => $lanes:ident, $kernel:ident($($arg:ident),+)) => {
        $(#[$doc])*
        ///
        /// # Errors
        /// [`Singularity`] for the first element (in order) where the rate map is
        /// singular, exactly as the scalar method decides; `out` then holds the
        /// results of the chunks before it.
        ///
        /// # Panics
        /// If an input slice and `out` differ in length.
        fn $name<T: Lanes>(
            &self,
            $($arg: &[Vector3<T>],)+
            out: &mut [Vector3<T>],
        ) -> Result<(), Singularity> {
            crate::batch::kernel_checked(
                [$($arg),+],
                out,
                |[$($arg),+]| self.$lanes($($arg),+),
                |[$($arg),+]| self.$lanes($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
                Into::<crate::Sequence>::into(*self).spec(),
            )
        }
    };
}

/// A `*_columns` method: the kernel over columns (one slice per component),
/// in SIMD lanes.
macro_rules! columns {
    ($(#[$doc:meta])* $name:ident => $kernel:ident($($arg:ident),+) -> $out:ty, $n:literal) => {
        $(#[$doc])*
        ///
        /// Each input vector is three columns, `[&x1, &x2, &x3]`; each of the
        #[doc = concat!(stringify!($n), " output entries has its own column (see")]
        /// [`crate::batch`] for the order).
        ///
        /// # Panics
        /// If the columns, in and out, differ in length.
        fn $name<T: Lanes>(&self, $($arg: [&[T]; 3],)+ out: [&mut [T]; $n]) {
            crate::batch::kernel_columns::<T, $out, _, $n>(
                [$($arg),+],
                out,
                |[$($arg),+]| self.$kernel($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
            )
        }
    };
}

/// A `*_columns` method of a rate map, stopping at the first singular
/// element.
macro_rules! checked_columns {
    ($(#[$doc:meta])* $name:ident => $lanes:ident, $kernel:ident($($arg:ident),+)) => {
        $(#[$doc])*
        ///
        /// Each input vector is three columns, `[&x1, &x2, &x3]`, and so is the
        /// output.
        ///
        /// # Errors
        /// [`Singularity`] for the first chunk of lanes (or remainder element)
        /// holding a singular element; `out` then holds the chunks before it.
        ///
        /// # Panics
        /// If the columns, in and out, differ in length.
        fn $name<T: Lanes>(
            &self,
            $($arg: [&[T]; 3],)+
            out: [&mut [T]; 3],
        ) -> Result<(), Singularity> {
            crate::batch::kernel_columns_checked(
                [$($arg),+],
                out,
                |[$($arg),+]| self.$lanes($($arg),+),
                |[$($arg),+]| self.$lanes($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
                Into::<crate::Sequence>::into(*self).spec(),
            )
        }
    };
}

/// A rotation sequence with closed-form kinematics. Implemented by the types
/// `kinematics::seq!` generates; see [`crate::sequences`] for the conventions.
///
/// The closed forms that are straight arithmetic are generic over
/// `SimdRealField`, so they run on `f32`, `f64` and equally on nalgebra's
/// SIMD lanes (`simba::simd::WideF32x8`, `WideF64x4`, re-exported in
/// [`crate::batch`]): a `Vector3<WideF32x8>` of angles is eight orientations at
/// once. The rate maps, which branch on the singularity, and extraction
/// need `RealField`.
///
/// Angles are `(θ1, θ2, θ3)` in order of application, rates `θ̇`, accelerations
/// `θ̈`; ω is the angular velocity of the body relative to the base.
///
/// Every implementor converts into the run-time [`Sequence`](crate::Sequence)
/// of its axes and frame (`seq!` writes the `From` impl).
pub trait RotationSequence: Copy + Into<crate::Sequence> {
    /// The sequence in words, e.g. `"body 3-2-1"`.
    const NAME: &'static str;
    /// The axes, 1-based, in order of application.
    const AXES: [u8; 3];
    /// Body-fixed or space-fixed.
    const FRAME: Frame;
    /// Where the rate maps are singular: `"cos θ2 = 0"` or `"sin θ2 = 0"`,
    /// the condition of [`SINGULAR_FACTOR`](Self::SINGULAR_FACTOR).
    const SINGULARITY: &'static str;
    /// The factor the rate maps divide by: [`SingularFactor::SinTheta2`] for
    /// symmetric sequences (3-1-3), [`SingularFactor::CosTheta2`] for the
    /// others (3-2-1).
    const SINGULAR_FACTOR: SingularFactor;
    /// Every formula, as a textbook table.
    const FORMULAS: &'static str;

    // Every quantity of the descriptor table (`kinematics_spec::Quantity`),
    // with its lanes form where it can fail and its `_batch` and `_columns`
    // forms (the macros above).
    kinematics_macros::__runtime!(declarations);

    /// The angles of a base-to-body rotation `[R]` (reference 001, 2.66 and 2.74,
    /// generated for each sequence), given as any [`Orientation`] (a matrix is
    /// read by `atan2` only, a quaternion from its components): θ2 in [−π/2, π/2]
    /// (asymmetric sequences) or [0, π] (symmetric), θ1 and θ3 in (−π, π];
    /// θ3 = 0 at gimbal lock (see [`crate::gimbal_lock_threshold`]).
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};
    /// let a = Vector3::new(0.7, std::f64::consts::FRAC_PI_2, 0.2); // gimbal lock
    /// let back = Body321.angles_from_base_to_body(&Body321.base_to_body(&a));
    /// assert_eq!(back[2], 0.0);
    /// assert!((back[0] - 0.5).abs() < 1e-15); // θ1 − θ3 carries the rotation
    /// ```
    fn angles_from_base_to_body<R>(&self, r: &R) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized;
    /// The angles of a body-to-base rotation `[R]ᵀ` (the robotics texts' ᴬ_B R),
    /// given as any [`Orientation`], with the ranges and gimbal-lock convention of `angles_from_base_to_body`.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body323, nalgebra::{Rotation3, Vector3}};
    /// // Craig's Z-Y-Z Euler angles of a rotation built some other way.
    /// let r = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.4)
    ///     * Rotation3::from_axis_angle(&Vector3::y_axis(), 0.5)
    ///     * Rotation3::from_axis_angle(&Vector3::z_axis(), -0.6);
    /// assert!((Body323.angles_from_body_to_base(&r) - Vector3::new(0.4, 0.5, -0.6)).norm() < 1e-15);
    /// ```
    fn angles_from_body_to_base<R>(&self, rotation: &R) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized;
    /// The angles of `[R]`, or [`NotARotation`] if it is not a rotation within
    /// [`crate::rotation_tolerance`] (or is a reflection, or not finite). A
    /// quaternion is checked through its matrix: a `UnitQuaternion` not of unit
    /// norm fails, a `Quaternion` (normalised) fails only when zero or not finite.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::{Matrix3, Vector3}};
    /// assert!(Body321.try_angles_from_base_to_body(&Matrix3::<f64>::identity()).is_ok());
    /// assert!(Body321.try_angles_from_base_to_body(&(Matrix3::<f64>::identity() * 1.1)).is_err());
    /// ```
    ///
    /// # Errors
    /// [`NotARotation`], saying which check failed.
    fn try_angles_from_base_to_body<R>(&self, r: &R) -> Result<Vector3<R::Scalar>, NotARotation>
    where
        R: Orientation + ?Sized;
    /// The angles of a body-to-base rotation, or [`NotARotation`], as
    /// [`try_angles_from_base_to_body`](Self::try_angles_from_base_to_body).
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::{Quaternion, UnitQuaternion}};
    /// let unit = UnitQuaternion::new_unchecked(Quaternion::new(1.0, 0.0, 0.0, 0.0));
    /// assert!(Body321.try_angles_from_body_to_base(&unit).is_ok());
    /// let twice = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
    /// assert!(Body321.try_angles_from_body_to_base(&twice).is_err());
    /// ```
    ///
    /// # Errors
    /// [`NotARotation`], saying which check failed.
    fn try_angles_from_body_to_base<R>(
        &self,
        rotation: &R,
    ) -> Result<Vector3<R::Scalar>, NotARotation>
    where
        R: Orientation + ?Sized;
    /// The angles of a body-to-base quaternion, read from its components
    /// without forming the matrix (Bernardes & Viollet 2022), with the ranges
    /// and gimbal-lock convention of `angles_from_base_to_body`. It takes any
    /// [`Orientation`] and is `angles_from_body_to_base` (a quaternion is
    /// body-to-base in this crate); a `Quaternion` of any non-zero norm gives
    /// the angles of its normalisation.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body313, nalgebra::Vector3};
    /// let a = Vector3::new(0.3, 2.0, -1.1);
    /// assert!((Body313.angles_from_quaternion(&Body313.quaternion(&a)) - a).norm() < 1e-14);
    /// ```
    fn angles_from_quaternion<R>(&self, q: &R) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized;
    /// [`angles_from_base_to_body`](Self::angles_from_base_to_body) on SIMD
    /// lanes: eight (`f32`) or four (`f64`) matrices at once, branch-free.
    fn angles_from_base_to_body_lanes<T: Lanes>(&self, r: &Matrix3<T::Simd>) -> Vector3<T::Simd>;
    /// [`angles_from_base_to_body`](Self::angles_from_base_to_body) of every
    /// matrix, in SIMD lanes (`atan2` and the square root on lanes); within a
    /// few ULPs of the scalar method, with the same ranges.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::{Matrix3, Vector3}};
    /// let angles: Vec<Vector3<f64>> = (0..10).map(|i| Vector3::new(0.3 * i as f64 - 1.0, 0.2, -0.3)).collect();
    /// let rs: Vec<Matrix3<f64>> = angles.iter().map(|a| Body321.base_to_body(a)).collect();
    /// let mut out = vec![Vector3::zeros(); rs.len()];
    /// Body321.angles_from_base_to_body_batch(&rs, &mut out);
    /// assert!(out.iter().zip(&angles).all(|(o, a)| (o - a).norm() < 1e-14));
    /// ```
    ///
    /// # Panics
    /// If `rs` and `out` differ in length.
    fn angles_from_base_to_body_batch<T: Lanes>(&self, rs: &[Matrix3<T>], out: &mut [Vector3<T>]) {
        crate::batch::run(
            [rs],
            out,
            |[r]| self.angles_from_base_to_body_lanes::<T>(r),
            |[r]| self.angles_from_base_to_body(r),
            false,
        );
        non_finite_rows(rs, out, |r| r.iter(), |r| self.angles_from_base_to_body(r));
    }
    /// [`angles_from_body_to_base`](Self::angles_from_body_to_base) of every
    /// rotation, in SIMD lanes, as
    /// [`angles_from_base_to_body_batch`](Self::angles_from_base_to_body_batch).
    ///
    /// # Panics
    /// If `rotations` and `out` differ in length.
    fn angles_from_body_to_base_batch<T: Lanes>(
        &self,
        rotations: &[Rotation3<T>],
        out: &mut [Vector3<T>],
    ) {
        crate::batch::run(
            [rotations],
            out,
            |[r]| self.angles_from_base_to_body_lanes::<T>(&r.matrix().transpose()),
            |[r]| self.angles_from_body_to_base(r),
            false,
        );
        non_finite_rows(
            rotations,
            out,
            |r| r.matrix().iter(),
            |r| self.angles_from_body_to_base(r),
        );
    }
    /// [`angles_from_quaternion`](Self::angles_from_quaternion) of every
    /// body-to-base unit quaternion, in SIMD lanes (`atan2` and the square
    /// root on lanes, the branches chosen lane by lane); within a few ULPs
    /// of the scalar method, with the same ranges.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Space313, nalgebra::Vector3};
    /// let angles: Vec<Vector3<f64>> = (0..10).map(|i| Vector3::new(0.3 * i as f64 - 1.0, 0.7, -0.3)).collect();
    /// let qs: Vec<_> = angles.iter().map(|a| Space313.quaternion(a)).collect();
    /// let mut out = vec![Vector3::zeros(); qs.len()];
    /// Space313.angles_from_quaternion_batch(&qs, &mut out);
    /// assert!(out.iter().zip(&angles).all(|(o, a)| (o - a).norm() < 1e-14));
    /// ```
    ///
    /// # Panics
    /// If `qs` and `out` differ in length.
    fn angles_from_quaternion_batch<T: Lanes>(
        &self,
        qs: &[UnitQuaternion<T>],
        out: &mut [Vector3<T>],
    ) {
        let spec = Into::<crate::Sequence>::into(*self).spec();
        crate::batch::run(
            [qs],
            out,
            |[q]| crate::euler::lanes_angles_from_quaternion::<T>(spec, q),
            |[q]| self.angles_from_quaternion(q),
            false,
        );
        non_finite_rows(
            qs,
            out,
            |q| q.coords.iter(),
            |q| self.angles_from_quaternion(q),
        );
    }
    /// `angles_from_base_to_body`, continued from `previous`: of all the
    /// triples that give `[R]` (both θ2 branches, every 2π shift of each
    /// angle, and at or near gimbal lock every split of the determined
    /// θ1 ± θ3), the one nearest `previous` in the Euclidean norm, not wrapped
    /// into any range. See [`crate::continuous`] for how near lock the split is
    /// taken from `previous`.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};
    /// use std::f64::consts::PI;
    /// // Yaw past +π: the plain extraction wraps to −π + 0.1, this continues.
    /// let r = Body321.base_to_body(&Vector3::new(PI + 0.1, 0.2, 0.3));
    /// let near = Body321.angles_from_base_to_body_near(&r, &Vector3::new(PI, 0.2, 0.3));
    /// assert!((near - Vector3::new(PI + 0.1, 0.2, 0.3)).norm() < 1e-14);
    /// ```
    fn angles_from_base_to_body_near<R>(
        &self,
        r: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized,
    {
        let primary = self.angles_from_base_to_body(r);
        crate::continuous::nearest((*self).into(), &primary, previous)
    }
    /// `angles_from_body_to_base`, continued from `previous` as
    /// [`angles_from_base_to_body_near`](Self::angles_from_base_to_body_near)
    /// continues.
    fn angles_from_body_to_base_near<R>(
        &self,
        rotation: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized,
    {
        let primary = self.angles_from_body_to_base(rotation);
        crate::continuous::nearest((*self).into(), &primary, previous)
    }
    /// `angles_from_quaternion`, continued from `previous` as
    /// [`angles_from_base_to_body_near`](Self::angles_from_base_to_body_near)
    /// continues.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body121, nalgebra::Vector3};
    /// // A wrist passing through θ2 = 0: the plain extraction flips to the
    /// // other branch (θ2 ≥ 0 always), the continued one goes on to θ2 < 0.
    /// let q = Body121.quaternion(&Vector3::new(0.3, -0.01, 0.2));
    /// let near = Body121.angles_from_quaternion_near(&q, &Vector3::new(0.3, 0.0, 0.2));
    /// assert!((near - Vector3::new(0.3, -0.01, 0.2)).norm() < 1e-12);
    /// assert!(Body121.angles_from_quaternion(&q)[1] > 0.0);
    /// ```
    fn angles_from_quaternion_near<R>(
        &self,
        q: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar>
    where
        R: Orientation + ?Sized,
    {
        let primary = self.angles_from_quaternion(q);
        crate::continuous::nearest((*self).into(), &primary, previous)
    }
    /// The angles of a series of base-to-body matrices, each continued from
    /// the one before by
    /// [`angles_from_base_to_body_near`](Self::angles_from_base_to_body_near):
    /// the first from `start`, or without one the first's plain extraction.
    fn angles_from_base_to_body_series<R>(
        &self,
        rs: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>>
    where
        R: Orientation,
    {
        crate::continuous::series((*self).into(), rs, start, |r| {
            self.angles_from_base_to_body(r)
        })
    }
    /// The angles of a series of body-to-base rotations, each continued from
    /// the one before, as
    /// [`angles_from_base_to_body_series`](Self::angles_from_base_to_body_series).
    fn angles_from_body_to_base_series<R>(
        &self,
        rotations: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>>
    where
        R: Orientation,
    {
        crate::continuous::series((*self).into(), rotations, start, |r| {
            self.angles_from_body_to_base(r)
        })
    }
    /// The angles of a series of body-to-base quaternions, each continued
    /// from the one before, as
    /// [`angles_from_base_to_body_series`](Self::angles_from_base_to_body_series).
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};
    /// // Yaw turning steadily through three full turns comes back unwrapped.
    /// let qs: Vec<_> = (0..=300)
    ///     .map(|k| Body321.quaternion(&Vector3::new(0.02 * std::f64::consts::PI * k as f64, 0.1, 0.0)))
    ///     .collect();
    /// let angles = Body321.angles_from_quaternion_series(&qs, None);
    /// assert!((angles[300][0] - 6.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    fn angles_from_quaternion_series<R>(
        &self,
        qs: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>>
    where
        R: Orientation,
    {
        crate::continuous::series((*self).into(), qs, start, |q| {
            self.angles_from_quaternion(q)
        })
    }
    /// Whether the rate maps are singular at these angles: |cos θ2| (or
    /// |sin θ2|) below [`crate::singularity_threshold`], the test the rate maps
    /// apply.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};
    /// assert!(Body321.is_singular(&Vector3::new(0.0, std::f64::consts::FRAC_PI_2, 0.0)));
    /// assert!(!Body321.is_singular(&Vector3::new(0.0, 1.57, 0.0)));
    /// ```
    fn is_singular<T>(&self, angles: &Vector3<T>) -> bool
    where
        T: RealField + Copy;
    /// The body-to-base rigid transform (reference 001, 2.18–2.19): rotation
    /// `body_to_base`, translation `origin` (the body origin in base
    /// components). Points map with the translation, free vectors without.
    ///
    /// ```
    /// use kinematics::{RotationSequence, sequences::Body321, nalgebra::{Point3, Vector3}};
    /// let iso = Body321.transform(&Vector3::new(30f64.to_radians(), 0.0, 0.0), &Vector3::new(1.0, 3.0, 4.0));
    /// assert!((iso * Point3::new(1.0, 2.0, 3.0) - Point3::new(0.866, 5.232, 7.0)).norm() < 1e-3);
    /// assert!((iso * Vector3::z() - Vector3::z()).norm() < 1e-15);
    /// ```
    fn transform<T>(&self, angles: &Vector3<T>, origin: &Vector3<T>) -> Isometry3<T>
    where
        T: RealField + Copy;
}
