//! What a rotation sequence is, independent of how it was written: three axes
//! and whether they are body-fixed or space-fixed. This is the validated form
//! every later stage takes; [`crate::input`] produces it from tokens.

use std::fmt;

/// Whether the rotations are about axes fixed in the moving body or in space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Frame {
    /// Body-fixed (intrinsic): θ1 about axis A of the base frame, θ2 about axis B
    /// of the once-rotated frame, θ3 about axis C of the twice-rotated frame.
    Body,
    /// Space-fixed (extrinsic): θ1, θ2, θ3 about base axes A, B, C in turn.
    Space,
}

impl Frame {
    /// `"body"` or `"space"`.
    pub fn name(self) -> &'static str {
        match self {
            Frame::Body => "body",
            Frame::Space => "space",
        }
    }
}

/// A validated rotation sequence: axes are 1, 2, 3 (x, y, z) and no two
/// consecutive axes are equal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Sequence {
    axes: [u8; 3],
    frame: Frame,
}

/// Why [`Sequence::new`] refused its axes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SequenceError {
    /// An axis outside 1..=3; carries its position (0-based) and value.
    AxisOutOfRange { position: usize, axis: u8 },
    /// Two consecutive rotations about the same axis; carries the position
    /// (0-based) of the second.
    RepeatedAxis { position: usize, axis: u8 },
}

impl fmt::Display for SequenceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SequenceError::AxisOutOfRange { axis, .. } => {
                write!(f, "axis must be 1, 2 or 3 (or x, y, z), not {axis}")
            }
            SequenceError::RepeatedAxis { axis, .. } => write!(
                f,
                "consecutive rotations must use different axes: this one repeats axis {axis}"
            ),
        }
    }
}

impl std::error::Error for SequenceError {}

impl Sequence {
    /// The 12 axis patterns: 6 asymmetric (Tait–Bryan), then 6 symmetric
    /// (proper Euler).
    pub const PATTERNS: [[u8; 3]; 12] = [
        [1, 2, 3],
        [1, 3, 2],
        [2, 1, 3],
        [2, 3, 1],
        [3, 1, 2],
        [3, 2, 1],
        [1, 2, 1],
        [1, 3, 1],
        [2, 1, 2],
        [2, 3, 2],
        [3, 1, 3],
        [3, 2, 3],
    ];

    /// Checks the axes and builds the sequence.
    ///
    /// ```
    /// use kinematics_gen::{Frame, Sequence};
    /// let s = Sequence::new([3, 2, 1], Frame::Body).unwrap();
    /// assert_eq!(s.to_string(), "body 3-2-1");
    /// assert!(Sequence::new([3, 3, 1], Frame::Body).is_err());
    /// ```
    pub fn new(axes: [u8; 3], frame: Frame) -> Result<Sequence, SequenceError> {
        for (position, &axis) in axes.iter().enumerate() {
            if !(1..=3).contains(&axis) {
                return Err(SequenceError::AxisOutOfRange { position, axis });
            }
            if position > 0 && axes[position - 1] == axis {
                return Err(SequenceError::RepeatedAxis { position, axis });
            }
        }
        Ok(Sequence { axes, frame })
    }

    /// All 24 sequences: the 12 patterns body-fixed, then space-fixed.
    pub fn all() -> impl Iterator<Item = Sequence> {
        [Frame::Body, Frame::Space].into_iter().flat_map(|frame| {
            Sequence::PATTERNS
                .into_iter()
                .map(move |axes| Sequence { axes, frame })
        })
    }

    /// The axes, 1-based, in order of application.
    pub fn axes(&self) -> [u8; 3] {
        self.axes
    }

    /// Body- or space-fixed.
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// Whether the first and last axes coincide (proper Euler angles, such as
    /// 3-1-3); such sequences are singular where sin θ2 = 0, the others where
    /// cos θ2 = 0.
    pub fn is_symmetric(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The condition under which the rate maps are singular, e.g. `"cos θ2 = 0"`.
    pub fn singularity(&self) -> &'static str {
        if self.is_symmetric() {
            "sin θ2 = 0"
        } else {
            "cos θ2 = 0"
        }
    }

    /// The type name the runtime crate gives this sequence, e.g. `Body321`.
    pub fn type_name(&self) -> String {
        let [a, b, c] = self.axes;
        let frame = match self.frame {
            Frame::Body => "Body",
            Frame::Space => "Space",
        };
        format!("{frame}{a}{b}{c}")
    }

    /// The same rotation as the other kind of sequence: space A-B-C is body
    /// C-B-A with the angles reversed, and the other way round.
    pub fn mirror(&self) -> Sequence {
        let [a, b, c] = self.axes;
        let frame = match self.frame {
            Frame::Body => Frame::Space,
            Frame::Space => Frame::Body,
        };
        Sequence {
            axes: [c, b, a],
            frame,
        }
    }
}

/// `"body 3-2-1"`.
impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes;
        write!(f, "{} {a}-{b}-{c}", self.frame.name())
    }
}

/// The `seq!` form of a written spec: `"3-2-1 body"` and `"body 3-2-1"`
/// become `"3-2-1, body"`; anything else is returned as written, to be
/// reported by the parser.
pub fn canonical_spec(s: &str) -> String {
    let words: Vec<&str> = s
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|w| !w.is_empty())
        .collect();
    let is_frame = |w: &str| ["body", "intrinsic", "space", "extrinsic"].contains(&w);
    match words[..] {
        [frame, axes] if is_frame(frame) && !is_frame(axes) => format!("{axes}, {frame}"),
        [axes, frame] => format!("{axes}, {frame}"),
        _ => words.join(" "),
    }
}

/// Reads `"3-2-1 body"`, `"zyx, intrinsic"`, `"XYZ space"` or `"body 3-2-1"`:
/// the `seq!` grammar with the comma optional and the frame on either side.
impl std::str::FromStr for Sequence {
    type Err = syn::Error;

    fn from_str(s: &str) -> Result<Sequence, syn::Error> {
        let input: crate::SeqInput = syn::parse_str(&canonical_spec(s))?;
        crate::valid::check(&input)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_has_24_distinct_valid_sequences() {
        let all: Vec<_> = Sequence::all().collect();
        assert_eq!(all.len(), 24);
        let mut names: Vec<_> = all.iter().map(|s| s.type_name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 24);
        assert_eq!(all.iter().filter(|s| s.is_symmetric()).count(), 12);
        for s in all {
            assert_eq!(Sequence::new(s.axes(), s.frame()), Ok(s));
            assert_eq!(s.mirror().mirror(), s);
        }
    }

    #[test]
    fn errors_locate_the_axis() {
        assert_eq!(
            Sequence::new([1, 4, 2], Frame::Space),
            Err(SequenceError::AxisOutOfRange {
                position: 1,
                axis: 4
            })
        );
        assert_eq!(
            Sequence::new([1, 2, 2], Frame::Body),
            Err(SequenceError::RepeatedAxis {
                position: 2,
                axis: 2
            })
        );
        assert_eq!(
            Sequence::new([0, 2, 1], Frame::Body)
                .unwrap_err()
                .to_string(),
            "axis must be 1, 2 or 3 (or x, y, z), not 0"
        );
    }

    #[test]
    fn parses_written_specs() {
        for (text, name) in [
            ("3-2-1 body", "body 3-2-1"),
            ("zyx intrinsic", "body 3-2-1"),
            ("ZYX, extrinsic", "space 3-2-1"),
            ("  x-y-x   space ", "space 1-2-1"),
            ("3-1-3,body", "body 3-1-3"),
            ("space 1-2-3", "space 1-2-3"),
        ] {
            assert_eq!(
                text.parse::<Sequence>().unwrap().to_string(),
                name,
                "{text}"
            );
        }
        for bad in ["3-3-1 body", "3-2-1", "3-2-1 bdy", "", "3-2-1 body body"] {
            assert!(bad.parse::<Sequence>().is_err(), "{bad}");
        }
    }

    #[test]
    fn singularity_follows_symmetry() {
        let body = |axes| Sequence::new(axes, Frame::Body).unwrap();
        assert_eq!(body([3, 1, 3]).singularity(), "sin θ2 = 0");
        assert_eq!(body([3, 2, 1]).singularity(), "cos θ2 = 0");
        assert_eq!(body([3, 2, 1]).mirror().to_string(), "space 1-2-3");
    }
}
