//! The methods of the run-time [`Sequence`], dispatched to the generated
//! types: each method matches on the variant and calls the generated type,
//! so the numbers are exactly those of the static types. The quantity
//! methods come from the descriptor table (`__runtime!(dispatch)`); the
//! extraction, continuity and transform methods are written here once, each
//! over `on_each!` (one arm per entry of `Spec::ALL`).

use crate::batch::Lanes;
use crate::{NotARotation, Orientation, RotationSequence, Sequence};
use alloc::vec::Vec;
use nalgebra::{Isometry3, Matrix3, RealField, Rotation3, UnitQuaternion, Vector3};

kinematics_macros::__runtime!(on_each);

// Every quantity of the descriptor table, dispatched on the variant with
// its `_batch` and `_columns` forms.
impl Sequence {
    kinematics_macros::__runtime!(dispatch);
}

impl Sequence {
    /// Every formula, as a textbook table.
    pub fn formulas(self) -> &'static str {
        on_each!(self, S => S::FORMULAS)
    }

    /// The angles of a base-to-body rotation `[R]`, any [`Orientation`]; θ3 = 0
    /// at gimbal lock.
    pub fn angles_from_base_to_body<R: Orientation + ?Sized>(self, r: &R) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_base_to_body(r))
    }

    /// The angles of a body-to-base rotation, any [`Orientation`].
    pub fn angles_from_body_to_base<R: Orientation + ?Sized>(
        self,
        rotation: &R,
    ) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_body_to_base(rotation))
    }

    /// The angles of `[R]`, or [`NotARotation`].
    ///
    /// # Errors
    /// [`NotARotation`], saying which check failed.
    pub fn try_angles_from_base_to_body<R: Orientation + ?Sized>(
        self,
        r: &R,
    ) -> Result<Vector3<R::Scalar>, NotARotation> {
        on_each!(self, S => S.try_angles_from_base_to_body(r))
    }

    /// The angles of a body-to-base rotation, or [`NotARotation`].
    ///
    /// # Errors
    /// [`NotARotation`], saying which check failed.
    pub fn try_angles_from_body_to_base<R: Orientation + ?Sized>(
        self,
        rotation: &R,
    ) -> Result<Vector3<R::Scalar>, NotARotation> {
        on_each!(self, S => S.try_angles_from_body_to_base(rotation))
    }

    /// The angles of a body-to-base quaternion (any [`Orientation`]).
    pub fn angles_from_quaternion<R: Orientation + ?Sized>(self, q: &R) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_quaternion(q))
    }

    /// The angles of `[R]` nearest `previous`; see
    /// [`RotationSequence::angles_from_base_to_body_near`](crate::RotationSequence::angles_from_base_to_body_near).
    pub fn angles_from_base_to_body_near<R: Orientation + ?Sized>(
        self,
        r: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_base_to_body_near(r, previous))
    }

    /// The angles of a body-to-base rotation nearest `previous`.
    pub fn angles_from_body_to_base_near<R: Orientation + ?Sized>(
        self,
        rotation: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_body_to_base_near(rotation, previous))
    }

    /// The angles of a body-to-base unit quaternion nearest `previous`.
    pub fn angles_from_quaternion_near<R: Orientation + ?Sized>(
        self,
        q: &R,
        previous: &Vector3<R::Scalar>,
    ) -> Vector3<R::Scalar> {
        on_each!(self, S => S.angles_from_quaternion_near(q, previous))
    }

    /// The angles of a series of base-to-body matrices, each nearest the one before.
    pub fn angles_from_base_to_body_series<R: Orientation>(
        self,
        rs: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>> {
        on_each!(self, S => S.angles_from_base_to_body_series(rs, start))
    }

    /// The angles of a series of body-to-base rotations, each nearest the one before.
    pub fn angles_from_body_to_base_series<R: Orientation>(
        self,
        rotations: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>> {
        on_each!(self, S => S.angles_from_body_to_base_series(rotations, start))
    }

    /// The angles of a series of body-to-base quaternions, each nearest the one before.
    pub fn angles_from_quaternion_series<R: Orientation>(
        self,
        qs: &[R],
        start: Option<&Vector3<R::Scalar>>,
    ) -> Vec<Vector3<R::Scalar>> {
        on_each!(self, S => S.angles_from_quaternion_series(qs, start))
    }

    /// The angles of every base-to-body matrix, in SIMD lanes.
    ///
    /// # Panics
    /// If `rs` and `out` differ in length.
    pub fn angles_from_base_to_body_batch<T: Lanes>(
        self,
        rs: &[Matrix3<T>],
        out: &mut [Vector3<T>],
    ) {
        on_each!(self, S => S.angles_from_base_to_body_batch(rs, out))
    }

    /// The angles of every body-to-base rotation, in SIMD lanes.
    ///
    /// # Panics
    /// If `rotations` and `out` differ in length.
    pub fn angles_from_body_to_base_batch<T: Lanes>(
        self,
        rotations: &[Rotation3<T>],
        out: &mut [Vector3<T>],
    ) {
        on_each!(self, S => S.angles_from_body_to_base_batch(rotations, out))
    }

    /// The angles of every body-to-base unit quaternion, in SIMD lanes.
    ///
    /// # Panics
    /// If `qs` and `out` differ in length.
    pub fn angles_from_quaternion_batch<T: Lanes>(
        self,
        qs: &[UnitQuaternion<T>],
        out: &mut [Vector3<T>],
    ) {
        on_each!(self, S => S.angles_from_quaternion_batch(qs, out))
    }

    /// Whether the rate maps are singular at these angles.
    pub fn is_singular<T: RealField + Copy>(self, angles: &Vector3<T>) -> bool {
        on_each!(self, S => S.is_singular(angles))
    }

    /// The body-to-base rigid transform with the body origin at `origin`.
    pub fn transform<T: RealField + Copy>(
        self,
        angles: &Vector3<T>,
        origin: &Vector3<T>,
    ) -> Isometry3<T> {
        on_each!(self, S => S.transform(angles, origin))
    }

    /// The angles of sequence `to` that give the same orientation as
    /// `angles` of sequence `from`: the usual way to leave a sequence near its
    /// singularity for one that is regular there (reference 002 describes the
    /// practice). It goes through the closed-form quaternion and reads the
    /// angles straight from it, so the ranges and the gimbal-lock convention
    /// are those of `angles_from_quaternion`.
    ///
    /// ```
    /// use kinematics::{Sequence, nalgebra::Vector3};
    /// // Pitched up 89.9°: near the body 3-2-1 singularity, regular in body 3-1-3.
    /// let a = Vector3::new(0.3, 89.9f64.to_radians(), -0.2);
    /// let b = Sequence::convert(Sequence::Body321, &a, Sequence::Body313);
    /// assert!(!Sequence::Body313.is_singular(&b));
    /// let (ra, rb) = (Sequence::Body321.body_to_base(&a), Sequence::Body313.body_to_base(&b));
    /// assert!((ra.matrix() - rb.matrix()).norm() < 1e-14);
    /// ```
    pub fn convert<T: RealField + Copy>(
        from: Sequence,
        angles: &Vector3<T>,
        to: Sequence,
    ) -> Vector3<T> {
        to.angles_from_quaternion(&from.quaternion(angles))
    }
}
