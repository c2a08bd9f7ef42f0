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

use crate::{RotationSequence, Singularity};
use nalgebra::{Matrix4, RealField, Rotation3, SMatrix, SVector};

/// What every type that [`chain!`](crate::chain!) generates provides, for
/// code generic over chains, and the analytic Jacobian built on it: the
/// tool's orientation as the angles of any rotation sequence, their rates and
/// accelerations from the joints', through that sequence's closed-form rate
/// maps. The generated types also have these as inherent methods, so none of
/// them needs this trait imported.
pub trait SerialChain<const N: usize> {
    /// The tool's pose as a 4×4 homogeneous transform, tool components to
    /// base components.
    fn tool_to_base_matrix<T: SimdRealField + Copy>(&self, q: &SVector<T, N>) -> Matrix4<T>;
    /// The geometric Jacobian in base components, rows (v, ω).
    fn jacobian_base<T: SimdRealField + Copy>(&self, q: &SVector<T, N>) -> SMatrix<T, 6, N>;
    /// The tool's velocity `J q̇` in base components.
    fn tool_velocity<T: SimdRealField + Copy>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> Twist<T>;
    /// The tool's acceleration `J q̈ + J̇ q̇` in base components.
    fn tool_acceleration<T: SimdRealField + Copy>(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        qdd: &SVector<T, N>,
    ) -> Twist<T>;

    /// The tool's orientation as the angles of `seq`: its body-to-base matrix
    /// is the tool's rotation (the sequence's extraction, with its conventions
    /// at the singularity).
    fn tool_angles<S: RotationSequence, T: RealField + Copy>(
        &self,
        seq: &S,
        q: &SVector<T, N>,
    ) -> nalgebra::Vector3<T> {
        let m = self.tool_to_base_matrix(q);
        let r = Rotation3::from_matrix_unchecked(m.fixed_view::<3, 3>(0, 0).into_owned());
        seq.angles_from_body_to_base(&r)
    }

    /// The analytic Jacobian for `seq`, 6×n, rows (v, θ̇): the linear rows of
    /// [`jacobian_base`](Self::jacobian_base), and the angular rows mapped by
    /// the sequence's `rates_from_omega_base`, so that column j gives the
    /// rates of the tool's angles per unit q̇j.
    ///
    /// # Errors
    /// The sequence's [`Singularity`] where its rate maps are singular at the
    /// tool's orientation.
    fn analytic_jacobian<S: RotationSequence, T: RealField + Copy>(
        &self,
        seq: &S,
        q: &SVector<T, N>,
    ) -> Result<SMatrix<T, 6, N>, Singularity> {
        let angles = self.tool_angles(seq, q);
        let mut j = self.jacobian_base(q);
        for c in 0..N {
            let omega = nalgebra::Vector3::new(j[(3, c)], j[(4, c)], j[(5, c)]);
            let rates = seq.rates_from_omega_base(&angles, &omega)?;
            for i in 0..3 {
                j[(3 + i, c)] = rates[i];
            }
        }
        Ok(j)
    }

    /// The rates of the tool's angles in `seq` at joint rates `qd`.
    ///
    /// # Errors
    /// The sequence's [`Singularity`], as for
    /// [`analytic_jacobian`](Self::analytic_jacobian).
    fn tool_angle_rates<S: RotationSequence, T: RealField + Copy>(
        &self,
        seq: &S,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> Result<nalgebra::Vector3<T>, Singularity> {
        let angles = self.tool_angles(seq, q);
        seq.rates_from_omega_base(&angles, &self.tool_velocity(q, qd).angular)
    }

    /// The accelerations of the tool's angles in `seq` at joint rates `qd`
    /// and accelerations `qdd`: the sequence's `accels_from_omega_dot_base`
    /// of the tool's angular acceleration, the derivative of the analytic
    /// Jacobian's angular rows in closed form.
    ///
    /// # Errors
    /// The sequence's [`Singularity`], as for
    /// [`analytic_jacobian`](Self::analytic_jacobian).
    fn tool_angle_accels<S: RotationSequence, T: RealField + Copy>(
        &self,
        seq: &S,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        qdd: &SVector<T, N>,
    ) -> Result<nalgebra::Vector3<T>, Singularity> {
        let angles = self.tool_angles(seq, q);
        let rates = seq.rates_from_omega_base(&angles, &self.tool_velocity(q, qd).angular)?;
        let alpha = self.tool_acceleration(q, qd, qdd).angular;
        seq.accels_from_omega_dot_base(&angles, &rates, &alpha)
    }
}
