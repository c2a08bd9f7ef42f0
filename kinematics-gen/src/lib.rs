//! The symbolic engine behind `kinematics::seq!`.
//!
//! It turns a rotation sequence such as body 3-2-1 into exact closed forms of
//! every kinematic quantity, then prints them as Rust tokens or as a textbook
//! table. The derivation is exact, with no floating point: each quantity is
//! a polynomial with integer coefficients in `Sk = sin θk`, `Ck = cos θk`
//! (and the half angles of the Euler parameters), the rates θ̇k, the
//! accelerations θ̈k, and the components of ω and ω̇ along body axes (ωk,
//! ω̇k) or base axes (Ωk, Ω̇k) (see [`Poly`]). Floating point appears only
//! where a formula is evaluated at a point ([`Poly::eval`], for tests and
//! tools) and where the figure printer draws.
//!
//! The pipeline, one module a stage:
//!
//! ```text
//! tokens ─input─▶ Spec ─model─▶ [R], ω ─diff─▶ ω̇          (strings: Spec::from_str)
//!                     └─inverse─▶ θ̇(ω) ─simplify─▶ Kinematics ─recipe─▶ angles from [R]
//! Kinematics ─cse─▶ Dag ─emit::rust─▶ TokenStream      Kinematics ─emit::text─▶ table
//! ```
//!
//! The stages are private; this page is the engine's whole interface:
//! [`derive()`] and [`Kinematics`], the macro entry points [`seq`] and
//! [`spec_from_tokens`], the spec types of `kinematics-spec` ([`Spec`],
//! [`Frame`], [`SingularFactor`], [`Problem`], [`ParseSpecError`]), the
//! polynomial types the formulas are written in ([`Poly`] and its parts,
//! [`ParsePolyError`], [`equivalent`]), the [`Quantity`] model ([`Shape`],
//! [`Component`], [`Matrix`]) and the cost of the generated code
//! ([`OpCount`]), the printers in [`emit`] (public modules whose public
//! items are their entry points, plus [`emit::c::prefix`], the C names'
//! prefix, and [`emit::figure::tip`], where the drawing puts a vector; their
//! helpers private), and the command line in `cli`.
//!
//! Conventions, used throughout:
//! - angles `(θ1, θ2, θ3)` are numbered in order of application;
//! - `base_to_body` is Kamman's `[R]`: body components = `[R]` · base components;
//!   `body_to_base` is its transpose, the robotics texts' `ᴺ_B R`;
//! - ω is the angular velocity of the body relative to the base; `omega_body`
//!   and `omega_base` are its components along body and base axes, and the
//!   omega maps `W` satisfy `ω = W(θ) θ̇`.
//!
//! ```
//! use kinematics_gen::{Frame, Spec, derive};
//! let k = derive(&Spec::new([3, 2, 1], Frame::Body).unwrap());
//! assert_eq!(k.omega_body[0].to_string(), "-S2θ̇1 + θ̇3");
//! assert_eq!(k.rates_from_omega_body[0].to_string(), "(S3ω2 + C3ω3)/C2");
//! ```

pub mod chain;
#[cfg(feature = "cli")]
pub mod cli;
mod cse;
mod derivation;
mod diff;
pub mod emit;
mod fallback;
mod input;
mod inverse;
mod model;
mod parse;
mod poly;
mod recipe;
mod simplify;

pub use cse::OpCount;
pub use derivation::{Kinematics, derive};
pub use kinematics_spec::{
    Along, Component, Descriptor, Frame, Input, Matrix, ParseSpecError, Problem, Quantity, Shape,
    SingularFactor, Spec,
};
pub use parse::ParsePolyError;
pub use poly::{Index, Mono, Poly, PolyMatrix, PolyVector, Var};
pub use simplify::equivalent;

use proc_macro2::TokenStream;

/// Reads the spec part of `seq!` (`3-2-1, body`, without an item head) with
/// the grammar of `kinematics-spec`; errors are spanned on the offending
/// token. The same verdicts as `Spec::from_str` on the same text.
pub fn spec_from_tokens(tokens: TokenStream) -> syn::Result<Spec> {
    input::spec(tokens)
}

/// Expands a parsed `seq!` invocation: the item form declares a type, the
/// expression form names the prebuilt one.
fn expand(input: &input::SeqInput) -> TokenStream {
    match &input.item {
        Some(head) => emit::rust::item(head, &derive(&input.spec)),
        None => emit::rust::path(&input.spec),
    }
}

/// The whole macro on tokens: parse, expand, and on error emit the error
/// together with a stand-in of the right shape, so that one mistake in a spec
/// gives one error rather than a cascade at every use.
pub fn seq(tokens: TokenStream) -> TokenStream {
    let form = input::form(tokens.clone());
    syn::parse2::<input::SeqInput>(tokens)
        .map(|input| expand(&input))
        .unwrap_or_else(|e| fallback::expand(&form, e))
}

/// The whole `chain!` macro on tokens: parse the item head and the chain,
/// derive, expand; a malformed chain is a compile error on its token.
pub fn chain_macro(tokens: TokenStream) -> TokenStream {
    syn::parse2::<chain::input::ChainInput>(tokens)
        .map(|input| emit::rust::chain::item(&input, &chain::derive::derive(&input.chain)))
        .unwrap_or_else(syn::Error::into_compile_error)
}

/// The runtime crate's lists, from the quantity descriptor and `Spec::ALL`:
/// `declarations` (inside `trait RotationSequence`), `dispatch` (inside
/// `impl Sequence`), `types` (the 24 prebuilt types), `variants` (the
/// `Sequence` enum) or `on_each` (its dispatch macro). Plumbing of the
/// `kinematics` crate, not for users.
#[doc(hidden)]
pub fn runtime(tokens: TokenStream) -> TokenStream {
    emit::rust::api::parse(tokens)
        .map(|api| emit::rust::api::expand(&api))
        .unwrap_or_else(syn::Error::into_compile_error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn the_item_form_declares_the_struct_and_its_impls() {
        let input: input::SeqInput = syn::parse2(quote!(pub Plane = 3-2-1, body)).unwrap();
        let file: syn::File = syn::parse2(expand(&input)).unwrap();
        let names: Vec<String> = file
            .items
            .iter()
            .map(|item| match item {
                syn::Item::Struct(s) => format!("struct {}", s.ident),
                syn::Item::Impl(i) => format!("impl {}", i.trait_.is_some()),
                syn::Item::Macro(m) => match &m.ident {
                    // Hidden from a binary's documentation, which lists
                    // private items.
                    Some(name)
                        if m.attrs
                            .iter()
                            .any(|a| quote!(#a).to_string() == "# [doc (hidden)]") =>
                    {
                        format!("hidden macro_rules {name}")
                    }
                    Some(name) => format!("macro_rules {name}"),
                    None => format!("call {}", m.mac.path.get_ident().unwrap()),
                },
                _ => "other".into(),
            })
            .collect();
        // The hint macro is the first item, so that the item form written as
        // an expression fails on its name (tests/tests/ui/item-as-expression).
        let hint = "seq_with_a_name_declares_a_type_drop_the_name_to_get_a_value";
        assert_eq!(
            names,
            [
                format!("hidden macro_rules {hint}"),
                format!("call {hint}"),
                "struct Plane".into(),
                "impl false".into(),
                "impl true".into(),
                "impl true".into()
            ]
        );
    }

    #[test]
    fn the_expression_form_names_the_prebuilt_type() {
        let input: input::SeqInput = syn::parse2(quote!(z - x - z, extrinsic)).unwrap();
        assert_eq!(
            expand(&input).to_string(),
            quote!(::kinematics::sequences::Space313).to_string()
        );
    }

    #[test]
    fn errors_come_with_a_stand_in() {
        let out = seq(quote!(pub Plane = 3-3-1, body)).to_string();
        assert!(out.starts_with(":: core :: compile_error !"), "{out}");
        assert!(
            out.ends_with("pub use :: kinematics :: sequences :: Body123 as Plane ;"),
            "{out}"
        );
        let out = seq(quote!(3 - 3 - 1, body)).to_string();
        assert!(
            out.ends_with(":: kinematics :: sequences :: Body123 }"),
            "{out}"
        );
        assert_eq!(
            seq(quote!(pub fn = 3-2-1, body))
                .to_string()
                .matches("compile_error")
                .count(),
            1
        );
        assert!(
            !seq(quote!(3 - 2 - 1, body))
                .to_string()
                .contains("compile_error")
        );
    }

    /// The runtime's lists, each from the one table it comes from: 24 types
    /// and 24 variants from `Spec::ALL`, one trait declaration and one
    /// dispatch of each quantity, and the `on_each!` arms.
    #[test]
    fn the_runtime_lists_come_from_the_tables() {
        let file = |word| -> syn::File { syn::parse2(runtime(word)).unwrap() };
        let structs = file(quote!(types))
            .items
            .iter()
            .filter(|i| matches!(i, syn::Item::Struct(_)))
            .count();
        assert_eq!(structs, 24);
        let variants = file(quote!(variants));
        let syn::Item::Enum(e) = &variants.items[0] else {
            panic!("the variants are an enum")
        };
        assert_eq!(e.variants.len(), 24);
        assert_eq!(e.variants[5].ident, "Body321");
        assert_eq!(e.variants[23].ident, "Space323");
        let declarations = runtime(quote!(declarations));
        let trait_items: syn::ItemTrait = syn::parse2(quote!(trait T { #declarations })).unwrap();
        let declared = trait_items
            .items
            .iter()
            .filter(|i| matches!(i, syn::TraitItem::Fn(_)))
            .count();
        // Each quantity, and the lanes form of the four fallible ones.
        assert_eq!(declared, 15 + 4);
        let dispatch = runtime(quote!(dispatch));
        let dispatch: syn::ItemImpl = syn::parse2(quote!(impl T { #dispatch })).unwrap();
        let methods: Vec<String> = dispatch
            .items
            .iter()
            .filter_map(|i| match i {
                syn::ImplItem::Fn(f) => Some(f.sig.ident.to_string()),
                _ => None,
            })
            .collect();
        for q in Quantity::ALL {
            for form in ["", "_batch", "_columns"] {
                assert!(
                    methods.contains(&format!("{}{form}", q.name())),
                    "{q:?}{form}"
                );
            }
        }
        assert_eq!(methods.len(), 3 * 15 + 2, "{methods:?}");
        let each = runtime(quote!(on_each)).to_string();
        assert_eq!(each.matches("Sequence :: ").count(), 24);
        let error = runtime(quote!(everything)).to_string();
        assert!(error.contains("compile_error"), "{error}");
        assert!(
            error.contains("expected `declarations`, `dispatch`"),
            "{error}"
        );
    }

    /// `chain!` on tokens: a chain declares its type and implements it; a
    /// malformed one is one `compile_error!` with the grammar's message.
    #[test]
    fn the_chain_macro_declares_its_type_or_reports_one_error() {
        let file: syn::File = syn::parse2(chain_macro(quote!(pub Arm = "Rz(q1) Tx(1)"))).unwrap();
        let declared = file.items.iter().any(|item| match item {
            syn::Item::Struct(s) => s.ident == "Arm",
            _ => false,
        });
        let implemented = file.items.iter().any(|item| match item {
            syn::Item::Impl(i) => quote!(#i).to_string().contains("impl Arm"),
            _ => false,
        });
        assert!(declared && implemented);
        let error = chain_macro(quote!(pub Arm = "Rz(q1) Tw(1)")).to_string();
        assert_eq!(error.matches("compile_error").count(), 1, "{error}");
        let message = "Rz(q1) Tw(1)"
            .parse::<kinematics_spec::chain::Chain>()
            .unwrap_err();
        assert!(error.contains(&message.to_string()), "{error}");
    }
}
