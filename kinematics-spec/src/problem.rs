//! Every way a spec can be wrong, and its message: the one set of wordings
//! the macro, the CLI and the runtime parser all show.

use alloc::string::String;
use core::fmt;

use crate::Frame;

/// What is wrong with a spec. [`fmt::Display`] gives the message.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Problem {
    /// Nothing was written.
    Empty,
    /// Where the axes belong stands something else (`found`), or nothing.
    ExpectedAxes { found: Option<String> },
    /// After a dash, no axis.
    ExpectedAxis { found: Option<String> },
    /// Dashed axes stop short: `found` axes, then no dash.
    MissingDash { found: usize },
    /// A fourth axis, or a dash after the third.
    TooManyAxes,
    /// One word holds neither one axis nor three.
    AxisCount { word: String, count: usize },
    /// A number with letters after it (`3u8`, `1body`): not an axis.
    Suffixed { word: String },
    /// Between dashes stands a word of several characters.
    NotOneAxis { word: String },
    /// A character that is no axis; `letter` says whether a letter was
    /// written, `suggestion` lists the valid specs that differ only there.
    BadAxis {
        letter: bool,
        suggestion: Option<String>,
    },
    /// Digits and letters in one spec (`3-y-1`).
    MixedAxes,
    /// Dashes between some axes only (`32-1`).
    MixedSeparators,
    /// An axis outside 1..=3, from [`Spec::new`](crate::Spec::new); the
    /// position is 0-based.
    AxisOutOfRange { position: usize, axis: u8 },
    /// Two consecutive rotations about the same axis; the position (0-based)
    /// is that of the second.
    RepeatedAxis { position: usize, axis: u8 },
    /// The axes are not followed by a frame.
    MissingFrame,
    /// Where the frame belongs stands something that is not a word.
    ExpectedFrame { found: String },
    /// A word that is not a frame, with the frame word it is closest to.
    UnknownFrame {
        word: String,
        suggestion: Option<&'static str>,
    },
    /// Something after the complete spec (other than one trailing comma).
    Trailing { found: String },
    /// Three axis letters with no frame, which SciPy reads by their case
    /// (uppercase intrinsic, lowercase extrinsic): `intrinsic` says which.
    ScipyAxes { axes: String, intrinsic: bool },
    /// A transforms3d axes string (`rzyx`, `sxyz`): `rotating` for `r`.
    Transforms3dAxes { word: String, rotating: bool },
    /// Not a SciPy sequence string ([`Spec::from_scipy`](crate::Spec::from_scipy)).
    NotScipy { word: String },
    /// Not a transforms3d axes string
    /// ([`Spec::from_transforms3d`](crate::Spec::from_transforms3d)).
    NotTransforms3d { word: String },
}

/// The frame words and what may stand in their place, from
/// [`Frame::words`]: "`body` (or `intrinsic`) or `space` (or `extrinsic`)".
struct Frames;

impl fmt::Display for Frames {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, frame) in Frame::ALL.into_iter().enumerate() {
            if i > 0 {
                f.write_str(" or ")?;
            }
            for (j, word) in frame.words().iter().enumerate() {
                match j {
                    0 => write!(f, "`{word}`")?,
                    _ => write!(f, " (or `{word}`)")?,
                }
            }
        }
        Ok(())
    }
}
const FRAMES: Frames = Frames;

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let axis = |f: &mut fmt::Formatter<'_>, letter: bool| {
            f.write_str(if letter {
                "axis must be x, y or z (or 1, 2, 3)"
            } else {
                "axis must be 1, 2 or 3 (or x, y, z)"
            })
        };
        let found = |f: &mut fmt::Formatter<'_>, found: &Option<String>| match found.as_deref() {
            Some("\"") => f.write_str(", found a quote: write the spec without quotes"),
            Some(t) => write!(f, ", found `{t}`"),
            None => Ok(()),
        };
        match self {
            Problem::Empty => f.write_str(
                "expected a rotation sequence: three axes and a frame, such as `3-2-1, body` or `zyx space`",
            ),
            Problem::ExpectedAxes { found: what } => {
                f.write_str("expected three axes, such as `3-2-1` or `zyx`")?;
                found(f, what)
            }
            Problem::ExpectedAxis { found: what } => {
                f.write_str("expected an axis: 1, 2 or 3 (or x, y, z)")?;
                found(f, what)
            }
            Problem::MissingDash { found } => write!(
                f,
                "expected `-` and another axis: a rotation sequence has three axes, found {found}"
            ),
            Problem::TooManyAxes => f.write_str("a rotation sequence has exactly three axes"),
            Problem::AxisCount { word, count } => write!(
                f,
                "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `{word}` has {count} characters"
            ),
            Problem::Suffixed { word } => write!(
                f,
                "an axis is a plain digit 1, 2 or 3, without a suffix: not `{word}`"
            ),
            Problem::NotOneAxis { word } => write!(
                f,
                "each axis between dashes is one digit or letter, not `{word}`"
            ),
            Problem::BadAxis { letter, suggestion } => {
                axis(f, *letter)?;
                match suggestion {
                    Some(s) => write!(f, "; did you mean {s}?"),
                    None => Ok(()),
                }
            }
            Problem::MixedAxes => f.write_str(
                "write the axes all as digits (`3-2-1`) or all as letters (`z-y-x`), not mixed",
            ),
            Problem::MixedSeparators => f.write_str(
                "write a dash between every two axes (`3-2-1`) or none (`321`), not between some",
            ),
            Problem::AxisOutOfRange { axis: a, .. } => {
                axis(f, false)?;
                write!(f, ", not {a}")
            }
            Problem::RepeatedAxis { axis, .. } => write!(
                f,
                "consecutive rotations must use different axes: this rotates twice about axis {axis}"
            ),
            Problem::MissingFrame => write!(f, "expected a frame after the axes: {FRAMES}"),
            Problem::ExpectedFrame { found: what } => {
                write!(f, "expected {FRAMES}")?;
                found(f, &Some(what.clone()))
            }
            Problem::UnknownFrame { word, suggestion } => {
                write!(f, "unknown frame `{word}`: expected {FRAMES}")?;
                match suggestion {
                    Some(s) => write!(f, "; did you mean `{s}`?"),
                    None => Ok(()),
                }
            }
            Problem::Trailing { found } => write!(
                f,
                "unexpected `{found}`: the axes and the frame are complete; only a `,` may follow them"
            ),
            Problem::ScipyAxes { axes, intrinsic } => {
                let (word, case) = if *intrinsic {
                    ("intrinsic", "uppercase")
                } else {
                    ("extrinsic", "lowercase")
                };
                write!(
                    f,
                    "expected a frame after the axes: {FRAMES}; SciPy reads {case} `{axes}` as \
                     {word}: write `{axes} {word}`, or use `Sequence::from_scipy(\"{axes}\")`"
                )
            }
            Problem::Transforms3dAxes { word, rotating } => {
                let (kind, frame) = if *rotating {
                    ("rotating", "body")
                } else {
                    ("static", "space")
                };
                write!(
                    f,
                    "`{word}` is a transforms3d axes string ({kind} axes): write `{} {frame}`, or \
                     use `Sequence::from_transforms3d(\"{word}\")`",
                    &word[1..]
                )
            }
            Problem::NotScipy { word } => write!(
                f,
                "a SciPy sequence is three axis letters, all uppercase (intrinsic: body) or all \
                 lowercase (extrinsic: space), such as `ZYX` or `xyz`: not `{word}`"
            ),
            Problem::NotTransforms3d { word } => write!(
                f,
                "a transforms3d axes string is `s` (static axes: space) or `r` (rotating axes: \
                 body) and three of x, y, z, such as `sxyz` or `rzyx`: not `{word}`"
            ),
        }
    }
}

impl core::error::Error for Problem {}
