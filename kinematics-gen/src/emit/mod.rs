//! Printers, one module per target, in the manner of SymPy's printers: the
//! same [`crate::Kinematics`] printed as Rust tokens for `seq!` or as a
//! textbook table for people and snapshots.

pub mod rust;
pub mod text;
