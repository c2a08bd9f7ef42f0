//! The one input type of extraction: a rotation in any of nalgebra's four
//! forms, so that a plain `Matrix3` read from a file, a `Rotation3` from
//! nalgebra, and a quaternion from a sensor feed every `angles_from_*`
//! method without wrapping.
//!
//! What an input *means* is the method's name: `angles_from_base_to_body`
//! reads it as the base-to-body map `[R]` (reference 001's passive matrix),
//! `angles_from_body_to_base` as the body-to-base map `[R]ᵀ` (the robotics
//! texts' ᴬ_B R). The form only decides how the angles are read: a matrix
//! through the generated `atan2` formulas, a quaternion from its components
//! (Bernardes & Viollet 2022), never through a matrix.

use nalgebra::storage::Storage;
use nalgebra::{Matrix, Matrix3, Quaternion, RealField, Rotation3, U3, UnitQuaternion};

/// A rotation as the extraction methods take it: [`Matrix3`] (or any 3×3
/// matrix, such as a view of the rotation block of a 4×4 homogeneous
/// transform), [`Rotation3`], [`UnitQuaternion`] or [`Quaternion`].
///
/// The extraction formulas of a quaternion are homogeneous (they read ratios
/// of its components through `atan2`), so a `Quaternion` gives the angles of
/// its normalisation without normalising first, for any norm where the
/// products of two components stay finite and normal: about 1e-150 to 1e150
/// in `f64`, 1e-18 to 1e18 in `f32`. Outside that range, and for the zero
/// quaternion or NaN components, the plain extraction returns meaningless
/// (finite) angles; the `try_` forms refuse the zero and non-finite ones.
///
/// ```
/// use kinematics::{RotationSequence, sequences::Body321};
/// use kinematics::nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
///
/// let angles = Vector3::new(0.3, -0.2, 0.1);
/// let q: UnitQuaternion<f64> = Body321.quaternion(&angles); // body to base
/// let rotation: Rotation3<f64> = Body321.body_to_base(&angles);
/// let matrix: Matrix3<f64> = *rotation.matrix();
/// let scaled: Quaternion<f64> = q.into_inner() * 2.0;
/// let pose = Body321.transform(&angles, &Vector3::new(1.0, 2.0, 3.0)).to_homogeneous();
/// let block = pose.fixed_view::<3, 3>(0, 0); // a view into the 4×4 matrix
/// for back in [
///     Body321.angles_from_body_to_base(&block),
///     Body321.angles_from_body_to_base(&q),
///     Body321.angles_from_body_to_base(&rotation),
///     Body321.angles_from_body_to_base(&matrix),
///     Body321.angles_from_body_to_base(&scaled),
///     Body321.angles_from_base_to_body(&matrix.transpose()),
///     Body321.angles_from_base_to_body(&q.inverse()),
/// ] {
///     assert!((back - angles).norm() < 1e-15);
/// }
/// ```
pub trait Orientation {
    /// The scalar of the entries.
    type Scalar: RealField + Copy;

    /// The rotation as a matrix, in the direction it is given (a quaternion
    /// is normalised first).
    fn rotation_matrix(&self) -> Matrix3<Self::Scalar>;

    /// The quaternion, when the rotation is stored as one: extraction then
    /// reads its components instead of [`rotation_matrix`](Self::rotation_matrix).
    fn rotation_quaternion(&self) -> Option<Quaternion<Self::Scalar>> {
        None
    }
}

impl<T: RealField + Copy, S: Storage<T, U3, U3>> Orientation for Matrix<T, U3, U3, S> {
    type Scalar = T;

    fn rotation_matrix(&self) -> Matrix3<T> {
        self.clone_owned()
    }
}

impl<T: RealField + Copy> Orientation for Rotation3<T> {
    type Scalar = T;

    fn rotation_matrix(&self) -> Matrix3<T> {
        *self.matrix()
    }
}

impl<T: RealField + Copy> Orientation for UnitQuaternion<T> {
    type Scalar = T;

    /// nalgebra's matrix of the quaternion as stored: a `UnitQuaternion`
    /// that is not of unit norm (built unchecked) gives a matrix that is not
    /// orthogonal, which the `try_` extraction reports.
    fn rotation_matrix(&self) -> Matrix3<T> {
        *self.to_rotation_matrix().matrix()
    }

    fn rotation_quaternion(&self) -> Option<Quaternion<T>> {
        Some(*self.quaternion())
    }
}

impl<T: RealField + Copy> Orientation for Quaternion<T> {
    type Scalar = T;

    /// The matrix of the normalised quaternion; every entry is NaN for the
    /// zero quaternion, which the `try_` extraction reports.
    fn rotation_matrix(&self) -> Matrix3<T> {
        *UnitQuaternion::new_normalize(*self)
            .to_rotation_matrix()
            .matrix()
    }

    fn rotation_quaternion(&self) -> Option<Quaternion<T>> {
        Some(*self)
    }
}

/// The angles of `rotation` read as body-to-base by sequence `spec`, through
/// the quaternion formulas or the matrix ones (`from_base_to_body`).
#[doc(hidden)]
pub fn angles_body_to_base<R: Orientation + ?Sized>(
    spec: kinematics_spec::Spec,
    rotation: &R,
    from_base_to_body: impl FnOnce(&Matrix3<R::Scalar>) -> nalgebra::Vector3<R::Scalar>,
) -> nalgebra::Vector3<R::Scalar> {
    match rotation.rotation_quaternion() {
        Some(q) => crate::euler::angles_from_quaternion(spec, &UnitQuaternion::new_unchecked(q)),
        None => from_base_to_body(&rotation.rotation_matrix().transpose()),
    }
}

/// The angles of `rotation` read as base-to-body by sequence `spec`.
#[doc(hidden)]
pub fn angles_base_to_body<R: Orientation + ?Sized>(
    spec: kinematics_spec::Spec,
    rotation: &R,
    from_base_to_body: impl FnOnce(&Matrix3<R::Scalar>) -> nalgebra::Vector3<R::Scalar>,
) -> nalgebra::Vector3<R::Scalar> {
    match rotation.rotation_quaternion() {
        Some(q) => crate::euler::angles_from_quaternion(
            spec,
            &UnitQuaternion::new_unchecked(q.conjugate()),
        ),
        None => from_base_to_body(&rotation.rotation_matrix()),
    }
}
