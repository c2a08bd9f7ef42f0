//! Helpers shared by the integration tests: random points, numeric
//! differentiation and the independent reference rotation built from
//! nalgebra's axis-angle rotations. Nothing here uses the engine, so the
//! tests compare the generated code with something derived another way.

pub mod chains;
pub mod modules;

use kinematics::{Frame, Sequence};
use nalgebra::{Matrix3, RealField, Rotation3, Unit, Vector3};

/// The property-test configuration: 64 cases per property unless
/// `PROPTEST_CASES` says otherwise (see TESTING.md for the long runs).
pub fn proptest_config() -> proptest::test_runner::Config {
    proptest::test_runner::Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|c| c.parse().ok())
            .unwrap_or(64),
        ..proptest::test_runner::Config::default()
    }
}

/// A fixed xorshift generator, so failures reproduce.
pub struct Rng(pub u64);

impl Rng {
    /// The next number, uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// The unit vector of axis 1, 2 or 3.
pub fn axis<T: RealField + Copy>(a: u8) -> Unit<Vector3<T>> {
    match a {
        1 => Vector3::x_axis(),
        2 => Vector3::y_axis(),
        _ => Vector3::z_axis(),
    }
}

/// The body-to-base rotation composed from nalgebra's active axis-angle
/// rotations: for body A-B-C each rotation is about the current (moving)
/// axis, so they compose on the right; for space A-B-C about fixed axes, so
/// on the left.
pub fn composed_body_to_base<T: RealField + Copy>(
    s: Sequence,
    angles: &Vector3<T>,
) -> Rotation3<T> {
    let [a, b, c] = s.axes();
    let r1 = Rotation3::from_axis_angle(&axis(a), angles[0]);
    let r2 = Rotation3::from_axis_angle(&axis(b), angles[1]);
    let r3 = Rotation3::from_axis_angle(&axis(c), angles[2]);
    match s.frame() {
        Frame::Body => r1 * r2 * r3,
        Frame::Space => r3 * r2 * r1,
    }
}

/// `vee` of a skew-symmetric matrix, averaging the two copies of each entry.
pub fn vee<T: RealField + Copy>(m: &Matrix3<T>) -> Vector3<T> {
    let half = nalgebra::convert::<f64, T>(0.5);
    Vector3::new(
        (m[(2, 1)] - m[(1, 2)]) * half,
        (m[(0, 2)] - m[(2, 0)]) * half,
        (m[(1, 0)] - m[(0, 1)]) * half,
    )
}

/// Central difference of `f` at 0 with step `h`.
pub fn derivative<F, V>(h: f64, f: F) -> V
where
    F: Fn(f64) -> V,
    V: std::ops::Sub<Output = V> + std::ops::Div<f64, Output = V>,
{
    (f(h) - f(-h)) / (2.0 * h)
}

/// The singular factor of the rate maps: cos θ2 or sin θ2.
pub fn singular_factor(s: Sequence, theta2: f64) -> f64 {
    if s.singular_factor().is_sine() {
        theta2.sin()
    } else {
        theta2.cos()
    }
}
