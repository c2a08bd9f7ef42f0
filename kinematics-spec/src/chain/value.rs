//! The value of one factor: at most one joint variable, named lengths, and a
//! constant, kept apart so that constants in degrees stay exact.

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

/// A use of a joint variable: which one, and whether negated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct JointRef {
    /// The joint, 0-based: `q1` is 0.
    pub index: usize,
    /// Whether the factor moves by `-q` rather than `q`.
    pub negated: bool,
}

/// A constant as written: the part in degrees apart from the rest (radians
/// for an angle, the length unit for a translation), so that `90°` is
/// recognised as a quarter turn and its cosine is exactly 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Constant {
    /// The sum of the terms written without a unit (or with `rad`).
    pub plain: f64,
    /// The sum of the terms written in degrees.
    pub degrees: f64,
}

impl Constant {
    /// Whether both parts are zero.
    pub fn is_zero(&self) -> bool {
        self.plain == 0.0 && self.degrees == 0.0
    }

    /// The angle in radians (or, for a translation, the length).
    pub fn radians(&self) -> f64 {
        self.plain + self.degrees * (core::f64::consts::PI / 180.0)
    }

    /// `(sin, cos)` of the angle when it is a whole number of degrees that
    /// is a multiple of 30° or 45°, exact (to the nearest double for √2/2
    /// and √3/2); `None` for any other angle, whose sine and cosine the
    /// engine computes.
    pub fn exact_sin_cos(&self) -> Option<(f64, f64)> {
        if self.plain != 0.0 || !self.degrees.is_finite() {
            return None;
        }
        let d = self.degrees % 360.0;
        // A tiny negative remainder rounds up to 360 itself: a full turn.
        let d = if d < 0.0 { d + 360.0 } else { d };
        let d = if d >= 360.0 { 0.0 } else { d };
        // Each quadrant from its first octant: (sin, cos) of 0°, 30°, 45°, 60°.
        const H2: f64 = core::f64::consts::FRAC_1_SQRT_2;
        const H3: f64 = 0.866_025_403_784_438_6;
        let first = [
            (0.0, 0.0, 1.0),
            (30.0, 0.5, H3),
            (45.0, H2, H2),
            (60.0, H3, 0.5),
        ];
        let quadrant = (d / 90.0) as i32;
        let within = d - f64::from(quadrant) * 90.0;
        let &(_, s, c) = first.iter().find(|(a, _, _)| *a == within)?;
        Some(match quadrant {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        })
    }
}

/// The value of a factor: `±q + Σ ±dimension + constant`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Value {
    /// The joint variable, if the factor moves.
    pub joint: Option<JointRef>,
    /// Named dimensions (indices into [`Chain::dimensions`](super::Chain::dimensions)),
    /// each with whether it is subtracted.
    pub dimensions: Vec<(usize, bool)>,
    /// The constant part.
    pub constant: Constant,
}

impl Value {
    /// Whether the value is identically zero: no joint, no dimension, no
    /// constant. Such a factor is the identity.
    pub fn is_zero(&self) -> bool {
        self.joint.is_none() && self.dimensions.is_empty() && self.constant.is_zero()
    }

    /// Writes the value in the chain language, naming dimensions from `names`.
    pub(crate) fn write(&self, f: &mut fmt::Formatter<'_>, names: &[String]) -> fmt::Result {
        let mut terms: Vec<(bool, String)> = Vec::new();
        if let Some(j) = self.joint {
            terms.push((j.negated, alloc::format!("q{}", j.index + 1)));
        }
        for &(d, negated) in &self.dimensions {
            terms.push((negated, names[d].clone()));
        }
        let Constant { plain, degrees } = self.constant;
        if degrees != 0.0 {
            terms.push((degrees < 0.0, alloc::format!("{}°", degrees.abs())));
        }
        if plain != 0.0 || terms.is_empty() {
            terms.push((plain < 0.0, alloc::format!("{}", plain.abs())));
        }
        for (i, (negated, term)) in terms.iter().enumerate() {
            match (i, negated) {
                (0, true) => write!(f, "-{term}")?,
                (0, false) => f.write_str(term)?,
                (_, true) => write!(f, " - {term}")?,
                (_, false) => write!(f, " + {term}")?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(d: f64) -> Option<(f64, f64)> {
        Constant {
            plain: 0.0,
            degrees: d,
        }
        .exact_sin_cos()
    }

    #[test]
    fn a_constant_in_radians_adds_its_degrees() {
        let c = |plain, degrees| Constant { plain, degrees }.radians();
        assert_eq!(c(0.25, 0.0), 0.25);
        assert!((c(0.0, 30.0) - core::f64::consts::FRAC_PI_6).abs() < 1e-15);
        assert!((c(0.5, -90.0) - (0.5 - core::f64::consts::FRAC_PI_2)).abs() < 1e-15);
    }

    #[test]
    fn quarter_turns_and_their_kin_are_exact() {
        assert_eq!(deg(90.0), Some((1.0, 0.0)));
        assert_eq!(deg(-90.0), Some((-1.0, 0.0)));
        assert_eq!(deg(180.0), Some((0.0, -1.0)));
        assert_eq!(deg(270.0), Some((-1.0, 0.0)));
        assert_eq!(deg(450.0), Some((1.0, 0.0)));
        assert_eq!(deg(30.0), Some((0.5, 0.866_025_403_784_438_6)));
        assert_eq!(deg(-150.0), Some((-0.5, -0.866_025_403_784_438_6)));
        assert_eq!(deg(0.0), Some((0.0, 1.0)));
        // 0.3° − 0.1° − 0.2° sums to −2.8e-17°, which `% 360` and `+ 360`
        // round to a full turn: no rotation, not a quarter turn.
        assert_eq!(deg(0.3 - 0.1 - 0.2), Some((0.0, 1.0)));
        assert_eq!(deg(-1e-20), Some((0.0, 1.0)));
        assert_eq!(deg(10.0), None);
        let mixed = Constant {
            plain: 0.1,
            degrees: 90.0,
        };
        assert_eq!(mixed.exact_sin_cos(), None);
        // Each exact pair agrees with the library's sine and cosine.
        for k in -24..=24 {
            let d = f64::from(k) * 15.0;
            if let Some((s, c)) = deg(d) {
                let r = d.to_radians();
                assert!(
                    (s - r.sin()).abs() < 1e-15 && (c - r.cos()).abs() < 1e-15,
                    "{d}"
                );
            }
        }
    }
}
