//! The one way a kinematic map fails: a singular configuration.

use core::fmt;
use nalgebra::RealField;

/// The magnitude below which the singular factor of a rate map (cos θ2 or
/// sin θ2) counts as zero: `√ε` of `T`, 1.49e-8 for `f64` and 3.45e-4 for
/// `f32`.
///
/// Rates computed just above it are finite and as accurate as the
/// conditioning allows (a relative error of about ε / |cos θ2|); below it the
/// rate maps return [`Singularity`] instead of rates of order 1/ε. In
/// particular `cos(FRAC_PI_2)` ≈ 6e-17 is singular, and any |cos θ2| ≥ 1e-7
/// is not, in `f64`.
pub fn singularity_threshold<T: RealField + Copy>() -> T {
    T::default_epsilon().sqrt()
}

/// A rate map was asked for rates at a singular configuration (gimbal lock).
///
/// It names the sequence, the condition that holds, and the value of the
/// singular factor that triggered it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singularity {
    sequence: &'static str,
    condition: &'static str,
    value: f64,
    threshold: f64,
}

impl Singularity {
    /// Used by generated code: `value` is the singular factor (cos θ2 or sin θ2).
    #[doc(hidden)]
    pub fn new<T: RealField + Copy>(
        sequence: &'static str,
        condition: &'static str,
        value: T,
    ) -> Self {
        let f64_of = |x: T| nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN);
        Singularity {
            sequence,
            condition,
            value: f64_of(value),
            threshold: f64_of(singularity_threshold::<T>()),
        }
    }

    /// The sequence, e.g. `"body 3-2-1"`.
    pub fn sequence(&self) -> &'static str {
        self.sequence
    }

    /// The condition that holds, e.g. `"cos θ2 = 0"`.
    pub fn condition(&self) -> &'static str {
        self.condition
    }

    /// The value of the singular factor, e.g. cos θ2 ≈ 6.1e-17.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The threshold it fell below ([`singularity_threshold`] of the scalar type).
    pub fn threshold(&self) -> f64 {
        self.threshold
    }
}

impl fmt::Display for Singularity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let factor = self.condition.trim_end_matches(" = 0");
        write!(
            f,
            "{} is singular here: {} ({factor} = {:e}, below the threshold {:e})",
            self.sequence, self.condition, self.value, self.threshold
        )
    }
}

impl core::error::Error for Singularity {}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn thresholds_per_precision() {
        assert_eq!(singularity_threshold::<f64>(), f64::EPSILON.sqrt());
        assert_eq!(singularity_threshold::<f32>(), f32::EPSILON.sqrt());
        assert!(singularity_threshold::<f64>() < 1e-7);
        assert!(singularity_threshold::<f64>() > 1e-15);
    }

    #[test]
    fn message_says_which_condition_holds() {
        let e = Singularity::new("body 3-2-1", "cos θ2 = 0", 6.123e-17f64);
        assert_eq!(e.condition(), "cos θ2 = 0");
        assert_eq!(e.value(), 6.123e-17);
        assert_eq!(
            e.to_string(),
            "body 3-2-1 is singular here: cos θ2 = 0 (cos θ2 = 6.123e-17, below the threshold 1.4901161193847656e-8)"
        );
        let e32 = Singularity::new("body 3-1-3", "sin θ2 = 0", 1e-5f32);
        assert_eq!(e32.threshold(), f64::from(f32::EPSILON.sqrt()));
    }
}
