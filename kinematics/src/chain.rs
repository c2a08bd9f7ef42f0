//! What the types that [`chain!`](crate::chain!) generates return besides
//! nalgebra's own: the tool's motion as a [`Twist`], and the joint kinds.

use nalgebra::{SimdRealField, Vector3};

pub use kinematics_spec::chain::Joint;

/// The motion of a frame in base components, rows `(v, ω)` as in the
/// Jacobians: `linear` is the velocity (or acceleration) of the frame's
/// origin, `angular` its angular velocity (or angular acceleration). The
/// accelerations are the classical ones, the time derivatives of the two
/// velocities (not Featherstone's spatial acceleration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist<T: SimdRealField + Copy> {
    /// Of the origin.
    pub linear: Vector3<T>,
    /// Of the frame.
    pub angular: Vector3<T>,
}

impl<T: SimdRealField + Copy> Twist<T> {
    /// The six components `(v, ω)` as one vector, the order of a Jacobian's rows.
    pub fn to_vector(&self) -> nalgebra::SVector<T, 6> {
        nalgebra::SVector::<T, 6>::from_fn(|i, _| {
            if i < 3 {
                self.linear[i]
            } else {
                self.angular[i - 3]
            }
        })
    }
}
