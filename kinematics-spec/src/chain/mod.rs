//! The written language of serial chains: a robot arm, a wrist or a gimbal
//! stack as a product of elementary transforms from the base to the tool, in
//! the manner of Corke's elementary transform sequences. Denavit–Hartenberg
//! rows, standard and modified, are written in the same language and expand
//! to four elementary transforms each, so every input form of one robot is
//! one [`Chain`].
//!
//! # The language
//!
//! ```text
//! chain   := factor ( ["*"] factor )*
//! factor  := ELEM "(" value ")"                 Rx Ry Rz: rotations; Tx Ty Tz: translations
//!          | "DH"  "(" param ("," param)* ")"   standard DH: Rz(θ) Tz(d) Tx(a) Rx(α)
//!          | "MDH" "(" param ("," param)* ")"   modified (Craig): Rx(α) Tx(a) Rz(θ) Tz(d)
//! param   := ("theta" | "θ" | "d" | "a" | "alpha" | "α") "=" value     (missing ones are 0)
//! value   := ["+" | "-"] term (("+" | "-") term)*
//! term    := NUMBER [UNIT]      a constant; UNIT is "°" or "deg" (degrees) or "rad"
//!          | qK                 joint variable K, numbered from the base: q1, q2, …
//!          | NAME               a named length, a field of the generated type
//! ```
//!
//! Rules, each an error on the token that breaks it:
//! - at least one factor moves with a joint variable;
//! - a named length is an ASCII identifier that is not a Rust keyword (it
//!   becomes a field);
//! - joint variables are `q1` … `qn`, in order from the base, each once, with
//!   no gap; a value holds at most one, possibly negated (`Rz(-q4 + 90°)`);
//! - a rotation's value is an angle: numbers in radians, or in degrees with
//!   `°`/`deg`; multiples of 30° and 45° are exact (cos 90° is 0, not 6e-17);
//!   named dimensions are lengths, allowed only in translations;
//! - a DH row holds at most one joint variable, in θ (a revolute joint) or
//!   in d (a prismatic one).
//!
//! ```
//! use kinematics_spec::chain::{Chain, Joint};
//! let c: Chain = "Rz(q1) Tz(0.333) Rx(-90°) Rz(q2) Tx(a2)".parse().unwrap();
//! assert_eq!(c.joints(), [Joint::Revolute, Joint::Revolute]);
//! assert_eq!(c.dimensions(), ["a2"]);
//! assert_eq!(c.to_string(), "Rz(q1) Tz(0.333) Rx(-90°) Rz(q2) Tx(a2)");
//! let dh: Chain = "DH(theta=q1, d=0.333, alpha=-90°) DH(theta=q2, a=a2)".parse().unwrap();
//! assert_eq!(dh.to_string(), "Rz(q1) Tz(0.333) Rx(-90°) Rz(q2) Tx(a2)");
//! let e = "Rz(q1) Rz(q3)".parse::<Chain>().unwrap_err();
//! assert_eq!(e.to_string(), "joint variables are numbered q1, q2, … from the base with no gap: expected q2, found q3");
//! assert_eq!(e.range(), 10..12);
//! ```

mod grammar;
mod problem;
mod value;

pub use problem::ChainProblem;
pub use value::{Constant, JointRef, Value};

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;
use core::ops::Range;
use core::str::FromStr;

/// Whether a factor rotates or translates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// A rotation about the axis, by an angle.
    Rotation,
    /// A translation along the axis, by a length.
    Translation,
}

/// What a joint variable moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Joint {
    /// A rotation: the variable is an angle, in radians.
    Revolute,
    /// A translation: the variable is a length.
    Prismatic,
}

/// One elementary transform: a rotation about, or a translation along, one
/// coordinate axis of the frame it starts from.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// Rotation or translation.
    pub motion: Motion,
    /// The axis, 0-based: 0 is x, 1 is y, 2 is z.
    pub axis: usize,
    /// By how much.
    pub value: Value,
}

/// A serial chain from the base to the tool: the product, left to right, of
/// its [`Factor`]s. The pose of the tool in base components is
/// `F1 · F2 · … · Fm`, each factor's transform active (body to base).
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    factors: Vec<Factor>,
    joints: Vec<Joint>,
    dimensions: Vec<String>,
    links: Vec<usize>,
}

impl Chain {
    /// The factors, base to tool.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// The joints, `q1` first.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The named dimensions, in order of first use.
    pub fn dimensions(&self) -> &[String] {
        &self.dimensions
    }

    /// For each joint, the number of factors that end its link: the frame of
    /// link i (which moves with joint i) stands after `links()[i]` factors.
    /// It is the frame after the joint's DH row when the joint was written in
    /// one (DH frame i, or Craig's frame {i} for modified DH), and right after
    /// the joint's own factor otherwise.
    pub fn links(&self) -> &[usize] {
        &self.links
    }

    /// The factor of joint `j` (0-based): its index among the factors.
    pub fn joint_factor(&self, j: usize) -> usize {
        self.factors
            .iter()
            .position(|f| f.value.joint.is_some_and(|r| r.index == j))
            .expect("every joint moves a factor")
    }
}

/// The chain in the elementary form, which reads back to the same factors
/// and joints (DH rows are written out as their factors; their link frames,
/// [`Chain::links`], become those of the elementary form).
impl fmt::Display for Chain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, factor) in self.factors.iter().enumerate() {
            if i > 0 {
                f.write_str(" ")?;
            }
            let kind = match factor.motion {
                Motion::Rotation => 'R',
                Motion::Translation => 'T',
            };
            let axis = ['x', 'y', 'z'][factor.axis];
            write!(f, "{kind}{axis}(")?;
            factor.value.write(f, &self.dimensions)?;
            f.write_str(")")?;
        }
        Ok(())
    }
}

/// Why a chain could not be read: the [`ChainProblem`] and the byte range
/// of the offending token.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseChainError {
    problem: ChainProblem,
    range: Range<usize>,
}

impl ParseChainError {
    /// What is wrong.
    pub fn problem(&self) -> &ChainProblem {
        &self.problem
    }

    /// The byte range of the offending token; `len..len` when the input
    /// ended too soon.
    pub fn range(&self) -> Range<usize> {
        self.range.clone()
    }
}

impl fmt::Display for ParseChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.problem.fmt(f)
    }
}

impl core::error::Error for ParseChainError {}

/// Reads the language of the [module docs](self).
impl FromStr for Chain {
    type Err = ParseChainError;

    fn from_str(s: &str) -> Result<Chain, ParseChainError> {
        grammar::parse(s).map_err(|(problem, range)| ParseChainError { problem, range })
    }
}
