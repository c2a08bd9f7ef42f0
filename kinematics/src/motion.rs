//! Frames and points in motion (reference 002, 7.58–7.64; reference 001,
//! 2.18 and 2.93), on nalgebra's `Isometry3`, `Point3` and `Vector3`.
//!
//! A [`MovingFrame`] is frame 1 moving in frame 0 (the base): its
//! orientation `⁰R₁` (body-to-base), the position, velocity and acceleration
//! of its origin, and its angular velocity and acceleration, all in base
//! components. Points given in frame-1 components are mapped into base
//! components, and their velocity and acceleration come back as structs that
//! name each term, so a simulation can log or drop them one by one.
//!
//! Mapping a point moves it by the origin; mapping a free vector (a
//! velocity, a force) only rotates it. nalgebra already draws this line:
//! `isometry * point` translates, `isometry * vector` does not.
//!
//! ```
//! use kinematics::motion::MovingFrame;
//! use kinematics::nalgebra::{Point3, Rotation3, Vector3};
//! // Reference 001's example: 30° about z, origin (1, 3, 4), ᴮP = (1, 2, 3).
//! let frame = MovingFrame::at_rest(
//!     Rotation3::from_axis_angle(&Vector3::z_axis(), 30f64.to_radians()),
//!     Point3::new(1.0, 3.0, 4.0),
//! );
//! let p = frame.position_of(&Point3::new(1.0, 2.0, 3.0));
//! assert!((p - Point3::new(0.866, 5.232, 7.0)).norm() < 1e-3);
//! // A free vector is only rotated.
//! let v = frame.isometry() * Vector3::new(1.0, 2.0, 3.0);
//! assert!((v - Vector3::new(-0.134, 2.232, 3.0)).norm() < 1e-3);
//! ```

use nalgebra::{Isometry3, Point3, RealField, Rotation3, Translation3, UnitQuaternion, Vector3};

/// Frame 1 moving relative to frame 0; every vector in frame-0 components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MovingFrame<T: RealField + Copy> {
    /// `⁰R₁`, body-to-base: frame-1 components to frame-0 components.
    pub orientation: Rotation3<T>,
    /// `⁰d₀₁`, the position of frame 1's origin.
    pub origin: Point3<T>,
    /// `⁰ḋ₀₁`, the velocity of frame 1's origin.
    pub origin_velocity: Vector3<T>,
    /// `⁰d̈₀₁`, the acceleration of frame 1's origin.
    pub origin_acceleration: Vector3<T>,
    /// `⁰ω₀₁`, the angular velocity of frame 1 relative to frame 0.
    pub omega: Vector3<T>,
    /// `⁰ω̇₀₁`, its derivative (the angular acceleration).
    pub omega_dot: Vector3<T>,
}

/// The velocity of a point, term by term (7.63), in base components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointVelocity<T: RealField + Copy> {
    /// `⁰ḋ₀₁`: the velocity of the frame's origin.
    pub origin: Vector3<T>,
    /// `ω × ⁰R₁ ¹p`: carried along by the frame's rotation.
    pub transverse: Vector3<T>,
    /// `⁰R₁ ¹ṗ`: the point's own velocity relative to the frame.
    pub relative: Vector3<T>,
}

/// The acceleration of a point, term by term (7.64), in base components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointAcceleration<T: RealField + Copy> {
    /// `⁰d̈₀₁`: the acceleration of the frame's origin.
    pub origin: Vector3<T>,
    /// `ω̇ × ⁰R₁ ¹p`: from the frame's angular acceleration.
    pub transverse: Vector3<T>,
    /// `ω × (ω × ⁰R₁ ¹p)`: toward the axis of rotation.
    pub centripetal: Vector3<T>,
    /// `2 ω × ⁰R₁ ¹ṗ`: from moving within a rotating frame.
    pub coriolis: Vector3<T>,
    /// `⁰R₁ ¹p̈`: the point's own acceleration relative to the frame.
    pub relative: Vector3<T>,
}

impl<T: RealField + Copy> PointVelocity<T> {
    /// The sum of the terms: the point's velocity in frame 0.
    pub fn total(&self) -> Vector3<T> {
        self.origin + self.transverse + self.relative
    }
}

impl<T: RealField + Copy> PointAcceleration<T> {
    /// The sum of the terms: the point's acceleration in frame 0.
    pub fn total(&self) -> Vector3<T> {
        self.origin + self.transverse + self.centripetal + self.coriolis + self.relative
    }
}

impl<T: RealField + Copy> MovingFrame<T> {
    /// A frame with the given pose and no motion.
    pub fn at_rest(orientation: Rotation3<T>, origin: Point3<T>) -> Self {
        MovingFrame {
            orientation,
            origin,
            origin_velocity: Vector3::zeros(),
            origin_acceleration: Vector3::zeros(),
            omega: Vector3::zeros(),
            omega_dot: Vector3::zeros(),
        }
    }

    /// The pose as an isometry from frame-1 to frame-0 coordinates, the
    /// homogeneous transform `⁰T₁` of reference 001 (2.18–2.19).
    pub fn isometry(&self) -> Isometry3<T> {
        Isometry3::from_parts(
            Translation3::from(self.origin.coords),
            UnitQuaternion::from_rotation_matrix(&self.orientation),
        )
    }

    /// `⁰p = ⁰d₀₁ + ⁰R₁ ¹p` (7.58): a point given in frame-1 components.
    pub fn position_of(&self, point: &Point3<T>) -> Point3<T> {
        self.origin + self.orientation * point.coords
    }

    /// The velocity of the point `¹p` moving with `¹ṗ` relative to frame 1
    /// (both in frame-1 components): (7.59) for a point fixed in the frame
    /// (`¹ṗ = 0`), (7.63) in general.
    pub fn velocity_of(
        &self,
        point: &Point3<T>,
        relative_velocity: &Vector3<T>,
    ) -> PointVelocity<T> {
        let r = self.orientation * point.coords;
        PointVelocity {
            origin: self.origin_velocity,
            transverse: self.omega.cross(&r),
            relative: self.orientation * relative_velocity,
        }
    }

    /// The acceleration of the point `¹p` moving with `¹ṗ` and `¹p̈` relative
    /// to frame 1 (frame-1 components): (7.62) for a fixed point, (7.64) in
    /// general.
    pub fn acceleration_of(
        &self,
        point: &Point3<T>,
        relative_velocity: &Vector3<T>,
        relative_acceleration: &Vector3<T>,
    ) -> PointAcceleration<T> {
        let r = self.orientation * point.coords;
        let v = self.orientation * relative_velocity;
        let two = T::one() + T::one();
        PointAcceleration {
            origin: self.origin_acceleration,
            transverse: self.omega_dot.cross(&r),
            centripetal: self.omega.cross(&self.omega.cross(&r)),
            coriolis: self.omega.cross(&v) * two,
            relative: self.orientation * relative_acceleration,
        }
    }
}

/// Addition of angular velocities (7.50): `⁰ω₀₂ = ⁰ω₀₁ + ⁰R₁ ¹ω₁₂`, the
/// angular velocity of frame 2 in frame 0 from that of frame 1 in frame 0
/// (frame-0 components) and that of frame 2 in frame 1 (frame-1 components).
/// Fold it along a chain for `⁰ω₀ₙ`.
///
/// ```
/// use kinematics::motion::add_angular_velocities;
/// use kinematics::nalgebra::{Rotation3, Vector3};
/// let r01 = Rotation3::from_axis_angle(&Vector3::x_axis(), core::f64::consts::FRAC_PI_2);
/// let w = add_angular_velocities(&Vector3::new(1.0, 0.0, 0.0), &r01, &Vector3::new(0.0, 1.0, 0.0));
/// assert!((w - Vector3::new(1.0, 0.0, 1.0)).norm() < 1e-15);
/// ```
pub fn add_angular_velocities<T: RealField + Copy>(
    omega_01: &Vector3<T>,
    rotation_01: &Rotation3<T>,
    omega_12: &Vector3<T>,
) -> Vector3<T> {
    omega_01 + rotation_01 * omega_12
}
