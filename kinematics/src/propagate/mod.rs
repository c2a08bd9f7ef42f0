//! Attitude propagation: integrating the kinematic equations from a given
//! angular velocity ω(t), with the classical fourth-order Runge–Kutta method
//! in fixed steps ([`angles`], [`quaternion`]) or with the error-controlled
//! Dormand–Prince 5(4) pair ([`angles_adaptive`], [`quaternion_adaptive`]).
//!
//! ω itself has no integral that is an orientation (reference 002,
//! Example 7.3): the same ∫ω dt gives different orientations depending on
//! the order of the rotations. What can be integrated are the angle rates
//! (singular at gimbal lock) or the quaternion rates (never singular).
//!
//! Near gimbal lock the angle rates grow like 1/F (F = |cos θ2|, or
//! |sin θ2|) and their derivatives like 1/F², 1/F³, …, so a fixed step `h`
//! that is fine elsewhere is far too coarse there: RK4's error grows roughly
//! like (h·|ω|/F)⁴, with no warning. Body 3-2-1 passing within F = 0.052 of
//! lock with 20 steps over 2 s ends 8.4e-3 rad off; with 200 steps, 2.2e-7.
//! The error-controlled forms shrink the step there until they meet the
//! tolerance, or end with an error that says when and why.
//!
//! The path that always works for output in angles: integrate the
//! quaternion, then read angles from it with the continuous `_near` or
//! `_series` extraction:
//!
//! ```
//! use kinematics::propagate::{self, Along, Tolerance};
//! use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};
//!
//! // Pitching up through the vertical (θ2 = 90°) at 1 rad/s for 3 s.
//! let start = Vector3::new(0.2, 0.0, 0.0);
//! let omega = |_t: f64| Vector3::new(0.0, 1.0, 0.0);
//! let mut q = Body321.quaternion(&start);
//! let mut angles = vec![start];
//! for k in 0..300 {
//!     let t = 0.01 * k as f64;
//!     q = propagate::quaternion_adaptive(&q, omega, Along::Body, t, t + 0.01, &Tolerance::absolute(1e-12).with_relative(1e-12))
//!         .unwrap();
//!     let previous = *angles.last().unwrap();
//!     angles.push(Body321.angles_from_quaternion_near(&q, &previous));
//! }
//! // No jump anywhere, though the plain extraction flips θ1 and θ3 by π past 90°.
//! assert!(angles.windows(2).all(|w| (w[1] - w[0]).norm() < 0.02));
//! assert!((angles[300][1] - 3.0).abs() < 1e-9); // θ2 went on to 3 rad
//! ```

mod adaptive;

use crate::{Sequence, Singularity};
use core::fmt;
use nalgebra::{Quaternion, RealField, UnitQuaternion, Vector3, Vector4};

/// Along which axes ω(t) is given: the project's one type for body or base
/// components, shared with the quantity descriptor (`kinematics_spec`).
pub use kinematics_spec::Along;

/// What the angle propagator needs of a sequence: θ̇ from ω. Implemented by
/// every generated type (prebuilt or declared with `seq!`) and by the
/// run-time [`Sequence`].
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

/// One impl for all: the prebuilt types, those `seq!` declares and
/// [`Sequence`] itself all convert into [`Sequence`], and the conversion of a
/// unit type is a constant, so the dispatch folds away.
impl<S: Copy + Into<Sequence>> AngleRates for S {
    fn angle_rates<T: RealField + Copy>(
        &self,
        angles: &Vector3<T>,
        omega: &Vector3<T>,
        along: Along,
    ) -> Result<Vector3<T>, Singularity> {
        let sequence: Sequence = (*self).into();
        match along {
            Along::Body => sequence.rates_from_omega_body(angles, omega),
            Along::Base => sequence.rates_from_omega_base(angles, omega),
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
/// Fixed steps do not see gimbal lock coming: near it the error grows
/// roughly like (h·|ω|/F)⁴ (see the module docs), so a path that passes near
/// the singularity can come back `Ok` and wrong. [`angles_adaptive`] controls
/// the error instead.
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

/// The tolerance and limits of the error-controlled propagators.
///
/// `#[non_exhaustive]`: limits may be added. Build it by name,
/// [`Tolerance::absolute`] and then `with_relative` and the other `with_`
/// methods, so that the two errors cannot be swapped unseen:
///
/// ```
/// use kinematics::propagate::Tolerance;
/// let t = Tolerance::absolute(1e-12).with_relative(1e-9).with_max_steps(10_000);
/// assert_eq!((t.absolute, t.relative, t.max_steps), (1e-12, 1e-9, 10_000));
/// assert_eq!(Tolerance::absolute(1e-12).with_relative(1e-9), Tolerance::new(1e-12, 1e-9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Tolerance<T> {
    /// The absolute error allowed per step in each state component (radians
    /// for angles; quaternion components are unitless).
    pub absolute: T,
    /// The error allowed per step relative to each component's magnitude.
    pub relative: T,
    /// The smallest step, in the unit of `t`, before the propagation gives up.
    pub min_step: T,
    /// The first step tried, in the unit of `t` (the control adapts it).
    pub initial_step: T,
    /// The most steps, accepted or rejected, before the propagation gives up.
    pub max_steps: usize,
}

impl<T: RealField + Copy> Tolerance<T> {
    /// `absolute` and `relative` error per step, with a step floor of 1e-12,
    /// a first step of 0.01 and at most a million steps. The two errors are
    /// positional; [`absolute`](Self::absolute) and
    /// [`with_relative`](Self::with_relative) name them.
    pub fn new(absolute: T, relative: T) -> Self {
        Tolerance {
            absolute,
            relative,
            min_step: nalgebra::convert(1e-12),
            initial_step: nalgebra::convert(0.01),
            max_steps: 1_000_000,
        }
    }

    /// An absolute error per step and no relative one, with the limits of
    /// [`new`](Self::new). The absolute error must be positive: a purely
    /// relative control has no scale for a component passing through zero,
    /// so there is no `relative` constructor.
    pub fn absolute(absolute: T) -> Self {
        Self::new(absolute, T::zero())
    }

    /// The same, allowing also `relative` error per step relative to each
    /// component's magnitude.
    #[must_use]
    pub fn with_relative(self, relative: T) -> Self {
        Tolerance { relative, ..self }
    }

    /// The same with another absolute error per step.
    #[must_use]
    pub fn with_absolute(self, absolute: T) -> Self {
        Tolerance { absolute, ..self }
    }

    /// The same with another step floor, in the unit of `t`.
    #[must_use]
    pub fn with_min_step(self, min_step: T) -> Self {
        Tolerance { min_step, ..self }
    }

    /// The same with another first step, in the unit of `t`.
    #[must_use]
    pub fn with_initial_step(self, initial_step: T) -> Self {
        Tolerance {
            initial_step,
            ..self
        }
    }

    /// The same with another limit on the number of steps.
    #[must_use]
    pub fn with_max_steps(self, max_steps: usize) -> Self {
        Tolerance { max_steps, ..self }
    }
}

/// Why an error-controlled propagation stopped before `t1`; `T` is the
/// scalar of the propagation (`f64` unless it ran in `f32`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Reason<T = f64> {
    /// The path reached the rate maps' singularity threshold (gimbal lock):
    /// the step shrank below the floor with the rate map still singular.
    Singular(Singularity),
    /// The step needed to meet the tolerance fell below
    /// [`Tolerance::min_step`]: the solution changes too fast there (near a
    /// singularity, or ω is not smooth).
    StepTooSmall {
        /// The step it needed, in the unit of `t`.
        step: T,
    },
    /// [`Tolerance::max_steps`] steps did not reach `t1`.
    TooManySteps,
    /// The state or its error estimate stopped being finite (ω returned NaN
    /// or infinity, or the solution blew up).
    NotFinite,
}

/// An error-controlled propagation could not meet its tolerance: when, and
/// why. Times and steps are in the propagation's scalar `T`, so an `f32`
/// propagation reports `f32` times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PropagationError<T = f64> {
    time: T,
    reason: Reason<T>,
}

impl<T: Copy> PropagationError<T> {
    fn new(time: T, reason: Reason<T>) -> Self {
        PropagationError { time, reason }
    }

    /// The time the propagation had reached, in the unit of `t`.
    pub fn time(&self) -> T {
        self.time
    }

    /// Why it stopped there.
    pub fn reason(&self) -> &Reason<T> {
        &self.reason
    }
}

impl<T: RealField + Copy> fmt::Display for PropagationError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let f64_of = |x: T| nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN);
        write!(f, "propagation stopped at t = {}: ", f64_of(self.time))?;
        match &self.reason {
            Reason::Singular(s) => write!(f, "the path reached the singularity ({s})"),
            Reason::StepTooSmall { step } => {
                let step = f64_of(*step);
                write!(f, "the tolerance needs a step of {step:e}, below the floor")
            }
            Reason::TooManySteps => write!(f, "the step limit was reached"),
            Reason::NotFinite => write!(f, "the state is no longer finite"),
        }
    }
}

impl<T: RealField + Copy> core::error::Error for PropagationError<T> {}

/// The angles at `t1`, from the angles at `t0`, integrating
/// `θ̇ = rates_from_omega_*(θ, ω(t))` with the Dormand–Prince 5(4) pair
/// until every step meets `tolerance`. The angles are continuous in time,
/// not wrapped into (−π, π].
///
/// ```
/// use kinematics::propagate::{self, Along, Tolerance};
/// use kinematics::{nalgebra::Vector3, sequences::Body321};
/// let end = propagate::angles_adaptive(
///     &Body321, &Vector3::new(0.0, 0.0, -3f64.to_radians()), |_t| Vector3::new(0.0, 1.0, 0.0),
///     Along::Body, 0.0, 2.0, &Tolerance::absolute(1e-10).with_relative(1e-10),
/// ).unwrap();
/// // Body pitch rate 1 rad/s with a 3° roll: the nose passes within 3° of the vertical.
/// assert!(end[1] < std::f64::consts::FRAC_PI_2);
/// ```
///
/// Near gimbal lock the step shrinks until the error estimate meets the
/// tolerance: a path passing within 1e-6 of lock is followed through the
/// swing of θ1 and θ3. A swing much shorter than the steps around it (a path
/// passing within about the tolerance of lock) cannot be seen by any
/// embedded error estimate; the steps then pass over it and the angles come
/// out on the other θ2 branch, the same attitude within the tolerance.
///
/// # Errors
/// [`PropagationError`] with the time reached and the [`Reason`]: the path
/// reached the rate maps' singularity threshold (it starts or ends at gimbal
/// lock, or a step cannot get past it), or the step the tolerance needs fell
/// below the floor, or the step limit was reached.
pub fn angles_adaptive<S, T, F>(
    sequence: &S,
    angles: &Vector3<T>,
    omega: F,
    along: Along,
    t0: T,
    t1: T,
    tolerance: &Tolerance<T>,
) -> Result<Vector3<T>, PropagationError<T>>
where
    S: AngleRates,
    T: RealField + Copy,
    F: Fn(T) -> Vector3<T>,
{
    adaptive::integrate(
        |t, theta: &Vector3<T>| sequence.angle_rates(theta, &omega(t), along),
        |theta| theta,
        *angles,
        t0,
        t1,
        tolerance,
    )
}

/// The body-to-base quaternion at `t1`, from `q` at `t0`, integrating
/// `q̇ = ½ (0, ω_base) ⊗ q` (or `½ q ⊗ (0, ω_body)`) with the
/// Dormand–Prince 5(4) pair until every step meets `tolerance`, renormalised
/// after each step. Never singular.
///
/// ```
/// use kinematics::propagate::{self, Along, Tolerance};
/// use kinematics::nalgebra::{UnitQuaternion, Vector3};
/// let q = propagate::quaternion_adaptive(
///     &UnitQuaternion::identity(), |_t| Vector3::new(0.0, 0.0, 0.5), Along::Base, 0.0, 2.0,
///     &Tolerance::absolute(1e-12).with_relative(1e-12),
/// ).unwrap();
/// let exact = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
/// assert!(q.angle_to(&exact) < 1e-11);
/// ```
///
/// # Errors
/// [`PropagationError`] when the step the tolerance needs falls below the
/// floor or the step limit is reached (ω not smooth, or not finite).
pub fn quaternion_adaptive<T, F>(
    q: &UnitQuaternion<T>,
    omega: F,
    along: Along,
    t0: T,
    t1: T,
    tolerance: &Tolerance<T>,
) -> Result<UnitQuaternion<T>, PropagationError<T>>
where
    T: RealField + Copy,
    F: Fn(T) -> Vector3<T>,
{
    let half = nalgebra::convert::<f64, T>(0.5);
    let end = adaptive::integrate(
        |t, y: &Vector4<T>| {
            let w = Quaternion::from_parts(T::zero(), omega(t));
            let q = Quaternion::from(*y);
            let rate = match along {
                Along::Body => q * w,
                Along::Base => w * q,
            };
            Ok(rate.coords * half)
        },
        |y| y.normalize(),
        q.quaternion().coords,
        t0,
        t1,
        tolerance,
    )?;
    Ok(UnitQuaternion::new_unchecked(Quaternion::from(end)))
}
