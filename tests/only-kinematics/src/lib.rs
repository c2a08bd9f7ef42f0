//! A crate that depends on `kinematics` and nothing else, compiled with the
//! strictest hygiene a caller may ask for: no implicit prelude, warnings
//! denied, unsafe code forbidden. If `seq!` named any path that is not
//! absolute through `::kinematics`, or emitted anything that warns, this
//! crate would not build.

#![no_implicit_prelude]
#![deny(warnings)]
#![forbid(unsafe_code)]

::kinematics::seq!(
    /// A drone's attitude: yaw, pitch, roll.
    pub Drone = z-y-x, intrinsic
);

::kinematics::seq!(pub(crate) Gyro = 3-1-3, space);

/// The body-frame angular velocity of a drone, through the generated type.
pub fn drone_omega(
    angles: &::kinematics::nalgebra::Vector3<f64>,
    rates: &::kinematics::nalgebra::Vector3<f64>,
) -> ::kinematics::nalgebra::Vector3<f64> {
    Drone.omega_body(angles, rates)
}

#[cfg(test)]
mod tests {
    use ::kinematics::RotationSequence;
    use ::kinematics::nalgebra::Vector3;
    use ::std::assert_eq;

    #[test]
    fn generated_types_agree_with_the_prebuilt_ones() {
        let (angles, rates) = (Vector3::new(0.4, -0.3, 1.2), Vector3::new(0.1, 0.2, -0.3));
        assert_eq!(
            super::drone_omega(&angles, &rates),
            ::kinematics::sequences::Body321.omega_body(&angles, &rates)
        );
        assert_eq!(super::Drone::NAME, "body 3-2-1");
        assert_eq!(<super::Gyro as RotationSequence>::NAME, "space 3-1-3");
        assert_eq!(
            super::Gyro.omega_dot_base(&angles, &rates, &rates),
            ::kinematics::sequences::Space313.omega_dot_base(&angles, &rates, &rates)
        );
    }
}
