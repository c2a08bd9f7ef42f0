//! The Rust that `seq!` expands to (its formatted form for body 3-2-1 is the
//! `formats__rust` snapshot): determinism for all 24, since reproducible
//! builds depend on identical tokens, the two forms, the fallback after an
//! error, and the operation counts.

use kinematics_gen::{Quantity, Spec};
use quote::quote;

fn expand(tokens: proc_macro2::TokenStream) -> String {
    kinematics_gen::seq(tokens).to_string()
}

#[test]
fn expansion_is_deterministic() {
    for s in Spec::all() {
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
/// notes; they can only change with a deliberate change to simplification or
/// sharing.
#[test]
fn body_321_operation_counts() {
    let k = kinematics_gen::derive(&Spec::new([3, 2, 1], kinematics_gen::Frame::Body).unwrap());
    let counts: String = Quantity::ALL
        .into_iter()
        .collect::<Vec<_>>()
        .iter()
        .map(|q| {
            let n = k.op_count(*q);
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

/// SymPy's counts (simplify, then `cse`, then `count_ops`, trigonometric
/// calls not counted) for every sequence, recorded by
/// `kinematics/benches/sympy_ops.py` in `sympy_ops.txt`: the engine's code
/// costs no more, per sequence and quantity and in total over the 24. SymPy
/// counts a division as an operation, so the rate maps' reciprocal is added.
#[test]
fn operation_counts_are_at_most_sympys() {
    let table = include_str!("../../kinematics/benches/sympy_ops.txt");
    let quantity = |name: &str| match name {
        "base_to_body" => Quantity::BaseToBody,
        "omega_body" => Quantity::OmegaBody,
        "omega_base" => Quantity::OmegaBase,
        "rates_from_omega_body" => Quantity::RatesFromOmegaBody,
        "rates_from_omega_base" => Quantity::RatesFromOmegaBase,
        "omega_dot_body" => Quantity::OmegaDotBody,
        "omega_dot_base" => Quantity::OmegaDotBase,
        other => panic!("unknown quantity {other} in sympy_ops.txt"),
    };
    let cost = |q: Quantity, k: &kinematics_gen::Kinematics| {
        let n = k.op_count(q);
        n.arithmetic() + n.div
    };
    let kinematics: Vec<_> = Spec::all().map(|s| kinematics_gen::derive(&s)).collect();
    let mut rows = 0;
    for line in table.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words[..] {
            ["total", name, sympy] => {
                let q = quantity(name);
                let ours: usize = kinematics.iter().map(|k| cost(q, k)).sum();
                let sympy: usize = sympy.parse().unwrap();
                assert!(ours <= sympy, "{name} over 24: {ours} > SymPy's {sympy}");
                println!("{name:<16} ours {ours:>4}  SymPy {sympy:>4}");
            }
            [frame, axes, name, sympy] => {
                let s: Spec = format!("{frame} {axes}").parse().unwrap();
                let k = &kinematics[Spec::all().position(|x| x == s).unwrap()];
                let ours = cost(quantity(name), k);
                let sympy: usize = sympy.parse().unwrap();
                assert!(ours <= sympy, "{s} {name}: {ours} > SymPy's {sympy}");
                rows += 1;
            }
            _ => panic!("unexpected line `{line}` in sympy_ops.txt"),
        }
    }
    assert_eq!(rows, 24 * 7);
}
