//! The ways a kinematic map fails: a singular configuration, or a matrix
//! that is not a rotation; and the thresholds that decide both.

use core::fmt;
use kinematics_spec::{SingularFactor, Spec};
use nalgebra::{Matrix3, RealField};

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

/// The value of the factor `F` (cos θ2, or sin θ2 for symmetric sequences)
/// at or below which angle extraction treats the matrix as gimbal-locked and
/// sets θ3 = 0: `4ε` of `T`, 8.9e-16 for `f64` and 4.8e-7 for `f32`.
///
/// It is much smaller than [`singularity_threshold`] on purpose. Setting
/// θ3 = 0 changes the rebuilt matrix by up to `F`, so a threshold of √ε would
/// rebuild matrices near the singularity only to 1.5e-8; below 4ε the two
/// outer angles are not separable within rounding anyway, and the rebuilt
/// matrix stays within a few ε. Between the two thresholds the rate maps are
/// singular ([`RotationSequence::is_singular`](crate::RotationSequence::is_singular)
/// is true) while extraction still returns both outer angles.
pub fn gimbal_lock_threshold<T: RealField + Copy>() -> T {
    nalgebra::convert::<f64, T>(4.0) * T::default_epsilon()
}

/// The largest entry of `|R Rᵀ − I|` that `try_angles_from_base_to_body`
/// accepts: `√ε` of `T`, 1.49e-8 for `f64` and 3.45e-4 for `f32`, so that
/// a rotation computed or stored in the same precision passes and a matrix
/// that is visibly not orthogonal does not.
pub fn rotation_tolerance<T: RealField + Copy>() -> T {
    T::default_epsilon().sqrt()
}

/// A matrix given as a rotation is not one: an entry is not finite, it is not
/// orthogonal within [`rotation_tolerance`], or its determinant is not
/// positive (a reflection).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotARotation {
    orthogonality_error: f64,
    determinant: f64,
    tolerance: f64,
}

impl NotARotation {
    /// Checks `r`: `Ok` if it is a rotation within [`rotation_tolerance`].
    ///
    /// ```
    /// use kinematics::{NotARotation, nalgebra::Matrix3};
    /// assert!(NotARotation::check(&Matrix3::<f64>::identity()).is_ok());
    /// let mirror = Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
    /// let err = NotARotation::check(&mirror).unwrap_err();
    /// assert_eq!(err.determinant(), -1.0);
    /// ```
    ///
    /// # Errors
    /// [`NotARotation`] with the measured orthogonality error and determinant.
    pub fn check<T: RealField + Copy>(r: &Matrix3<T>) -> Result<(), NotARotation> {
        let f64_of = |x: T| nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN);
        let gram = r * r.transpose() - Matrix3::identity();
        let error = gram.iter().fold(T::zero(), |m, e| {
            let a = e.abs();
            if a > m || !a.is_finite() { a } else { m }
        });
        let det = r.determinant();
        let tolerance = rotation_tolerance::<T>();
        let finite = r.iter().all(|e| e.is_finite());
        // Written so that NaN fails every comparison into an error.
        let ok = finite && error <= tolerance && det > T::zero();
        if ok {
            Ok(())
        } else {
            // Finite entries so large that R Rᵀ overflows can leave ∞ − ∞
            // in it: report that as an infinite error, and keep NaN to say
            // that an entry is not finite.
            let error = match f64_of(error) {
                _ if !finite => f64::NAN,
                e if e.is_nan() => f64::INFINITY,
                e => e,
            };
            Err(NotARotation {
                orthogonality_error: error,
                determinant: f64_of(det),
                tolerance: f64_of(tolerance),
            })
        }
    }

    /// The largest entry of `|R Rᵀ − I|`: NaN if an entry of the matrix is
    /// not finite, ∞ if its entries are finite but `R Rᵀ` overflows.
    pub fn orthogonality_error(&self) -> f64 {
        self.orthogonality_error
    }

    /// The determinant of the matrix.
    pub fn determinant(&self) -> f64 {
        self.determinant
    }

    /// The tolerance it was checked against ([`rotation_tolerance`]).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }
}

impl fmt::Display for NotARotation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.orthogonality_error.is_nan() {
            write!(
                f,
                "not a rotation matrix: it has an entry that is not finite"
            )
        } else if self.orthogonality_error > self.tolerance {
            write!(
                f,
                "not a rotation matrix: R Rᵀ differs from the identity by {:e}, above the tolerance {:e}",
                self.orthogonality_error, self.tolerance
            )
        } else {
            write!(
                f,
                "not a rotation matrix: its determinant is {}, so it includes a reflection",
                self.determinant
            )
        }
    }
}

impl core::error::Error for NotARotation {}

/// A rate map was asked for rates at a singular configuration (gimbal lock).
///
/// It names the sequence (by its [`Spec`]), the condition that holds, and
/// the value of the singular factor that triggered it. It is 24 bytes, so the
/// `Result` of a rate map is barely larger than its `Vector3`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singularity {
    spec: Spec,
    value: f64,
    threshold: f64,
}

impl Singularity {
    /// `value` is the value of the singular factor (cos θ2 or sin θ2) of
    /// `spec`; generated code reaches it through `__private::singularity`.
    pub(crate) fn new<T: RealField + Copy>(spec: Spec, value: T) -> Self {
        let f64_of = |x: T| nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN);
        Singularity {
            spec,
            value: f64_of(value),
            threshold: f64_of(singularity_threshold::<T>()),
        }
    }

    /// The sequence, e.g. `"body 3-2-1"`.
    pub fn sequence(&self) -> &'static str {
        self.spec.name()
    }

    /// The sequence's spec: its axes and frame (`Sequence::from` gives the
    /// run-time sequence).
    pub fn spec(&self) -> Spec {
        self.spec
    }

    /// The condition that holds, e.g. `"cos θ2 = 0"`.
    pub fn condition(&self) -> &'static str {
        self.factor().condition()
    }

    /// The factor that vanished: cos θ2 or sin θ2.
    pub fn factor(&self) -> SingularFactor {
        self.spec.singular_factor()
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

/// The error of a generated rate map: [`Singularity`] of `spec`, with the
/// singular factor's `value`. Out of line and cold, so that the rate maps'
/// regular path carries only the test.
#[doc(hidden)]
#[cold]
#[inline(never)]
pub fn singularity<T: RealField + Copy>(spec: Spec, value: T) -> Singularity {
    Singularity::new(spec, value)
}

impl fmt::Display for Singularity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} is singular here: {} ({} = {:e}, below the threshold {:e})",
            self.spec,
            self.factor().condition(),
            self.factor(),
            self.value,
            self.threshold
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
    fn extraction_threshold_is_a_few_ulps() {
        assert_eq!(gimbal_lock_threshold::<f64>(), 4.0 * f64::EPSILON);
        assert_eq!(gimbal_lock_threshold::<f32>(), 4.0 * f32::EPSILON);
        assert!(
            gimbal_lock_threshold::<f64>() > 6.2e-17,
            "cos(FRAC_PI_2) counts as locked"
        );
    }

    #[test]
    fn not_a_rotation_says_why() {
        let scaled = Matrix3::<f64>::identity() * 1.001;
        let e = NotARotation::check(&scaled).unwrap_err();
        assert!((e.orthogonality_error() - 0.002001).abs() < 1e-12);
        assert!((e.determinant() - 1.001f64.powi(3)).abs() < 1e-15);
        assert_eq!(e.tolerance(), f64::EPSILON.sqrt());
        assert!(e.to_string().contains("differs from the identity"), "{e}");
        let mirror = Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        let e = NotARotation::check(&mirror).unwrap_err();
        assert!(e.to_string().contains("determinant is -1"), "{e}");
        let mut nan = Matrix3::<f32>::identity();
        nan[(1, 2)] = f32::NAN;
        let e = NotARotation::check(&nan).unwrap_err();
        assert!(e.to_string().contains("not finite"), "{e}");
        assert_eq!(e.tolerance(), f64::from(f32::EPSILON.sqrt()));
        // An infinite entry, whether the determinant comes out NaN or
        // infinite.
        let mut inf = Matrix3::<f64>::identity();
        inf[(0, 0)] = f64::INFINITY;
        let e = NotARotation::check(&inf).unwrap_err();
        assert!(e.to_string().contains("not finite"), "{e}");
        let inf = Matrix3::new(f64::INFINITY, 1.0, 1.0, 1.0, 2.0, 3.0, 1.0, 3.0, 2.0);
        let e = NotARotation::check(&inf).unwrap_err();
        assert_eq!(e.determinant(), f64::NEG_INFINITY);
        assert!(e.orthogonality_error().is_nan());
        assert!(e.to_string().contains("not finite"), "{e}");
        // Finite entries whose R Rᵀ overflows into ∞ − ∞.
        let huge = Matrix3::new(0.0, 0.0, 1.0, 1e300, -1e300, 0.0, 1e10, 1e10, 0.0);
        let e = NotARotation::check(&huge).unwrap_err();
        assert_eq!(e.orthogonality_error(), f64::INFINITY);
        assert!(e.to_string().contains("by inf, above"), "{e}");
        // A shear: the error is in an off-diagonal entry, not the last one.
        let shear = Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        let e = NotARotation::check(&shear).unwrap_err();
        assert!((e.orthogonality_error() - 0.1).abs() < 1e-15, "{e}");
        assert_eq!(e.determinant(), 1.0);
        let tilted = nalgebra::Rotation3::from_euler_angles(0.1f32, -0.2, 0.3);
        assert!(NotARotation::check(tilted.matrix()).is_ok());
        let just_off = Matrix3::<f64>::identity() * (1.0 + 0.4e-8);
        assert!(NotARotation::check(&just_off).is_ok());
        let past = Matrix3::<f64>::identity() * (1.0 + 1e-8);
        assert!(NotARotation::check(&past).is_err());
    }

    #[test]
    fn message_says_which_condition_holds() {
        let spec = |s: &str| s.parse::<Spec>().unwrap();
        let e = Singularity::new(spec("3-2-1 body"), 6.123e-17f64);
        assert_eq!(e.spec(), spec("body 3-2-1"));
        assert_eq!(e.sequence(), "body 3-2-1");
        assert_eq!(e.condition(), "cos θ2 = 0");
        assert_eq!(e.factor(), SingularFactor::CosTheta2);
        assert_eq!(e.value(), 6.123e-17);
        assert_eq!(
            e.to_string(),
            "body 3-2-1 is singular here: cos θ2 = 0 (cos θ2 = 6.123e-17, below the threshold 1.4901161193847656e-8)"
        );
        let e32 = Singularity::new(spec("3-1-3 body"), 1e-5f32);
        assert_eq!(e32.factor(), SingularFactor::SinTheta2);
        assert_eq!(core::mem::size_of::<Singularity>(), 24);
        let result = core::mem::size_of::<Result<nalgebra::Vector3<f64>, Singularity>>();
        assert_eq!(result, 32, "the Result of a rate map");
        assert!(
            e32.to_string().contains("sin θ2 = 0 (sin θ2 = 9.99"),
            "{e32}"
        );
        assert_eq!(e32.threshold(), f64::from(f32::EPSILON.sqrt()));
    }
}
