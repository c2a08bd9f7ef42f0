//! The chain engine on chains made up at random (proptest): the derived
//! graph, evaluated numerically, against the numeric composition, the column
//! construction and finite differences; and the three ways of writing one
//! robot (elementary transforms, DH rows, modified-DH rows) derive the same
//! code.

use kinematics::spec::chain::{Chain, Joint};
use kinematics_gen::chain::derive::{ChainKinematics, derive};
use kinematics_gen::chain::expr::{Id, Sym};
use kinematics_tests::chains::{columns, compose, jacobian_rate, max_diff};
use kinematics_tests::proptest_config;
use nalgebra::DMatrix;
use proptest::prelude::*;

/// A factor of a random chain as text: a joint (revolute or prismatic,
/// possibly negated and offset) or a constant.
fn factor() -> impl Strategy<Value = (u8, u8, bool, bool, f64)> {
    (0u8..6, 0u8..3, any::<bool>(), any::<bool>(), -1.5f64..1.5)
}

fn chain_text(factors: &[(u8, u8, bool, bool, f64)]) -> String {
    let mut joint = 0;
    let mut out = Vec::new();
    for &(kind, axis, moving, negated, x) in factors {
        let name = ["Rx", "Ry", "Rz", "Tx", "Ty", "Tz"][usize::from(kind)];
        let _ = axis;
        let value = if moving {
            joint += 1;
            let sign = if negated { "-" } else { "" };
            let op = if x < 0.0 { "-" } else { "+" };
            format!("{sign}q{joint} {op} {}", x.abs())
        } else if kind < 3 && negated {
            // A multiple of 15°: the multiples of 30° and 45° are exact.
            format!("{}°", 15 * (x * 8.0).round() as i32)
        } else {
            format!("{x}")
        };
        out.push(format!("{name}({value})"));
    }
    out.join(" ")
}

fn eval(k: &ChainKinematics, ids: &[Id], q: &[f64], qd: &[f64]) -> Vec<f64> {
    let sums = k.graph.sums().to_vec();
    let env = |s: Sym| match s {
        Sym::Sin(j) => q[j.get()].sin(),
        Sym::Cos(j) => q[j.get()].cos(),
        Sym::SinSum(n) | Sym::CosSum(n) => {
            let angle: f64 = sums[usize::from(n)]
                .iter()
                .map(|(j, neg)| if *neg { -q[j.get()] } else { q[j.get()] })
                .sum();
            if matches!(s, Sym::SinSum(_)) {
                angle.sin()
            } else {
                angle.cos()
            }
        }
        Sym::Q(j) => q[j.get()],
        Sym::Rate(j) => qd[j.get()],
        Sym::Accel(_) | Sym::Dim(_) => unreachable!("no accelerations or dimensions here"),
    };
    ids.iter().map(|&id| k.graph.eval(id, &env)).collect()
}

fn jacobian(k: &ChainKinematics, cols: &[[Id; 6]], q: &[f64], qd: &[f64]) -> DMatrix<f64> {
    let flat: Vec<Id> = cols.iter().flatten().copied().collect();
    DMatrix::from_column_slice(6, cols.len(), &eval(k, &flat, q, qd))
}

proptest! {
    #![proptest_config(proptest_config())]

    #[test]
    fn random_chains_agree_with_the_references(
        factors in proptest::collection::vec(factor(), 1..12),
        seed in any::<u64>(),
    ) {
        let text = chain_text(&factors);
        prop_assume!(text.contains('q'));
        let chain: Chain = text.parse().unwrap();
        let k = derive(&chain);
        let mut rng = kinematics_tests::Rng(seed | 1);
        let n = chain.dof();
        let q: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let qd: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
        let (pose, _) = compose(&chain, &[], &q);
        let mut ids: Vec<Id> = k.tool.rotation.iter().flatten().copied().collect();
        ids.extend(k.tool.origin);
        let ours = eval(&k, &ids, &q, &qd);
        let r = pose.rotation.to_rotation_matrix();
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((ours[3 * i + j] - r[(i, j)]).abs() < 1e-12, "{text}");
            }
            prop_assert!((ours[9 + i] - pose.translation.vector[i]).abs() < 1e-12, "{text}");
        }
        let j = jacobian(&k, &k.jacobian_base, &q, &qd);
        prop_assert!(max_diff(&j, &columns(&chain, &[], &q)) < 1e-12, "{text}");
        let jd = jacobian(&k, &k.jacobian_base_dot, &q, &qd);
        let fd = jacobian_rate(&|x: &[f64]| columns(&chain, &[], x), &q, &qd, 1e-6);
        prop_assert!(max_diff(&jd, &fd) < 1e-6 * (1.0 + fd.abs().max()), "{text}: {}", max_diff(&jd, &fd));
        prop_assert_eq!(chain.joints().iter().filter(|j| **j == Joint::Prismatic).count(),
            factors.iter().filter(|f| f.2 && f.0 >= 3).count());
    }
}

proptest! {
    #![proptest_config(proptest_config())]

    /// The macro never panics, whatever the string: a chain expands, anything
    /// else is one `compile_error!`.
    #[test]
    fn the_macro_never_panics(text in "[RTxyzqDHM()=,+*°. 0-9a-z_-]{0,40}") {
        let literal = proc_macro2::Literal::string(&text);
        let tokens: proc_macro2::TokenStream = format!("pub A = {literal}").parse().unwrap();
        let out = kinematics_gen::chain_macro(tokens).to_string();
        match text.parse::<Chain>() {
            Ok(_) => prop_assert!(!out.contains("compile_error"), "{text}"),
            Err(e) => {
                prop_assert_eq!(out.matches("compile_error").count(), 1);
                prop_assert!(out.contains(&e.to_string()), "{} {}", text, out);
            }
        }
    }
}

fn expansion(text: &str) -> String {
    let tokens: proc_macro2::TokenStream = format!("pub Arm = \"{text}\"").parse().unwrap();
    kinematics_gen::chain_macro(tokens).to_string()
}

/// The PUMA 560 written three ways: Craig's modified-DH rows, the elementary
/// transforms they stand for, and standard DH rows of the same arm (Corke's
/// `DHRobot` PUMA frames, up to where the tool frame lies, here made equal by
/// a fixed tool transform). The first two expand to identical code.
#[test]
fn input_forms_expand_to_the_same_code() {
    let mdh = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=0.4318, theta=q3, d=0.15) \
               MDH(alpha=-90°, a=0.0203, theta=q4, d=0.4318) MDH(alpha=90°, theta=q5) \
               MDH(alpha=-90°, theta=q6)";
    let ets = "Rz(q1) Rx(-90°) Rz(q2) Tx(0.4318) Rz(q3) Tz(0.15) Rx(-90°) Tx(0.0203) Rz(q4) \
               Tz(0.4318) Rx(90°) Rz(q5) Rx(-90°) Rz(q6)";
    let from_mdh = expansion(mdh);
    let from_ets = expansion(ets);
    // The link frames differ (rows against factors); every formula is the same.
    let strip = |s: &str| {
        s.split("pub const LINKS").next().unwrap().to_owned()
            + s.split("pub const CHAIN")
                .nth(1)
                .unwrap()
                .split("pub fn link_to_base")
                .next()
                .unwrap()
    };
    assert_eq!(strip(&from_mdh), strip(&from_ets));
    // Standard DH rows of a two-link planar arm and the same factors.
    let dh = expansion("DH(theta=q1, a=1) DH(theta=q2, a=0.5)");
    let plain = expansion("Rz(q1) Tx(1) Rz(q2) Tx(0.5)");
    assert_eq!(strip(&dh), strip(&plain));
    // The link frames are each row's end: here the same poses as the
    // factors' (a translation after each joint), numbered differently.
    assert!(
        dh.contains("pub const LINKS : [usize ; 2] = [2 , 4]"),
        "{dh}"
    );
    assert!(
        plain.contains("pub const LINKS : [usize ; 2] = [1 , 3]"),
        "{plain}"
    );
}
