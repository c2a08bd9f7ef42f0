//! The factor the rate maps divide by, as a type rather than a string.

use core::fmt;

/// The factor whose vanishing makes the rate maps of a sequence singular
/// (gimbal lock): `det W = ±sin θ2` for symmetric (proper Euler) sequences,
/// `±cos θ2` for the others. [`Spec::singular_factor`](crate::Spec::singular_factor)
/// holds that rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SingularFactor {
    /// `cos θ2`: asymmetric (Tait–Bryan) sequences such as 3-2-1, singular at
    /// θ2 = ±π/2.
    CosTheta2,
    /// `sin θ2`: symmetric (proper Euler) sequences such as 3-1-3, singular at
    /// θ2 = 0 and π.
    SinTheta2,
}

impl SingularFactor {
    /// `"cos θ2"` or `"sin θ2"`.
    pub const fn name(self) -> &'static str {
        match self {
            SingularFactor::CosTheta2 => "cos θ2",
            SingularFactor::SinTheta2 => "sin θ2",
        }
    }

    /// The singular condition: `"cos θ2 = 0"` or `"sin θ2 = 0"`.
    pub const fn condition(self) -> &'static str {
        match self {
            SingularFactor::CosTheta2 => "cos θ2 = 0",
            SingularFactor::SinTheta2 => "sin θ2 = 0",
        }
    }

    /// Whether the factor is the sine of θ2 (else its cosine).
    pub const fn is_sine(self) -> bool {
        matches!(self, SingularFactor::SinTheta2)
    }
}

/// `cos θ2` or `sin θ2`.
impl fmt::Display for SingularFactor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
