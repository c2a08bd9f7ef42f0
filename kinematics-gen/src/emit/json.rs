//! JSON for programs: per sequence its metadata (conventions, singularity)
//! and per quantity the outputs, each as text in the engine's notation, as
//! LaTeX, and as an exact term list (`coef` and the symbol exponents), with
//! the operation counts of the emitted code.

use super::{latex, text};
use crate::poly::Poly;
use crate::{Kinematics, Quantity};
use serde_json::{Map, Value, json};

fn terms(p: &Poly) -> Value {
    Value::Array(
        p.terms()
            .map(|(m, c)| {
                let factors: Map<String, Value> = m
                    .factors()
                    .map(|(v, e)| (text::symbol(v), json!(e)))
                    .collect();
                json!({ "coef": c, "factors": factors })
            })
            .collect(),
    )
}

/// One sequence with the chosen quantities.
pub fn sequence(k: &Kinematics, quantities: &[Quantity]) -> Value {
    let mut qs = Map::new();
    for q in quantities {
        let outputs = q.outputs(k);
        let n = q.op_count(k);
        qs.insert(
            q.name().to_owned(),
            json!({
                "description": text::heading(*q),
                "shape": if outputs.len() == 9 { json!([3, 3]) } else { json!([3]) },
                "text": outputs.iter().map(text::poly).collect::<Vec<_>>(),
                "latex": outputs.iter().map(latex::poly).collect::<Vec<_>>(),
                "terms": outputs.iter().map(terms).collect::<Vec<_>>(),
                "ops": { "mul": n.mul, "add": n.add, "neg": n.neg, "div": n.div, "sin_cos": n.sin_cos },
                "fallible": q.is_fallible(),
            }),
        );
    }
    json!({
        "sequence": k.sequence.to_string(),
        "axes": k.sequence.axes(),
        "frame": k.sequence.frame().name(),
        "description": text::description(&k.sequence),
        "singularity": k.sequence.singularity(),
        "convention": {
            "angles": "(θ1, θ2, θ3) in order of application",
            "base_to_body": "Kamman's [R]: body components = [R] · base components",
            "body_to_base": "[R]ᵀ: base components = [R]ᵀ · body components",
            "notation": "Sk = sin θk, Ck = cos θk, θ̇k rates, θ̈k accelerations, ωk components of ω",
        },
        "quantities": qs,
    })
}

/// The chosen sequences, pretty-printed: an object for one, an array for more.
pub fn document(ks: &[Kinematics], quantities: &[Quantity]) -> String {
    let value = match ks {
        [k] => sequence(k, quantities),
        _ => Value::Array(ks.iter().map(|k| sequence(k, quantities)).collect()),
    };
    serde_json::to_string_pretty(&value).expect("JSON values always serialise")
}
