//! The written language of rotation sequences, defined once, and the facts
//! every layer shares without depending on the engine: the one list of the
//! 24 sequences ([`Spec::ALL`]), body or base components ([`Along`]), and
//! the descriptor table of the quantities a sequence provides
//! ([`Quantity`], [`Descriptor`]).
//!
//! Three programs read a spec: the `seq!` macro (from Rust tokens), the
//! `kinematics-gen` command-line tool and `kinematics::Sequence::from_str`
//! (from strings). They all turn their input into the same [`Lexeme`]s and
//! hand them to [`parse`], so they accept and reject exactly the same specs,
//! with the same messages ([`Problem`]).
//!
//! # The language
//!
//! ```text
//! spec  := AXES [","] FRAME [","]  |  FRAME [","] AXES [","]
//! AXES  := A "-" B "-" C           one axis on each side of the dashes
//!        | ABC                     or three in one word: 321, zyx, ZYX
//! axis  := 1 | 2 | 3               all three digits,
//!        | x | y | z               or all three letters, in either case
//! FRAME := body | intrinsic        body-fixed axes
//!        | space | extrinsic       space-fixed axes, in any case
//! ```
//!
//! Consecutive axes must differ. Whitespace separates words and is otherwise
//! ignored (the macro never sees it), so `3 - 2 - 1 body` is `3-2-1 body`.
//!
//! Deliberate choices, each pinned by the shared table of cases in the
//! `kinematics-tests` crate:
//! - **Case.** Letters are case-blind, in axes and in frame words alike
//!   (`ZYX`, `Body`, `SPACE`): a configuration file written by hand is not
//!   refused for a capital. Case never carries meaning (unlike SciPy, where
//!   `"ZYX"` is intrinsic and `"zyx"` extrinsic; here the frame word says it).
//! - **Separators.** Either all three axes are dashed or none is: `32-1` is
//!   refused, since a reader cannot tell what was meant. Digits and letters
//!   do not mix (`3-y-1` is refused).
//! - **Order.** The frame may come first, so the names `body 3-2-1` that the
//!   crates print read back; the comma between the parts is optional, and one
//!   trailing comma is allowed (a habit of macro arguments).
//!
//! ```
//! use kinematics_spec::{Frame, Spec};
//! let s: Spec = "zyx, intrinsic".parse().unwrap();
//! assert_eq!((s.axes(), s.frame()), ([3, 2, 1], Frame::Body));
//! assert_eq!(s.to_string(), "body 3-2-1");
//! assert_eq!("body 3-2-1".parse::<Spec>(), Ok(s));
//! let e = "3-3-1 body".parse::<Spec>().unwrap_err();
//! assert_eq!(e.to_string(), "consecutive rotations must use different axes: this rotates twice about axis 3");
//! assert_eq!(e.range(), 2..3);
//! ```

#![no_std]
extern crate alloc;
#[cfg(test)]
extern crate std;

mod along;
pub mod chain;
mod factor;
mod frame;
mod grammar;
mod problem;
mod quantity;
mod spec;

pub use along::Along;
pub use factor::SingularFactor;
pub use frame::Frame;
pub use grammar::{At, Error, Lexeme, lex, parse};
pub use problem::Problem;
pub use quantity::{Component, Descriptor, Input, Matrix, Quantity, Shape};
pub use spec::{ParseSpecError, Spec};
