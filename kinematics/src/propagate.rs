//! Attitude propagation: integrating the kinematic equations from a given
//! angular velocity ω(t), with the classical fourth-order Runge–Kutta method
//! in fixed steps.
//!
//! ω itself has no integral that is an orientation (reference 002,
//! Example 7.3): the same ∫ω dt gives different orientations depending on
//! the order of the rotations. What can be integrated are the angle rates
//! (singular at gimbal lock, where [`angles`] stops with the
//! [`Singularity`] error) or the quaternion rates (never singular;
//! [`quaternion`] renormalises after every step).

use crate::{RotationSequence, Sequence, Singularity};
use nalgebra::{Quaternion, RealField, UnitQuaternion, Vector3};

/// Along which axes ω(t) is given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Along {
    /// Body components: what a rate gyro strapped to the body measures.
    Body,
    /// Base components.
    Base,
}

/// What the angle propagator needs of a sequence: θ̇ from ω. Implemented by
/// every generated type and by the run-time [`Sequence`].
pub trait AngleRates {
    /// `rates_from_omega_body` or `rates_from_omega_base`, as `along` says.
    ///
    /// # Errors
    /// [`Singularity`] at gimbal lock.
    fn angle_rates<T: RealField + Copy>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
        along: Along,
    ) -> Result<Vector3<T>, Singularity>;
}

impl<S: RotationSequence> AngleRates for S {
    fn angle_rates<T: RealField + Copy>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
        along: Along,
    ) -> Result<Vector3<T>, Singularity> {
        match along {
            Along::Body => self.rates_from_omega_body(angles, omega),
            Along::Base => self.rates_from_omega_base(angles, omega),
        }
    }
}

impl AngleRates for Sequence {
    fn angle_rates<T: RealField + Copy>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
        along: Along,
    ) -> Result<Vector3<T>, Singularity> {
        match along {
            Along::Body => self.rates_from_omega_body(angles, omega),
            Along::Base => self.rates_from_omega_base(angles, omega),
        }
    }
}

fn weights<T: RealField + Copy>() -> (T, T, T) {
    let two = T::one() + T::one();
    (T::one() / two, two, T::one() / (two * (T::one() + two)))
}

/// The angles at `t1`, from the angles at `t0`, integrating
/// `θ̇ = rates_from_omega_*(θ, ω(t))` in `steps` RK4 steps. The angles are
/// continuous in time, not wrapped into (−π, π].
///
/// ```
/// use kinematics::propagate::{self, Along};
/// use kinematics::{nalgebra::Vector3, sequences::Body321};
/// // A steady yaw rate about the body z axis from level flight.
/// let end = propagate::angles(&Body321, &Vector3::zeros(), |_t| Vector3::new(0.0, 0.0, 0.5), Along::Body, 0.0, 2.0, 20)
///     .unwrap();
/// assert!((end - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
/// ```
///
/// # Errors
/// [`Singularity`] as soon as a stage evaluates the rate map at gimbal lock.
pub fn angles<S, T, F>(
    sequence: &S,
    angles: &Vector3<T>,
    omega: F,
    along: Along,
    t0: T,
    t1: T,
    steps: usize,
) -> Result<Vector3<T>, Singularity>
where
    S: AngleRates,
    T: RealField + Copy,
    F: Fn(T) -> Vector3<T>,
{
    let rates = |t: T, theta: &Vector3<T>| sequence.angle_rates(theta, &omega(t), along);
    let (half, two, sixth) = weights::<T>();
    let mut theta = *angles;
    if steps == 0 {
        return Ok(theta);
    }
    let h = (t1 - t0) / nalgebra::convert::<f64, T>(steps as f64);
    for n in 0..steps {
        let t = t0 + h * nalgebra::convert::<f64, T>(n as f64);
        let k1 = rates(t, &theta)?;
        let k2 = rates(t + h * half, &(theta + k1 * (h * half)))?;
        let k3 = rates(t + h * half, &(theta + k2 * (h * half)))?;
        let k4 = rates(t + h, &(theta + k3 * h))?;
        theta += (k1 + k2 * two + k3 * two + k4) * (h * sixth);
    }
    Ok(theta)
}

/// The body-to-base quaternion at `t1`, from `q` at `t0`, integrating
/// `q̇ = ½ (0, ω_base) ⊗ q` (or `½ q ⊗ (0, ω_body)`) in `steps` RK4 steps,
/// renormalised after each.
///
/// ```
/// use kinematics::propagate::{self, Along};
/// use kinematics::nalgebra::{UnitQuaternion, Vector3};
/// let q = propagate::quaternion(&UnitQuaternion::identity(), |_t| Vector3::new(0.0, 0.0, 0.5), Along::Base, 0.0, 2.0, 200);
/// let exact = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
/// assert!(q.angle_to(&exact) < 1e-9);
/// ```
pub fn quaternion<T, F>(
    q: &UnitQuaternion<T>,
    omega: F,
    along: Along,
    t0: T,
    t1: T,
    steps: usize,
) -> UnitQuaternion<T>
where
    T: RealField + Copy,
    F: Fn(T) -> Vector3<T>,
{
    let (half, two, sixth) = weights::<T>();
    let rate = |t: T, q: &Quaternion<T>| {
        let w = Quaternion::from_parts(T::zero(), omega(t));
        match along {
            Along::Body => (q * w) * half,
            Along::Base => (w * q) * half,
        }
    };
    let mut q = *q;
    if steps == 0 {
        return q;
    }
    let h = (t1 - t0) / nalgebra::convert::<f64, T>(steps as f64);
    for n in 0..steps {
        let t = t0 + h * nalgebra::convert::<f64, T>(n as f64);
        let y = *q.quaternion();
        let k1 = rate(t, &y);
        let k2 = rate(t + h * half, &(y + k1 * (h * half)));
        let k3 = rate(t + h * half, &(y + k2 * (h * half)));
        let k4 = rate(t + h, &(y + k3 * h));
        q = UnitQuaternion::new_normalize(y + (k1 + k2 * two + k3 * two + k4) * (h * sixth));
    }
    q
}
