//! The symbolic engine behind `kinematics::seq!`.
//!
//! It turns a rotation sequence such as body 3-2-1 into exact closed forms of
//! every kinematic quantity, then prints them as Rust tokens or as a textbook
//! table. Nothing here uses floating point: each quantity is a polynomial with
//! integer coefficients in `Sk = sin θk`, `Ck = cos θk`, the rates θ̇k, the
//! accelerations θ̈k and the components ωk (see [`Poly`]).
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
//! [`Frame`], [`SingularFactor`], [`Problem`]), the polynomial types the
//! formulas are written in ([`Poly`] and its parts, [`equivalent`]), the
//! [`Quantity`] model, the printers in [`emit`], and the command line in
//! `cli`.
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

#[cfg(feature = "cli")]
pub mod cli;
mod cse;
mod diff;
pub mod emit;
mod fallback;
mod input;
mod inverse;
mod model;
mod parse;
mod poly;
mod quantity;
mod recipe;
mod simplify;

pub use cse::OpCount;
pub use kinematics_spec::{Frame, ParseSpecError, Problem, SingularFactor, Spec};
pub use parse::ParsePolyError;
pub use poly::{Mono, Poly, PolyMatrix, PolyVector, Var};
pub use quantity::{Quantity, Shape};
pub use simplify::equivalent;

use proc_macro2::TokenStream;

/// Every quantity of one sequence, exact and simplified.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Kinematics {
    /// The sequence these formulas belong to.
    pub sequence: Spec,
    /// Kamman's `[R]`: body components = `[R]` · base components.
    pub base_to_body: PolyMatrix,
    /// `W_body` with `ω_body = W_body θ̇`.
    pub omega_map_body: PolyMatrix,
    /// `W_base` with `ω_base = W_base θ̇`.
    pub omega_map_base: PolyMatrix,
    /// ω along body axes, in θ and θ̇.
    pub omega_body: PolyVector,
    /// ω along base axes, in θ and θ̇.
    pub omega_base: PolyVector,
    /// `W_body⁻¹`; its entries divide by the singular factor.
    pub rates_map_body: PolyMatrix,
    /// `W_base⁻¹`.
    pub rates_map_base: PolyMatrix,
    /// θ̇ in θ and the body components ωk.
    pub rates_from_omega_body: PolyVector,
    /// θ̇ in θ and the base components Ωk.
    pub rates_from_omega_base: PolyVector,
    /// dω_body/dt in θ, θ̇, θ̈ (the body-frame and base-frame derivatives of ω
    /// coincide, so this is also the angular acceleration in body components).
    pub omega_dot_body: PolyVector,
    /// dω_base/dt in θ, θ̇, θ̈: the angular acceleration in base components.
    pub omega_dot_base: PolyVector,
    /// The Euler parameters `(q0, q1, q2, q3)` of `[R]ᵀ`, in the half-angle
    /// symbols `Sk = sin(θk/2)`, `Ck = cos(θk/2)`.
    pub quaternion: [Poly; 4],
    /// `d/dt [R]ᵀ` in θ and θ̇.
    pub body_to_base_dot: PolyMatrix,
    /// `∂[R]ᵀ/∂θk`, k = 1, 2, 3.
    pub body_to_base_partials: [PolyMatrix; 3],
    /// θ̈ from θ, θ̇ and the body components ω̇k.
    pub accels_from_omega_dot_body: PolyVector,
    /// θ̈ from θ, θ̇ and the base components Ω̇k.
    pub accels_from_omega_dot_base: PolyVector,
    /// Which entries of `[R]` give each angle back.
    pub(crate) angle_recipe: recipe::Recipe,
}

/// Derives every quantity of a sequence: the matrix from simple rotations, ω
/// from `[ω×] = −Ṙ Rᵀ`, the rate maps by exact inversion, ω̇ by exact time
/// differentiation, the Euler parameters from half-angle quaternions, the
/// matrix rate and Jacobians by differentiation, θ̈ from ω̇ through the rate
/// maps, and the recipe that reads the angles back from `[R]`; each
/// simplified.
pub fn derive(spec: &Spec) -> Kinematics {
    let r = model::base_to_body(spec);
    let omega_body = model::omega_body(&r);
    let omega_base = model::omega_base(&r, &omega_body);
    let omega_map_body = model::omega_map(&omega_body);
    let omega_map_base = model::omega_map(&omega_base);
    let invert = |w: &PolyMatrix| {
        inverse::invert(w).unwrap_or_else(|| {
            panic!("the omega map of {spec} has a determinant other than ±sin θ2 or ±cos θ2")
        })
    };
    let rates_map_body = invert(&omega_map_body);
    let rates_map_base = invert(&omega_map_base);
    let rates = |m: &PolyMatrix, input: fn(u8) -> Var| {
        poly::matvec(m, &poly::symbols(input)).map(|e| simplify::simplify(&e))
    };
    let omega_dot = |w: &PolyVector| {
        w.clone()
            .map(|e| simplify::simplify(&diff::time_derivative(&e)))
    };
    let omega_dot_body = omega_dot(&omega_body);
    let omega_dot_base = omega_dot(&omega_base);
    Kinematics {
        sequence: *spec,
        rates_from_omega_body: rates(&rates_map_body, Var::Omega),
        rates_from_omega_base: rates(&rates_map_base, Var::OmegaBase),
        accels_from_omega_dot_body: model::accels_from_omega_dot(
            &rates_map_body,
            &omega_dot_body,
            Var::OmegaDot,
        ),
        accels_from_omega_dot_base: model::accels_from_omega_dot(
            &rates_map_base,
            &omega_dot_base,
            Var::OmegaDotBase,
        ),
        omega_dot_body,
        omega_dot_base,
        quaternion: model::euler_parameters(spec),
        body_to_base_dot: model::body_to_base_dot(&r),
        body_to_base_partials: model::body_to_base_partials(&r),
        angle_recipe: recipe::Recipe::new(spec),
        base_to_body: r.map(|row| row.map(|e| simplify::simplify(&e))),
        omega_map_body,
        omega_map_base,
        rates_map_body,
        rates_map_base,
        omega_body,
        omega_base,
    }
}

impl Kinematics {
    /// `[R]ᵀ`, the body-to-base matrix (columns: body axes in base components).
    pub fn body_to_base(&self) -> PolyMatrix {
        poly::transpose(&self.base_to_body)
    }

    /// The textbook table of every quantity.
    pub fn table(&self) -> String {
        emit::text::table(self)
    }
}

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
                _ => "other".into(),
            })
            .collect();
        assert_eq!(
            names,
            ["struct Plane", "impl false", "impl true", "impl true"]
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
}
