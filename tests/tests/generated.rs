//! The Rust that `seq!` expands to (its formatted form for body 3-2-1 is the
//! `formats__rust` snapshot): determinism for all 24, since reproducible
//! builds depend on identical tokens, the two forms, the fallback after an
//! error, and the operation counts.

use kinematics_gen::{Quantity, Sequence};
use quote::quote;

fn expand(tokens: proc_macro2::TokenStream) -> String {
    kinematics_gen::seq(tokens).to_string()
}

#[test]
fn expansion_is_deterministic() {
    for s in Sequence::all() {
        let [a, b, c] = s.axes().map(proc_macro2::Literal::u8_unsuffixed);
        let frame = proc_macro2::Ident::new(s.frame().name(), proc_macro2::Span::call_site());
        let input = quote!(pub S = #a-#b-#c, #frame);
        assert_eq!(expand(input.clone()), expand(input), "{s}");
    }
}

#[test]
fn expression_form_names_the_prebuilt_type() {
    assert_eq!(
        expand(quote!(z - y - x, intrinsic)),
        quote!(::kinematics::sequences::Body321).to_string()
    );
    assert_eq!(
        expand(quote!(1 - 2 - 3, extrinsic)),
        quote!(::kinematics::sequences::Space123).to_string()
    );
}

#[test]
fn a_malformed_spec_gives_one_error_and_a_stand_in() {
    let out = expand(quote!(pub Plane = 3-3-1, body));
    assert_eq!(out.matches("compile_error").count(), 1, "{out}");
    assert!(
        out.contains("use :: kinematics :: sequences :: Body123 as Plane"),
        "{out}"
    );
    let out = expand(quote!(3 - 2 - 1, bdoy));
    assert_eq!(out.matches("compile_error").count(), 1, "{out}");
    assert!(out.contains("did you mean `body`?"), "{out}");
}

/// Operation counts after sharing, for body 3-2-1, as reported in the closing
/// note of the core issue; they can only change with a deliberate change to
/// simplification or sharing.
#[test]
fn body_321_operation_counts() {
    let k = Sequence::new([3, 2, 1], kinematics_gen::Frame::Body)
        .unwrap()
        .derive();
    let counts: String = Quantity::ALL
        .iter()
        .map(|q| {
            let n = q.op_count(&k);
            format!(
                "{:<22} {:>3} ops (mul {}, add {}, neg {}), div {}, sin_cos {}\n",
                q.name(),
                n.arithmetic(),
                n.mul,
                n.add,
                n.neg,
                n.div,
                n.sin_cos
            )
        })
        .collect();
    insta::assert_snapshot!(counts);
}
