//! Any bytes as a chain: the language (print and read back must give the same
//! chain; an error's byte range lies inside the input, on character
//! boundaries), the `chain!` entry point, the run-time `Chain` with every
//! named length set (its pose, Jacobian, acceleration and singular factors
//! at one configuration), and the URDF reader. Nothing may panic.

#![no_main]

use kinematics::spec::chain::Chain as Spec;
use libfuzzer_sys::fuzz_target;

/// Chains the derivation is run on: long enough for a 7-joint arm with a
/// base and a tool, short enough that one input takes milliseconds.
const MAX_FACTORS: usize = 40;
const MAX_JOINTS: usize = 8;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match text.parse::<Spec>() {
        Ok(spec) => {
            let printed = spec.to_string();
            let again = printed
                .parse::<Spec>()
                .unwrap_or_else(|e| panic!("{printed:?} does not read back: {e}"));
            assert_eq!(again.factors(), spec.factors(), "{printed:?}");
            assert_eq!(again.joints(), spec.joints(), "{printed:?}");
            if spec.factors().len() <= MAX_FACTORS && spec.dof() <= MAX_JOINTS {
                run_time(text, &spec);
                if let Ok(tokens) =
                    format!("pub Arm = {text:?}").parse::<proc_macro2::TokenStream>()
                {
                    let _ = kinematics_gen::chain_macro(tokens);
                }
            }
        }
        Err(e) => {
            let r = e.range();
            assert!(
                r.start <= r.end && r.end <= text.len(),
                "{r:?} outside {text:?}"
            );
            assert!(text.is_char_boundary(r.start) && text.is_char_boundary(r.end));
            assert!(!e.to_string().is_empty());
        }
    }
    if text.len() < 16384 {
        // The first and last links the text names, so that a URDF reaches
        // the joint walk rather than stopping at an unknown link.
        let links: Vec<&str> = text
            .split("<link name=\"")
            .skip(1)
            .filter_map(|rest| rest.split('"').next())
            .collect();
        let (base, tip) = match links.as_slice() {
            [first, .., last] => (*first, *last),
            _ => ("base", "tool"),
        };
        let _ = kinematics_gen::chain::urdf::chain_text(text, base, tip);
    }
});

/// The run-time chain of a chain that parses, each named length 0.5.
fn run_time(text: &str, spec: &Spec) {
    let dims: Vec<(&str, f64)> = spec
        .dimensions()
        .iter()
        .map(|d| (d.as_str(), 0.5))
        .collect();
    let chain = kinematics::Chain::new(text, &dims).expect("a chain that parses builds");
    let q: Vec<f64> = (0..chain.dof()).map(|i| 0.3 + i as f64).collect();
    let _ = chain.tool_to_base_matrix(&q).expect("the right length");
    let _ = chain.jacobian_base(&q).expect("the right length");
    let _ = chain
        .tool_acceleration(&q, &q, &q)
        .expect("the right length");
    let _ = chain.singular_factors(&q);
}
