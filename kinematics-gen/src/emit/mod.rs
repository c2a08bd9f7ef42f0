//! Printers, one module per target, in the manner of SymPy's printers: the
//! same [`crate::derivation::Kinematics`] as Rust tokens for `seq!`, as a textbook table
//! for people and snapshots, as MathML for the rendered documentation of the
//! generated types, and as LaTeX, Markdown, C, Python and JSON for the
//! `kinematics-gen` tool. `layout` holds what the human notations
//! share, `program` what the code printers share.

pub mod c;
pub mod chain_code;
pub mod chain_table;
#[cfg(feature = "cli")]
pub mod figure;
#[cfg(feature = "cli")]
pub mod json;
pub mod latex;
pub(crate) mod layout;
pub mod markdown;
pub mod mathml;
pub(crate) mod program;
pub mod python;
pub mod rust;
pub mod text;
