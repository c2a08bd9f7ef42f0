//! Quaternion kinematics (reference 002, 7.57): the rate of the Euler
//! parameters from the angular velocity, and back. Nothing here is singular,
//! which is why attitude is propagated in quaternions when it may pass
//! through gimbal lock.
//!
//! `q` is the body-to-base rotation (as [`RotationSequence::quaternion`]
//! gives it): a vector with body components `v` has base components
//! `q v q*`. ω is the angular velocity of the body relative to the base,
//! given either along base axes (`ω_base`) or along body axes (`ω_body`):
//!
//! - `q̇ = ½ (0, ω_base) ⊗ q`, which is (7.57) written out;
//! - `q̇ = ½ q ⊗ (0, ω_body)`, the same rate, since `ω_base = q ω_body q*`.
//!
//! [`RotationSequence::quaternion`]: crate::RotationSequence::quaternion

use nalgebra::{Quaternion, RealField, UnitQuaternion, Vector3};

fn pure<T: RealField + Copy>(v: &Vector3<T>) -> Quaternion<T> {
    Quaternion::from_parts(T::zero(), *v)
}

fn half<T: RealField + Copy>() -> T {
    nalgebra::convert(0.5)
}

/// `q̇ = ½ q ⊗ (0, ω_body)`, with ω along body axes.
///
/// ```
/// use kinematics::quaternion::rate_from_omega_body;
/// use kinematics::nalgebra::{UnitQuaternion, Vector3};
/// let q = UnitQuaternion::identity();
/// let q_dot = rate_from_omega_body(&q, &Vector3::new(0.0, 0.0, 2.0));
/// assert_eq!(q_dot.k, 1.0);
/// ```
pub fn rate_from_omega_body<T: RealField + Copy>(
    q: &UnitQuaternion<T>,
    omega_body: &Vector3<T>,
) -> Quaternion<T> {
    (q.quaternion() * pure(omega_body)) * half::<T>()
}

/// `q̇ = ½ (0, ω_base) ⊗ q`, with ω along base axes: reference 002's (7.57),
/// `d/dt (q0, q) = ½ (−qᵀ ω, (q0 I − S(q)) ω)`.
///
/// ```
/// use kinematics::quaternion::{rate_from_omega_base, rate_from_omega_body};
/// use kinematics::nalgebra::{UnitQuaternion, Vector3};
/// let q = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5);
/// let w_body = Vector3::new(0.1, 0.2, 0.3);
/// let a = rate_from_omega_base(&q, &(q * w_body));
/// let b = rate_from_omega_body(&q, &w_body);
/// assert!((a - b).norm() < 1e-15);
/// ```
pub fn rate_from_omega_base<T: RealField + Copy>(
    q: &UnitQuaternion<T>,
    omega_base: &Vector3<T>,
) -> Quaternion<T> {
    (pure(omega_base) * q.quaternion()) * half::<T>()
}

/// ω along body axes from `q` and `q̇`: the vector part of `2 q* ⊗ q̇`.
///
/// ```
/// use kinematics::quaternion::{omega_body_from_rate, rate_from_omega_body};
/// use kinematics::nalgebra::{UnitQuaternion, Vector3};
/// let q = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5);
/// let w = Vector3::new(0.1, 0.2, 0.3);
/// let back = omega_body_from_rate(&q, &rate_from_omega_body(&q, &w));
/// assert!((back - w).norm() < 1e-15);
/// ```
pub fn omega_body_from_rate<T: RealField + Copy>(
    q: &UnitQuaternion<T>,
    q_dot: &Quaternion<T>,
) -> Vector3<T> {
    (q.quaternion().conjugate() * q_dot).vector() * (T::one() + T::one())
}

/// ω along base axes from `q` and `q̇`: the vector part of `2 q̇ ⊗ q*`.
pub fn omega_base_from_rate<T: RealField + Copy>(
    q: &UnitQuaternion<T>,
    q_dot: &Quaternion<T>,
) -> Vector3<T> {
    (q_dot * q.quaternion().conjugate()).vector() * (T::one() + T::one())
}
