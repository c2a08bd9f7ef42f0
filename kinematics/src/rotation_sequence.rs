//! The trait every generated sequence type implements, for code generic over
//! the sequence.

use crate::batch::Lanes;
use crate::{Frame, NotARotation, Singularity};
use nalgebra::{Isometry3, Matrix3, RealField, Rotation3, SimdRealField, UnitQuaternion, Vector3};

/// A `*_batch` method: the kernel over plain slices, in SIMD lanes.
macro_rules! batch {
    ($(#[$doc:meta])* $name:ident => $kernel:ident($($arg:ident),+) -> $out:ty) => {
        $(#[$doc])*
        ///
        /// # Panics
        /// If an input slice and `out` differ in length.
        fn $name<T: Lanes>(&self, $($arg: &[Vector3<T>],)+ out: &mut [$out]) {
            crate::batch::run(
                [$($arg),+],
                out,
                |[$($arg),+]| self.$kernel($($arg),+),
                |[$($arg),+]| self.$kernel($($arg),+),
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
        T: SimdRealField + Copy;
    /// `[R]ᵀ`: base components = `[R]ᵀ` · body components (columns: body axes).
    fn body_to_base<T>(&self, angles: &Vector3<T>) -> Rotation3<T>
    where
        T: SimdRealField + Copy;
    /// `W_body` with ω along body axes = `W_body` θ̇.
    fn omega_map_body<T>(&self, angles: &Vector3<T>) -> Matrix3<T>
    where
        T: SimdRealField + Copy;
    /// `W_base` with ω along base axes = `W_base` θ̇.
    fn omega_map_base<T>(&self, angles: &Vector3<T>) -> Matrix3<T>
    where
        T: SimdRealField + Copy;
    /// ω along body axes.
    fn omega_body<T>(&self, angles: &Vector3<T>, rates: &Vector3<T>) -> Vector3<T>
    where
        T: SimdRealField + Copy;
    /// ω along base axes.
    fn omega_base<T>(&self, angles: &Vector3<T>, rates: &Vector3<T>) -> Vector3<T>
    where
        T: SimdRealField + Copy;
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
        T: SimdRealField + Copy;
    /// dω/dt along base axes.
    fn omega_dot_base<T>(
        &self,
        angles: &Vector3<T>,
        rates: &Vector3<T>,
        accels: &Vector3<T>,
    ) -> Vector3<T>
    where
        T: SimdRealField + Copy;
    /// The Euler parameters of `body_to_base`, in closed form from half angles.
    fn quaternion<T>(&self, angles: &Vector3<T>) -> UnitQuaternion<T>
    where
        T: SimdRealField + Copy;
    /// `d/dt body_to_base = S(ω_base) body_to_base`, in closed form.
    fn body_to_base_dot<T>(&self, angles: &Vector3<T>, rates: &Vector3<T>) -> Matrix3<T>
    where
        T: SimdRealField + Copy;
    /// `[∂R/∂θ1, ∂R/∂θ2, ∂R/∂θ3]` of `body_to_base`, in closed form.
    fn body_to_base_partials<T>(&self, angles: &Vector3<T>) -> [Matrix3<T>; 3]
    where
        T: SimdRealField + Copy;
    /// θ̈ from θ, θ̇ and ω̇ along body axes, or [`Singularity`].
    fn accels_from_omega_dot_body<T>(
        &self,
        angles: &Vector3<T>,
        rates: &Vector3<T>,
        omega_dot: &Vector3<T>,
    ) -> Result<Vector3<T>, Singularity>
    where
        T: RealField + Copy;
    /// θ̈ from θ, θ̇ and ω̇ along base axes, or [`Singularity`].
    fn accels_from_omega_dot_base<T>(
        &self,
        angles: &Vector3<T>,
        rates: &Vector3<T>,
        omega_dot: &Vector3<T>,
    ) -> Result<Vector3<T>, Singularity>
    where
        T: RealField + Copy;
    /// The angles of a base-to-body matrix `[R]`, by `atan2` only; θ3 = 0 at
    /// gimbal lock (see [`crate::gimbal_lock_threshold`]).
    fn angles_from_base_to_body<T>(&self, r: &Matrix3<T>) -> Vector3<T>
    where
        T: RealField + Copy;
    /// The angles of a body-to-base rotation `[R]ᵀ`.
    fn angles_from_body_to_base<T>(&self, rotation: &Rotation3<T>) -> Vector3<T>
    where
        T: RealField + Copy;
    /// The angles of `[R]`, or [`NotARotation`] if it is not a rotation.
    fn try_angles_from_base_to_body<T>(&self, r: &Matrix3<T>) -> Result<Vector3<T>, NotARotation>
    where
        T: RealField + Copy;
    /// The angles of a body-to-base unit quaternion, read from its components.
    fn angles_from_quaternion<T>(&self, q: &UnitQuaternion<T>) -> Vector3<T>
    where
        T: RealField + Copy;
    /// Whether the rate maps are singular at these angles.
    fn is_singular<T>(&self, angles: &Vector3<T>) -> bool
    where
        T: RealField + Copy;
    /// The body-to-base rigid transform with the body origin at `origin`.
    fn transform<T>(&self, angles: &Vector3<T>, origin: &Vector3<T>) -> Isometry3<T>
    where
        T: RealField + Copy;

    batch! {
        /// [`base_to_body`](Self::base_to_body) of every element, in SIMD lanes.
        base_to_body_batch => base_to_body(angles) -> Matrix3<T>
    }
    batch! {
        /// [`body_to_base`](Self::body_to_base) of every element, in SIMD lanes.
        body_to_base_batch => body_to_base(angles) -> Rotation3<T>
    }
    batch! {
        /// [`omega_map_body`](Self::omega_map_body) of every element, in SIMD lanes.
        omega_map_body_batch => omega_map_body(angles) -> Matrix3<T>
    }
    batch! {
        /// [`omega_map_base`](Self::omega_map_base) of every element, in SIMD lanes.
        omega_map_base_batch => omega_map_base(angles) -> Matrix3<T>
    }
    batch! {
        /// [`omega_body`](Self::omega_body) of every element, in SIMD lanes.
        omega_body_batch => omega_body(angles, rates) -> Vector3<T>
    }
    batch! {
        /// [`omega_base`](Self::omega_base) of every element, in SIMD lanes.
        omega_base_batch => omega_base(angles, rates) -> Vector3<T>
    }
    batch! {
        /// [`omega_dot_body`](Self::omega_dot_body) of every element, in SIMD lanes.
        omega_dot_body_batch => omega_dot_body(angles, rates, accels) -> Vector3<T>
    }
    batch! {
        /// [`omega_dot_base`](Self::omega_dot_base) of every element, in SIMD lanes.
        omega_dot_base_batch => omega_dot_base(angles, rates, accels) -> Vector3<T>
    }
    batch! {
        /// [`quaternion`](Self::quaternion) of every element, in SIMD lanes.
        quaternion_batch => quaternion(angles) -> UnitQuaternion<T>
    }
    batch! {
        /// [`body_to_base_dot`](Self::body_to_base_dot) of every element, in SIMD lanes.
        body_to_base_dot_batch => body_to_base_dot(angles, rates) -> Matrix3<T>
    }
    batch! {
        /// [`body_to_base_partials`](Self::body_to_base_partials) of every element, in SIMD lanes.
        body_to_base_partials_batch => body_to_base_partials(angles) -> [Matrix3<T>; 3]
    }
}
