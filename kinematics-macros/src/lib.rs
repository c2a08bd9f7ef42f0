//! The proc-macro shim of `kinematics`: all logic, and all of its tests, live
//! in the ordinary library `kinematics-gen`. Use it through
//! `kinematics::seq!`, whose documentation describes the grammar.

/// Generates closed-form kinematics for a rotation sequence; see
/// `kinematics::seq!` for the grammar and what it expands to.
#[proc_macro]
pub fn seq(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::seq(input.into()).into()
}

/// Generates closed-form kinematics for a serial chain; see
/// `kinematics::chain!` for the grammar and what it expands to.
#[proc_macro]
pub fn chain(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::chain_macro(input.into()).into()
}

/// Plumbing of the `kinematics` crate: its lists (the trait's and the
/// run-time `Sequence`'s quantity methods, the prebuilt types, the variants),
/// expanded from the quantity descriptor and the one list of sequences.
#[doc(hidden)]
#[proc_macro]
pub fn __runtime(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::runtime(input.into()).into()
}
