//! The proc-macro shim of `kinematics`: all logic, and all of its tests, live
//! in the ordinary library `kinematics-gen`. Use it through
//! `kinematics::seq!`, whose documentation describes the grammar.

/// Generates closed-form kinematics for a rotation sequence; see
/// `kinematics::seq!` for the grammar and what it expands to.
#[proc_macro]
pub fn seq(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::seq(input.into()).into()
}

/// Plumbing of the `kinematics` crate: its trait's and its run-time
/// `Sequence`'s quantity methods, expanded from the one descriptor table.
#[doc(hidden)]
#[proc_macro]
pub fn __quantities(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::quantities(input.into()).into()
}
