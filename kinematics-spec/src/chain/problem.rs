//! Every way a chain can be wrong, and its message: one set of wordings for
//! the `chain!` macro, the CLI and the run-time parser.

use alloc::string::String;
use core::fmt;

/// What is wrong with a chain. [`fmt::Display`] gives the message.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ChainProblem {
    /// Nothing was written.
    Empty,
    /// Where a factor belongs stands something else.
    ExpectedFactor { found: String },
    /// A word that names no factor, with the name it is closest to.
    UnknownFactor {
        word: String,
        suggestion: Option<&'static str>,
    },
    /// A factor's name not followed by `(`.
    ExpectedOpen { factor: String },
    /// A value, or a DH row, not closed by `)` (or `,` in a row).
    ExpectedClose { found: Option<String> },
    /// Where a term of a value belongs stands something else.
    ExpectedTerm { found: Option<String> },
    /// A number that does not read as one (`1.2.3`).
    BadNumber { word: String },
    /// A DH parameter that is not θ, d, a or α.
    UnknownParameter {
        word: String,
        suggestion: Option<&'static str>,
    },
    /// A DH parameter given without `name =`.
    UnnamedParameter,
    /// A DH parameter given twice.
    RepeatedParameter { name: &'static str },
    /// A joint variable written `q0`, or `q` with something other than a number.
    BadJoint { word: String },
    /// Joint variables out of order or with a gap: `expected` is the next
    /// joint's number (1-based).
    JointOrder { expected: usize, found: usize },
    /// A joint variable used a second time.
    RepeatedJoint { joint: usize },
    /// Two joint variables in one value.
    TwoJoints,
    /// A unit after a length, or after a named dimension.
    UnitOnLength,
    /// A named dimension in a rotation.
    DimensionInRotation { name: String },
    /// A joint variable in a DH row's `a` or `α`.
    JointInDhLength { parameter: &'static str },
    /// Two joint variables in one DH row.
    TwoJointsInRow,
    /// A value that is not finite (`1e999`).
    NotFinite { word: String },
    /// No factor moves: a chain has at least one joint variable.
    NoJoint,
    /// A unit after a joint variable or a named length.
    UnitOnName { name: String },
    /// A word that cannot name a length: not an ASCII identifier, or a word
    /// Rust reserves (the name becomes a field of the generated type).
    BadName { word: String },
}

impl fmt::Display for ChainProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let found = |f: &mut fmt::Formatter<'_>, found: &Option<String>| match found {
            Some(t) => write!(f, ", found `{t}`"),
            None => f.write_str(", found the end"),
        };
        let suggest = |f: &mut fmt::Formatter<'_>, s: &Option<&'static str>| match s {
            Some(s) => write!(f, "; did you mean `{s}`?"),
            None => Ok(()),
        };
        match self {
            ChainProblem::Empty => f.write_str(
                "expected a chain: elementary transforms from the base to the tool, such as `Rz(q1) Tz(0.333) Rx(-90°) Rz(q2)`",
            ),
            ChainProblem::ExpectedFactor { found } => write!(
                f,
                "expected a factor: `Rx`, `Ry`, `Rz`, `Tx`, `Ty`, `Tz`, `DH` or `MDH`, found `{found}`"
            ),
            ChainProblem::UnknownFactor { word, suggestion } => {
                write!(
                    f,
                    "unknown factor `{word}`: expected `Rx`, `Ry`, `Rz`, `Tx`, `Ty`, `Tz`, `DH` or `MDH`"
                )?;
                suggest(f, suggestion)
            }
            ChainProblem::ExpectedOpen { factor } => {
                write!(f, "expected `(` after `{factor}`, then its value")
            }
            ChainProblem::ExpectedClose { found: what } => {
                f.write_str("expected `)` to close the factor")?;
                found(f, what)
            }
            ChainProblem::ExpectedTerm { found: what } => {
                f.write_str(
                    "expected a number (`0.333`, `90°`), a joint variable (`q1`) or a named dimension (`a2`)",
                )?;
                found(f, what)
            }
            ChainProblem::BadNumber { word } => write!(f, "`{word}` is not a number"),
            ChainProblem::UnknownParameter { word, suggestion } => {
                write!(
                    f,
                    "unknown DH parameter `{word}`: expected `theta` (θ), `d`, `a` or `alpha` (α)"
                )?;
                suggest(f, suggestion)
            }
            ChainProblem::UnnamedParameter => f.write_str(
                "name each DH parameter: `theta=`, `d=`, `a=` or `alpha=` (the ones left out are 0)",
            ),
            ChainProblem::RepeatedParameter { name } => {
                write!(f, "the DH parameter `{name}` is given twice")
            }
            ChainProblem::BadJoint { word } => write!(
                f,
                "`{word}` is no joint variable: joints are `q1`, `q2`, … numbered from 1"
            ),
            ChainProblem::JointOrder { expected, found } => write!(
                f,
                "joint variables are numbered q1, q2, … from the base with no gap: expected q{expected}, found q{found}"
            ),
            ChainProblem::RepeatedJoint { joint } => write!(
                f,
                "q{joint} is used twice: each joint variable moves one factor"
            ),
            ChainProblem::TwoJoints => {
                f.write_str("a factor moves with one joint variable at most")
            }
            ChainProblem::UnitOnLength => f.write_str(
                "a unit of angle on a length: `°`, `deg` and `rad` belong in rotations",
            ),
            ChainProblem::DimensionInRotation { name } => write!(
                f,
                "named dimensions are lengths: `{name}` cannot be an angle; write a rotation's constant as a number"
            ),
            ChainProblem::JointInDhLength { parameter } => write!(
                f,
                "a DH row's joint variable moves θ (a revolute joint) or d (a prismatic one), not `{parameter}`"
            ),
            ChainProblem::TwoJointsInRow => {
                f.write_str("a DH row moves with one joint variable at most")
            }
            ChainProblem::NotFinite { word } => write!(f, "`{word}` is not a finite number"),
            ChainProblem::NoJoint => f.write_str(
                "the chain has no joint variable: at least one factor moves with `q1`",
            ),
            ChainProblem::UnitOnName { name } => {
                write!(f, "`°`, `deg` and `rad` go after numbers, not after `{name}`")?;
                let joint = name.strip_prefix('q').is_some_and(|d| d.bytes().all(|b| b.is_ascii_digit()));
                f.write_str(if joint {
                    ": a joint variable is in radians (or the length unit)"
                } else {
                    ": a named dimension is a length"
                })
            }
            ChainProblem::BadName { word } => write!(
                f,
                "`{word}` cannot name a length: a named dimension is a Rust field name (ASCII letters, digits and `_`, not a keyword)"
            ),
        }
    }
}

impl core::error::Error for ChainProblem {}
