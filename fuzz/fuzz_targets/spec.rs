//! Any bytes, as a spec string, a formula and a command line: nothing may
//! panic, and whatever parses must print and parse back to itself.

#![no_main]

use kinematics_gen::{Poly, Spec};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(seq) = text.parse::<Spec>() {
        assert_eq!(seq.to_string().parse::<Spec>().unwrap(), seq);
    }
    if let Ok(p) = text.parse::<Poly>() {
        assert_eq!(p.to_string().parse::<Poly>().unwrap(), p);
    }
    if let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() {
        let _ = kinematics_gen::seq(tokens);
    }
    let args = std::iter::once("kinematics-gen").chain(text.split_whitespace().filter(|a| !a.starts_with("--fig")));
    let _ = kinematics_gen::cli::run(args, &mut std::io::sink(), &mut std::io::sink());
});
