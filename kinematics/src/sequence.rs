//! [`Sequence`] as a value: the 24 sequences as one enum, a view of the
//! [`Spec`] of each (its variants are [`Spec::ALL`] in order), with the
//! language that names them. This module sits low in the crate, below the
//! trait and the generated types, so that the errors, batches and
//! propagators can name a sequence without reaching up to the methods
//! (`dynamic.rs` dispatches those to the generated types).

use crate::{Frame, SingularFactor};
use alloc::string::String;
use core::fmt;
use core::str::FromStr;
use kinematics_spec::{ParseSpecError, Problem, Spec};

kinematics_macros::__runtime!(variants);

/// A `Sequence` is a view of a [`Spec`]: its variants are [`Spec::ALL`] in
/// order, and every fact of the sequence (axes, frame, symmetry, singular
/// factor, mirror) is the spec's.
impl Sequence {
    /// The spec this sequence is: its axes and frame.
    ///
    /// ```
    /// use kinematics::{Sequence, spec::Spec};
    /// let s: Spec = "zyx intrinsic".parse().unwrap();
    /// assert_eq!(Sequence::from(s), Sequence::Body321);
    /// assert_eq!(Sequence::Body321.spec(), s);
    /// ```
    pub const fn spec(self) -> Spec {
        Spec::ALL[self as usize]
    }

    /// The sequence in words, e.g. `"body 3-2-1"`.
    pub const fn name(self) -> &'static str {
        self.spec().name()
    }

    /// The axes, 1-based, in order of application.
    pub const fn axes(self) -> [u8; 3] {
        self.spec().axes()
    }

    /// Body-fixed or space-fixed.
    pub const fn frame(self) -> Frame {
        self.spec().frame()
    }

    /// Where the rate maps are singular: `"cos θ2 = 0"` or `"sin θ2 = 0"`.
    pub const fn singularity(self) -> &'static str {
        self.singular_factor().condition()
    }

    /// The factor the rate maps divide by: sin θ2 for symmetric
    /// sequences, cos θ2 for the others.
    pub const fn singular_factor(self) -> SingularFactor {
        self.spec().singular_factor()
    }

    /// The same rotation as the other kind of sequence: space A-B-C is body
    /// C-B-A with the angles reversed, and the other way round.
    pub const fn mirror(self) -> Sequence {
        Sequence::ALL[self.spec().mirror().index()]
    }

    /// The sequence of a SciPy `Rotation.from_euler` string, by SciPy's case
    /// rule: uppercase intrinsic (body), lowercase extrinsic (space), mixed
    /// case refused. The angles go in the same order.
    ///
    /// ```
    /// use kinematics::Sequence;
    /// assert_eq!(Sequence::from_scipy("ZYX").unwrap(), Sequence::Body321);
    /// assert_eq!(Sequence::from_scipy("xyz").unwrap(), Sequence::Space123);
    /// // The crate's own language reads "ZYX" only with a frame, and says so.
    /// let e = "ZYX".parse::<Sequence>().unwrap_err();
    /// assert!(e.to_string().contains("use `Sequence::from_scipy(\"ZYX\")`"), "{e}");
    /// ```
    ///
    /// # Errors
    /// A string that is not three axis letters of one case, or that repeats
    /// an axis twice in a row.
    pub fn from_scipy(s: &str) -> Result<Sequence, ParseSequenceError> {
        Spec::from_scipy(s)
            .map(Sequence::from)
            .map_err(|error| ParseSequenceError {
                error,
                input: s.into(),
            })
    }

    /// The sequence of a transforms3d axes string: `s…` static axes (space),
    /// `r…` rotating axes (body); `euler2mat(ai, aj, ak, axes="rzyx")` is
    /// `Body321.body_to_base(&Vector3::new(ai, aj, ak))`.
    ///
    /// ```
    /// use kinematics::Sequence;
    /// assert_eq!(Sequence::from_transforms3d("rzyx").unwrap(), Sequence::Body321);
    /// assert_eq!(Sequence::from_transforms3d("sxyz").unwrap(), Sequence::Space123);
    /// assert!("rzyx".parse::<Sequence>().unwrap_err().to_string().contains("from_transforms3d"));
    /// ```
    ///
    /// # Errors
    /// A string that is not `s` or `r` and three axis letters, or that
    /// repeats an axis twice in a row.
    pub fn from_transforms3d(s: &str) -> Result<Sequence, ParseSequenceError> {
        Spec::from_transforms3d(s)
            .map(Sequence::from)
            .map_err(|error| ParseSequenceError {
                error,
                input: s.into(),
            })
    }
}

/// glam's Euler orders: `EulerRot::ABC` is body A-B-C, `EulerRot::ABCEx`
/// space A-B-C, the angles in the same order (`Mat3::from_euler(order, a, b,
/// c)` is `body_to_base` of `(a, b, c)`). With the `glam` feature.
#[cfg(feature = "glam")]
impl From<glam::EulerRot> for Sequence {
    fn from(order: glam::EulerRot) -> Sequence {
        use glam::EulerRot as E;
        let (axes, body) = match order {
            E::ZYX => ("zyx", true),
            E::ZXY => ("zxy", true),
            E::YXZ => ("yxz", true),
            E::YZX => ("yzx", true),
            E::XYZ => ("xyz", true),
            E::XZY => ("xzy", true),
            E::ZYZ => ("zyz", true),
            E::ZXZ => ("zxz", true),
            E::YXY => ("yxy", true),
            E::YZY => ("yzy", true),
            E::XYX => ("xyx", true),
            E::XZX => ("xzx", true),
            E::ZYXEx => ("zyx", false),
            E::ZXYEx => ("zxy", false),
            E::YXZEx => ("yxz", false),
            E::YZXEx => ("yzx", false),
            E::XYZEx => ("xyz", false),
            E::XZYEx => ("xzy", false),
            E::ZYZEx => ("zyz", false),
            E::ZXZEx => ("zxz", false),
            E::YXYEx => ("yxy", false),
            E::YZYEx => ("yzy", false),
            E::XYXEx => ("xyx", false),
            E::XZXEx => ("xzx", false),
        };
        let prefix = if body { 'r' } else { 's' };
        let word = alloc::format!("{prefix}{axes}");
        Sequence::from_transforms3d(&word).expect("glam's 24 orders are the 24 sequences")
    }
}

/// The variant of a spec.
impl From<Spec> for Sequence {
    fn from(spec: Spec) -> Sequence {
        Sequence::ALL[spec.index()]
    }
}

/// The spec of a variant.
impl From<Sequence> for Spec {
    fn from(s: Sequence) -> Spec {
        s.spec()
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
        Ok(spec.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;
    use alloc::vec::Vec;

    /// The variants are listed in the order of `Spec::ALL`: each one's
    /// spec is that of the generated type it dispatches to.
    #[test]
    fn each_variant_is_its_types_spec() {
        for (i, s) in Sequence::ALL.into_iter().enumerate() {
            assert_eq!(s as usize, i);
            assert_eq!(Sequence::from(s.spec()), s);
            assert!(
                s.formulas().starts_with(&alloc::format!("{}:", s.spec())),
                "{s:?}"
            );
            assert_eq!(alloc::format!("{s:?}"), s.spec().type_name());
        }
    }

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
