//! [`Sequence`]: the 24 sequences as one enum, for programs that pick the
//! sequence at run time (from a configuration file, say). Each method matches
//! on the variant and calls the generated type, so the numbers are exactly
//! those of the static types.

use crate::batch::Lanes;
use crate::sequences::*;
use crate::{Frame, NotARotation, RotationSequence, SingularFactor};
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;
use core::str::FromStr;
use kinematics_spec::{ParseSpecError, Problem, Spec};
use nalgebra::{Isometry3, Matrix3, RealField, Rotation3, UnitQuaternion, Vector3};

macro_rules! dispatch {
    ($($name:ident),* $(,)?) => {
        /// One of the 24 rotation sequences, chosen at run time.
        ///
        /// ```
        /// use kinematics::{Sequence, nalgebra::Vector3};
        /// let s: Sequence = "zyx intrinsic".parse().unwrap();
        /// assert_eq!(s, Sequence::Body321);
        /// assert_eq!(s.to_string(), "body 3-2-1");
        /// let r = s.base_to_body(&Vector3::new(0.3, -0.2, 0.1));
        /// assert_eq!(r, kinematics::sequences::Body321.base_to_body(&Vector3::new(0.3, -0.2, 0.1)));
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum Sequence {
            $(
                #[doc = concat!("[`", stringify!($name), "`](crate::sequences::", stringify!($name), ").")]
                $name,
            )*
        }

        impl Sequence {
            /// All 24: the 12 body-fixed patterns, then the 12 space-fixed ones.
            pub const ALL: [Sequence; 24] = [$(Sequence::$name),*];

            /// The sequence in words, e.g. `"body 3-2-1"`.
            pub fn name(self) -> &'static str {
                match self { $(Sequence::$name => $name::NAME),* }
            }

            /// The axes, 1-based, in order of application.
            pub fn axes(self) -> [u8; 3] {
                match self { $(Sequence::$name => $name::AXES),* }
            }

            /// Body-fixed or space-fixed.
            pub fn frame(self) -> Frame {
                match self { $(Sequence::$name => $name::FRAME),* }
            }

            /// Where the rate maps are singular: `"cos θ2 = 0"` or `"sin θ2 = 0"`.
            pub fn singularity(self) -> &'static str {
                match self { $(Sequence::$name => $name::SINGULARITY),* }
            }

            /// The factor the rate maps divide by: sin θ2 for symmetric
            /// sequences, cos θ2 for the others.
            pub fn singular_factor(self) -> SingularFactor {
                match self { $(Sequence::$name => $name::SINGULAR_FACTOR),* }
            }

            /// Every formula, as a textbook table.
            pub fn formulas(self) -> &'static str {
                match self { $(Sequence::$name => $name::FORMULAS),* }
            }

            /// The angles of a base-to-body matrix `[R]`; θ3 = 0 at gimbal lock.
            pub fn angles_from_base_to_body<T: RealField + Copy>(self, r: &Matrix3<T>) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_base_to_body(r)),* }
            }

            /// The angles of a body-to-base rotation.
            pub fn angles_from_body_to_base<T: RealField + Copy>(self, rotation: &Rotation3<T>) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_body_to_base(rotation)),* }
            }

            /// The angles of `[R]`, or [`NotARotation`].
            pub fn try_angles_from_base_to_body<T: RealField + Copy>(
                self,
                r: &Matrix3<T>,
            ) -> Result<Vector3<T>, NotARotation> {
                match self { $(Sequence::$name => $name.try_angles_from_base_to_body(r)),* }
            }

            /// The angles of a body-to-base unit quaternion.
            pub fn angles_from_quaternion<T: RealField + Copy>(self, q: &UnitQuaternion<T>) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_quaternion(q)),* }
            }

            /// The angles of `[R]` nearest `previous`; see
            /// [`RotationSequence::angles_from_base_to_body_near`](crate::RotationSequence::angles_from_base_to_body_near).
            pub fn angles_from_base_to_body_near<T: RealField + Copy>(
                self,
                r: &Matrix3<T>,
                previous: &Vector3<T>,
            ) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_base_to_body_near(r, previous)),* }
            }

            /// The angles of a body-to-base rotation nearest `previous`.
            pub fn angles_from_body_to_base_near<T: RealField + Copy>(
                self,
                rotation: &Rotation3<T>,
                previous: &Vector3<T>,
            ) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_body_to_base_near(rotation, previous)),* }
            }

            /// The angles of a body-to-base unit quaternion nearest `previous`.
            pub fn angles_from_quaternion_near<T: RealField + Copy>(
                self,
                q: &UnitQuaternion<T>,
                previous: &Vector3<T>,
            ) -> Vector3<T> {
                match self { $(Sequence::$name => $name.angles_from_quaternion_near(q, previous)),* }
            }

            /// The angles of a series of base-to-body matrices, each nearest the one before.
            pub fn angles_from_base_to_body_series<T: RealField + Copy>(
                self,
                rs: &[Matrix3<T>],
                start: Option<&Vector3<T>>,
            ) -> Vec<Vector3<T>> {
                match self { $(Sequence::$name => $name.angles_from_base_to_body_series(rs, start)),* }
            }

            /// The angles of a series of body-to-base rotations, each nearest the one before.
            pub fn angles_from_body_to_base_series<T: RealField + Copy>(
                self,
                rotations: &[Rotation3<T>],
                start: Option<&Vector3<T>>,
            ) -> Vec<Vector3<T>> {
                match self { $(Sequence::$name => $name.angles_from_body_to_base_series(rotations, start)),* }
            }

            /// The angles of a series of body-to-base quaternions, each nearest the one before.
            pub fn angles_from_quaternion_series<T: RealField + Copy>(
                self,
                qs: &[UnitQuaternion<T>],
                start: Option<&Vector3<T>>,
            ) -> Vec<Vector3<T>> {
                match self { $(Sequence::$name => $name.angles_from_quaternion_series(qs, start)),* }
            }

            /// The angles of every base-to-body matrix, in SIMD lanes.
            ///
            /// # Panics
            /// If `rs` and `out` differ in length.
            pub fn angles_from_base_to_body_batch<T: Lanes>(self, rs: &[Matrix3<T>], out: &mut [Vector3<T>]) {
                match self { $(Sequence::$name => $name.angles_from_base_to_body_batch(rs, out)),* }
            }

            /// The angles of every body-to-base rotation, in SIMD lanes.
            ///
            /// # Panics
            /// If `rotations` and `out` differ in length.
            pub fn angles_from_body_to_base_batch<T: Lanes>(self, rotations: &[Rotation3<T>], out: &mut [Vector3<T>]) {
                match self { $(Sequence::$name => $name.angles_from_body_to_base_batch(rotations, out)),* }
            }

            /// Whether the rate maps are singular at these angles.
            pub fn is_singular<T: RealField + Copy>(self, angles: &Vector3<T>) -> bool {
                match self { $(Sequence::$name => $name.is_singular(angles)),* }
            }

            /// The body-to-base rigid transform with the body origin at `origin`.
            pub fn transform<T: RealField + Copy>(self, angles: &Vector3<T>, origin: &Vector3<T>) -> Isometry3<T> {
                match self { $(Sequence::$name => $name.transform(angles, origin)),* }
            }
        }
    };
}

// Every quantity of the descriptor table, dispatched on the variant with
// its `_batch` and `_columns` forms.
impl Sequence {
    kinematics_macros::__quantities!(dispatch);
}

dispatch!(
    Body123, Body132, Body213, Body231, Body312, Body321, Body121, Body131, Body212, Body232,
    Body313, Body323, Space123, Space132, Space213, Space231, Space312, Space321, Space121,
    Space131, Space212, Space232, Space313, Space323,
);

impl Sequence {
    /// The same rotation as the other kind of sequence: space A-B-C is body
    /// C-B-A with the angles reversed, and the other way round.
    pub fn mirror(self) -> Sequence {
        let [a, b, c] = self.axes();
        Sequence::find([c, b, a], self.frame().other())
            .expect("the mirror of a valid sequence is valid")
    }

    /// The angles of sequence `to` that give the same orientation as
    /// `angles` of sequence `from`: the usual way to leave a sequence near its
    /// singularity for one that is regular there (reference 002 describes the
    /// practice). It goes through the closed-form quaternion and reads the
    /// angles straight from it, so the ranges and the gimbal-lock convention
    /// are those of `angles_from_quaternion`.
    ///
    /// ```
    /// use kinematics::{Sequence, nalgebra::Vector3};
    /// // Pitched up 89.9°: near the body 3-2-1 singularity, regular in body 3-1-3.
    /// let a = Vector3::new(0.3, 89.9f64.to_radians(), -0.2);
    /// let b = Sequence::convert(Sequence::Body321, &a, Sequence::Body313);
    /// assert!(!Sequence::Body313.is_singular(&b));
    /// let (ra, rb) = (Sequence::Body321.body_to_base(&a), Sequence::Body313.body_to_base(&b));
    /// assert!((ra.matrix() - rb.matrix()).norm() < 1e-14);
    /// ```
    pub fn convert<T: RealField + Copy>(
        from: Sequence,
        angles: &Vector3<T>,
        to: Sequence,
    ) -> Vector3<T> {
        to.angles_from_quaternion(&from.quaternion(angles))
    }

    fn find(axes: [u8; 3], frame: Frame) -> Option<Sequence> {
        Sequence::ALL
            .into_iter()
            .find(|s| s.axes() == axes && s.frame() == frame)
    }
}

/// `"body 3-2-1"`, the same as [`RotationSequence::NAME`](crate::RotationSequence::NAME).
impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a string is not a sequence: the [`spec::Problem`](crate::spec::Problem),
/// where it is, and the input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseSequenceError {
    error: ParseSpecError,
    input: String,
}

impl ParseSequenceError {
    /// What is wrong, as `seq!` and the CLI would say it.
    pub fn problem(&self) -> &Problem {
        self.error.problem()
    }

    /// The byte range of the offending word in the input (empty at its end
    /// when something is missing).
    pub fn range(&self) -> core::ops::Range<usize> {
        self.error.range()
    }
}

impl fmt::Display for ParseSequenceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (in `{}`)", self.error, self.input)
    }
}

impl core::error::Error for ParseSequenceError {}

/// Reads the language `seq!` reads ([`crate::spec`]): axes and frame in either
/// order, the comma optional, letters in any case: `"3-2-1 body"`,
/// `"zyx intrinsic"`, `"ZYX, extrinsic"`, `"space 1-2-3"`, `"313 Body"`.
impl FromStr for Sequence {
    type Err = ParseSequenceError;

    fn from_str(s: &str) -> Result<Sequence, ParseSequenceError> {
        let spec: Spec = s.parse().map_err(|error| ParseSequenceError {
            error,
            input: s.into(),
        })?;
        Ok(Sequence::find(spec.axes(), spec.frame()).expect("every valid spec is listed"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn names_round_trip() {
        for s in Sequence::ALL {
            assert_eq!(s.to_string().parse::<Sequence>(), Ok(s));
            assert_eq!(s.mirror().mirror(), s);
        }
        let mut names: Vec<_> = Sequence::ALL.iter().map(|s| s.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 24);
    }

    #[test]
    fn accepts_every_spelling() {
        for (text, s) in [
            ("3-2-1 body", Sequence::Body321),
            ("zyx body", Sequence::Body321),
            ("ZYX intrinsic", Sequence::Body321),
            ("z-y-x, extrinsic", Sequence::Space321),
            ("space 1-2-3", Sequence::Space123),
            ("313 Body", Sequence::Body313),
        ] {
            assert_eq!(text.parse::<Sequence>(), Ok(s), "{text}");
        }
    }

    #[test]
    fn refuses_with_a_reason() {
        let err = |s: &str| s.parse::<Sequence>().unwrap_err().to_string();
        assert!(err("3-3-1 body").contains("different axes"));
        assert!(err("3-2-4 body").contains("axis must be 1, 2 or 3"));
        assert!(err("3-2 body").contains("three axes"));
        assert!(err("3-2-1 sideways").starts_with("unknown frame `sideways`"));
        assert!(err("3-2-1 sideways").ends_with("(in `3-2-1 sideways`)"));
        assert!(err("").starts_with("expected a rotation sequence"));
        assert!(err("3-2-1 body extra").starts_with("unexpected `extra`"));
        let e = "3-2-1 sideways".parse::<Sequence>().unwrap_err();
        assert_eq!(e.range(), 6..14);
        assert!(matches!(e.problem(), Problem::UnknownFrame { .. }));
    }

    #[test]
    fn the_singular_factor_follows_the_axes() {
        for s in Sequence::ALL {
            let [a, _, c] = s.axes();
            let want = if a == c {
                SingularFactor::SinTheta2
            } else {
                SingularFactor::CosTheta2
            };
            assert_eq!(s.singular_factor(), want, "{s}");
            assert_eq!(s.singularity(), want.condition());
        }
    }
}
