//! JSON for programs: per sequence its metadata (conventions, singularity)
//! and per quantity its shape and outputs, each as text in the engine's
//! notation, as LaTeX, and as an exact term list (`coef` and the symbol
//! exponents, in the order the text writes the terms), with the operation
//! counts of the emitted code.

use super::layout::{Order, matrix_order, written_terms};
use super::{latex, text};
use crate::derivation::Kinematics;
use crate::poly::Poly;
use kinematics_spec::Quantity;
use kinematics_spec::Shape;
use serde_json::{Map, Value, json};

/// The terms of `p` in the order the text writes them.
fn terms(p: &Poly, order: Order) -> Value {
    Value::Array(
        written_terms(p, order)
            .into_iter()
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

/// The term order of each output, as the text printer chooses it: one order
/// per matrix, the equation order for components.
fn orders(q: Quantity, outputs: &[Poly]) -> Vec<Order> {
    match q.shape() {
        Shape::Matrix(_) | Shape::Partials(_) => outputs
            .chunks(9)
            .flat_map(|m| [matrix_order(m.iter()); 9])
            .collect(),
        Shape::Vector(_) | Shape::Quaternion => vec![Order::Equation; outputs.len()],
    }
}

/// One sequence with the chosen quantities.
pub(crate) fn sequence(k: &Kinematics, quantities: &[Quantity]) -> Value {
    let mut qs = Map::new();
    for q in quantities {
        let outputs = k.outputs(*q);
        let orders = orders(*q, &outputs);
        let each = |f: &dyn Fn(&Poly, Order) -> Value| -> Vec<Value> {
            outputs.iter().zip(&orders).map(|(p, o)| f(p, *o)).collect()
        };
        let n = k.op_count(*q);
        qs.insert(
            q.name().to_owned(),
            json!({
                "description": text::heading(*q),
                "shape": q.shape().dims(),
                "text": each(&|p, o| json!(text::poly_in(p, o))),
                "latex": each(&|p, o| json!(latex::poly_in(p, o))),
                "half_angles": outputs.iter().any(Poly::has_half_angles),
                "terms": each(&terms),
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
        "singularity": k.sequence.singular_factor().condition(),
        "convention": {
            "angles": "(θ1, θ2, θ3) in order of application",
            "base_to_body": "Kamman's [R]: body components = [R] · base components",
            "body_to_base": "[R]ᵀ: base components = [R]ᵀ · body components",
            "notation": text::NOTATION,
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

/// A chain as JSON: the chain in elementary form, its joints and named
/// dimensions, its angle sums, and each section of the table with every
/// entry in text and LaTeX (entries the table leaves out included in full).
pub fn chain(k: &crate::chain::derive::ChainKinematics) -> String {
    use super::chain_table;
    use crate::chain::expr::Infix;
    let write = |id, latex| {
        Infix {
            graph: &k.graph,
            id,
            dims: k.chain.dimensions(),
            latex,
        }
        .to_string()
    };
    let joints: Vec<&str> = k
        .chain
        .joints()
        .iter()
        .map(|j| match j {
            kinematics_spec::chain::Joint::Revolute => "revolute",
            kinematics_spec::chain::Joint::Prismatic => "prismatic",
        })
        .collect();
    let sums: Vec<Value> = k
        .graph
        .sums()
        .iter()
        .map(|sum| {
            let terms: Vec<Value> = sum
                .iter()
                .map(|(j, negated)| json!({"joint": j.get() + 1, "negated": negated}))
                .collect();
            json!(terms)
        })
        .collect();
    let sections: Vec<Value> = chain_table::sections(k)
        .iter()
        .map(|s| {
            let entries: Vec<Value> = s
                .entries
                .iter()
                .map(|e| {
                    json!({
                        "label": e.label,
                        "latex_label": e.latex,
                        "text": write(e.value, false),
                        "latex": write(e.value, true),
                    })
                })
                .collect();
            json!({"name": s.name, "what": s.what, "ops": s.ops, "entries": entries})
        })
        .collect();
    let doc = json!({
        "chain": k.chain.to_string(),
        "dof": k.chain.dof(),
        "joints": joints,
        "dimensions": k.chain.dimensions(),
        "sums": sums,
        "sections": sections,
    });
    serde_json::to_string_pretty(&doc).expect("JSON of strings and numbers") + "\n"
}
