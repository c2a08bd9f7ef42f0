//! The proc-macro shim of `kinematics`: all logic, and all of its tests, live
//! in the ordinary library `kinematics-gen`. Use it through
//! `kinematics::seq!`, whose documentation describes the grammar.

/// Generates closed-form kinematics for a rotation sequence; see
/// `kinematics::seq!` for the grammar and what it expands to.
#[proc_macro]
pub fn seq(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    kinematics_gen::seq(input.into()).into()
}
