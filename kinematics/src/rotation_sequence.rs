//! The trait every generated sequence type implements, for code generic over
//! the sequence.

use crate::{Frame, Singularity};
use nalgebra::{Matrix3, RealField, Rotation3, Vector3};

/// A rotation sequence with closed-form kinematics. Implemented by the types
/// `kinematics::seq!` generates; see [`crate::sequences`] for the conventions.
///
/// Angles are `(θ1, θ2, θ3)` in order of application, rates `θ̇`, accelerations
/// `θ̈`; ω is the angular velocity of the body relative to the base.
pub trait RotationSequence: Copy {
    /// The sequence in words, e.g. `"body 3-2-1"`.
    const NAME: &'static str;
    /// The axes, 1-based, in order of application.
    const AXES: [u8; 3];
    /// Body-fixed or space-fixed.
    const FRAME: Frame;
    /// Where the rate maps are singular: `"cos θ2 = 0"` or `"sin θ2 = 0"`.
    const SINGULARITY: &'static str;
    /// Every formula, as a textbook table.
    const FORMULAS: &'static str;

    /// Kamman's `[R]`: body components = `[R]` · base components.
    fn base_to_body<T>(&self, angles: &Vector3<T>) -> Matrix3<T>
    where
        T: RealField + Copy;
    /// `[R]ᵀ`: base components = `[R]ᵀ` · body components (columns: body axes).
    fn body_to_base<T>(&self, angles: &Vector3<T>) -> Rotation3<T>
    where
        T: RealField + Copy;
    /// `W_body` with ω along body axes = `W_body` θ̇.
    fn omega_map_body<T>(&self, angles: &Vector3<T>) -> Matrix3<T>
    where
        T: RealField + Copy;
    /// `W_base` with ω along base axes = `W_base` θ̇.
    fn omega_map_base<T>(&self, angles: &Vector3<T>) -> Matrix3<T>
    where
        T: RealField + Copy;
    /// ω along body axes.
    fn omega_body<T>(&self, angles: &Vector3<T>, rates: &Vector3<T>) -> Vector3<T>
    where
        T: RealField + Copy;
    /// ω along base axes.
    fn omega_base<T>(&self, angles: &Vector3<T>, rates: &Vector3<T>) -> Vector3<T>
    where
        T: RealField + Copy;
    /// θ̇ from ω along body axes, or [`Singularity`].
    fn rates_from_omega_body<T>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
    ) -> Result<Vector3<T>, Singularity>
    where
        T: RealField + Copy;
    /// θ̇ from ω along base axes, or [`Singularity`].
    fn rates_from_omega_base<T>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
    ) -> Result<Vector3<T>, Singularity>
    where
        T: RealField + Copy;
    /// dω/dt along body axes.
    fn omega_dot_body<T>(
        &self,
        angles: &Vector3<T>,
        rates: &Vector3<T>,
        accels: &Vector3<T>,
    ) -> Vector3<T>
    where
        T: RealField + Copy;
    /// dω/dt along base axes.
    fn omega_dot_base<T>(
        &self,
        angles: &Vector3<T>,
        rates: &Vector3<T>,
        accels: &Vector3<T>,
    ) -> Vector3<T>
    where
        T: RealField + Copy;
}
